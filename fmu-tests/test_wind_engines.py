"""Same seed, same wind in every importer (docs/ARCHITECTURE.md §14.5):
Wind.fmu flown 1 s in 1 ms steps with its defaults (light turbulence, seed 1)
by fmpy, libcosim (libcosimpy, FMI Library) and Ecos (ecospy, fmi4c) gives
the same wind_n, wind_e, wind_d at t = 1 s, bit for bit."""
import pytest
from fmpy import read_model_description, simulate_fmu

# a crash inside the FMU fails only the test that caused it (conftest.py)
pytestmark = pytest.mark.isolated

WIND = ["wind_n", "wind_e", "wind_d"]


def _fmpy(path):
    r = simulate_fmu(str(path), stop_time=1.0, step_size=0.001, output_interval=0.001, output=WIND)
    assert abs(r["time"][-1] - 1.0) < 1e-9
    return [float(r[n][-1]) for n in WIND]


def test_libcosim_and_ecos_see_fmpys_wind(wind_fmu_path):
    from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    from libcosimpy._internal import get_last_error_message

    want = _fmpy(wind_fmu_path)
    assert all(w != 0.0 for w in want), "non-vacuous: the default wind blows"
    vrs = {v.name: v.valueReference for v in read_model_description(str(wind_fmu_path)).modelVariables}

    execution = CosimExecution.from_step_size(step_size=1_000_000)  # ns: 1 ms
    slave = CosimLocalSlave(fmu_path=str(wind_fmu_path), instance_name="wind")
    index = execution.add_local_slave(local_slave=slave)
    assert index >= 0, get_last_error_message()
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer=observer)
    assert execution.step(step_count=1000), get_last_error_message()
    libcosim = observer.last_real_values(slave_index=index, variable_references=[vrs[n] for n in WIND])
    del observer, execution, slave
    assert list(libcosim) == want, (libcosim, want)

    EcosLib.set_log_level("warn")
    with EcosSimulationStructure() as ss:
        ss.add_model("wind", str(wind_fmu_path))
        with EcosSimulation(structure=ss, step_size=1e-3) as sim:
            assert sim.init(), EcosLib.get_last_error()
            sim.step(1000)
            ecos = [sim.get_real(f"wind::{n}") for n in WIND]
            sim.terminate()
    assert ecos == want, (ecos, want)
