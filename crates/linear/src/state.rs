//! The linear model's coordinates (docs/ARCHITECTURE.md §12.2) and the
//! nonlinear plant written in them.
//!
//! **State** x (16 numbers; 12 for ideal motors, `motor_time_constant` = 0,
//! whose rotor speeds are algebraic; 22 with the powertrain): NED position
//! x, y, z \[m\]; body-axis velocity u, v, w \[m/s\]; ZYX Euler angles
//! φ, θ, ψ \[rad\]; body rates p, q, r \[rad/s\]; rotor speeds Ω_1…Ω_4
//! \[rad/s\]. Euler angles replace the plant's quaternion because a linear
//! model needs a minimal state (the quaternion's unit norm is a
//! constraint); at the trims of this crate |θ| < 90°, away from the angles'
//! singularity.
//!
//! **Powertrain** (`powertrain` on, docs/ARCHITECTURE.md §2.8): six more
//! states, the speed controllers' integrals ξ_1…ξ_4 \[V\] (C.3), the
//! battery's RC voltage v₁ `v_rc` \[V\] (B.2) and its state of charge s
//! `soc` \[1\] (B.1). The plant's `energy` (∫ V i dt) is left out: it is an
//! output integral that nothing in the vehicle's dynamics reads, and its
//! rate V i never vanishes, so it would only add an integrator of no
//! physical meaning. The state of charge is kept although it is not at
//! rest in any trim (ṡ = −i/Q < 0): the linearization is the first-order
//! expansion about the trim, with the constant drift ṡ₀ (`LinearModel::f0`)
//! — over a manoeuvre's seconds s moves by 10⁻⁴ or less.
//!
//! **Inputs** u (7): the plant's inputs `omega_cmd_1…4` \[rad/s\] and
//! `wind_n`, `wind_e`, `wind_d` \[m/s\].
//!
//! **Outputs** y: every Real output of Quadrotor.fmu, in the order, with the
//! names and units, of its variable table (`quadrotor_plant::interface`),
//! read through that table's getters — the same code the FMU runs.

use fmi_export::variables::{Access, Causality};
use nalgebra::Vector3;
use quadrotor_plant::interface::in_linear_model;
use quadrotor_plant::{
    derivative, loads, quaternion_from_euler, rotor_targets, Events, Inputs, PlantDerivative, PlantState,
    PowertrainState, Quadrotor, RigidBodyState, RotorFaults,
};

/// Names and units of the full state (with the four rotor speeds and the
/// powertrain's six states; a model without them uses the first 16 or 12).
pub const STATES: [(&str, &str); 22] = [
    ("x", "m"),
    ("y", "m"),
    ("z", "m"),
    ("u", "m/s"),
    ("v", "m/s"),
    ("w", "m/s"),
    ("phi", "rad"),
    ("theta", "rad"),
    ("psi", "rad"),
    ("p", "rad/s"),
    ("q", "rad/s"),
    ("r", "rad/s"),
    ("omega_1", "rad/s"),
    ("omega_2", "rad/s"),
    ("omega_3", "rad/s"),
    ("omega_4", "rad/s"),
    ("xi_1", "V"),
    ("xi_2", "V"),
    ("xi_3", "V"),
    ("xi_4", "V"),
    ("v_rc", "V"),
    ("soc", "1"),
];

/// Index of the first speed controller integral ξ_1 in [`STATES`].
pub(crate) const XI: usize = 16;
/// Index of the battery's RC voltage v₁ in [`STATES`].
pub(crate) const V_RC: usize = 20;
/// Index of the state of charge s in [`STATES`].
pub(crate) const SOC: usize = 21;

/// Names and units of the inputs: Quadrotor.fmu's inputs.
pub const INPUTS: [(&str, &str); 7] = [
    ("omega_cmd_1", "rad/s"),
    ("omega_cmd_2", "rad/s"),
    ("omega_cmd_3", "rad/s"),
    ("omega_cmd_4", "rad/s"),
    ("wind_n", "m/s"),
    ("wind_e", "m/s"),
    ("wind_d", "m/s"),
];

/// The typical excursion of state `k` of [`STATES`], in its unit: 1 m,
/// 1 m/s, 0.1 rad, 0.1 rad/s, 10 rad/s for a rotor speed, 1 V for a
/// controller integral and the RC voltage, 0.01 for the state of charge.
/// Used to compare components of different units (mode names, test
/// tolerances).
pub fn typical_size(k: usize) -> f64 {
    match k {
        0..=5 => 1.0,
        6..=11 => 0.1,
        12..=15 => 10.0,
        SOC => 0.01,
        _ => 1.0,
    }
}

/// The nonlinear plant seen in the linear model's coordinates: a
/// configured [`Quadrotor`] (parameters, rotor model, map loaded).
pub struct Coordinates<'a> {
    plant: &'a Quadrotor,
    motors: bool,
    powertrain: bool,
}

impl<'a> Coordinates<'a> {
    /// For `plant` (its parameters, rotor model and loaded map are used; its
    /// state and inputs are not).
    pub fn new(plant: &'a Quadrotor) -> Self {
        Coordinates {
            plant,
            motors: plant.parameters().vehicle.motor_time_constant > 0.0,
            powertrain: plant.parameters().powertrain.enabled,
        }
    }

    /// The plant.
    pub fn plant(&self) -> &Quadrotor {
        self.plant
    }

    /// Number of states: 16, 12 for ideal motors, 22 with the powertrain
    /// (which needs `motor_time_constant` > 0).
    pub fn n_states(&self) -> usize {
        if self.powertrain {
            22
        } else if self.motors {
            16
        } else {
            12
        }
    }

    /// Is the powertrain on (the states ξ_1…ξ_4, v₁, s present)?
    pub fn powertrain(&self) -> bool {
        self.powertrain
    }

    /// Names and units of the states in use.
    pub fn states(&self) -> &'static [(&'static str, &'static str)] {
        &STATES[..self.n_states()]
    }

    /// The plant's state at the linear state `x` and inputs `u` (for ideal
    /// motors the rotor speeds are the clamped commands).
    pub fn plant_state(&self, x: &[f64], u: &[f64; 7]) -> PlantState {
        let q = quaternion_from_euler(x[6], x[7], x[8]);
        let body = RigidBodyState {
            position: Vector3::new(x[0], x[1], x[2]),
            velocity: Vector3::new(x[3], x[4], x[5]),
            attitude: *q.quaternion(),
            rates: Vector3::new(x[9], x[10], x[11]),
        };
        let omega = if self.motors {
            [x[12], x[13], x[14], x[15]]
        } else {
            rotor_targets(&self.plant.parameters().vehicle, &inputs(u))
        };
        let power = if self.powertrain {
            PowertrainState {
                integral: [x[XI], x[XI + 1], x[XI + 2], x[XI + 3]],
                v_rc: x[V_RC],
                soc: x[SOC],
                ..PowertrainState::default()
            }
        } else {
            PowertrainState::default()
        };
        PlantState { body, omega, power }
    }

    /// Complete the powertrain's states of `x` (its first 16 set) for the
    /// inputs `u`, as the plant's initialization does: each controller's
    /// integral at the voltage that holds the rotor's speed against its
    /// shaft torque at that state (`PowertrainParams::initial_state`, so
    /// Ω̇ = 0 where the commands equal the speeds), the state of charge at
    /// `initial_soc`. The RC voltage is left as it is ([`Self::settle_rc`]
    /// sets it). Nothing happens with the powertrain off.
    pub(crate) fn set_controllers(&self, x: &mut Vec<f64>, u: &[f64; 7]) -> Result<(), String> {
        if !self.powertrain {
            return Ok(());
        }
        x.resize(self.n_states(), 0.0);
        let s = self.plant_state(x, u);
        let uu = inputs(u);
        let (l, _) = self
            .plant
            .with_plant(|p| loads(p, &s.body, &s.omega, &[0.0; 4], &uu))
            .map_err(|e| e.to_string())?;
        let init = self.plant.parameters().powertrain.initial_state(&s.omega, &l.torque);
        x[XI..XI + 4].copy_from_slice(&init.integral);
        x[SOC] = init.soc;
        Ok(())
    }

    /// Set the RC voltage of `x` to its steady value for the pack current
    /// at `x`, `u` (v̇₁ = 0, B.2): the fixed point v₁ = R₁ i(v₁), iterated
    /// as v₁ ← v₁ + R₁C₁ v̇₁ on the plant's own derivative (the current
    /// depends on v₁ through the terminal voltage, P.2, by a factor
    /// R₁ ∂i/∂v₁ ≪ 1 per pass). Without an RC pair (R₁ = 0) v₁ stays 0.
    pub(crate) fn settle_rc(&self, x: &mut [f64], u: &[f64; 7]) -> Result<(), String> {
        if !self.powertrain {
            return Ok(());
        }
        let b = &self.plant.parameters().powertrain.battery;
        let rc = b.r1() * b.c1();
        for _ in 0..50 {
            let (d, _) = self.evaluate(x, u)?;
            let next = x[V_RC] + rc * d.power.v_rc;
            let done = (next - x[V_RC]).abs() <= 1e-15 * next.abs().max(1.0);
            x[V_RC] = next;
            if done {
                break;
            }
        }
        Ok(())
    }

    /// The plant's derivative and events at `x`, `u`.
    fn evaluate(&self, x: &[f64], u: &[f64; 7]) -> Result<(PlantDerivative, Events), String> {
        let s = self.plant_state(x, u);
        let uu = inputs(u);
        self.plant
            .with_plant(|p| derivative(p, &s, &uu))
            .map_err(|e| e.to_string())
    }

    /// ẋ = f(x, u) in these coordinates: the plant's derivative
    /// (`quadrotor_plant::derivative`), its quaternion rate
    /// replaced by the Euler-angle rates of the ZYX kinematics
    /// φ̇ = p + tan θ (q sin φ + r cos φ), θ̇ = q cos φ − r sin φ,
    /// ψ̇ = (q sin φ + r cos φ) / cos θ. With the powertrain the last six
    /// rows are ξ̇_1…ξ̇_4 \[V/s\] (C.3), v̇₁ \[V/s\] (B.2) and ṡ \[1/s\]
    /// (B.1).
    pub fn derivative(&self, x: &[f64], u: &[f64; 7]) -> Result<Vec<f64>, String> {
        let (d, _) = self.evaluate(x, u)?;
        let (sphi, cphi) = x[6].sin_cos();
        let (p, q, r) = (x[9], x[10], x[11]);
        let qr = q * sphi + r * cphi;
        let mut dx = vec![
            d.body.position.x,
            d.body.position.y,
            d.body.position.z,
            d.body.velocity.x,
            d.body.velocity.y,
            d.body.velocity.z,
            p + x[7].tan() * qr,
            q * cphi - r * sphi,
            qr / x[7].cos(),
            d.body.rates.x,
            d.body.rates.y,
            d.body.rates.z,
        ];
        if self.motors {
            dx.extend_from_slice(&d.omega);
        }
        if self.powertrain {
            dx.extend_from_slice(&d.power.integral);
            dx.push(d.power.v_rc);
            dx.push(d.power.soc);
        }
        Ok(dx)
    }

    /// The first rotor outside the rotor model's envelope at `x`, `u` (its
    /// loads clamped to the envelope's edge), as a sentence; None inside.
    pub fn excursion(&self, x: &[f64], u: &[f64; 7]) -> Result<Option<String>, String> {
        let (_, events) = self.evaluate(x, u)?;
        Ok(events.excursion.map(|e| {
            format!(
                "rotor {} at {:.1} rad/s with {:.2} m/s in-plane and {:.2} m/s axial inflow is outside the load map's envelope",
                e.rotor + 1,
                e.omega,
                e.v_inplane,
                e.v_axial
            )
        }))
    }

    /// Names and units of the outputs: Quadrotor.fmu's Real outputs but
    /// those the linear model does not have (`contact_force`: the plant's
    /// rows say which, `quadrotor_plant::interface::in_linear_model`).
    pub fn outputs() -> Vec<(&'static str, &'static str)> {
        quadrotor_plant::interface::interface()
            .table
            .all()
            .iter()
            .filter(|v| v.causality == Causality::Output && matches!(v.access, Access::Real { .. }))
            .filter(|v| in_linear_model(v.name))
            .map(|v| (v.name, v.unit.unwrap_or("")))
            .collect()
    }

    /// y = g(x, u): Quadrotor.fmu's Real outputs at `x`, `u`, computed by
    /// the plant's output function and read through its variable table.
    pub fn output(&self, x: &[f64], u: &[f64; 7]) -> Result<Vec<f64>, String> {
        let s = self.plant_state(x, u);
        let mut m = self.plant.clone();
        *m.inputs_mut() = inputs(u);
        let out = m.outputs(&s).map_err(|e| e.to_string())?.0;
        m.commit(s, out);
        Ok(quadrotor_plant::interface::interface()
            .table
            .all()
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .filter(|v| in_linear_model(v.name))
            .filter_map(|v| match v.access {
                Access::Real { get, .. } => Some(get(&m)),
                _ => None,
            })
            .collect())
    }
}

/// The plant's inputs from the linear model's input vector.
pub fn inputs(u: &[f64; 7]) -> Inputs {
    Inputs {
        omega_cmd: [u[0], u[1], u[2], u[3]],
        wind_ned: [u[4], u[5], u[6]],
        faults: RotorFaults::default(),
    }
}
