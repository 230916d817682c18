"""The evaluation manoeuvre from one self-contained SSP file in every SSP
tool installable here, against the project's master.

`quadrotor-fmu ssp` writes the plant, the autopilot and a Manoeuvre.fmu that
plays the scenario's φ_ref/θ_ref ramps (and the autopilot's attitude mode),
all connected: the archive is the whole flight, and each tool runs it
unchanged. The master flies the scenario file itself, its series evaluated
by the same function Manoeuvre.fmu uses (conventions::series). Compared: the
evaluation's ISE_h = ∫(h − h0)² dt and ISE_ψ = ∫ψ² dt (ψ_ref = 0), trapezoid
rule over the 40,000 communication points after t0 (the tools record after
each step), basic and enhanced autopilot.

* libcosim and Ecos step Jacobi, like the master: within 1e-9 relative (the
  issue's bound). What is left is round-off: Manoeuvre.fmu evaluates its
  schedule at t_k + h as the tool passes them (libcosim: integer
  nanoseconds; Ecos: t accumulated as t += h), the master its series at
  t0 + k h, an ulp apart on the ramps.
* fmpy's simulate_ssp steps Jacobi too, but (fmpy 0.3.32,
  fmpy/ssp/simulation.py) it ignores the components' parameter bindings
  (only a `parameter_set` argument is applied, by prefixed name; the test
  passes the archive's own bindings that way) and it exchanges no values at
  initialization: every connector starts at 0.0, so in the first step the
  plant gets rotor commands 0 and the autopilot mode 0 and zero
  measurements. That 1 ms of free fall is the difference, measured and
  bounded below; it is the tool's stepping, not the system's.
"""
from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from cosim_helpers import SCENARIOS, cli, example, fmu_dir_with, load_scenario, master_run

ISOLATED = pytest.mark.isolated
# The bound for tools that step like the master.
AGREEMENT = 1e-9
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
ENHANCED = ("autopilot.enhanced_altitude=true", "autopilot.enhanced_azimuth=true")


def ise(values: np.ndarray, h: float) -> float:
    return float(np.sum(0.5 * (values[1:] ** 2 + values[:-1] ** 2)) * h)


def metrics(altitude: np.ndarray, psi: np.ndarray, h: float) -> tuple[float, float]:
    """ISE_h and ISE_ψ over the samples after t0 (h0 = 50 m, ψ_ref = 0)."""
    return ise(altitude - 50.0, h), ise(psi, h)


@pytest.fixture(scope="module", params=["basic", "enhanced"])
def variant(request, fmu_path, ap_fmu_path, mn_fmu_path, tmp_path_factory):
    """(name, scenario dict, self-contained SSP, master's ISE_h and ISE_ψ)."""
    tmp = tmp_path_factory.mktemp(request.param)
    fmus = fmu_dir_with(tmp / "fmus", fmu_path, ap_fmu_path, mn_fmu_path)
    source = SCENARIOS / "evaluation.toml"
    text = source.read_text()
    if request.param == "enhanced":
        text = text.replace("enhanced_altitude = false", "enhanced_altitude = true")
        text = text.replace("enhanced_azimuth = false", "enhanced_azimuth = true")
        assert "= false" not in text.split("[connections]")[0].split("[[fmu]]", 2)[2]
    scenario_file = tmp / "evaluation.toml"
    scenario_file.write_text(text)
    ssp = tmp / "QuadrotorSystem.ssp"
    cli("ssp", str(scenario_file), "--fmu-dir", str(fmus), "--out", str(ssp))
    names, _, rows = master_run(scenario_file, fmus, tmp / "master.csv")
    s = load_scenario(scenario_file)
    after_t0 = rows[1:]
    m = metrics(after_t0[:, names.index("plant.altitude")], after_t0[:, names.index("plant.psi")], s["step"])
    print(f"{request.param}: master ISE_h {m[0]:.10g}, ISE_psi {m[1]:.10g}")
    return request.param, s, ssp, m


def _check(tool, name, mine, master, tol):
    rel = [abs(a - b) / abs(b) for a, b in zip(mine, master)]
    print(f"{tool} {name}: ISE_h {mine[0]:.10g} (master {master[0]:.10g}, rel {rel[0]:.2e}), "
          f"ISE_psi {mine[1]:.10g} (master {master[1]:.10g}, rel {rel[1]:.2e})")
    assert max(rel) <= tol, f"{tool} {name}: relative differences {rel} exceed {tol}"


@ISOLATED
def test_libcosim_runs_the_self_contained_archive_and_agrees(variant):
    name, s, ssp, master = variant
    mod = example("libcosim_cosim")
    assert mod.plays_its_series(ssp)
    cols, _, rows = mod.run(ssp, s)
    assert len(rows) == 40_000
    mine = metrics(rows[:, cols.index("plant.altitude")], rows[:, cols.index("plant.psi")], s["step"])
    _check("libcosim", name, mine, master, AGREEMENT)


@ISOLATED
def test_ecos_runs_the_self_contained_archive_and_agrees(variant):
    name, s, ssp, master = variant
    cols, _, rows = example("ecos_cosim").run(ssp, s)
    assert len(rows) == 40_000
    mine = metrics(rows[:, cols.index("plant.altitude")], rows[:, cols.index("plant.psi")], s["step"])
    _check("ecos", name, mine, master, AGREEMENT)


def archive_bindings(ssp: Path):
    """The components' initialValues as one fmpy ParameterSet with the
    names simulate_ssp matches (component.variable), typed."""
    from fmpy.ssp.ssd import Parameter, ParameterSet

    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    params = []
    for comp in root.iterfind(".//ssd:Component", NS):
        for p in comp.iterfind(".//ssv:Parameter", NS):
            (typed,) = list(p)
            kind = etree.QName(typed).localname
            raw = typed.get("value")
            value = {"Real": float, "Integer": int, "Boolean": lambda v: v == "true"}.get(kind, str)(raw)
            params.append(Parameter(name=f"{comp.get('name')}.{p.get('name')}", type=kind, value=value))
    return ParameterSet(name="initialValues", parameters=params)


def fmpy_simulate_ssp(ssp: Path, s: dict, start_from_the_fmus: bool):
    """fmpy's simulate_ssp on the archive, with its bindings as the
    parameter_set. With `start_from_the_fmus`, fmpy's one departure from
    the master is undone: after each FMU is instantiated and initialized,
    its connectors take the FMU's values (outputs: the initial outputs;
    inputs: the start values, which the archive sets to the system's
    consistent initial point) instead of 0.0."""
    import fmpy.ssp.simulation as sim

    original = sim.instantiate_fmu

    def instantiate_and_read(component, *args, **kwargs):
        original(component, *args, **kwargs)
        for c in component.connectors:
            if c.kind in ("input", "output"):
                c.value = sim.get_value(component, c.name)

    if start_from_the_fmus:
        sim.instantiate_fmu = instantiate_and_read
    try:
        result = sim.simulate_ssp(str(ssp), stop_time=s["duration"], step_size=s["step"],
                                  parameter_set=archive_bindings(ssp))
    finally:
        sim.instantiate_fmu = original
    # `while time < stop_time: ... time += step_size`: the accumulated clock
    # stays an ulp short of 40 s and one step more is taken
    assert len(result) in (40_000, 40_001)
    result = result[:40_000]
    return metrics(result["plant.altitude"], result["plant.psi"], s["step"])


def test_fmpy_simulate_ssp_agrees_once_its_connectors_start_from_the_fmus(variant):
    """The explanation of fmpy's difference, checked: with its connectors
    starting from the FMUs' values, fmpy's simulate_ssp is the master's
    Jacobi scheme and agrees within the issue's bound."""
    name, s, ssp, master = variant
    _check("fmpy (connectors from the FMUs)", name, fmpy_simulate_ssp(ssp, s, True), master, AGREEMENT)


@pytest.mark.xfail(strict=True, reason=(
    "fmpy 0.3.32's simulate_ssp starts every connector at 0.0 and exchanges no values at initialization: in the "
    "first 1 ms step the autopilot measures altitude 0 (hold 50 m), the plant gets the commands of that sample; the "
    "derivative and integrator kicks saturate the rotors at omega_min and the vehicle sinks for seconds. Measured "
    "(basic): ISE_h 72971 m2 s against the master's 2.797 (2.6e4 relative), ISE_psi 0.0745 against 0.0681 "
    "(9.5 %). The test above shows this is the whole difference."))
def test_fmpy_simulate_ssp_as_shipped_agrees(variant):
    name, s, ssp, master = variant
    if name != "basic":
        pytest.xfail("measured on the basic autopilot only (25 s per run)")
    _check("fmpy (as shipped)", name, fmpy_simulate_ssp(ssp, s, False), master, AGREEMENT)
