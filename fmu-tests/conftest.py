"""Fixtures shared by the importer-side tests of Quadrotor.fmu and
Autopilot.fmu.

The FMU under test is the file named by $QUADROTOR_FMU, by default
<repo>/target/fmu/Quadrotor.fmu (repo = the parent of fmu-tests/), as written
by `cargo xtask package`. A missing FMU FAILS every test that needs it: it
never turns into a skip. Autopilot.fmu likewise comes from $AUTOPILOT_FMU,
by default <repo>/target/fmu/Autopilot.fmu (fixtures `ap_*`), and
QuadrotorLinear.fmu from $QUADROTOR_LINEAR_FMU (fixtures `lin_*`) and
Manoeuvre.fmu from $MANOEUVRE_FMU (fixture `mn_fmu_path`) and Wind.fmu from
$WIND_FMU (fixtures `wind_*`).
"""
import importlib
import json
import os
import shutil
import signal
import sys
import traceback
from pathlib import Path

import pytest

import quadfmu

REPO = Path(__file__).resolve().parent.parent
DEFAULT_FMU = REPO / "target" / "fmu" / "Quadrotor.fmu"
DEFAULT_AUTOPILOT_FMU = REPO / "target" / "fmu" / "Autopilot.fmu"
DEFAULT_LINEAR_FMU = REPO / "target" / "fmu" / "QuadrotorLinear.fmu"
DEFAULT_MANOEUVRE_FMU = REPO / "target" / "fmu" / "Manoeuvre.fmu"
DEFAULT_WIND_FMU = REPO / "target" / "fmu" / "Wind.fmu"


def _private_copy(tmp_path_factory, variable: str, default: Path, name: str) -> Path:
    """A private copy of the FMU named by $variable (default `default`),
    taken once per session, so that a `cargo xtask package` rewriting the
    original mid-run cannot mix two builds in one test run. Missing FAILS,
    never skips."""
    path = Path(os.environ.get(variable) or default).resolve()
    if not path.is_file():
        pytest.fail(
            f"{name} not found at {path} "
            f"(set {variable} or run `cargo xtask package` in {REPO})",
            pytrace=False,
        )
    copy = tmp_path_factory.mktemp(name.replace(".", "_")) / name
    shutil.copyfile(path, copy)
    print(f"testing {path} (copied to {copy})")
    return copy


@pytest.fixture(scope="session")
def fmu_path(tmp_path_factory) -> Path:
    """Quadrotor.fmu ($QUADROTOR_FMU, by default <repo>/target/fmu/Quadrotor.fmu)."""
    return _private_copy(tmp_path_factory, "QUADROTOR_FMU", DEFAULT_FMU, "Quadrotor.fmu")


@pytest.fixture(scope="session")
def ap_fmu_path(tmp_path_factory) -> Path:
    """Autopilot.fmu ($AUTOPILOT_FMU, by default <repo>/target/fmu/Autopilot.fmu)."""
    return _private_copy(tmp_path_factory, "AUTOPILOT_FMU", DEFAULT_AUTOPILOT_FMU, "Autopilot.fmu")


@pytest.fixture(scope="session")
def lin_fmu_path(tmp_path_factory) -> Path:
    """QuadrotorLinear.fmu ($QUADROTOR_LINEAR_FMU, by default
    <repo>/target/fmu/QuadrotorLinear.fmu)."""
    return _private_copy(tmp_path_factory, "QUADROTOR_LINEAR_FMU", DEFAULT_LINEAR_FMU, "QuadrotorLinear.fmu")


@pytest.fixture(scope="session")
def mn_fmu_path(tmp_path_factory) -> Path:
    """Manoeuvre.fmu ($MANOEUVRE_FMU, by default <repo>/target/fmu/Manoeuvre.fmu)."""
    return _private_copy(tmp_path_factory, "MANOEUVRE_FMU", DEFAULT_MANOEUVRE_FMU, "Manoeuvre.fmu")


@pytest.fixture(scope="session")
def wind_fmu_path(tmp_path_factory) -> Path:
    """Wind.fmu ($WIND_FMU, by default <repo>/target/fmu/Wind.fmu)."""
    return _private_copy(tmp_path_factory, "WIND_FMU", DEFAULT_WIND_FMU, "Wind.fmu")


@pytest.fixture(scope="session")
def mn_md(mn_fmu_path):
    """Manoeuvre.fmu's parsed modelDescription.xml."""
    from fmpy import read_model_description
    return read_model_description(str(mn_fmu_path), validate=False)


@pytest.fixture(scope="session")
def mn_unzipdir(mn_fmu_path, tmp_path_factory) -> Path:
    """Manoeuvre.fmu extracted once per session."""
    from fmpy import extract
    return Path(extract(str(mn_fmu_path), tmp_path_factory.mktemp("manoeuvre_fmu")))


@pytest.fixture(scope="session")
def wind_md(wind_fmu_path):
    """Wind.fmu's parsed modelDescription.xml."""
    from fmpy import read_model_description
    return read_model_description(str(wind_fmu_path), validate=False)


@pytest.fixture(scope="session")
def wind_unzipdir(wind_fmu_path, tmp_path_factory) -> Path:
    """Wind.fmu extracted once per session."""
    from fmpy import extract
    return Path(extract(str(wind_fmu_path), tmp_path_factory.mktemp("wind_fmu")))


@pytest.fixture(scope="session")
def lin_md(lin_fmu_path):
    """QuadrotorLinear.fmu's parsed modelDescription.xml."""
    from fmpy import read_model_description

    return read_model_description(str(lin_fmu_path), validate=False)


@pytest.fixture(scope="session")
def lin_unzipdir(lin_fmu_path, tmp_path_factory) -> Path:
    """QuadrotorLinear.fmu extracted once per session."""
    from fmpy import extract

    return Path(extract(str(lin_fmu_path), tmp_path_factory.mktemp("linear_fmu")))


# the example vehicles' FMUs (examples/vehicles/*.toml, built by cargo xtask
# test into target/vehicles/<stem>/): model variants of Quadrotor.fmu's binary
VEHICLE_STEMS = ["paper", "quad500_apc11x4.7sf", "micro_apc4.2x4", "heavy_apc16x8e", "stand10_pitch_only"]


def vehicle_fmu(stem: str) -> Path:
    """The plant FMU of the example vehicle `stem` (missing FAILS)."""
    d = REPO / "target" / "vehicles" / stem
    found = [f for f in sorted(d.glob("*.fmu")) if not f.stem.endswith("Autopilot")] if d.is_dir() else []
    if not found:
        pytest.fail(f"{d}: no vehicle FMU (cargo xtask test builds the example vehicles: quadrotor-fmu vehicle "
                    f"build examples/vehicles/{stem}.toml --out target/vehicles/{stem} --autopilot-fmu)",
                    pytrace=False)
    return found[0]


@pytest.fixture(params=["Quadrotor", "QuadrotorLinear"] + [f"vehicle:{s}" for s in VEHICLE_STEMS])
def plant_fmu(request):
    """(path, modelDescription) of each plant FMU in turn: the importer
    tests that fly a hover run on Quadrotor.fmu, on QuadrotorLinear.fmu,
    which has the same variables, and on each example vehicle's FMU (the
    plant with its own map and parameters, hovering at its default
    inputs)."""
    from fmpy import read_model_description
    if request.param == "Quadrotor":
        return request.getfixturevalue("fmu_path"), request.getfixturevalue("md")
    if request.param == "QuadrotorLinear":
        return request.getfixturevalue("lin_fmu_path"), request.getfixturevalue("lin_md")
    path = vehicle_fmu(request.param.split(":", 1)[1])
    return path, read_model_description(str(path), validate=False)


@pytest.fixture(scope="session")
def ap_md(ap_fmu_path):
    """Autopilot.fmu's parsed modelDescription.xml."""
    from fmpy import read_model_description

    return read_model_description(str(ap_fmu_path), validate=False)


@pytest.fixture(scope="session")
def ap_unzipdir(ap_fmu_path, tmp_path_factory) -> Path:
    """Autopilot.fmu extracted once per session."""
    from fmpy import extract

    return Path(extract(str(ap_fmu_path), tmp_path_factory.mktemp("autopilot_fmu")))


@pytest.fixture(scope="session")
def md(fmu_path):
    """The parsed modelDescription.xml (not validated here: that is a test)."""
    from fmpy import read_model_description

    return read_model_description(str(fmu_path), validate=False)


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory) -> Path:
    """The FMU extracted once per session into a plain ASCII directory."""
    from fmpy import extract

    return Path(extract(str(fmu_path), tmp_path_factory.mktemp("quadrotor_fmu")))


@pytest.fixture(scope="session")
def variables(md):
    """name -> fmpy ModelVariable, for every variable of the modelDescription."""
    return {v.name: v for v in md.modelVariables}


@pytest.fixture
def fmu_log():
    """The FMU's log messages (quadfmu.LogMessage) from this test only."""
    quadfmu.LOG.clear()
    yield quadfmu.LOG
    quadfmu.LOG.clear()


# --------------------------------------------------------------------------
# @pytest.mark.isolated: run the test *body* in a forked child process.
#
# Fixtures are set up (and torn down) in the pytest process as usual; only
# the call runs in the child, which inherits them by fork. A segfault or an
# abort inside the FMU then fails that test with the signal's name instead of
# killing the whole run. (pytest-forked 1.7.5 cannot serialise pytest 9's
# reports, hence this small hook.)
# --------------------------------------------------------------------------

def pytest_configure(config):
    config.addinivalue_line(
        "markers", "isolated: run the test body in a forked child so that a crash "
                   "inside the FMU fails only this test")


@pytest.hookimpl(tryfirst=True)
def pytest_pyfunc_call(pyfuncitem):
    if pyfuncitem.get_closest_marker("isolated") is None:
        return None
    __tracebackhide__ = True  # failures show the child's traceback, not this hook
    funcargs = pyfuncitem.funcargs
    testargs = {arg: funcargs[arg] for arg in pyfuncitem._fixtureinfo.argnames}
    read_fd, write_fd = os.pipe()
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:  # child: run the test, report through the pipe, never return
        os.close(read_fd)
        code, message = 0, b""
        try:
            pyfuncitem.obj(**testargs)
        except BaseException as e:  # noqa: BLE001 - everything goes to the parent
            code = 1
            message = json.dumps({
                "module": type(e).__module__,
                "qualname": type(e).__qualname__,
                "traceback": "".join(traceback.format_exception(e)),
            }).encode()
        try:
            view = memoryview(message)
            while view:
                view = view[os.write(write_fd, view):]
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(code)
    os.close(write_fd)
    chunks = []
    try:
        while chunk := os.read(read_fd, 65536):
            chunks.append(chunk)
        _, status = os.waitpid(pid, 0)
    except BaseException:
        # e.g. pytest-timeout fired in the parent: do not leave the child behind
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        raise
    finally:
        os.close(read_fd)
    if os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        pytest.fail(f"the test process died from signal {sig} ({signal.Signals(sig).name}): "
                    f"a crash inside the FMU (output above)", pytrace=False)
    if os.WEXITSTATUS(status) != 0:
        _reraise_from_child(pyfuncitem, b"".join(chunks))
    return True


def _reraise_from_child(item, payload: bytes):
    """Fail the test with the child's traceback. If the test is marked
    xfail(raises=...) and the child raised such an exception, raise one of
    that type instead, so that the xfail still matches."""
    __tracebackhide__ = True
    try:
        info = json.loads(payload.decode())
        text = "in the isolated child process:\n" + info["traceback"]
    except ValueError:
        info, text = {}, "the isolated child process failed:\n" + payload.decode(errors="replace")
    cls = None
    try:
        cls = importlib.import_module(info["module"])
        for part in info["qualname"].split("."):
            cls = getattr(cls, part)
    except (KeyError, ImportError, AttributeError):
        cls = None  # e.g. pytest's Failed, whose __module__ is "builtins"
    xfail = item.get_closest_marker("xfail")
    raises = xfail.kwargs.get("raises") if xfail is not None else None
    if raises is not None and isinstance(cls, type) and issubclass(cls, raises):
        exc = cls.__new__(cls)
        exc.args = (text,)
        raise exc
    pytest.fail(text, pytrace=False)
