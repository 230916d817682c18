"""Two independent co-simulation engines load and run each plant FMU
(Quadrotor.fmu and QuadrotorLinear.fmu): libcosim (OSP, through libcosimpy;
parses the FMU with FMI Library) and Ecos (through ecospy; parses it with
fmi4c). Each: load, z0 = -50, 1 s of 1 ms steps, read the altitude."""
import math
import re

import pytest

# a crash inside the FMU fails only the test that caused it (conftest.py)
pytestmark = pytest.mark.isolated

# libcosim/Ecos write their log lines ("[...] [error] ...") from C++ straight
# to the process's stdout/stderr, so capfd (file-descriptor capture) is used.
ERROR_LINE = re.compile(r"\[(error|err|fatal|critical)\]", re.IGNORECASE)

# Hover from 50 m for 1 s: within the 1 mm bound of the 10 s hover test.
ALTITUDE_TOL = 1e-3
# symmetric hover: no moment, so attitude stays at round-off level
LEVEL_TOL = 1e-9


def error_lines(text):
    return [line for line in text.splitlines() if ERROR_LINE.search(line)]


def test_libcosimpy_runs_the_fmu(plant_fmu, capfd):
    fmu_path, md = plant_fmu
    from libcosimpy.CosimEnums import CosimErrorCode
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    from libcosimpy._internal import get_last_error_message

    log_output_level(CosimLogLevel.WARNING)
    vars_ = {v.name: v for v in md.modelVariables}

    execution = CosimExecution.from_step_size(step_size=1_000_000)  # ns: 1 ms
    slave = CosimLocalSlave(fmu_path=str(fmu_path), instance_name="quad")
    index = execution.add_local_slave(local_slave=slave)
    assert index >= 0, f"add_local_slave failed: {get_last_error_message()}"

    # FMI Library's view of the variables must agree with fmpy's
    seen = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    for name, v in vars_.items():
        assert seen.get(name) == v.valueReference, f"libcosim sees {name} as {seen.get(name)}"

    assert execution.real_initial_value(index, vars_["z0"].valueReference, -50.0), \
        get_last_error_message()
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)

    assert execution.step(step_count=1000), f"step failed: {get_last_error_message()}"
    status = execution.status()
    assert status.error_code == CosimErrorCode.SUCCESS.value
    assert status.current_time == 1_000_000_000

    names = ["altitude", "phi", "theta", "psi"]
    alt, phi, theta, psi = observer.last_real_values(
        slave_index=index, variable_references=[vars_[n].valueReference for n in names])
    print(f"libcosim t=1 s: altitude={alt!r} phi={phi!r} theta={theta!r} psi={psi!r}")
    assert math.isfinite(alt) and abs(alt - 50.0) <= ALTITUDE_TOL
    assert max(abs(phi), abs(theta), abs(psi)) <= LEVEL_TOL

    del observer, execution, slave
    out, err = capfd.readouterr()
    print(out, err)
    assert error_lines(out + err) == [], "libcosim logged errors"


def test_ecospy_runs_the_fmu(plant_fmu, capfd):
    fmu_path, md = plant_fmu
    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure

    EcosLib.set_log_level("warn")
    with EcosSimulationStructure() as ss:
        ss.add_model("quad", str(fmu_path))  # raises with Ecos' last error on failure
        assert ss.add_parameter_set("init", {"quad::z0": -50.0})
        with EcosSimulation(structure=ss, step_size=1e-3) as sim:
            assert sim.init(parameter_set="init"), EcosLib.get_last_error()
            t = sim.step(1000)
            # Ecos accumulates t += h: 1000 additions of 0.001 err by ~1e-13
            assert math.isclose(t, 1.0, rel_tol=0, abs_tol=1e-9)
            alt = sim.get_real("quad::altitude")
            phi = sim.get_real("quad::phi")
            theta = sim.get_real("quad::theta")
            z0 = sim.get_real("quad::z0")
            print(f"ecos t={t!r}: altitude={alt!r} phi={phi!r} theta={theta!r}")
            assert z0 == -50.0, "the parameter set was not applied"
            assert math.isfinite(alt) and abs(alt - 50.0) <= ALTITUDE_TOL
            assert max(abs(phi), abs(theta)) <= LEVEL_TOL
            with pytest.raises(Exception):
                sim.get_real("quad::no_such_variable")  # the engine really resolves names
            sim.terminate()

    out, err = capfd.readouterr()
    print(out, err)
    assert error_lines(out + err) == [], "Ecos logged errors"
