//! Per-rotor inflow (paper eq. 4, docs/ARCHITECTURE.md §1).
//!
//! v_i = v_b + ω_b × r_i − Rᵀ·wind: the velocity of rotor i's hub relative to
//! the air, in the body frame. The rotor sees
//! * the axial inflow V_ax = −(v_i)_z [m/s], positive when climbing (air
//!   enters the disk from above, the paper's "positive W");
//! * the in-plane inflow V_ip = |(v_i)_xy| [m/s] with direction
//!   β = atan2((v_i)_y, (v_i)_x) \[rad\], the direction in which the hub moves
//!   through the air (the in-plane relative wind blows the other way).

use nalgebra::Vector3;

/// The inflow seen by one rotor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorInflow {
    /// Axial inflow V_ax [m/s], positive when air enters the disk from above.
    pub axial: f64,
    /// In-plane inflow speed V_ip ≥ 0 [m/s].
    pub in_plane: f64,
    /// Unit vector (body x, y) of the hub's in-plane motion through the air;
    /// (1, 0) when V_ip = 0 (any direction is then equivalent).
    pub direction: [f64; 2],
}

impl RotorInflow {
    /// The in-plane direction angle β \[rad\].
    pub fn beta(&self) -> f64 {
        self.direction[1].atan2(self.direction[0])
    }
}

/// Inflow of a rotor at body position `r` \[m\] for body velocity `v_b` [m/s],
/// body rates `omega_b` [rad/s] and the wind already rotated into the body
/// frame `wind_b` [m/s] (eq. 4).
pub fn rotor_inflow(
    v_b: &Vector3<f64>,
    omega_b: &Vector3<f64>,
    r: &Vector3<f64>,
    wind_b: &Vector3<f64>,
) -> RotorInflow {
    let v = v_b + omega_b.cross(r) - wind_b;
    let in_plane = v.x.hypot(v.y);
    let direction = if in_plane > 0.0 {
        [v.x / in_plane, v.y / in_plane]
    } else {
        [1.0, 0.0]
    };
    RotorInflow {
        axial: -v.z,
        in_plane,
        direction,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn climbing_is_positive_axial_inflow() {
        // Climbing: the body moves up, i.e. along −z_body when level.
        let i = rotor_inflow(
            &Vector3::new(0.0, 0.0, -2.0),
            &Vector3::zeros(),
            &Vector3::new(0.2, 0.2, 0.0),
            &Vector3::zeros(),
        );
        assert_eq!(i.axial, 2.0);
        assert_eq!(i.in_plane, 0.0);
    }

    #[test]
    fn body_rates_give_each_rotor_its_own_inflow() {
        // Roll rate p > 0: the right side (y > 0) moves down, so rotors 1 and
        // 2 see descent (V_ax < 0), rotors 3 and 4 climb.
        let p = Vector3::new(1.0, 0.0, 0.0);
        let r = super::super::geometry::rotor_positions(0.3);
        let ax: Vec<f64> = r
            .iter()
            .map(|ri| rotor_inflow(&Vector3::zeros(), &p, ri, &Vector3::zeros()).axial)
            .collect();
        let a = 0.3 * std::f64::consts::FRAC_1_SQRT_2;
        for (i, expected) in [-a, -a, a, a].iter().enumerate() {
            assert!((ax[i] - expected).abs() < 1e-15, "rotor {}", i + 1);
        }
        // Yaw rate: in-plane inflow tangential to the arm, same speed for all.
        let rr = Vector3::new(0.0, 0.0, 2.0);
        for ri in &r {
            let i = rotor_inflow(&Vector3::zeros(), &rr, ri, &Vector3::zeros());
            assert!((i.in_plane - 0.6).abs() < 1e-15);
            let d = Vector3::new(i.direction[0], i.direction[1], 0.0);
            assert!(d.dot(ri).abs() < 1e-15);
        }
    }

    #[test]
    fn head_wind_is_in_plane_inflow_forward() {
        // Hovering in a 5 m/s wind from the north (air moving south, NED
        // wind = (−5, 0, 0)) is like flying north at 5 m/s.
        let i = rotor_inflow(
            &Vector3::zeros(),
            &Vector3::zeros(),
            &Vector3::zeros(),
            &Vector3::new(-5.0, 0.0, 0.0),
        );
        assert_eq!(i.in_plane, 5.0);
        assert_eq!(i.direction, [1.0, 0.0]);
        assert_eq!(i.beta(), 0.0);
    }
}
