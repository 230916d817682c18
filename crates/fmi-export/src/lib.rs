//! # fmi-export
//!
//! A generic FMI export layer, written once and shared by every FMU of the
//! workspace. It knows no quadrotor: a model implements [`FmuModel`] and
//! declares its variables once in a [`variables::VariableTable`]; this crate
//! serves that model as an FMI 2.0 Co-Simulation slave.
//!
//! What any interface type (FMI 2.0 Co-Simulation today, Model Exchange or
//! FMI 3.0 later) shares lives at the top:
//!
//! * [`variables`] — the variable table: one declaration per variable (name,
//!   value reference, causality, variability, unit, range, start, initial
//!   dependencies, getter and setter).
//! * [`model`] — the trait a model implements, and its static [`Interface`].
//! * [`logging`] — log categories, the `"%s"` discipline, the model's log.
//! * [`resource_uri`] — `fmuResourceLocation` → path.
//! * [`parameter_file`] — the one policy for files that parameters name.
//! * [`variant`] — one binary serving another model identifier with other
//!   start values (a vehicle built from a vehicle file).
//! * [`fmu_state`] — versioned, pointer-free serialized FMU states.
//! * [`documentation`] — `documentation/index.html` from the table.
//! * [`units`] — the units of every model, each defined once.
//!
//! What is specific to FMI 2.0 lives in [`fmi2`]: the C types, the state
//! machine, one instance, the C-side functions (panic boundary, NULL checks),
//! `modelDescription.xml`, and the [`export_fmi2_cosimulation!`] macro that
//! produces the exported `fmi2*` symbols for one model.
//!
//! The crate map and its rules: `docs/ARCHITECTURE.md` §7.
#![warn(missing_docs)]

pub mod documentation;
pub mod fmi2;
pub mod fmu_state;
pub mod logging;
pub mod model;
pub mod parameter_file;
pub mod resource_uri;
pub mod units;
pub mod variables;
pub mod variant;

pub use model::{FmuModel, Interface};
