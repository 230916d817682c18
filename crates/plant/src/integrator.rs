//! Fixed-step RK4 (docs/ARCHITECTURE.md §2.4): a communication step is split
//! into equal sub-steps no longer than the internal step; the quaternion is
//! renormalised after every sub-step.

use super::dynamics::{PlantDerivative, PlantState};

/// Number of equal sub-steps for a communication step `h` with internal step
/// at most `max_step` \[s\]. A relative slack of 1e-9 keeps h = 10·max_step
/// (with the rounding importers put into h) at exactly 10 sub-steps.
pub(crate) fn substeps(h: f64, max_step: f64) -> usize {
    ((h / max_step) * (1.0 - 1e-9)).ceil().max(1.0) as usize
}

/// The largest internal step \[s\]: `max_step`, and at most τ/2 for a motor
/// time constant `tau` > 0 \[s\]. RK4 on the lag Ω̇ = (Ω_cmd − Ω)/τ is stable
/// for h/τ < 2.785; at h/τ ≤ ½ its relative error per step, (h/τ)⁵/120,
/// is below 3·10⁻⁴. With the defaults (1 ms, τ = 30 ms) this is `max_step`.
pub(crate) fn internal_step(max_step: f64, tau: f64) -> f64 {
    if tau > 0.0 {
        max_step.min(0.5 * tau)
    } else {
        max_step
    }
}

/// One classical RK4 step of length `h` \[s\] of the autonomous system
/// ẋ = f(x) (inputs held); the first `Err` of `f` ends it.
pub(crate) fn rk4_step<E>(
    x0: &PlantState,
    h: f64,
    mut f: impl FnMut(&PlantState) -> Result<PlantDerivative, E>,
) -> Result<PlantState, E> {
    let k1 = f(x0)?;
    let k2 = f(&x0.advanced(&k1, 0.5 * h))?;
    let k3 = f(&x0.advanced(&k2, 0.5 * h))?;
    let k4 = f(&x0.advanced(&k3, h))?;
    Ok(x0
        .advanced(&PlantDerivative::rk4_combination(&[k1, k2, k3, k4]), h)
        .normalized())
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

    #[test]
    fn internal_step_respects_the_motor_lag() {
        assert_eq!(internal_step(1e-3, 0.03), 1e-3);
        assert_eq!(internal_step(1e-3, 0.0), 1e-3);
        assert_eq!(internal_step(1e-3, 1e-3), 5e-4);
    }
}
