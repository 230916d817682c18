"""examples/dask_sweep.py: a sweep flown on a dask.distributed LocalCluster
of two worker processes, in chunks, equals the one-machine sweep
(`quadrotor-fmu sweep`, two threads) line for line.

The sweep is a small Monte Carlo of the evaluation manoeuvre (5 runs,
mass ±10 %, kp_phi ±20 %) shortened to 1 s: what is tested is that the
distributed run gathers the same table, not the flight."""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

from cosim_helpers import SCENARIOS, cli_binary, example, fmu_dir_with

SWEEP = f"""
name = "dask_test"
scenario = "{(SCENARIOS / 'evaluation.toml').as_posix()}"
seed = 4242
runs = 5
[[parameter]]
variable = "plant.mass"
uniform_relative = 0.10
[[parameter]]
variable = "autopilot.kp_phi"
uniform_relative = 0.20
"""


def test_dask_sweep_equals_the_single_machine_sweep(tmp_path, fmu_path, ap_fmu_path):
    from dask.distributed import Client, LocalCluster

    sweep = tmp_path / "dask_test.toml"
    sweep.write_text(SWEEP)
    fmu_dir = fmu_dir_with(tmp_path / "fmus", fmu_path, ap_fmu_path)
    binary = cli_binary()
    single = tmp_path / "single.csv"
    subprocess.run([str(binary), "sweep", str(sweep), "--fmu-dir", str(fmu_dir), "--duration", "1",
                    "--jobs", "2", "--quiet", "--csv", str(single), "--out", str(tmp_path)],
                   check=True, timeout=300)
    dask_sweep = example("dask_sweep")
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        text = dask_sweep.dask_sweep(client, str(sweep), cli=str(binary), fmu_dir=str(fmu_dir), chunk=2,
                                     duration=1.0)
    want = single.read_text().splitlines()
    got = text.splitlines()
    assert len(want) == 6, want  # header + 5 runs
    assert got[0] == want[0]
    for i, (g, w) in enumerate(zip(got, want)):
        assert g == w, f"line {i}: dask {g!r} != single machine {w!r}"
    assert len(got) == len(want)
    assert all(line.split(",")[3] == "ok" for line in got[1:]), got
