"""canHandleVariableCommunicationStepSize: the communication step changes
where the master exchanges data, not the trajectory.

Three instances fly the same manoeuvre for 1 s, inputs held constant over
each 10 ms window (so every master feeds identical input signals):
  A: one 10 ms doStep per window,
  B: ten 1 ms doSteps per window,
  C: irregular doSteps 2 + 3 + 5 ms per window.
The states are compared at the end of every window.
"""
import numpy as np
import pytest

import quadfmu
from quadfmu import Quad

# a crash inside the FMU fails only the test that caused it (conftest.py)
pytestmark = pytest.mark.isolated

WINDOW = 0.01
N_WINDOWS = 100

# 1e-6 relative: the plant integrates internally with substeps no larger
# than max_step, so a 10 ms communication step is cut into the same
# sub-steps (or nearly: 0.01/10 is not bit-equal to 0.001) as ten 1 ms
# steps; what may differ is round-off and the sub-step boundaries of an
# error-controlled integrator, orders of magnitude below 1e-6. A genuine
# step-size dependence (e.g. inputs or motor lag applied once per
# communication step) shows up far above it.
RTOL = 1e-6
# ...relative to the larger of |value| and a floor, so that quantities
# passing through zero (y, p, q, r, attitude angles in a gentle manoeuvre)
# are compared at 1e-6 of their scale instead of at 1e-6 of ~0.
FLOOR = {"x": 1.0, "y": 1.0, "z": 1.0, "u": 1.0, "v": 1.0, "w": 1.0,
         "p": 0.1, "q": 0.1, "r": 0.1, "phi": 0.01, "theta": 0.01, "psi": 0.01}


def fly(unzipdir, md, name, substeps):
    schedule = quadfmu.manoeuvre(0, quadfmu.hover_speed(md))
    names = quadfmu.STATE_OUTPUTS
    rows = []
    with Quad(unzipdir, md, name) as q:
        q.initialize({"z0": -50.0})
        for k in range(N_WINDOWS):
            t = k * WINDOW
            q.set(schedule(t))
            for h in substeps:
                q.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                t += h
            rows.append(q.get_reals(names))
    return np.array(rows)


def compare(a, b, what):
    names = quadfmu.STATE_OUTPUTS
    worst = []
    for j, name in enumerate(names):
        scale = np.maximum(np.maximum(np.abs(a[:, j]), np.abs(b[:, j])), FLOOR.get(name, 1.0))
        rel = np.abs(a[:, j] - b[:, j]) / scale
        k = int(np.argmax(rel))
        worst.append((rel[k], name, k, a[k, j], b[k, j]))
    worst.sort(reverse=True)
    rel, name, k, va, vb = worst[0]
    print(f"{what}: worst relative difference {rel:.3e} in {name} at window {k}")
    assert rel <= RTOL, f"{what}: {name} at t={(k + 1) * WINDOW:.2f} s: {va!r} vs {vb!r} (rel {rel:.3e})"


def test_step_size_does_not_change_the_trajectory(unzipdir, md, fmu_log):
    a = fly(unzipdir, md, "A_10ms", [WINDOW])
    b = fly(unzipdir, md, "B_1ms", [0.001] * 10)
    c = fly(unzipdir, md, "C_irregular", [0.002, 0.003, 0.005])
    assert np.all(np.isfinite(a)) and np.all(np.isfinite(b)) and np.all(np.isfinite(c))
    # non-vacuous: the manoeuvre moved the states well away from hover
    assert np.max(np.abs(b[:, quadfmu.STATE_OUTPUTS.index("phi")])) > 1e-4
    compare(a, b, "10 ms vs 10 x 1 ms")
    compare(c, b, "2+3+5 ms vs 10 x 1 ms")
