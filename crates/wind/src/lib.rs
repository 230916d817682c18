//! # quadrotor-wind
//!
//! Wind.fmu's model (docs/ARCHITECTURE.md §14): the air the vehicle flies
//! through, as the NED wind velocity `wind_n, wind_e, wind_d` that
//! Quadrotor.fmu takes by the same names, from the vehicle's `altitude`
//! (the plant's output of that name). Four components, each switched by a
//! parameter, one module each; the crate shows what other crates use,
//! re-exported here:
//!
//! | module | holds |
//! |---|---|
//! | `steady` | a mean wind of a speed from a direction (meteorological) |
//! | `shear` | the mean wind's log-law profile with height (MIL-F-8785C) |
//! | `gust` | a 1-cosine discrete gust (MIL-F-8785C) |
//! | `dryden` | Dryden turbulence, low-altitude form (MIL-F-8785C / MIL-HDBK-1797): its scales ([`Scales`]), spectra ([`spectrum_u`], [`spectrum_v`]) and shaping filters sampled exactly ([`Turbulence`]), driven by |
//! | `random` | the seeded Gaussian white noise (xoshiro256**, Box–Muller) |
//! | `model` | the FMU model [`Wind`]: its parameters ([`WindParameters`]), the fixed internal step ([`GRID_SLACK`]) and the [`Outputs`] |
//! | `interface` | its FMI variable table and the model's part of the documentation ([`DOCUMENTATION_HTML`]) |
#![warn(missing_docs)]
#![warn(unreachable_pub)]

mod dryden;
mod gust;
mod interface;
mod model;
mod random;
mod shear;
mod steady;

pub use dryden::{spectrum_u, spectrum_v, Scales, Turbulence, FT};
pub use interface::DOCUMENTATION_HTML;
pub use model::{Outputs, Wind, WindParameters, GRID_SLACK};
