//! Sweeps through the packaged FMUs (`cosim::sweep`): the same rows on one
//! thread and on two, byte for byte; a run the FMU refuses is an error row
//! while the others fly; slices of runs make up the whole sweep.
//!
//! The flights are the evaluation manoeuvre of docs/ARCHITECTURE.md §6
//! shortened to 1 s (the sweep's duration override): what is tested is the
//! sweep's bookkeeping and determinism, not the flight, and 1 s keeps each
//! test within a few seconds in the debug build.

mod cosim_support;

use std::path::Path;

use cosim::load_fmus;
use cosim::sweep::{csv, summarize, Sweep, SweepFile};
use cosim::Scenario;
use cosim_support::{autopilot_fmu, fmu_dir, repo};

fn plan(text: &str) -> (Sweep, cosim::LoadedFmus, std::path::PathBuf) {
    autopilot_fmu(); // checked to be of this source tree
    let dir = fmu_dir();
    let file = SweepFile::parse(text, &repo().join("examples/sweeps/test.toml")).unwrap();
    let base = Scenario::load(file.scenario_path()).unwrap();
    let fmus = load_fmus(&base, &dir).unwrap();
    let sweep = Sweep::plan(&file, &base, &fmus, &dir, None).unwrap();
    (sweep, fmus, dir)
}

const MONTE_CARLO: &str = r#"
name = "test_mc"
scenario = "../scenarios/evaluation.toml"
seed = 99
runs = 5
duration = 1.0
[[parameter]]
variable = "plant.mass"
uniform_relative = 0.1
[[parameter]]
variable = "autopilot.kp_phi"
normal_relative = 0.2
[[parameter]]
variable = "plant.rotor_model"
choice = [1, 2]
"#;

#[test]
fn one_thread_and_two_give_the_same_file() {
    let (sweep, fmus, dir) = plan(MONTE_CARLO);
    assert_eq!(sweep.runs, 5);
    let one = csv(&sweep, &sweep.fly_all(0..5, 1, &fmus, &dir, &|| {}));
    let two = csv(&sweep, &sweep.fly_all(0..5, 2, &fmus, &dir, &|| {}));
    assert_eq!(one, two, "the rows depend on the number of threads");
    let lines: Vec<&str> = one.lines().collect();
    assert_eq!(
        lines[0],
        "run,plant.mass,autopilot.kp_phi,plant.rotor_model,status,ise_h,ise_psi,ise_v,max_altitude_error,altitude_loss,peak_speed,peak_inclination,error"
    );
    assert_eq!(lines.len(), 6);
    for (i, l) in lines[1..].iter().enumerate() {
        let f: Vec<&str> = l.split(',').collect();
        assert_eq!(f[0], i.to_string());
        assert_eq!(f[4], "ok", "{l}");
        let mass: f64 = f[1].parse().unwrap();
        assert!((7.711171 * 0.9..7.711171 * 1.1).contains(&mass), "{l}");
        // the flight is 1 s of the manoeuvre (the ramp starts at 2 s): a
        // hover whose vehicle differs from the autopilot's model, so the
        // altitude moves a little but the ISEs are finite and small
        let ise_h: f64 = f[5].parse().unwrap();
        assert!(ise_h.is_finite() && (0.0..1.0).contains(&ise_h), "{l}");
    }
    // the values differ from run to run (a sweep that sets nothing would
    // give five equal rows)
    assert_ne!(lines[1].split(',').nth(1), lines[2].split(',').nth(1));
}

#[test]
fn a_refused_value_is_an_error_row_and_the_others_fly() {
    let (sweep, fmus, dir) = plan(
        r#"
name = "test_grid"
scenario = "../scenarios/evaluation.toml"
duration = 1.0
[[parameter]]
variable = "plant.mass"
values = [7.0, -1.0, 8.0]
[[parameter]]
variable = "autopilot.enhanced_altitude"
values = [false, true]
"#,
    );
    assert_eq!(sweep.runs, 6);
    let rows = sweep.fly_all(0..6, 2, &fmus, &dir, &|| {});
    let status: Vec<bool> = rows.iter().map(|r| r.outcome.is_ok()).collect();
    assert_eq!(status, [true, true, false, false, true, true]);
    let e = rows[2].outcome.as_ref().unwrap_err();
    assert!(e.contains("mass"), "the error names the variable: {e}");
    let text = csv(&sweep, &rows);
    let line = text.lines().nth(3).unwrap();
    assert!(line.starts_with("2,-1.0,false,failed,,,,,,,,\""), "{line}");
    let s = summarize(&rows);
    assert_eq!((s.runs, s.ok, s.failed), (6, 4, 2));
    assert_eq!(s.metrics[0].metric, "ise_h");
    assert_eq!(s.metrics[0].count, 4);
    // the enhanced altitude hold (eq. 14) flies the same 1 s of hover: the
    // grid pairs (mass, basic) and (mass, enhanced) are distinct rows
    assert_ne!(rows[0].values, rows[1].values);
}

#[test]
fn slices_of_runs_make_up_the_whole_sweep() {
    let (sweep, fmus, dir) = plan(MONTE_CARLO);
    let whole = csv(&sweep, &sweep.fly_all(0..5, 2, &fmus, &dir, &|| {}));
    let mut joined = sweep.csv_header() + "\n";
    for r in [0..2, 2..2, 2..5] {
        let part = csv(&sweep, &sweep.fly_all(r, 1, &fmus, &dir, &|| {}));
        let mut lines = part.lines();
        assert_eq!(lines.next(), Some(sweep.csv_header().as_str()));
        for l in lines {
            joined.push_str(l);
            joined.push('\n');
        }
    }
    assert_eq!(joined, whole);
}

#[test]
fn the_shipped_sweep_files_plan() {
    for f in ["monte_carlo_mass_gains.toml", "grid_mass_rotor_model.toml"] {
        let path = repo().join("examples/sweeps").join(f);
        let file = SweepFile::load(&path).unwrap();
        let base = Scenario::load(file.scenario_path()).unwrap();
        let fmus = load_fmus(&base, &fmu_dir()).unwrap();
        let sweep = Sweep::plan(&file, &base, &fmus, &fmu_dir(), None).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(sweep.runs > 1, "{f}");
        // every run's scenario is the base with the values set
        let s = sweep.scenario(sweep.runs - 1).unwrap();
        for (p, v) in sweep.parameters.iter().zip(sweep.values(sweep.runs - 1)) {
            let entry = s.fmus.iter().find(|e| e.instance == p.at.instance).unwrap();
            assert_eq!(entry.start[&p.at.variable], v, "{f}: {}", p.at);
        }
    }
    let mc = SweepFile::load(repo().join("examples/sweeps/monte_carlo_mass_gains.toml")).unwrap();
    assert_eq!(mc.runs, Some(1000));
    assert_eq!(Path::new(&mc.scenario), Path::new("../scenarios/evaluation.toml"));
}

#[test]
fn a_sweep_that_cannot_be_flown_is_refused_naming_why() {
    autopilot_fmu();
    let dir = fmu_dir();
    let head = "name = \"bad\"\nscenario = \"../scenarios/evaluation.toml\"\nseed = 1\nruns = 2\n";
    let cases = [
        ("[[parameter]]\nvariable = \"plant.masss\"\nuniform_relative = 0.1\n", "no variable 'masss'"),
        ("[[parameter]]\nvariable = \"plant.altitude\"\nuniform_relative = 0.1\n", "not a parameter or an input"),
        ("[[parameter]]\nvariable = \"wing.mass\"\nuniform_relative = 0.1\n", "no instance 'wing'"),
        ("[[parameter]]\nvariable = \"plant.rotor_model\"\nuniform = [1.0, 2.0]\n", "needs a Real variable"),
        ("[[parameter]]\nvariable = \"plant.mass\"\nuniform_relative = 0.1\nnormal = [1.0, 0.1]\n", "exactly one of"),
        (
            "[[parameter]]\nvariable = \"plant.mass\"\nuniform_relative = 0.1\n[[parameter]]\nvariable = \"plant.Ixx\"\nvalues = [0.1]\n",
            "not both",
        ),
        ("[[parameter]]\nvariable = \"plant.mass\"\nuniform = [2.0, 1.0]\n", "lo ≤ hi"),
    ];
    for (params, why) in cases {
        let file = SweepFile::parse(&format!("{head}{params}"), &repo().join("examples/sweeps/bad.toml")).unwrap();
        let base = Scenario::load(file.scenario_path()).unwrap();
        let fmus = load_fmus(&base, &dir).unwrap();
        let e = Sweep::plan(&file, &base, &fmus, &dir, None).unwrap_err().to_string();
        assert!(e.contains(why) && e.contains("bad.toml"), "{params}: {e}");
    }
}
