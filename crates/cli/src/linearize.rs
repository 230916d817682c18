//! `quadrotor-fmu linearize`: trim the plant for a flight condition, linearize
//! it there, print the trim and the mode table, and write the matrices
//! (docs/ARCHITECTURE.md §12).
//!
//! Files, in `target/linear/` (or `--out`), named after the condition
//! (`hover`, `level15`, `climb2` …):
//! * `<stem>.json` — the condition, the trim (state, inputs, residuals), the
//!   names, units and trim values of the states, inputs and outputs, A, B,
//!   C, D as arrays of rows, the step check and the modes. One line reads
//!   it: Python `json.load(open(f))`, MATLAB `jsondecode(fileread(f))`.
//! * `<stem>_A.csv` … `<stem>_D.csv` — the bare matrices, for
//!   `numpy.loadtxt(f, delimiter=",")` or MATLAB `readmatrix(f)`.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use fmi_export::FmuModel;
use quadrotor_linear::{linearize, mode_table, trim, FlightCondition};
use quadrotor_plant::{Quadrotor, RotorAero, RotorModelKind};

/// `quadrotor-fmu linearize`.
#[derive(clap::Args, Debug)]
pub struct LinearizeArgs {
    /// The flight condition: hover, level:V (m/s over the ground), climb:R
    /// or descent:R (m/s), joined by + (level:10+climb:2).
    #[arg(long, default_value = "hover")]
    condition: String,
    /// Track over the ground and heading [deg from north].
    #[arg(long, default_value_t = 0.0)]
    track: f64,
    /// Steady wind N,E,D [m/s] (where the air moves to).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true, default_values_t = [0.0, 0.0, 0.0])]
    wind: Vec<f64>,
    /// Rotor model: 1 quadratic, 2 load map, 3 blade element (the plant's
    /// rotor_model codes).
    #[arg(long, default_value_t = 2)]
    rotor_model: i32,
    /// Output directory.
    #[arg(long, default_value = "target/linear")]
    out: PathBuf,
    /// The load map (binary or JSON) [default: the one packaged in FMU_DIR/Quadrotor.fmu].
    #[arg(long)]
    map: Option<PathBuf>,
    /// Where the packaged FMUs are (the default map; --compare).
    #[arg(long, default_value = crate::DEFAULT_FMU_DIR)]
    fmu_dir: PathBuf,
    /// Also fly this scenario (a file or a built-in name such as evaluation, the 45°/45°
    /// manoeuvre) through the packaged FMUs twice, on Quadrotor.fmu and on QuadrotorLinear.fmu
    /// trimmed for the condition, and report where the two flights part.
    #[arg(long)]
    compare: Option<PathBuf>,
    /// Trim and linearize a vehicle of `vehicle build` (its vehicle file, its FMU or the
    /// directory the build wrote) instead of the default plant (not with --compare: the
    /// comparison flies QuadrotorLinear.fmu, which is the default vehicle's).
    #[arg(long, conflicts_with_all = ["map", "compare"])]
    vehicle: Option<PathBuf>,
    /// A start value of the plant, plant.variable=VALUE or variable=VALUE (TOML syntax for the
    /// value: `--set plant.powertrain=true`, `--set mass=8.2`); repeatable, applied after the
    /// vehicle's values (not with --compare, which flies the FMUs' own values).
    #[arg(long, conflicts_with = "compare")]
    set: Vec<String>,
}

impl LinearizeArgs {
    /// Hover with the load-map rotors of the FMUs in `fmu_dir` into `out`
    /// (what `cargo xtask test` writes for the importer-side tests).
    pub fn hover(fmu_dir: &Path, out: &Path) -> Self {
        LinearizeArgs {
            condition: "hover".to_owned(),
            track: 0.0,
            wind: vec![0.0; 3],
            rotor_model: 2,
            out: out.to_path_buf(),
            map: None,
            fmu_dir: fmu_dir.to_path_buf(),
            compare: None,
            vehicle: None,
            set: Vec::new(),
        }
    }
}

fn matrix_rows(m: &quadrotor_linear::DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows()).map(|i| m.row(i).iter().copied().collect()).collect()
}

fn csv(m: &quadrotor_linear::DMatrix<f64>) -> String {
    let mut s = String::new();
    for i in 0..m.nrows() {
        let row: Vec<String> = m.row(i).iter().map(|x| format!("{x:e}")).collect();
        s.push_str(&row.join(","));
        s.push('\n');
    }
    s
}

/// The JSON form of a mode: non-finite figures as null.
fn finite(x: f64) -> serde_json::Value {
    if x.is_finite() {
        serde_json::json!(x)
    } else {
        serde_json::Value::Null
    }
}

/// Run the command.
pub fn linearize_command(args: LinearizeArgs) -> Result<(), String> {
    let wind: [f64; 3] = args
        .wind
        .clone()
        .try_into()
        .map_err(|_| "--wind takes three numbers N,E,D".to_owned())?;
    let condition = FlightCondition::parse(&args.condition)?
        .with_track(args.track.to_radians())
        .with_wind(wind);
    let kind = RotorModelKind::from_code(args.rotor_model).map_err(|e| format!("--rotor-model: {e}"))?;
    let vehicle = args
        .vehicle
        .as_deref()
        .map(|v| crate::vehicle_use::locate(v, &args.fmu_dir))
        .transpose()?;
    let mut plant = match &vehicle {
        Some(v) => crate::vehicle_use::plant(v)?,
        None => {
            let file = crate::loadmap::given_or_packaged(args.map.as_deref(), &args.fmu_dir)?;
            Quadrotor::with_aero(Arc::new(RotorAero::from_file(&file, rotor_aero::DEFAULT_LOADMAP_FILE)?))
        }
    };
    plant.parameters_mut().rotors.rotor_model = kind;
    for s in &args.set {
        let usage = format!("--set {s}: takes plant.variable=VALUE or variable=VALUE");
        let (target, value) = crate::cosim_cmd::parse_set(s, &usage)?;
        let name = target.strip_prefix("plant.").unwrap_or(&target);
        crate::closed_loop::set_toml(&mut plant, name, &value).map_err(|e| format!("--set {s}: {e}"))?;
    }
    Quadrotor::interface()
        .table
        .check_values(&plant)
        .map_err(|e| format!("--set: the plant: {e}"))?;
    let t = trim(&plant, &condition)?;
    let l = linearize(&plant, &t)?;
    // with the powertrain, B tells the motors' closed loop from their pole
    let m = l.modes();

    println!("Trim: {condition}, rotor model {kind:?}");
    let e = t.euler();
    println!(
        "  phi = {:.6} deg, theta = {:.6} deg, psi = {:.6} deg",
        e[0].to_degrees(),
        e[1].to_degrees(),
        e[2].to_degrees()
    );
    let o = t.omega();
    println!(
        "  omega_1..4 = {:.4}, {:.4}, {:.4}, {:.4} rad/s (omega_max {} rad/s)",
        o[0],
        o[1],
        o[2],
        o[3],
        plant.parameters().vehicle.omega_max
    );
    println!(
        "  residuals: force {:.2e} of the weight, moment {:.2e} of the mean rotor torque ({:.4} N.m); {} Newton iterations",
        t.force_residual, t.moment_residual, t.rotor_torque, t.iterations
    );
    println!(
        "Linearization: {} states, {} inputs, {} outputs; halving the steps changes at most {:.2e} ({}; tolerance {:e})",
        l.states.len(),
        l.inputs.len(),
        l.outputs.len(),
        l.step_check.worst,
        l.step_check.at,
        l.step_check.tolerance
    );
    println!("Modes:");
    print!("{}", mode_table(&m));

    let dir = args.out.clone();
    crate::create_dir(&dir)?;
    let stem = condition.file_stem();
    let modes_json: Vec<serde_json::Value> = m
        .iter()
        .map(|m| {
            serde_json::json!({
                "name": m.name, "re": m.re, "im": m.im, "frequency": m.frequency,
                "damping": finite(m.damping), "time_constant": finite(m.time_constant),
                "participation": m.participation,
            })
        })
        .collect();
    let json = serde_json::json!({
        "description": "Linear model of Quadrotor.fmu about a trim: dx/dt = A dx + B du, dy = C dx + D du, deviations from the trim values (docs/ARCHITECTURE.md section 12)",
        "condition": condition,
        "rotor_model": args.rotor_model,
        "trim": t,
        "states": l.states,
        "inputs": l.inputs,
        "outputs": l.outputs,
        "A": matrix_rows(&l.a),
        "B": matrix_rows(&l.b),
        "C": matrix_rows(&l.c),
        "D": matrix_rows(&l.d),
        "step_check": l.step_check,
        "modes": modes_json,
    });
    let path = dir.join(format!("{stem}.json"));
    std::fs::write(&path, serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    for (name, mat) in [("A", &l.a), ("B", &l.b), ("C", &l.c), ("D", &l.d)] {
        let p = dir.join(format!("{stem}_{name}.csv"));
        std::fs::write(&p, csv(mat)).map_err(|e| format!("{}: {e}", p.display()))?;
    }
    eprintln!(
        "linearize: wrote {} and {stem}_A.csv … {stem}_D.csv beside it",
        path.display()
    );
    if let Some(scenario) = &args.compare {
        compare(scenario, &condition, args.rotor_model, &args.fmu_dir, &dir)?;
    }
    Ok(())
}

/// Fly `scenario` on both plants (QuadrotorLinear.fmu trimmed for
/// `condition`) and print where the flights part; both recordings go to
/// `dir` as CSV.
fn compare(
    scenario: &Path,
    condition: &FlightCondition,
    rotor_model: i32,
    fmu_dir: &Path,
    dir: &Path,
) -> Result<(), String> {
    use cosim::{parting_table, partings, FmuArchive, Simulation, FLIGHT_SIGNALS};
    let fmu_dir = crate::fmu_dir_with(fmu_dir, &["Quadrotor", "QuadrotorLinear", "Autopilot"])?;
    let mut base = crate::scenarios::load(scenario)?;
    base.set_start("plant", "rotor_model", rotor_model as i64)
        .map_err(|e| e.to_string())?;
    let linear_model = FmuArchive::open(fmu_dir.join("QuadrotorLinear.fmu"))
        .map_err(|e| e.to_string())?
        .model;
    let mut linear = base
        .with_fmu("plant", "QuadrotorLinear.fmu", &linear_model)
        .map_err(|e| e.to_string())?;
    for (name, value) in [
        ("trim_speed", condition.ground_speed),
        ("trim_climb_rate", condition.climb_rate),
        ("trim_track", condition.track),
    ] {
        linear.set_start("plant", name, value).map_err(|e| e.to_string())?;
    }
    let mut recordings = Vec::new();
    for (what, s) in [("nonlinear", &base), ("linear", &linear)] {
        let rec = Simulation::new(s, &fmu_dir)
            .and_then(|sim| sim.run(|_, _| {}))
            .map_err(|e| format!("{} on the {what} plant: {e}", base.name))?;
        let path = dir.join(format!("compare_{}_{what}.csv", base.name));
        rec.write_csv(&path, Simulation::csv_every(s))
            .map_err(|e| e.to_string())?;
        eprintln!("linearize: wrote {}", path.display());
        recordings.push(rec);
    }
    println!(
        "Where {} parts on QuadrotorLinear.fmu (trimmed for {condition}) from Quadrotor.fmu:",
        base.name
    );
    print!(
        "{}",
        parting_table(&partings(&recordings[0], &recordings[1], &FLIGHT_SIGNALS))
    );
    Ok(())
}
