//! The 6-DOF rigid body (paper eqs. 1–2, docs/ARCHITECTURE.md §2): state and derivative.
//!
//! m (v̇ + ω × v) = F,  I ω̇ + ω × (I ω) = M,  ṗ = R v,  q̇ = ½ q ⊗ [0, ω],
//! with v the velocity of the centre of mass relative to NED expressed in the
//! body frame [m/s], ω the body rates [rad/s], p the NED position \[m\], q the
//! body→NED attitude quaternion, F and M the total force \[N\] and moment about
//! the centre of mass [N·m] in the body frame. The inertia is diagonal
//! (principal body axes: the vehicle is symmetric, paper assumptions).

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// State of the rigid body.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RigidBodyState {
    /// Position of the centre of mass in NED \[m\].
    pub position: Vector3<f64>,
    /// Velocity relative to NED, in body axes (u, v, w) [m/s].
    pub velocity: Vector3<f64>,
    /// Attitude quaternion body→NED (unit after every integrator step).
    pub attitude: Quaternion<f64>,
    /// Body rates (p, q, r) [rad/s].
    pub rates: Vector3<f64>,
}

/// Time derivative of [`RigidBodyState`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBodyDerivative {
    /// ṗ [m/s].
    pub position: Vector3<f64>,
    /// v̇ [m/s²] (body axes).
    pub velocity: Vector3<f64>,
    /// q̇ [1/s].
    pub attitude: Quaternion<f64>,
    /// ω̇ [rad/s²].
    pub rates: Vector3<f64>,
}

impl RigidBodyState {
    /// At rest at the origin, level, facing north.
    pub fn at_rest() -> Self {
        RigidBodyState {
            position: Vector3::zeros(),
            velocity: Vector3::zeros(),
            attitude: Quaternion::identity(),
            rates: Vector3::zeros(),
        }
    }

    /// The attitude as a unit quaternion (normalised copy: RK4 stages are
    /// off the unit sphere by O(h⁵)).
    pub fn unit_attitude(&self) -> UnitQuaternion<f64> {
        UnitQuaternion::from_quaternion(self.attitude)
    }

    /// `self + d·h` (an RK4 stage).
    pub fn advanced(&self, d: &RigidBodyDerivative, h: f64) -> Self {
        RigidBodyState {
            position: self.position + d.position * h,
            velocity: self.velocity + d.velocity * h,
            attitude: self.attitude + d.attitude * h,
            rates: self.rates + d.rates * h,
        }
    }

    /// Are all components finite?
    pub fn is_finite(&self) -> bool {
        self.position
            .iter()
            .chain(self.velocity.iter())
            .chain(self.rates.iter())
            .all(|x| x.is_finite())
            && self.attitude.coords.iter().all(|x| x.is_finite())
    }
}

impl RigidBodyDerivative {
    /// Weighted sum of the four RK4 slopes: (k1 + 2 k2 + 2 k3 + k4) / 6.
    pub fn rk4_combination(k: &[RigidBodyDerivative; 4]) -> Self {
        let c = |f: fn(&RigidBodyDerivative) -> Vector3<f64>| (f(&k[0]) + (f(&k[1]) + f(&k[2])) * 2.0 + f(&k[3])) / 6.0;
        RigidBodyDerivative {
            position: c(|d| d.position),
            velocity: c(|d| d.velocity),
            attitude: (k[0].attitude + (k[1].attitude + k[2].attitude) * 2.0 + k[3].attitude) / 6.0,
            rates: c(|d| d.rates),
        }
    }
}

/// Newton–Euler equations: the derivative of `s` under body force `force`
/// \[N\] and moment `moment` [N·m] for `mass` \[kg\] and principal inertia
/// `inertia` [kg·m²].
pub(crate) fn derivative(
    s: &RigidBodyState,
    force: &Vector3<f64>,
    moment: &Vector3<f64>,
    mass: f64,
    inertia: &[f64; 3],
) -> RigidBodyDerivative {
    let q = s.unit_attitude();
    let w = s.rates;
    let i_w = Vector3::new(inertia[0] * w.x, inertia[1] * w.y, inertia[2] * w.z);
    let gyro = moment - w.cross(&i_w);
    RigidBodyDerivative {
        position: q.transform_vector(&s.velocity),
        velocity: force / mass - w.cross(&s.velocity),
        attitude: s.attitude * Quaternion::new(0.0, w.x, w.y, w.z) * 0.5,
        rates: Vector3::new(gyro.x / inertia[0], gyro.y / inertia[1], gyro.z / inertia[2]),
    }
}
