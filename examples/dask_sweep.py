"""Fly a sweep (examples/sweeps/*.toml) on a dask.distributed cluster.

Each task flies one chunk of runs through the project's co-simulation
master as its command-line binary — `quadrotor-fmu sweep SWEEP.toml --runs
a..b --csv - --jobs 1 --quiet`, the same code as `quadrotor-fmu sweep` on
one machine — and returns its CSV lines; the driver puts the chunks back in run
order under one header. A run's values depend only on (seed, run index)
(crates/cosim/src/sweep/rng.rs), so the table equals the one-machine sweep's
CSV line for line, whatever the chunking and the workers.

    python3 -m venv venv && venv/bin/pip install "dask[distributed]==2026.11.0"   # on every host
    venv/bin/python examples/dask_sweep.py examples/sweeps/monte_carlo_mass_gains.toml \\
        --scheduler tcp://scheduler-host:8786 --out target/sweep/mc_dask.csv

Without --scheduler it starts a LocalCluster (--workers processes, one
thread each). Every worker runs the binary and reads the sweep file, its
scenario and the FMUs at the paths given here (--cli, --fmu-dir, the sweep
file): the same layout on every machine (a shared filesystem, or the same
checkout and `cargo xtask package` on each). Quadrotor.fmu carries its load
map in its resources/, so the FMUs are all a worker needs besides the
binary (`cargo install --path crates/cli` puts it on the PATH); the
binary needs no Rust toolchain to run.
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
DEFAULT_CLI = "quadrotor-fmu"
DEFAULT_FMU_DIR = REPO / "target" / "fmu"


def master_command(cli: str, sweep: str, fmu_dir: str, duration: float | None, *extra: str) -> list[str]:
    cmd = [cli, "sweep", sweep, "--fmu-dir", fmu_dir, "--quiet", *extra]
    if duration is not None:
        cmd += ["--duration", repr(duration)]
    return cmd


def count_runs(cli: str, sweep: str, fmu_dir: str, duration: float | None = None) -> int:
    """The number of runs of the whole sweep (asked of the master, which
    owns the sweep file's rules)."""
    out = subprocess.run(master_command(cli, sweep, fmu_dir, duration, "--count"),
                         capture_output=True, text=True, check=True)
    return int(out.stdout.strip())


def fly_chunk(cli: str, sweep: str, fmu_dir: str, start: int, stop: int,
              duration: float | None = None) -> tuple[str, list[str]]:
    """Runs start..stop on this worker: (CSV header, data lines). A failed
    run is a data line with status `failed` (the master never aborts the
    sweep for one); a failure of the binary itself raises."""
    cmd = master_command(cli, sweep, fmu_dir, duration, "--runs", f"{start}..{stop}", "--csv", "-", "--jobs", "1")
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {proc.returncode} on {os.uname().nodename}:\n{proc.stderr}")
    lines = proc.stdout.splitlines()
    return lines[0], lines[1:]


def chunks(total: int, size: int) -> list[tuple[int, int]]:
    return [(a, min(a + size, total)) for a in range(0, total, size)]


def dask_sweep(client, sweep: str, cli: str = DEFAULT_CLI, fmu_dir: str = str(DEFAULT_FMU_DIR),
               chunk: int = 10, duration: float | None = None) -> str:
    """The sweep's whole CSV text, flown in chunks of `chunk` runs on the
    workers of `client` (a dask.distributed.Client)."""
    total = count_runs(cli, sweep, fmu_dir, duration)
    parts = chunks(total, chunk)
    # pure=False: every chunk is its own task, never deduplicated
    futures = [client.submit(fly_chunk, cli, sweep, fmu_dir, a, b, duration, pure=False) for a, b in parts]
    results = client.gather(futures)  # in submission order: run order
    headers = {h for h, _ in results}
    if len(headers) != 1:
        raise RuntimeError(f"the workers disagree on the header: {headers}")
    lines = [headers.pop()]
    for (a, b), (_, rows) in zip(parts, results):
        if len(rows) != b - a:
            raise RuntimeError(f"chunk {a}..{b} returned {len(rows)} rows")
        lines.extend(rows)
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("sweep", help="the sweep file (a path valid on the workers)")
    p.add_argument("--scheduler", help="address of a running dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (no --scheduler)")
    p.add_argument("--chunk", type=int, default=10, help="runs per task")
    p.add_argument("--cli", default=DEFAULT_CLI,
                   help="the quadrotor-fmu binary on the workers (default: the one on the PATH)")
    p.add_argument("--fmu-dir", default=str(DEFAULT_FMU_DIR), help="the packaged FMUs on the workers")
    p.add_argument("--duration", type=float, help="override the scenario's duration [s]")
    p.add_argument("--out", help="the CSV file (default: stdout)")
    args = p.parse_args(argv)

    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        client = Client(args.scheduler)
        cluster = None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True)
        client = Client(cluster)
    try:
        text = dask_sweep(client, str(Path(args.sweep).resolve()) if not args.scheduler else args.sweep,
                          cli=args.cli, fmu_dir=args.fmu_dir, chunk=args.chunk, duration=args.duration)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    if args.out:
        Path(args.out).write_text(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
