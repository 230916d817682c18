//! The importer tests of `fmu-tests/`: a virtual environment under
//! `target/venv` with the pinned requirements, Debian's libtbb12 for ecospy
//! and Debian's chromium for the replay page's browser test
//! (`fmu-tests/test_replay_page.py`, through Playwright), then pytest on the
//! packaged FMUs.

use std::path::PathBuf;
use std::process::Command;

use crate::{repo_root, run};

fn have_libtbb() -> bool {
    Command::new("sh")
        .args(["-c", "ldconfig -p | grep -q 'libtbb.so.12'"])
        .status()
        .map(|s| s.success())
        .unwrap_or(false)
}

fn ensure_libtbb() -> Result<(), String> {
    if have_libtbb() {
        return Ok(());
    }
    let mut update = Command::new("apt-get");
    update.args(["update", "-qq"]);
    run(update, "apt-get update (for libtbb12, needed by ecospy)")?;
    let mut install = Command::new("apt-get");
    install.args(["install", "-y", "-qq", "libtbb12"]);
    install.env("DEBIAN_FRONTEND", "noninteractive");
    run(install, "apt-get install libtbb12")
}

/// The browser the replay page's test drives (Playwright never downloads its own).
const CHROMIUM: &str = "/usr/bin/chromium";

fn ensure_chromium() -> Result<(), String> {
    if std::path::Path::new(CHROMIUM).is_file() {
        return Ok(());
    }
    let mut update = Command::new("apt-get");
    update.args(["update", "-qq"]);
    run(update, "apt-get update (for chromium, needed by test_replay_page.py)")?;
    let mut install = Command::new("apt-get");
    install.args(["install", "-y", "-qq", "chromium"]);
    install.env("DEBIAN_FRONTEND", "noninteractive");
    run(install, "apt-get install chromium")
}

fn ensure_venv() -> Result<PathBuf, String> {
    let root = repo_root();
    let venv = root.join("target/venv");
    let python = venv.join("bin/python");
    let requirements = root.join("fmu-tests/requirements.txt");
    let wanted = std::fs::read_to_string(&requirements).map_err(|e| format!("{}: {e}", requirements.display()))?;
    let stamp = venv.join("requirements.installed");
    if python.exists() && std::fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) {
        return Ok(python);
    }
    let mut create = Command::new("python3");
    create.args(["-m", "venv"]).arg(&venv);
    run(create, "python3 -m venv target/venv")?;
    let mut pip = Command::new(&python);
    pip.args(["-m", "pip", "install", "--quiet", "--disable-pip-version-check", "-r"])
        .arg(&requirements);
    run(pip, "pip install -r fmu-tests/requirements.txt")?;
    std::fs::write(&stamp, wanted).map_err(|e| e.to_string())?;
    Ok(python)
}

/// Everything pytest needs besides the FMUs: Debian's libtbb12 and
/// chromium, the virtual environment; returns its Python. Downloads and
/// unpacking, so `cargo xtask test` runs it on a thread beside the cargo
/// stages.
pub fn prepare() -> Result<PathBuf, String> {
    ensure_libtbb()?;
    ensure_chromium()?;
    ensure_venv()
}

/// Run pytest on `fmus` with `python` (from [`prepare`]).
pub fn run_pytests(python: &std::path::Path, fmus: &[PathBuf]) -> Result<(), String> {
    let root = repo_root();
    let mut pytest = Command::new(python);
    // the slowest tests are listed at the end (CI has a time budget); two
    // workers, each file on one (its module fixtures built once)
    pytest.current_dir(&root).args([
        "-m",
        "pytest",
        "-q",
        "--durations=15",
        "-n",
        "2",
        "--dist",
        "loadfile",
        "fmu-tests",
    ]);
    for f in fmus {
        if f.file_name().is_some_and(|n| n == "Quadrotor.fmu") {
            pytest.env("QUADROTOR_FMU", f);
        }
        if f.file_name().is_some_and(|n| n == "Autopilot.fmu") {
            pytest.env("AUTOPILOT_FMU", f);
        }
        if f.file_name().is_some_and(|n| n == "QuadrotorLinear.fmu") {
            pytest.env("QUADROTOR_LINEAR_FMU", f);
        }
        if f.file_name().is_some_and(|n| n == "Manoeuvre.fmu") {
            pytest.env("MANOEUVRE_FMU", f);
        }
        if f.file_name().is_some_and(|n| n == "Wind.fmu") {
            pytest.env("WIND_FMU", f);
        }
    }
    // the command line the tests drive (a debug build, as `cargo test`
    // left it: building it again is a no-op)
    let mut build = crate::cargo();
    build.args(["build", "--quiet", "--package", "quadrotor-fmu"]);
    crate::run(build, "cargo build -p quadrotor-fmu (the command line the tests drive)")?;
    pytest.env("QUADROTOR_FMU_CLI", root.join("target/debug/quadrotor-fmu"));
    run(
        pytest,
        "pytest fmu-tests (fmpy, fmutool, libcosim, ecos, C host, the replay page in chromium)",
    )
}
