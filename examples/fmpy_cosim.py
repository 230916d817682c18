"""Co-simulation of Quadrotor.fmu and Autopilot.fmu with fmpy's FMU2Slave.

    python3 -m venv venv && venv/bin/pip install fmpy==0.3.32 matplotlib==3.11.2   # once
    cargo xtask package                                                            # target/fmu/*.fmu
    venv/bin/python examples/fmpy_cosim.py
        # the evaluation manoeuvre (docs/ARCHITECTURE.md §6), basic and enhanced
        # autopilot: table on stdout, figures in target/fmpy_cosim/
    venv/bin/python examples/fmpy_cosim.py SCENARIO.toml [--fmu-dir DIR]
        [--csv FILE] [--set instance.variable=VALUE ...]
        # any scenario file of examples/scenarios/, one run, a CSV

It reads the same scenario files as `cargo xtask demo` and makes the same
FMI calls in the same order as the project's master (crates/cosim/src/system.rs),
so the two agree to the last bit (fmu-tests/test_master_agreement.py):

  initialization, slave by slave in the file's order: fmi2SetupExperiment(t0,
  stop), fmi2EnterInitializationMode, the [fmu.start] values, the input
  series' values at t0; then N transfers through the connections in
  initialization mode (N = number of slaves, as libcosim does); then
  fmi2ExitInitializationMode on every slave;
  each step k, t_k = t0 + k*h (from the step index, never accumulated):
  1. the operator input series at t_k,
  2. every connected output read (slave by slave), then every connected
     input written: the values at t_k (Jacobi: nobody sees another slave's
     output of the same step),
  3. fmi2DoStep(t_k, h) on every slave in order.

Input series: Reals linear between the points, Integers and Booleans hold
the last point at or before t; two points at the same t make a jump (the
later one counts at that instant).
"""
from __future__ import annotations

import argparse
import bisect
import math
import shutil
import sys
import tempfile
import tomllib
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO = Path(__file__).resolve().parents[1]
SCENARIOS = REPO / "examples" / "scenarios"


def load_scenario(path) -> dict:
    with open(path, "rb") as f:
        return tomllib.load(f)


def evaluate(points, t: float, linear: bool) -> float:
    """A series at t (the master's `scenario::evaluate`, same arithmetic)."""
    after = bisect.bisect_right([p[0] for p in points], t)
    if after == 0:
        return float(points[0][1])
    t0, v0 = points[after - 1]
    if after == len(points) or not linear:
        return float(v0)
    t1, v1 = points[after]
    return v0 + (v1 - v0) * (t - t0) / (t1 - t0)


class Instance:
    """One FMU2Slave addressed by variable names."""

    def __init__(self, name: str, md, unzipdir: str):
        self.name, self.md = name, md
        self.vars = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(loggingOn=False)

    def var(self, name: str):
        try:
            return self.vars[name]
        except KeyError:
            raise KeyError(f"instance '{self.name}' has no variable named '{name}'") from None

    def set(self, name: str, value):
        v = self.var(name)
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            self.fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            self.fmu.setString([v.valueReference], [str(value)])


def run(scenario: dict, fmu_dir: Path, workdir: Path | None = None):
    """Fly `scenario`; returns (column names, times, values[n_points, n_columns])."""
    own_tmp = workdir is None
    workdir = Path(tempfile.mkdtemp(prefix="fmpy_cosim_")) if own_tmp else workdir
    try:
        return _run(scenario, Path(fmu_dir), workdir)
    finally:
        if own_tmp:
            shutil.rmtree(workdir, ignore_errors=True)


def _run(scenario: dict, fmu_dir: Path, workdir: Path):
    if scenario.get("algorithm", "jacobi") != "jacobi":
        raise NotImplementedError(f"algorithm = {scenario['algorithm']!r}: this example steps Jacobi only")
    t0 = float(scenario.get("start_time", 0.0))
    h = float(scenario["step"])
    n = round(scenario["duration"] / h)
    extracted = {}
    insts: dict[str, Instance] = {}
    for entry in scenario["fmu"]:
        path = Path(entry["file"])
        path = path if path.is_absolute() else fmu_dir / path
        if path not in extracted:
            extracted[path] = (read_model_description(str(path)),
                               extract(str(path), str(workdir / f"{len(extracted)}_{path.stem}")))
        md, unzipdir = extracted[path]
        insts[entry["instance"]] = Instance(entry["instance"], md, unzipdir)
    order = list(insts.values())

    # connections: (from instance, from vr, to instance, to vr), Reals only here
    conns = []
    for a, b in scenario.get("connections", {}).get("by_name", []):
        for v in insts[a].md.modelVariables:
            w = insts[b].vars.get(v.name)
            if v.causality == "output" and w is not None and w.causality == "input":
                conns.append((a, v.name, b, v.name))
    for c in scenario.get("connections", {}).get("explicit", []):
        (a, x), (b, y) = c["from"].split(".", 1), c["to"].split(".", 1)
        conns.append((a, x, b, y))
    for a, x, b, y in conns:
        if insts[a].var(x).type != "Real" or insts[b].var(y).type != "Real":
            raise TypeError(f"{a}.{x} -> {b}.{y}: this example connects Reals only")
    reads = [(i, [i.var(x).valueReference for (a, x, _, _) in conns if a == i.name]) for i in order]
    reads = [(i, vrs) for i, vrs in reads if vrs]
    position = {}
    for i, vrs in reads:
        for vr in vrs:
            position[(i.name, vr)] = len(position)
    writes = []
    for i in order:
        mine = [(i.var(y).valueReference, position[(a, insts[a].var(x).valueReference)])
                for (a, x, b, y) in conns if b == i.name]
        if mine:
            writes.append((i, [vr for vr, _ in mine], [p for _, p in mine]))

    drivers = []
    for s in scenario.get("input", []):
        inst, name = s["variable"].split(".", 1)
        v = insts[inst].var(name)
        drivers.append((insts[inst], v, s["points"], v.type == "Real"))

    columns = scenario.get("output", {}).get("variables", [])
    record = []
    for c in columns:
        inst, name = c.split(".", 1)
        record.append((insts[inst], insts[inst].var(name)))

    for i in order:
        i.fmu.setupExperiment(startTime=t0, stopTime=t0 + n * h)
        i.fmu.enterInitializationMode()
        entry = next(e for e in scenario["fmu"] if e["instance"] == i.name)
        for name, value in entry.get("start", {}).items():
            i.set(name, value)
        for inst, v, points, linear in drivers:
            if inst is i:
                i.set(v.name, evaluate(points, t0, linear))
    buffer = [0.0] * len(position)

    def transfer():
        offset = 0
        for i, vrs in reads:
            buffer[offset:offset + len(vrs)] = i.fmu.getReal(vrs)
            offset += len(vrs)
        for i, vrs, idx in writes:
            i.fmu.setReal(vrs, [buffer[p] for p in idx])

    for _ in order:
        transfer()
    for i in order:
        i.fmu.exitInitializationMode()

    def sample():
        row = []
        for inst, v in record:
            if v.type == "Real":
                row.append(inst.fmu.getReal([v.valueReference])[0])
            elif v.type == "Boolean":
                row.append(float(inst.fmu.getBoolean([v.valueReference])[0]))
            else:
                row.append(float(inst.fmu.getInteger([v.valueReference])[0]))
        return row

    times = [t0]
    rows = [sample()]
    for k in range(n):
        t = t0 + k * h
        for inst, v, points, linear in drivers:
            inst.set(v.name, evaluate(points, t, linear))
        transfer()
        for i in order:
            i.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        times.append(t0 + (k + 1) * h)
        rows.append(sample())
    for i in order:
        i.fmu.terminate()
        i.fmu.freeInstance()
    return columns, np.array(times), np.array(rows)


def write_csv(path: Path, names, times, rows):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as f:
        f.write(",".join(["time", *names]) + "\n")
        for t, row in zip(times, rows):
            f.write(",".join(repr(float(x)) for x in (t, *row)) + "\n")


def wrap(a):
    return a - 2 * np.pi * np.floor((a + np.pi) / (2 * np.pi))


def metrics(names, times, rows) -> dict:
    """The demo's figures of merit (crates/cli/src/demo.rs), trapezoid ISEs."""
    c = {n: rows[:, j] for j, n in enumerate(names)}
    h = c["plant.altitude"]
    eh = h - h[0]
    epsi = wrap(c["plant.psi"] - c["autopilot.psi_ref"])

    def ise(e):
        return float(np.sum(0.5 * (e[:-1] ** 2 + e[1:] ** 2) * np.diff(times)))

    return {
        "peak_speed": float(np.max(np.hypot(c["plant.v_n"], c["plant.v_e"]))),
        "peak_inclination": float(np.max(np.abs(c["plant.inclination"]))),
        "ise_altitude": ise(eh),
        "ise_azimuth": ise(epsi),
        "altitude_loss": float(h[0] - np.min(h)),
    }


def with_overrides(scenario: dict, overrides: dict) -> dict:
    """A copy of `scenario` with {instance: {variable: value}} start values."""
    s = {**scenario, "fmu": [dict(e, start=dict(e.get("start", {}))) for e in scenario["fmu"]]}
    for e in s["fmu"]:
        e["start"].update(overrides.get(e["instance"], {}))
    return s


def evaluation(fmu_dir: Path, out: Path):
    """Basic and enhanced autopilot on the evaluation manoeuvre; figures."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    base = load_scenario(SCENARIOS / "evaluation.toml")
    results = {}
    for label, on in (("basic", False), ("enhanced", True)):
        s = with_overrides(base, {"autopilot": {"enhanced_altitude": on, "enhanced_azimuth": on}})
        results[label] = run(s, fmu_dir)
        names, times, rows = results[label]
        write_csv(out / f"evaluation_{label}_loadmap.csv", names, times, rows)
    m = {k: metrics(*v) for k, v in results.items()}
    print(f"{'':28} {'basic':>12} {'enhanced':>12} {'ratio':>8}")
    for key, unit, scale in (("peak_speed", "m/s", 1), ("peak_inclination", "deg", 180 / math.pi),
                             ("ise_altitude", "m2.s", 1), ("ise_azimuth", "rad2.s", 1)):
        b, e = m["basic"][key] * scale, m["enhanced"][key] * scale
        print(f"{key + ' [' + unit + ']':28} {b:12.4f} {e:12.4f} {e / b if b else float('nan'):8.3f}")
    figures = [("fig15_roll", "Roll angle", "plant.phi", True), ("fig16_pitch", "Pitch angle", "plant.theta", True),
               ("fig17_horizontal_speed", "Horizontal speed [m/s]", None, False),
               ("fig18_inclination", "Inclination angle", "plant.inclination", True),
               ("fig19_altitude", "Altitude [m]", "plant.altitude", False),
               ("fig20_azimuth", "Azimuth angle", "plant.psi", True)]
    for stem, title, col, degrees in figures:
        fig, ax = plt.subplots(figsize=(10, 5.6))
        for label, (names, times, rows) in results.items():
            c = {n: rows[:, j] for j, n in enumerate(names)}
            y = np.hypot(c["plant.v_n"], c["plant.v_e"]) if col is None else c[col]
            ax.plot(times, np.degrees(y) if degrees else y, label=label)
        ax.set_xlabel("time t [s]")
        ax.set_ylabel(title + (" [deg]" if degrees else ""))
        ax.set_title(f"{title.split(' [')[0]} for basic and enhanced autopilot")
        ax.grid(True)
        ax.legend()
        fig.savefig(out / f"{stem}.png", dpi=100)
        plt.close(fig)
    print(f"wrote CSVs and figures to {out}")
    return m


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", nargs="?", help="a scenario file (default: the evaluation manoeuvre, both autopilots)")
    p.add_argument("--fmu-dir", default=str(REPO / "target" / "fmu"))
    p.add_argument("--csv", help="where to write the recording of SCENARIO")
    p.add_argument("--out", default=str(REPO / "target" / "fmpy_cosim"), help="output directory of the evaluation")
    p.add_argument("--set", action="append", default=[], metavar="INSTANCE.VARIABLE=VALUE")
    a = p.parse_args(argv)
    fmu_dir = Path(a.fmu_dir)
    if a.scenario is None:
        out = Path(a.out)
        out.mkdir(parents=True, exist_ok=True)
        evaluation(fmu_dir, out)
        return 0
    scenario = load_scenario(a.scenario)
    overrides: dict = {}
    for s in a.set:
        target, value = s.split("=", 1)
        inst, name = target.split(".", 1)
        overrides.setdefault(inst, {})[name] = tomllib.loads(f"v = {value}")["v"]
    names, times, rows = run(with_overrides(scenario, overrides), fmu_dir)
    csv = Path(a.csv) if a.csv else REPO / "target" / "fmpy_cosim" / f"{scenario['name']}.csv"
    write_csv(csv, names, times, rows)
    print(f"{scenario['name']}: {len(times) - 1} steps, wrote {csv}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
