//! # quadrotor-fmu, the command line
//!
//! The user's commands over the packaged FMUs and the models: the library
//! behind the `quadrotor-fmu` binary (`cargo install --path crates/cli`),
//! which `cargo xtask demo` calls too. Every command reads the FMUs from a
//! directory (`--fmu-dir`, by default `target/fmu` as `cargo xtask package`
//! writes it) and writes into a directory of the user's (`--out`).
//!
//! The command modules are namespaces (the binary, `cargo xtask` and the
//! tests call them), each showing its command and its arguments and
//! keeping its helpers to the crate; the rest is the crate's own:
//!
//! | module | holds |
//! |---|---|
//! | [`demo`] | the paper's evaluation through Quadrotor.fmu and Autopilot.fmu: CSVs, the Figs. 15–20, the ISE table, the replay page |
//! | [`demo_confined`] | the flights near surfaces and in turbulence |
//! | [`replay`] | one self-contained HTML page of a flight: 3-D replay, interactive plots, the table |
//! | [`cosim_cmd`] | any scenario through the co-simulation master |
//! | [`sweep`] | grids and Monte Carlo sweeps of a scenario on all cores |
//! | [`ssp`] | an SSP 1.0 archive of a scenario, its inputs played by Manoeuvre.fmu |
//! | [`linearize`] | trim, linearization and modes of the plant |
//! | [`powertrain_cmd`] | the evaluation manoeuvre on the electrical powertrain at several states of charge |
//! | [`loadmap`] | the default load map and the rotor model's report against the measurements |
//! | [`fit_rotor`] | the autopilot's thrust model fitted to a map |
//! | [`vehicle_build`] | a vehicle file made into its own FMU, an autopilot tuned for it ([`autopilot_tuning`]) and a report ([`vehicle_report`]) |
//! | [`specifications`] | the autopilot's step specifications, flown in-process |
//! | `vehicle_use` | `--vehicle`: a built vehicle in place of Quadrotor.fmu in `cosim`, `sweep`, `demo`, `linearize` |
//! | [`fmu_package`] | writing an `.fmu` archive (model description, binary, resources, documentation) |
//! | [`closed_loop`] | the plant and its autopilot flown in-process (the models through their variable tables, no C ABI) |
//! | [`confined`] | the list of confined flights and their altitude error |
//! | `manoeuvre` | a scenario's input series as Manoeuvre.fmu instances (for `ssp`) |
//! | `scenarios` | the example scenarios, built into the binary |
//! | `figures` | PNG figures of recorded flights |
//! | `svg_plot` | inline SVG figures for self-contained pages (the vehicle report's) |
#![warn(missing_docs)]
#![warn(unreachable_pub)]

pub mod autopilot_tuning;
pub mod closed_loop;
pub mod confined;
pub mod cosim_cmd;
pub mod demo;
pub mod demo_confined;
mod figures;
pub mod fit_rotor;
pub mod fmu_package;
pub mod linearize;
pub mod loadmap;
mod manoeuvre;
pub mod powertrain_cmd;
pub mod replay;
pub mod scenarios;
pub mod specifications;
pub mod ssp;
mod svg_plot;
pub mod sweep;
pub mod vehicle_build;
pub mod vehicle_report;
mod vehicle_use;

use std::path::{Path, PathBuf};

/// `p` made absolute against the current directory (as given when it is
/// absolute already, or when there is no current directory).
pub(crate) fn absolute(p: &Path) -> PathBuf {
    std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf())
}

/// The default directory of the packaged FMUs, relative to the working
/// directory: where `cargo xtask package` writes them in a clone.
pub const DEFAULT_FMU_DIR: &str = "target/fmu";

/// `dir`, checked to hold `<model>.fmu` for each of `models`: the message
/// says where the FMUs come from when one is missing.
pub(crate) fn fmu_dir_with(dir: &Path, models: &[&str]) -> Result<PathBuf, String> {
    for m in models {
        let f = dir.join(format!("{m}.fmu"));
        if !f.is_file() {
            return Err(format!(
                "{} not found: give the directory of the packaged FMUs with --fmu-dir (in a clone of the repository, `cargo xtask package` writes them to target/fmu)",
                f.display()
            ));
        }
    }
    Ok(dir.to_path_buf())
}

/// The start value of `name` in the modelDescription of the extracted FMU
/// `archive`, parsed as a `T` (an f64 for a Real or Integer, an i32 for an
/// Integer); the message names the FMU and the variable.
pub(crate) fn start_value<T: std::str::FromStr>(archive: &cosim::FmuArchive, name: &str) -> Result<T, String>
where
    T::Err: std::fmt::Display,
{
    let fmu = archive.path().display();
    archive
        .model
        .variable(name)
        .and_then(|v| v.start.as_deref())
        .ok_or_else(|| format!("{fmu}: no start value of {name}"))?
        .parse::<T>()
        .map_err(|e| format!("{fmu}: {name}: {e}"))
}

/// Create `dir` (and its parents), naming it on failure.
pub(crate) fn create_dir(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))
}
