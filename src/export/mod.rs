//! The generic FMI 2.0 Co-Simulation export layer, shared by every FMU of the
//! project and written once.
//!
//! * [`types`] — the C types of the standard.
//! * [`state_machine`] — which call is legal in which state, as a table.
//! * [`logging`] — the importer's logger, categories, `"%s"` discipline.
//! * [`resource_uri`] — `fmuResourceLocation` → path.
//! * [`variables`] — the variable table (one per model).
//! * [`model_description`] — `modelDescription.xml` and the GUID from the table.
//! * [`documentation`] — `documentation/index.html` from the table.
//! * [`fmu_state`] — versioned, pointer-free serialized FMU states.
//! * [`model`] — the trait a model implements.
//! * [`instance`] — one instance: model + state machine + time.
//! * [`ffi`] — the C-side functions (panic boundary, NULL checks).
//!
//! The exported symbols themselves live in `entry_points.rs`, which each FMU
//! crate includes for its model, e.g. `fmus/quadrotor/src/lib.rs`.

pub mod documentation;
pub mod ffi;
pub mod fmu_state;
pub mod instance;
pub mod logging;
pub mod model;
pub mod model_description;
pub mod resource_uri;
pub mod state_machine;
pub mod types;
pub mod variables;

pub use model::{FmuModel, Interface};
