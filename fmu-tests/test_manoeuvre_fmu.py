"""Manoeuvre.fmu on its own, from the importer's side: a valid FMU (fmpy,
fmutool), its default schedule is the evaluation manoeuvre of
examples/scenarios/evaluation.toml at every communication point, a schedule
of the user's (schedule_file, absolute) drives every signal, and a faulty
schedule fails initialization with a message naming the file, the line and
the fault."""
import bisect
import subprocess

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu
from fmpy import extract

from cosim_helpers import SCENARIOS, load_scenario
from test_fmutool import fmutool_command

SIGNALS = ["u_ref", "v_ref", "climb_rate_ref", "psi_ref", "phi_ref", "theta_ref", "mode", "omega_cmd_1",
           "omega_cmd_2", "omega_cmd_3", "omega_cmd_4", "wind_n", "wind_e", "wind_d"]


def series(points, t, linear=True):
    """The master's series function (crates/conventions/src/series.rs), written again."""
    after = bisect.bisect_right([p[0] for p in points], t)
    if after == 0:
        return points[0][1]
    t0, v0 = points[after - 1]
    if after == len(points) or not linear:
        return v0
    t1, v1 = points[after]
    return v0 + (v1 - v0) * (t - t0) / (t1 - t0)


def test_fmpy_validate_and_fmutool_check_pass(mn_fmu_path):
    assert validate_fmu(str(mn_fmu_path)) == []
    proc = subprocess.run([fmutool_command(), "-input", str(mn_fmu_path), "-check"], capture_output=True,
                          text=True, timeout=120)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "No semantic error against the FMI-2 standard" in out, out


def test_outputs_are_named_after_the_inputs_they_drive(mn_fmu_path, fmu_path, ap_fmu_path):
    mine = {v.name: v for v in read_model_description(str(mn_fmu_path)).modelVariables}
    plant = {v.name: v for v in read_model_description(str(fmu_path)).modelVariables}
    ap = {v.name: v for v in read_model_description(str(ap_fmu_path)).modelVariables}
    for name in SIGNALS:
        v = mine[name]
        # the autopilot's inputs, else the plant's (omega_cmd_i is an
        # output of the autopilot and an input of the plant)
        target = ap[name] if name in ap and ap[name].causality == "input" else plant[name]
        assert v.causality == "output" and target.causality == "input", name
        assert (v.type, v.unit, v.min, v.max) == (target.type, target.unit, target.min, target.max), name
        assert v.start is None and target.start is not None


def test_an_unscheduled_signal_outputs_the_start_of_the_input_it_drives(mn_fmu_path, fmu_path, ap_fmu_path,
                                                                       tmp_path):
    plant = {v.name: v for v in read_model_description(str(fmu_path)).modelVariables}
    ap = {v.name: v for v in read_model_description(str(ap_fmu_path)).modelVariables}
    f = tmp_path / "empty.csv"
    f.write_text("signal,time,value\n")
    fmu, vrs = _fresh(mn_fmu_path, tmp_path)
    fmu.setString([vrs["schedule_file"]], [str(f)])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    for name in SIGNALS:
        target = ap[name] if name in ap and ap[name].causality == "input" else plant[name]
        got = fmu.getInteger([vrs[name]])[0] if name == "mode" else fmu.getReal([vrs[name]])[0]
        assert got == float(target.start), name
    fmu.terminate()
    fmu.freeInstance()


def test_the_default_schedule_is_the_evaluation_manoeuvre(mn_fmu_path):
    s = load_scenario(SCENARIOS / "evaluation.toml")
    r = simulate_fmu(str(mn_fmu_path), stop_time=40.0, output_interval=0.001, step_size=0.001,
                     output=SIGNALS)
    assert len(r) == 40_001
    for i in s["input"]:
        name = i["variable"].split(".", 1)[1]
        want = np.array([series(i["points"], t) for t in r["time"]])
        # fmpy accumulates its clock (t += h): the ramps see t off by an
        # ulp-level drift, ~1e-12 s over 40,000 steps, times a slope of
        # 0.79 rad/s
        assert np.abs(r[name] - want).max() < 1e-9, name
    assert set(r["mode"]) == {1}, "attitude mode from the autopilot's start value"
    assert set(r["omega_cmd_1"]) == {600.0} and set(r["u_ref"]) == {0.0}


def _fresh(mn_fmu_path, tmp_path):
    md = read_model_description(str(mn_fmu_path))
    vrs = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(str(mn_fmu_path), str(tmp_path / "unzipped"))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="Manoeuvre", instanceName="m")
    fmu.instantiate(loggingOn=True)
    fmu.setupExperiment(startTime=0.5)
    return fmu, vrs


def test_a_users_schedule_drives_every_signal_from_the_start_time(mn_fmu_path, tmp_path):
    lines = ["# every signal, ramps and a jump", "signal,time,value"]
    for k, name in enumerate(SIGNALS):
        if name == "mode":
            lines += ["mode,0,0", "mode,0.75,1"]
        else:
            lines += [f"{name},0,{k}", f"{name},1,{2 * k}", f"{name},1,{-k}"]
    f = tmp_path / "mine.csv"
    f.write_text("\n".join(lines) + "\n")
    fmu, vrs = _fresh(mn_fmu_path, tmp_path)
    fmu.setString([vrs["schedule_file"]], [str(f)])
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    real = [n for n in SIGNALS if n != "mode"]
    got = fmu.getReal([vrs[n] for n in real])
    assert got == [1.5 * SIGNALS.index(n) for n in real], "at startTime 0.5: halfway up each ramp k -> 2k"
    assert fmu.getInteger([vrs["mode"]]) == [0]
    fmu.doStep(currentCommunicationPoint=0.5, communicationStepSize=0.25)
    assert fmu.getInteger([vrs["mode"]]) == [1], "the mode's point at 0.75 s"
    fmu.doStep(currentCommunicationPoint=0.75, communicationStepSize=0.25)
    assert fmu.getReal([vrs[n] for n in real]) == [-SIGNALS.index(n) for n in real], "the jump at 1 s"
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.parametrize("body,fault", [
    ("signal,time,value\nphi_ref,1,0\nphi_ref,0.5,0\n", "line 3: phi_ref at t = 0.5 s comes before"),
    ("signal,time,value\nroll_ref,0,0\n", "line 2: 'roll_ref' is not a signal"),
    ("signal,time,value\nmode,0,2\n", "line 2: mode = 2 is outside its range [0, 1]"),
    ("time,phi_ref\n0,0\n", "line 1: expected the header 'signal,time,value'"),
])
def test_a_faulty_schedule_fails_initialization_naming_file_line_and_fault(mn_fmu_path, tmp_path, body, fault,
                                                                          capfd):
    f = tmp_path / "bad.csv"
    f.write_text(body)
    fmu, vrs = _fresh(mn_fmu_path, tmp_path)
    fmu.setString([vrs["schedule_file"]], [str(f)])
    # the schedule is read as the initial outputs are first computed, on
    # entering initialization mode (and again on leaving it)
    with pytest.raises(Exception):
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
    text = capfd.readouterr().err  # fmpy prints the FMU's log there
    assert "InitializationMode" in text and str(f) in text and fault in text, text
    fmu.freeInstance()
