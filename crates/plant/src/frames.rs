//! Frames and attitude conventions (docs/ARCHITECTURE.md §1).
//!
//! Earth frame NED, body frame FRD. The attitude is the unit quaternion q
//! rotating body vectors into NED: v_ned = R(q) v_body with
//! R = Rz(ψ)·Ry(θ)·Rx(φ) (ZYX Euler angles: yaw ψ, pitch θ, roll φ).
//!
//! ```
//! use quadrotor_plant::{euler_from_quaternion, quaternion_from_euler};
//! // Yaw 90°: the body x axis (forward) points east.
//! let q = quaternion_from_euler(0.0, 0.0, std::f64::consts::FRAC_PI_2);
//! let east = q * nalgebra::Vector3::x();
//! assert!((east - nalgebra::Vector3::y()).norm() < 1e-15);
//! let (phi, theta, psi) = euler_from_quaternion(&q);
//! assert!(phi.abs() < 1e-15 && theta.abs() < 1e-15);
//! assert!((psi - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
//! ```

use nalgebra::{Quaternion, UnitQuaternion};

/// Quaternion of the ZYX Euler angles roll φ, pitch θ, yaw ψ \[rad\]:
/// q = q_z(ψ) ⊗ q_y(θ) ⊗ q_x(φ).
pub fn quaternion_from_euler(phi: f64, theta: f64, psi: f64) -> UnitQuaternion<f64> {
    let (sr, cr) = (0.5 * phi).sin_cos();
    let (sp, cp) = (0.5 * theta).sin_cos();
    let (sy, cy) = (0.5 * psi).sin_cos();
    UnitQuaternion::new_unchecked(Quaternion::new(
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ))
}

/// ZYX Euler angles (φ, θ, ψ) \[rad\] of a unit quaternion; ψ and φ in
/// (−π, π], θ in [−π/2, π/2]. At θ = ±π/2 (gimbal lock) φ is reported 0 and
/// the whole rotation about the vertical goes into ψ.
pub fn euler_from_quaternion(q: &UnitQuaternion<f64>) -> (f64, f64, f64) {
    let (w, x, y, z) = (q.w, q.i, q.j, q.k);
    // Elements of R = Rz Ry Rx.
    let r20 = 2.0 * (x * z - w * y); // −sin θ
    let r21 = 2.0 * (y * z + w * x); // cos θ sin φ
    let r22 = 1.0 - 2.0 * (x * x + y * y); // cos θ cos φ
    let r10 = 2.0 * (x * y + w * z); // cos θ sin ψ
    let r00 = 1.0 - 2.0 * (y * y + z * z); // cos θ cos ψ
    let theta = (-r20).clamp(-1.0, 1.0).asin();
    let (phi, psi) = if r20.abs() >= 1.0 - 1e-12 {
        let r01 = 2.0 * (x * y - w * z);
        let r11 = 1.0 - 2.0 * (x * x + z * z);
        (0.0, (-r01).atan2(r11))
    } else {
        (r21.atan2(r22), r10.atan2(r00))
    };
    (wrap_angle(phi), theta, wrap_angle(psi))
}

pub use conventions::wrap_angle;

/// Cosine of the inclination γ between body z and NED z: cos γ = cos φ cos θ
/// (paper eq. 10), i.e. the (2,2) element of R.
pub fn cos_inclination(q: &UnitQuaternion<f64>) -> f64 {
    1.0 - 2.0 * (q.i * q.i + q.j * q.j)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Rotation3, Vector3};
    use std::f64::consts::PI;

    /// Independent formulation: R built from nalgebra's elementary rotations.
    fn rotation_zyx(phi: f64, theta: f64, psi: f64) -> Rotation3<f64> {
        Rotation3::from_axis_angle(&Vector3::z_axis(), psi)
            * Rotation3::from_axis_angle(&Vector3::y_axis(), theta)
            * Rotation3::from_axis_angle(&Vector3::x_axis(), phi)
    }

    #[test]
    fn quaternion_matches_elementary_rotations_and_round_trips() {
        let angles = [-3.0, -1.2, -0.3, 0.0, 0.4, 1.1, 3.1];
        for &phi in &angles {
            for &theta in &[-1.5, -0.7, 0.0, 0.2, 1.4] {
                for &psi in &angles {
                    let q = quaternion_from_euler(phi, theta, psi);
                    let r = rotation_zyx(phi, theta, psi);
                    // 1e-14: a few roundings of O(1) trigonometric products.
                    assert!((q.to_rotation_matrix().matrix() - r.matrix()).amax() < 1e-14);
                    let (p2, t2, y2) = euler_from_quaternion(&q);
                    assert!((wrap_angle(p2 - phi)).abs() < 1e-12, "{phi} {theta} {psi}");
                    assert!((t2 - theta).abs() < 1e-12);
                    assert!((wrap_angle(y2 - psi)).abs() < 1e-12);
                    assert!((cos_inclination(&q) - phi.cos() * theta.cos()).abs() < 1e-14);
                }
            }
        }
    }

    #[test]
    fn positive_angles_mean_right_wing_down_nose_up_nose_right() {
        // Roll +: body y (right) points down (+z NED).
        let q = quaternion_from_euler(0.1, 0.0, 0.0);
        assert!((q * Vector3::y()).z > 0.0);
        // Pitch +: body x (nose) points up (−z NED).
        let q = quaternion_from_euler(0.0, 0.1, 0.0);
        assert!((q * Vector3::x()).z < 0.0);
        // Yaw +: nose turns from north to east.
        let q = quaternion_from_euler(0.0, 0.0, 0.1);
        assert!((q * Vector3::x()).y > 0.0);
    }

    #[test]
    fn wrapping_is_half_open() {
        assert_eq!(wrap_angle(PI), PI);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(0.5 - 4.0 * PI) - 0.5).abs() < 1e-12);
    }
}
