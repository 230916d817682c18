//! Project automation (the xtask convention: `cargo xtask <command>`).
//!
//! * `package` — release build of every FMU and `target/fmu/<Model>.fmu`.
//! * `codegen [--check]` — write (or check) the committed generated files:
//!   `modelDescription/<Model>.xml` and `include/quadrotor_fmu_fmi2.h`.
//! * `test` — every test: formatting, clippy, Rust tests, packaging, and the
//!   importer tests of `fmu-tests/` in a virtual environment it creates.
//! * `bench` — the benchmarks (criterion), with their ratios to the targets.
//! * `demo` — the paper's section 3 evaluation through the packaged FMUs:
//!   CSVs, figures and the ISE table in `target/demo/` (see `demo.rs`).
//! * `cosim SCENARIO.toml [--fmu-dir D] [--csv F] [--set inst.var=V]…` — any
//!   scenario through the co-simulation master.
//! * `ssp [SCENARIO.toml] [--fmu-dir D] [--out F]` — an SSP 1.0 archive of a
//!   scenario (default: the evaluation → `target/fmu/QuadrotorSystem.ssp`).

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

mod demo;
mod package;
mod pytests;
mod ssp;

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the repository")
        .to_path_buf()
}

fn cargo() -> Command {
    let mut c = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    c.current_dir(repo_root());
    c
}

/// Run a command, failing with its description.
fn run(mut cmd: Command, what: &str) -> Result<(), String> {
    eprintln!("xtask: {what}");
    let status = cmd.status().map_err(|e| format!("{what}: could not start: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what}: failed with {status}"))
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("package") => package::package().map(|_| ()),
        Some("codegen") => package::codegen(args.iter().any(|a| a == "--check")),
        Some("test") => test(),
        Some("bench") => bench(),
        Some("demo") => demo::demo(&args[1..]),
        Some("cosim") => demo::cosim(&args[1..]),
        Some("ssp") => ssp::ssp(&args[1..]),
        _ => {
            eprintln!(
                "usage: cargo xtask <package | codegen [--check] | test | bench | demo | cosim SCENARIO.toml [options] | ssp [SCENARIO.toml] [options]>"
            );
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn test() -> Result<(), String> {
    let mut fmt = cargo();
    fmt.args(["fmt", "--all", "--", "--check"]);
    run(fmt, "cargo fmt --check")?;
    let mut clippy = cargo();
    clippy.args(["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"]);
    run(clippy, "cargo clippy -D warnings")?;
    // Packaging comes before the Rust tests: the co-simulation master's tests
    // (tests/cosim_*.rs) drive the packaged .fmu archives, as an importer does.
    let fmus = package::package()?;
    let mut t = cargo();
    t.args(["test", "--workspace"]);
    run(
        t,
        "cargo test (unit, physics, export layer, generated files, co-simulation master)",
    )?;
    pytests::run_pytests(&fmus)
}

fn bench() -> Result<(), String> {
    package::package()?;
    let mut b = cargo();
    b.args(["bench", "--bench", "do_step", "--", "--noplot"]);
    b.env("QUADROTOR_SO", repo_root().join("target/release/libQuadrotor.so"));
    run(b, "cargo bench (target: one 1 ms Quadrotor doStep <= 1 us)")
}
