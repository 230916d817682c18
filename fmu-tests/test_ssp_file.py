"""The SystemStructure.ssd that `quadrotor-fmu ssp` writes, read as a file:
valid against the SSP 1.0 schema (the XSDs fmpy ships), and carrying the
OpenModelica vendor annotation OMSimulator needs to know the system's type
(without it: "Unable to add System"), at the scenario's communication step.
The archives themselves fly in fmpy, libcosim and Ecos in
test_master_agreement.py and test_examples_cosim.py."""
import zipfile
from pathlib import Path

import fmpy
import pytest
from lxml import etree

from cosim_helpers import SCENARIOS, cli, fmu_dir_with, load_scenario

SCHEMA = Path(fmpy.__file__).resolve().parent / "ssp" / "schema" / "SystemStructureDescription.xsd"
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
}


ALL_SCENARIOS = sorted(p.name for p in SCENARIOS.glob("*.toml"))


@pytest.mark.parametrize("flags", [[], ["--series-outside"]], ids=["manoeuvre", "series-outside"])
@pytest.mark.parametrize("scenario", ALL_SCENARIOS)
def test_the_ssd_is_valid_ssp_1_0_with_the_omsimulator_annotation(scenario, flags, fmu_path, ap_fmu_path,
                                                                   mn_fmu_path, wind_fmu_path, tmp_path):
    # Wind.fmu for hover_turbulence.toml
    fmus = fmu_dir_with(tmp_path / "fmus", fmu_path, ap_fmu_path, mn_fmu_path, wind_fmu_path)
    out = tmp_path / "system.ssp"
    cli("ssp", str(SCENARIOS / scenario), "--fmu-dir", str(fmus), "--out", str(out), *flags)
    with zipfile.ZipFile(out) as z:
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
    schema = etree.XMLSchema(file=str(SCHEMA))
    assert schema.validate(ssd), "\n".join(str(e) for e in schema.error_log)
    system = ssd.find("ssd:System", NS)
    annotations = system.findall("ssd:Annotations/ssc:Annotation[@type='org.openmodelica']", NS)
    assert len(annotations) == 1, "one OpenModelica annotation on the system"
    master = annotations[0].find("oms:Annotations/oms:SimulationInformation/oms:FixedStepMaster", NS)
    assert master is not None, etree.tostring(annotations[0]).decode()
    assert master.get("description") == "oms-ma"
    assert float(master.get("stepSize")) == load_scenario(SCENARIOS / scenario)["step"]


@pytest.mark.parametrize("scenario", [s for s in ALL_SCENARIOS if load_scenario(SCENARIOS / s).get("input")])
def test_the_series_travel_in_the_archive_as_a_manoeuvre_schedule(scenario, fmu_path, ap_fmu_path, mn_fmu_path,
                                                                 tmp_path):
    """Each input series is, point for point, the schedule of the archive's
    Manoeuvre.fmu copy, connected to the input it drove."""
    import io

    fmus = fmu_dir_with(tmp_path / "fmus", fmu_path, ap_fmu_path, mn_fmu_path)
    out = tmp_path / "system.ssp"
    cli("ssp", str(SCENARIOS / scenario), "--fmu-dir", str(fmus), "--out", str(out))
    s = load_scenario(SCENARIOS / scenario)
    with zipfile.ZipFile(out) as z:
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
        with zipfile.ZipFile(io.BytesIO(z.read("resources/manoeuvre.fmu"))) as m:
            schedule = m.read("resources/schedule.csv").decode()
            md = m.read("modelDescription.xml")
    with zipfile.ZipFile(mn_fmu_path) as m:
        assert md == m.read("modelDescription.xml"), "the packaged Manoeuvre.fmu, GUID and all"
    rows = [line.split(",") for line in schedule.splitlines() if line and not line.startswith("#")]
    assert rows[0] == ["signal", "time", "value"]
    points = {}
    for name, t, v in rows[1:]:
        points.setdefault(name, []).append([float(t), float(v)])
    connections = {(c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
                   for c in ssd.iterfind(".//ssd:Connection", NS)}
    for series in s["input"]:
        instance, name = series["variable"].split(".", 1)
        assert points[name] == series["points"], name
        assert ("manoeuvre", name, instance, name) in connections
    names = [c.get("name") for c in ssd.iterfind(".//ssd:Component", NS)]
    assert names.count("manoeuvre") == 1
