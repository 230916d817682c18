//! QuadrotorLinear.fmu's model (docs/ARCHITECTURE.md §12.8): the plant
//! trimmed and linearized at fmi2ExitInitializationMode for the flight
//! condition its parameters give, stepped exactly with the inputs held,
//! under Quadrotor.fmu's variable names and units, with absolute outputs.
//!
//! * `model` — the model: parameters, the trim and the matrices, the
//!   deviation state, the FMI calls.
//! * `interface` — its variable table: the plant's, less what the plant's
//!   rows do not give the linear model, plus the flight condition.
//! * `discrete` — Φ and Γ of one step, from one matrix exponential.
//! * `outputs` — where each output is stored for the plant's getters.

mod discrete;
mod interface;
mod model;
mod outputs;

pub use interface::{DOCUMENTATION_HTML, MAX_TRIM_SPEED};
pub use model::{table_outputs, Linearization, QuadrotorLinear, FAR_ANGLE, FAR_ROTOR, IDENTITY_ROW};
