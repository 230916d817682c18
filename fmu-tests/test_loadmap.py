"""The load map inside Quadrotor.fmu through fmpy: a missing
or corrupt map makes fmi2Instantiate fail (NULL) with a message that names
the file and the fault; a map named by `loadmap_file` that is bad fails
fmi2ExitInitializationMode the same way; the binary map the plant reads by
default and the JSON map beside it give the same flight bit for bit;
leaving the map's envelope clamps and warns exactly once per instance."""
import json
import math
import struct
import zlib
from pathlib import Path

import pytest
from fmpy import extract

import quadfmu
from quadfmu import Quad

pytestmark = pytest.mark.isolated

MAP = "loadmap_15x4.bin"
JSON_MAP = "loadmap_15x4.json"


def edit(key_path, value):
    def f(path: Path):
        doc = json.loads(path.read_text())
        node = doc
        for k in key_path[:-1]:
            node = node[k]
        node[key_path[-1]] = value(node[key_path[-1]]) if callable(value) else value
        path.write_text(json.dumps(doc))
    return f


def reseal(b: bytes) -> bytes:
    """A binary map with its CRC-32 recomputed (docs/ARCHITECTURE.md §3.5)."""
    return b[:-4] + struct.pack("<I", zlib.crc32(b[:-4]))


def flip(at):
    def f(p: Path):
        b = bytearray(p.read_bytes())
        b[at(len(b))] ^= 0x04
        p.write_bytes(bytes(b))
    return f


# faults of the binary map, the plant's default loadmap_file
CORRUPTIONS = {
    "missing": (lambda p: p.unlink(), "cannot be read"),
    "truncated": (lambda p: p.write_bytes(p.read_bytes()[: 10000]), "truncated binary load map"),
    "empty": (lambda p: p.write_bytes(b""), "not a valid load-map file"),
    "flipped bit": (flip(lambda n: n // 2), "checksum mismatch"),
    "wrong magic": (lambda p: p.write_bytes(b"PK\x03\x04" + p.read_bytes()[4:]), "are not the magic"),
    "wrong format version": (lambda p: p.write_bytes(reseal(p.read_bytes()[:8] + struct.pack("<I", 7)
                                                           + p.read_bytes()[12:])),
                             "binary format version 7"),
}

# faults of the JSON map, named by loadmap_file
JSON_CORRUPTIONS = {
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


@pytest.mark.parametrize("fault", list(JSON_CORRUPTIONS))
def test_a_bad_json_map_fails_exit_initialization_naming_file_and_fault(fault, fmu_path, md, tmp_path, fmu_log):
    target = Path(extract(str(fmu_path), tmp_path / "fmu"))
    corrupt, expected = JSON_CORRUPTIONS[fault]
    corrupt(target / "resources" / JSON_MAP)
    with Quad(target, md, "bad json map") as q:
        q.fmu.setupExperiment(startTime=0.0)
        q.fmu.enterInitializationMode()
        q.set({"loadmap_file": JSON_MAP})
        with pytest.raises(Exception):
            q.fmu.exitInitializationMode()
    errors = [m.message for m in fmu_log if m.status >= quadfmu.fmi2Error]
    assert any(JSON_MAP in m and expected in m for m in errors), \
        f"{fault}: no error naming {JSON_MAP} and '{expected}': {errors}"


def test_the_binary_and_the_json_map_fly_the_same_bit_for_bit(unzipdir, md):
    """The binary map holds the JSON map's very values: the same flight."""
    names = ["altitude", "phi", "theta", "psi", "thrust_1", "torque_2", "v_n"]

    def fly(loadmap_file):
        with Quad(unzipdir, md, loadmap_file) as q:
            q.initialize({"loadmap_file": loadmap_file, "z0": -10.0, "wind_n": 7.0,
                          "omega_cmd_1": 640.0, "omega_cmd_3": 560.0})
            return q.run(0, 300, 0.001, None, names)

    a, b = fly(MAP), fly(JSON_MAP)
    assert [[x.hex() for x in r] for r in a] == [[x.hex() for x in r] for r in b]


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
