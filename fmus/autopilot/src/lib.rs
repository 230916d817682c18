//! Autopilot.fmu: the FMI 2.0 Co-Simulation entry points for the flight
//! control system.
//!
//! This crate only names its model; everything else is the shared export
//! layer of `quadrotor_fmu::export`.
#![allow(non_snake_case)]

type ExportedModel = quadrotor_fmu::autopilot::Autopilot;

include!("../../../src/export/entry_points.rs");
