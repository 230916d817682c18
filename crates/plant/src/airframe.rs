//! Airframe loads: fuselage drag and gravity (paper eq. 1, f_AK and f_GK).

use nalgebra::{UnitQuaternion, Vector3};

/// Fuselage drag in the body frame (eq. 1, f_AK) \[N\]: F = −½ ρ |v_a| (C_D A)_axis v_a per
/// body axis, with v_a the air-relative velocity in the body frame [m/s],
/// `rho` [kg/m³] and `drag_area` the C_D·A per axis \[m²\].
pub fn fuselage_drag(v_air_b: &Vector3<f64>, rho: f64, drag_area: &[f64; 3]) -> Vector3<f64> {
    let k = -0.5 * rho * v_air_b.norm();
    Vector3::new(
        k * drag_area[0] * v_air_b.x,
        k * drag_area[1] * v_air_b.y,
        k * drag_area[2] * v_air_b.z,
    )
}

/// Weight in the body frame (eq. 1, f_GK) \[N\]: Rᵀ·[0, 0, m g].
pub fn gravity_body(q: &UnitQuaternion<f64>, mass: f64, g: f64) -> Vector3<f64> {
    q.inverse_transform_vector(&Vector3::new(0.0, 0.0, mass * g))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drag_opposes_the_air_relative_velocity_quadratically() {
        let f = fuselage_drag(&Vector3::new(10.0, 0.0, 0.0), 1.2, &[0.05, 0.05, 0.1]);
        assert!((f.x + 0.5 * 1.2 * 100.0 * 0.05).abs() < 1e-12);
        let f2 = fuselage_drag(&Vector3::new(20.0, 0.0, 0.0), 1.2, &[0.05, 0.05, 0.1]);
        assert!((f2.x / f.x - 4.0).abs() < 1e-12);
    }

    #[test]
    fn weight_is_down_in_ned() {
        let q = crate::frames::quaternion_from_euler(0.0, 0.5, 0.0);
        let w = gravity_body(&q, 2.0, 10.0);
        assert!(((q * w) - Vector3::new(0.0, 0.0, 20.0)).norm() < 1e-12);
    }
}
