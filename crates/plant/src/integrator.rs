//! Fixed-step RK4 (docs/ARCHITECTURE.md §2): a communication step is split into equal
//! sub-steps no longer than `max_step`; the quaternion is renormalised after
//! every sub-step.

use nalgebra::Quaternion;

use super::rigid_body::{RigidBodyDerivative, RigidBodyState};

/// Number of equal sub-steps for a communication step `h` with internal step
/// at most `max_step` [s]. A relative slack of 1e-9 keeps h = 10·max_step
/// (with the rounding importers put into h) at exactly 10 sub-steps.
pub fn substeps(h: f64, max_step: f64) -> usize {
    ((h / max_step) * (1.0 - 1e-9)).ceil().max(1.0) as usize
}

/// One classical RK4 step of length `h` [s]. `f(state, s)` is the
/// derivative at time `s` ∈ {0, h/2, h} into the step.
pub fn rk4_step(
    s0: &RigidBodyState,
    h: f64,
    mut f: impl FnMut(&RigidBodyState, f64) -> RigidBodyDerivative,
) -> RigidBodyState {
    let k1 = f(s0, 0.0);
    let k2 = f(&s0.advanced(&k1, 0.5 * h), 0.5 * h);
    let k3 = f(&s0.advanced(&k2, 0.5 * h), 0.5 * h);
    let k4 = f(&s0.advanced(&k3, h), h);
    let mut s1 = s0.advanced(&RigidBodyDerivative::rk4_combination(&[k1, k2, k3, k4]), h);
    let n = s1.attitude.norm();
    s1.attitude = Quaternion::from(s1.attitude.coords / n);
    s1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn substep_count() {
        assert_eq!(substeps(0.001, 0.001), 1);
        assert_eq!(substeps(0.01, 0.001), 10);
        assert_eq!(substeps(0.01f64.next_down(), 0.001), 10);
        assert_eq!(substeps(0.0105, 0.001), 11);
        assert_eq!(substeps(1e-6, 0.001), 1);
    }
}
