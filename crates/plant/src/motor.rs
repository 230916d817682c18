//! First-order motor lag (docs/ARCHITECTURE.md §2.4).
//!
//! τ Ω̇ = clamp(Ω_cmd) − Ω with the command clamped to [0, omega_max] and
//! held over a communication step. For τ > 0 the rotor speeds are states of
//! the plant's derivative ([`crate::dynamics`]) and integrated by RK4 with
//! the rigid body; the internal step is then kept at or below τ/2
//! ([`crate::integrator::internal_step`]), inside RK4's stability limit
//! (h/τ < 2.785) for this linear lag. τ = 0 is an ideal motor: Ω = clamp(Ω_cmd),
//! algebraic, not integrated.

/// Clamp a rotor-speed command to [0, omega_max] [rad/s].
pub(crate) fn clamp_command(cmd: f64, omega_max: f64) -> f64 {
    cmd.clamp(0.0, omega_max)
}

/// Ω̇_i = (target_i − Ω_i)/τ [rad/s²] for speeds `omega` [rad/s], clamped
/// commands `target` [rad/s] and time constant `tau` > 0 \[s\].
pub(crate) fn lag_rates(omega: &[f64; 4], target: &[f64; 4], tau: f64) -> [f64; 4] {
    std::array::from_fn(|i| (target[i] - omega[i]) / tau)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lag_pulls_towards_the_clamped_command() {
        let r = lag_rates(&[100.0, 200.0, 300.0, 400.0], &[300.0; 4], 0.05);
        assert_eq!(r, [4000.0, 2000.0, 0.0, -2000.0]);
        assert_eq!(clamp_command(-5.0, 10.0), 0.0);
        assert_eq!(clamp_command(50.0, 10.0), 10.0);
    }
}
