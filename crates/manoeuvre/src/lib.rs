//! # quadrotor-manoeuvre
//!
//! Manoeuvre.fmu's model (docs/ARCHITECTURE.md §13): a signal source that
//! plays a schedule of piecewise-linear segments — the operator's side of a
//! flight. Its outputs are named after the inputs they drive (Autopilot.fmu's
//! references and mode, Quadrotor.fmu's rotor commands and wind), so a
//! connection by name wires it, and a system of plant, autopilot and
//! manoeuvre is complete in one SSP file: SSP 1.0 has no time series.
//!
//! | module | holds |
//! |---|---|
//! | [`signals`] | the outputs: names, units, ranges, unscheduled values (a namespace: [`signals::SIGNALS`], [`signals::index`]) |
//! | `schedule` | the schedule file (CSV, one point per line) and its evaluation, the master's own (`conventions::series`): [`Schedule`] |
//! | `model` | the FMU model [`Manoeuvre`]: read the schedule ([`DEFAULT_SCHEDULE_FILE`] by default) at initialization, the outputs at each communication point |
//! | `interface` | its FMI variable table and the model's part of the documentation ([`DOCUMENTATION_HTML`]) |
#![warn(missing_docs)]
#![warn(unreachable_pub)]

mod interface;
mod model;
mod schedule;
pub mod signals;

pub use interface::DOCUMENTATION_HTML;
pub use model::{Manoeuvre, DEFAULT_SCHEDULE_FILE};
pub use schedule::Schedule;
