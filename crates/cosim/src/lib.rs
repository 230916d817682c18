//! A co-simulation master for FMI 2.0 Co-Simulation FMUs, driving them
//! through their C ABI exactly as any importer does: unzip the `.fmu`, read
//! `modelDescription.xml`, `dlopen` `binaries/<platform>/<id>.so`, call the
//! standard sequence (instantiate, setup, initialization mode, set/get,
//! doStep, terminate, free). It knows no model: any FMI 2.0 Co-Simulation
//! FMU, any scenario (`cargo xtask check` forbids an edge from this crate
//! to a model crate).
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
//! * [`sweep`] — grids and seeded Monte Carlo sweeps of a scenario on many
//!   threads (`quadrotor-fmu sweep`).
//!
//! ```no_run
//! use cosim::{Scenario, Simulation};
//! let scenario = Scenario::load("examples/scenarios/hover.toml")?;
//! let recording = Simulation::new(&scenario, "target/fmu".as_ref())?.run(|_, _| {})?;
//! println!("{:?}", recording.column("plant.altitude").unwrap().last());
//! # Ok::<(), cosim::Error>(())
//! ```

#![warn(missing_docs)]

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
