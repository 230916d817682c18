//! Attitude Control (paper section 3): roll and pitch PD, yaw PID.
//!
//! * u_Φ = k_p,φ (Φ_D − Φ) − k_d,φ p and u_Θ = k_p,θ (Θ_D − Θ) − k_d,θ q
//!   [rad/s]: the paper's identical PD laws, their D terms on the gyro
//!   rates p, q (body axes). Near level flight p ≈ Φ̇ and q ≈ Θ̇; using the
//!   body rates is what a strapdown autopilot measures directly, and gives
//!   damping without differentiating a sampled angle.
//! * u_Ψ = clamp(k_p,ψ e_ψ + I_ψ − k_d,ψ r + c_wf, ±`max_yaw_command`) with
//!   e_ψ = wrap(ψ_ref − ψ) in (−π, π] (the shorter way round), r the body
//!   yaw rate and c_wf the enhanced-azimuth signal k_wf·WoF(Φ·Θ) (0 when the
//!   switch is off, [`super::enhancements`]). The integral uses the same
//!   adaptive coefficient as the velocity loops, k_i,eff = k_i/(1 + (e/e_a)²)
//!   with e_a = `ki_psi_error_scale`: full integral action on the small,
//!   persistent errors a torque disturbance leaves (a rotor running fast),
//!   little while a large azimuth step is flown, so that the step does not
//!   charge the integral into an overshoot.
//! * Anti-windup of I_ψ: no increment while u_Ψ is at its limit and the
//!   increment pushes further out, nor while the rotors are saturated in
//!   the direction it would deepen.

use super::pid::{increment_allowed_by_limit, Pid, PidGains, PidOutput};
use super::velocity_control::adaptive_ki;

pub(crate) use conventions::wrap_angle as wrap_pi;

/// PD law of roll or pitch: k_p (reference − angle) − k_d rate [rad/s].
pub(crate) fn pd(gains: &PidGains, reference: f64, angle: f64, rate: f64) -> f64 {
    gains.kp * (reference - angle) - gains.kd * rate
}

/// The yaw controller's state.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct YawControl {
    /// The yaw PID.
    pub pid: Pid,
}

/// One evaluation of the yaw law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct YawOutput {
    /// u_Ψ after the limit [rad/s].
    pub u: f64,
    /// The law before the limit, with its integral candidate.
    pub unlimited: PidOutput,
}

impl YawControl {
    /// u_Ψ for this sample; `coupling` is the enhanced-azimuth term,
    /// `error_scale` e_a of the integral's adaptive coefficient.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn evaluate(
        &self,
        gains: &PidGains,
        psi_ref: f64,
        psi: f64,
        r: f64,
        coupling: f64,
        limit: f64,
        error_scale: f64,
        h: f64,
    ) -> YawOutput {
        let e = wrap_pi(psi_ref - psi);
        let ki = adaptive_ki(gains.ki, e, error_scale);
        let mut o = self.pid.evaluate(gains, ki, e, r, h);
        o.u += coupling;
        YawOutput {
            u: o.u.clamp(-limit, limit),
            unlimited: o,
        }
    }

    /// Take the integral's increment if neither the limit nor the rotors
    /// forbid it.
    pub(crate) fn advance(&mut self, o: &YawOutput, limit: f64, rotors_allow: bool) {
        let inc = o.unlimited.integral_increment;
        if rotors_allow && increment_allowed_by_limit(o.unlimited.u, limit, inc) {
            self.pid.integrate(inc);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn wrap_is_to_the_half_open_interval() {
        assert_eq!(wrap_pi(PI), PI);
        assert_eq!(wrap_pi(-PI), PI);
        assert!((wrap_pi(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
        assert!((wrap_pi(-3.0 * PI / 2.0) - PI / 2.0).abs() < 1e-15);
        assert_eq!(wrap_pi(0.25), 0.25);
        assert!((wrap_pi(7.0 * PI + 0.1) - (-PI + 0.1)).abs() < 1e-12);
    }

    /// The yaw error goes the shorter way across ±π.
    #[test]
    fn yaw_error_crosses_pi_the_short_way() {
        let g = PidGains {
            kp: 1.0,
            ki: 0.0,
            kd: 0.0,
        };
        let y = YawControl::default();
        let o = y.evaluate(&g, 3.0, -3.0, 0.0, 0.0, 100.0, 1.0, 0.001);
        assert!((o.u - (6.0 - 2.0 * PI)).abs() < 1e-12, "{}", o.u);
    }

    /// PD step response on the linearised roll axis φ̈ = b u_Φ: the closed
    /// loop is φ̈ + b k_d φ̇ + b k_p φ = b k_p φ_D, a second-order system
    /// with ω_n² = b k_p, 2ζω_n = b k_d; checked against its analytic
    /// solution (underdamped) with semi-implicit Euler at 1e-5 s.
    #[test]
    fn roll_pd_step_response_is_the_second_order_solution() {
        let g = PidGains {
            kp: 350.0,
            ki: 0.0,
            kd: 100.0,
        };
        let b = 0.0881;
        let wn = (b * g.kp).sqrt();
        let zeta = b * g.kd / (2.0 * wn);
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        let (mut phi, mut p, h) = (0.0f64, 0.0f64, 1e-5);
        let mut max_err = 0.0f64;
        for k in 1..=400_000 {
            p += b * pd(&g, 0.1, phi, p) * h;
            phi += p * h;
            let t = k as f64 * h;
            let exact = 0.1 * (1.0 - (-zeta * wn * t).exp() * ((wd * t).cos() + zeta * wn / wd * (wd * t).sin()));
            max_err = max_err.max((phi - exact).abs());
        }
        // first-order integration error: of order ω_n·h·|φ_D| ≈ 6e-6 rad
        assert!(max_err < 2e-5, "{max_err}");
        // after 4 s the transient is down to e^(−ζω_n·4 s)/√(1 − ζ²) ≈ 4e-8 of the step
        assert!(
            (phi - 0.1).abs() < 0.1 * 1e-6,
            "no steady-state error without disturbance: {phi}"
        );
    }

    #[test]
    fn yaw_limit_and_anti_windup() {
        let g = PidGains {
            kp: 800.0,
            ki: 100.0,
            kd: 400.0,
        };
        let mut y = YawControl::default();
        let o = y.evaluate(&g, 1.5, 0.0, 0.0, 0.0, 500.0, 1e9, 0.001);
        assert_eq!(o.u, 500.0);
        y.advance(&o, 500.0, true);
        assert_eq!(y.pid.integral, 0.0, "at the limit: frozen");
        let o = y.evaluate(&g, 0.1, 0.0, 0.0, -30.0, 500.0, 1e9, 0.001);
        assert_eq!(o.u, 80.0 - 30.0, "the coupling adds to the yaw signal");
        y.advance(&o, 500.0, true);
        assert!((y.pid.integral - 100.0 * 0.1 * 0.001).abs() < 1e-15);
        y.advance(&o, 500.0, false);
        assert!(
            (y.pid.integral - 100.0 * 0.1 * 0.001).abs() < 1e-15,
            "rotors saturated: frozen"
        );
    }
}
