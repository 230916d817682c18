//! The paper's "simplified linear" quadrotor model, derived from the
//! nonlinear plant (docs/ARCHITECTURE.md §12): a trim of the plant for a
//! steady flight condition, the state-space matrices A, B, C, D of its
//! linearization there, and the modes of A named in words.
//!
//! * `condition` — a steady flight condition ([`FlightCondition`]: hover,
//!   level flight, climb, steady wind) and its text form (`hover`,
//!   `level:15`, `climb:2`).
//! * `state` — the linear model's state (position, body velocity, Euler
//!   angles, body rates, rotor speeds; with the powertrain the speed
//!   controllers' integrals, the battery's RC voltage and state of charge),
//!   inputs and outputs, and the nonlinear derivative written in those
//!   coordinates ([`Coordinates`]).
//! * `trim` — attitude and rotor speeds that balance forces and moments
//!   ([`trim()`]: Newton's method on the plant's own derivative).
//! * `linearize` — A, B, C, D by central differences ([`linearize()`]), with
//!   a check that halving every step changes nothing beyond a stated
//!   tolerance.
//! * `modes` — eigenvalues and eigenvectors of A, frequency, damping and a
//!   name in words for each mode ([`modes()`], [`LinearModel::modes`]).
//! * `fmu` — QuadrotorLinear.fmu's model ([`QuadrotorLinear`]): the trim and
//!   linearization computed at initialization, exact steps, Quadrotor.fmu's
//!   variables.
//!
//! Everything here calls the plant's pure derivative and its FMU output
//! table (`quadrotor_plant::interface`): the linear model cannot drift from
//! the nonlinear one, and its outputs carry the names and units of
//! Quadrotor.fmu's.

mod condition;
mod fmu;
mod linearize;
mod modes;
mod state;
mod trim;

pub use condition::FlightCondition;
pub use fmu::{
    table_outputs, Linearization, QuadrotorLinear, DOCUMENTATION_HTML, FAR_ANGLE, FAR_ROTOR, IDENTITY_ROW,
    MAX_TRIM_SPEED,
};
pub use linearize::{linearize, LinearModel, Signal, StepCheck, STEP_TOLERANCE};
pub use modes::{modes, table as mode_table, Mode};
pub use state::{inputs, typical_size, Coordinates, INPUTS, STATES};
pub use trim::{trim, Trim};

/// The matrix type of A, B, C, D.
pub use nalgebra::DMatrix;
