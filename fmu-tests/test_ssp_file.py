"""The SystemStructure.ssd that `cargo xtask ssp` writes, read as a file:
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

from cosim_helpers import SCENARIOS, fmu_dir_with, load_scenario, xtask

SCHEMA = Path(fmpy.__file__).resolve().parent / "ssp" / "schema" / "SystemStructureDescription.xsd"
NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd",
}


@pytest.mark.parametrize("scenario", ["evaluation.toml", "plant_rotor_step.toml"])
def test_the_ssd_is_valid_ssp_1_0_with_the_omsimulator_annotation(scenario, fmu_path, ap_fmu_path, tmp_path):
    fmus = fmu_dir_with(tmp_path / "fmus", fmu_path, ap_fmu_path)
    out = tmp_path / "system.ssp"
    xtask("ssp", str(SCENARIOS / scenario), "--fmu-dir", str(fmus), "--out", str(out))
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
