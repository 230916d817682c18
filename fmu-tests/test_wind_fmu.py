"""Wind.fmu from the importer's side (docs/ARCHITECTURE.md §14): a valid FMU
(fmpy, fmutool), its outputs connect by name to Quadrotor.fmu's wind inputs
and its input to the plant's altitude output, the same seed gives the same
wind bit for bit at communication steps of 1 ms and 10 ms (internal step
1 ms), an FMU state restores the turbulence exactly, a bad parameter is
refused with a message naming the variable, and only a step that would hang
the host (more than 10^7 internal steps) is refused, naming the step and
internal_step. Steps that are no multiple of the internal step, on real
hosts' time grids: test_host_grids.py."""
import subprocess

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from test_fmutool import fmutool_command

WIND = ["wind_n", "wind_e", "wind_d"]


def test_fmpy_validate_and_fmutool_check_pass(wind_fmu_path):
    assert validate_fmu(str(wind_fmu_path)) == []
    proc = subprocess.run([fmutool_command(), "-input", str(wind_fmu_path), "-check"], capture_output=True,
                          text=True, timeout=120)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "No semantic error against the FMI-2 standard" in out, out


def test_the_variables_connect_by_name_to_the_plant(wind_fmu_path, fmu_path):
    mine = {v.name: v for v in read_model_description(str(wind_fmu_path)).modelVariables}
    plant = {v.name: v for v in read_model_description(str(fmu_path)).modelVariables}
    for name in WIND:
        v, target = mine[name], plant[name]
        assert v.causality == "output" and target.causality == "input", name
        assert (v.type, v.unit, v.min, v.max) == (target.type, target.unit, target.min, target.max), name
    h = mine["altitude"]
    assert h.causality == "input" and plant["altitude"].causality == "output"
    assert (h.type, h.unit) == (plant["altitude"].type, plant["altitude"].unit)
    inputs = {n for n, v in mine.items() if v.causality == "input"}
    assert inputs == {"altitude"}


def _fresh(path, tmp_path, name="w", **start):
    md = read_model_description(str(path))
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(str(path), str(tmp_path / f"unzipped_{name}"))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="Wind", instanceName=name)
    fmu.instantiate(loggingOn=True)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for k, x in start.items():
        if isinstance(x, bool):
            fmu.setBoolean([vrs[k]], [x])
        elif isinstance(x, int):
            fmu.setInteger([vrs[k]], [x])
        else:
            fmu.setReal([vrs[k]], [x])
    fmu.exitInitializationMode()
    return fmu, vrs


MODERATE = dict(turbulence_w20=15.433, gust=True, gust_amplitude=2.0, gust_start=0.3, seed=77, altitude=12.0,
                internal_step=0.001)


def _fly(fmu, vrs, h, n, t0=0.0):
    out = []
    for k in range(n):
        fmu.doStep(currentCommunicationPoint=t0 + k * h, communicationStepSize=h)
        out.append(fmu.getReal([vrs[x] for x in WIND]))
    return np.array(out)


def test_the_same_seed_gives_the_same_wind_at_1_ms_and_10_ms(wind_fmu_path, tmp_path):
    a, va = _fresh(wind_fmu_path, tmp_path, "a", **MODERATE)
    b, vb = _fresh(wind_fmu_path, tmp_path, "b", **MODERATE)
    fine = _fly(a, va, 0.001, 2000)
    coarse = _fly(b, vb, 0.01, 200)
    assert np.array_equal(fine[9::10].view(np.uint64), coarse.view(np.uint64)), "bit-identical at common points"
    assert np.std(fine[:, 2]) > 0.05, "non-vacuous: the turbulence moves"
    c, vc = _fresh(wind_fmu_path, tmp_path, "c", **dict(MODERATE, seed=78))
    assert not np.array_equal(_fly(c, vc, 0.01, 200), coarse), "another seed, another wind"
    for f in (a, b, c):
        f.terminate()
        f.freeInstance()


def test_an_fmu_state_restores_the_turbulence_exactly(wind_fmu_path, tmp_path):
    fmu, vrs = _fresh(wind_fmu_path, tmp_path, **MODERATE)
    _fly(fmu, vrs, 0.001, 300)
    state = fmu.serializeFMUstate(fmu.getFMUstate())
    first = _fly(fmu, vrs, 0.001, 500, t0=0.3)
    other, _ = _fresh(wind_fmu_path, tmp_path, "other", **dict(MODERATE, seed=1))
    other.setFMUstate(other.deSerializeFMUstate(state))
    # the restored instance (another seed before) continues from t = 0.3 s
    again = _fly(other, vrs, 0.001, 500, t0=0.3)
    assert np.array_equal(first.view(np.uint64), again.view(np.uint64))
    for f in (fmu, other):
        f.terminate()
        f.freeInstance()


def test_only_a_step_that_would_hang_the_host_is_refused(wind_fmu_path, tmp_path, capfd):
    fmu, vrs = _fresh(wind_fmu_path, tmp_path, **MODERATE)
    fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.0015)  # no multiple: taken
    with pytest.raises(Exception):
        fmu.doStep(currentCommunicationPoint=0.0015, communicationStepSize=1e5)  # 10^8 internal steps
    text = capfd.readouterr().err
    assert "communicationStepSize = 100000" in text and "internal_step = 0.001" in text, text
    fmu.freeInstance()


@pytest.mark.parametrize("name,value", [("turbulence_w20", -1.0), ("internal_step", 0.0),
                                        ("internal_step", -0.001), ("airspeed", float("nan")),
                                        ("wind_speed", float("nan"))])
def test_a_bad_parameter_is_refused_naming_it(wind_fmu_path, tmp_path, capfd, name, value):
    md = read_model_description(str(wind_fmu_path))
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(str(wind_fmu_path), str(tmp_path / "unzipped"))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="Wind", instanceName="w")
    fmu.instantiate(loggingOn=True)
    with pytest.raises(Exception):
        fmu.setReal([vrs[name]], [value])
    text = capfd.readouterr().err
    assert f"'{name}'" in text, text
    fmu.freeInstance()
