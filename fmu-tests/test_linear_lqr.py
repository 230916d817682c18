"""The linear model's files read in one line and the LQR example designs a
stabilising hover controller on them (docs/ARCHITECTURE.md §12.7).

`cargo xtask test` writes target/linear/hover.json (as `quadrotor-fmu linearize` does)
before it runs pytest.
"""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

ROOT = Path(__file__).resolve().parents[1]
HOVER = ROOT / "target/linear/hover.json"



@pytest.fixture(autouse=True)
def hover_model():
    assert HOVER.is_file(), f"{HOVER} is missing: run `quadrotor-fmu linearize` (cargo xtask test does)"


def test_json_and_csv_carry_the_same_matrices_with_the_fmus_names():
    model = json.load(open(HOVER))
    for name in "ABCD":
        from_csv = np.loadtxt(HOVER.with_name(f"hover_{name}.csv"), delimiter=",", ndmin=2)
        np.testing.assert_array_equal(np.array(model[name]), from_csv)
    a = np.array(model["A"])
    assert a.shape == (len(model["states"]), len(model["states"]))
    assert [u["name"] for u in model["inputs"]] == [
        "omega_cmd_1", "omega_cmd_2", "omega_cmd_3", "omega_cmd_4", "wind_n", "wind_e", "wind_d"]
    outputs = [y["name"] for y in model["outputs"]]
    assert {"altitude", "phi", "theta", "psi", "thrust_1", "acc_z"} <= set(outputs)
    assert model["trim"]["force_residual"] < 1e-9 and model["trim"]["moment_residual"] < 1e-9


def test_lqr_example_stabilises_hover():
    out = subprocess.run([sys.executable, str(ROOT / "examples/linear_lqr.py"), str(HOVER)],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "PBH controllability: rank [A - lambda I, B] = 16 of 16" in out.stdout, out.stdout
    poles = [l for l in out.stdout.splitlines() if "zeta" in l]
    assert len(poles) == 16, out.stdout


def test_the_lqr_gain_solves_the_riccati_equation():
    """Independent of python-control: scipy's CARE solution gives the same
    gain, and it satisfies A'S + SA - SBR^-1B'S + Q = 0."""
    import control
    model = json.load(open(HOVER))
    a = np.array(model["A"])
    b = np.array(model["B"])[:, :4]
    q = np.eye(a.shape[0])
    r = np.eye(4) * 1e-2
    k, s, _ = control.lqr(a, b, q, r)
    s2 = scipy.linalg.solve_continuous_are(a, b, q, r)
    residual = a.T @ s2 + s2 @ a - s2 @ b @ np.linalg.solve(r, b.T) @ s2 + q
    assert np.abs(residual).max() < 1e-6 * np.abs(s2).max()
    np.testing.assert_allclose(k, np.linalg.solve(r, b.T @ s2), rtol=1e-6, atol=1e-9)
