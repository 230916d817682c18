"""Misuse through fmpy's FMU2Slave must give FMI errors, never a crash.

fmpy raises fmpy.fmi1.FMICallException (attributes .function, .status) when
an fmi2* function returns a status above fmi2Warning, and a plain Exception
("Failed to instantiate model") when fmi2Instantiate returns NULL. Each case
runs on a fresh instance (after fmi2Error an FMI 2.0 instance may only be
reset or freed) and checks the FMU's log message names the function and the
offending variable (or value reference). Instances are created with
loggingOn = fmi2False, as most importers do: errors must be logged anyway.
"""
import math
from ctypes import byref

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2FMUstate, fmi2ModelExchange, fmi2String, fmi2ValueReference

import quadfmu
from quadfmu import Quad, fmi2Error, messages_naming

# Each test body runs in a forked child (the `isolated` marker, conftest.py):
# should the FMU crash or abort on misuse (a Rust panic across the C ABI
# aborts the process), that one test fails with the signal and the rest of
# the run goes on.
pytestmark = pytest.mark.isolated

H = 0.001
BOGUS_GUID = "{00000000-0000-0000-0000-000000000000}"


def assert_logged(log, *words):
    hits = messages_naming(log, *words)
    assert hits, (f"no FMU log message names all of {words}; got:\n"
                  + "\n".join(map(str, log)) if log else f"the FMU logged nothing (wanted {words})")
    return hits


def assert_error_status(excinfo, function):
    e = excinfo.value
    assert e.function == function, f"the failing call was {e.function}"
    assert e.status == fmi2Error, f"{function} returned status {e.status}, expected fmi2Error (3)"


@pytest.fixture
def running(unzipdir, md):
    """A fresh instance in step mode (initialised, at t = 0, 50 m)."""
    q = Quad(unzipdir, md, "misuse")
    q.initialize({"z0": -50.0})
    yield q
    q.free()


# ---------------------------------------------------------------- instantiate

def test_wrong_guid_instantiate_returns_null(unzipdir, md, fmu_log):
    q = Quad(unzipdir, md, "wrong_guid", guid=BOGUS_GUID, instantiate=False)
    with pytest.raises(Exception, match="Failed to instantiate model"):
        q.fmu.instantiate(callbacks=quadfmu.CALLBACKS, loggingOn=False)
    assert q.fmu.component is None
    q.fmu.freeLibrary()
    hits = assert_logged(fmu_log, "fmi2Instantiate")
    assert any("guid" in m.message.lower() for m in hits), \
        "the fmi2Instantiate message does not mention the GUID"


def test_model_exchange_instantiate_returns_null(unzipdir, md, fmu_log):
    """A Co-Simulation-only FMU must refuse fmuType = fmi2ModelExchange."""
    q = Quad(unzipdir, md, "me", instantiate=False)
    resources = (unzipdir / "resources").as_uri()
    component = q.fmu.fmi2Instantiate(b"me", fmi2ModelExchange, md.guid.encode(),
                                      resources.encode(), byref(quadfmu.CALLBACKS),
                                      0, 0)
    assert component is None, "fmi2Instantiate accepted fmi2ModelExchange"
    q.fmu.freeLibrary()
    assert_logged(fmu_log, "fmi2Instantiate")


def test_bad_resource_location_does_not_crash(unzipdir, md, fmu_log):
    """A resource URI that points nowhere: NULL from fmi2Instantiate or an
    error by the end of initialisation are both fine; a crash is not."""
    q = Quad(unzipdir, md, "bad_resources", instantiate=False)
    component = q.fmu.fmi2Instantiate(b"bad_resources", 1, md.guid.encode(),
                                      b"file:///nonexistent/quadrotor/resources",
                                      byref(quadfmu.CALLBACKS), 0, 0)
    if component is None:
        q.fmu.freeLibrary()
        assert fmu_log, "fmi2Instantiate returned NULL without saying why"
        return
    q.fmu.component = component
    try:
        q.initialize({"z0": -50.0})
        q.run(0, 10, H)
    except FMICallException as e:
        assert e.status >= fmi2Error
        assert fmu_log, f"{e.function} failed without a log message"
    finally:
        q.free()


# ---------------------------------------------------------------- doStep

# a step of exactly 0 is no misuse: it is taken and changes nothing
# (test_host_grids.py)
@pytest.mark.parametrize("h", [-0.001, -5e-324])
def test_do_step_negative_step_is_error(running, h, fmu_log):
    with pytest.raises(FMICallException) as excinfo:
        running.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=h)
    assert_error_status(excinfo, "fmi2DoStep")
    assert_logged(fmu_log, "fmi2DoStep")


def test_do_step_nan_step_is_error(running, fmu_log):
    with pytest.raises(FMICallException) as excinfo:
        running.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=math.nan)
    assert_error_status(excinfo, "fmi2DoStep")
    assert_logged(fmu_log, "fmi2DoStep")


def test_do_step_before_initialization_is_error(unzipdir, md, fmu_log):
    with Quad(unzipdir, md, "uninitialised") as q:
        with pytest.raises(FMICallException) as excinfo:
            q.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
        assert_error_status(excinfo, "fmi2DoStep")
        assert_logged(fmu_log, "fmi2DoStep")


# ---------------------------------------------------------------- setReal

def test_setting_an_output_is_error(running, fmu_log):
    with pytest.raises(FMICallException) as excinfo:
        running.set({"altitude": 10.0})
    assert_error_status(excinfo, "fmi2SetReal")
    assert_logged(fmu_log, "fmi2SetReal", "altitude")
    assert running.get("altitude") == 50.0, "the refused value was stored anyway"


def test_setting_an_output_during_initialization_is_error(unzipdir, md, fmu_log):
    with Quad(unzipdir, md, "init_output") as q:
        q.fmu.setupExperiment(startTime=0.0)
        q.fmu.enterInitializationMode()
        with pytest.raises(FMICallException) as excinfo:
            q.set({"thrust_1": 1.0})
        assert_error_status(excinfo, "fmi2SetReal")
        assert_logged(fmu_log, "fmi2SetReal", "thrust_1")


def test_setting_a_fixed_parameter_after_initialization_is_error(running, md, fmu_log):
    v = quadfmu.variable_map(md)["mass"]
    assert v.variability == "fixed", "docs/ARCHITECTURE.md §5: physical parameters are fixed"
    with pytest.raises(FMICallException) as excinfo:
        running.set({"mass": 2.0})
    assert_error_status(excinfo, "fmi2SetReal")
    assert_logged(fmu_log, "fmi2SetReal", "mass")


def test_nan_input_is_error(running, fmu_log):
    """NaN on omega_cmd_1: refused by fmi2SetReal, or at the latest by the
    next fmi2DoStep; either way an error naming the function and input."""
    with pytest.raises(FMICallException) as excinfo:
        running.set({"omega_cmd_1": math.nan})
        running.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    e = excinfo.value
    assert e.function in ("fmi2SetReal", "fmi2DoStep")
    assert e.status == fmi2Error, f"{e.function} returned status {e.status}"
    assert_logged(fmu_log, e.function, "omega_cmd_1")
    alt = running.get("altitude")
    assert not math.isnan(alt), "the NaN reached the state"


def test_nan_parameter_is_error(unzipdir, md, fmu_log):
    """NaN mass in initialization mode: refused by fmi2SetReal or by
    fmi2ExitInitializationMode."""
    with Quad(unzipdir, md, "nan_parameter") as q:
        q.fmu.setupExperiment(startTime=0.0)
        q.fmu.enterInitializationMode()
        with pytest.raises(FMICallException) as excinfo:
            q.set({"mass": math.nan})
            q.fmu.exitInitializationMode()
        e = excinfo.value
        assert e.function in ("fmi2SetReal", "fmi2ExitInitializationMode")
        assert e.status == fmi2Error, f"{e.function} returned status {e.status}"
        assert_logged(fmu_log, e.function, "mass")


# ---------------------------------------------------------------- value references

def _api_type(v):
    """The fmi2Get*/fmi2Set* family of a variable (Enumerations use Integer's)."""
    return "Integer" if v.type == "Enumeration" else v.type


def _unknown_vr(md, type_):
    used = [v.valueReference for v in md.modelVariables if _api_type(v) == type_]
    return max(used, default=0) + 1000


@pytest.mark.parametrize("call", ["getReal", "setReal"])
def test_unknown_real_value_reference_is_error(running, md, call, fmu_log):
    vr = _unknown_vr(md, "Real")
    fn = running.fmu.getReal if call == "getReal" else (lambda vrs: running.fmu.setReal(vrs, [1.0]))
    with pytest.raises(FMICallException) as excinfo:
        fn([vr])
    assert_error_status(excinfo, f"fmi2{call[0].upper()}{call[1:]}")
    assert_logged(fmu_log, f"fmi2{call[0].upper()}{call[1:]}", str(vr))


@pytest.mark.parametrize("type_,function", [
    ("Integer", "fmi2GetInteger"),
    ("Boolean", "fmi2GetBoolean"),
    ("String", "fmi2GetString"),
])
def test_unknown_value_reference_other_types_is_error(running, md, type_, function, fmu_log):
    vr = _unknown_vr(md, type_)
    getter = {"Integer": running.fmu.getInteger, "Boolean": running.fmu.getBoolean,
              "String": running.fmu.getString}[type_]
    with pytest.raises(FMICallException) as excinfo:
        getter([vr])
    assert_error_status(excinfo, function)
    assert_logged(fmu_log, function, str(vr))


def test_value_reference_of_another_type_is_error(running, md, fmu_log):
    """A Real-only value reference used with fmi2GetInteger (no Integer has
    it) must be refused, not answered from some other table."""
    ints = {v.valueReference for v in md.modelVariables if _api_type(v) == "Integer"}
    reals = [v for v in md.modelVariables if v.type == "Real" and v.valueReference not in ints]
    assert reals, "every Real value reference is also an Integer one"
    vr = reals[0].valueReference
    with pytest.raises(FMICallException) as excinfo:
        running.fmu.getInteger([vr])
    assert_error_status(excinfo, "fmi2GetInteger")
    assert_logged(fmu_log, "fmi2GetInteger", str(vr))


def test_instance_still_usable_for_reset_after_error(running, md, fmu_log):
    """After fmi2Error, fmi2Reset brings the instance back to a usable state."""
    with pytest.raises(FMICallException):
        running.set({"altitude": 1.0})
    running.fmu.reset()
    running.initialize({"z0": -50.0})
    running.run(0, 100, H)
    assert abs(running.get("altitude") - 50.0) <= 1e-3  # hover bound of the contract


# ---------------------------------------------------------------- NULL and empty arguments

def test_zero_length_calls_with_null_arrays_are_ok(running):
    """nvr = 0 with NULL arrays is a legal no-op for every get/set function
    (FMI Library and others do call it so). A Rust slice made from a NULL
    pointer would be undefined behaviour even at length 0."""
    fmu, c = running.fmu, running.fmu.component
    for function in ["fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString",
                     "fmi2SetReal", "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString"]:
        status = getattr(fmu, function)(c, None, 0, None)
        assert status == quadfmu.fmi2OK, f"{function}(c, NULL, 0, NULL) returned {status}"
    running.run(0, 1, H)  # and the instance still steps


def test_null_value_array_with_nonzero_length_is_error(running, md, fmu_log):
    vr = (fmi2ValueReference * 1)(running.vr("altitude"))
    with pytest.raises(FMICallException) as excinfo:
        running.fmu.fmi2GetReal(running.fmu.component, vr, 1, None)
    assert_error_status(excinfo, "fmi2GetReal")
    assert_logged(fmu_log, "fmi2GetReal")


def test_null_string_value_is_error(unzipdir, md, fmu_log):
    with Quad(unzipdir, md, "null_string") as q:
        q.fmu.setupExperiment(startTime=0.0)
        q.fmu.enterInitializationMode()
        vr = (fmi2ValueReference * 1)(q.vr("loadmap_file"))
        value = (fmi2String * 1)(None)
        with pytest.raises(FMICallException) as excinfo:
            q.fmu.fmi2SetString(q.fmu.component, vr, 1, value)
        assert_error_status(excinfo, "fmi2SetString")
        assert_logged(fmu_log, "fmi2SetString", "loadmap_file")


def test_instantiate_without_callbacks_returns_null(unzipdir, md):
    q = Quad(unzipdir, md, "no_callbacks", instantiate=False)
    resources = (unzipdir / "resources").as_uri().encode()
    component = q.fmu.fmi2Instantiate(b"no_callbacks", 1, md.guid.encode(), resources, None, 0, 0)
    assert component is None
    q.fmu.freeLibrary()


def test_instantiate_with_null_guid_returns_null(unzipdir, md, fmu_log):
    q = Quad(unzipdir, md, "null_guid", instantiate=False)
    resources = (unzipdir / "resources").as_uri().encode()
    component = q.fmu.fmi2Instantiate(b"null_guid", 1, None, resources,
                                      byref(quadfmu.CALLBACKS), 0, 0)
    assert component is None
    q.fmu.freeLibrary()
    assert_logged(fmu_log, "fmi2Instantiate")


def test_free_instance_null_is_ignored(unzipdir, md, fmu_log):
    """FMI 2.0: fmi2FreeInstance(NULL) is ignored: it returns (the test runs
    in a forked child, so a crash would fail it), reports no error, and a
    live instance of the same loaded library flies on as if it had not been
    made: bit-identical to the same flight without it."""
    names = quadfmu.STATE_OUTPUTS
    schedule = quadfmu.manoeuvre(0, quadfmu.hover_speed(md))
    with Quad(unzipdir, md, "plain") as plain:
        plain.initialize({"z0": -50.0})
        expected = plain.run(0, 20, H, schedule, names)
    with Quad(unzipdir, md, "free_null") as q:
        q.initialize({"z0": -50.0})
        first = q.run(0, 10, H, schedule, names)
        q.fmu.fmi2FreeInstance(None)
        rest = q.run(10, 10, H, schedule, names)
    assert quadfmu.same_bits(np.vstack([first, rest]), expected), \
        quadfmu.first_difference(np.vstack([first, rest]), expected, names)
    assert [m for m in fmu_log if m.status >= quadfmu.fmi2Warning] == [], "\n".join(map(str, fmu_log))


def test_free_null_fmu_state_is_ignored(running):
    """fmi2FreeFMUstate with *FMUstate == NULL is a no-op returning fmi2OK."""
    state = fmi2FMUstate()  # NULL
    assert running.fmu.fmi2FreeFMUstate(running.fmu.component, byref(state)) == quadfmu.fmi2OK
    running.run(0, 1, H)


# ---------------------------------------------------------------- serialized states

@pytest.fixture
def blob(running):
    state = running.fmu.getFMUstate()
    data = running.fmu.serializeFMUstate(state)
    running.fmu.freeFMUstate(state)
    return data


@pytest.mark.parametrize("damage", ["empty", "truncated", "one_byte_short", "extended",
                                    "header_flipped", "garbage"])
def test_deserializing_a_damaged_state_is_error(running, blob, damage, fmu_log):
    """A serialized state that is empty, cut, padded or overwritten must be
    refused by fmi2DeSerializeFMUstate (the format must carry enough framing
    to tell), and the instance must be unharmed."""
    damaged = {
        "empty": b"",
        "truncated": blob[: len(blob) // 2],
        "one_byte_short": blob[:-1],
        "extended": blob + b"\0" * 8,
        "header_flipped": bytes(b ^ 0xFF for b in blob[:8]) + blob[8:],
        "garbage": bytes((i * 37 + 11) % 256 for i in range(len(blob))),
    }[damage]
    with pytest.raises(FMICallException) as excinfo:
        running.fmu.deSerializeFMUstate(damaged)
    assert_error_status(excinfo, "fmi2DeSerializeFMUstate")
    assert_logged(fmu_log, "fmi2DeSerializeFMUstate")


# ---------------------------------------------------------------- debug logging

def test_set_debug_logging_known_categories_is_ok(running, md):
    names = [c.name for c in md.logCategories]
    assert names, "no <LogCategories> in modelDescription.xml"
    running.fmu.setDebugLogging(True, names)
    running.fmu.setDebugLogging(True, [])  # all categories
    running.fmu.setDebugLogging(False, [])
    running.run(0, 1, H)


def test_set_debug_logging_unknown_category_is_reported(running, fmu_log):
    """An unknown category is at least a warning naming the category."""
    cats = (fmi2String * 1)(b"noSuchCategory")
    try:
        status = running.fmu.fmi2SetDebugLogging(running.fmu.component, 1, 1, cats)
    except FMICallException as e:
        status = e.status
    assert status in (quadfmu.fmi2Warning, fmi2Error), f"fmi2SetDebugLogging returned {status}"
    assert_logged(fmu_log, "fmi2SetDebugLogging", "noSuchCategory")


# ---------------------------------------------------------------- stdout/stderr

def test_fmu_writes_nothing_to_stdout_or_stderr(unzipdir, md, capfd):
    """An FMU reports through the logger callback only. Anything else on the
    process's stdout/stderr (a Rust panic message caught by catch_unwind, a
    debug print) would land in the importer's console. Drives a normal run
    and a series of misuses, then checks the captured file descriptors hold
    nothing but this harness's own "[FMU log]" lines."""
    capfd.readouterr()
    with Quad(unzipdir, md, "quiet") as q:
        q.initialize({"z0": -50.0})
        q.run(0, 100, H, quadfmu.manoeuvre(0, quadfmu.hover_speed(md)))
        state = q.fmu.getFMUstate()
        blob = q.fmu.serializeFMUstate(state)
        q.fmu.freeFMUstate(state)
        for misuse in [
            lambda: q.set({"altitude": 1.0}),
            lambda: q.fmu.doStep(0.1, -1.0),
            lambda: q.set({"omega_cmd_1": math.nan}),
            lambda: q.fmu.getReal([_unknown_vr(md, "Real")]),
            lambda: q.fmu.deSerializeFMUstate(blob[:-3]),
        ]:
            with pytest.raises(FMICallException):
                misuse()
            q.fmu.reset()
            q.initialize({"z0": -50.0})
    wrong = Quad(unzipdir, md, "quiet_guid", guid=BOGUS_GUID, instantiate=False)
    with pytest.raises(Exception):
        wrong.fmu.instantiate(callbacks=quadfmu.CALLBACKS)
    wrong.fmu.freeLibrary()
    out, err = capfd.readouterr()
    stray = [line for line in (out + err).splitlines() if line.strip() and not line.startswith("[FMU log]")]
    assert stray == [], "the FMU wrote to stdout/stderr itself:\n" + "\n".join(stray)

