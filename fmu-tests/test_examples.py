"""The examples a user copies run as documented."""
import subprocess
import sys
from pathlib import Path

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def test_fmpy_hover_example_runs(fmu_path):
    out = subprocess.run([sys.executable, str(EXAMPLES / "fmpy_hover.py"), str(fmu_path)],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "Warning" not in out.stdout + out.stderr, "every input has a signal"
    # The table has a header and one row per 0.25 s from 0 to 2 s.
    rows = [l for l in out.stdout.splitlines() if l.strip() and l.split()[0].replace(".", "").isdigit()]
    assert len(rows) == 9, out.stdout


def test_fmpy_autopilot_example_runs(fmu_path, ap_fmu_path):
    out = subprocess.run([sys.executable, str(EXAMPLES / "fmpy_autopilot.py"), str(fmu_path), str(ap_fmu_path)],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    # a header and one row per second from 1 to 10 s
    rows = [l for l in out.stdout.splitlines() if l.strip() and l.split()[0].replace(".", "").isdigit()]
    assert len(rows) == 10, out.stdout
