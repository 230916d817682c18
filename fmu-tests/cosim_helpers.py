"""Helpers of the co-simulation tests (test_master_agreement.py,
test_examples_cosim.py, test_master_flights.py): the project's master through
the `quadrotor-fmu` command line, the example scripts as modules, CSV
reading."""
from __future__ import annotations

import csv
import importlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
EXAMPLES = REPO / "examples"
SCENARIOS = EXAMPLES / "scenarios"
TEST_SCENARIOS = Path(__file__).resolve().parent / "scenarios"


def fmu_dir_with(tmp: Path, *fmus: Path) -> Path:
    """A directory holding the given FMUs under their own names (scenario
    files name them relative to the FMU directory)."""
    tmp.mkdir(parents=True, exist_ok=True)
    for f in fmus:
        if not (tmp / f.name).exists():
            shutil.copyfile(f, tmp / f.name)
    return tmp


def xtask(*args: str, timeout: float = 600) -> str:
    """`cargo xtask ARGS` in the repository (the demo, which packages)."""
    cmd = [os.environ.get("CARGO", "cargo"), "xtask", *args]
    proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, f"{' '.join(cmd)} exited {proc.returncode}:\n{proc.stdout}{proc.stderr}"
    return proc.stdout


def cli_binary() -> Path:
    """The `quadrotor-fmu` binary: $QUADROTOR_FMU_CLI (`cargo xtask test`
    sets it), else built here (`cargo build -p quadrotor-fmu`, a no-op when
    it is current)."""
    given = os.environ.get("QUADROTOR_FMU_CLI")
    if given:
        return Path(given)
    subprocess.run([os.environ.get("CARGO", "cargo"), "build", "--quiet", "--package", "quadrotor-fmu"],
                   cwd=REPO, check=True, timeout=900)
    path = REPO / "target" / "debug" / "quadrotor-fmu"
    assert path.is_file(), path
    return path


def cli(*args: str, timeout: float = 600) -> str:
    """`quadrotor-fmu ARGS` in the repository (the master, SSP building,
    the replay page)."""
    cmd = [str(cli_binary()), *args]
    proc = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, f"{' '.join(cmd)} exited {proc.returncode}:\n{proc.stdout}{proc.stderr}"
    return proc.stdout


def master_run(scenario: Path, fmu_dir: Path, csv_path: Path, *sets: str):
    """The project's master on a scenario: (names, times, rows) at every
    communication point, t0 included (whatever the file's csv_interval)."""
    step = load_scenario(scenario)["step"]
    args = ["cosim", str(scenario), "--fmu-dir", str(fmu_dir), "--csv", str(csv_path), "--csv-interval", repr(step)]
    for s in sets:
        args += ["--set", s]
    cli(*args)
    return read_csv(csv_path)


def read_csv(path: Path):
    with open(path) as f:
        r = csv.reader(f)
        header = next(r)
        data = np.array([[float(x) for x in row] for row in r])
    return header[1:], data[:, 0], data[:, 1:]


def example(name: str):
    """Import examples/<name>.py as a module."""
    if str(EXAMPLES) not in sys.path:
        sys.path.insert(0, str(EXAMPLES))
    return importlib.import_module(name)


def load_scenario(path: Path) -> dict:
    import tomllib
    with open(path, "rb") as f:
        return tomllib.load(f)
