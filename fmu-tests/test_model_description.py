"""The archive and its modelDescription.xml against the interface contract
(docs/ARCHITECTURE.md §5) and the FMI 2.0 standard, as fmpy reads them."""
import math
import zipfile

import pytest
from fmpy.validation import validate_fmu

# ---- docs/ARCHITECTURE.md §5: the Quadrotor interface (name -> unit) ----
INPUTS = {
    **{f"omega_cmd_{i}": "rad/s" for i in range(1, 5)},
    "wind_n": "m/s", "wind_e": "m/s", "wind_d": "m/s",
    # the rotor faults (docs/ARCHITECTURE.md 2.8.4)
    **{f"{fault}_{i}": "1" for fault in ("kt_factor", "motor_stop", "prop_off") for i in range(1, 5)},
}
OUTPUTS = {
    "x": "m", "y": "m", "z": "m", "altitude": "m",
    "u": "m/s", "v": "m/s", "w": "m/s",
    "p": "rad/s", "q": "rad/s", "r": "rad/s",
    "phi": "rad", "theta": "rad", "psi": "rad",
    "v_n": "m/s", "v_e": "m/s", "v_d": "m/s",
    **{f"omega_{i}": "rad/s" for i in range(1, 5)},
    **{f"thrust_{i}": "N" for i in range(1, 5)},
    **{f"torque_{i}": "N.m" for i in range(1, 5)},
    "acc_x": "m/s2", "acc_y": "m/s2", "acc_z": "m/s2",
    "inclination": "rad",
}
# parameters: name -> type (docs/ARCHITECTURE.md §5 gives no units for these; a unit is still
# required on every Real, see test_every_real_has_a_unit)
PARAMETERS = {
    **{name: "Real" for name in [
        "mass", "Ixx", "Iyy", "Izz", "arm_length", "rotor_height", "rotor_inertia",
        "motor_time_constant", "omega_max", "rho", "g",
        "drag_area_x", "drag_area_y", "drag_area_z", "k_thrust", "k_torque", "max_step",
        "x0", "y0", "z0", "u0", "v0", "w0", "phi0", "theta0", "psi0", "p0", "q0", "r0",
    ]},
    "rotor_model": "Integer",
    "layout": "Integer",
    "six_component_loads": "Boolean",
    "spin_mirrored": "Boolean",
    "loadmap_file": "String",
}
# the initial states have obvious SI units
INITIAL_STATE_UNITS = {
    "x0": "m", "y0": "m", "z0": "m", "u0": "m/s", "v0": "m/s", "w0": "m/s",
    "phi0": "rad", "theta0": "rad", "psi0": "rad", "p0": "rad/s", "q0": "rad/s", "r0": "rad/s",
}


def unit_of(v):
    """The unit of a Real, given directly or through its declared type."""
    if v.unit:
        return v.unit
    if v.declaredType is not None and v.declaredType.unit:
        return v.declaredType.unit
    return None


def test_fmpy_validate_fmu_reports_no_problem(fmu_path):
    problems = validate_fmu(str(fmu_path))
    assert problems == [], "fmpy.validate_fmu found:\n" + "\n".join(problems)


def test_archive_layout(fmu_path):
    with zipfile.ZipFile(fmu_path) as zf:
        names = zf.namelist()
        assert zf.testzip() is None, "corrupt member in the archive"
    assert "modelDescription.xml" in names
    assert "binaries/linux64/Quadrotor.so" in names
    assert "documentation/index.html" in names
    assert any(n.startswith("resources/") and not n.endswith("/") for n in names), \
        "resources/ holds no file (the load maps belong there)"
    assert not [n for n in names if "\\" in n or n.startswith("/")], "non-portable paths"


def test_fmi_version_and_interface_type(md):
    assert md.fmiVersion == "2.0"
    assert md.modelExchange is None, "the FMU must be Co-Simulation only"
    assert md.coSimulation is not None
    assert md.coSimulation.modelIdentifier == "Quadrotor"
    assert md.guid and md.guid.strip() == md.guid


def test_capability_flags(md):
    cs = md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize is True
    assert cs.canGetAndSetFMUstate is True
    assert cs.canSerializeFMUstate is True
    assert cs.canBeInstantiatedOnlyOncePerProcess is False
    assert cs.needsExecutionTool is False


def test_default_experiment(md):
    ex = md.defaultExperiment
    assert ex is not None
    # read back from decimal text: "approximately" means a float parse of
    # "10"/"0.001", so a relative 1e-12 only absorbs the text-to-double step
    assert math.isclose(float(ex.stopTime), 10.0, rel_tol=1e-12)
    assert math.isclose(float(ex.stepSize), 0.001, rel_tol=1e-12)


@pytest.mark.parametrize("name,unit", sorted(INPUTS.items()))
def test_input(variables, name, unit):
    assert name in variables, f"input {name} missing"
    v = variables[name]
    assert (v.causality, v.type, v.variability) == ("input", "Real", "continuous")
    assert v.start is not None, f"input {name} needs a start value"
    assert unit_of(v) == unit


def test_rotor_commands_start_at_one_hover_speed(variables):
    starts = {float(variables[f"omega_cmd_{i}"].start) for i in range(1, 5)}
    assert len(starts) == 1, f"the four omega_cmd start values differ: {starts}"
    (omega,) = starts
    assert 0 < omega <= float(variables["omega_max"].start)
    for n in ("wind_n", "wind_e", "wind_d"):
        assert float(variables[n].start) == 0.0


@pytest.mark.parametrize("name,unit", sorted(OUTPUTS.items()))
def test_output(variables, name, unit):
    assert name in variables, f"output {name} missing"
    v = variables[name]
    assert (v.causality, v.type, v.variability) == ("output", "Real", "continuous")
    assert unit_of(v) == unit


@pytest.mark.parametrize("name,type_", sorted(PARAMETERS.items()))
def test_parameter(variables, name, type_):
    assert name in variables, f"parameter {name} missing"
    v = variables[name]
    assert v.causality == "parameter"
    assert v.type == type_
    assert v.variability in ("fixed", "tunable")
    assert v.start is not None, f"parameter {name} needs a start value"
    if name in INITIAL_STATE_UNITS:
        assert unit_of(v) == INITIAL_STATE_UNITS[name]


def test_default_start_is_on_the_ground(variables):
    assert float(variables["z0"].start) == 0.0


def test_every_real_has_a_unit(md):
    missing = [v.name for v in md.modelVariables if v.type == "Real" and not unit_of(v)]
    assert missing == [], f"Reals without a unit: {missing}"


def test_every_variable_has_a_description(md):
    missing = [v.name for v in md.modelVariables if not (v.description or "").strip()]
    assert missing == [], f"variables without a description: {missing}"


def test_units_are_defined(md):
    defined = {u.name for u in md.unitDefinitions}
    used = {unit_of(v) for v in md.modelVariables if v.type == "Real"} - {None}
    assert used <= defined, f"units used but not in <UnitDefinitions>: {sorted(used - defined)}"


def test_no_independent_time_variable(md):
    # docs/ARCHITECTURE.md §5: none (libcosim's FMI Library logs a spurious error for it)
    assert [v.name for v in md.modelVariables if v.causality == "independent"] == []


def test_no_unexpected_inputs(md):
    # an extra input would have to be fed by every importer (and could stop
    # the FMU from hovering alone); extra outputs would be harmless
    inputs = {v.name for v in md.modelVariables if v.causality == "input"}
    assert inputs == set(INPUTS)


def test_model_structure_lists_every_output(md):
    listed = [u.variable.name for u in md.outputs]
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    assert sorted(listed) == sorted(outputs), "ModelStructure/Outputs incomplete or extra"
    assert len(listed) == len(set(listed)), "an output is listed twice"


# ---- ranges, interface type (FMI 2.0 §2.2.1) ----
# parameters with a range the model enforces: name -> (min, max) as written
PARAMETER_RANGES = {
    # physical ranges (crates/plant/src/interface.rs, PARAMETER_RANGES), as written
    "mass": ("0.001", "10000.0"), "Ixx": ("1e-9", "10000.0"), "Iyy": ("1e-9", "10000.0"),
    "Izz": ("1e-9", "10000.0"), "arm_length": ("0.001", "10.0"), "rotor_inertia": ("0.0", "1.0"),
    "rotor_height": ("0.0", "10.0"),
    "motor_time_constant": ("0.0", "10.0"), "omega_max": ("1.0", "10000.0"), "rho": ("0.001", "10.0"),
    "g": ("0.0", "100.0"), "drag_area_x": ("0.0", "100.0"), "drag_area_y": ("0.0", "100.0"),
    "drag_area_z": ("0.0", "100.0"), "k_thrust": ("1e-12", "1.0"), "k_torque": ("0.0", "1.0"),
    "max_step": ("1e-6", "1.0"),
    # the initial state's envelope per component: |v| <= 250 m/s, |omega| <= 200 rad/s
    **{name: ("-250.0", "250.0") for name in ["u0", "v0", "w0"]},
    **{name: ("-200.0", "200.0") for name in ["p0", "q0", "r0"]},
}


def test_no_model_exchange_attribute(fmu_path, md):
    with zipfile.ZipFile(fmu_path) as zf:
        xml = zf.read("modelDescription.xml").decode()
    root = xml[xml.index("<fmiModelDescription"):]
    root = root[:root.index(">")]
    assert "numberOfEventIndicators" not in root, "a Model Exchange attribute on a Co-Simulation FMU"
    assert md.modelExchange is None


@pytest.mark.parametrize("name,bounds", sorted(PARAMETER_RANGES.items()))
def test_parameter_range(variables, name, bounds):
    v = variables[name]
    assert (v.min, v.max) == bounds, f"{name}: min/max {v.min}/{v.max}, expected {bounds}"
    assert float(v.start) >= float(bounds[0])


def test_positions_and_angles_have_no_range(variables):
    # any initial position and attitude is accepted; velocities and rates carry
    # the envelope's per-component bound (PARAMETER_RANGES)
    for name in ["x0", "y0", "z0", "phi0", "theta0", "psi0"]:
        assert (variables[name].min, variables[name].max) == (None, None), name
