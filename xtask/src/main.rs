//! Project automation (the xtask convention: `cargo xtask <command>`).
//!
//! * `package` — release build of every FMU and `target/fmu/<Model>.fmu`.
//! * `codegen [--check]` — write (or check) the committed generated files:
//!   `modelDescription/<Model>.xml` and `include/quadrotor_fmu_fmi2.h`.
//! * `test` — every test: formatting, clippy, Rust tests, packaging, and the
//!   importer tests of `fmu-tests/` in a virtual environment it creates.
//! * `bench` — the benchmarks (criterion), with their ratios to the targets.
//! * `loadmap` — generate the default load map into `target/loadmap/`.
//! * `rotor-report` — the rotor model's validation against measurements.
//! * `evaluate` — the evaluation manoeuvre of SPEC §6, basic vs enhanced
//!   autopilot: the table of integral square errors (plant and autopilot
//!   co-simulated in-process through their FMU models, 1 ms steps; the
//!   figures through the packaged FMUs are checked by `fmu-tests/`).
//! * `demo` — the paper's section 3 evaluation through the packaged FMUs:
//!   CSVs, figures and the ISE table in `target/demo/` (see `demo.rs`).
//! * `cosim SCENARIO.toml [--fmu-dir D] [--csv F] [--set inst.var=V]…` — any
//!   scenario through the co-simulation master.
//! * `ssp [SCENARIO.toml] [--fmu-dir D] [--out F]` — an SSP 1.0 archive of a
//!   scenario (default: the evaluation → `target/fmu/QuadrotorSystem.ssp`).

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

mod demo;
mod loadmap;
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
        Some("loadmap") => loadmap::loadmap().map(|_| ()),
        Some("rotor-report") => loadmap::rotor_report(),
        Some("evaluate") => evaluate(),
        _ => {
            eprintln!(
                "usage: cargo xtask <package | codegen [--check] | test | bench | demo | evaluate | loadmap | rotor-report\n\
                 | cosim SCENARIO.toml [options] | ssp [SCENARIO.toml] [options]>"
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
    run(b, "cargo bench (target: one 1 ms Quadrotor doStep <= 1 us)")?;
    let mut b = cargo();
    b.args(["bench", "--bench", "autopilot_do_step", "--", "--noplot"]);
    b.env("AUTOPILOT_SO", repo_root().join("target/release/libAutopilot.so"));
    run(b, "cargo bench (target: one Autopilot doStep <= 0.3 us)")?;
    print_ratios()
}

/// Criterion's mean estimate [ns] of a benchmark (target/criterion/<id>/new).
fn estimate_ns(id: &str) -> Result<f64, String> {
    let path = repo_root().join("target/criterion").join(id).join("new/estimates.json");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    v["mean"]["point_estimate"]
        .as_f64()
        .ok_or_else(|| format!("{}: no mean.point_estimate", path.display()))
}

/// The benchmark figures against their targets, and the map's speed-up.
fn print_ratios() -> Result<(), String> {
    let quadratic = estimate_ns("plant/doStep_1ms_quadratic")?;
    let map = estimate_ns("plant/doStep_1ms_loadmap")?;
    let bem = estimate_ns("plant/doStep_1ms_blade_element")?;
    println!("benchmark figures (criterion means, one 1 ms fmi2DoStep through the C ABI):");
    println!(
        "  quadratic rotors      {quadratic:10.0} ns   target 1000 ns   ratio {:.2}",
        quadratic / 1000.0
    );
    println!(
        "  load-map rotors       {map:10.0} ns   target 1500 ns   ratio {:.2}",
        map / 1500.0
    );
    println!(
        "  direct blade element  {bem:10.0} ns   {:.0}x the load map (the paper's reason for the maps); real time x{:.1}",
        bem / map,
        1e6 / bem
    );
    Ok(())
}

/// `cargo xtask evaluate`: SPEC §6, basic vs enhanced, default plant and
/// autopilot (every gain shared; only the two switches differ), then the
/// same comparison with thrust margin (rotor limit 1300 rad/s on both
/// models, for both runs) to show the enhancements apart from the rotors'
/// limit. In-process co-simulation of the two FMU models.
fn evaluate() -> Result<(), String> {
    use quadrotor_fmu::autopilot::evaluation::{report, run_manoeuvre, ManoeuvreResult};
    let h = 1e-3;
    let aero = std::sync::Arc::new(quadrotor_fmu::plant::quadrotor::RotorAero::from_file(
        quadrotor_fmu::aero::default_loadmap(&|_, _| {})?,
        quadrotor_fmu::aero::DEFAULT_LOADMAP_FILE,
    )?);
    let plant = || quadrotor_fmu::plant::Quadrotor::with_aero(aero.clone());
    let verdict = |b: &ManoeuvreResult, e: &ManoeuvreResult| {
        let (rh, rpsi) = (b.ise_altitude / e.ise_altitude, b.ise_azimuth / e.ise_azimuth);
        let word = |ok: bool| if ok { "met" } else { "NOT met" };
        format!(
            "issue #4 targets: ISE_h ratio >= 5: {rh:.2} ({}); ISE_psi ratio >= 2: {rpsi:.2} ({})\n",
            word(rh >= 5.0),
            word(rpsi >= 2.0)
        )
    };
    let basic = run_manoeuvre(plant(), false, h, |_, _| {})?;
    let enhanced = run_manoeuvre(plant(), true, h, |_, _| {})?;
    println!("{}{}", report(&basic, &enhanced), verdict(&basic, &enhanced));
    if basic.saturated_fraction > 0.0 || enhanced.saturated_fraction > 0.0 {
        println!(
            "The rotor commands reach their limits in both runs: at 45/45 deg the vehicle accelerates until the\n\
             fuselage drag needs more thrust than omega_max gives, and both autopilots lose altitude alike.\n"
        );
    }
    let margin = |q: &mut quadrotor_fmu::plant::Quadrotor, a: &mut quadrotor_fmu::autopilot::Autopilot| {
        q.params.omega_max = 1300.0;
        a.params.omega_max = 1300.0;
    };
    let basic = run_manoeuvre(plant(), false, h, margin)?;
    let enhanced = run_manoeuvre(plant(), true, h, margin)?;
    println!(
        "Sensitivity (not the SPEC run): plant and autopilot omega_max = 1300 rad/s, same for both runs\n\n{}{}",
        report(&basic, &enhanced),
        verdict(&basic, &enhanced)
    );
    Ok(())
}
