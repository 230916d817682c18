//! `quadrotor-fmu powertrain`: the evaluation manoeuvre (docs/ARCHITECTURE.md
//! §6) on the electrical powertrain (§2.8) at several states of charge,
//! against the lag model, through the packaged FMUs and the master.
//!
//! Each flight is the built-in `evaluation` scenario (the basic autopilot,
//! load-map rotors, 45°/45° held 10 s) with `plant.powertrain = true` and
//! `plant.battery_initial_soc` = each pack's charge; the first flight keeps
//! the lag model (`powertrain = false`). Written into the output directory:
//!
//! * `powertrain.md`: per flight, max |h − h_hold| \[m\], ISE_h \[m²·s\], the
//!   lowest battery voltage \[V\] and the time it first reaches its cut-off
//!   voltage n_s·`battery_cell_cutoff` (where the speed controllers can give
//!   no more: the manoeuvre saturates there), and the energy drawn \[kJ\];
//! * `powertrain.json`: the same figures;
//! * `powertrain_altitude.png` (h − h_hold against time) and
//!   `powertrain_voltage.png` (the battery's terminal voltage) of every
//!   flight whose altitude error stays within ten times the lag model's
//!   (a pack that loses the attitude falls by hundreds of metres and would
//!   flatten the others; its figures are in the table);
//! * one CSV per flight (`powertrain_<charge>.csv`, `powertrain_lag.csv`).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use cosim::{FmuArchive, Recording, Scenario, Simulation};

use crate::figures::{column, draw};

/// The arguments of `quadrotor-fmu powertrain`.
#[derive(clap::Args)]
pub struct PowertrainArgs {
    /// Where the packaged FMUs are.
    #[arg(long, default_value = crate::DEFAULT_FMU_DIR)]
    fmu_dir: PathBuf,
    /// Output directory.
    #[arg(long, default_value = "target/powertrain")]
    out: PathBuf,
    /// The packs' states of charge at the start, each in (0, 1].
    #[arg(long, value_delimiter = ',', default_values_t = [1.0, 0.3, 0.1, 0.05])]
    charge: Vec<f64>,
    /// Fly a vehicle of `vehicle build` (its file, FMU or build directory) in place of
    /// Quadrotor.fmu and its tuned autopilot; its `[powertrain]` section gives the motors and
    /// the pack.
    #[arg(long)]
    vehicle: Option<PathBuf>,
}

/// One flight's figures.
#[derive(Debug, Clone, serde::Serialize)]
struct Flight {
    /// "lag model", or the pack's charge.
    name: String,
    /// The pack's state of charge at the start (None: the lag model).
    charge: Option<f64>,
    /// max |h − h_hold| \[m\].
    max_altitude_error: f64,
    /// ∫ (h − h_hold)² dt \[m²·s\] (trapezoid over the recorded points).
    ise_altitude: f64,
    /// The lowest terminal voltage \[V\] (None: the lag model).
    min_voltage: Option<f64>,
    /// The first time the terminal voltage is at the cut-off \[s\].
    cut_off_at: Option<f64>,
    /// Energy drawn from the pack \[kJ\].
    energy: Option<f64>,
}

/// The recorded variables the command adds to the scenario's.
const RECORDED: [&str; 3] = ["plant.battery_voltage", "plant.battery_soc", "plant.energy_used"];

/// Run the command.
pub fn powertrain(args: PowertrainArgs) -> Result<(), String> {
    if let Some(bad) = args.charge.iter().find(|c| !(**c > 0.0 && **c <= 1.0)) {
        return Err(format!("--charge: {bad} is not a state of charge in (0, 1]"));
    }
    let fmu_dir = crate::fmu_dir_with(&args.fmu_dir, &["Quadrotor", "Autopilot"])?;
    crate::create_dir(&args.out)?;
    let mut base = crate::demo::evaluation()?;
    if let Some(v) = &args.vehicle {
        crate::vehicle_use::apply(&mut base, &crate::vehicle_use::locate(v, &fmu_dir)?)?;
    }
    for r in RECORDED {
        if !base.output.variables.iter().any(|v| v == r) {
            base.output.variables.push(r.to_owned());
        }
    }
    // the pack's cut-off voltage, from the plant FMU's start values (a
    // scenario's own start value of either parameter wins)
    let plant_file = base
        .fmus
        .iter()
        .find(|f| f.instance == "plant")
        .map(|f| {
            if f.file.is_absolute() {
                f.file.clone()
            } else {
                fmu_dir.join(&f.file)
            }
        })
        .ok_or("the evaluation scenario has no instance plant")?;
    let archive = FmuArchive::open(&plant_file).map_err(|e| e.to_string())?;
    let given = |name: &str| -> Result<f64, String> {
        match base
            .fmus
            .iter()
            .find(|f| f.instance == "plant")
            .and_then(|f| f.start.get(name))
        {
            Some(toml::Value::Float(x)) => Ok(*x),
            Some(toml::Value::Integer(x)) => Ok(*x as f64),
            Some(other) => Err(format!("plant.{name}: a {}, not a number", other.type_str())),
            None => crate::start_value(&archive, name),
        }
    };
    let cutoff = given("battery_cells_series")? * given("battery_cell_cutoff")?;

    let mut flights = Vec::new();
    let mut recordings: Vec<(String, Recording)> = Vec::new();
    for charge in std::iter::once(None).chain(args.charge.iter().copied().map(Some)) {
        let mut s: Scenario = base.clone();
        let (name, stem) = match charge {
            None => ("lag model".to_owned(), "powertrain_lag".to_owned()),
            Some(c) => {
                s.set_start("plant", "powertrain", true).map_err(|e| e.to_string())?;
                s.set_start("plant", "battery_initial_soc", c)
                    .map_err(|e| e.to_string())?;
                (format!("pack at {:.0} %", 100.0 * c), format!("powertrain_{c}"))
            }
        };
        eprintln!("quadrotor-fmu powertrain: flying the evaluation, {name}");
        let rec = Simulation::new(&s, &fmu_dir)
            .map_err(|e| format!("{name}: {e}"))?
            .run(|_, _| {})
            .map_err(|e| format!("{name}: {e}"))?;
        rec.write_csv(&args.out.join(format!("{stem}.csv")), Simulation::csv_every(&s))
            .map_err(|e| e.to_string())?;
        let (h, hold) = (
            column(&rec, "plant.altitude")?,
            column(&rec, "autopilot.altitude_hold")?,
        );
        let error: Vec<f64> = h.iter().zip(&hold).map(|(a, b)| a - b).collect();
        let volts = column(&rec, "plant.battery_voltage")?;
        let energy = column(&rec, "plant.energy_used")?;
        let powered = charge.is_some();
        flights.push(Flight {
            name: name.clone(),
            charge,
            max_altitude_error: error.iter().fold(0.0, |m, e| m.max(e.abs())),
            ise_altitude: cosim::ise_trapezoid(&rec.time, &error),
            min_voltage: powered.then(|| volts.iter().copied().fold(f64::INFINITY, f64::min)),
            cut_off_at: powered
                .then(|| {
                    volts
                        .iter()
                        .position(|&v| v <= cutoff * (1.0 + 1e-9))
                        .map(|k| rec.time[k])
                })
                .flatten(),
            energy: powered.then(|| energy.last().copied().unwrap_or(0.0) / 1e3),
        });
        recordings.push((name, rec));
    }

    let table = table(&flights, cutoff);
    std::fs::write(args.out.join("powertrain.md"), &table).map_err(|e| e.to_string())?;
    let mut json = serde_json::to_string_pretty(&serde_json::json!({ "cut_off_voltage": cutoff, "flights": flights }))
        .expect("numbers and strings serialize");
    json.push('\n');
    std::fs::write(args.out.join("powertrain.json"), json).map_err(|e| e.to_string())?;
    figures(&args.out, &flights, &recordings)?;
    println!("{table}");
    println!(
        "wrote powertrain.md, powertrain.json, two figures and {} CSVs to {}",
        flights.len(),
        args.out.display()
    );
    Ok(())
}

/// The table of `flights` (Markdown).
fn table(flights: &[Flight], cutoff: f64) -> String {
    let mut s = String::from(
        "Evaluation manoeuvre (45°/45° held 10 s, basic autopilot, load-map rotors) on the powertrain\n\n",
    );
    let _ = writeln!(
        s,
        "| flight | max \\|h − h_hold\\| [m] | ISE_h [m²·s] | lowest voltage [V] | at the cut-off ({cutoff:.1} V) from [s] | energy [kJ] |"
    );
    s.push_str("|---|---:|---:|---:|---:|---:|\n");
    let opt = |x: Option<f64>, d: usize| x.map_or("–".to_owned(), |x| format!("{x:.d$}"));
    for f in flights {
        let cut = match (f.charge, f.cut_off_at) {
            (None, _) => "–".to_owned(),
            (Some(_), None) => "never".to_owned(),
            (Some(_), Some(t)) => format!("{t:.2}"),
        };
        let _ = writeln!(
            s,
            "| {} | {:.3} | {:.4e} | {} | {cut} | {} |",
            f.name,
            f.max_altitude_error,
            f.ise_altitude,
            opt(f.min_voltage, 2),
            opt(f.energy, 1)
        );
    }
    s
}

/// The two figures, of the flights whose altitude error stays within ten
/// times the lag model's.
fn figures(dir: &Path, flights: &[Flight], recordings: &[(String, Recording)]) -> Result<(), String> {
    let limit = 10.0 * flights[0].max_altitude_error.max(0.1);
    let shown: Vec<(&Flight, &(String, Recording))> = flights
        .iter()
        .zip(recordings)
        .filter(|(f, _)| f.max_altitude_error <= limit)
        .collect();
    let mut altitude = Vec::new();
    let mut voltage = Vec::new();
    for (f, (label, r)) in &shown {
        let (h, hold) = (column(r, "plant.altitude")?, column(r, "autopilot.altitude_hold")?);
        altitude.push((
            label.as_str(),
            r.time.as_slice(),
            h.iter().zip(&hold).map(|(a, b)| a - b).collect(),
        ));
        if f.charge.is_some() {
            voltage.push((label.as_str(), r.time.as_slice(), column(r, "plant.battery_voltage")?));
        }
    }
    let path = dir.join("powertrain_altitude.png");
    draw(
        &path,
        "Altitude error in the evaluation manoeuvre, lag model and powertrain",
        "h − h_hold [m]",
        &altitude,
    )
    .map_err(|e| format!("{}: {e}", path.display()))?;
    if !voltage.is_empty() {
        let path = dir.join("powertrain_voltage.png");
        draw(
            &path,
            "Battery terminal voltage in the evaluation manoeuvre",
            "battery voltage [V]",
            &voltage,
        )
        .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(())
}
