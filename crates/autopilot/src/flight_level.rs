//! Velocity Control, flight-level part (paper section 3, eq. 8): a P
//! altitude law gives the demanded climb rate, a PID vertical-speed law
//! gives the collective signal u_W, Ω_O = u_W·[1 1 1 1]ᵀ.
//!
//! * Climb rate c = −v_d [m/s], up positive; altitude h \[m\].
//! * Operator's demand: when `climb_rate_ref` ≠ 0 it is the demanded climb
//!   rate (the altitude law is off); when it is 0 the controller holds the
//!   altitude h_hold latched at the sample where the demand became zero (and
//!   at the first sample of the run): c_D = clamp(k_p,h (h_hold − h),
//!   ±`max_climb_rate`). The latch is the paper's "if the demanded value of
//!   vertical speed is equal to zero the altitude controller holds actual
//!   flight level".
//! * Vertical-speed law: u_W = k_p,w e_c + I_w − k_d,w ċ, e_c = c_D − c, ċ
//!   a filtered derivative of the measured climb rate. u_W [rad/s] is the
//!   collective increment before the weighting w_Ω of eq. 6.
//! * Anti-windup: I_w does not advance while the rotors are saturated in the
//!   direction its increment would deepen ([`super::mixer`]).

use super::pid::{Pid, PidGains, PidOutput};
use super::washout::FilteredDerivative;

/// State of the flight-level controller.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct FlightLevel {
    /// The held altitude \[m\] (valid when `holding`).
    pub altitude_hold: f64,
    /// Whether an altitude is held (the operator's climb demand is zero).
    pub holding: bool,
    /// The vertical-speed PID.
    pub vertical_speed: Pid,
    /// Filtered derivative of the climb rate [m/s²].
    pub dc: FilteredDerivative,
}

/// One evaluation of the flight-level controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FlightLevelOutput {
    /// Demanded climb rate c_D [m/s].
    pub climb_demand: f64,
    /// The vertical-speed law: u_W and its integral candidate.
    pub pid: PidOutput,
}

impl FlightLevel {
    /// Latch or release the hold, then evaluate both laws.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn evaluate(
        &mut self,
        altitude: f64,
        climb_rate: f64,
        climb_rate_ref: f64,
        kp_h: f64,
        max_climb_rate: f64,
        gains: &PidGains,
        tau_d: f64,
        h: f64,
    ) -> FlightLevelOutput {
        let climb_demand = if climb_rate_ref != 0.0 {
            self.holding = false;
            climb_rate_ref
        } else {
            if !self.holding {
                self.holding = true;
                self.altitude_hold = altitude;
            }
            (kp_h * (self.altitude_hold - altitude)).clamp(-max_climb_rate, max_climb_rate)
        };
        let rate = self.dc.output(climb_rate, tau_d);
        let error = climb_demand - climb_rate;
        FlightLevelOutput {
            climb_demand,
            pid: self.vertical_speed.evaluate(gains, gains.ki, error, rate, h),
        }
    }

    /// Advance the derivative filter by the step's decay `decay_d` =
    /// e^(−h/τ_d) ([`crate::washout::decay`]) and, if allowed, the integral.
    pub(crate) fn advance(&mut self, out: &FlightLevelOutput, climb_rate: f64, decay_d: f64, allow: bool) {
        if allow {
            self.vertical_speed.integrate(out.pid.integral_increment);
        }
        self.dc.advance_by(climb_rate, decay_d);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::washout::decay;

    fn gains() -> PidGains {
        PidGains {
            kp: 350.0,
            ki: 250.0,
            kd: 0.0,
        }
    }

    /// The hold latches where the climb demand returns to zero, and the P
    /// law drives back to it with the limited climb rate.
    #[test]
    fn altitude_is_latched_where_the_climb_demand_returns_to_zero() {
        let mut fl = FlightLevel::default();
        let o = fl.evaluate(50.0, 0.0, 0.0, 1.2, 3.0, &gains(), 0.05, 0.001);
        assert!(fl.holding && fl.altitude_hold == 50.0 && o.climb_demand == 0.0);
        let o = fl.evaluate(52.0, 2.0, 2.0, 1.2, 3.0, &gains(), 0.05, 0.001);
        assert!(!fl.holding && o.climb_demand == 2.0);
        assert_eq!(o.pid.u, 0.0, "climbing at the demanded rate: no P action");
        let o = fl.evaluate(60.0, 2.0, 0.0, 1.2, 3.0, &gains(), 0.05, 0.001);
        assert!(fl.holding && fl.altitude_hold == 60.0);
        assert_eq!(o.pid.u, 350.0 * (0.0 - 2.0), "brakes the climb");
        let o = fl.evaluate(61.0, 0.0, 0.0, 1.2, 3.0, &gains(), 0.05, 0.001);
        assert_eq!(o.climb_demand, -1.2, "P law back to the held altitude");
        let o = fl.evaluate(70.0, 0.0, 0.0, 1.2, 3.0, &gains(), 0.05, 0.001);
        assert_eq!(o.climb_demand, -3.0, "limited climb rate");
        assert_eq!(fl.altitude_hold, 60.0);
    }

    /// Collective PI on a pure integrator ċ = b u_W − d with the hold loop
    /// closed: the integral converges to d/b (the trim) and the altitude
    /// error to zero.
    #[test]
    fn the_integral_finds_the_trim() {
        let (b, d, h) = (0.0163, 0.3, 0.001);
        let mut fl = FlightLevel::default();
        let (mut alt, mut c) = (50.0, 0.0);
        for _ in 0..30_000 {
            let o = fl.evaluate(alt, c, 0.0, 1.2, 3.0, &gains(), 0.05, h);
            fl.advance(&o, c, decay(h, 0.05), true);
            c += (b * o.pid.u - d) * h;
            alt += c * h;
        }
        // 30 s against a slowest pole near 0.7 rad/s: converged to 1e-6 m
        assert!((alt - 50.0).abs() < 1e-6, "{alt}");
        assert!(
            (fl.vertical_speed.integral - d / b).abs() < 1e-3,
            "{}",
            fl.vertical_speed.integral
        );
    }
}
