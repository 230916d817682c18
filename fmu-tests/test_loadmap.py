"""The load map inside Quadrotor.fmu (issue #3) through fmpy: a missing or
corrupt map makes fmi2Instantiate fail (NULL) with a message that names the
file and the fault; a map named by `loadmap_file` that is bad fails
fmi2ExitInitializationMode the same way; leaving the map's envelope clamps
and warns exactly once per instance."""
import json
import math
from pathlib import Path

import pytest
from fmpy import extract

import quadfmu
from quadfmu import Quad

pytestmark = pytest.mark.isolated

MAP = "loadmap_15x4.json"


def edit(key_path, value):
    def f(path: Path):
        doc = json.loads(path.read_text())
        node = doc
        for k in key_path[:-1]:
            node = node[k]
        node[key_path[-1]] = value(node[key_path[-1]]) if callable(value) else value
        path.write_text(json.dumps(doc))
    return f


CORRUPTIONS = {
    "missing": (lambda p: p.unlink(), "cannot be read"),
    "truncated": (lambda p: p.write_bytes(p.read_bytes()[: 10000]), "not a valid load-map file"),
    "non-monotonic axis": (edit(["axes", "v_axial"], lambda a: a[:3] + [a[1]] + a[4:]), "not strictly increasing"),
    "wrong shape": (edit(["loads", "torque"], lambda a: a[:-1]), "loads.torque has"),
    "NaN": (lambda p: p.write_text(p.read_text().replace('"thrust":[', '"thrust":[NaN,', 1)),
            "not a valid load-map file"),
    "wrong format version": (edit(["format_version"], 7), "format version 7"),
}


@pytest.mark.parametrize("fault", list(CORRUPTIONS))
def test_a_bad_map_makes_instantiate_fail_naming_file_and_fault(fault, fmu_path, md, tmp_path, fmu_log):
    target = Path(extract(str(fmu_path), tmp_path / "fmu"))
    corrupt, expected = CORRUPTIONS[fault]
    corrupt(target / "resources" / MAP)
    with pytest.raises(Exception):
        Quad(target, md, "bad map")
    errors = [m.message for m in fmu_log if m.status >= quadfmu.fmi2Error]
    assert any(MAP in m and expected in m and "fmi2Instantiate" in m for m in errors), \
        f"{fault}: no error naming {MAP} and '{expected}': {errors}"


def test_a_bad_loadmap_file_parameter_fails_exit_initialization(fmu_path, md, tmp_path, fmu_log):
    target = Path(extract(str(fmu_path), tmp_path / "fmu"))
    (target / "resources" / "other.json").write_text("{}")
    with Quad(target, md, "other map") as q:
        q.fmu.setupExperiment(startTime=0.0)
        q.fmu.enterInitializationMode()
        q.set({"loadmap_file": "other.json"})
        with pytest.raises(Exception):
            q.fmu.exitInitializationMode()
    errors = [m.message for m in fmu_log if m.status >= quadfmu.fmi2Error]
    assert any("other.json" in m and "not a valid load-map file" in m for m in errors), errors


def test_leaving_the_envelope_clamps_and_warns_once(unzipdir, md, fmu_log):
    q = Quad(unzipdir, md, "gale", instantiate=False)
    q.fmu.instantiate(callbacks=quadfmu.CALLBACKS, loggingOn=True)
    try:
        # a 40 m/s wind: V_ip beyond the map's 30 m/s
        q.initialize({"z0": -500.0, "wind_n": 40.0})
        rows = q.run(0, 200, 0.001, None, ["altitude", "thrust_1"])
        assert all(math.isfinite(x) for row in rows for x in row)
    finally:
        q.free()
    warnings = [m.message for m in fmu_log if m.status == quadfmu.fmi2Warning and "envelope" in m.message]
    assert len(warnings) == 1, warnings
    assert "V_ip" in warnings[0] and "clamped" in warnings[0]
