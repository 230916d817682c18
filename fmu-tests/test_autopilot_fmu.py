"""Autopilot.fmu on its own and with the plant through other importers:
fmpy's validation, the docs/ARCHITECTURE.md §5 contract, misuse, FMU states, Reset,
determinism, tuning during a run, and libcosim / Ecos running the pair
connected by variable name."""
import math
import re
import zipfile

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

import quadfmu
from autopilot_pair import COMMANDS, MEASURED, Pair, col, wrap
from quadfmu import Quad, fmi2Error, messages_naming, same_bits

pytestmark = pytest.mark.isolated

H = 1e-3
DEG = math.pi / 180

SPEC_INPUTS = {
    "v_n": "m/s", "v_e": "m/s", "v_d": "m/s", "p": "rad/s", "q": "rad/s", "r": "rad/s",
    "phi": "rad", "theta": "rad", "psi": "rad", "altitude": "m",
    "u_ref": "m/s", "v_ref": "m/s", "climb_rate_ref": "m/s", "psi_ref": "rad", "phi_ref": "rad", "theta_ref": "rad",
}
SPEC_OUTPUTS = {
    **{c: "rad/s" for c in COMMANDS},
    "phi_demand": "rad", "theta_demand": "rad", "altitude_hold": "m",
    "u_phi": "rad/s", "u_theta": "rad/s", "u_psi": "rad/s", "u_w": "rad/s", "delta_omega_gamma": "rad/s",
    "delta_omega_velocity": "rad/s",
}
SPEC_PARAMETERS = ["omega_hover", "w_omega", "omega_min", "omega_max", "max_tilt", "enhanced_altitude", "k_gamma",
                   "enhanced_azimuth", "k_wf", "washout_time_constant", "enhanced_velocity",
                   "thrust_model_radius", "thrust_model_c_ax", "thrust_model_c_ax2", "thrust_model_c_ip2",
                   "thrust_model_c_axip2", "thrust_model_c_ip4", "layout", "spin_mirrored"]


# ------------------------------------------------------------ the archive ----

def test_fmpy_validate_reports_no_problem(ap_fmu_path):
    problems = validate_fmu(str(ap_fmu_path))
    assert problems == [], "fmpy.validate_fmu found:\n" + "\n".join(problems)


def test_archive_layout(ap_fmu_path):
    names = set(zipfile.ZipFile(ap_fmu_path).namelist())
    for n in ["modelDescription.xml", "binaries/linux64/Autopilot.so", "documentation/index.html"]:
        assert n in names, n


def test_spec_interface(ap_md):
    v = {x.name: x for x in ap_md.modelVariables}
    assert ap_md.coSimulation.modelIdentifier == "Autopilot"
    for name, unit in SPEC_INPUTS.items():
        assert v[name].causality == "input" and v[name].variability == "continuous", name
        assert v[name].unit == unit, name
    assert v["mode"].causality == "input" and v["mode"].type == "Integer" and v["mode"].variability == "discrete"
    for name, unit in SPEC_OUTPUTS.items():
        assert v[name].causality == "output" and v[name].unit == unit, name
        # a sampled controller: outputs change at communication points only
        assert v[name].variability == "discrete", name
    gains = [n for n in v if re.fullmatch(r"k[pid]_\w+", n)]
    assert len(gains) >= 15, gains
    for name in SPEC_PARAMETERS + gains:
        assert v[name].causality == "parameter" and v[name].variability == "tunable", name
    assert v["enhanced_altitude"].type == "Boolean" and v["enhanced_azimuth"].type == "Boolean"
    assert v["layout"].type == "Integer" and v["spin_mirrored"].type == "Boolean"
    for x in ap_md.modelVariables:
        assert x.description, x.name
        if x.type == "Real":
            assert x.unit, x.name
    assert "time" not in v
    cs = ap_md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize and cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.canBeInstantiatedOnlyOncePerProcess and not cs.needsExecutionTool


def test_every_output_is_discrete(ap_md):
    outputs = [x for x in ap_md.modelVariables if x.causality == "output"]
    assert len(outputs) == len(SPEC_OUTPUTS)
    assert [x.name for x in outputs if x.variability != "discrete"] == []


# the ranges the autopilot enforces (AutopilotParams::validate, the setters)
PARAMETER_RANGES = {
    "omega_hover": ("0.0", None), "omega_min": ("0.0", None), "omega_max": ("0.0", None),
    "w_omega": ("0.0", "1.0"), "max_tilt": ("0.0", repr(math.pi / 2)),
    "ki_velocity_error_scale": ("0.0", None), "ki_psi_error_scale": ("0.0", None),
    "derivative_time_constant": ("0.0", None), "washout_time_constant": ("0.0", None),
    "max_climb_rate": ("0.0", None), "max_yaw_command": ("0.0", None), "k_gamma": ("0.0", None),
    "thrust_model_radius": ("0.0", None),
}


def test_parameter_ranges(ap_md):
    v = {x.name: x for x in ap_md.modelVariables}
    gains = [n for n in v if re.fullmatch(r"k[pid]_\w+", n) and not n.endswith("_scale")]
    assert len(gains) == 17, gains
    expected = {**PARAMETER_RANGES, **{g: ("0.0", None) for g in gains}}
    for name, bounds in expected.items():
        assert (v[name].min, v[name].max) == bounds, name
    # k_wf is any finite number (negative by default)
    assert (v["k_wf"].min, v["k_wf"].max) == (None, None)


def test_no_model_exchange_attribute(ap_fmu_path):
    xml = zipfile.ZipFile(ap_fmu_path).read("modelDescription.xml").decode()
    root = xml[xml.index("<fmiModelDescription"):]
    assert "numberOfEventIndicators" not in root[:root.index(">")]


def test_no_direct_feedthrough_is_declared(ap_md):
    assert ap_md.outputs, "ModelStructure/Outputs lists the outputs"
    for u in ap_md.outputs:
        assert u.dependencies == [], f"{u.variable.name} declares direct feedthrough"


def test_the_pair_connects_by_name(md, ap_md):
    plant = {x.name: x for x in md.modelVariables}
    ap = {x.name: x for x in ap_md.modelVariables}
    for n in MEASURED:
        assert plant[n].causality == "output" and ap[n].causality == "input" and plant[n].unit == ap[n].unit
    for n in COMMANDS:
        assert ap[n].causality == "output" and plant[n].causality == "input" and plant[n].unit == ap[n].unit


# ------------------------------------------------------------------ misuse ----

@pytest.fixture
def ap(ap_unzipdir, ap_md):
    a = Quad(ap_unzipdir, ap_md, "ap")
    a.initialize({"altitude": 50.0})
    yield a
    a.free()


@pytest.mark.parametrize("name, value, words", [
    ("kp_phi", -1.0, ["kp_phi", "minimum"]),
    ("ki_w", -0.5, ["ki_w"]),
    ("w_omega", 1.0, ["w_omega"]),
    ("w_omega", 0.0, ["w_omega"]),
    ("omega_min", 1200.0, ["omega_min", "omega_max"]),
    ("omega_max", 50.0, ["omega_max", "omega_min"]),
    ("omega_hover", 1500.0, ["omega_hover"]),
    ("max_tilt", 2.0, ["max_tilt"]),
    ("washout_time_constant", -0.1, ["washout_time_constant"]),
    ("phi", float("nan"), ["phi", "not finite"]),
    ("u_ref", float("inf"), ["u_ref", "not finite"]),
])
def test_bad_values_are_refused_naming_the_variable(ap, fmu_log, name, value, words):
    with pytest.raises(FMICallException) as e:
        ap.set({name: value})
    assert e.value.status == fmi2Error
    assert messages_naming(fmu_log, *words), "\n".join(map(str, fmu_log))


def test_a_mode_that_does_not_exist_is_refused(ap, fmu_log):
    with pytest.raises(FMICallException) as e:
        ap.set({"mode": 2})
    assert e.value.status == fmi2Error
    assert messages_naming(fmu_log, "mode")


def test_gains_and_switches_are_tunable_during_a_run(ap):
    ap.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    ap.set({"kp_phi": 300.0, "enhanced_azimuth": True, "phi": 0.1})
    ap.fmu.doStep(currentCommunicationPoint=H, communicationStepSize=H)
    assert ap.get("kp_phi") == 300.0
    assert ap.get("u_phi") == pytest.approx(300.0 * (0.0 - 0.1), rel=1e-12)  # PD with p = 0


# --------------------------------------------------- states, reset, determinism ----

def synthetic(t):
    """Measured inputs of a vehicle swinging about, and operator demands."""
    return {
        "v_n": 2.0 * math.sin(0.9 * t), "v_e": -1.0 + 0.3 * t, "v_d": 0.2 * math.cos(1.7 * t),
        "p": 0.1 * math.sin(3.1 * t), "q": -0.1 * math.cos(2.3 * t), "r": 0.05 * math.sin(t),
        "phi": 0.1 * math.sin(2.0 * t), "theta": -0.08 * math.cos(1.5 * t), "psi": 0.3 * math.sin(0.4 * t),
        "altitude": 50.0 + 0.5 * math.sin(0.7 * t), "u_ref": 3.0, "v_ref": -1.0, "psi_ref": 0.2,
        "climb_rate_ref": 1.0 if t > 0.5 else 0.0,
    }


OUT = list(SPEC_OUTPUTS)


def test_state_round_trip_and_serialization_are_bit_exact(ap_unzipdir, ap_md):
    a = Quad(ap_unzipdir, ap_md, "A").initialize({"enhanced_altitude": True, "enhanced_azimuth": True})
    b = Quad(ap_unzipdir, ap_md, "B").initialize()
    try:
        a.run(0, 1000, H, synthetic)
        state = a.fmu.getFMUstate()
        blob = a.fmu.serializeFMUstate(state)
        first = a.run(1000, 1000, H, synthetic, OUT)
        a.fmu.setFMUstate(state)
        again = a.run(1000, 1000, H, synthetic, OUT)
        a.fmu.freeFMUstate(state)
        assert same_bits(first, again), "restored state"
        sb = b.fmu.deSerializeFMUstate(blob)
        b.fmu.setFMUstate(sb)
        b.fmu.freeFMUstate(sb)
        assert b.fmu.getBoolean([b.vr("enhanced_altitude")]) == [True], "the state carries the parameters"
        moved = b.run(1000, 1000, H, synthetic, OUT)
        assert same_bits(first, moved), "deserialized into a second instance"
    finally:
        a.free()
        b.free()


def test_reset_is_a_fresh_instantiation_and_runs_are_deterministic(ap_unzipdir, ap_md):
    a = Quad(ap_unzipdir, ap_md, "A")
    try:
        a.initialize({"kp_psi": 700.0})
        first = a.run(0, 1500, H, synthetic, OUT)
        a.fmu.reset()
        a.initialize({"kp_psi": 700.0})
        second = a.run(0, 1500, H, synthetic, OUT)
        assert same_bits(first, second)
        assert np.ptp(first, axis=0).max() > 0, "the outputs moved"
    finally:
        a.free()


def test_variable_steps_are_accepted(ap_unzipdir, ap_md):
    a = Quad(ap_unzipdir, ap_md, "A").initialize()
    try:
        t = 0.0
        for h in [1e-3, 5e-3, 2e-4, 0.02, 1e-3]:
            a.set(synthetic(t))
            a.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
        assert all(math.isfinite(x) for x in a.get_reals(OUT))
    finally:
        a.free()


def test_the_pair_state_can_be_saved_and_restored(unzipdir, md, ap_unzipdir, ap_md):
    """A master that rolls both FMUs back (step rejection) gets the same flight."""
    pair = Pair(unzipdir, md, ap_unzipdir, ap_md, plant_start={"phi0": 0.05}, h=H)
    try:
        pair.run(0.5)
        sp, sa, k = pair.plant.fmu.getFMUstate(), pair.ap.fmu.getFMUstate(), pair.k
        _, first, first_ap = pair.run(0.5, lambda t: {"u_ref": 2.0})
        pair.plant.fmu.setFMUstate(sp)
        pair.ap.fmu.setFMUstate(sa)
        pair.k = k
        _, second, second_ap = pair.run(0.5, lambda t: {"u_ref": 2.0})
        assert same_bits(first, second) and same_bits(first_ap, second_ap)
        pair.plant.fmu.freeFMUstate(sp)
        pair.ap.fmu.freeFMUstate(sa)
    finally:
        pair.free()


# ------------------------------------------- other importers run the pair ----

ERROR_LINE = re.compile(r"\[(error|err|fatal|critical)\]", re.IGNORECASE)
PSI_REF = 0.2  # rad: an azimuth step from the start, so the loop visibly acts


def check_pair_result(alt, phi, theta, psi, what):
    print(f"{what}: altitude={alt!r} phi={phi!r} theta={theta!r} psi={psi!r}")
    # 4 s after a 0.2 rad azimuth step and a 3° roll at the start: the yaw
    # loop has turned the vehicle (within 10 % of the step: it settles in
    # 1.3 s for 90°), the attitude is back near level (within 0.5°: the
    # velocity loop, crossover 1.5 rad/s, is still taking out the drift the
    # initial roll caused) and the altitude is held (5 cm: the hover bound
    # of 1 cm after settling, with the initial transient); the 1 ms of
    # extra delay of a Jacobi master changes these figures far less.
    assert abs(psi - PSI_REF) < 0.1 * PSI_REF
    assert max(abs(phi), abs(theta)) < 0.5 * DEG
    assert abs(alt - 50.0) < 0.05


def test_libcosimpy_runs_the_pair_connected_by_name(fmu_path, ap_fmu_path, md, ap_md, capfd):
    from libcosimpy.CosimEnums import CosimErrorCode
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    from libcosimpy._internal import get_last_error_message

    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=1_000_000)  # 1 ms
    plant = execution.add_local_slave(CosimLocalSlave(fmu_path=str(fmu_path), instance_name="quad"))
    ap = execution.add_local_slave(CosimLocalSlave(fmu_path=str(ap_fmu_path), instance_name="ap"))
    assert plant >= 0 and ap >= 0, get_last_error_message()
    # resolve every connection by name through libcosim's own variable lists
    pv = {v.name.decode(): v.reference for v in execution.slave_variables(plant)}
    av = {v.name.decode(): v.reference for v in execution.slave_variables(ap)}
    # (libcosim's C API: 0 on success, -1 on failure)
    for n in MEASURED:
        assert execution.connect_real_variables(plant, pv[n], ap, av[n]) == 0, get_last_error_message()
    for n in COMMANDS:
        assert execution.connect_real_variables(ap, av[n], plant, pv[n]) == 0, get_last_error_message()
    assert execution.real_initial_value(plant, pv["z0"], -50.0)
    assert execution.real_initial_value(plant, pv["phi0"], 3 * DEG)
    assert execution.real_initial_value(ap, av["psi_ref"], PSI_REF)
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    assert execution.step(step_count=4000), get_last_error_message()
    assert execution.status().error_code == CosimErrorCode.SUCCESS.value
    names = ["altitude", "phi", "theta", "psi"]
    values = observer.last_real_values(slave_index=plant, variable_references=[pv[n] for n in names])
    check_pair_result(*values, "libcosim t=4 s")
    del observer, execution
    out, err = capfd.readouterr()
    print(out, err)
    assert [line for line in (out + err).splitlines() if ERROR_LINE.search(line)] == []


def test_ecospy_runs_the_pair_connected_by_name(fmu_path, ap_fmu_path, capfd):
    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure

    EcosLib.set_log_level("warn")
    with EcosSimulationStructure() as ss:
        ss.add_model("quad", str(fmu_path))
        ss.add_model("ap", str(ap_fmu_path))
        for n in MEASURED:
            ss.make_real_connection(f"quad::{n}", f"ap::{n}")
        for n in COMMANDS:
            ss.make_real_connection(f"ap::{n}", f"quad::{n}")
        assert ss.add_parameter_set("init", {"quad::z0": -50.0, "quad::phi0": 3 * DEG, "ap::psi_ref": PSI_REF})
        with EcosSimulation(structure=ss, step_size=1e-3) as sim:
            assert sim.init(parameter_set="init"), EcosLib.get_last_error()
            t = sim.step(4000)
            assert math.isclose(t, 4.0, rel_tol=0, abs_tol=1e-9)
            values = [sim.get_real(f"quad::{n}") for n in ["altitude", "phi", "theta", "psi"]]
            check_pair_result(*values, f"ecos t={t!r}")
            assert sim.get_real("ap::psi_ref") == PSI_REF
            sim.terminate()
    out, err = capfd.readouterr()
    print(out, err)
    assert [line for line in (out + err).splitlines() if ERROR_LINE.search(line)] == []
