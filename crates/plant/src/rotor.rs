//! Transfer of a rotor's loads to the body frame (docs/ARCHITECTURE.md §2.2).
//!
//! A rotor model ([`crate::rotor_models`]) returns the six loads in the frame aligned with the rotor's
//! in-plane inflow, for a rotor of the reference spin (clockwise seen from
//! above). [`ToBody::to_body`] rotates them into the body frame and
//! mirrors them for a counter-clockwise rotor.

use nalgebra::Vector3;
pub use rotor_aero::RotorLoads;

use super::geometry::Spin;
use super::inflow::RotorInflow;

/// Transfer of a rotor's loads to the body frame.
pub trait ToBody {
    /// Force \[N\] and moment about the rotor hub [N·m] in the body frame for a
    /// rotor of spin `spin` seeing `inflow`. With `six_components` false the
    /// paper's four loads are kept (T, H, Q, M_r).
    fn to_body(&self, inflow: &RotorInflow, spin: Spin, six_components: bool) -> (Vector3<f64>, Vector3<f64>);
}

impl ToBody for RotorLoads {
    fn to_body(&self, inflow: &RotorInflow, spin: Spin, six_components: bool) -> (Vector3<f64>, Vector3<f64>) {
        let s = spin.sign();
        let [cx, cy] = inflow.direction;
        let x_w = Vector3::new(cx, cy, 0.0);
        let y_w = Vector3::new(-cy, cx, 0.0);
        let (side, pitch) = if six_components {
            (self.side_force, self.pitch_moment)
        } else {
            (0.0, 0.0)
        };
        let force = Vector3::new(0.0, 0.0, -self.thrust) - x_w * self.h_force + y_w * (s * side);
        let moment = Vector3::new(0.0, 0.0, -s * self.torque) + x_w * (s * self.roll_moment) + y_w * pitch;
        (force, moment)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inflow(dir: [f64; 2]) -> RotorInflow {
        RotorInflow {
            axial: 0.0,
            in_plane: 5.0,
            direction: dir,
        }
    }

    #[test]
    fn thrust_is_up_and_torque_reaction_follows_spin() {
        let l = RotorLoads {
            thrust: 10.0,
            torque: 0.2,
            ..Default::default()
        };
        let (f, m) = l.to_body(&inflow([1.0, 0.0]), Spin::Clockwise, false);
        assert_eq!(f, Vector3::new(0.0, 0.0, -10.0));
        assert_eq!(m, Vector3::new(0.0, 0.0, -0.2));
        let (_, m) = l.to_body(&inflow([1.0, 0.0]), Spin::CounterClockwise, false);
        assert_eq!(m.z, 0.2);
    }

    #[test]
    fn h_force_opposes_motion_and_roll_moment_points_to_retreating_side() {
        let l = RotorLoads {
            h_force: 1.0,
            roll_moment: 0.1,
            ..Default::default()
        };
        // Moving east (direction +y_body).
        let (f, m) = l.to_body(&inflow([0.0, 1.0]), Spin::Clockwise, false);
        assert!((f - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-15);
        // Clockwise seen from above, moving along x_w: the advancing blade is
        // on the left (−y_w), so the disk rolls right about x_w.
        assert!((m - Vector3::new(0.0, 0.1, 0.0)).norm() < 1e-15);
        let (_, m) = l.to_body(&inflow([0.0, 1.0]), Spin::CounterClockwise, false);
        assert!((m - Vector3::new(0.0, -0.1, 0.0)).norm() < 1e-15);
    }

    #[test]
    fn four_component_mode_drops_side_force_and_pitch_moment() {
        let l = RotorLoads {
            side_force: 1.0,
            pitch_moment: 0.1,
            ..Default::default()
        };
        let (f, m) = l.to_body(&inflow([1.0, 0.0]), Spin::Clockwise, false);
        assert_eq!((f.norm(), m.norm()), (0.0, 0.0));
        let (f, m) = l.to_body(&inflow([1.0, 0.0]), Spin::CounterClockwise, true);
        assert_eq!(f, Vector3::new(0.0, -1.0, 0.0));
        assert_eq!(m, Vector3::new(0.0, 0.1, 0.0));
    }
}
