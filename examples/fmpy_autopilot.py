"""Autopilot.fmu flying Quadrotor.fmu in fmpy: a minimal Gauss–Seidel master.

    python3 -m venv venv && venv/bin/pip install fmpy==0.3.32   # once
    cargo xtask package                                         # target/fmu/*.fmu
    venv/bin/python examples/fmpy_autopilot.py [Quadrotor.fmu Autopilot.fmu]

(fmpy's version is the one fmu-tests/requirements.txt pins.)

Hovers at 50 m in velocity mode, asks for 5 m/s forward at t = 1 s and a
90° azimuth at t = 6 s, and prints speed, altitude, pitch and azimuth.
Every 1 ms: plant outputs -> autopilot inputs of the same names, autopilot
step, autopilot omega_cmd_1..4 -> plant inputs, plant step.
"""
import math
import sys
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

root = Path(__file__).resolve().parents[1] / "target/fmu"
paths = sys.argv[1:3] if len(sys.argv) > 2 else [str(root / "Quadrotor.fmu"), str(root / "Autopilot.fmu")]


def load(path, name):
    md = read_model_description(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName=name)
    fmu.instantiate()
    return fmu, {v.name: v.valueReference for v in md.modelVariables}


plant, pv = load(paths[0], "quad")
ap, av = load(paths[1], "ap")
for fmu in (plant, ap):
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
plant.setReal([pv["z0"]], [-50.0])
plant.exitInitializationMode()
ap.exitInitializationMode()

measured = ["v_n", "v_e", "v_d", "p", "q", "r", "phi", "theta", "psi", "altitude"]
commands = [f"omega_cmd_{i}" for i in range(1, 5)]
h = 0.001
print(f"{'t [s]':>6} {'speed [m/s]':>12} {'altitude [m]':>13} {'theta [deg]':>12} {'psi [deg]':>10}")
for k in range(10_000):
    t = k * h
    ap.setReal([av["u_ref"], av["psi_ref"]], [5.0 if t >= 1.0 else 0.0, math.pi / 2 if t >= 6.0 else 0.0])
    ap.setReal([av[n] for n in measured], plant.getReal([pv[n] for n in measured]))
    ap.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    plant.setReal([pv[n] for n in commands], ap.getReal([av[n] for n in commands]))
    plant.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    if (k + 1) % 1000 == 0:
        vn, ve, alt, theta, psi = plant.getReal([pv[n] for n in ["v_n", "v_e", "altitude", "theta", "psi"]])
        print(f"{t + h:6.2f} {math.hypot(vn, ve):12.3f} {alt:13.3f} {math.degrees(theta):12.3f} "
              f"{math.degrees(psi):10.3f}")
for fmu in (plant, ap):
    fmu.terminate()
    fmu.freeInstance()
assert abs(math.hypot(vn, ve) - 5.0) < 0.5 and abs(alt - 50.0) < 0.5 and abs(math.degrees(psi) - 90) < 9
