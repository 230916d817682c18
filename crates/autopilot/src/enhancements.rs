//! The two enhancements of the paper's section 3.
//!
//! # Enhanced flight level (eqs. 9–14, Fig. 12)
//!
//! A rotor inclined by γ from the vertical lifts T cos γ; holding altitude
//! needs T_F cos γ = T_H (eq. 9) with cos γ = cos Φ cos Θ (eq. 10). With
//! T = C_T Ω² (eq. 11) and Ω_F = Ω_H + ΔΩ (eq. 12) the condition is
//! (Ω_H + ΔΩ)² cos γ = Ω_H² (the paper's eq. 13 drops the square; docs/ARCHITECTURE.md §4),
//! so
//!
//! ΔΩ = (1/√cos γ − 1)·Ω_H  (eq. 14, √cos γ / cos γ = 1/√cos γ).
//!
//! k_γ·ΔΩ is added to the collective u_W, which reaches the rotors through
//! w_Ω (eq. 6): k_γ = 1/w_Ω puts exactly ΔΩ on every rotor. For the
//! quadratic rotor this cancels the lift loss of the inclination exactly
//! (the altitude loop is left with the rest: motor lag, attitude
//! differentials); with the load-map rotors it is the paper's
//! approximation. cos γ is floored at [`COS_GAMMA_FLOOR`] = 0.25
//! (γ ≈ 75.5°, ΔΩ ≤ Ω_H): beyond that the compensation would demand more
//! than the rotors have, and for an inverted vehicle (cos γ ≤ 0) it has no
//! meaning.
//!
//! # Enhanced azimuth (Fig. 14)
//!
//! Rolling and pitching together turns the Euler azimuth without any body
//! yaw rate: ψ̇ = (q sin Φ + r cos Φ)/cos Θ. Holding ψ needs
//! r ≈ −q tan Φ ≈ −Φ·Θ̇, which is −½·d(Φ·Θ)/dt for equal angles (the
//! paper's manoeuvre). The product of pitch and roll has a second effect of
//! the same sign: with T, Q ∝ Ω², simultaneous roll and pitch commands leave
//! a yaw torque ∝ u_Φ·u_Θ on the body (the squares of the four differential
//! speeds do not cancel), the "asymmetric variations of thrust of rotors"
//! of the paper.
//!
//! The yaw law u_Ψ = k_p,ψ e_ψ + I_ψ − k_d,ψ r makes r follow a rate r* if
//! k_d,ψ·r* is added to it (then the rate feedback reads −k_d,ψ (r − r*)).
//! The washout τs/(τs + 1) of Φ·Θ is τ·d(Φ·Θ)/dt below 1/τ, so
//! k_wf·WoF(Φ·Θ) = k_d,ψ·r* = −½ k_d,ψ·d(Φ·Θ)/dt gives
//!
//! k_wf = −k_d,ψ / (2τ).
//!
//! The sign: negative (a positive Φ·Θ rate turns ψ positive, the yaw signal
//! must turn it back). The size of τ: short against the manoeuvre's 1 s
//! ramps, so that the filtered derivative follows d(Φ·Θ)/dt with little lag
//! and vanishes soon after the ramp, and long against the 1 ms sample and
//! the motor lag: τ = 0.1 s, hence k_wf = −300/0.2 = −1500 (rad/s)/rad²
//! with the default k_d,ψ = 300.
//!
//! # The exact rate target (with `enhanced_velocity`, docs/ARCHITECTURE.md §4.7)
//!
//! The washout's r* rests on approximations: small angles (tan Φ ≈ Φ;
//! tan 45° = 1 against 0.785), the body rate q taken as Θ̇ with Φ̇ = Θ̇
//! (equal angles), and the filter's lag τ. The third switch
//! uses the kinematic condition itself: ψ̇ = 0 ⇔ q sin Φ + r cos Φ = 0,
//!
//! r* = −q·tan Φ   (VC-4)
//!
//! from the measured q and Φ, without filter and without tuning
//! (k_d,ψ·r* is added to u_Ψ as the washout's term was, and replaces it).
//! Φ is limited to ±[`KINEMATIC_ROLL_LIMIT`] (the attitude mode's limit of
//! the references) so that the term stays finite near a vertical bank;
//! u_Ψ is clamped to ±`max_yaw_command` after it as before.

use super::washout::Washout;

/// |Φ| the exact rate target (VC-4) uses at most \[rad\]: 80°, the limit of
/// the attitude references (docs/ARCHITECTURE.md §4.1); tan 80° = 5.7.
pub(crate) const KINEMATIC_ROLL_LIMIT: f64 = 80.0 * std::f64::consts::PI / 180.0;

/// The yaw rate that holds the Euler azimuth while the vehicle pitches at
/// the body rate `q` \[rad/s\] with roll `phi` \[rad\]: r* = −q·tan Φ (VC-4)
/// \[rad/s\], from ψ̇ = (q sin Φ + r cos Φ)/cos Θ = 0 (ZYX, §1.2).
pub(crate) fn kinematic_yaw_rate(q: f64, phi: f64) -> f64 {
    -q * phi.clamp(-KINEMATIC_ROLL_LIMIT, KINEMATIC_ROLL_LIMIT).tan()
}

/// Lowest cos γ the inclination compensation uses (γ ≈ 75.5°: ΔΩ ≤ Ω_H).
pub(crate) const COS_GAMMA_FLOOR: f64 = 0.25;

/// cos γ = cos Φ cos Θ (eq. 10); the step takes it from
/// [`crate::trig::EulerTrig::cos_inclination`].
#[cfg(test)]
pub(crate) fn cos_inclination(phi: f64, theta: f64) -> f64 {
    phi.cos() * theta.cos()
}

/// ΔΩ = (1/√cos γ − 1)·Ω_H (eq. 14) [rad/s], cos γ floored at
/// [`COS_GAMMA_FLOOR`].
#[cfg(test)]
pub(crate) fn delta_omega_gamma(phi: f64, theta: f64, omega_hover: f64) -> f64 {
    delta_omega_gamma_of(cos_inclination(phi, theta), omega_hover)
}

/// ΔΩ of eq. 14 [rad/s] from cos γ ([`crate::trig::EulerTrig::cos_inclination`]).
pub(crate) fn delta_omega_gamma_of(cos_gamma: f64, omega_hover: f64) -> f64 {
    let c = cos_gamma.max(COS_GAMMA_FLOOR);
    (1.0 / c.sqrt() - 1.0) * omega_hover
}

/// The azimuth enhancement: k_wf·WoF(Φ·Θ) [rad/s of u_Ψ].
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct AzimuthCoupling {
    /// The washout filter of Φ·Θ \[rad²\].
    pub washout: Washout,
}

impl AzimuthCoupling {
    /// WoF(Φ·Θ) at this sample \[rad²\].
    pub(crate) fn washout_output(&mut self, phi: f64, theta: f64) -> f64 {
        self.washout.output(phi * theta)
    }

    /// Advance the filter over a step of `h` s.
    #[cfg(test)]
    pub(crate) fn advance(&mut self, phi: f64, theta: f64, h: f64, tau: f64) {
        self.washout.advance(phi * theta, h, tau);
    }

    /// The step of `advance` with its decay `a` = e^(−h/τ)
    /// ([`crate::washout::decay`]) computed by the caller.
    pub(crate) fn advance_by(&mut self, phi: f64, theta: f64, a: f64) {
        self.washout.advance_by(phi * theta, a);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_4;

    /// Eq. 14 satisfies the intended eq. 13, (Ω_H + ΔΩ)² cos γ = Ω_H², to
    /// round-off (1e-12 relative), over a range of attitudes.
    #[test]
    fn delta_omega_restores_the_vertical_thrust() {
        let oh = 600.0;
        for (phi, theta) in [(0.0, 0.0), (0.1, -0.2), (FRAC_PI_4, FRAC_PI_4), (-0.6, 0.3), (1.0, 0.0)] {
            let d = delta_omega_gamma(phi, theta, oh);
            let lhs = (oh + d).powi(2) * cos_inclination(phi, theta);
            assert!((lhs - oh * oh).abs() < 1e-12 * oh * oh, "{phi} {theta}: {lhs}");
        }
    }

    /// r* of VC-4 makes the Euler azimuth rate ψ̇ = (q sin Φ + r cos Φ)/cos Θ
    /// (the ZYX kinematics, written out here independently of the law)
    /// vanish, to round-off (1e-15 of |q|), over attitudes within the limit;
    /// beyond it the roll is taken at the limit.
    #[test]
    fn kinematic_rate_target_holds_the_azimuth() {
        for (q, phi, theta) in [(0.7, 0.5, 0.3), (-1.2, -1.0, 0.8), (0.3, 0.0, 1.2), (2.0, 1.3, -0.4)] {
            let r = kinematic_yaw_rate(q, phi);
            let psi_dot = (q * phi.sin() + r * phi.cos()) / f64::cos(theta);
            assert!(psi_dot.abs() < 1e-15 * q.abs() / theta.cos(), "{q} {phi}: {psi_dot}");
        }
        let limit = KINEMATIC_ROLL_LIMIT;
        assert_eq!(kinematic_yaw_rate(1.0, 1.5), -limit.tan());
        assert_eq!(kinematic_yaw_rate(1.0, -3.0), limit.tan());
        assert!(kinematic_yaw_rate(1.0, std::f64::consts::FRAC_PI_2).is_finite());
    }

    /// The paper's manoeuvre: Φ = Θ = 45° → cos γ = ½ (γ = 60°), thrust
    /// doubles: Ω_F = √2·Ω_H.
    #[test]
    fn forty_five_forty_five_doubles_the_thrust() {
        let d = delta_omega_gamma(FRAC_PI_4, FRAC_PI_4, 600.0);
        assert!((cos_inclination(FRAC_PI_4, FRAC_PI_4) - 0.5).abs() < 1e-15);
        assert!((600.0 + d - 600.0 * 2f64.sqrt()).abs() < 1e-9, "{d}");
        assert_eq!(delta_omega_gamma(0.0, 0.0, 600.0), 0.0);
    }

    #[test]
    fn the_compensation_is_bounded() {
        assert_eq!(delta_omega_gamma(1.5, 1.5, 600.0), 600.0);
        assert_eq!(delta_omega_gamma(3.0, 0.0, 600.0), 600.0, "inverted: floored");
    }

    /// The washout of Φ·Θ over a ramp of both angles approaches τ·d(Φ·Θ)/dt,
    /// so k_wf·WoF approaches −½·k_d,ψ·d(ΦΘ)/dt with the default k_wf.
    #[test]
    fn the_coupling_is_a_filtered_derivative_of_the_product() {
        let (tau, h) = (0.1f64, 0.001f64);
        let mut c = AzimuthCoupling::default();
        // Φ = Θ = a·t: d(ΦΘ)/dt = 2a²t; sample at t = 1 s after a 1 s ramp.
        let a = FRAC_PI_4;
        let mut y = 0.0;
        for k in 0..=1000 {
            let t = k as f64 * h;
            y = c.washout_output(a * t, a * t);
            c.advance(a * t, a * t, h, tau);
        }
        // WoF of a parabola c t² (c = a²): τ·2c(t − τ) + O(e^(−t/τ)) + hold lag
        let expected = tau * 2.0 * a * a * (1.0 - tau);
        // tolerance: e^(−10) transient and the half-step hold lag (2c·τ·h/2)
        assert!((y - expected).abs() < 2e-3, "{y} vs {expected}");
        assert!(y > 0.0, "positive while Φ·Θ grows: k_wf < 0 yaws back");
    }
}
