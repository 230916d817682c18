"""The evaluation manoeuvre in Ecos, through ecospy, from the SSP archive of
the two FMUs.

    apt-get install libtbb12                   # ecospy's libecosc.so links libtbb.so.12
    python3 -m venv venv && venv/bin/pip install ecospy==0.7.2 numpy==2.4.6   # once
    cargo xtask package && quadrotor-fmu ssp   # target/fmu/QuadrotorSystem.ssp
    venv/bin/python examples/ecos_cosim.py [--ssp FILE.ssp]
        [--scenario examples/scenarios/evaluation.toml] [--csv FILE]
        [--set instance.variable=VALUE ...]

Ecos loads the archive as is and initializes with its parameter set
`initialValues`. The archive `quadrotor-fmu ssp` writes plays the scenario's
operator inputs from a Manoeuvre.fmu component, and this script only
records. From an archive written with `--series-outside` (SSP 1.0 alone has
no time series) it drives them: before every step each input is set
(`set_real`) to its value at the step's start t_k. `--set` values are set
right after initialization, so they can be inputs and tunable parameters
only (FMI 2.0 forbids changing a fixed parameter then); the autopilot's
switches are tunable (docs/ARCHITECTURE.md §5), so the enhanced autopilot is
--set autopilot.enhanced_altitude=true --set autopilot.enhanced_azimuth=true.

Ecos steps like the project's master (Jacobi, inputs at t_k), with t_k
accumulated as t += h; the FMUs accept the drift (well below their 1e-9 s
tolerance) and the trajectories agree with the master's to the bit
(fmu-tests/test_master_agreement.py).
"""
from __future__ import annotations

import argparse
import bisect
import sys
import tomllib
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]


def evaluate(points, t: float, linear: bool = True) -> float:
    """A series at t, as the master computes it (crates/cosim/src/scenario.rs)."""
    after = bisect.bisect_right([p[0] for p in points], t)
    if after == 0:
        return float(points[0][1])
    t0, v0 = points[after - 1]
    if after == len(points) or not linear:
        return float(v0)
    t1, v1 = points[after]
    return v0 + (v1 - v0) * (t - t0) / (t1 - t0)


def plays_its_series(ssp: Path) -> bool:
    """Does the archive carry its input series (Manoeuvre.fmu components, as
    `quadrotor-fmu ssp` writes by default)? Then there is nothing to drive."""
    import xml.etree.ElementTree as ET
    import zipfile

    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    return any(c.get("name", "").startswith("manoeuvre") for c in root.iterfind(".//ssd:Component", ns))


def run(ssp: Path, scenario: dict, overrides: dict | None = None):
    """Fly the archive with the scenario's step, duration, series and
    outputs; returns (names, times, rows), one row after every step."""
    from ecospy import EcosLib, EcosSimulation

    EcosLib.set_log_level("warn")
    h = float(scenario["step"])
    n = round(scenario["duration"] / h)
    ident = lambda target: target.replace(".", "::", 1)  # noqa: E731 - Ecos names are instance::variable
    columns = scenario.get("output", {}).get("variables", [])
    drivers = [] if plays_its_series(ssp) else [(ident(s["variable"]), s["points"]) for s in scenario.get("input", [])]
    with EcosSimulation(ssp_path=str(ssp), step_size=h) as sim:
        assert sim.init(parameter_set="initialValues"), EcosLib.get_last_error()
        for target, value in (overrides or {}).items():
            setter = {bool: sim.set_bool, int: sim.set_integer, float: sim.set_real}.get(type(value), sim.set_string)
            setter(ident(target), value)
        times, rows = [], []
        for k in range(n):
            t = k * h
            for name, points in drivers:
                sim.set_real(name, evaluate(points, t))
            sim.step(1)
            times.append((k + 1) * h)
            rows.append([sim.get_real(ident(c)) for c in columns])
        sim.terminate()
    return columns, np.array(times), np.array(rows)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--ssp", default=str(REPO / "target" / "fmu" / "QuadrotorSystem.ssp"))
    p.add_argument("--scenario", default=str(REPO / "examples" / "scenarios" / "evaluation.toml"))
    p.add_argument("--csv", help="write the recording here")
    p.add_argument("--set", action="append", default=[], metavar="INSTANCE.VARIABLE=VALUE")
    a = p.parse_args(argv)
    with open(a.scenario, "rb") as f:
        scenario = tomllib.load(f)
    overrides = {}
    for s in a.set:
        target, value = s.split("=", 1)
        overrides[target] = tomllib.loads(f"v = {value}")["v"]
    names, times, rows = run(Path(a.ssp), scenario, overrides)
    if a.csv:
        Path(a.csv).parent.mkdir(parents=True, exist_ok=True)
        with open(a.csv, "w") as f:
            f.write(",".join(["time", *names]) + "\n")
            for t, row in zip(times, rows):
                f.write(",".join(repr(float(x)) for x in (t, *row)) + "\n")
    print(f"ecos: {len(times)} steps to t = {times[-1]:g} s; last values:")
    for name, value in zip(names, rows[-1]):
        print(f"  {name:32} {value: .6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
