"""Files named by String parameters, through the C API (docs/ARCHITECTURE.md
§5.6): every FMU with a file parameter refuses what it must not read, with a
message that names the parameter and quotes nothing of the file, quickly
and within a few MiB.

Quadrotor.fmu and QuadrotorLinear.fmu read `loadmap_file` (inside the
resources only), Manoeuvre.fmu reads `schedule_file` (inside the resources,
or an absolute path). Each case runs in a process of its own
(file_parameter_case.py) whose environment holds a planted marker, as does
every file the case can reach; no log line may carry it.

The time and memory ceilings are not speed measurements: they tell a
refusal from a read of /dev/zero until the allocator fails (seconds,
gigabytes), with a wide margin for a loaded machine.
"""
import json
import os
import subprocess
import sys
import threading
from pathlib import Path

import pytest
from fmpy import extract, read_model_description

HERE = Path(__file__).resolve().parent
MARKER = "QFMU-SECRET-3f1c9a7e"
# a refusal reads nothing or a few kB; the ceilings leave room for a busy
# machine and the interpreter's own allocations
CEILING_SECONDS = 2.0
CEILING_GROWTH_KIB = 8 * 1024


# (FMU fixture, model identifier, parameter, may it name an absolute path)
FMUS = {
    "Quadrotor": ("fmu_path", "loadmap_file", False),
    "QuadrotorLinear": ("lin_fmu_path", "loadmap_file", False),
    "Manoeuvre": ("mn_fmu_path", "schedule_file", True),
}


def _planted(resources: Path, outside: Path):
    """The hostile files: inside the resources, and one outside them."""
    (outside / "secret.txt").write_text(f"TOKEN={MARKER}\npassword={MARKER}\n")
    (resources / "secret.txt").write_text(f"SHELL=/bin/sh\nTOKEN={MARKER}\n")
    (resources / "secret.json").write_text('{"format": "' + MARKER + '", "' + MARKER + '": 1}')
    (resources / "secret.bin").write_bytes(b"QFMULMAP" + MARKER.encode() * 4)
    (resources / "empty.csv").write_bytes(b"")
    (resources / "dir").mkdir()
    os.mkfifo(resources / "fifo")
    with open(resources / "sparse.bin", "wb") as f:
        f.truncate(1 << 40)  # 1 TiB, nothing on disk
    os.symlink(outside / "secret.txt", resources / "link_out")
    os.symlink("/proc/self/environ", resources / "environ_link")
    os.symlink("/dev/zero", resources / "zero_link")
    locked = resources / "locked.csv"
    locked.write_text(f"TOKEN={MARKER}\n")
    locked.chmod(0)


def _cases(absolute: bool, resources: Path):
    """(label, value) of every case for a parameter."""
    cases = [
        ("/dev/zero", "/dev/zero"),
        ("/dev/urandom", "/dev/urandom"),
        ("/proc/self/environ", "/proc/self/environ"),
        ("/etc/passwd", "/etc/passwd"),
        ("FIFO", "fifo"),
        ("directory", "dir"),
        ("sparse file past the bound", "sparse.bin"),
        ("symbolic link out of the resources", "link_out"),
        ("symbolic link to /proc/self/environ", "environ_link"),
        ("symbolic link to /dev/zero", "zero_link"),
        ("file that grows while it is read", "growing.bin"),
        ("file the process may not read", "locked.csv"),
        ("empty file", "empty.csv"),
        ("text with the marker", "secret.txt"),
        ("JSON with the marker", "secret.json"),
        ("binary magic then the marker", "secret.bin"),
        ("parent directory", "../secret.txt"),
    ]
    if absolute:
        cases += [
            ("absolute FIFO", str(resources / "fifo")),
            ("absolute directory", str(resources / "dir")),
            ("absolute sparse file", str(resources / "sparse.bin")),
            ("/proc/self/mem (unreadable even for root)", "/proc/self/mem"),
        ]
    return cases


class Grower:
    """Appends zeros to a file until stopped (at most 256 MiB)."""

    def __init__(self, path: Path):
        self.path = path
        path.write_bytes(b"\0" * (1 << 16))
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)

    def _run(self):
        chunk = b"\0" * (1 << 16)
        with open(self.path, "ab") as f:
            for _ in range(4096):
                if self.stop.is_set():
                    return
                f.write(chunk)
                f.flush()

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *exc):
        self.stop.set()
        self.thread.join()


@pytest.fixture(params=list(FMUS))
def fmu_with_files(request, tmp_path):
    fixture, parameter, absolute = FMUS[request.param]
    path = request.getfixturevalue(fixture)
    unzipdir = Path(extract(str(path), str(tmp_path / "fmu")))
    outside = tmp_path / "outside"
    outside.mkdir()
    _planted(unzipdir / "resources", outside)
    md = read_model_description(str(path), validate=False)
    return request.param, md.guid, unzipdir, parameter, absolute


def _run(unzipdir, model, guid, parameter, value):
    env = dict(os.environ, QFMU_PLANTED_SECRET=MARKER, PYTHONPATH=str(HERE))
    out = subprocess.run(
        [sys.executable, str(HERE / "file_parameter_case.py"), str(unzipdir), model, guid, parameter, value],
        env=env, capture_output=True, text=True, timeout=60, cwd=str(HERE))
    assert out.returncode == 0, f"the case process died ({out.returncode}):\n{out.stderr[-3000:]}"
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_every_hostile_file_is_refused_quickly_within_a_few_mib_and_quotes_nothing(fmu_with_files):
    model, guid, unzipdir, parameter, absolute = fmu_with_files
    resources = unzipdir / "resources"
    root = os.geteuid() == 0
    problems = []
    for label, value in _cases(absolute, resources):
        if value == "growing.bin":
            with Grower(resources / "growing.bin"):
                r = _run(unzipdir, model, guid, parameter, value)
        else:
            r = _run(unzipdir, model, guid, parameter, value)
        text = "\n".join(r["messages"])
        why = []
        if r["failed"] is None:
            why.append("accepted (fmi2OK through initialization)")
        elif r["status"] < 3:
            why.append(f"{r['failed']} returned status {r['status']}, not fmi2Error")
        if not any(parameter in m for m in r["messages"]):
            why.append(f"no message names {parameter}")
        if MARKER in text:
            why.append("a message quotes the planted marker")
        if r["seconds"] > CEILING_SECONDS:
            why.append(f"took {r['seconds']:.2f} s")
        if r["hwm_growth_kib"] > CEILING_GROWTH_KIB:
            why.append(f"the resident size grew by {r['hwm_growth_kib']} KiB")
        if label == "file the process may not read" and not root:
            if "Permission denied" not in text:
                why.append("the message does not say the file may not be read")
        if why:
            problems.append(f"{label} ({value!r}): {'; '.join(why)}\n    " + "\n    ".join(r["messages"]))
    assert not problems, f"{model}.{parameter}:\n" + "\n".join(problems)


def test_the_messages_say_what_was_refused_and_why(fmu_with_files):
    """A sample of the messages, word for word where the words matter."""
    model, guid, unzipdir, parameter, absolute = fmu_with_files
    resources = unzipdir / "resources"

    def message(value):
        r = _run(unzipdir, model, guid, parameter, value)
        return "\n".join(m for m in r["messages"] if parameter in m)

    assert "is a FIFO (named pipe), not a regular file: refused before reading" in message("fifo")
    assert "is a directory, not a regular file" in message("dir")
    m = message("sparse.bin")
    assert "1099511627776 bytes" in m and "refused before reading" in m, m
    assert "leads out of the FMU's resources" in message("link_out")
    if absolute:
        assert "is a character device, not a regular file" in message("/dev/zero")
        # NUL-separated: one line longer than a schedule's line may be
        m = message("/proc/self/environ")
        assert "line 1: longer than the 1024 bytes a line of a schedule may have: not a schedule file" in m, m
        m = message("/etc/passwd")
        assert "line 1: expected the header 'signal,time,value'" in m and "not a schedule file" in m, m
        assert "cannot be read" in message("/proc/self/mem")
        assert "the file is empty" in message("empty.csv")
        m = message(str(resources / "sparse.bin"))
        assert "more than the 8388608 bytes (8 MiB) a schedule may have" in m, m
    else:
        m = message("/dev/zero")
        assert "must be a non-empty path inside the FMU's resources" in m, m
        assert "neither the binary form" in message("empty.csv")
        assert "more than the 67108864 bytes (64 MiB) a load map may have" in message("sparse.bin")


def test_a_valid_file_by_a_symbolic_link_inside_the_resources_is_read(fmu_with_files):
    """The policy refuses where a link leads, not links as such."""
    model, guid, unzipdir, parameter, absolute = fmu_with_files
    resources = unzipdir / "resources"
    target = "schedule.csv" if parameter == "schedule_file" else "loadmap_15x4.bin"
    assert (resources / target).is_file(), sorted(p.name for p in resources.iterdir())
    (resources / "sub").mkdir()
    os.symlink(resources / target, resources / "sub" / "alias")
    r = _run(unzipdir, model, guid, parameter, "sub/alias")
    assert r["failed"] is None, r["messages"]
