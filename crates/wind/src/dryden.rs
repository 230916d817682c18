//! Dryden turbulence, low-altitude form (docs/ARCHITECTURE.md §14.4):
//! MIL-F-8785C §3.7.2.1 and §3.7.3.4 (scales and intensities below 1000
//! ft), the same spectra as MIL-HDBK-1797 §4.9.2 written with its half
//! scales.
//!
//! Scales and intensities at altitude h in ft (clamped to [10, 1000] ft):
//!
//! ```text
//! L_w = h,   L_u = L_v = h / (0.177 + 0.000823 h)^1.2
//! σ_w = 0.1 W20,   σ_u = σ_v = σ_w / (0.177 + 0.000823 h)^0.4
//! ```
//!
//! Spectra (one-sided in the temporal angular frequency ω = Ω V, Taylor's
//! frozen turbulence at the vehicle's speed V relative to the air):
//!
//! ```text
//! Φ_u(ω) = σ_u² (2 L_u / π V) / (1 + (L_u ω / V)²)
//! Φ_v(ω) = σ_v² (L_v / π V) (1 + 3 (L_v ω / V)²) / (1 + (L_v ω / V)²)²     (w likewise)
//! ```
//!
//! The shaping filters H_u = K/(1 + τ s), H_v = K (1 + √3 τ s)/(1 + τ s)²
//! (τ = L/V) are sampled exactly: each state is advanced by its transition
//! matrix and a Gaussian increment with the exact covariance of the
//! integrated white noise over the step, so the sampled sequence has
//! exactly the covariance of the continuous process at the sample times
//! (no bilinear or Euler approximation). The states are normalized so that
//! their stationary covariance does not depend on τ: σ scales the output,
//! and a change of altitude changes τ and σ without a jump in the states'
//! statistics.

use serde::{Deserialize, Serialize};

use crate::random::Gaussian;

/// One foot \[m\].
pub const FT: f64 = 0.3048;
/// The lowest altitude at which the scales are evaluated \[m\]: 10 ft
/// (L_w = h vanishes at the ground; below this the 10 ft values hold).
pub(crate) const H_MIN: f64 = 10.0 * FT;
/// The top of the low-altitude model \[m\]: 1000 ft (MIL-F-8785C
/// §3.7.3.4); above it the 1000 ft values hold (the medium/high-altitude
/// model is not implemented).
pub(crate) const H_MAX: f64 = 1000.0 * FT;

/// The low-altitude scales and intensities at one altitude (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    /// L_u = L_v \[m\].
    pub l_u: f64,
    /// L_w \[m\].
    pub l_w: f64,
    /// σ_u = σ_v \[m/s\].
    pub sigma_u: f64,
    /// σ_w \[m/s\].
    pub sigma_w: f64,
}

impl Scales {
    /// The scales at altitude `h` \[m\] for the wind speed `w20` \[m/s\] at
    /// 20 ft (the intensity: 15 kt light, 30 kt moderate, 45 kt severe).
    /// `h` is clamped to [10 ft, 1000 ft].
    pub fn at(h: f64, w20: f64) -> Scales {
        let h_ft = h.clamp(H_MIN, H_MAX) / FT;
        let d = 0.177 + 0.000823 * h_ft;
        let sigma_w = 0.1 * w20;
        Scales {
            l_u: h_ft / d.powf(1.2) * FT,
            l_w: h_ft * FT,
            sigma_u: sigma_w / d.powf(0.4),
            sigma_w,
        }
    }
}

/// Φ_u(ω): the one-sided longitudinal spectrum \[(m/s)² per rad/s\].
pub fn spectrum_u(omega: f64, sigma: f64, l: f64, v: f64) -> f64 {
    let x = l * omega / v;
    sigma * sigma * 2.0 * l / (std::f64::consts::PI * v) / (1.0 + x * x)
}

/// Φ_v(ω) (and Φ_w with L_w, σ_w): the one-sided lateral/vertical spectrum.
pub fn spectrum_v(omega: f64, sigma: f64, l: f64, v: f64) -> f64 {
    let x2 = (l * omega / v).powi(2);
    sigma * sigma * l / (std::f64::consts::PI * v) * (1.0 + 3.0 * x2) / (1.0 + x2).powi(2)
}

/// The longitudinal filter H_u = K/(1 + τ s) in its normalized state `a`
/// (stationary variance 1; the output is σ_u a).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct FirstOrder {
    /// The normalized state.
    pub a: f64,
}

impl FirstOrder {
    /// A state drawn from the stationary distribution.
    pub(crate) fn stationary(g: &mut Gaussian) -> Self {
        FirstOrder { a: g.normal() }
    }

    /// Advance by `r` = T/τ = V T / L: a ← e^(−r) a + √(1 − e^(−2r)) n.
    pub(crate) fn step(&mut self, r: f64, g: &mut Gaussian) {
        let e = (-r).exp();
        self.a = e * self.a + (-(-2.0 * r).exp_m1()).sqrt() * g.normal();
    }

    /// The output per unit σ.
    pub(crate) fn output(&self) -> f64 {
        self.a
    }
}

/// The lateral/vertical filter H = K (1 + √3 τ s)/(1 + τ s)² in normalized
/// states: in time s = t/τ, a1' = −a1 + ν, a2' = a1 − a2 with ν unit white
/// noise; output per unit σ: √3 a1 + (1 − √3) a2. Stationary covariance
/// P = [[1/2, 1/4], [1/4, 1/4]], for which that output has variance 1.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct SecondOrder {
    /// The normalized states (a1, a2).
    pub a: [f64; 2],
}

/// ∫₀^r u^k e^(−2u) du for k = 0, 1, 2: the entries of the step's noise
/// covariance. A power series below r = 1/2 (the closed forms lose the
/// small entries to cancellation there), the closed forms above.
fn noise_moments(r: f64) -> [f64; 3] {
    let e2 = (-2.0 * r).exp();
    if r >= 0.5 {
        return [
            -(-2.0 * r).exp_m1() / 2.0,
            0.25 - e2 * (r / 2.0 + 0.25),
            0.25 - e2 * (r * r / 2.0 + r / 2.0 + 0.25),
        ];
    }
    // Σ_n (−2)^n r^(n+k+1) / (n! (n+k+1)): terms fall by 2r/n ≤ 1/n
    let mut out = [0.0; 3];
    for (k, o) in out.iter_mut().enumerate() {
        let mut term = r.powi(k as i32 + 1); // (−2r)^n / n! · r^(k+1)
        let mut sum = 0.0;
        for n in 0..40 {
            let add = term / (n + k + 1) as f64;
            sum += add;
            if add.abs() <= 1e-18 * sum.abs() {
                break;
            }
            term *= -2.0 * r / (n + 1) as f64;
        }
        *o = sum;
    }
    out
}

impl SecondOrder {
    /// A state drawn from the stationary distribution (Cholesky factor of
    /// P: [[1/√2, 0], [√2/4, 1/(2√2)]]).
    pub(crate) fn stationary(g: &mut Gaussian) -> Self {
        let (n1, n2) = (g.normal(), g.normal());
        let s = std::f64::consts::FRAC_1_SQRT_2;
        SecondOrder {
            a: [s * n1, s / 2.0 * n1 + s / 2.0 * n2],
        }
    }

    /// Advance by `r` = T/τ: a ← e^(−r) [[1, 0], [r, 1]] a + L n, with L the
    /// Cholesky factor of the exact noise covariance
    /// Q = ∫₀^r e^(−2u) [[1, u], [u, u²]] du.
    pub(crate) fn step(&mut self, r: f64, g: &mut Gaussian) {
        let e = (-r).exp();
        let [q11, q12, q22] = noise_moments(r);
        let l11 = q11.sqrt();
        let l21 = q12 / l11;
        let l22 = (q22 - l21 * l21).max(0.0).sqrt();
        let (n1, n2) = (g.normal(), g.normal());
        let [a1, a2] = self.a;
        self.a = [e * a1 + l11 * n1, e * (r * a1 + a2) + l21 * n1 + l22 * n2];
    }

    /// The output per unit σ.
    pub(crate) fn output(&self) -> f64 {
        3f64.sqrt() * self.a[0] + (1.0 - 3f64.sqrt()) * self.a[1]
    }
}

/// The three filters and the noise that drives them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Turbulence {
    /// The noise generator.
    pub(crate) noise: Gaussian,
    /// Along the mean wind.
    pub(crate) u: FirstOrder,
    /// Horizontal, across the mean wind.
    pub(crate) v: SecondOrder,
    /// Vertical (down).
    pub(crate) w: SecondOrder,
}

impl Turbulence {
    /// The generator of `seed` and states drawn from the stationary
    /// distribution (the first five normals: u, v, v, w, w).
    pub fn new(seed: u64) -> Self {
        let mut noise = Gaussian::new(seed);
        let u = FirstOrder::stationary(&mut noise);
        let v = SecondOrder::stationary(&mut noise);
        let w = SecondOrder::stationary(&mut noise);
        Turbulence { noise, u, v, w }
    }

    /// Advance by one internal step `dt` at speed `v_air` through the air
    /// with scales `s` (five normals per step, in the order u, v, v, w, w).
    pub fn step(&mut self, dt: f64, v_air: f64, s: &Scales) {
        let r_u = v_air * dt / s.l_u;
        let r_w = v_air * dt / s.l_w;
        self.u.step(r_u, &mut self.noise);
        self.v.step(r_u, &mut self.noise); // L_v = L_u
        self.w.step(r_w, &mut self.noise);
    }

    /// (u, v, w) \[m/s\] with intensities `s`.
    pub fn velocity(&self, s: &Scales) -> [f64; 3] {
        [
            s.sigma_u * self.u.output(),
            s.sigma_u * self.v.output(),
            s.sigma_w * self.w.output(),
        ]
    }

    /// Are the states usable (finite, the generator valid)? What a restored
    /// FMU state is checked for.
    pub(crate) fn check(&self) -> Result<(), String> {
        self.noise.check()?;
        let all = [self.u.a, self.v.a[0], self.v.a[1], self.w.a[0], self.w.a[1]];
        if all.iter().any(|x| !x.is_finite()) {
            return Err(format!("a turbulence filter state is not finite: {all:?}"));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scales_are_the_low_altitude_forms() {
        // at 100 ft: d = 0.177 + 0.0823 = 0.2593
        let s = Scales::at(100.0 * FT, 15.0);
        let d: f64 = 0.2593;
        assert!((s.l_w - 100.0 * FT).abs() < 1e-12);
        assert!((s.l_u - 100.0 / d.powf(1.2) * FT).abs() < 1e-9);
        assert!((s.sigma_w - 1.5).abs() < 1e-15);
        assert!((s.sigma_u - 1.5 / d.powf(0.4)).abs() < 1e-12);
        // the clamp: below 10 ft and above 1000 ft the bounds' values
        assert_eq!(Scales::at(0.0, 15.0), Scales::at(H_MIN, 15.0));
        assert_eq!(Scales::at(-5.0, 15.0), Scales::at(H_MIN, 15.0));
        assert_eq!(Scales::at(1e4, 15.0), Scales::at(H_MAX, 15.0));
        // at 1000 ft σ_u = σ_w to 0.2 % (the low-altitude model's top:
        // d = 1.0, isotropic)
        let top = Scales::at(H_MAX, 15.0);
        assert!((top.sigma_u / top.sigma_w - 1.0).abs() < 2e-3);
    }

    #[test]
    fn the_spectra_integrate_to_the_variance() {
        // midpoint rule in x = atan(Lω/V) ∈ [0, π/2): ω = V tan(x)/L (a
        // smooth integrand: n = 2·10^5 leaves an error of order 1e-10)
        let (sigma, l, v) = (1.3, 40.0, 12.0);
        for f in [spectrum_u, spectrum_v] {
            let n = 200_000;
            let mut sum = 0.0;
            for i in 0..n {
                let x = (i as f64 + 0.5) / n as f64 * std::f64::consts::FRAC_PI_2;
                let omega = v * x.tan() / l;
                let domega = v / l / x.cos().powi(2);
                sum += f(omega, sigma, l, v) * domega;
            }
            sum *= std::f64::consts::FRAC_PI_2 / n as f64;
            assert!((sum / (sigma * sigma) - 1.0).abs() < 1e-8, "{sum}");
        }
    }

    #[test]
    fn the_noise_moments_agree_between_series_and_closed_form() {
        // at the switch r = 1/2 both are accurate: they agree to rounding
        let r: f64 = 0.5;
        let e2 = (-2.0 * r).exp();
        let closed = [
            -(-2.0 * r).exp_m1() / 2.0,
            0.25 - e2 * (r / 2.0 + 0.25),
            0.25 - e2 * (r * r / 2.0 + r / 2.0 + 0.25),
        ];
        let series = noise_moments(0.5 - 1e-15);
        for k in 0..3 {
            assert!(
                (series[k] / closed[k] - 1.0).abs() < 1e-12,
                "{k}: {series:?} {closed:?}"
            );
        }
        // small r: the leading terms r, r²/2, r³/3
        let [a, b, c] = noise_moments(1e-6);
        assert!((a / 1e-6 - 1.0).abs() < 3e-6 && (b / 0.5e-12 - 1.0).abs() < 3e-6);
        assert!((c / (1e-18 / 3.0) - 1.0).abs() < 3e-6);
        // the covariance is positive definite: det ≈ r⁴/12
        let r: f64 = 1e-4;
        let [q11, q12, q22] = noise_moments(r);
        let det = q11 * q22 - q12 * q12;
        assert!((det / (r.powi(4) / 12.0) - 1.0).abs() < 1e-3, "{det}");
    }

    #[test]
    fn the_stationary_covariance_is_kept_by_a_step() {
        // P = F P Fᵀ + Q exactly, for small and large r
        for r in [1e-5_f64, 0.01, 0.3, 0.5, 2.0, 30.0] {
            let e = (-r).exp();
            let f = [[e, 0.0], [e * r, e]];
            let p = [[0.5, 0.25], [0.25, 0.25]];
            let [q11, q12, q22] = noise_moments(r);
            let q = [[q11, q12], [q12, q22]];
            for i in 0..2 {
                for j in 0..2 {
                    let mut fpf = 0.0;
                    for k in 0..2 {
                        for l in 0..2 {
                            fpf += f[i][k] * p[k][l] * f[j][l];
                        }
                    }
                    assert!((fpf + q[i][j] - p[i][j]).abs() < 1e-15, "r {r}: [{i}][{j}]");
                }
            }
        }
    }
}
