"""Every FMU on the time grids real masters send (docs/ARCHITECTURE.md §5.4,
§14.5; docs/IMPORTING.md §1), through the C API with fmpy's FMU2Slave.

A master's communication points are its own floating-point arithmetic, not
the exact multiples of its step. Replayed here, 2 s at a nominal 1 ms:

* fmpy's grid: t_n = n*h, each step t_(n+1) - t_n (steps that differ from
  h by a few ulps; the replay is checked against fmpy.simulate_fmu's own
  communication points);
* OMSimulator's: t += h, and a last step of what the sum fell short of the
  stop time (1.09e-13 s after 2000 steps);
* 0.1 s steps, each the sum of ten 0.01 (0.09999999999999999);
* the clean 1 ms grid with a step of exactly 0 before every step (FMI 2.0
  masters exchanging values at one instant).

Each FMU runs alone with its inputs held (set once), so every grid feeds it
the same input signal and a difference is the FMU's own dependence on the
grid. Its outputs are compared with the clean 1 ms grid (t_k = k*h) at the
points the two share:

* Wind.fmu: bit for bit, at the same k(T) (its invariant: the outputs at T
  depend on T alone);
* Manoeuvre.fmu: bit for bit equal to the schedule evaluated at T = t + h by
  the series function written again here;
* Quadrotor.fmu and QuadrotorLinear.fmu (continuous states, compared at the
  end T of a step): within 1e-9 of each output's largest value in the clean
  run. The grids change the RK4 sub-steps by ulps (fmpy), cut 0.1 s into a
  hundred sub-steps of 0.000999999999999 s (summed) or add a 1e-13 s step
  (OMSimulator): rounding, measured at most 3.0e-13 (plant) and 4.7e-13
  (linear model, its exact steps of other lengths) of the scale; a genuine grid
  dependence (an input applied once per step, a sub-step count that follows
  the step) shows orders of magnitude above 1e-9 (fmu-tests/test_step_size.py
  argues the same bound).
* Autopilot.fmu (a sampled controller: its outputs after a step are its
  sample at the step's start t, held): compared by t, within 1e-12 of each
  output's scale. With held inputs its laws are exact for any sample time
  (integrals k_i e h, exactly discretised filters), so what differs is the
  rounding of sums of h over 2000 samples and the integral gained in the
  1e-13 s between OMSimulator's clock and the clean one (measured at most
  2.0e-14 of the scale).

A step of exactly 0 changes nothing: the outputs after it are the bits they
were, and the run equals the clean one bit for bit.

Where OMSimulator is installed ($OMSIMULATOR, or `OMSimulator` on PATH), each
FMU also runs alone in it (`--mode=cs --stopTime=2 --stepSize=0.001`) and
must complete without an error; elsewhere that test is skipped.
"""
from __future__ import annotations

import bisect
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

import quadfmu

H = 0.001
STOP = 2.0
N = int(round(STOP / H))


# ---------------------------------------------------------------- the grids

def clean_grid(n=N):
    return [(k * H, H) for k in range(n)]


def fmpy_grid():
    return [(n * H, (n + 1) * H - n * H) for n in range(N)]


def omsimulator_grid():
    grid, t = [], 0.0
    while t < STOP:
        s = min(H, STOP - t)
        grid.append((t, s))
        t += s
    return grid


def summed_grid():
    tenth = 0.0
    for _ in range(10):
        tenth += 0.01
    grid, t = [], 0.0
    for _ in range(int(round(STOP / 0.1))):
        grid.append((t, tenth))
        t += tenth
    return grid


def zero_step_grid():
    grid = []
    for t, h in clean_grid():
        grid += [(t, 0.0), (t, h)]
    return grid


GRIDS = {"fmpy": fmpy_grid, "OMSimulator": omsimulator_grid, "0.01 summed": summed_grid}


def test_the_grids_are_those_of_the_masters():
    """The replayed grids have the features they stand for."""
    oms = omsimulator_grid()
    assert len(oms) == N + 1 and 0 < oms[-1][1] < 2e-13 and sum(oms[-1]) == STOP, oms[-1]
    steps = {h for _, h in fmpy_grid()}
    assert len(steps) > 3 and all(abs(h - H) < 1e-15 for h in steps), "steps of h and a few ulps"
    assert summed_grid()[0][1] != 0.1 and abs(summed_grid()[0][1] - 0.1) < 1e-16


def test_the_fmpy_grid_is_the_one_fmpy_sends(mn_fmu_path):
    """fmpy.simulate_fmu's communication points at output_interval 1 ms are
    those of fmpy_grid(), bit for bit (its loop computes the next point as
    start + (n + 1)*interval and the step as that point minus the time)."""
    seen = []

    def step_finished(time, recorder):
        seen.append(time)
        return True

    simulate_fmu(str(mn_fmu_path), stop_time=STOP, output_interval=H, step_finished=step_finished)
    assert seen == [t + h for t, h in fmpy_grid()]


# ---------------------------------------------------------------- the FMUs alone

SCHEDULE = """signal,time,value
phi_ref,0.0,0.0
phi_ref,0.3,0.0
phi_ref,1.3,0.5
u_ref,0.0,1.0
u_ref,1.0,-1.0
u_ref,2.0,0.25
climb_rate_ref,0.0,0.5
climb_rate_ref,1.7,-0.3
mode,0.0,1
mode,1.0005,0
omega_cmd_1,0.0,600.0
omega_cmd_1,0.7,620.0
wind_n,0.0,0.0
wind_n,2.0,3.0
"""


def series(points, t, linear=True):
    """The series function (crates/conventions/src/series.rs), written again."""
    after = bisect.bisect_right([p[0] for p in points], t)
    if after == 0:
        return points[0][1]
    t0, v0 = points[after - 1]
    if after == len(points) or not linear:
        return v0
    t1, v1 = points[after]
    return v0 + (v1 - v0) * (t - t0) / (t1 - t0)


def schedule_points():
    points = {}
    for line in SCHEDULE.splitlines()[1:]:
        name, t, v = line.split(",")
        points.setdefault(name, []).append((float(t), float(v)))
    return points


# held inputs that move every output: rotor commands off hover and a wind
# for the plants; velocity, climb and azimuth demands (integrals and filters
# in motion, no saturation) for the autopilot; turbulence and a gust for Wind
PLANT_START = {"z0": -50.0, "omega_cmd_1": 604.0, "omega_cmd_2": 597.0, "omega_cmd_3": 602.0,
               "omega_cmd_4": 599.0, "wind_n": 2.0, "wind_e": -1.0, "wind_d": 0.3}
AUTOPILOT_START = {"mode": 0, "u_ref": 0.5, "v_ref": -0.3, "climb_rate_ref": 0.4, "psi_ref": 0.1,
                   "altitude": 50.0, "v_n": 0.2, "v_e": 0.1, "v_d": 0.05, "phi": 0.02, "theta": -0.01,
                   "psi": 0.0, "p": 0.01, "q": -0.02, "r": 0.005}
WIND_START = {"turbulence_w20": 15.433, "gust": True, "gust_amplitude": 2.0, "gust_start": 0.3, "seed": 77,
              "altitude": 12.0}

# (fixture names of the FMU path, the start values, how the outputs are
# compared, the relative tolerance)
FMUS = {
    "Quadrotor": ("fmu_path", PLANT_START, "end", 1e-9),
    "QuadrotorLinear": ("lin_fmu_path", PLANT_START, "end", 1e-9),
    "Autopilot": ("ap_fmu_path", AUTOPILOT_START, "start", 1e-12),
    "Wind": ("wind_fmu_path", WIND_START, "bits", 0.0),
    "Manoeuvre": ("mn_fmu_path", None, "schedule", 0.0),
}


class Alone:
    """One FMU, instantiated from its own extraction, with its inputs held."""

    def __init__(self, name, path, tmp_path):
        self.name = name
        self.md = read_model_description(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.unzip = extract(str(path), str(tmp_path / f"{name}_unzipped"))
        outputs = [v for v in self.md.modelVariables if v.causality == "output"]
        self.real_names = [v.name for v in outputs if v.type == "Real"]
        self.real_vrs = [v.valueReference for v in outputs if v.type == "Real"]
        self.int_names = [v.name for v in outputs if v.type == "Integer"]
        self.int_vrs = [v.valueReference for v in outputs if v.type == "Integer"]
        self.schedule = None
        if name == "Manoeuvre":
            self.schedule = tmp_path / "schedule.csv"
            self.schedule.write_text(SCHEDULE)

    def fly(self, grid, start):
        """The outputs (Reals, then Integers as floats) at the start and after
        each step of `grid`: one row per call, the first the initial point."""
        fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip,
                        modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=self.name)
        fmu.instantiate(callbacks=quadfmu.CALLBACKS, loggingOn=False)
        end = grid[-1][0] + grid[-1][1]
        fmu.setupExperiment(startTime=0.0, stopTime=end)
        fmu.enterInitializationMode()
        for name, x in (start or {}).items():
            v = self.vars[name]
            if v.type == "Boolean":
                fmu.setBoolean([v.valueReference], [bool(x)])
            elif v.type == "Integer":
                fmu.setInteger([v.valueReference], [int(x)])
            else:
                fmu.setReal([v.valueReference], [float(x)])
        if self.schedule is not None:
            fmu.setString([self.vars["schedule_file"].valueReference], [str(self.schedule)])
        fmu.exitInitializationMode()
        rows = [self._outputs(fmu)]
        try:
            for t, h in grid:
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                rows.append(self._outputs(fmu))
        finally:
            fmu.terminate()
            fmu.freeInstance()
        return np.array(rows)

    def _outputs(self, fmu):
        reals = list(fmu.getReal(self.real_vrs))
        ints = [float(i) for i in fmu.getInteger(self.int_vrs)] if self.int_vrs else []
        return reals + ints

    @property
    def names(self):
        return self.real_names + self.int_names


@pytest.fixture(params=list(FMUS))
def alone(request, tmp_path):
    name = request.param
    fixture, start, how, rtol = FMUS[name]
    return Alone(name, request.getfixturevalue(fixture), tmp_path), start, how, rtol


def _clean_index(t):
    """The index k of the clean grid point k*h that t stands for, or None."""
    k = round(t / H)
    return k if abs(t - k * H) < 1e-9 else None


@pytest.mark.parametrize("grid_name", list(GRIDS))
def test_the_outputs_on_a_masters_grid_are_those_of_the_clean_grid(alone, grid_name):
    fmu, start, how, rtol = alone
    grid = GRIDS[grid_name]()
    # the autopilot's sample at t is compared with the clean sample at t:
    # the clean run has one at 2.0 s for OMSimulator's last one (1.99999999999989 s)
    clean = fmu.fly(clean_grid(N + 1), start)
    rows = fmu.fly(grid, start)
    assert np.all(np.isfinite(rows)), f"{fmu.name} on {grid_name}: non-finite outputs"
    scale = np.maximum(np.max(np.abs(clean), axis=0), 1e-300)
    worst, compared, moved = 0.0, 0, 0
    for i, (t, h) in enumerate(grid):
        got = rows[i + 1]
        if how == "schedule":
            points = schedule_points()
            want = np.array([
                series(points[n], t + h, linear=(n != "mode")) if n in points else clean[0][j]
                for j, n in enumerate(fmu.names)])
            assert quadfmu.same_bits(got, want), \
                f"{fmu.name} on {grid_name} at t = {t + h!r}: " + quadfmu.first_difference(
                    got[None, :], want[None, :], fmu.names)
            compared += 1
            continue
        k = _clean_index(t if how == "start" else t + h)
        if k is None:
            continue
        want = clean[k + 1] if how == "start" else clean[k]
        compared += 1
        if how == "bits":
            assert quadfmu.same_bits(got, want), \
                f"{fmu.name} on {grid_name} at t = {t + h!r}: " + quadfmu.first_difference(
                    got[None, :], want[None, :], fmu.names)
            continue
        rel = np.abs(got - want) / scale
        j = int(np.argmax(rel))
        worst = max(worst, rel[j])
        assert rel[j] <= rtol, (f"{fmu.name} on {grid_name} at t = {t!r} (+{h!r}): {fmu.names[j]} "
                                f"{got[j]!r} vs {want[j]!r} on the clean grid ({rel[j]:.3e} of its scale "
                                f"{scale[j]:.3e})")
    for a, b in zip(clean[:-1], clean[1:]):
        moved += not quadfmu.same_bits(a, b)
    print(f"{fmu.name} on {grid_name}: {compared} points compared, worst {worst:.3e} of the scale")
    assert compared >= 20, f"{fmu.name} on {grid_name}: only {compared} common points"
    assert moved > N // 2, f"{fmu.name}: the outputs moved at only {moved} of {N} clean steps (vacuous)"
    if fmu.name == "Autopilot":
        cmd = [fmu.names.index(f"omega_cmd_{i}") for i in range(1, 5)]
        md_vars = fmu.vars
        lo, hi = float(md_vars["omega_min"].start), float(md_vars["omega_max"].start)
        assert np.all((clean[:, cmd] > lo) & (clean[:, cmd] < hi)), "a rotor command saturated"


def test_a_step_of_zero_changes_nothing(alone):
    fmu, start, how, rtol = alone
    rows = fmu.fly(zero_step_grid(), start)
    clean = fmu.fly(clean_grid(), start)
    # after each zero step the outputs are the bits they were before it
    for i in range(0, len(rows) - 1, 2):
        assert quadfmu.same_bits(rows[i + 1], rows[i]), f"{fmu.name}: the zero step at call {i} changed the outputs"
    # and the run is the clean one, bit for bit
    assert quadfmu.same_bits(rows[0::2], clean), quadfmu.first_difference(rows[0::2], clean, fmu.names)


# ---------------------------------------------------------------- OMSimulator

OMSIMULATOR = os.environ.get("OMSIMULATOR") or shutil.which("OMSimulator")


@pytest.mark.skipif(not OMSIMULATOR or not Path(OMSIMULATOR).is_file(),
                    reason="OMSimulator is not installed (build it from source, docs/IMPORTING.md; "
                           "set $OMSIMULATOR)")
@pytest.mark.parametrize("name", list(FMUS))
def test_each_fmu_runs_alone_in_omsimulator(request, name, tmp_path):
    """`OMSimulator --mode=cs --stopTime=2 --stepSize=0.001 X.fmu`, as a user
    runs an FMU alone: it completes (its last step is 1.09e-13 s) with no
    error, and writes a result to 2 s."""
    path = request.getfixturevalue(FMUS[name][0])
    cmd = [OMSIMULATOR, "--mode=cs", "--stopTime=2", "--stepSize=0.001", f"--resultFile={name}_res.csv",
           str(path)]
    proc = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=600)
    out = proc.stdout + proc.stderr
    print(out)
    assert proc.returncode == 0, out
    errors = [line for line in out.splitlines() if line.lower().startswith("error")]
    assert errors == [], "\n".join(errors)
    result = tmp_path / f"{name}_res.csv"
    assert result.is_file(), out
    times = [float(line.split(",")[0]) for line in result.read_text().splitlines()[1:] if line]
    assert times and times[-1] == pytest.approx(STOP), times[-3:]
