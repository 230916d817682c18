//! # quadrotor-wind
//!
//! Wind.fmu's model (docs/ARCHITECTURE.md §14): the air the vehicle flies
//! through, as the NED wind velocity `wind_n, wind_e, wind_d` that
//! Quadrotor.fmu takes by the same names, from the vehicle's `altitude`
//! (the plant's output of that name). Four components, each switched by a
//! parameter:
//!
//! * [`steady`] — a mean wind of a speed from a direction (meteorological).
//! * [`shear`] — the mean wind's log-law profile with height (MIL-F-8785C).
//! * [`gust`] — a 1-cosine discrete gust (MIL-F-8785C).
//! * [`dryden`] — Dryden turbulence, low-altitude form (MIL-F-8785C /
//!   MIL-HDBK-1797), its shaping filters sampled exactly, driven by
//! * [`random`] — the seeded Gaussian white noise (xoshiro256**,
//!   Box–Muller).
//! * [`model`] — the FMU model: the fixed internal step and the outputs.
//! * [`mod@interface`] — the variable table.
#![warn(missing_docs)]

pub mod dryden;
pub mod gust;
pub mod interface;
pub mod model;
pub mod random;
pub mod shear;
pub mod steady;

pub use model::Wind;
