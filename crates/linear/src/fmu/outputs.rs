//! Where each output of the linear model is stored so that Quadrotor.fmu's
//! variable table reads it (docs/ARCHITECTURE.md §12.8).
//!
//! QuadrotorLinear.fmu is generated from the plant's table
//! (`quadrotor_plant::interface::variables`), whose getters read the fields
//! of an embedded [`quadrotor_plant::Quadrotor`] (its state and outputs).
//! After each step the linear model writes its output vector
//! y = y_trim + C Δx + D Δu into those fields and commits them
//! ([`quadrotor_plant::Quadrotor::commit`]); [`Sink`] says
//! which field holds which output. A test writes a distinct value into every
//! output and reads all of them back through the table, so a field missing
//! or mixed up here fails.

use conventions::wrap_angle;
use quadrotor_plant::{Outputs, PlantState};

/// The plant field that holds one output.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Sink {
    /// `x`, `y`, `z`: position NED.
    Position(usize),
    /// `altitude`: the table reads −z; nothing to store.
    Altitude,
    /// `u`, `v`, `w`: body-axis velocity.
    Velocity(usize),
    /// `p`, `q`, `r`: body rates.
    Rate(usize),
    /// `phi`, `theta`, `psi` (ψ stored wrapped to (−π, π], as the plant does).
    Euler(usize),
    /// `v_n`, `v_e`, `v_d`.
    VelocityNed(usize),
    /// `omega_i`.
    Omega(usize),
    /// `thrust_i`.
    Thrust(usize),
    /// `torque_i`.
    Torque(usize),
    /// `acc_x`, `acc_y`, `acc_z`.
    SpecificForce(usize),
    /// `inclination`: computed from φ and θ by its definition
    /// cos γ = cos φ cos θ, since |tilt| has no derivative at hover (its
    /// linearization there is a constant).
    Inclination,
}

fn rotor(name: &str, prefix: &str) -> Option<usize> {
    let k: usize = name.strip_prefix(prefix)?.parse().ok()?;
    (1..=4).contains(&k).then_some(k - 1)
}

impl Sink {
    /// The field of output `name`; an error for a name this module does not
    /// know (an output added to the plant's table and not here).
    pub(crate) fn of(name: &str) -> Result<Sink, String> {
        use Sink::*;
        Ok(match name {
            "x" => Position(0),
            "y" => Position(1),
            "z" => Position(2),
            "altitude" => Altitude,
            "u" => Velocity(0),
            "v" => Velocity(1),
            "w" => Velocity(2),
            "p" => Rate(0),
            "q" => Rate(1),
            "r" => Rate(2),
            "phi" => Euler(0),
            "theta" => Euler(1),
            "psi" => Euler(2),
            "v_n" => VelocityNed(0),
            "v_e" => VelocityNed(1),
            "v_d" => VelocityNed(2),
            "acc_x" => SpecificForce(0),
            "acc_y" => SpecificForce(1),
            "acc_z" => SpecificForce(2),
            "inclination" => Inclination,
            _ => {
                if let Some(k) = rotor(name, "omega_") {
                    Omega(k)
                } else if let Some(k) = rotor(name, "thrust_") {
                    Thrust(k)
                } else if let Some(k) = rotor(name, "torque_") {
                    Torque(k)
                } else {
                    return Err(format!(
                        "QuadrotorLinear: the plant's output '{name}' has no place in the linear model (crates/linear/src/fmu/outputs.rs)"
                    ));
                }
            }
        })
    }

    /// Store `value` in the plant's state `x` or outputs `out`.
    /// [`Sink::Inclination`] is stored by [`store_inclination`] once the
    /// angles are in.
    pub(crate) fn store(self, x: &mut PlantState, out: &mut Outputs, value: f64) {
        use Sink::*;
        match self {
            Position(k) => x.body.position[k] = value,
            Altitude | Inclination => {}
            Velocity(k) => x.body.velocity[k] = value,
            Rate(k) => x.body.rates[k] = value,
            Euler(2) => out.euler[2] = wrap_angle(value),
            Euler(k) => out.euler[k] = value,
            VelocityNed(k) => out.velocity_ned[k] = value,
            Omega(k) => x.omega[k] = value,
            Thrust(k) => out.thrust[k] = value,
            Torque(k) => out.torque[k] = value,
            SpecificForce(k) => out.specific_force[k] = value,
        }
    }
}

/// The inclination γ from the stored roll and pitch: cos γ = cos φ cos θ
/// (the plant's definition, docs/ARCHITECTURE.md §5).
pub(crate) fn store_inclination(out: &mut Outputs) {
    let [phi, theta, _] = out.euler;
    out.inclination = (phi.cos() * theta.cos()).clamp(-1.0, 1.0).acos();
}
