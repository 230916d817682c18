//! Sweeps: N variants of a scenario — a grid or a seeded Monte Carlo over
//! start values of any of its FMU instances — flown in parallel through one
//! loaded copy of each FMU, one row of metrics per run (`cargo xtask
//! sweep`, docs/ARCHITECTURE.md §6.5).
//!
//! | module | holds |
//! |---|---|
//! | `plan` | sweep files ([`SweepFile`]) and the values of each run ([`Sweep`], [`Design`], [`Parameter`], [`Law`]) |
//! | `rng` | the generator of each run, from (seed, run index) ([`RunRng`]) |
//! | `runner` | the runs on many threads, a failed run an error row ([`RunRow`]) |
//! | `table` | the rows as CSV ([`csv`]) and their summary statistics ([`summarize`], [`Summary`], [`Stats`]) |
//!
//! ```no_run
//! use cosim::sweep::{Sweep, SweepFile, csv};
//! use cosim::{load_fmus, Scenario};
//! let file = SweepFile::load("examples/sweeps/monte_carlo_mass_gains.toml")?;
//! let base = Scenario::load(file.scenario_path())?;
//! let fmu_dir = std::path::Path::new("target/fmu");
//! let fmus = load_fmus(&base, fmu_dir)?;
//! let sweep = Sweep::plan(&file, &base, &fmus, fmu_dir, Some(2.0))?;
//! let rows = sweep.fly_all(0..10, 2, &fmus, fmu_dir, &|| {});
//! print!("{}", csv(&sweep, &rows));
//! # Ok::<(), cosim::Error>(())
//! ```

mod plan;
mod rng;
mod runner;
mod table;

pub use plan::{Design, Law, Parameter, ParameterEntry, Sweep, SweepFile};
pub use rng::RunRng;
pub use runner::RunRow;
pub use table::{csv, summarize, Stats, Summary, METRICS};
