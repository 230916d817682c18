"""The powertrain (docs/ARCHITECTURE.md §2.8) through the packaged FMUs and
the project's master (`quadrotor-fmu cosim`, 1 ms, Quadrotor.fmu with
`powertrain = true` and Autopilot.fmu): hover until the battery's cut-off,
and the evaluation manoeuvre on a full and on a nearly empty pack. The
in-process tests (crates/plant/tests/powertrain.rs,
crates/cli/tests/powertrain_scenarios.rs) check the same physics without
the C boundary; here the packaged binaries, their start values and the
master carry it."""
from __future__ import annotations

import math

import numpy as np
from fmpy import read_model_description

from cosim_helpers import REPO, cli, read_csv

FMU = REPO / "target" / "fmu" / "Quadrotor.fmu"


def start(name: str) -> float:
    """The packaged plant's start value of `name`."""
    v = next(v for v in read_model_description(str(FMU)).modelVariables if v.name == name)
    return float(v.start)


def cell_open_circuit_voltage(s: float) -> float:
    """Chen & Rincón-Mora (2006) eq. 1, the plant's LiPo curve, written
    from the paper's coefficients [V]."""
    return -1.031 * math.exp(-35.0 * s) + 3.685 + 0.2156 * s - 0.1178 * s * s + 0.3201 * s ** 3


def test_hover_to_cut_off_lasts_capacity_times_voltage_over_hover_power(tmp_path):
    """Hover at 50 m (the built-in scenario hover_to_cut_off) until the pack
    reaches its cut-off: the flight time within 5 % of capacity × mean
    open-circuit voltage / hover power (the issue's target; the estimate is
    an upper bound, the pack's losses and the charge left at the cut-off
    make the flight shorter: measured −3 %), the altitude held within 1 cm
    until then (the speed controllers hold the rotor speeds as the pack
    sags), and the vehicle sinking after it (the controllers give no more
    than holds the cut-off voltage)."""
    csv = tmp_path / "cut.csv"
    cli("cosim", "hover_to_cut_off", "--csv", str(csv), timeout=900)
    names, t, rows = read_csv(csv)
    col = {n: rows[:, names.index(n)] for n in names}
    volts, amps, alt = col["plant.battery_voltage"], col["plant.battery_current"], col["plant.altitude"]
    series = start("battery_cells_series")
    capacity = start("battery_cell_capacity") * start("battery_cells_parallel")
    cutoff = series * start("battery_cell_cutoff")
    # the mean open-circuit voltage by Simpson's rule (1000 intervals: the
    # curve's e^(−35 s) is resolved to 1e-9)
    n = 1000
    s = np.linspace(0.0, 1.0, n + 1)
    w = np.ones(n + 1)
    w[1:-1:2], w[2:-1:2] = 4.0, 2.0
    mean_voltage = series * float(np.dot(w, [cell_open_circuit_voltage(x) for x in s])) / (3 * n)
    k10 = int(np.searchsorted(t, 10.0))
    hover_power = volts[k10] * amps[k10]
    estimate = capacity * mean_voltage / hover_power
    reached = np.nonzero(volts <= cutoff * (1 + 1e-9))[0]
    assert reached.size, f"no cut-off within {t[-1]} s (estimate {estimate:.0f} s)"
    t_cut = t[reached[0]]
    ratio = t_cut / estimate
    print(f"hover to cut-off: {t_cut:.0f} s against {estimate:.1f} s ({100 * (ratio - 1):.1f} %), "
          f"hover power {hover_power:.1f} W, soc at cut-off {col['plant.battery_soc'][reached[0]]:.4f}")
    assert 0.95 <= ratio < 1.0, ratio
    before = t < t_cut - 1.0
    assert np.max(np.abs(alt[before] - 50.0)) < 0.01, np.max(np.abs(alt[before] - 50.0))
    assert alt[-1] < 50.0 - 1.0, alt[-1]


def max_altitude_error(csv):
    names, t, rows = read_csv(csv)
    alt, hold = rows[:, names.index("plant.altitude")], rows[:, names.index("autopilot.altitude_hold")]
    return float(np.max(np.abs(alt - hold)))


def test_the_evaluation_manoeuvre_on_a_full_and_on_a_nearly_empty_pack(tmp_path):
    """The evaluation manoeuvre (45°/45°, the rotors near 1130 rad/s for
    8 s) with the powertrain on: on a full pack the default motors and pack
    give what it asks, and the flight is the lag model's (max |Δh| within
    1 cm: the speed controllers' closed loop is the lag, exactly for
    Q ∝ Ω²); on a pack at 5 % the controllers saturate and the vehicle
    loses the height by the tens of metres (in-process: 429 m)."""
    lag, full, empty = (tmp_path / f"{n}.csv" for n in ("lag", "full", "empty"))
    cli("cosim", "evaluation", "--csv", str(lag))
    cli("cosim", "evaluation", "--set", "plant.powertrain=true", "--csv", str(full))
    cli("cosim", "evaluation", "--set", "plant.powertrain=true", "--set", "plant.battery_initial_soc=0.05",
        "--csv", str(empty))
    e_lag, e_full, e_empty = (max_altitude_error(f) for f in (lag, full, empty))
    print(f"evaluation max |dh|: lag {e_lag:.3f} m, powertrain full pack {e_full:.3f} m, 5 % pack {e_empty:.1f} m")
    assert abs(e_full - e_lag) < 0.01, (e_full, e_lag)
    assert e_empty > 10.0, e_empty
