//! `quadrotor-fmu`: the command line of the quadrotor FMUs (the library
//! `quadrotor_fmu` does the work; this file only parses and dispatches).

use std::path::PathBuf;
use std::process::ExitCode;

use quadrotor_fmu::{
    cosim_cmd, demo, demo_confined, fit_rotor, linearize, loadmap, powertrain_cmd, replay, ssp, sweep, vehicle_build,
};

/// Fly the quadrotor FMUs: the paper's evaluation, any scenario or sweep through the
/// co-simulation master, SSP archives, trim and linearization, the load map.
///
/// Every command that flies reads the packaged FMUs from --fmu-dir (default target/fmu, where
/// `cargo xtask package` writes them in a clone of the repository). A SCENARIO is a TOML file or
/// the name of a built-in one (evaluation, hover, climb_and_hold, velocity_flight,
/// plant_rotor_step, hover_near_ground, takeoff_from_ground, table_edge_pass, hover_turbulence).
#[derive(clap::Parser)]
#[command(name = "quadrotor-fmu", version, about, long_about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Subcommand)]
enum Command {
    /// The paper's evaluation manoeuvre through Quadrotor.fmu and Autopilot.fmu: the basic, the
    /// enhanced and the enhanced autopilot with the flight-velocity coupling, with the load-map
    /// and the quadratic rotors; CSVs, Figs. 15-20, the ISE table and a 3-D replay page.
    Demo {
        /// Instead, the flights near the ground, under a ceiling, over a table edge and in
        /// turbulence: CSVs, figures and the altitude-error table.
        #[arg(long)]
        confined: bool,
        /// Where the packaged FMUs are.
        #[arg(long, default_value = quadrotor_fmu::DEFAULT_FMU_DIR)]
        fmu_dir: PathBuf,
        /// Output directory [default: target/demo, or target/demo/confined with --confined].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Fly a vehicle of `vehicle build` in place of Quadrotor.fmu (and its tuned autopilot):
        /// its vehicle file, its FMU or the directory the build wrote.
        #[arg(long, conflicts_with = "confined")]
        vehicle: Option<PathBuf>,
    },
    /// Your vehicle from one file (docs/VEHICLE.md): `vehicle build FILE.toml` writes its FMU, an
    /// autopilot parameter set tuned for it and a report.
    #[command(subcommand)]
    Vehicle(vehicle_build::VehicleCommand),
    /// The evaluation flight as one self-contained HTML page (3-D replay, plots, table) from the
    /// demo's CSVs.
    Replay(replay::ReplayArgs),
    /// One scenario through the co-simulation master: its recording as CSV.
    Cosim(cosim_cmd::CosimArgs),
    /// A grid or seeded Monte Carlo sweep of a scenario on all cores: one CSV row of metrics per
    /// run, a summary and a histogram.
    Sweep(sweep::SweepArgs),
    /// An SSP 1.0 archive of a scenario, its input series played by Manoeuvre.fmu.
    Ssp(ssp::SspArgs),
    /// Trim the plant for a flight condition and linearize it there: the trim, the mode table and
    /// the matrices A, B, C, D (JSON and CSV).
    Linearize(linearize::LinearizeArgs),
    /// The evaluation manoeuvre on the electrical powertrain at several states of charge against
    /// the lag model, through the packaged FMUs: where it saturates and the altitude lost (a
    /// table, two figures, CSVs).
    Powertrain(powertrain_cmd::PowertrainArgs),
    /// Generate the default load map (the 15x4 rotor's blade-element model over its envelope).
    Loadmap {
        /// The directory of the map and its fingerprint (it is regenerated only when the
        /// model's inputs changed).
        #[arg(long, default_value = loadmap::DEFAULT_CACHE_DIR)]
        out: PathBuf,
    },
    /// The rotor model against measurements: the UIUC propellers' thrust and power
    /// coefficients, static and in advance-ratio sweeps, and its loads in oblique flow against
    /// Gill & D'Andrea's wind-tunnel fits.
    RotorReport,
    /// Fit the autopilot's thrust model (flight-velocity coupling) to a load map: the
    /// thrust_model_* parameters to set on Autopilot.fmu, and the fit's error.
    FitAutopilotRotor(fit_rotor::FitArgs),
}

fn main() -> ExitCode {
    let cli = <Cli as clap::Parser>::parse();
    let result = match cli.command {
        Command::Demo {
            confined: false,
            fmu_dir,
            out,
            vehicle,
        } => demo::run_vehicle(
            &fmu_dir,
            &out.unwrap_or_else(|| "target/demo".into()),
            vehicle.as_deref(),
        ),
        Command::Demo {
            confined: true,
            fmu_dir,
            out,
            ..
        } => demo_confined::run(&fmu_dir, &out.unwrap_or_else(|| "target/demo/confined".into())),
        Command::Vehicle(c) => vehicle_build::run(c),
        Command::Replay(args) => replay::replay(args),
        Command::Cosim(args) => cosim_cmd::cosim(args),
        Command::Sweep(args) => sweep::sweep(args),
        Command::Ssp(args) => ssp::ssp(args),
        Command::Linearize(args) => linearize::linearize_command(args),
        Command::Powertrain(args) => powertrain_cmd::powertrain(args),
        Command::Loadmap { out } => loadmap::loadmap_cached(&out).map(|p| println!("{}", p.display())),
        Command::RotorReport => loadmap::rotor_report(),
        Command::FitAutopilotRotor(args) => fit_rotor::fit_autopilot_rotor(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("quadrotor-fmu: error: {e}");
            ExitCode::FAILURE
        }
    }
}
