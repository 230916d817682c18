//! Wind.fmu: the FMI 2.0 Co-Simulation entry points of the wind model
//! (docs/ARCHITECTURE.md §14).
//!
//! This crate only names its model; everything else is the generic export
//! layer of `fmi_export` (docs/ARCHITECTURE.md §7).

#![allow(non_snake_case)] // the library names are the FMI modelIdentifiers

fmi_export::export_fmi2_cosimulation!(wind::Wind);
