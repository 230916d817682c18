"""A plain C host (c_host/hover.c), compiled with gcc against the official
FMI 2.0 headers shipped with fmpy, loads binaries/linux64/Quadrotor.so (and
QuadrotorLinear.so, which has the same variables) with dlopen, resolves every
fmi2* symbol and flies the 10 s hover at 50 m.
See hover.c for what it checks; exit status 0 means all of it passed."""
import shutil
import subprocess
from pathlib import Path

import fmpy
import pytest
from fmpy import extract

HERE = Path(__file__).resolve().parent
SOURCE = HERE / "c_host" / "hover.c"
FMI_HEADERS = Path(fmpy.__file__).resolve().parent / "c-code"  # fmi2Functions.h & co.

VR_ARGS = ["z0", "altitude", "phi", "theta", "rotor_model", "six_component_loads", "loadmap_file"]


@pytest.fixture(scope="module")
def hover_binary(tmp_path_factory):
    gcc = shutil.which("gcc")
    assert gcc, "gcc is needed to build the C host"
    assert (FMI_HEADERS / "fmi2Functions.h").is_file(), f"no FMI 2.0 headers in {FMI_HEADERS}"
    exe = tmp_path_factory.mktemp("c_host") / "hover"
    cmd = [gcc, "-std=c11", "-O1", "-Wall", "-Wextra", "-Werror", f"-I{FMI_HEADERS}",
           "-o", str(exe), str(SOURCE), "-ldl", "-lm"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, f"{' '.join(cmd)}\n{proc.stdout}{proc.stderr}"
    return exe


@pytest.mark.parametrize("subdir", ["plain", "with space/ünïcode"])
def test_c_host_hovers(hover_binary, plant_fmu, tmp_path, subdir):
    fmu_path, md = plant_fmu
    target = tmp_path / subdir
    target.mkdir(parents=True)
    extract(str(fmu_path), target)
    vars_ = {v.name: v for v in md.modelVariables}
    args = [str(hover_binary), str(target), md.guid] + \
           [f"{name}={vars_[name].valueReference}" for name in VR_ARGS] + \
           [f"model={md.coSimulation.modelIdentifier}"]
    proc = subprocess.run(args, capture_output=True, text=True, timeout=120)
    print(proc.stdout, proc.stderr)
    assert proc.returncode == 0, f"hover exited {proc.returncode}:\n{proc.stdout}{proc.stderr}"
    assert proc.stdout.rstrip().endswith("HOVER PASS")
    # all 44 fmi2* functions of fmi2FunctionTypes.h exported (the standard
    # requires only the 34 common + Co-Simulation ones of a CS-only FMU; the
    # contract asks for all, and the C host has probed the other 10)
    assert "resolved 44 of 44 fmi2* symbols" in proc.stdout
