//! The autopilot's own model of rotor thrust against inflow, and the
//! flight-velocity coupling built on it (docs/ARCHITECTURE.md
//! §4.7).
//!
//! # Thrust model
//!
//! With the axial inflow ratio λ = V_ax/(Ω R) and the advance ratio
//! μ = V_ip/(Ω R),
//!
//! T(Ω, V_ax, V_ip) = k_T Ω² · f(λ, μ),
//! f(λ, μ) = 1 + c_ax λ + c_ax2 λ² + c_ip2 μ² + c_axip2 λ μ² + c_ip4 μ⁴   (VC-1)
//!
//! * Ω [rad/s] the rotor speed, R \[m\] the rotor radius, k_T [N·s²/rad²]
//!   the static thrust coefficient (T = k_T Ω² at V = 0, eq. 11);
//! * V_ax [m/s] the axial inflow, positive when air enters the disk from
//!   above (climb; docs/ARCHITECTURE.md §1.4), V_ip ≥ 0 [m/s] the in-plane
//!   (edgewise) inflow, both in the body frame FRD with the disk normal −z;
//! * c_ax, c_ax2, c_ip2, c_axip2, c_ip4 dimensionless, fitted to the
//!   default rotor's load map by `quadrotor-fmu fit-autopilot-rotor` (the
//!   defaults in [`super::params`]).
//!
//! Thrust is a smooth, even function of the in-plane velocity (a rotor does
//! not know which way the air crosses its disk), so f is a polynomial in λ
//! and μ²: no term odd in μ. A μ or λμ term (μ = |v_ip|/(ΩR) ≥ 0) is a cone
//! in the velocity: it gives the model a slope at μ = 0 that the rotor (and
//! the map, C1 and mirrored at V_ip = 0, docs/ARCHITECTURE.md §3.7) does not
//! have and overstates the edgewise gain at small μ. The terms to second
//! order, 1 + c_ax λ + c_ax2 λ² + c_ip2 μ², are the blade-element result for
//! a rotor of fixed pitch (C_T ∝ θ(1 + 3/2 μ²) − λ_total) with the
//! induced-velocity change folded into the coefficients, and the shape of
//! Gill & D'Andrea's oblique-flow fits (C_T = C_T0 + a λ + b μ² + c λ²);
//! λμ² (the edgewise gain falling with the axial inflow) and μ⁴ (its
//! saturation at high μ) halve the fit's error over the envelope
//! (docs/ARCHITECTURE.md §4.7). Multiplied out,
//!
//! ```text
//! T/k_T = Ω² + B Ω + C + D/Ω + E/Ω²,
//! B = c_ax V_ax/R,  C = (c_ax2 V_ax² + c_ip2 V_ip²)/R²,
//! D = c_axip2 V_ax V_ip²/R³,  E = c_ip4 V_ip⁴/R⁴
//! ```
//!
//! linear in the coefficients, so the fit is linear least squares. k_T
//! cancels from the coupling law (it compares thrusts of the same rotor), so
//! the autopilot carries only R and the five coefficients.
//!
//! # Flight-velocity coupling
//!
//! The inflow is estimated from the measured velocity and attitude only:
//! v_b = Rᵀ·v_NED (ZYX, docs/ARCHITECTURE.md §1.2), V_ax = −(v_b)_z,
//! V_ip = |(v_b)_xy|. This is the velocity over ground; the rotors see the
//! velocity relative to the air, so in wind the coupling compensates for the
//! wrong inflow (see docs/ARCHITECTURE.md §4.7): the integral of the
//! vertical-speed law takes up the difference. The rotation of the vehicle
//! (ω × r of eq. 4) is not included: it differs between rotors and averages
//! out of the collective.
//!
//! The collective increment ΔΩ_v solves
//!
//! T(Ω_H + ΔΩ_v, V_ax, V_ip)·cos γ_c = T(Ω_H, 0, 0) = k_T Ω_H²   (VC-2)
//!
//! where cos γ_c = cos γ (eq. 10) when the inclination compensation is on
//! as well (then ΔΩ_v replaces eq. 14's ΔΩ and equals it at V = 0) and 1
//! when it is off (then ΔΩ_v compensates the inflow alone). With (VC-1):
//! Ω² + BΩ + C + D/Ω + E/Ω² = Ω_H²/cos γ_c. Without D and E its larger root
//!
//! Ω₀ = (−B + √(B² − 4(C − Ω_H²/cos γ_c)))/2   (VC-3)
//!
//! (the branch on which thrust grows with Ω) starts [`NEWTON_STEPS`] Newton
//! steps on the whole equation, which give Ω_H + ΔΩ_v (D/Ω and E/Ω² are a
//! few per cent of Ω² in the envelope, so the start is close and the steps
//! converge quadratically; a step that would leave Ω > 0 or make the
//! thrust's slope non-positive is not taken). A fixed number of steps keeps
//! the law's cost and its result the same for the same inputs. Bounds, so
//! that the law is finite and sane for any input: the speeds are clamped
//! to ±[`INFLOW_LIMIT`] (V_ip to [0, INFLOW_LIMIT]) before use (the fit's
//! envelope), cos γ is floored at [`super::enhancements::COS_GAMMA_FLOOR`]
//! as in eq. 14, a negative discriminant (the model's thrust exceeds the
//! target at every speed) gives the vertex −B/2, and ΔΩ_v is clamped to
//! [−Ω_H/2, Ω_H] (the upper bound that of eq. 14 at the floor).

use super::enhancements::COS_GAMMA_FLOOR;
use super::trig::EulerTrig;

/// Limit of |V_ax| and V_ip the coupling uses [m/s]: the flight envelope the
/// default coefficients were fitted over (|V| ≤ 25 m/s).
pub(crate) const INFLOW_LIMIT: f64 = 25.0;

/// Newton steps of [`ThrustModel::omega_for`] from the quadratic root
/// (VC-3): at the envelope's edge (25 m/s, Ω_H) the start is within ~10 %
/// and three steps reach round-off; one more is margin.
pub(crate) const NEWTON_STEPS: usize = 4;

/// The dimensionless coefficients and the radius of the thrust model (VC-1).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ThrustModel {
    /// Rotor radius R \[m\].
    pub radius: f64,
    /// c_ax: coefficient of λ = V_ax/(ΩR).
    pub c_ax: f64,
    /// c_ax2: coefficient of λ².
    pub c_ax2: f64,
    /// c_ip2: coefficient of μ² (μ = V_ip/(ΩR)).
    pub c_ip2: f64,
    /// c_axip2: coefficient of λ·μ².
    pub c_axip2: f64,
    /// c_ip4: coefficient of μ⁴.
    pub c_ip4: f64,
}

impl ThrustModel {
    /// B [rad/s], C [rad²/s²], D [rad³/s³] and E [rad⁴/s⁴] of
    /// T = k_T (Ω² + BΩ + C + D/Ω + E/Ω²) (module docs).
    pub fn coefficients(&self, v_axial: f64, v_inplane: f64) -> [f64; 4] {
        let r = self.radius;
        let (va, vp2) = (v_axial / r, (v_inplane / r) * (v_inplane / r));
        [
            self.c_ax * va,
            self.c_ax2 * va * va + self.c_ip2 * vp2,
            self.c_axip2 * va * vp2,
            self.c_ip4 * vp2 * vp2,
        ]
    }

    /// T/k_T = Ω² f(λ, μ) = Ω² + BΩ + C + D/Ω + E/Ω² [rad²/s²] (VC-1).
    pub fn thrust_over_k_t(&self, omega: f64, v_axial: f64, v_inplane: f64) -> f64 {
        let [b, c, d, e] = self.coefficients(v_axial, v_inplane);
        omega * omega + b * omega + c + d / omega + e / (omega * omega)
    }

    /// T \[N\] for a static thrust coefficient `k_t` [N·s²/rad²] (VC-1).
    pub fn thrust(&self, k_t: f64, omega: f64, v_axial: f64, v_inplane: f64) -> f64 {
        k_t * self.thrust_over_k_t(omega, v_axial, v_inplane)
    }

    /// The rotor speed [rad/s] whose thrust is `target` = T/k_T [rad²/s²] at
    /// this inflow: the larger root Ω₀ of Ω² + BΩ + C = target (VC-3), or the
    /// vertex −B/2 when that exceeds the target everywhere, refined by four
    /// Newton steps on the whole model (module docs).
    pub fn omega_for(&self, target: f64, v_axial: f64, v_inplane: f64) -> f64 {
        let [b, c, d, e] = self.coefficients(v_axial, v_inplane);
        let disc = b * b - 4.0 * (c - target);
        let mut omega = if disc > 0.0 { 0.5 * (-b + disc.sqrt()) } else { -0.5 * b };
        for _ in 0..NEWTON_STEPS {
            if omega.is_nan() || omega <= 0.0 {
                break;
            }
            let (w2, w3) = (omega * omega, omega * omega * omega);
            let residual = w2 + b * omega + c + d / omega + e / w2 - target;
            let slope = 2.0 * omega + b - d / w2 - 2.0 * e / w3;
            let next = omega - residual / slope;
            // a NaN slope makes `next` NaN
            if slope <= 0.0 || !next.is_finite() || next <= 0.0 {
                break;
            }
            // a fixed point: every further step would give these bits again
            if next == omega {
                break;
            }
            omega = next;
        }
        omega
    }
}

/// Axial and in-plane inflow (V_ax, V_ip) [m/s] of a rotor disk with normal
/// −z_body from the NED velocity and the ZYX attitude (no wind, no
/// rotation): v_b = Rᵀ·v_NED, V_ax = −(v_b)_z, V_ip = |(v_b)_xy|.
#[cfg(test)]
pub(crate) fn inflow(v_ned: [f64; 3], phi: f64, theta: f64, psi: f64) -> (f64, f64) {
    inflow_of(v_ned, &EulerTrig::of([phi, theta, psi]))
}

/// (V_ax, V_ip) [m/s] of [`inflow`] from the attitude's sines and cosines.
pub(crate) fn inflow_of(v_ned: [f64; 3], trig: &EulerTrig) -> (f64, f64) {
    let ((sf, cf), (st, ct), (sp, cp)) = (trig.phi, trig.theta, trig.psi);
    let [n, e, d] = v_ned;
    // rows of Rᵀ (NED → body), R = Rz(ψ)·Ry(θ)·Rx(φ)
    let x = ct * cp * n + ct * sp * e - st * d;
    let y = (sf * st * cp - cf * sp) * n + (sf * st * sp + cf * cp) * e + sf * ct * d;
    let z = (cf * st * cp + sf * sp) * n + (cf * st * sp - sf * cp) * e + cf * ct * d;
    (-z, x.hypot(y))
}

/// ΔΩ_v [rad/s] of (VC-2, VC-3): the collective increment that restores the
/// hover thrust's vertical component at this inflow; `with_inclination`
/// selects cos γ_c = cos γ (floored at [`COS_GAMMA_FLOOR`]) or 1. Speeds
/// clamped to [`INFLOW_LIMIT`], result to [−Ω_H/2, Ω_H].
pub(crate) fn delta_omega_velocity(
    model: &ThrustModel,
    v_ned: [f64; 3],
    trig: &EulerTrig,
    omega_hover: f64,
    with_inclination: bool,
) -> f64 {
    let (v_ax, v_ip) = inflow_of(v_ned, trig);
    // NaN-safe clamps: a non-finite product becomes the limit
    let v_ax = if v_ax.is_nan() {
        0.0
    } else {
        v_ax.clamp(-INFLOW_LIMIT, INFLOW_LIMIT)
    };
    let v_ip = if v_ip.is_nan() {
        0.0
    } else {
        v_ip.clamp(0.0, INFLOW_LIMIT)
    };
    let cos_c = if with_inclination {
        trig.cos_inclination().max(COS_GAMMA_FLOOR)
    } else {
        1.0
    };
    let omega = model.omega_for(omega_hover * omega_hover / cos_c, v_ax, v_ip);
    (omega - omega_hover).clamp(-0.5 * omega_hover, omega_hover)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enhancements::delta_omega_gamma;
    use std::f64::consts::FRAC_PI_4;

    fn model() -> ThrustModel {
        crate::params::AutopilotParams::default().thrust_model
    }

    /// (VC-1) against its own equation written in the inflow ratios, at a
    /// few points (round-off: 1e-12 relative).
    #[test]
    fn the_model_is_its_equation() {
        let m = model();
        let k_t = 5.2e-5;
        for (o, va, vp) in [
            (600.0, 0.0, 0.0),
            (850.0, 12.0, 9.0),
            (400.0, -3.0, 20.0),
            (1200.0, 20.0, 1.0),
        ] {
            let (l, mu) = (va / (o * m.radius), vp / (o * m.radius));
            let f =
                1.0 + m.c_ax * l + m.c_ax2 * l * l + m.c_ip2 * mu * mu + m.c_axip2 * l * mu * mu + m.c_ip4 * mu.powi(4);
            let t = k_t * o * o * f;
            let got = m.thrust(k_t, o, va, vp);
            assert!((got - t).abs() < 1e-12 * t.abs(), "{o} {va} {vp}: {got} vs {t}");
        }
    }

    /// Hover: T = k_T Ω² exactly (no inflow terms at V = 0).
    #[test]
    fn hover_is_the_quadratic_rotor() {
        let m = model();
        assert_eq!(m.thrust(5.2e-5, 600.0, 0.0, 0.0), 5.2e-5 * 600.0 * 600.0);
    }

    /// Thrust falls as the axial inflow grows (climb, the tilted disk at
    /// speed) over the envelope the coefficients were fitted for: Ω 300…1200
    /// rad/s, V_ax −4…20 m/s, V_ip 0…20 m/s.
    #[test]
    fn thrust_falls_with_axial_inflow() {
        let m = model();
        for o in [300.0, 600.0, 900.0, 1200.0] {
            for vp in [0.0, 10.0, 20.0] {
                let mut last = f64::INFINITY;
                for k in 0..=48 {
                    let va = -4.0 + 0.5 * k as f64;
                    let t = m.thrust_over_k_t(o, va, vp);
                    assert!(t < last, "Ω {o}, V_ip {vp}: T/k_T({va}) = {t} not below {last}");
                    last = t;
                }
            }
        }
    }

    /// The speed for a thrust inverts the thrust of a speed, also at the
    /// envelope's edges where D/Ω and E/Ω² are largest (|V| = 25 m/s at
    /// hover speed): the Newton steps converge (round-off: 1e-9 relative).
    #[test]
    fn omega_for_inverts_the_thrust() {
        let m = model();
        for (o, va, vp) in [
            (600.0, 0.0, 0.0),
            (850.0, 12.0, 9.0),
            (1100.0, 17.0, 10.0),
            (500.0, -2.0, 15.0),
            (600.0, 0.0, 25.0),
            (600.0, 15.0, 20.0),
            (600.0, -4.0, 24.0),
        ] {
            let t = m.thrust_over_k_t(o, va, vp);
            let back = m.omega_for(t, va, vp);
            assert!((back - o).abs() < 1e-9 * o, "{o} {va} {vp}: {back}");
        }
    }

    /// Body-frame inflow: level, flying north at 10 m/s gives pure in-plane
    /// inflow; pitched nose down by θ < 0 the disk meets the air from above
    /// (V_ax = V sin|θ| > 0); a climb is positive axial inflow; the speed is
    /// kept (round-off 1e-12).
    #[test]
    fn inflow_in_the_body_frame() {
        let (va, vp) = inflow([10.0, 0.0, 0.0], 0.0, 0.0, 0.0);
        assert!(va.abs() < 1e-12 && (vp - 10.0).abs() < 1e-12);
        let th: f64 = -0.3;
        let (va, vp) = inflow([10.0, 0.0, 0.0], 0.0, th, 0.0);
        assert!((va - 10.0 * th.abs().sin()).abs() < 1e-12 && (vp - 10.0 * th.cos()).abs() < 1e-12);
        let (va, vp) = inflow([0.0, 0.0, -3.0], 0.0, 0.0, 1.0);
        assert!((va - 3.0).abs() < 1e-12 && vp.abs() < 1e-12);
        let v = [3.0, -4.0, 2.0];
        let (va, vp) = inflow(v, 0.4, -0.7, 2.0);
        assert!((va.hypot(vp) - 29f64.sqrt()).abs() < 1e-12);
        // heading east, flying east, nose down: air enters from above
        let (va, _) = inflow([0.0, 10.0, 0.0], 0.0, -0.3, std::f64::consts::FRAC_PI_2);
        assert!((va - 10.0 * 0.3f64.sin()).abs() < 1e-12, "{va}");
    }

    /// At V = 0 the coupling with the inclination equals eq. 14's ΔΩ (the
    /// quadratic root of (VC-3) with B = C = 0 is Ω_H/√cos γ; round-off
    /// 1e-9 rad/s), and without it is 0.
    #[test]
    fn at_rest_the_coupling_is_eq_14() {
        let m = model();
        for (phi, theta) in [(0.0, 0.0), (0.3, -0.2), (FRAC_PI_4, FRAC_PI_4), (1.5, 1.5)] {
            let d = delta_omega_velocity(&m, [0.0; 3], &EulerTrig::of([phi, theta, 0.7]), 600.0, true);
            let e = delta_omega_gamma(phi, theta, 600.0);
            assert!((d - e).abs() < 1e-9, "{phi} {theta}: {d} vs {e}");
            assert_eq!(
                delta_omega_velocity(&m, [0.0; 3], &EulerTrig::of([phi, theta, 0.7]), 600.0, false),
                0.0
            );
        }
    }

    /// Finite and within [−Ω_H/2, Ω_H] at the limits: huge, infinite and
    /// NaN velocities, inverted attitudes; more collective in a climb, less
    /// in edgewise flight at hover attitude.
    #[test]
    fn the_coupling_is_bounded() {
        let m = model();
        let oh = 600.0;
        for v in [
            [1e300, 0.0, 0.0],
            [0.0, 0.0, -1e300],
            [f64::INFINITY, 1.0, 0.0],
            [f64::NAN, 0.0, 0.0],
            [0.0, 0.0, 1e300],
        ] {
            for euler in [[0.0, 0.0, 0.0], [3.0, 0.0, 1.0], [FRAC_PI_4, FRAC_PI_4, 0.0]] {
                for incl in [false, true] {
                    let d = delta_omega_velocity(&m, v, &EulerTrig::of(euler), oh, incl);
                    assert!(d.is_finite() && (-0.5 * oh..=oh).contains(&d), "{v:?} {euler:?}: {d}");
                }
            }
        }
        let climb = delta_omega_velocity(&m, [0.0, 0.0, -3.0], &EulerTrig::of([0.0; 3]), oh, false);
        let edgewise = delta_omega_velocity(&m, [15.0, 0.0, 0.0], &EulerTrig::of([0.0; 3]), oh, false);
        assert!(climb > 0.0 && edgewise < 0.0, "{climb} {edgewise}");
    }
}
