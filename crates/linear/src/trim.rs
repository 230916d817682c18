//! Trim of the nonlinear plant for a steady flight condition
//! (docs/ARCHITECTURE.md §12.3).
//!
//! Unknowns: roll φ, pitch θ and the four rotor speeds Ω_1…Ω_4 (each
//! command equal to its speed, so the motors are at rest); the heading is
//! the track, the body rates are zero and the body velocity is the
//! condition's velocity over the ground seen in body axes. Equations: the
//! force balance m·v̇ = 0 (3) and the moment balance I·ω̇ = 0 (3), taken
//! from the plant's own derivative. Newton's method with a central-
//! difference Jacobian and a backtracking line search solves them; a
//! condition far from hover is reached by continuation from hover in
//! steps of at most 2.5 m/s. Residuals are reported relative to the weight
//! m·g and to the trim's mean rotor shaft torque.
//!
//! With the powertrain (docs/ARCHITECTURE.md §2.8) the unknowns are the
//! same: at each iterate the speed controllers' integrals ξ_i are the
//! voltages that hold Ω_i against the rotor's shaft torque (the plant's
//! initialization, `PowertrainParams::initial_state`), so that Ω̇_i = 0 and
//! ξ̇_i = K_i (Ω_cmd,i − Ω_i) = 0; the state of charge is `initial_soc`; the
//! RC voltage, which no balance reads, is set at the end to its steady
//! value v₁ = R₁,pack i for the trim's pack current (v̇₁ = 0). The trim is
//! then an equilibrium of every state but the state of charge, which
//! drifts at ṡ = −i/Q.

use nalgebra::{DMatrix, DVector};
use quadrotor_plant::{quaternion_from_euler, Quadrotor};
use serde::Serialize;

use crate::condition::FlightCondition;
use crate::state::Coordinates;

/// Newton stops when every relative residual is below this.
pub(crate) const TOLERANCE: f64 = 1e-12;
/// Most Newton iterations per continuation step.
pub(crate) const MAX_ITERATIONS: usize = 60;
/// Largest change of speed (ground or climb) between continuation steps
/// \[m/s\].
pub(crate) const CONTINUATION_STEP: f64 = 2.5;

/// A trimmed flight condition.
#[derive(Debug, Clone, Serialize)]
pub struct Trim {
    /// The condition.
    pub condition: FlightCondition,
    /// The linear model's state at the trim ([`crate::state::STATES`]).
    pub x: Vec<f64>,
    /// The inputs at the trim: rotor commands \[rad/s\] and wind \[m/s\].
    pub u: [f64; 7],
    /// Largest force imbalance |m·v̇| relative to the weight.
    pub force_residual: f64,
    /// Largest moment imbalance |I·ω̇| relative to the mean rotor shaft torque.
    pub moment_residual: f64,
    /// The mean rotor shaft torque at the trim [N·m] (the moment scale).
    pub rotor_torque: f64,
    /// Newton iterations, all continuation steps together.
    pub iterations: usize,
}

impl Trim {
    /// Roll, pitch, yaw \[rad\].
    pub fn euler(&self) -> [f64; 3] {
        [self.x[6], self.x[7], self.x[8]]
    }

    /// Rotor speeds \[rad/s\].
    pub fn omega(&self) -> [f64; 4] {
        [self.u[0], self.u[1], self.u[2], self.u[3]]
    }
}

/// The linear state and inputs for the unknowns z = (φ, θ, Ω_1…Ω_4).
fn point(c: &Coordinates<'_>, cond: &FlightCondition, z: &[f64]) -> (Vec<f64>, [f64; 7]) {
    let q = quaternion_from_euler(z[0], z[1], cond.track);
    let v_b = q.inverse_transform_vector(&nalgebra::Vector3::from(cond.velocity_ned()));
    let p0 = c.plant().parameters().initial.position;
    let mut x = vec![
        p0[0], p0[1], p0[2], v_b.x, v_b.y, v_b.z, z[0], z[1], cond.track, 0.0, 0.0, 0.0,
    ];
    if c.n_states() >= 16 {
        x.extend_from_slice(&z[2..6]);
    }
    let w = cond.wind_ned;
    (x, [z[2], z[3], z[4], z[5], w[0], w[1], w[2]])
}

/// [`point`] with the powertrain's states: the controllers' integrals that
/// hold the speeds (Ω̇ = 0, so the spin-up reaction moment vanishes as with
/// the lag) and the state of charge at `initial_soc`; v₁ as it is (0, or
/// its steady value once [`Coordinates::settle_rc`] set it).
fn powered_point(c: &Coordinates<'_>, cond: &FlightCondition, z: &[f64]) -> Result<(Vec<f64>, [f64; 7]), String> {
    let (mut x, u) = point(c, cond, z);
    c.set_controllers(&mut x, &u)?;
    Ok((x, u))
}

/// The six balance residuals at z: m·v̇ / (m g) and I·ω̇ / torque scale.
fn residual(c: &Coordinates<'_>, cond: &FlightCondition, z: &[f64], torque_scale: f64) -> Result<DVector<f64>, String> {
    let (x, u) = powered_point(c, cond, z)?;
    let d = c.derivative(&x, &u)?;
    let p = &c.plant().parameters().vehicle;
    let weight = p.mass * p.g;
    Ok(DVector::from_vec(vec![
        p.mass * d[3] / weight,
        p.mass * d[4] / weight,
        p.mass * d[5] / weight,
        p.inertia[0] * d[9] / torque_scale,
        p.inertia[1] * d[10] / torque_scale,
        p.inertia[2] * d[11] / torque_scale,
    ]))
}

/// Mean |shaft torque| of the four rotors at z [N·m].
fn mean_torque(c: &Coordinates<'_>, cond: &FlightCondition, z: &[f64]) -> Result<f64, String> {
    let (x, u) = powered_point(c, cond, z)?;
    let y = c.output(&x, &u)?;
    let names = Coordinates::outputs();
    let sum: f64 = names
        .iter()
        .zip(&y)
        .filter(|(n, _)| n.0.starts_with("torque_"))
        .map(|(_, v)| v.abs())
        .sum();
    Ok(sum / 4.0)
}

fn newton(
    c: &Coordinates<'_>,
    cond: &FlightCondition,
    z0: &[f64],
    iterations: &mut usize,
) -> Result<(Vec<f64>, f64), (String, Vec<f64>)> {
    let mut z = z0.to_vec();
    let fail = |e: String, z: &[f64]| (e, z.to_vec());
    let steps = [1e-7, 1e-7, 1e-5, 1e-5, 1e-5, 1e-5]; // rad, rad, rad/s ×4
    let mut scale = mean_torque(c, cond, &z).map_err(|e| fail(e, &z))?.max(1e-6);
    let mut r = residual(c, cond, &z, scale).map_err(|e| fail(e, &z))?;
    for _ in 0..MAX_ITERATIONS {
        if r.amax() < TOLERANCE {
            return Ok((z, scale));
        }
        *iterations += 1;
        let mut j = DMatrix::zeros(6, 6);
        for k in 0..6 {
            let (mut zp, mut zm) = (z.clone(), z.clone());
            zp[k] += steps[k];
            zm[k] -= steps[k];
            let rp = residual(c, cond, &zp, scale).map_err(|e| fail(e, &z))?;
            let rm = residual(c, cond, &zm, scale).map_err(|e| fail(e, &z))?;
            let col = (rp - rm) / (2.0 * steps[k]);
            j.set_column(k, &col);
        }
        let dz = j.lu().solve(&(-&r)).ok_or_else(|| {
            fail(
                format!("trim of {cond}: the balance equations are singular at {z:?}"),
                &z,
            )
        })?;
        let mut alpha = 1.0;
        loop {
            let zn: Vec<f64> = z.iter().zip(dz.iter()).map(|(a, b)| a + alpha * b).collect();
            let rn = residual(c, cond, &zn, scale).map_err(|e| fail(e, &zn))?;
            if rn.amax() < r.amax() || alpha < 1e-6 {
                z = zn;
                r = rn;
                break;
            }
            alpha *= 0.5;
        }
        // the moment scale follows the rotors' torque as they converge
        let s = mean_torque(c, cond, &z).map_err(|e| fail(e, &z))?.max(1e-6);
        if (s - scale).abs() > 1e-12 * s {
            scale = s;
            r = residual(c, cond, &z, scale).map_err(|e| fail(e, &z))?;
        }
    }
    Err(fail(format!(
        "trim of {cond}: Newton's method did not converge in {MAX_ITERATIONS} iterations (largest relative residual {:.3e} at phi = {:.4} rad, theta = {:.4} rad, omega = {:?} rad/s)",
        r.amax(),
        z[0],
        z[1],
        &z[2..6]
    ), &z))
}

/// Say why a rotor speed is impossible, if one is.
fn speed_fault(condition: &FlightCondition, z: &[f64], omega_max: f64) -> Option<String> {
    for (i, &omega) in z[2..6].iter().enumerate() {
        if omega > omega_max {
            return Some(format!(
                "{condition} cannot be trimmed: rotor {} would need {omega:.1} rad/s, more than omega_max = {omega_max} rad/s",
                i + 1
            ));
        }
        if omega < 0.0 {
            return Some(format!(
                "{condition} cannot be trimmed: rotor {} would need a negative speed ({omega:.1} rad/s)",
                i + 1
            ));
        }
    }
    None
}

/// Trim `plant` (parameters, rotor model, loaded map) for `condition`.
/// An error when the condition cannot be trimmed: a rotor speed beyond
/// `omega_max` or below 0, a rotor outside the load map's envelope, or no
/// convergence — the message says which and where; or when the powertrain
/// is on without a motor time constant or a rotor inertia.
pub fn trim(plant: &Quadrotor, condition: &FlightCondition) -> Result<Trim, String> {
    let c = Coordinates::new(plant);
    let p = &plant.parameters().vehicle;
    // the powertrain's controllers need a time constant, its torque
    // balance a spin inertia (the plant's initialization checks the same)
    plant
        .parameters()
        .powertrain
        .validate(p.motor_time_constant, p.rotor_inertia)?;
    let mut z = vec![0.0, 0.0];
    z.extend([plant.parameters().quadratic_hover_omega(); 4]);
    let n = ((condition.ground_speed.abs().max(condition.climb_rate.abs())
        + (0..3).map(|i| condition.wind_ned[i].abs()).fold(0.0, f64::max))
        / CONTINUATION_STEP)
        .ceil()
        .max(1.0) as usize;
    let mut iterations = 0;
    let mut scale = 1.0;
    for k in 1..=n {
        let f = k as f64 / n as f64;
        let step = FlightCondition {
            ground_speed: condition.ground_speed * f,
            climb_rate: condition.climb_rate * f,
            track: condition.track,
            wind_ned: condition.wind_ned.map(|w| w * f),
        };
        match newton(&c, &step, &z, &mut iterations) {
            Ok((zn, s)) => {
                z = zn;
                scale = s;
            }
            // a rotor driven past its limit explains a failure best
            Err((e, zf)) => return Err(speed_fault(condition, &zf, p.omega_max).unwrap_or(e)),
        }
        if let Some(e) = speed_fault(condition, &z, p.omega_max) {
            return Err(e);
        }
    }
    let (mut x, u) = powered_point(&c, condition, &z)?;
    c.settle_rc(&mut x, &u)?;
    if let Some(e) = c.excursion(&x, &u)? {
        return Err(format!("{condition} cannot be trimmed inside the load map: {e}"));
    }
    let r = residual(&c, condition, &z, scale)?;
    Ok(Trim {
        condition: *condition,
        x,
        u,
        force_residual: r.rows(0, 3).amax(),
        moment_residual: r.rows(3, 3).amax(),
        rotor_torque: scale,
        iterations,
    })
}
