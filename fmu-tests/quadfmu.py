"""Helpers for driving Quadrotor.fmu through fmpy's FMU2Slave by hand.

Everything is addressed by variable *name*; value references are always looked
up in the modelDescription (FMI 2.0 value references are per base type, so an
Integer and a Real may share a number).
"""
from __future__ import annotations

import math
import sys
from ctypes import byref
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from fmpy import calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

# --------------------------------------------------------------------------
# FMU log capture
#
# fmpy formats the FMU's variadic log calls in a small C proxy that forwards
# to ONE process-global Python callback (the last one registered with
# addLoggerProxy, fmpy's own defaultCallbacks included). So a single callback
# is registered here, at import, and is kept alive for the whole process:
# every instance created by any test (and by fmpy.simulate_fmu) logs into LOG.
# --------------------------------------------------------------------------

STATUS_LABELS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal = range(5)


@dataclass
class LogMessage:
    instance: str
    status: int
    category: str
    message: str

    def __str__(self):
        label = STATUS_LABELS[self.status] if 0 <= self.status < 6 else str(self.status)
        return f"{self.instance} [{label}] {self.category}: {self.message}"


LOG: list[LogMessage] = []


def _dec(b) -> str:
    return b.decode("utf-8", "replace") if b is not None else ""


def _logger(env, instance_name, status, category, message):
    entry = LogMessage(_dec(instance_name), int(status), _dec(category), _dec(message))
    LOG.append(entry)
    print(f"[FMU log] {entry}", file=sys.stderr)


CALLBACKS = fmi2CallbackFunctions()
CALLBACKS.logger = fmi2CallbackLoggerTYPE(_logger)
CALLBACKS.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
CALLBACKS.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
addLoggerProxy(byref(CALLBACKS))


def messages_naming(log, *words):
    """The log entries whose text contains every one of `words`."""
    return [m for m in log if all(w in m.message for w in words)]


# --------------------------------------------------------------------------
# model description helpers
# --------------------------------------------------------------------------

def variable_map(md):
    return {v.name: v for v in md.modelVariables}


def real_outputs(md):
    """Names of all Real outputs, in modelDescription order."""
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


# The rigid-body and rotor states as seen through the outputs (docs/ARCHITECTURE.md §5).
STATE_OUTPUTS = [
    "x", "y", "z", "u", "v", "w", "p", "q", "r", "phi", "theta", "psi",
    "omega_1", "omega_2", "omega_3", "omega_4",
]


# --------------------------------------------------------------------------
# an FMU2Slave wrapper that speaks names
# --------------------------------------------------------------------------

class Quad:
    """One FMI 2.0 Co-Simulation instance of the Quadrotor FMU."""

    def __init__(self, unzipdir: Path, md, name: str = "quad", guid: str | None = None,
                 instantiate: bool = True):
        self.md = md
        self.vars = variable_map(md)
        self.fmu = FMU2Slave(
            guid=md.guid if guid is None else guid,
            unzipDirectory=str(unzipdir),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.freed = False
        if instantiate:
            # loggingOn=False, as most importers do: errors must still be logged
            self.fmu.instantiate(callbacks=CALLBACKS, loggingOn=False)

    # -- values by name ---------------------------------------------------
    def vr(self, name: str) -> int:
        return self.vars[name].valueReference

    def set(self, values: dict):
        """Set values by name; all Reals go in one fmi2SetReal call."""
        reals = [(self.vars[n].valueReference, float(x)) for n, x in values.items()
                 if self.vars[n].type == "Real"]
        if reals:
            self.fmu.setReal([vr for vr, _ in reals], [x for _, x in reals])
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Real":
                continue
            elif v.type in ("Integer", "Enumeration"):  # both through fmi2SetInteger
                self.fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            elif v.type == "String":
                self.fmu.setString([v.valueReference], [str(value)])
            else:
                raise TypeError(f"{name}: unsupported type {v.type}")

    def get_reals(self, names) -> list[float]:
        return self.fmu.getReal([self.vr(n) for n in names])

    def get(self, name: str) -> float:
        return self.get_reals([name])[0]

    # -- life cycle -------------------------------------------------------
    def initialize(self, start_values: dict | None = None, start_time: float = 0.0):
        self.fmu.setupExperiment(startTime=start_time)
        self.fmu.enterInitializationMode()
        if start_values:
            self.set(start_values)
        self.fmu.exitInitializationMode()
        return self

    def run(self, k0: int, n: int, h: float, schedule=None, record=None):
        """Steps k0 .. k0+n-1 of size h, inputs from schedule(t) before each.

        Step k starts at the communication point t = k*h, computed from the
        step index and never accumulated, so any two runs over the same steps
        (in one piece or split, from a restored state or not) make the very
        same calls with the very same inputs. Returns the recorded Real
        values (names `record`) after every step as an (n, len(record))
        float64 array.
        """
        record = record or []
        vrs = [self.vr(name) for name in record]
        rows = np.empty((n, len(vrs)))
        for k in range(n):
            t = (k0 + k) * h
            if schedule is not None:
                self.set(schedule(t))
            self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            if vrs:
                rows[k, :] = self.fmu.getReal(vrs)
        return rows

    def free(self):
        if not self.freed:
            self.freed = True
            self.fmu.freeInstance()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.free()


# --------------------------------------------------------------------------
# deterministic, non-trivial input schedules
# --------------------------------------------------------------------------

def manoeuvre(variant: int = 0, omega_hover: float = 600.0):
    """Rotor-speed and wind inputs as a function of time.

    Each rotor command oscillates by a few rad/s around the hover speed with
    its own frequency and phase, and a gust blows, so the attitude, position,
    velocities and rotor speeds all change: a state save/restore or an
    instance mix-up shows in every output, not just in a constant hover.
    `variant` gives a different (but equally deterministic) manoeuvre.
    """
    amp = 4.0 + variant  # rad/s, ~1 % of hover: stays a flight, not a tumble
    freqs = [1.3 + 0.2 * variant, 1.7, 2.3 - 0.1 * variant, 2.9]
    phases = [0.0, 1.1 + variant, 2.2, 3.3 - variant]

    def schedule(t):
        values = {
            f"omega_cmd_{i + 1}": omega_hover + amp * math.sin(2 * math.pi * freqs[i] * t + phases[i])
            for i in range(4)
        }
        values["wind_n"] = 2.0 * math.sin(0.7 * t + variant)
        values["wind_e"] = -1.0 + 0.5 * variant
        values["wind_d"] = 0.3 * math.cos(1.9 * t)
        return values

    return schedule


def hover_speed(md) -> float:
    """The omega_cmd_1 start value (docs/ARCHITECTURE.md §5: the hover speed)."""
    return float(variable_map(md)["omega_cmd_1"].start)


def same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    """Bit-for-bit equality of two float64 arrays (stricter than ==: it also
    tells -0.0 from 0.0 and compares NaN payloads)."""
    a = np.ascontiguousarray(a, dtype=np.float64)
    b = np.ascontiguousarray(b, dtype=np.float64)
    return a.shape == b.shape and a.tobytes() == b.tobytes()


def first_difference(a: np.ndarray, b: np.ndarray, names) -> str:
    """A readable description of where two recordings first differ."""
    if a.shape != b.shape:
        return f"shapes differ: {a.shape} vs {b.shape}"
    diff = np.argwhere(a.view(np.uint64) != b.view(np.uint64))
    if len(diff) == 0:
        return "no difference"
    k, j = diff[0]
    return (f"first difference at step {k}, variable {names[j]}: "
            f"{a[k, j]!r} vs {b[k, j]!r} ({len(diff)} differing values)")
