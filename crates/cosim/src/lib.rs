//! A co-simulation master for FMI 2.0 Co-Simulation FMUs, driving them
//! through their C ABI exactly as any importer does: unzip the `.fmu`, read
//! `modelDescription.xml`, `dlopen` `binaries/<platform>/<id>.so`, call the
//! standard sequence (instantiate, setup, initialization mode, set/get,
//! doStep, terminate, free). The master never reaches into the Rust models; the in-process
//! [`closed_loop`] uses them only through their variable tables.
//!
//! * [`fmu_archive`] — extraction and the model description.
//! * [`library`] — the shared library, the `fmi2*` functions, the logger.
//! * [`slave`] — one instance: typed set/get by name, the life cycle, every
//!   non-OK status an [`Error`].
//! * [`system`] — instances and connections, Jacobi stepping (the call order
//!   is documented there).
//! * [`scenario`] — scenario files (TOML) and running them.
//! * [`recorder`] — recording and CSV.
//! * [`metrics`] — integral square errors and peaks.
//! * [`confined`] — the flights near the ground, a ceiling, a table edge
//!   and in turbulence (issue #12), for `cargo xtask demo --confined` and
//!   the tests.
//! * [`sweep`] — grids and seeded Monte Carlo sweeps of a scenario on many
//!   threads (`cargo xtask sweep`).
//! * [`closed_loop`] — two FMU models (plant and controller) co-simulated
//!   in-process, wired through their variable tables by name; the
//!   evaluation manoeuvre.
//!
//! ```no_run
//! use cosim::{Scenario, Simulation};
//! let scenario = Scenario::load("examples/scenarios/hover.toml")?;
//! let recording = Simulation::new(&scenario, "target/fmu".as_ref())?.run(|_, _| {})?;
//! println!("{:?}", recording.column("plant.altitude").unwrap().last());
//! # Ok::<(), cosim::Error>(())
//! ```

#![warn(missing_docs)]

pub mod closed_loop;
pub mod confined;
pub mod error;
pub mod fmu_archive;
pub mod library;
pub mod metrics;
pub mod recorder;
pub mod scenario;
pub mod slave;
pub mod sweep;
pub mod system;

pub use error::{Error, Result};
pub use fmu_archive::{Causality, FmuArchive, ModelDescription, ScalarVariable, VarType, Variability};
pub use recorder::{Recorder, Recording};
pub use scenario::{Scenario, Simulation};
pub use slave::{Fmu, InstantiateOptions, LogRecord, Slave, Value};
pub use system::{Algorithm, Connection, Endpoint, System};
