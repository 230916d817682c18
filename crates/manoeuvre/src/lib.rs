//! # quadrotor-manoeuvre
//!
//! Manoeuvre.fmu's model (docs/ARCHITECTURE.md §13): a signal source that
//! plays a schedule of piecewise-linear segments — the operator's side of a
//! flight. Its outputs are named after the inputs they drive (Autopilot.fmu's
//! references and mode, Quadrotor.fmu's rotor commands and wind), so a
//! connection by name wires it, and a system of plant, autopilot and
//! manoeuvre is complete in one SSP file: SSP 1.0 has no time series.
//!
//! * [`signals`] — the outputs: names, units, ranges, unscheduled values.
//! * [`schedule`] — the schedule file (CSV, one point per line) and its
//!   evaluation, the master's own (`conventions::series`).
//! * [`model`] — the FMU model: read the schedule at initialization, the
//!   outputs at each communication point.
//! * [`mod@interface`] — the variable table.
#![warn(missing_docs)]

pub mod interface;
pub mod model;
pub mod schedule;
pub mod signals;

pub use model::Manoeuvre;
pub use schedule::Schedule;
