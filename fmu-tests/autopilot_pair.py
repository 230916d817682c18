"""A hand-written Gauss–Seidel master for Quadrotor.fmu + Autopilot.fmu
through fmpy's FMU2Slave, exchanging the docs/ARCHITECTURE.md §5 names at every step.

At each communication point t = k*h: the plant's outputs
`v_n v_e v_d p q r phi theta psi altitude` go to the autopilot's inputs of the
same names, the autopilot steps (its commands computed from the measurements
at t), its `omega_cmd_1..4` go to the plant's inputs of the same names
(plus an optional disturbance offset), and the plant steps over [t, t+h].
This is the same order as the in-process closed loop of the two models,
`cosim::closed_loop` (crates/cosim/src/closed_loop.rs), and as our master with
`algorithm = "gauss-seidel"` and the autopilot first.
"""
from __future__ import annotations

import math

import numpy as np

from quadfmu import Quad

MEASURED = ["v_n", "v_e", "v_d", "p", "q", "r", "phi", "theta", "psi", "altitude"]
COMMANDS = [f"omega_cmd_{i}" for i in range(1, 5)]
# what every run records after each step (plant outputs)
RECORD = ["altitude", "v_n", "v_e", "v_d", "phi", "theta", "psi", "inclination",
          "thrust_1", "thrust_2", "thrust_3", "thrust_4"]
AP_RECORD = COMMANDS + ["altitude_hold", "u_psi", "u_w", "delta_omega_gamma"]


def wrap(a):
    """Wrap to (-pi, pi]."""
    return -((-np.asarray(a) + math.pi) % (2 * math.pi) - math.pi)


class Pair:
    def __init__(self, unzipdir, md, ap_unzipdir, ap_md, plant_start=None, ap_start=None, h=1e-3,
                 names=("quad", "ap")):
        self.h = h
        self.plant = Quad(unzipdir, md, names[0]).initialize({"z0": -50.0, **(plant_start or {})})
        self.ap = Quad(ap_unzipdir, ap_md, names[1])
        self.ap.fmu.setupExperiment(startTime=0.0)
        self.ap.fmu.enterInitializationMode()
        if ap_start:
            self.ap.set(ap_start)
        # the plant's initial outputs reach the autopilot before its first step
        self.ap.set(dict(zip(MEASURED, self.plant.get_reals(MEASURED))))
        self.ap.fmu.exitInitializationMode()
        self.k = 0
        self.offset = np.zeros(4)
        self._meas_out = [self.plant.vr(n) for n in MEASURED]
        self._meas_in = [self.ap.vr(n) for n in MEASURED]
        self._cmd_out = [self.ap.vr(n) for n in COMMANDS]
        self._cmd_in = [self.plant.vr(n) for n in COMMANDS]
        self._rec_plant = [self.plant.vr(n) for n in RECORD]
        self._rec_ap = [self.ap.vr(n) for n in AP_RECORD]

    def run(self, seconds, schedule=None):
        """Step for `seconds`; `schedule(t)` returns autopilot inputs (dict)
        to set before the step at t. Returns (time, plant record, autopilot
        record) arrays, one row per step, values after the step."""
        n = int(round(seconds / self.h))
        times = np.empty(n)
        rec = np.empty((n, len(RECORD)))
        rec_ap = np.empty((n, len(AP_RECORD)))
        p, a, h = self.plant.fmu, self.ap.fmu, self.h
        for j in range(n):
            t = self.k * h
            if schedule is not None:
                self.ap.set(schedule(t))
            a.setReal(self._meas_in, p.getReal(self._meas_out))
            a.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            cmd = a.getReal(self._cmd_out)
            p.setReal(self._cmd_in, [c + o for c, o in zip(cmd, self.offset)])
            p.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            self.k += 1
            times[j] = self.k * h
            rec[j] = p.getReal(self._rec_plant)
            rec_ap[j] = a.getReal(self._rec_ap)
        return times, rec, rec_ap

    def free(self):
        self.plant.free()
        self.ap.free()


def col(name):
    return RECORD.index(name)


def ap_col(name):
    return AP_RECORD.index(name)


def step_figures(t, y, t_step, start, target, band=0.1):
    """(overshoot fraction, settling time to within `band` of the step)."""
    span = target - start
    mask = t >= t_step
    rel = (y[mask] - target) / span
    overshoot = max(0.0, float(rel.max()))
    outside = np.nonzero(np.abs(rel) > band)[0]
    settling = 0.0 if len(outside) == 0 else float(t[mask][outside[-1]] - t_step)
    return overshoot, settling
