//! The flight control system of docs/ARCHITECTURE.md §4 (paper section 3, eqs. 5–14) as an
//! FMU model, one small module per block:
//!
//! * [`pid`] — the PID law and conditional-integration anti-windup.
//! * [`washout`] — WoF(s) = τs/(τs + 1), exactly discretised, and the
//!   filtered derivative built on it.
//! * [`velocity_control`] — longitudinal and lateral velocity PID with the
//!   adaptive integral coefficient → Γ_D.
//! * [`flight_level`] — altitude hold (P) → climb rate (PID) → u_W (eq. 8).
//! * [`attitude_control`] — roll/pitch PD, yaw PID (wrapped error).
//! * [`mixer`] — eq. 7, eqs. 5–6 and the saturation of the rotor commands.
//! * [`enhancements`] — inclination compensation (eqs. 10, 14) and the
//!   washout-filtered azimuth coupling.
//! * [`rotor_inflow`] — the autopilot's thrust model against axial and
//!   in-plane inflow and the flight-velocity coupling (issue #10).
//! * [`params`] — every parameter with its default and the tuning reasoning.
//! * [`autopilot`] — the FMU model (sampling, modes, initialization, state).
//! * [`interface`] — its FMI variable table.
//!
//! Frames and units as in docs/ARCHITECTURE.md §1: NED earth frame, FRD body frame, ZYX
//! Euler angles, SI units (rotor-speed signals in rad/s).
#![warn(missing_docs)]

pub mod attitude_control;
// the FMU model of the module, named as the team's layout asks (cf. plant::quadrotor)
#[allow(clippy::module_inception)]
pub mod autopilot;
pub mod enhancements;
pub mod flight_level;
pub mod interface;
pub mod mixer;
pub mod params;
pub mod pid;
pub mod rotor_inflow;
pub mod velocity_control;
pub mod washout;

pub use autopilot::Autopilot;
