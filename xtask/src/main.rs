//! Project automation (the xtask convention: `cargo xtask <command>`): the
//! developer's build and test tool. The user's commands are the
//! `quadrotor-fmu` binary (`crates/cli`); `demo` is here as well, as the
//! README's first command, because it packages the FMUs first.
//!
//! * `package` — release build of every FMU and `target/fmu/<Model>.fmu`.
//! * `codegen [--check]` — write (or check) the committed generated files:
//!   `modelDescription/<Model>.xml` and `include/quadrotor_fmu_fmi2.h`.
//! * `check` — the crate graph obeys the crate map (docs/ARCHITECTURE.md §7).
//! * `test` — every test: the crate graph, the generated files, formatting, clippy, cargo doc
//!   (warnings are errors), Rust tests, packaging, 60 s of `fuzz`, and the importer tests of
//!   `fmu-tests/` in a virtual environment it creates.
//! * `bench [--quick] [--repeats N]` — the speed table through the packaged FMUs (C host), with
//!   targets and baselines timed in the same run (a thin call into `fmu_bench`, crates/bench).
//! * `demo [--confined]` — `package`, then `quadrotor-fmu demo` into `target/demo/`.
//! * `fuzz [--seconds N] [--fmu NAME] [--seed S] [--case I] [--reference]` — call-sequence
//!   fuzzing of the packaged FMUs' C API in `fmi-fuzz` child processes (`crates/fuzz`);
//!   `--case` replays one case with every call traced, `--reference` adds the
//!   Reference-FMUs of `$REFERENCE_FMUS` and a benchmark table.

use std::path::PathBuf;
use std::process::ExitCode;

mod fuzz;
mod package;
mod pytests;

pub(crate) use xtask::repo_root;

fn cargo() -> std::process::Command {
    let mut c = std::process::Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    c.current_dir(repo_root());
    c
}

/// Run a command, failing with its description.
fn run(mut cmd: std::process::Command, what: &str) -> Result<(), String> {
    eprintln!("xtask: {what}");
    let status = cmd.status().map_err(|e| format!("{what}: could not start: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what}: failed with {status}"))
    }
}

/// Project automation for quadrotor-fmu (`cargo xtask <command>`).
#[derive(clap::Parser)]
#[command(name = "cargo xtask", about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Subcommand)]
enum Command {
    /// Release build of every FMU and target/fmu/<Model>.fmu.
    Package,
    /// Write (or check) the committed generated files: modelDescription/*.xml, include/*.h.
    Codegen {
        /// Fail naming each stale file instead of writing it.
        #[arg(long)]
        check: bool,
    },
    /// Check that the crate graph obeys the crate map (docs/ARCHITECTURE.md §7).
    Check,
    /// Every test: crate graph, generated files, fmt, clippy, cargo doc, Rust tests, fuzzing, importer tests.
    Test,
    /// The speed table: communication steps through the packaged FMUs, instantiation,
    /// load-map generation, the evaluation flight; targets and baselines from the same run.
    Bench(fmu_bench::BenchArgs),
    /// Package the FMUs, then the paper's evaluation through them (`quadrotor-fmu demo`): CSVs,
    /// figures, table, replay page in target/demo/.
    Demo {
        /// Instead, the flights near the ground, a ceiling, a table edge and in turbulence:
        /// CSVs, figures, table in target/demo/confined/.
        #[arg(long)]
        confined: bool,
    },
    /// Call-sequence fuzzing of the packaged FMUs' C API (crates/fuzz, `fmi-fuzz`).
    Fuzz(fuzz::FuzzArgs),
}

fn main() -> ExitCode {
    let cli = <Cli as clap::Parser>::parse();
    let result = match cli.command {
        Command::Package => package::package().map(|_| ()),
        Command::Codegen { check } => xtask::codegen::codegen(check),
        Command::Check => xtask::crate_graph::check(),
        Command::Test => test(),
        Command::Bench(args) => package::package().and_then(|_| fmu_bench::bench(args)),
        Command::Demo { confined } => demo(confined),
        Command::Fuzz(args) => fuzz::fuzz(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// `cargo xtask demo [--confined]`: package, then the product's demo.
fn demo(confined: bool) -> Result<(), String> {
    package::package()?;
    let root = repo_root();
    let fmu_dir = root.join("target/fmu");
    if confined {
        quadrotor_fmu::demo_confined::run(&fmu_dir, &root.join("target/demo/confined"))
    } else {
        quadrotor_fmu::demo::run(&fmu_dir, &root.join("target/demo"))
    }
}

/// `quadrotor-fmu vehicle build` of every file of `examples/vehicles/` into
/// `target/vehicles/<file stem>/`, with the tuned autopilot's FMU.
fn build_example_vehicles() -> Result<(), String> {
    let root = repo_root();
    let mut files: Vec<PathBuf> = std::fs::read_dir(root.join("examples/vehicles"))
        .map_err(|e| format!("examples/vehicles: {e}"))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    for file in files {
        let stem = file
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let started = std::time::Instant::now();
        let built = quadrotor_fmu::vehicle_build::build(&quadrotor_fmu::vehicle_build::BuildArgs {
            file: file.clone(),
            fmu_dir: root.join("target/fmu"),
            out: Some(root.join("target/vehicles").join(&stem)),
            autopilot_fmu: true,
            quiet: true,
        })?;
        eprintln!(
            "xtask: built {} in {:.1} s",
            built.fmu.display(),
            started.elapsed().as_secs_f64()
        );
    }
    Ok(())
}

/// Run one stage of `cargo xtask test`, noting how long it took.
fn stage<T>(
    times: &mut Vec<(&'static str, f64)>,
    name: &'static str,
    f: impl FnOnce() -> Result<T, String>,
) -> Result<T, String> {
    let started = std::time::Instant::now();
    let result = f();
    times.push((name, started.elapsed().as_secs_f64()));
    result
}

/// The Python environment of the importer tests, prepared on a thread
/// while the cargo stages run (apt-get and pip: mostly waiting on
/// downloads and unpacking, which would otherwise add minutes to CI).
type Preparing = std::thread::JoinHandle<Result<PathBuf, String>>;

fn test() -> Result<(), String> {
    let mut times = Vec::new();
    let mut preparing = Some(std::thread::spawn(pytests::prepare));
    let result = test_stages(&mut times, &mut preparing);
    if let Some(p) = preparing {
        // a stage failed before pytest: let apt-get and pip finish rather
        // than kill them halfway through an install
        eprintln!("xtask: waiting for the Python environment to finish before exiting");
        let _ = p.join();
    }
    // where the time went (CI has a budget): printed on success and failure
    let total: f64 = times.iter().map(|(_, s)| s).sum();
    eprintln!("xtask: test stages (wall-clock):");
    for (name, secs) in &times {
        eprintln!("xtask:   {name:<44} {secs:>7.1} s");
    }
    eprintln!("xtask:   {:<44} {total:>7.1} s", "total");
    result
}

fn test_stages(times: &mut Vec<(&'static str, f64)>, preparing: &mut Option<Preparing>) -> Result<(), String> {
    stage(times, "crate graph, generated files, fmt", || {
        xtask::crate_graph::check()?;
        xtask::codegen::codegen(true)?;
        let mut fmt = cargo();
        fmt.args(["fmt", "--all", "--", "--check"]);
        run(fmt, "cargo fmt --check")
    })?;
    stage(times, "cargo clippy -D warnings", || {
        let mut clippy = cargo();
        clippy.args(["clippy", "--workspace", "--all-targets", "--", "-D", "warnings"]);
        run(clippy, "cargo clippy -D warnings")
    })?;
    // Every intra-doc link must resolve: unit brackets in doc comments are
    // escaped (`\[s\]`), references to items name public ones.
    stage(times, "cargo doc", || {
        let mut doc = cargo();
        doc.args(["doc", "--workspace", "--no-deps"]);
        doc.env("RUSTDOCFLAGS", "-D warnings");
        run(doc, "cargo doc (warnings are errors: every intra-doc link resolves)")
    })?;
    // Packaging comes before the Rust tests: the co-simulation master's tests
    // (crates/cosim/tests/, crates/cli/tests/) drive the packaged .fmu
    // archives, as an importer does.
    let fmus = stage(times, "package (release build, load map)", package::package)?;
    // the example vehicles, built as a user builds theirs: the Rust tests
    // (crates/cli/tests/vehicles.rs) and the importer tests read them
    stage(times, "vehicle build examples/vehicles/*.toml", build_example_vehicles)?;
    stage(times, "cargo test (build and run)", || {
        let mut t = cargo();
        t.args(["test", "--workspace"]);
        run(
            t,
            "cargo test (unit, physics, export layer, generated files, co-simulation master)",
        )
    })?;
    // Call-sequence fuzzing of the packaged FMUs' C API, 60 s split
    // between them; any finding fails the test.
    stage(times, "fuzz (60 s)", || fuzz::fuzz(fuzz::FuzzArgs::for_test(60)))?;
    // the linear model's files, read by fmu-tests/test_linear_lqr.py
    stage(times, "linearize hover", || {
        let root = repo_root();
        quadrotor_fmu::linearize::linearize_command(quadrotor_fmu::linearize::LinearizeArgs::hover(
            &root.join("target/fmu"),
            &root.join("target/linear"),
        ))
    })?;
    let python = stage(times, "wait for the Python environment (own thread)", || {
        preparing
            .take()
            .ok_or("the Python environment was not being prepared")?
            .join()
            .map_err(|_| "preparing the Python environment panicked".to_string())?
    })?;
    stage(times, "pytest fmu-tests", || pytests::run_pytests(&python, &fmus))
}
