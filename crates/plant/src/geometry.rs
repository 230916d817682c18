//! Rotor layout of the "x" configuration (docs/ARCHITECTURE.md §1, paper eq. 7).
//!
//! | rotor | position (body FRD) | spin seen from above | yaw moment on the body |
//! |---|---|---|---|
//! | 1 | front-right (+l/√2, +l/√2, 0) | clockwise | negative |
//! | 2 | rear-right (−l/√2, +l/√2, 0) | counter-clockwise | positive |
//! | 3 | rear-left (−l/√2, −l/√2, 0) | clockwise | negative |
//! | 4 | front-left (+l/√2, −l/√2, 0) | counter-clockwise | positive |
//!
//! The rotor disks lie in the body x–y plane through the centre of mass.

use nalgebra::Vector3;

/// Spin direction of a rotor seen from above (from −z_body).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spin {
    /// Clockwise seen from above: the rotor's angular velocity is +Ω z_body.
    Clockwise,
    /// Counter-clockwise seen from above: angular velocity −Ω z_body.
    CounterClockwise,
}

impl Spin {
    /// s = +1 for clockwise, −1 for counter-clockwise: the rotor's spin axis
    /// is n = s·z_body (docs/ARCHITECTURE.md §2).
    pub fn sign(self) -> f64 {
        match self {
            Spin::Clockwise => 1.0,
            Spin::CounterClockwise => -1.0,
        }
    }
}

/// Spin of rotors 1–4.
pub const SPIN: [Spin; 4] = [
    Spin::Clockwise,
    Spin::CounterClockwise,
    Spin::Clockwise,
    Spin::CounterClockwise,
];

/// Unit direction of rotors 1–4 from the centre in the body x–y plane.
const DIRECTION: [[f64; 2]; 4] = [[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]];

/// Position of each rotor hub in the body frame \[m\] for arm length `l` \[m\].
pub fn rotor_positions(l: f64) -> [Vector3<f64>; 4] {
    let a = l * std::f64::consts::FRAC_1_SQRT_2;
    DIRECTION.map(|[x, y]| Vector3::new(a * x, a * y, 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_matches_spec_table() {
        let r = rotor_positions(0.3);
        for p in &r {
            assert!((p.norm() - 0.3).abs() < 1e-15);
        }
        assert!(r[0].x > 0.0 && r[0].y > 0.0);
        assert!(r[1].x < 0.0 && r[1].y > 0.0);
        assert!(r[2].x < 0.0 && r[2].y < 0.0);
        assert!(r[3].x > 0.0 && r[3].y < 0.0);
        assert_eq!(SPIN.map(Spin::sign), [1.0, -1.0, 1.0, -1.0]);
    }
}
