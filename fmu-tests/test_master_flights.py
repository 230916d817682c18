"""The flights of examples/scenarios/ through the project's master
(`quadrotor-fmu cosim`) with Quadrotor.fmu and Autopilot.fmu, checked against what the
operator demanded.

The bounds are requirements on a working autopilot (written before it
existed), not measurements of it: a demand held within a few per cent after
a settling time of several seconds; each says why.
"""
import math

import numpy as np
import pytest

from cosim_helpers import SCENARIOS, example, fmu_dir_with, master_run


def fly(name, fmus, tmp_path, *sets):
    names, t, rows = master_run(SCENARIOS / f"{name}.toml", fmus, tmp_path / f"{name}.csv", *sets)
    return t, {n: rows[:, j] for j, n in enumerate(names)}


def at(t, series, when):
    return series[int(np.argmin(np.abs(t - when)))]


def test_hover_is_held(tmp_path, fmu_path, ap_fmu_path):
    t, c = fly("hover", fmu_dir_with(tmp_path / "fmus", fmu_path, ap_fmu_path), tmp_path)
    # the vehicle starts trimmed at rest: an altitude/position hold that lets
    # it wander by more than 5 cm in 20 s of still air is not holding
    assert np.max(np.abs(c["plant.altitude"] - 50.0)) < 0.05
    assert np.max(np.hypot(c["plant.x"], c["plant.y"])) < 0.05
    assert np.max(np.abs(c["plant.psi"])) < math.radians(0.1)


def test_velocity_flight_accelerates_turns_and_stops(tmp_path, fmu_path, ap_fmu_path):
    t, c = fly("velocity_flight", fmu_dir_with(tmp_path / "fmus", fmu_path, ap_fmu_path), tmp_path)
    speed = np.hypot(c["plant.v_n"], c["plant.v_e"])
    # 6 s after the end of the 0 -> 10 m/s ramp: within 5 % of the demand, northbound
    assert abs(at(t, speed, 12.0) - 10.0) < 0.5
    assert abs(at(t, c["plant.v_e"], 12.0)) < 0.5
    # 6 s after the 90 deg turn: heading east within 2 deg, still at speed
    assert abs(at(t, c["plant.psi"], 24.0) - math.pi / 2) < math.radians(2)
    assert abs(at(t, c["plant.v_e"], 24.0) - 10.0) < 0.5
    # 15 s after the stop demand: at rest
    assert at(t, speed, 45.0) < 0.2
    # the flight level is held through all of it (climb_rate_ref = 0)
    assert np.max(np.abs(c["plant.altitude"] - 50.0)) < 1.0


def test_climb_then_hold_the_new_altitude(tmp_path, fmu_path, ap_fmu_path):
    t, c = fly("climb_and_hold", fmu_dir_with(tmp_path / "fmus", fmu_path, ap_fmu_path), tmp_path)
    climb = -c["plant.v_d"]
    # mid-climb, 5 s after the ramp to 2 m/s: within 10 % of it
    assert abs(at(t, climb, 8.0) - 2.0) < 0.2
    # held where the demand became zero: 50 m + ~20 m (less the lag of the ramps)
    hold = at(t, c["autopilot.altitude_hold"], 30.0)
    assert 68.0 < hold < 72.0
    assert abs(at(t, c["plant.altitude"], 30.0) - hold) < 0.1


def test_enhanced_autopilot_lowers_both_ises(tmp_path, fmu_path, ap_fmu_path):
    """The paper's finding (Table 1): ISE of altitude and azimuth much lower
    with the enhancements."""
    fmus = fmu_dir_with(tmp_path / "fmus", fmu_path, ap_fmu_path)
    fmpy_cosim = example("fmpy_cosim")
    results = {}
    for label, on in (("basic", "false"), ("enhanced", "true")):
        names, t, rows = master_run(SCENARIOS / "evaluation.toml", fmus, tmp_path / f"{label}.csv",
                                    f"autopilot.enhanced_altitude={on}", f"autopilot.enhanced_azimuth={on}")
        results[label] = fmpy_cosim.metrics(names, t, rows)
    b, e = results["basic"], results["enhanced"]
    print(results)
    assert e["ise_altitude"] < b["ise_altitude"]
    assert e["ise_azimuth"] < b["ise_azimuth"]
