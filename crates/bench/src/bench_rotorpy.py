"""RotorPy's plant step, timed for `cargo xtask bench` (crates/bench/src/lib.rs):
`Multirotor.step` of 1 ms with its aerodynamics (aero=True), Crazyflie
parameters, hovering on constant motor-speed commands. Run by the
interpreter `ROTORPY_PYTHON` names; prints "ns_per_op <median of the
repeats>" and the repeats."""
import statistics
import sys
import time

import numpy as np
from rotorpy.vehicles.crazyflie_params import quad_params
from rotorpy.vehicles.multirotor import Multirotor

count = int(sys.argv[1]) if len(sys.argv) > 1 else 300
repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
v = Multirotor(quad_params, aero=True)
state = {k: np.array(x, dtype=float) for k, x in v.initial_state.items()}
control = {"cmd_motor_speeds": state["rotor_speeds"].copy()}
for _ in range(count // 10 + 1):
    state = v.step(state, control, 1e-3)
samples = []
for _ in range(repeats):
    t0 = time.perf_counter_ns()
    for _ in range(count):
        state = v.step(state, control, 1e-3)
    samples.append((time.perf_counter_ns() - t0) / count)
print("samples " + " ".join(f"{s:.1f}" for s in samples))
print(f"ns_per_op {statistics.median(samples):.1f}")
