//! Velocity Control, horizontal part (paper section 3): longitudinal and
//! lateral PID laws on the heading-frame velocities with an adaptive integral
//! coefficient, producing the demanded pitch and roll Γ_D = (Φ_D, Θ_D).
//!
//! * Heading frame: the NED velocity rotated by −ψ about the vertical,
//!   u_h = v_n cos ψ + v_e sin ψ (forward), v_h = −v_n sin ψ + v_e cos ψ
//!   (right) [m/s].
//! * Laws: a_u = k_p e_u + I_u − k_d u̇_h and a_v = k_p e_v + I_v − k_d v̇_h
//!   \[rad\], e = reference − measurement, the rates filtered derivatives of
//!   the measured velocities. Accelerating forward needs the nose down, so
//!   Θ_D = −a_u; accelerating right needs a right roll, Φ_D = +a_v
//!   (docs/ARCHITECTURE.md §4: to fly forward θ_D < 0).
//! * **Adaptive integral coefficient**: k_i,eff = k_i / (1 + (e/e_a)²),
//!   e_a = `ki_velocity_error_scale`. The integral acts fully near the demand
//!   (where it removes drag and wind offsets) and fades for large errors, so
//!   that a large velocity step, flown at the tilt limit for a second or
//!   more, does not charge the integral into an overshoot.
//! * **Anti-windup**: the demands are limited to ±`max_tilt` each; an
//!   integral does not advance while its demand is at the limit and the
//!   error pushes further out, nor while the rotors are saturated in the
//!   direction that its increment would deepen (see [`super::mixer`]): the
//!   attitude then cannot follow the demand.

use super::pid::{increment_allowed_by_limit, Pid, PidGains, PidOutput};
use super::washout::FilteredDerivative;

/// (u_h, v_h): the NED horizontal velocity in the heading frame [m/s].
#[cfg(test)]
pub(crate) fn heading_frame(v_n: f64, v_e: f64, psi: f64) -> (f64, f64) {
    heading_frame_of(v_n, v_e, psi.sin_cos())
}

/// (u_h, v_h) [m/s] from (sin ψ, cos ψ) ([`crate::trig::EulerTrig::psi`]).
pub(crate) fn heading_frame_of(v_n: f64, v_e: f64, (s, c): (f64, f64)) -> (f64, f64) {
    (v_n * c + v_e * s, -v_n * s + v_e * c)
}

/// The adaptive integral coefficient k_i / (1 + (e/e_a)²).
pub(crate) fn adaptive_ki(ki: f64, error: f64, error_scale: f64) -> f64 {
    let r = error / error_scale;
    ki / (1.0 + r * r)
}

/// State of the horizontal velocity controllers.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct VelocityControl {
    /// Longitudinal PID (output: forward tilt demand a_u \[rad\]).
    pub longitudinal: Pid,
    /// Lateral PID (output: right tilt demand a_v \[rad\]).
    pub lateral: Pid,
    /// Filtered derivative of u_h [m/s²].
    pub du: FilteredDerivative,
    /// Filtered derivative of v_h [m/s²].
    pub dv: FilteredDerivative,
}

/// One evaluation of the velocity controllers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct VelocityDemand {
    /// Φ_D, limited \[rad\].
    pub phi: f64,
    /// Θ_D, limited \[rad\].
    pub theta: f64,
    /// Longitudinal law before the limit, and its integral candidate.
    pub longitudinal: PidOutput,
    /// Lateral law before the limit, and its integral candidate.
    pub lateral: PidOutput,
}

/// Inputs of one evaluation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct VelocityInputs {
    /// Measured heading-frame velocities [m/s].
    pub u_h: f64,
    /// See `u_h`.
    pub v_h: f64,
    /// Demanded heading-frame velocities [m/s].
    pub u_ref: f64,
    /// See `u_ref`.
    pub v_ref: f64,
}

impl VelocityControl {
    /// Γ_D for this sample (the integrals are advanced by
    /// [`VelocityControl::advance`]).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn evaluate(
        &mut self,
        x: &VelocityInputs,
        gu: &PidGains,
        gv: &PidGains,
        error_scale: f64,
        tau_d: f64,
        max_tilt: f64,
        h: f64,
    ) -> VelocityDemand {
        let (eu, ev) = (x.u_ref - x.u_h, x.v_ref - x.v_h);
        let du = self.du.output(x.u_h, tau_d);
        let dv = self.dv.output(x.v_h, tau_d);
        let lon = self
            .longitudinal
            .evaluate(gu, adaptive_ki(gu.ki, eu, error_scale), eu, du, h);
        let lat = self
            .lateral
            .evaluate(gv, adaptive_ki(gv.ki, ev, error_scale), ev, dv, h);
        VelocityDemand {
            phi: lat.u.clamp(-max_tilt, max_tilt),
            theta: (-lon.u).clamp(-max_tilt, max_tilt),
            longitudinal: lon,
            lateral: lat,
        }
    }

    /// Advance the filters and, where allowed, the integrals. `decay_d` is
    /// the step's e^(−h/τ_d) ([`crate::washout::decay`]). `rotors_allow`
    /// says whether the rotor saturation lets each integral (longitudinal,
    /// lateral) take its increment.
    pub(crate) fn advance(
        &mut self,
        x: &VelocityInputs,
        d: &VelocityDemand,
        max_tilt: f64,
        decay_d: f64,
        rotors_allow: (bool, bool),
    ) {
        let lon = d.longitudinal;
        let lat = d.lateral;
        if rotors_allow.0 && increment_allowed_by_limit(lon.u, max_tilt, lon.integral_increment) {
            self.longitudinal.integrate(lon.integral_increment);
        }
        if rotors_allow.1 && increment_allowed_by_limit(lat.u, max_tilt, lat.integral_increment) {
            self.lateral.integrate(lat.integral_increment);
        }
        self.du.advance_by(x.u_h, decay_d);
        self.dv.advance_by(x.v_h, decay_d);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::washout::decay;

    #[test]
    fn heading_frame_rotation() {
        // flying north-east at heading 45°: all forward
        let (u, v) = heading_frame(1.0, 1.0, std::f64::consts::FRAC_PI_4);
        assert!((u - 2f64.sqrt()).abs() < 1e-15 && v.abs() < 1e-15);
        // heading east, moving south: to the right
        let (u, v) = heading_frame(-1.0, 0.0, std::f64::consts::FRAC_PI_2);
        assert!(u.abs() < 1e-15 && (v - 1.0).abs() < 1e-15);
    }

    #[test]
    fn adaptive_law_halves_at_the_scale_and_is_full_at_zero() {
        assert_eq!(adaptive_ki(0.2, 0.0, 1.0), 0.2);
        assert_eq!(adaptive_ki(0.2, 1.0, 1.0), 0.1);
        assert_eq!(adaptive_ki(0.2, -2.0, 1.0), 0.2 / 5.0);
    }

    fn gains() -> PidGains {
        PidGains {
            kp: 0.15,
            ki: 0.05,
            kd: 0.0,
        }
    }

    /// Forward demand → nose down, right demand → right roll, each limited.
    #[test]
    fn signs_and_limits() {
        let mut vc = VelocityControl::default();
        let x = VelocityInputs {
            u_h: 0.0,
            v_h: 0.0,
            u_ref: 1.0,
            v_ref: -1.0,
        };
        let d = vc.evaluate(&x, &gains(), &gains(), 1.0, 0.05, 0.5, 0.001);
        assert_eq!(d.theta, -0.15);
        assert_eq!(d.phi, -0.15);
        let x = VelocityInputs { u_ref: 10.0, ..x };
        let d = vc.evaluate(&x, &gains(), &gains(), 1.0, 0.05, 0.5, 0.001);
        assert_eq!(d.theta, -0.5, "limited to max_tilt");
    }

    /// At the tilt limit the integral does not wind further; off the limit it
    /// integrates k_i,eff·e·h.
    #[test]
    fn anti_windup_at_the_tilt_limit() {
        let mut vc = VelocityControl::default();
        let big = VelocityInputs {
            u_h: 0.0,
            v_h: 0.0,
            u_ref: 10.0,
            v_ref: 0.1,
        };
        for _ in 0..1000 {
            let d = vc.evaluate(&big, &gains(), &gains(), 1.0, 0.05, 0.5, 0.001);
            vc.advance(&big, &d, 0.5, decay(0.001, 0.05), (true, true));
        }
        assert_eq!(vc.longitudinal.integral, 0.0, "saturated: frozen");
        let expected = 1000.0 * adaptive_ki(0.05, 0.1, 1.0) * 0.1 * 0.001;
        // tolerance: round-off of 1000 additions
        assert!((vc.lateral.integral - expected).abs() < 1e-12 * expected);
        let d = vc.evaluate(&big, &gains(), &gains(), 1.0, 0.05, 0.5, 0.001);
        vc.advance(&big, &d, 0.5, decay(0.001, 0.05), (false, false));
        assert!(
            (vc.lateral.integral - expected).abs() < 1e-12 * expected,
            "rotors saturated: frozen"
        );
    }
}
