"""An LQR for hover designed on the linear model, with python-control.

    python3 -m venv venv && venv/bin/pip install control==0.10.2 numpy==2.4.6 scipy==1.17.1   # once
    quadrotor-fmu linearize --condition hover        # -> target/linear/hover.json
    venv/bin/python examples/linear_lqr.py [target/linear/hover.json]

Reads the matrices `quadrotor-fmu linearize` wrote (names and units included),
keeps the four rotor commands as the control inputs (the wind is a
disturbance), weights each state by the inverse square of a typical excursion
(Bryson's rule: 1 m, 1 m/s, 0.1 rad, 0.1 rad/s, 10 rad/s) and each command by
10 rad/s, designs K = lqr(A, B, Q, R) and prints the closed-loop poles of
A - B K. The control law is du = -K dx around the trim (deviations from the
trim values in the file).
"""
import json
import sys
from pathlib import Path

import control
import numpy as np

path = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parents[1] / "target/linear/hover.json")
model = json.load(open(path))
A = np.array(model["A"])
B_all = np.array(model["B"])
inputs = [u["name"] for u in model["inputs"]]
commands = [i for i, name in enumerate(inputs) if name.startswith("omega_cmd_")]
B = B_all[:, commands]
states = [s["name"] for s in model["states"]]
typical = {"m": 1.0, "m/s": 1.0, "rad": 0.1, "rad/s": 0.1}
scale = np.array([10.0 if s["name"].startswith("omega_") else typical[s["unit"]] for s in model["states"]])
Q = np.diag(1.0 / scale**2)
R = np.diag(np.full(len(commands), 1.0 / 10.0**2))
K, S, poles = control.lqr(A, B, Q, R)

print(f"Linear model: {path.name}, {len(states)} states, {len(commands)} rotor commands")
# Controllability by the PBH test, rank [A - lambda I, B] = n at every
# eigenvalue (robust where the controllability matrix's powers of A span
# twenty decades), in Bryson-scaled coordinates.
T = np.diag(scale)
As, Bs = np.linalg.solve(T, A @ T), np.linalg.solve(T, B) * 10.0
n = len(states)
ranks = [np.linalg.matrix_rank(np.hstack([As - lam * np.eye(n), Bs]), tol=1e-9) for lam in np.linalg.eigvals(As)]
print(f"PBH controllability: rank [A - lambda I, B] = {min(ranks)} of {n} (lowest over the eigenvalues of A)")
print(f"open-loop poles with Re >= 0: {int(np.sum(np.linalg.eigvals(A).real >= -1e-9))}")
print("closed-loop poles of A - B K:")
for p in sorted(poles, key=lambda p: (abs(p), p.imag)):
    wn = abs(p)
    zeta = -p.real / wn
    print(f"  {p.real:12.5f} {p.imag:+12.5f}j   wn {wn:9.4f} rad/s   zeta {zeta:6.3f}")
assert np.all(poles.real < 0), "the LQR stabilises the hover"
