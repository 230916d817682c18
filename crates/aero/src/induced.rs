//! Momentum side of the induced-velocity problem: Glauert's forward-flight
//! formula, with an empirical extension through the vortex-ring and
//! windmill-brake states (docs/ARCHITECTURE.md §3).
//!
//! Glauert: T = 2ρA·v₀·√(V_ip² + (V_ax + v₀)²), with v₀ the mean induced
//! velocity (positive down through the disk for positive thrust) and V_ax the
//! axial inflow (positive climbing). In a descent (V_ax and v₀ of opposite
//! sign) the formula has no physical root between hover and the windmill
//! brake state (the vortex-ring and turbulent-wake states), and its mass flow
//! √(…) vanishes at ideal autorotation, V_ax + v₀ = 0.
//!
//! The model used here keeps Glauert's form and adds a turbulent-mixing term
//! to the mass-flow velocity, active only in descent:
//!
//! T = 2ρA·v₀·√(V_ip² + (V_ax + v₀)² + c(z)·v₀²),  z = V_ax / v₀,
//! c(z) = C₀·z² / (z² + Z₀²) for z < 0, c = 0 otherwise,
//!
//! with C₀ = 0.25 and Z₀ = 1. Properties (tested):
//! * climb and hover (z ≥ 0) are exactly Glauert;
//! * deep descent (z → −∞) tends to the windmill-brake momentum solution;
//! * in pure axial descent the induced velocity rises from v_h at hover to a
//!   peak of ≈ 1.7 v_h near V_ax = −1.5 v_h and reaches ideal autorotation
//!   at V_ax ≈ −1.7 v_h, the shape of the measured vortex-ring data
//!   (Castles & Gray, Washizu; Leishman, *Principles of Helicopter
//!   Aerodynamics*, Fig. 2.17), with v₀ finite everywhere;
//! * the thrust T(v₀) it implies is odd in (V_ax, v₀, T) and **strictly
//!   increasing in v₀**, so the coupled blade-element problem has a unique
//!   bracketed root on the momentum side (C₀ ≥ 1/8 is what makes it
//!   monotone at ideal autorotation).

/// Strength C₀ of the turbulent-mixing term.
pub(crate) const MIXING_STRENGTH: f64 = 0.25;
/// Width Z₀ of its onset in z = V_ax/v₀.
pub(crate) const MIXING_ONSET: f64 = 1.0;

/// Mixing coefficient c(z) and its derivative dc/dz.
#[inline]
fn mixing(z: f64) -> (f64, f64) {
    if z >= 0.0 {
        (0.0, 0.0)
    } else {
        let z2 = z * z;
        let d = z2 + MIXING_ONSET * MIXING_ONSET;
        let c = MIXING_STRENGTH * z2 / d;
        let dc = MIXING_STRENGTH * 2.0 * z * MIXING_ONSET * MIXING_ONSET / (d * d);
        (c, dc)
    }
}

/// The momentum thrust per 2ρA, T/(2ρA) [m²/s²], for mean induced velocity
/// `v` [m/s] with axial inflow `v_ax` and in-plane inflow `v_ip` [m/s], and
/// its derivative with respect to `v`. Also returns the mass-flow velocity
/// √(…) [m/s].
#[inline]
pub(crate) fn momentum(v: f64, v_ax: f64, v_ip: f64) -> (f64, f64, f64) {
    if v == 0.0 {
        let u = v_ip.hypot(v_ax);
        return (0.0, u, u);
    }
    let z = v_ax / v;
    let (c, dc) = mixing(z);
    let y = v_ax + v;
    let s = v_ip * v_ip + y * y + c * v * v;
    let u = s.sqrt();
    // d(c v²)/dv = dc/dz · dz/dv · v² + 2 c v, dz/dv = −v_ax/v².
    let ds = 2.0 * y + 2.0 * c * v - dc * v_ax;
    let m = v * u;
    let dm = if u > 0.0 { u + v * ds / (2.0 * u) } else { 0.0 };
    (m, dm, u)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mean induced velocity [m/s] for a given thrust `thrust` \[N\] (the inverse
    /// of [`momentum`]), by bracketed bisection: the induced velocity momentum
    /// theory alone gives for a known thrust (the tests check the model with it).
    fn induced_for_thrust(thrust: f64, rho: f64, area: f64, v_ax: f64, v_ip: f64) -> f64 {
        let target = thrust / (2.0 * rho * area);
        if target == 0.0 {
            return 0.0;
        }
        let sign = target.signum();
        let f = |v: f64| momentum(v, v_ax, v_ip).0 - target;
        let mut lo = 0.0;
        let mut hi = sign * (target.abs().sqrt() + 1.0);
        while f(hi) * sign < 0.0 {
            hi *= 2.0;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid == lo || mid == hi {
                break;
            }
            if f(mid) * sign < 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    #[test]
    fn hover_and_climb_are_momentum_theory() {
        // Normalised by v_h = 1: T/(2ρA) = 1.
        let v = induced_for_thrust(2.0, 1.0, 1.0, 0.0, 0.0);
        assert!((v - 1.0).abs() < 1e-12);
        for x in [0.5, 1.0, 3.0] {
            let exact = -x / 2.0 + (x * x / 4.0 + 1.0f64).sqrt();
            let v = induced_for_thrust(2.0, 1.0, 1.0, x, 0.0);
            assert!((v - exact).abs() < 1e-12, "climb {x}: {v} vs {exact}");
        }
        // Fast forward flight: v ≈ T/(2ρA V) (Glauert's high-speed limit).
        let v = induced_for_thrust(2.0, 1.0, 1.0, 0.0, 20.0);
        assert!((v - 1.0 / 20.0).abs() < 1e-4, "{v}");
    }

    #[test]
    fn deep_descent_tends_to_the_windmill_brake_state() {
        for x in [-4.0f64, -6.0, -10.0] {
            let windmill = -x / 2.0 - (x * x / 4.0 - 1.0).sqrt();
            let v = induced_for_thrust(2.0, 1.0, 1.0, x, 0.0);
            // The mixing term adds C₀/(1 + 1/z²)·v² to (x+v)²: a 1–3 %
            // effect at these descent rates.
            assert!((v / windmill - 1.0).abs() < 0.04, "x = {x}: {v} vs {windmill}");
        }
    }

    #[test]
    fn vortex_ring_state_is_finite_with_the_measured_shape() {
        let g = |x: f64| induced_for_thrust(2.0, 1.0, 1.0, x, 0.0);
        let peak = (0..=300).map(|k| g(-3.0 * k as f64 / 300.0)).fold(0.0, f64::max);
        assert!((1.5..2.0).contains(&peak), "peak v/v_h {peak}");
        // Ideal autorotation (v + V = 0) between 1.6 and 1.9 v_h of descent.
        let x_ar = (0..=3000)
            .map(|k| -3.0 * k as f64 / 3000.0)
            .find(|&x| g(x) + x < 0.0)
            .unwrap();
        assert!((-1.9..-1.6).contains(&x_ar), "{x_ar}");
    }

    #[test]
    fn momentum_thrust_is_strictly_increasing_and_odd() {
        for &v_ip in &[0.0, 0.3, 1.0, 5.0] {
            for k in 0..=80 {
                let v_ax = -8.0 + 0.125 * k as f64;
                let mut prev = f64::NEG_INFINITY;
                for j in -400..=400 {
                    let v = 0.025 * j as f64;
                    let (m, dm, _) = momentum(v, v_ax, v_ip);
                    assert!(m > prev, "not increasing at v = {v}, V_ax = {v_ax}, V_ip = {v_ip}");
                    assert!(dm >= 0.0);
                    let (mm, _, _) = momentum(-v, -v_ax, v_ip);
                    assert!((m + mm).abs() < 1e-12);
                    prev = m;
                }
            }
        }
    }

    #[test]
    fn the_derivative_matches_a_finite_difference() {
        for &(v, v_ax, v_ip) in &[(1.0, 0.0, 0.0), (1.3, -1.2, 0.4), (0.4, 2.0, 3.0), (-0.7, 1.0, 0.2)] {
            let h = 1e-6;
            let fd = (momentum(v + h, v_ax, v_ip).0 - momentum(v - h, v_ax, v_ip).0) / (2.0 * h);
            let (_, dm, _) = momentum(v, v_ax, v_ip);
            assert!((fd - dm).abs() < 1e-6, "{fd} vs {dm}");
        }
    }
}
