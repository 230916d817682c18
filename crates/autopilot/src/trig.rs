//! The sines and cosines of the measured attitude, computed once per step
//! for every law that needs them: the heading frame of the velocity
//! controllers (ψ), eq. 14's inclination cos γ = cos Φ cos Θ (eq. 10) and
//! the flight-velocity coupling's inflow (Φ, Θ, ψ; VC-2).

/// sin and cos of the ZYX Euler angles Φ, Θ, ψ \[rad\] (docs/ARCHITECTURE.md
/// §1.2). The values are those of `f64::sin_cos` of each angle, so a law
/// that takes them gives the bits it gave when it computed its own.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct EulerTrig {
    /// (sin Φ, cos Φ).
    pub phi: (f64, f64),
    /// (sin Θ, cos Θ).
    pub theta: (f64, f64),
    /// (sin ψ, cos ψ).
    pub psi: (f64, f64),
}

impl EulerTrig {
    /// Of the angles `[Φ, Θ, ψ]` \[rad\].
    pub(crate) fn of([phi, theta, psi]: [f64; 3]) -> EulerTrig {
        EulerTrig {
            phi: phi.sin_cos(),
            theta: theta.sin_cos(),
            psi: psi.sin_cos(),
        }
    }

    /// cos γ = cos Φ cos Θ (eq. 10): the cosine of the angle between the
    /// body's −z axis (the rotor disks' normal) and the vertical.
    pub(crate) fn cos_inclination(&self) -> f64 {
        self.phi.1 * self.theta.1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The values are the functions' own, to the bit, for angles over the
    /// whole circle and the small ones of a hover (what lets the step share
    /// them without changing a bit of its outputs).
    #[test]
    fn the_values_are_sin_and_cos_to_the_bit() {
        for k in -400..=400 {
            let a = k as f64 * 0.0123 + 1e-9 * k as f64;
            let t = EulerTrig::of([a, -0.5 * a, 2.0 * a]);
            assert_eq!(t.phi, (a.sin(), a.cos()), "{a}");
            assert_eq!(t.theta, ((-0.5 * a).sin(), (-0.5 * a).cos()), "{a}");
            assert_eq!(t.psi, ((2.0 * a).sin(), (2.0 * a).cos()), "{a}");
            assert_eq!(t.cos_inclination(), a.cos() * (-0.5 * a).cos());
        }
    }
}
