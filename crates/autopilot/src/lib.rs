//! The flight control system of docs/ARCHITECTURE.md §4 (paper section 3, eqs. 5–14) as an
//! FMU model, one small module per block; the crate shows what other crates
//! use, re-exported here:
//!
//! | module | holds |
//! |---|---|
//! | `pid` | the PID law and conditional-integration anti-windup; its gains [`PidGains`] |
//! | `washout` | WoF(s) = τs/(τs + 1), exactly discretised, and the filtered derivative built on it |
//! | `velocity_control` | longitudinal and lateral velocity PID with the adaptive integral coefficient → Γ_D |
//! | `flight_level` | altitude hold (P) → climb rate (PID) → u_W (eq. 8) |
//! | `attitude_control` | roll/pitch PD, yaw PID (wrapped error) |
//! | `mixer` | eq. 7, eqs. 5–6 and the saturation of the rotor commands |
//! | `enhancements` | inclination compensation (eqs. 10, 14) and the washout-filtered azimuth coupling |
//! | `rotor_inflow` | the autopilot's thrust model against axial and in-plane inflow ([`ThrustModel`]) and the flight-velocity coupling |
//! | `params` | every parameter with its default and the tuning reasoning ([`AutopilotParams`]) |
//! | `autopilot` | the FMU model [`Autopilot`] (sampling, [`Mode`]s, initialization, state): its inputs [`Measurements`] and [`OperatorInputs`], its [`Outputs`] |
//! | `interface` | its FMI variable table and the model's part of the documentation ([`DOCUMENTATION_HTML`]) |
//!
//! Frames and units as in docs/ARCHITECTURE.md §1: NED earth frame, FRD body frame, ZYX
//! Euler angles, SI units (rotor-speed signals in rad/s).
#![warn(missing_docs)]
#![warn(unreachable_pub)]

mod attitude_control;
// the FMU model of the module, named as the team's layout asks (cf. plant::quadrotor)
#[allow(clippy::module_inception)]
mod autopilot;
mod enhancements;
mod flight_level;
mod interface;
mod mixer;
mod params;
mod pid;
mod rotor_inflow;
mod trig;
mod velocity_control;
mod washout;

pub use autopilot::{Autopilot, Measurements, Mode, OperatorInputs, Outputs};
pub use interface::DOCUMENTATION_HTML;
pub use mixer::Layout;
pub use params::{AutopilotParams, PLUS_ERROR_SCALE};
pub use pid::PidGains;
pub use rotor_inflow::ThrustModel;
