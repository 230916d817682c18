"""The co-simulation examples a user copies run as documented:
examples/fmpy_cosim.py, examples/libcosim_cosim.py, examples/ecos_cosim.py,
examples/c_host/cosim_hover.c, and `cargo xtask demo` (whose table is
checked against a second run through fmpy).

Each example runs on the plant alone (a scenario file, or an SSP built from
one) and on the two FMUs (the evaluation manoeuvre, the C host's hover).
"""
import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import fmpy
import pytest

from cosim_helpers import EXAMPLES, REPO, SCENARIOS, cli, example, fmu_dir_with, load_scenario, read_csv, xtask

FMI_HEADERS = Path(fmpy.__file__).resolve().parent / "c-code"


@pytest.fixture(scope="module")
def fmu_dir(fmu_path, mn_fmu_path, tmp_path_factory):
    return fmu_dir_with(tmp_path_factory.mktemp("fmus"), fmu_path, mn_fmu_path)


def run_example(*args, timeout=300):
    proc = subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True, timeout=timeout)
    print(proc.stdout, proc.stderr)
    assert proc.returncode == 0, f"{args[0]} exited {proc.returncode}:\n{proc.stdout}{proc.stderr}"
    return proc.stdout


def test_fmpy_cosim_example_flies_a_scenario_file(fmu_dir, tmp_path):
    out = tmp_path / "run.csv"
    run_example(EXAMPLES / "fmpy_cosim.py", SCENARIOS / "plant_rotor_step.toml", "--fmu-dir", fmu_dir,
                "--csv", out, "--set", "plant.z0=-60.0")
    names, t, rows = read_csv(out)
    assert len(t) == 3001 and t[-1] == 3.0, "t0 and 3000 steps of 1 ms"
    alt = rows[:, names.index("plant.altitude")]
    assert alt[0] == 60.0, "--set overrides the scenario's z0"
    phi, theta = rows[-1, names.index("plant.phi")], rows[-1, names.index("plant.theta")]
    assert phi < 0 < theta, "rotor 1 faster: roll left, pitch up (docs/ARCHITECTURE.md §1)"


@pytest.fixture(scope="module", params=["manoeuvre", "series-outside"])
def rotor_step_ssp(request, fmu_dir, tmp_path_factory):
    """The plant_rotor_step archive: self-contained (its series played by
    Manoeuvre.fmu), and with the series left to the script."""
    ssp = tmp_path_factory.mktemp("ssp") / "plant_rotor_step.ssp"
    flags = ["--series-outside"] if request.param == "series-outside" else []
    cli("ssp", str(SCENARIOS / "plant_rotor_step.toml"), "--fmu-dir", str(fmu_dir), "--out", str(ssp), *flags)
    return ssp


def test_libcosim_example_initial_values_override_the_parameter_set(rotor_step_ssp, tmp_path):
    out = tmp_path / "run.csv"
    run_example(EXAMPLES / "libcosim_cosim.py", "--ssp", rotor_step_ssp, "--scenario",
                SCENARIOS / "plant_rotor_step.toml", "--csv", out, "--set", "plant.z0=-60.0")
    names, _, rows = read_csv(out)
    # 1 ms after a start at 60 m in hover: within 1 mm of it
    assert abs(rows[0, names.index("plant.altitude")] - 60.0) < 1e-3


@pytest.mark.parametrize("script", ["libcosim_cosim.py", "ecos_cosim.py"])
def test_ssp_examples_fly_an_ssp_archive(script, rotor_step_ssp, tmp_path):
    out = tmp_path / "run.csv"
    run_example(EXAMPLES / script, "--ssp", rotor_step_ssp, "--scenario", SCENARIOS / "plant_rotor_step.toml",
                "--csv", out)
    names, t, rows = read_csv(out)
    assert len(t) == 3000 and math.isclose(t[-1], 3.0), "one row after each of the 3000 steps"
    # the SSP's parameter set reached the FMU (z0 = -50), and the series
    # (played by Manoeuvre.fmu, or driven by the script) reached the input
    # (omega_cmd_1 ramps to 605)
    assert abs(rows[0, names.index("plant.altitude")] - 50.0) < 1e-3
    assert rows[-1, names.index("plant.omega_1")] == pytest.approx(605.0, abs=1e-6)


@pytest.fixture(scope="module")
def cosim_hover_binary(tmp_path_factory):
    """examples/c_host/cosim_hover.c compiled against the official headers."""
    gcc = shutil.which("gcc")
    assert gcc, "gcc is needed to build the C host"
    exe = tmp_path_factory.mktemp("c_host") / "cosim_hover"
    cmd = [gcc, "-std=c11", "-O1", "-Wall", "-Wextra", "-Werror", f"-I{FMI_HEADERS}", "-o", str(exe),
           str(EXAMPLES / "c_host" / "cosim_hover.c"), "-ldl", "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, f"{' '.join(cmd)}\n{proc.stdout}{proc.stderr}"
    return exe


def test_c_host_cosim_refuses_a_missing_fmu_clearly(cosim_hover_binary, fmu_path, tmp_path):
    plant = tmp_path / "plant"
    fmpy.extract(str(fmu_path), str(plant))
    proc = subprocess.run([str(cosim_hover_binary), str(plant), str(tmp_path / "nothing")],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1
    assert "cannot open" in proc.stderr and "nothing/modelDescription.xml" in proc.stderr, proc.stderr


def test_c_host_cosim_hovers_with_both_fmus(cosim_hover_binary, fmu_path, ap_fmu_path, tmp_path):
    dirs = []
    for f in (fmu_path, ap_fmu_path):
        d = tmp_path / "with space" / f.stem
        fmpy.extract(str(f), str(d))
        dirs.append(str(d))
    proc = subprocess.run([str(cosim_hover_binary), *dirs, "20"], capture_output=True, text=True, timeout=120)
    print(proc.stdout, proc.stderr)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.rstrip().endswith("COSIM HOVER PASS")


# a whole 40 s flight in Python plus its figures: minutes on a loaded
# 2-core machine, not a hang (the file default of 180 s is for hangs)
@pytest.mark.timeout(900)
def test_fmpy_cosim_example_evaluation_writes_the_figures(fmu_path, ap_fmu_path, tmp_path):
    fmus = fmu_dir_with(tmp_path / "fmus", fmu_path, ap_fmu_path)
    out = tmp_path / "out"
    text = run_example(EXAMPLES / "fmpy_cosim.py", "--fmu-dir", fmus, "--out", out, timeout=900)
    assert "ise_altitude" in text and "ise_azimuth" in text
    for stem in ("fig15_roll", "fig16_pitch", "fig17_horizontal_speed", "fig18_inclination", "fig19_altitude",
                 "fig20_azimuth"):
        assert (out / f"{stem}.png").stat().st_size > 10_000


@pytest.mark.parametrize("script", ["libcosim_cosim.py", "ecos_cosim.py"])
def test_ssp_examples_fly_the_evaluation_archive(script, fmu_path, ap_fmu_path, mn_fmu_path, tmp_path):
    fmus = fmu_dir_with(tmp_path / "fmus", fmu_path, ap_fmu_path, mn_fmu_path)
    ssp = tmp_path / "QuadrotorSystem.ssp"
    cli("ssp", "--fmu-dir", str(fmus), "--out", str(ssp))
    out = tmp_path / "run.csv"
    run_example(EXAMPLES / script, "--ssp", ssp, "--csv", out, timeout=900)
    names, t, rows = read_csv(out)
    assert len(t) == 40_000
    # the manoeuvre happened: 45 deg of roll demanded, and reached
    assert max(rows[:, names.index("plant.phi")]) > math.radians(40)


# the demo (five flights) and five fmpy flights: see above
@pytest.mark.timeout(900)
def test_demo_table_matches_a_second_run_through_fmpy(tmp_path):
    """`cargo xtask demo`'s numbers (target/demo/table.json) against the
    same manoeuvre flown by examples/fmpy_cosim.py in the master's call
    order: the trajectories are identical to the bit, so the metrics differ
    only by summation order (numpy's pairwise vs a running sum): 1e-12
    relative."""
    xtask("demo", timeout=900)
    table = json.loads((REPO / "target" / "demo" / "table.json").read_text())
    # the demo's replay page (from its 1 ms recordings) is the page that
    # `quadrotor-fmu replay` writes from the CSVs and table.json it left
    # (test_replay_page.py drives such a page in a browser)
    again = tmp_path / "replay.html"
    cli("replay", "--from", str(REPO / "target" / "demo"), "--out", str(again))
    assert again.read_bytes() == (REPO / "target" / "demo" / "replay.html").read_bytes()
    fmpy_cosim = example("fmpy_cosim")
    base = load_scenario(SCENARIOS / "evaluation.toml")
    fmus = REPO / "target" / "fmu"
    for run in table["runs"]:
        s = fmpy_cosim.with_overrides(base, {
            "plant": {"rotor_model": run["rotor_model"]},
            "autopilot": {"enhanced_altitude": run["enhanced"], "enhanced_azimuth": run["enhanced"],
                          "enhanced_velocity": run["enhanced_velocity"]},
        })
        m = fmpy_cosim.metrics(*fmpy_cosim.run(s, fmus))
        for key, value in m.items():
            assert value == pytest.approx(run[key], rel=1e-12, abs=1e-15), f"{run['name']}: {key}"
