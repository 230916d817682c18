//! A co-simulation master for FMI 2.0 Co-Simulation FMUs, driving them
//! through their C ABI exactly as any importer does: unzip the `.fmu`, read
//! `modelDescription.xml`, `dlopen` `binaries/<platform>/<id>.so`, call the
//! standard sequence (instantiate, setup, initialization mode, set/get,
//! doStep, terminate, free). It knows no model: any FMI 2.0 Co-Simulation
//! FMU, any scenario (`cargo xtask check` forbids an edge from this crate
//! to a model crate).
//!
//! The crate shows its API, re-exported here; the C API and the sweeps
//! are namespaces of their own:
//!
//! | module | holds |
//! |---|---|
//! | `fmu_archive` | extraction and the model description ([`FmuArchive`], [`ModelDescription`], [`ScalarVariable`]) |
//! | [`library`] | the shared library, the `fmi2*` function types, the logger |
//! | `slave` | one instance ([`Slave`] of an [`Fmu`]): typed set/get by name, the life cycle ([`Phase`]), every non-OK status an [`Error`] |
//! | `system` | instances and connections, Jacobi or Gauss–Seidel stepping ([`System`]; the call order is documented there) |
//! | `scenario` | scenario files (TOML, [`Scenario`]) and running them ([`Simulation`]) |
//! | `recorder` | recording and CSV ([`Recorder`], [`Recording`]) |
//! | `metrics` | integral square errors, peaks and partings ([`ise_trapezoid`], [`FlightMetrics`], [`partings`]) |
//! | [`sweep`] | grids and seeded Monte Carlo sweeps of a scenario on many threads (`quadrotor-fmu sweep`) |
//! | `error` | [`Error`], [`Result`] |
//!
//! ```no_run
//! use cosim::{Scenario, Simulation};
//! let scenario = Scenario::load("examples/scenarios/hover.toml")?;
//! let recording = Simulation::new(&scenario, "target/fmu".as_ref())?.run(|_, _| {})?;
//! println!("{:?}", recording.column("plant.altitude").unwrap().last());
//! # Ok::<(), cosim::Error>(())
//! ```

#![warn(missing_docs)]
#![warn(unreachable_pub)]

mod error;
mod fmu_archive;
pub mod library;
mod metrics;
mod recorder;
mod scenario;
mod slave;
pub mod sweep;
mod system;

pub use error::{Error, Result};
pub use fmu_archive::{
    Causality, DefaultExperiment, FmuArchive, ModelDescription, ScalarVariable, VarType, Variability,
};
pub use metrics::{
    ise_trapezoid, parting, parting_table, partings, peak_abs, peak_norm, FlightMetrics, Parting, FLIGHT_SIGNALS,
};
pub use recorder::{Recorder, Recording};
pub use scenario::{
    fmu_file, load_fmus, ConnectionEntry, Connections, FmuEntry, InputSeries, LoadedFmus, OutputEntry, Scenario,
    Simulation,
};
pub use slave::{Fmu, InstantiateOptions, LogRecord, Phase, Slave, Value};
pub use system::{Algorithm, Connection, Endpoint, System};
