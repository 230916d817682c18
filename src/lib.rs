//! # quadrotor-fmu
//!
//! A high-fidelity quadrotor plant and its autopilot (Bibik, Narkiewicz, Zasuwa,
//! Żugaj: *Quadrotor Dynamics and Control for Precise Handling*, Warsaw University
//! of Technology, 2016), shipped as FMI 2.0 Co-Simulation units.
//!
//! The crate is laid out by architecture:
//!
//! * [`export`] — the generic FMI 2.0 Co-Simulation export layer: C types, the
//!   state machine, logging, resource URIs, the variable table, generation of
//!   `modelDescription.xml`, FMU-state serialization and the `fmi2*` entry
//!   points (instantiated for one model by each thin `cdylib` under `fmus/`).
//! * [`plant`] — the 6-DOF quadrotor (paper eqs. 1–4): parameters, per-rotor
//!   inflow, rotor models, airframe loads, rigid-body derivative, motors and the
//!   RK4 integrator, and the FMU model that binds them to the variable table.
//! * [`aero`] — the rotor aerodynamics of the paper's section 2: airfoil polars,
//!   the blade-element model with Glauert inflow, its calibration against
//!   measured propellers, and the load maps the plant interpolates.
//! * [`autopilot`] — the flight control system (paper section 3, eqs. 5–14):
//!   velocity, flight-level and attitude control, control signal formation,
//!   the two enhancements, and the FMU model with its variable table.
//! * [`cosim`] — a co-simulation master that imports FMI 2.0 Co-Simulation
//!   FMUs through their C ABI (unzip, dlopen, the standard call sequence),
//!   connects them by name and steps them at a fixed communication step;
//!   scenario files, recording, metrics (`cargo xtask demo` runs on it).
//!
//! Conventions (SPEC §1): SI units; earth frame NED, body frame FRD; Euler
//! angles ZYX (ψ, θ, φ) with body→NED rotation R = Rz(ψ)·Ry(θ)·Rx(φ).
#![warn(missing_docs)]

pub mod aero;
pub mod autopilot;
pub mod cosim;
pub mod export;
pub mod plant;
