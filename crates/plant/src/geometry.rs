//! Rotor geometry: where the four hubs are and which way each rotor spins
//! (docs/ARCHITECTURE.md §1.3, paper eq. 7), computed from the parameters
//! `layout`, `arm_length`, `rotor_height` and `spin_mirrored`
//! ([`RotorGeometry::of`]).
//!
//! | rotor | "x" (layout 1, the paper's) | "+" (layout 2) | spin seen from above | yaw moment on the body |
//! |---|---|---|---|---|
//! | 1 | front-right (+l/√2, +l/√2, −h) | front (+l, 0, −h) | clockwise | negative |
//! | 2 | rear-right (−l/√2, +l/√2, −h) | right (0, +l, −h) | counter-clockwise | positive |
//! | 3 | rear-left (−l/√2, −l/√2, −h) | rear (−l, 0, −h) | clockwise | negative |
//! | 4 | front-left (+l/√2, −l/√2, −h) | left (0, −l, −h) | counter-clockwise | positive |
//!
//! Positions in body FRD \[m\]: l the arm length (centre of mass to each
//! rotor axis), h ≥ 0 the height of the rotor planes above the centre of
//! mass (z_body points down, so a hub above it has z = −h). The "+"
//! numbering is the "x" order turned by 45° about z_body (counter-clockwise
//! seen from above): rotor 1 ahead, then clockwise seen from above. With
//! `spin_mirrored` every spin (and so every yaw reaction) is reversed:
//! rotor 1 counter-clockwise.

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

    /// The other direction.
    fn reversed(self) -> Spin {
        match self {
            Spin::Clockwise => Spin::CounterClockwise,
            Spin::CounterClockwise => Spin::Clockwise,
        }
    }
}

/// Spin of rotors 1–4 of the paper's pattern (`spin_mirrored` false).
pub const SPIN: [Spin; 4] = [
    Spin::Clockwise,
    Spin::CounterClockwise,
    Spin::Clockwise,
    Spin::CounterClockwise,
];

pub use conventions::Layout;

/// Unit direction of rotors 1–4 of `layout` from the centre in the body
/// x–y plane (times the factor that makes it unit: 1/√2 for "x").
fn directions(layout: Layout) -> ([[f64; 2]; 4], f64) {
    match layout {
        Layout::X => (
            [[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]],
            std::f64::consts::FRAC_1_SQRT_2,
        ),
        Layout::Plus => ([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]], 1.0),
    }
}

/// The rotor geometry of one vehicle: hub positions and spins.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorGeometry {
    /// Position of each rotor hub relative to the centre of mass, body FRD \[m\].
    pub positions: [Vector3<f64>; 4],
    /// Spin of each rotor.
    pub spins: [Spin; 4],
}

impl RotorGeometry {
    /// The geometry of `layout` with arm length `l` \[m\], rotor planes
    /// `h` \[m\] above the centre of mass, and the paper's spins or their
    /// mirror image (module table).
    pub fn of(layout: Layout, l: f64, h: f64, spin_mirrored: bool) -> RotorGeometry {
        let (dirs, k) = directions(layout);
        let a = l * k;
        // 0.0 − h: +0.0 for h = +0.0, so that the paper's vehicle has the
        // very bits of a hub in the plane of the centre of mass
        let z = 0.0 - h;
        let spins = if spin_mirrored { SPIN.map(Spin::reversed) } else { SPIN };
        RotorGeometry {
            positions: dirs.map(|[x, y]| Vector3::new(a * x, a * y, z)),
            spins,
        }
    }

    /// Spin signs s_i (+1 clockwise seen from above).
    pub fn spin_signs(&self) -> [f64; 4] {
        self.spins.map(Spin::sign)
    }
}

/// Position of each rotor hub in the body frame \[m\] of the paper's "x"
/// layout for arm length `l` \[m\], hubs in the plane of the centre of mass.
pub fn rotor_positions(l: f64) -> [Vector3<f64>; 4] {
    RotorGeometry::of(Layout::X, l, 0.0, false).positions
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_matches_spec_table() {
        let r = rotor_positions(0.3);
        for p in &r {
            assert!((p.norm() - 0.3).abs() < 1e-15);
            assert_eq!(p.z.to_bits(), 0.0f64.to_bits());
        }
        assert!(r[0].x > 0.0 && r[0].y > 0.0);
        assert!(r[1].x < 0.0 && r[1].y > 0.0);
        assert!(r[2].x < 0.0 && r[2].y < 0.0);
        assert!(r[3].x > 0.0 && r[3].y < 0.0);
        assert_eq!(SPIN.map(Spin::sign), [1.0, -1.0, 1.0, -1.0]);
    }

    /// "+": rotors on the body axes at exactly l (a multiplication by 1.0
    /// and ±0: exact), front, right, rear, left; the hubs h above the
    /// centre of mass (z = −h in FRD); adjacent rotors l√2 apart, as in "x".
    #[test]
    fn plus_positions_arm_lengths_and_height() {
        let (l, h) = (0.3, 0.05);
        let g = RotorGeometry::of(Layout::Plus, l, h, false);
        let expected = [[l, 0.0], [0.0, l], [-l, 0.0], [0.0, -l]];
        for (p, [x, y]) in g.positions.iter().zip(expected) {
            assert_eq!((p.x, p.y, p.z), (x, y, -h));
            assert_eq!(p.xy().norm(), l);
        }
        // adjacent spacing: √2·l to rounding
        let d = (g.positions[0] - g.positions[1]).norm();
        assert!((d - l * 2f64.sqrt()).abs() < 1e-15);
        assert_eq!(g.spin_signs(), [1.0, -1.0, 1.0, -1.0]);
    }

    #[test]
    fn mirrored_spins_reverse_every_rotor() {
        let g = RotorGeometry::of(Layout::X, 0.3, 0.0, true);
        assert_eq!(g.spin_signs(), [-1.0, 1.0, -1.0, 1.0]);
        assert_eq!(g.positions, rotor_positions(0.3));
    }

    #[test]
    fn a_code_that_is_no_layout_is_refused() {
        assert_eq!(Layout::from_code(2), Ok(Layout::Plus));
        let e = Layout::from_code(3).unwrap_err();
        assert!(e.contains("layout = 3"), "{e}");
    }
}
