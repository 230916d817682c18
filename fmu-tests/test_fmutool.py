"""fmu-manipulation-toolbox's checker: `fmutool -input X.fmu -check`.

It validates modelDescription.xml against the FMI 2.0 XSD and then runs its
semantic checks (causality/variability/initial combinations, start values,
ModelStructure). Success: exit status 0, no "ERROR"/"FATAL" line, and the two
closing lines "This FMU seems to be compliant with FMI-2.0." and
"No semantic error against the FMI-2 standard.". A failed check exits 7
("-check: N error(s) found.").
"""
import re
import shutil
import subprocess
import sys
from pathlib import Path


def fmutool_command():
    # the console script installed next to this interpreter (the venv), else PATH
    local = Path(sys.executable).with_name("fmutool")
    found = str(local) if local.exists() else shutil.which("fmutool")
    assert found, "fmutool (pip package fmu-manipulation-toolbox) is not installed"
    return found


def test_fmutool_check_passes(plant_fmu):
    fmu_path, _ = plant_fmu
    proc = subprocess.run(
        [fmutool_command(), "-input", str(fmu_path), "-check"],
        capture_output=True, text=True, timeout=120,
    )
    output = proc.stdout + proc.stderr
    print(output)
    bad = [line for line in output.splitlines() if re.match(r"\s*(ERROR|FATAL|CRITICAL)\b", line)]
    assert proc.returncode == 0, f"fmutool -check exited {proc.returncode}:\n{output}"
    assert bad == [], "fmutool -check reported:\n" + "\n".join(bad)
    assert "compliant with FMI-2.0" in output
    assert "No semantic error against the FMI-2 standard" in output
