"""The evaluation archive in OMSimulator (OpenModelica's co-simulation
engine) — where it is installed.

OMSimulator does not install from a package registry here. Build it from
its public sources (docs/IMPORTING.md, "Building OMSimulator") and point
$OMSIMULATOR at the `OMSimulator` executable, or put it on PATH; without it
these tests are skipped, and nothing else in the suite depends on it.

What is checked, as a user would run it: `OMSimulator --stopTime=40
QuadrotorSystem.ssp` loads the archive `quadrotor-fmu ssp` writes without a
warning (its SSP schema check included) and flies the evaluation: ISE_h and
ISE_ψ from its result file equal our master's within the issue's 1e-9
relative. OMSimulator's fixed-step master is Jacobi at the annotation's
1 ms, like ours (measured with OMSimulator 3.0.0-114: ISE_h and ISE_ψ
within 2.1e-13 and 1.7e-13 relative).
"""
from __future__ import annotations

import csv
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from cosim_helpers import SCENARIOS, cli, fmu_dir_with, master_run

OMSIMULATOR = os.environ.get("OMSIMULATOR") or shutil.which("OMSimulator")
pytestmark = pytest.mark.skipif(
    not OMSIMULATOR or not Path(OMSIMULATOR).is_file(),
    reason="OMSimulator is not installed (build it from source, docs/IMPORTING.md; set $OMSIMULATOR)")

AGREEMENT = 1e-9


def ise(e: np.ndarray, h: float) -> float:
    return float(np.sum(0.5 * (e[1:] ** 2 + e[:-1] ** 2)) * h)


def column(header: list[str], rows: np.ndarray, suffix: str) -> np.ndarray:
    (k,) = [i for i, name in enumerate(header) if name.endswith(suffix)]
    return rows[:, k]


def test_omsimulator_runs_the_evaluation_archive_without_a_warning_and_agrees(fmu_path, ap_fmu_path, mn_fmu_path,
                                                                              tmp_path):
    fmus = fmu_dir_with(tmp_path / "fmus", fmu_path, ap_fmu_path, mn_fmu_path)
    ssp = tmp_path / "QuadrotorSystem.ssp"
    cli("ssp", "--fmu-dir", str(fmus), "--out", str(ssp))
    run = tmp_path / "run"
    run.mkdir()
    # --stopTime: OMSimulator's command line overrides the archive's
    # DefaultExperiment with its own default (1 s); --emitEvents=false: one
    # row per step instead of each time twice
    cmd = [OMSIMULATOR, "--stopTime=40", "--emitEvents=false", "--resultFile=out.csv", str(ssp)]
    proc = subprocess.run(cmd, cwd=run, capture_output=True, text=True, timeout=900)
    out = proc.stdout + proc.stderr
    print(out)
    assert proc.returncode == 0, out
    warnings = [line for line in out.splitlines() if line.lower().startswith(("warning", "error"))]
    assert warnings == [], "OMSimulator warned:\n" + "\n".join(warnings)
    with open(run / "out.csv") as f:
        r = csv.reader(f)
        header = next(r)
        rows = np.array([[float(x) for x in row] for row in r])
    t = rows[:, 0]
    keep = np.concatenate([[True], np.diff(t) > 0])  # t = 40 may be written twice
    t, rows = t[keep], rows[keep]
    assert len(t) == 40_001 and t[-1] == pytest.approx(40.0)
    h = 0.001
    alt = column(header, rows, ".plant.altitude")[1:]
    psi = column(header, rows, ".plant.psi")[1:]
    mine = (ise(alt - 50.0, h), ise(psi, h))
    names, _, m_rows = master_run(SCENARIOS / "evaluation.toml", fmus, tmp_path / "master.csv")
    master = (ise(m_rows[1:, names.index("plant.altitude")] - 50.0, h), ise(m_rows[1:, names.index("plant.psi")], h))
    rel = [abs(a - b) / abs(b) for a, b in zip(mine, master)]
    print(f"OMSimulator: ISE_h {mine[0]:.12g} (master {master[0]:.12g}, rel {rel[0]:.2e}), "
          f"ISE_psi {mine[1]:.12g} (master {master[1]:.12g}, rel {rel[1]:.2e})")
    assert max(rel) <= AGREEMENT, rel
