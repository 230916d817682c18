//! The `quadrotor-fmu` binary as a user runs it: from a directory of their
//! own, the FMUs named by `--fmu-dir`, every command of `--help` run once
//! and its output checked for what the command promises.

mod cosim_support;

use std::path::{Path, PathBuf};
use std::process::Command;

/// The commands `--help` must list: every user command.
const COMMANDS: [&str; 10] = [
    "demo",
    "powertrain",
    "replay",
    "cosim",
    "sweep",
    "ssp",
    "linearize",
    "loadmap",
    "rotor-report",
    "fit-autopilot-rotor",
];

fn binary() -> Command {
    Command::new(env!("CARGO_BIN_EXE_quadrotor-fmu"))
}

/// Run the binary in `cwd` with `args`; its stdout, or a panic with both
/// streams.
fn run(cwd: &Path, args: &[&str]) -> String {
    let out = binary().current_dir(cwd).args(args).output().expect("the binary runs");
    let text = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    assert!(
        out.status.success(),
        "quadrotor-fmu {}: {}\nstdout:\n{}\nstderr:\n{}",
        args.join(" "),
        out.status,
        text(&out.stdout),
        text(&out.stderr)
    );
    text(&out.stdout)
}

/// The packaged FMUs (of this source tree: their GUIDs are checked).
fn fmu_dir() -> String {
    cosim_support::quadrotor_fmu();
    cosim_support::autopilot_fmu();
    cosim_support::wind_fmu();
    cosim_support::fmu_dir().display().to_string()
}

fn files(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok()?.file_name().to_str().map(str::to_owned))
        .collect();
    v.sort();
    v
}

#[test]
fn help_lists_every_user_command_in_the_users_words() {
    let help = run(Path::new("."), &["--help"]);
    for c in COMMANDS {
        assert!(
            help.lines().any(|l| l.trim_start().starts_with(c)),
            "--help does not list {c}:\n{help}"
        );
    }
    assert!(!help.contains("issue"), "help texts cite no issues:\n{help}");
    for c in COMMANDS {
        let h = run(Path::new("."), &[c, "--help"]);
        assert!(!h.contains("issue #"), "{c} --help cites an issue:\n{h}");
        assert!(
            !h.contains("xtask ") || h.contains("cargo xtask package"),
            "{c} --help:\n{h}"
        );
    }
}

#[test]
fn a_missing_fmu_directory_says_where_the_fmus_come_from() {
    let cwd = tempfile::tempdir().unwrap();
    let out = binary()
        .current_dir(cwd.path())
        .args(["cosim", "hover"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("quadrotor-fmu: error:") && err.contains("Quadrotor.fmu"),
        "{err}"
    );
    let out = binary()
        .current_dir(cwd.path())
        .args(["cosim", "no_such_scenario"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("nor a built-in scenario (one of evaluation, hover"),
        "{err}"
    );
}

#[test]
fn demo_and_replay_write_the_table_the_figures_and_the_page() {
    let fmus = fmu_dir();
    let cwd = tempfile::tempdir().unwrap();
    let out = cwd.path().join("demo");
    let printed = run(cwd.path(), &["demo", "--fmu-dir", &fmus, "--out", "demo"]);
    // the table of the paper's figures of merit, three autopilots
    assert!(printed.contains("| ISE altitude [m²·s] |"), "{printed}");
    let have = files(&out);
    for f in [
        "evaluation_basic_loadmap.csv",
        "evaluation_enhanced_loadmap.csv",
        "evaluation_coupled_loadmap.csv",
        "evaluation_basic_quadratic.csv",
        "evaluation_enhanced_quadratic.csv",
        "fig15_roll.png",
        "fig20_azimuth.png",
        "table.md",
        "table.json",
        "replay.html",
    ] {
        assert!(have.contains(&f.to_owned()), "{f} missing from {have:?}");
    }
    // the page again from the CSVs and table.json: the same bytes
    run(cwd.path(), &["replay", "--from", "demo", "--out", "again.html"]);
    assert_eq!(
        std::fs::read(out.join("replay.html")).unwrap(),
        std::fs::read(cwd.path().join("again.html")).unwrap()
    );
}

/// `powertrain`: the evaluation on the lag model and on two packs through
/// the packaged FMUs. The full pack flies as the lag model (max |Δh|
/// within 1 cm: the speed controllers' closed loop is the lag, exactly for
/// Q ∝ Ω²) and never reaches its cut-off; the 5 % pack reaches it in the
/// hold (the manoeuvre starts its tilt at 2 s and holds to 14 s) and loses
/// the height by tens of metres.
#[test]
fn powertrain_flies_the_evaluation_on_full_and_nearly_empty_packs() {
    let fmus = fmu_dir();
    let cwd = tempfile::tempdir().unwrap();
    let printed = run(
        cwd.path(),
        &["powertrain", "--fmu-dir", &fmus, "--out", "p", "--charge", "1,0.05"],
    );
    assert!(printed.contains("| pack at 100 % |"), "{printed}");
    let have = files(&cwd.path().join("p"));
    for f in [
        "powertrain.md",
        "powertrain.json",
        "powertrain_altitude.png",
        "powertrain_voltage.png",
        "powertrain_lag.csv",
        "powertrain_1.csv",
        "powertrain_0.05.csv",
    ] {
        assert!(have.contains(&f.to_owned()), "{f} missing from {have:?}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(cwd.path().join("p/powertrain.json")).unwrap()).unwrap();
    let flights = json["flights"].as_array().unwrap();
    let error = |k: usize| flights[k]["max_altitude_error"].as_f64().unwrap();
    assert!((error(1) - error(0)).abs() < 0.01, "{json}");
    assert!(flights[1]["cut_off_at"].is_null(), "{json}");
    let cut = flights[2]["cut_off_at"].as_f64().unwrap();
    assert!((2.0..14.0).contains(&cut), "{json}");
    assert!(error(2) > 10.0, "{json}");
    // a charge outside (0, 1] is refused by name
    let out = binary()
        .current_dir(cwd.path())
        .args(["powertrain", "--fmu-dir", &fmus, "--charge", "1.5"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--charge: 1.5"));
}

#[test]
fn the_confined_demo_flies_every_flight_of_the_set() {
    let fmus = fmu_dir();
    let cwd = tempfile::tempdir().unwrap();
    let printed = run(cwd.path(), &["demo", "--confined", "--fmu-dir", &fmus, "--out", "c"]);
    let flights = quadrotor_fmu::confined::flights(None).unwrap();
    for f in &flights {
        assert!(printed.contains(f.title), "no row for {}:\n{printed}", f.title);
        assert!(cwd.path().join("c").join(format!("{}.csv", f.key)).is_file());
    }
}

#[test]
fn cosim_flies_a_builtin_scenario_with_overrides_from_any_directory() {
    let fmus = fmu_dir();
    let cwd = tempfile::tempdir().unwrap();
    let printed = run(
        cwd.path(),
        &[
            "cosim",
            "hover",
            "--fmu-dir",
            &fmus,
            "--csv",
            "h.csv",
            "--set",
            "plant.mass=8.0",
        ],
    );
    assert!(
        printed.contains("hover: loaded") && printed.contains("wrote h.csv"),
        "{printed}"
    );
    let csv = std::fs::read_to_string(cwd.path().join("h.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.starts_with("time,") && header.contains("plant.altitude"),
        "{header}"
    );
    assert!(csv.lines().count() > 100);
}

#[test]
fn sweep_writes_one_row_per_run() {
    let fmus = fmu_dir();
    let cwd = tempfile::tempdir().unwrap();
    let sweep = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/sweeps/grid_mass_rotor_model.toml");
    let printed = run(
        cwd.path(),
        &[
            "sweep",
            sweep.to_str().unwrap(),
            "--fmu-dir",
            &fmus,
            "--duration",
            "0.2",
            "--quiet",
            "--csv",
            "-",
        ],
    );
    let rows: Vec<&str> = printed.lines().collect();
    // header + 3 masses × 2 rotor models × 2 altitude enhancements
    assert_eq!(rows.len(), 13, "{printed}");
    assert!(rows[1..].iter().all(|r| r.split(',').nth(4) == Some("ok")), "{printed}");
}

#[test]
fn ssp_writes_an_archive_with_the_system_and_its_fmus() {
    let fmus = fmu_dir();
    let cwd = tempfile::tempdir().unwrap();
    run(cwd.path(), &["ssp", "--fmu-dir", &fmus, "--out", "s.ssp"]);
    let mut zip = zip::ZipArchive::new(std::fs::File::open(cwd.path().join("s.ssp")).unwrap()).unwrap();
    let names: Vec<String> = (0..zip.len())
        .map(|i| zip.by_index(i).unwrap().name().to_owned())
        .collect();
    for n in [
        "SystemStructure.ssd",
        "resources/Quadrotor.fmu",
        "resources/Autopilot.fmu",
        "resources/manoeuvre.fmu",
    ] {
        assert!(names.iter().any(|x| x == n), "{n} not in {names:?}");
    }
}

#[test]
fn linearize_writes_the_matrices_and_prints_the_modes() {
    let fmus = fmu_dir();
    let cwd = tempfile::tempdir().unwrap();
    let printed = run(cwd.path(), &["linearize", "--fmu-dir", &fmus, "--out", "lin"]);
    assert!(
        printed.contains("Trim: ground speed 0 m/s") && printed.contains("Modes:"),
        "{printed}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(cwd.path().join("lin/hover.json")).unwrap()).unwrap();
    let n = json["states"].as_array().unwrap().len();
    assert_eq!(json["A"].as_array().unwrap().len(), n);
    for m in ["A", "B", "C", "D"] {
        assert!(cwd.path().join(format!("lin/hover_{m}.csv")).is_file());
    }
}

#[test]
fn loadmap_rotor_report_and_the_fit_run() {
    let fmus = fmu_dir();
    let cwd = tempfile::tempdir().unwrap();
    // the repository's cache: current after `cargo xtask package`, so this
    // checks the fingerprint rather than spending a generation
    let cache = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/loadmap");
    let printed = run(cwd.path(), &["loadmap", "--out", cache.to_str().unwrap()]);
    assert!(printed.trim_end().ends_with("loadmap_15x4.json"), "{printed}");
    let report = run(cwd.path(), &["rotor-report"]);
    assert!(report.contains("C_T") || report.contains("CT"), "{report}");
    let fit = run(cwd.path(), &["fit-autopilot-rotor", "--fmu-dir", &fmus]);
    assert!(fit.contains("thrust_model_c_ax"), "{fit}");
}
