//! The PID law shared by every loop of the autopilot (paper section 3: PD for
//! roll and pitch, PID for yaw, velocities and vertical speed).
//!
//! u = k_p·e + I − k_d·ẏ, with e = reference − measurement, I the integral
//! state and ẏ the rate of the *measured* variable (a gyro rate for the
//! attitude loops, a filtered derivative for the velocity loops). Taking the
//! derivative of the measurement rather than of the error is the classical
//! choice for a reference that steps (no derivative kick); it equals −k_d·ė
//! whenever the reference is constant.
//!
//! The integral is advanced separately, after the mixer has decided whether
//! the step's increment may be taken (conditional integration, the
//! anti-windup of [`super::mixer`]): I ← I + k_i·e·h with the actual sample
//! time h (exact for the input held over the step).

/// Gains of one loop. Units depend on the loop (see [`AutopilotParams`](crate::AutopilotParams)).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PidGains {
    /// Proportional gain k_p.
    pub kp: f64,
    /// Integral gain k_i (per second).
    pub ki: f64,
    /// Derivative gain k_d (seconds).
    pub kd: f64,
}

/// The state of one PID loop: its integral.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct Pid {
    /// Integral term I (unit of the loop's output).
    pub integral: f64,
}

/// One evaluation of a PID law, split in its terms.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PidOutput {
    /// k_p·e + I − k_d·ẏ (unit of the loop's output).
    pub u: f64,
    /// The increment the integral would take over this step, k_i·e·h.
    pub integral_increment: f64,
}

impl Pid {
    /// u = k_p·e + I − k_d·rate, and the integral's candidate increment for a
    /// step of `h` s. `ki` may differ from `gains.ki` (the adaptive law of
    /// the velocity loops); the candidate is taken or not by
    /// [`Pid::integrate`].
    pub(crate) fn evaluate(&self, gains: &PidGains, ki: f64, error: f64, rate: f64, h: f64) -> PidOutput {
        PidOutput {
            u: gains.kp * error + self.integral - gains.kd * rate,
            integral_increment: ki * error * h,
        }
    }

    /// Take the increment (anti-windup decided by the caller).
    pub(crate) fn integrate(&mut self, increment: f64) {
        self.integral += increment;
    }
}

/// Anti-windup by conditional integration for an output limited to
/// [−limit, limit]: the increment is refused when the unlimited output is
/// beyond the limit and the increment would push it further out.
pub(crate) fn increment_allowed_by_limit(unlimited: f64, limit: f64, increment: f64) -> bool {
    !((unlimited > limit && increment > 0.0) || (unlimited < -limit && increment < 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Closed-loop step responses of the three laws against the analytic
    /// solutions for a double integrator ÿ = u (PD) and an integrator
    /// ẏ = u (PI), integrated with steps of 1e-4 s.
    #[test]
    fn pd_on_a_double_integrator_is_a_second_order_system() {
        // ÿ = kp (1 − y) − kd ẏ: ω_n = √kp, ζ = kd/(2ω_n) = 1 (critically damped)
        // y(t) = 1 − (1 + ω_n t) e^(−ω_n t).
        let g = PidGains {
            kp: 16.0,
            ki: 0.0,
            kd: 8.0,
        };
        let pid = Pid::default();
        let (mut y, mut v, h) = (0.0f64, 0.0f64, 1e-4);
        for k in 1..=20_000 {
            let o = pid.evaluate(&g, g.ki, 1.0 - y, v, h);
            // semi-implicit Euler of the plant: O(h) error
            v += o.u * h;
            y += v * h;
            let t = k as f64 * h;
            let exact = 1.0 - (1.0 + 4.0 * t) * (-4.0 * t).exp();
            // tolerance: the first-order integration error of the plant,
            // of order ω_n·h = 4e-4 relative to the unit step
            assert!((y - exact).abs() < 1e-3, "t = {t}: {y} vs {exact}");
        }
    }

    #[test]
    fn pi_on_an_integrator_removes_a_constant_disturbance() {
        // ẏ = u + d, PI: the integral converges to −d, y to the reference.
        let g = PidGains {
            kp: 5.0,
            ki: 4.0,
            kd: 0.0,
        };
        let mut pid = Pid::default();
        let (mut y, d, h) = (0.0f64, -0.7, 1e-3);
        for _ in 0..20_000 {
            let o = pid.evaluate(&g, g.ki, 1.0 - y, 0.0, h);
            pid.integrate(o.integral_increment);
            y += (o.u + d) * h;
        }
        // 20 s at a slowest closed-loop pole of ≈ 1 rad/s: e^-20 of the error left
        assert!((y - 1.0).abs() < 1e-6, "{y}");
        assert!((pid.integral + d).abs() < 1e-6, "{}", pid.integral);
    }

    #[test]
    fn the_terms_are_those_of_the_law() {
        let g = PidGains {
            kp: 2.0,
            ki: 3.0,
            kd: 0.5,
        };
        let pid = Pid { integral: 0.25 };
        let o = pid.evaluate(&g, 1.5, 0.4, -2.0, 0.01);
        assert_eq!(o.u, 2.0 * 0.4 + 0.25 + 0.5 * 2.0);
        assert_eq!(o.integral_increment, 1.5 * 0.4 * 0.01);
    }

    #[test]
    fn conditional_integration_only_refuses_winding_further() {
        assert!(increment_allowed_by_limit(0.5, 1.0, 1.0));
        assert!(!increment_allowed_by_limit(1.5, 1.0, 0.1));
        assert!(increment_allowed_by_limit(1.5, 1.0, -0.1));
        assert!(!increment_allowed_by_limit(-1.5, 1.0, -0.1));
        assert!(increment_allowed_by_limit(-1.5, 1.0, 0.1));
    }
}
