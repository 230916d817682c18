"""The same co-simulation through the project's master (crates/cosim, run by
`quadrotor-fmu cosim`), fmpy (examples/fmpy_cosim.py: FMU2Slave driven in the
master's call order), libcosim and Ecos (examples/libcosim_cosim.py and
examples/ecos_cosim.py, from the SSP archive `quadrotor-fmu ssp --series-outside`
builds, the scripts driving the series; the self-contained archives, whose
series Manoeuvre.fmu plays, are compared in test_ssp_tools.py).

Call orders (all four are Jacobi: within a step every slave gets the others'
outputs at t_k, then every slave steps from t_k to t_k + h; operator inputs
are set to their values at t_k before the step):
* fmpy replica: the master's calls one for one -> identical to the bit;
* Ecos: same order, t accumulated as t += h -> identical to the bit (the
  FMUs' dynamics do not depend on t, and the drift is far inside the FMU's
  1e-9 s check of the communication point);
* libcosim: same order; its clock is integer nanoseconds, so each step size
  reaches the FMU as a difference of converted time points, an ulp or so
  from 0.001 s -> agreement to round-off, ~1e-13 here, checked at the
  issue's 1e-9.
All of them pass connected values during initialization mode as the master
does (N passes for N slaves): two_plants tells, since the second plant's
rotors start at the commands it receives from the first then.
No importer reads outputs one step behind: the comparison shifted by one
step, printed for the record, differs at the 1e-4..1e-2 level.

The systems compared: the evaluation manoeuvre (plant + autopilot), the
plant alone with input series (plant_rotor_step), and two plants wired
rotor speed -> rotor command (fmu-tests/scenarios/two_plants.toml).
"""
import numpy as np
import pytest

from cosim_helpers import SCENARIOS, TEST_SCENARIOS, cli, example, fmu_dir_with, load_scenario, master_run

# libcosim and Ecos run native code in this process: a crash fails only its test
ISOLATED = pytest.mark.isolated

# The bound for importers with the same call order (altitude and
# azimuth within 1e-9 absolute); libcosim's nanosecond clock costs ~1e-13.
AGREEMENT = 1e-9

PLANT_SCENARIOS = [SCENARIOS / "plant_rotor_step.toml", TEST_SCENARIOS / "two_plants.toml"]


@pytest.fixture(scope="module")
def fmu_dir(fmu_path, tmp_path_factory):
    return fmu_dir_with(tmp_path_factory.mktemp("fmus"), fmu_path)


def _compare(label, names, mine, master, tol):
    worst = np.abs(mine - master).max(axis=0)
    shifted = np.abs(mine[1:] - master[:-1]).max()
    print(f"{label}: max |difference| per column {dict(zip(names, worst))}; one step shifted: {shifted:.3g}")
    assert mine.shape == master.shape
    if tol == 0:
        assert np.array_equal(mine, master), f"{label} differs from the master: {dict(zip(names, worst))}"
    else:
        assert worst.max() <= tol, f"{label} differs from the master: {dict(zip(names, worst))}"


@pytest.mark.parametrize("scenario", PLANT_SCENARIOS, ids=lambda p: p.stem)
def test_fmpy_in_the_masters_call_order_agrees_to_the_bit(scenario, fmu_dir, tmp_path):
    names, t, rows = master_run(scenario, fmu_dir, tmp_path / "master.csv")
    f_names, f_t, f_rows = example("fmpy_cosim").run(load_scenario(scenario), fmu_dir)
    assert f_names == names
    assert np.array_equal(f_t, t), "the same communication points t0 + k h"
    _compare("fmpy", names, f_rows, rows, 0)


@pytest.fixture(scope="module")
def ssps(fmu_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("ssp")
    built = {}
    for s in PLANT_SCENARIOS:
        built[s.stem] = out / f"{s.stem}.ssp"
        cli("ssp", str(s), "--fmu-dir", str(fmu_dir), "--out", str(built[s.stem]), "--series-outside")
    return built


@ISOLATED
@pytest.mark.parametrize("scenario", PLANT_SCENARIOS, ids=lambda p: p.stem)
def test_libcosim_runs_the_ssp_and_agrees(scenario, fmu_dir, ssps, tmp_path):
    names, _, rows = master_run(scenario, fmu_dir, tmp_path / "master.csv")
    l_names, l_t, l_rows = example("libcosim_cosim").run(ssps[scenario.stem], load_scenario(scenario))
    assert l_names == names
    _compare("libcosim", names, l_rows, rows[1:], AGREEMENT)


@ISOLATED
@pytest.mark.parametrize("scenario", PLANT_SCENARIOS, ids=lambda p: p.stem)
def test_ecos_runs_the_ssp_and_agrees_to_the_bit(scenario, fmu_dir, ssps, tmp_path):
    names, _, rows = master_run(scenario, fmu_dir, tmp_path / "master.csv")
    e_names, e_t, e_rows = example("ecos_cosim").run(ssps[scenario.stem], load_scenario(scenario))
    assert e_names == names
    _compare("ecos", names, e_rows, rows[1:], 0)


@ISOLATED
# four importers fly the 40 s evaluation: minutes on a loaded machine
@pytest.mark.timeout(900)
def test_evaluation_manoeuvre_agrees_across_importers(fmu_path, ap_fmu_path, tmp_path):
    fmus = fmu_dir_with(tmp_path / "fmus", fmu_path, ap_fmu_path)
    scenario = SCENARIOS / "evaluation.toml"
    names, _, rows = master_run(scenario, fmus, tmp_path / "master.csv")
    keep = [names.index("plant.altitude"), names.index("plant.psi")]
    _, _, f_rows = example("fmpy_cosim").run(load_scenario(scenario), fmus)
    _compare("fmpy", names, f_rows[:, keep], rows[:, keep], AGREEMENT)
    ssp = tmp_path / "QuadrotorSystem.ssp"
    cli("ssp", str(scenario), "--fmu-dir", str(fmus), "--out", str(ssp), "--series-outside")
    for name in ("libcosim_cosim", "ecos_cosim"):
        _, _, o_rows = example(name).run(ssp, load_scenario(scenario))
        _compare(name, names, o_rows[:, keep], rows[1:, keep], AGREEMENT)
