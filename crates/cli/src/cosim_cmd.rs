//! `quadrotor-fmu cosim`: any scenario through the co-simulation master.

use std::path::PathBuf;
use std::time::Instant;

use cosim::{Scenario, Simulation};

/// A `--set TARGET=VALUE` argument split into its target and its value
/// (TOML syntax); `usage` is the message for an argument without `=`.
pub(crate) fn parse_set(s: &str, usage: &str) -> Result<(String, toml::Value), String> {
    let (target, value) = s.split_once('=').ok_or(usage)?;
    let value = toml::from_str::<toml::Table>(&format!("v = {value}"))
        .map_err(|e| format!("--set {s}: {e}"))?
        .remove("v")
        .ok_or(usage)?;
    Ok((target.to_owned(), value))
}

/// Apply `--set instance.variable=VALUE` overrides (the value in TOML
/// syntax) to the scenario's start values.
pub(crate) fn apply_sets(scenario: &mut Scenario, sets: &[String]) -> Result<(), String> {
    let usage = "--set takes instance.variable=VALUE";
    for s in sets {
        let (target, value) = parse_set(s, usage)?;
        let (instance, variable) = target.split_once('.').ok_or(usage)?;
        scenario
            .set_start(instance, variable, value)
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// The arguments of `quadrotor-fmu cosim`.
#[derive(clap::Args)]
pub struct CosimArgs {
    /// The scenario: a TOML file, or the name of a built-in one (evaluation, hover, climb_and_hold,
    /// velocity_flight, plant_rotor_step, hover_near_ground, takeoff_from_ground, table_edge_pass,
    /// hover_turbulence: the files of examples/scenarios/).
    scenario: PathBuf,
    /// Where the scenario's FMUs are.
    #[arg(long, default_value = crate::DEFAULT_FMU_DIR)]
    fmu_dir: PathBuf,
    /// The recording's CSV [default: target/cosim/NAME.csv, NAME the scenario's].
    #[arg(long)]
    csv: Option<PathBuf>,
    /// A start value, instance.variable=VALUE (TOML syntax for the value); repeatable.
    #[arg(long)]
    set: Vec<String>,
    /// Time between CSV rows [s] (a multiple of the communication step).
    #[arg(long)]
    csv_interval: Option<f64>,
    /// Also step the same FMUs bare and print the master's cost per step.
    #[arg(long)]
    overhead: bool,
    /// Fly a vehicle of `vehicle build` in place of Quadrotor.fmu (and its tuned autopilot in
    /// place of Autopilot.fmu): its vehicle file, its FMU or the directory the build wrote.
    #[arg(long)]
    vehicle: Option<PathBuf>,
}

/// `quadrotor-fmu cosim SCENARIO [--fmu-dir DIR] [--vehicle V] [--csv FILE] [--set instance.var=value]… [--csv-interval S] [--overhead]`:
/// run one scenario through the master and write its recording. With
/// `--overhead`, the same FMUs are then stepped bare (doStep only: no
/// transfer, no inputs, no recording) for as many steps, and the master's
/// cost per communication step is printed (this binary's build profile
/// applies to the master; the FMUs are release builds).
pub fn cosim(args: CosimArgs) -> Result<(), String> {
    let CosimArgs {
        scenario: scenario_path,
        fmu_dir,
        csv,
        set: sets,
        csv_interval,
        overhead,
        vehicle,
    } = args;
    let mut scenario = crate::scenarios::load(&scenario_path)?;
    if let Some(v) = vehicle {
        crate::vehicle_use::apply(&mut scenario, &crate::vehicle_use::locate(&v, &fmu_dir)?)?;
    }
    apply_sets(&mut scenario, &sets)?;
    if csv_interval.is_some() {
        scenario.output.csv_interval = csv_interval;
    }
    let t = Instant::now();
    let sim = Simulation::new(&scenario, &fmu_dir).map_err(|e| e.to_string())?;
    let load = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let rec = sim.run(|_, _| {}).map_err(|e| e.to_string())?;
    let wall = t.elapsed().as_secs_f64();
    let csv = csv.unwrap_or_else(|| PathBuf::from("target/cosim").join(format!("{}.csv", scenario.name)));
    rec.write_csv(&csv, Simulation::csv_every(&scenario))
        .map_err(|e| e.to_string())?;
    let steps = rec.time.len().saturating_sub(1);
    println!(
        "{}: loaded in {load:.3} s; {steps} steps of {} s in {wall:.3} s ({:.2} µs per step); wrote {}",
        scenario.name,
        scenario.step,
        wall / steps.max(1) as f64 * 1e6,
        csv.display()
    );
    if overhead {
        let mut system = Simulation::new(&scenario, &fmu_dir)
            .and_then(Simulation::into_initialized_system)
            .map_err(|e| e.to_string())?;
        let h = system.step_size();
        let n = system.slaves().len();
        let t = Instant::now();
        for k in 0..steps as u64 {
            let tk = system.time_at(k);
            for i in 0..n {
                system.slave_at_mut(i).do_step(tk, h).map_err(|e| e.to_string())?;
            }
        }
        let bare = t.elapsed().as_secs_f64();
        let per = |x: f64| x / steps.max(1) as f64 * 1e6;
        println!(
            "bare doStep of the {n} slave(s): {:.2} µs per step; the master ({} build: transfer of {} connection(s), \
             {} input series, {} recorded values) adds {:.2} µs per step",
            per(bare),
            if cfg!(debug_assertions) { "debug" } else { "release" },
            scenario.connections.explicit.len() + scenario.connections.by_name.len(),
            scenario.inputs.len(),
            scenario.output.variables.len(),
            per(wall - bare)
        );
    }
    Ok(())
}
