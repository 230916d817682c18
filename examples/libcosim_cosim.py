"""The evaluation manoeuvre in libcosim (Open Simulation Platform), through
libcosimpy, from the SSP archive of the two FMUs.

    python3 -m venv venv && venv/bin/pip install libcosimpy==0.0.6 numpy==2.4.6   # once
    cargo xtask package && quadrotor-fmu ssp   # target/fmu/QuadrotorSystem.ssp
    venv/bin/python examples/libcosim_cosim.py [--ssp FILE.ssp]
        [--scenario examples/scenarios/evaluation.toml] [--csv FILE]
        [--set instance.variable=VALUE ...]

libcosim loads the archive as is: the components, the connections and the
parameter set `initialValues` come from SystemStructure.ssd. The archive
`quadrotor-fmu ssp` writes plays the scenario's operator inputs (the phi_ref /
theta_ref ramps of the evaluation) itself, from a Manoeuvre.fmu component,
and this script only records. From an archive written with
`--series-outside` (SSP 1.0 alone has no time series) it drives them: before
every step it sets each input to its value at the step's start t_k through
libcosim's override manipulator, which applies it as that step's input. `--set` gives
initial values that override the parameter set (e.g. the enhanced
autopilot: --set autopilot.enhanced_altitude=true --set
autopilot.enhanced_azimuth=true).

libcosim steps like the project's master (Jacobi: every slave steps from
t_k with the others' outputs at t_k), so the trajectories agree. Its clock is
integer nanoseconds: each step's size reaches the FMU as t_{k+1} - t_k
converted to seconds, which may differ from the scenario's step by an ulp,
so the agreement is to round-off (about 1e-14 on the states), not to the bit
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
    outputs; returns (names, times, rows), one row after every step (the
    master's recording without its t0 row: libcosim initializes inside the
    first step call)."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    h = float(scenario["step"])
    n = round(scenario["duration"] / h)
    h_ns = round(h * 1e9)
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=h_ns)
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    variables = {name: {v.name.decode(): v for v in ex.slave_variables(i)} for name, i in index.items()}

    def lookup(target: str):
        inst, name = target.split(".", 1)
        try:
            return index[inst], variables[inst][name]
        except KeyError:
            raise KeyError(f"the SSP has no {target}") from None

    for target, value in (overrides or {}).items():
        i, v = lookup(target)
        if v.type == CosimVariableType.REAL.value:
            ok = ex.real_initial_value(i, v.reference, float(value))
        elif v.type == CosimVariableType.INTEGER.value:
            ok = ex.integer_initial_value(i, v.reference, int(value))
        elif v.type == CosimVariableType.BOOLEAN.value:
            ok = ex.boolean_initial_value(i, v.reference, bool(value))
        else:
            ok = ex.string_initial_value(i, v.reference, str(value))
        assert ok, f"libcosim refused the initial value {target} = {value}"

    manipulator = CosimManipulator.create_override()
    assert ex.add_manipulator(manipulator=manipulator)
    drivers = []
    for s in [] if plays_its_series(ssp) else scenario.get("input", []):
        i, v = lookup(s["variable"])
        if v.type != CosimVariableType.REAL.value:
            raise TypeError(f"{s['variable']}: this example drives Real inputs only")
        drivers.append((i, v.reference, s["points"]))
    columns = scenario.get("output", {}).get("variables", [])
    record = [lookup(c) for c in columns]
    observer = CosimObserver.create_last_value()
    assert ex.add_observer(observer=observer)

    def sample():
        return [observer.last_real_values(slave_index=i, variable_references=[v.reference])[0] for i, v in record]

    times, rows = [], []
    for k in range(n):
        t = k * h
        for i, vr, points in drivers:
            assert manipulator.slave_real_values(i, [vr], [evaluate(points, t)])
        assert ex.step(step_count=1), f"libcosim failed at step {k}"
        times.append((k + 1) * h)
        rows.append(sample())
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
    last = dict(zip(names, rows[-1]))
    print(f"libcosim: {len(times)} steps to t = {times[-1]:g} s; last values:")
    for name, value in last.items():
        print(f"  {name:32} {value: .6g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
