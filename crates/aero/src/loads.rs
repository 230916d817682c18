//! The six loads of one rotor, in the frame aligned with its in-plane
//! inflow: what every rotor model of this crate (blade element, load map)
//! returns, and what the plant transfers to the body frame
//! (`quadrotor_plant::rotor::ToBody`). Frames and signs:
//! docs/ARCHITECTURE.md §2.

/// The six rotor loads in the inflow-aligned frame (x_w along the hub's
/// in-plane motion through the air, z_w = z_body down, y_w = z_w × x_w),
/// for a clockwise rotor.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RotorLoads {
    /// Thrust T \[N\], along −z_body.
    pub thrust: f64,
    /// In-plane drag H \[N\], along −x_w (with the in-plane relative wind).
    pub h_force: f64,
    /// Side force Y \[N\], along +y_w for a clockwise rotor.
    pub side_force: f64,
    /// Shaft torque Q [N·m] resisting the rotation; its reaction on the body
    /// is −s·Q about z_body (s = +1 clockwise).
    pub torque: f64,
    /// Rolling moment M_r [N·m] about x_w, towards the retreating blade
    /// (+x_w for a clockwise rotor, whose retreating side is +y_w).
    pub roll_moment: f64,
    /// Pitching moment M_p [N·m] about y_w (unchanged by mirroring).
    pub pitch_moment: f64,
}
