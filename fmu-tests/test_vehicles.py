"""The FMUs of the example vehicles (examples/vehicles/*.toml, built by
`cargo xtask test` into target/vehicles/<stem>/ with `quadrotor-fmu vehicle
build --autopilot-fmu`): fmpy's validation of the vehicle and of its tuned
autopilot, the plant alone hovering at its default inputs, and the vehicle
and its tuned autopilot flown as a pair through fmpy's FMU2Slave and
through the project's master. (fmu-manipulation-toolbox's checker, libcosim,
Ecos and the C host run on every vehicle FMU through conftest.py's
`plant_fmu` fixture, as on Quadrotor.fmu.)

Each vehicle FMU is a model variant of Quadrotor.fmu's binary: another
modelIdentifier and GUID, the same variables. Tolerances: the plant alone
starts at its hover speed and holds 50 m within 1 cm over 2 s (its trim is
the map's hover node to 0.01 rad/s: a residual acceleration of order 1e-4
m/s² at most); the pair holds the altitude within 5 cm through a 2 m/s
step, which it reaches within 5 % (the specifications the Rust tests check
in-process, here through the C ABI)."""
from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import VEHICLE_STEMS, vehicle_fmu
from cosim_helpers import REPO, cli, cli_binary, fmu_dir_with, read_csv

VEHICLES = REPO / "target" / "vehicles"


@pytest.fixture(params=VEHICLE_STEMS)
def vehicle(request):
    plant = vehicle_fmu(request.param)
    autopilot = plant.with_name(plant.stem + "Autopilot.fmu")
    if not autopilot.is_file():
        pytest.fail(f"{autopilot} is missing (built with --autopilot-fmu)", pytrace=False)
    return request.param, plant, autopilot


def test_fmpy_validates_the_vehicle_fmus(vehicle):
    from fmpy.validation import validate_fmu
    _, plant, autopilot = vehicle
    for f in (plant, autopilot):
        problems = validate_fmu(str(f))
        assert problems == [], f"{f.name}: {problems}"
        md = read_model_description(str(f))
        assert md.coSimulation.modelIdentifier == f.stem


def hover_alone(fmu: Path, tmp: Path) -> float:
    """The plant alone from 50 m at its default inputs (its hover speed):
    the largest altitude excursion over 2 s at 1 ms."""
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(str(fmu), str(tmp / fmu.stem))
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="alone")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setReal([vr["z0"]], [-50.0])
    s.exitInitializationMode()
    worst = 0.0
    for k in range(2000):
        s.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        worst = max(worst, abs(s.getReal([vr["altitude"]])[0] - 50.0))
    s.terminate()
    s.freeInstance()
    return worst


def test_each_vehicle_alone_hovers_at_its_default_inputs(vehicle, tmp_path):
    stem, plant, _ = vehicle
    worst = hover_alone(plant, tmp_path)
    print(f"{stem}: largest altitude excursion over 2 s {worst:.2e} m")
    assert worst < 0.01


def test_the_pair_flies_a_velocity_step_through_fmpy(vehicle, tmp_path):
    """FMU2Slave plant and tuned autopilot, Gauss-Seidel at 1 ms: hover,
    then u_ref 2 m/s from 2 s."""
    stem, plant, autopilot = vehicle
    slaves = {}
    for role, f in (("plant", plant), ("autopilot", autopilot)):
        md = read_model_description(str(f))
        d = extract(str(f), str(tmp_path / role))
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=role)
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        slaves[role] = (s, {v.name: v.valueReference for v in md.modelVariables}, md)
    p, pv, pmd = slaves["plant"]
    a, av, amd = slaves["autopilot"]
    p.setReal([pv["z0"]], [-50.0])
    a.setInteger([av["mode"]], [0])
    wired = [v.name for v in pmd.modelVariables if v.causality == "output" and v.name in av
             and next(x for x in amd.modelVariables if x.name == v.name).causality == "input"]
    commands = [f"omega_cmd_{i}" for i in range(1, 5)]
    p.exitInitializationMode()
    a.setReal([av[n] for n in wired], p.getReal([pv[n] for n in wired]))
    a.exitInitializationMode()
    h, speeds, alts = 1e-3, [], []
    for k in range(10000):
        t = k * h
        if k == 2000:
            a.setReal([av["u_ref"]], [2.0])
        a.setReal([av[n] for n in wired], p.getReal([pv[n] for n in wired]))
        a.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        p.setReal([pv[n] for n in commands], a.getReal([av[n] for n in commands]))
        p.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        vn, alt = p.getReal([pv["v_n"], pv["altitude"]])
        speeds.append(vn)
        alts.append(alt)
    for s, _, _ in slaves.values():
        s.terminate()
        s.freeInstance()
    print(f"{stem}: v_n at 10 s {speeds[-1]:.3f} m/s, altitude {min(alts):.3f}..{max(alts):.3f} m")
    assert abs(speeds[-1] - 2.0) < 0.1
    assert max(abs(x - 50.0) for x in alts) < 0.05


def test_the_generated_hover_scenario_flies_through_our_master(vehicle, tmp_path):
    """The scenario the build writes, flown as its first line says: from the
    build's directory, on the vehicle's FMU and its tuned autopilot's FMU."""
    stem, plant, autopilot = vehicle
    scenario = next((VEHICLES / stem).glob("*_hover.toml"))
    csv = tmp_path / "hover.csv"
    cli("cosim", str(scenario), "--fmu-dir", str(VEHICLES / stem), "--csv", str(csv))
    names, t, rows = read_csv(csv)
    alt = rows[:, names.index("plant.altitude")]
    vn = rows[:, names.index("plant.v_n")]
    assert np.max(np.abs(alt - 20.0)) < 0.05, np.max(np.abs(alt - 20.0))
    assert abs(vn[-1] - 2.0) < 0.1, vn[-1]


def test_a_built_in_scenario_flies_any_vehicle_with_the_vehicle_option(vehicle, tmp_path):
    """`cosim --vehicle DIR`: the built-in hover scenario (20 s at 50 m) on the
    vehicle's FMU and its tuned autopilot, with a --set on top. Bound: 1 cm,
    the hover specification (measured below 1 mm for every example)."""
    stem, _, _ = vehicle
    csv = tmp_path / "hover.csv"
    cli("cosim", "hover", "--vehicle", str(VEHICLES / stem), "--set", "plant.x0=3.0", "--csv", str(csv))
    names, t, rows = read_csv(csv)
    alt = rows[:, names.index("plant.altitude")]
    assert t[-1] == pytest.approx(20.0)
    assert np.max(np.abs(alt - 50.0)) < 0.01, np.max(np.abs(alt - 50.0))


def test_the_paper_vehicle_flies_the_evaluation_bit_for_bit_as_the_default_fmus(tmp_path):
    """The paper's vehicle file reproduces the default pair: the evaluation
    manoeuvre (40 s, every enhancement off, as the scenario is) through the
    master on PaperQuadrotor.fmu and PaperQuadrotorAutopilot.fmu writes the
    same CSV, byte for byte, as on Quadrotor.fmu and Autopilot.fmu; so do the
    demo's figures, which are computed from these recordings."""
    default, paper = tmp_path / "default.csv", tmp_path / "paper.csv"
    cli("cosim", "evaluation", "--csv", str(default))
    cli("cosim", "evaluation", "--vehicle", str(VEHICLES / "paper"), "--csv", str(paper))
    assert default.read_bytes() == paper.read_bytes()
    enhanced = ["--set", "autopilot.enhanced_altitude=true", "--set", "autopilot.enhanced_azimuth=true",
                "--set", "autopilot.enhanced_velocity=true"]
    cli("cosim", "evaluation", *enhanced, "--csv", str(default))
    cli("cosim", "evaluation", "--vehicle", str(VEHICLES / "paper"), *enhanced, "--csv", str(paper))
    assert default.read_bytes() == paper.read_bytes()


def ise(t, x):
    return float(np.trapezoid(x ** 2, t))


def test_every_enhancement_cuts_the_disturbances_of_the_evaluation_manoeuvre_within_the_tilt_limit(vehicle, tmp_path):
    """The build's `<name>_evaluation.toml`: the paper's manoeuvre with the
    tilt held to the autopilot's limit (30° of inclination), through the
    master on the vehicle's FMU and its tuned autopilot's FMU, with every
    enhancement on and with none. Each vehicle flies it without a warning
    (no rotor at its limit, no excursion from its map), and the enhancements
    cut the altitude and azimuth disturbances at least 3-fold, the factor
    this project's azimuth target asks of the paper's vehicle (measured: ISE_h
    6.3-50x, ISE_psi 4.0-6.2x across the five)."""
    stem, _, _ = vehicle
    d = VEHICLES / stem
    scenario = next(d.glob("*_evaluation.toml"))
    basic = ["--set", "autopilot.enhanced_altitude=false", "--set", "autopilot.enhanced_azimuth=false",
             "--set", "autopilot.enhanced_velocity=false"]
    figures = {}
    for name, extra in (("enhanced", []), ("basic", basic)):
        csv = tmp_path / f"{name}.csv"
        proc = subprocess.run([str(cli_binary()), "cosim", str(scenario), "--fmu-dir", str(d), "--csv", str(csv),
                               "--csv-interval", "0.001", *extra], capture_output=True, text=True, timeout=600)
        assert proc.returncode == 0, proc.stderr
        assert "Warning" not in proc.stderr, proc.stderr
        names, t, rows = read_csv(csv)
        h = rows[:, names.index("plant.altitude")] - 50.0
        psi = rows[:, names.index("plant.psi")]
        figures[name] = (ise(t, h), ise(t, psi))
    (hb, pb), (he, pe) = figures["basic"], figures["enhanced"]
    print(f"{stem}: ISE_h {hb:.4g} -> {he:.4g} ({hb / he:.1f}x), ISE_psi {pb:.3g} -> {pe:.3g} ({pb / pe:.1f}x)")
    assert hb / he >= 3.0 and pb / pe >= 3.0


def test_the_demo_of_a_vehicle_draws_its_frame_on_the_replay_page(tmp_path):
    """`demo --vehicle DIR` flies the evaluation on the vehicle's FMUs and
    draws the vehicle's frame (its arm length and rotor radius, the start
    values of its FMU: examples/vehicles/micro_apc4.2x4.toml's 0.075 m and
    the APC 4.2x4's 2.1 in) on the replay page; the frame travels in
    vehicle.json beside the CSVs, so `replay --from` writes the same page."""
    import json
    import re
    out = tmp_path / "demo"
    cli("demo", "--vehicle", str(VEHICLES / "micro_apc4.2x4"), "--out", str(out))
    frame = json.loads((out / "vehicle.json").read_text())
    assert frame == {"arm_length": 0.075, "rotor_radius": pytest.approx(2.1 * 0.0254), "layout": 1}
    page = (out / "replay.html").read_text()
    data = json.loads(re.search(r'<script type="application/json" id="replay-data">(.*?)</script>', page,
                                re.S).group(1))
    assert data["vehicle"]["arm_length"] == 0.075
    assert data["vehicle"]["rotor_radius"] == pytest.approx(2.1 * 0.0254)
    again = tmp_path / "again.html"
    cli("replay", "--from", str(out), "--out", str(again))
    assert again.read_bytes() == (out / "replay.html").read_bytes()
