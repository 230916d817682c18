"""fmpy's command line on Quadrotor.fmu, exactly as the README shows it
(the paragraph "fmpy's command line"): the rotor commands of
examples/fmpy_rotor_commands.csv (a yaw pulse on the counter-clockwise
rotors 2 and 4, then a collective pulse), no autopilot, and the plot
`--show-plot` draws. The command is read from the README, so the documented
line is the tested one."""
import csv
import os
import re
import shlex
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent
README = REPO / "README.md"


def readme_command() -> list[str]:
    text = README.read_text()
    lines = [l.strip() for l in text.splitlines() if l.strip().startswith("fmpy simulate target/fmu/Quadrotor.fmu")]
    assert len(lines) == 1, f"the README should show one `fmpy simulate` line, found {lines}"
    return shlex.split(lines[0].split("#")[0])


def test_the_readme_fmpy_command_flies_the_rotor_commands(fmu_path, tmp_path):
    args = readme_command()
    fmpy = str(Path(sys.executable).with_name("fmpy"))
    out = tmp_path / "fmpy_rotor_commands_result.csv"
    args = [fmpy] + [str(fmu_path) if a == "target/fmu/Quadrotor.fmu" else a for a in args[1:]]
    args = [str(out) if a.endswith("_result.csv") else a for a in args]
    args = [str(REPO / a) if a.startswith("examples/") else a for a in args]
    # --show-plot: fmpy draws with plotly, which serves the page once on
    # localhost and opens it with $BROWSER; a fetcher in the background
    # stands in for the browser and keeps the page
    html = tmp_path / "plot.html"
    fetch = tmp_path / "fetch.py"
    fetch.write_text("import sys, urllib.request\n"
                     "open(sys.argv[2], 'wb').write(urllib.request.urlopen(sys.argv[1], timeout=60).read())\n")
    env = dict(os.environ, PLOTLY_RENDERER="browser", BROWSER=f"{sys.executable} {fetch} %s {html} &")
    proc = subprocess.run(args, capture_output=True, text=True, timeout=300, env=env, cwd=tmp_path)
    print(proc.stdout, proc.stderr)
    assert proc.returncode == 0, proc.stderr
    assert "Warning" not in proc.stdout + proc.stderr, "every input has a column"
    with open(out) as f:
        rows = list(csv.reader(f))
    names = [n.strip('"') for n in rows[0]]
    data = np.array(rows[1:], dtype=float)
    col = lambda n: data[:, names.index(n)]
    t, psi, r, alt = col("time"), col("psi"), col("r"), col("altitude")
    assert t[-1] == 6.0
    # hover until the first pulse: level to a micrometre
    assert np.all(np.abs(alt[t <= 1.0] - 50.0) < 1e-6) and np.all(r[t <= 1.0] == 0.0)
    # rotors 2 and 4 (counter-clockwise) faster: the reaction yaws the nose right
    assert r[np.searchsorted(t, 2.2)] > 0.1 and psi[-1] > 0.5
    # the collective pulse climbs
    assert alt[-1] - alt[np.searchsorted(t, 3.0)] > 0.5
    # the plot fmpy drew: one trace per output variable
    for _ in range(100):
        if html.is_file() and html.stat().st_size > 0:
            break
        time.sleep(0.1)
    page = html.read_text()
    traces = set(re.findall(r'"name":"([a-z_0-9]+)"', page))
    assert {"altitude", "psi", "r", "v_d", "omega_1", "omega_2"} <= traces, traces
