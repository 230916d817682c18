//! QuadrotorLinear.fmu's model (docs/ARCHITECTURE.md §12.8): the plant
//! trimmed and linearized at fmi2ExitInitializationMode for the flight
//! condition its parameters give, stepped exactly with the inputs held,
//! under Quadrotor.fmu's variable names and units, with absolute outputs.
//!
//! * [`model`] — the model: parameters, the trim and the matrices, the
//!   deviation state, the FMI calls.
//! * [`mod@interface`] — its variable table: the plant's, less the initial
//!   conditions a trim replaces, plus the flight condition.
//! * [`discrete`] — Φ and Γ of one step, from one matrix exponential.
//! * [`outputs`] — where each output is stored for the plant's getters.

pub mod discrete;
pub mod interface;
pub mod model;
pub mod outputs;

pub use model::QuadrotorLinear;
