//! The washout filter WoF(s) = τs/(τs + 1) (paper Fig. 14), discretised
//! exactly for the actual sample time, and the filtered derivative built on
//! it.
//!
//! WoF(s) = 1 − 1/(τs + 1): the input minus its first-order low-pass. The
//! low-pass state z obeys τ ż = x − z; with the input held over the step
//! (zero-order hold, which is what a co-simulation master does with a
//! discrete controller's input), the exact solution over a step of h seconds
//! is
//!
//! z(t + h) = a·z(t) + (1 − a)·x(t),  a = e^(−h/τ),
//!
//! for every h > 0, so variable communication steps are handled exactly: the
//! response to a step input equals the continuous e^(−t/τ) at every sample
//! instant, whatever the sequence of steps (unit-tested below).

/// Washout (high-pass) filter state. Units: the output has the unit of the
/// input.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct Washout {
    /// Low-pass state z (unit of the input).
    pub lowpass: f64,
    /// Whether the state has been set from a first sample (a filter that
    /// starts at rest with its input gives 0, not a step).
    pub primed: bool,
}

impl Washout {
    /// The output at the current sample, τs/(τs + 1) applied to `x`:
    /// x − z. On the very first sample the filter is primed with `x`
    /// (output 0: the filter starts in equilibrium with its input).
    pub(crate) fn output(&mut self, x: f64) -> f64 {
        if !self.primed {
            self.lowpass = x;
            self.primed = true;
        }
        x - self.lowpass
    }

    /// Advance the state over a step of `h` > 0 s with `x` held, time
    /// constant `tau` ≥ 0 s (τ = 0: the low-pass follows the input at once,
    /// the washout passes nothing).
    #[cfg(test)]
    pub(crate) fn advance(&mut self, x: f64, h: f64, tau: f64) {
        self.advance_by(x, decay(h, tau));
    }

    /// The step of `advance` with its decay `a` = [`decay`]`(h, τ)`
    /// computed by the caller (filters of one τ share one `exp`).
    pub(crate) fn advance_by(&mut self, x: f64, a: f64) {
        self.lowpass = a * self.lowpass + (1.0 - a) * x;
    }
}

/// e^(−h/τ), with τ = 0 → 0.
pub(crate) fn decay(h: f64, tau: f64) -> f64 {
    if tau > 0.0 {
        (-h / tau).exp()
    } else {
        0.0
    }
}

/// A filtered derivative s/(τ_d s + 1) = WoF(s)/τ_d: the rate of the
/// measured signal for the D terms of the velocity loops (derivative on the
/// measurement, so a step of the reference gives no derivative kick).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct FilteredDerivative {
    /// The washout it is built on.
    pub washout: Washout,
}

impl FilteredDerivative {
    /// The filtered rate of `x` at this sample [unit of x per second]; 0 for
    /// τ_d = 0 (no filter means no usable derivative of a sampled signal).
    pub(crate) fn output(&mut self, x: f64, tau_d: f64) -> f64 {
        let y = self.washout.output(x);
        if tau_d > 0.0 {
            y / tau_d
        } else {
            0.0
        }
    }

    /// Advance with the step's decay `a` = [`decay`]`(h, τ_d)`.
    pub(crate) fn advance_by(&mut self, x: f64, a: f64) {
        self.washout.advance_by(x, a);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Step response y(t) = e^(−t/τ) at every sample instant, for an
    /// irregular sequence of steps. Tolerance: 1e-14, a few ulps of the
    /// products of exponentials (the discretisation itself is exact).
    #[test]
    fn step_response_is_exact_for_variable_steps() {
        let tau = 0.3;
        let mut f = Washout::default();
        let _ = f.output(0.0); // at rest with input 0
        f.advance(0.0, 0.01, tau);
        let steps = [0.001, 0.05, 0.0037, 0.2, 0.013, 0.5, 0.001, 0.07];
        let mut t = 0.0;
        for h in steps {
            let y = f.output(1.0);
            assert!((y - (-t / tau).exp()).abs() < 1e-14, "t = {t}: {y}");
            f.advance(1.0, h, tau);
            t += h;
        }
    }

    /// A sampled ramp x_k = S h k gives y_k = S h (1 − a^k)/(1 − a): the
    /// held-input solution in closed form (z_k = S h (k − (1 − a^k)/(1 − a))
    /// solves z_(k+1) = a z_k + (1 − a) x_k with z_0 = x_0). Its limit
    /// S h/(1 − a) = S (τ + h/2 + O(h²)) is the continuous S τ plus the
    /// half-step of the hold. Tolerance 1e-12: round-off of 200 updates.
    #[test]
    fn ramp_response_matches_the_held_input_solution() {
        let (tau, h, slope) = (0.2f64, 0.01f64, 2.0f64);
        let a = (-h / tau).exp();
        let mut f = Washout::default();
        for k in 0..200 {
            let x = slope * h * k as f64;
            let y = f.output(x);
            let expected = slope * h * (1.0 - a.powi(k)) / (1.0 - a);
            assert!((y - expected).abs() < 1e-12, "k = {k}: {y} vs {expected}");
            f.advance(x, h, tau);
        }
        assert!((h / (1.0 - a) - (tau + h / 2.0)).abs() < h * h / tau);
    }

    #[test]
    fn primed_at_first_sample_and_zero_time_constant_passes_nothing() {
        let mut f = Washout::default();
        assert_eq!(f.output(3.0), 0.0);
        f.advance(5.0, 0.01, 0.0);
        assert_eq!(f.output(5.0), 0.0);
    }

    /// The filtered derivative of a ramp tends to the slope (with τ_d of lag).
    #[test]
    fn filtered_derivative_of_a_ramp_is_its_slope() {
        let (tau_d, h) = (0.02f64, 0.001f64);
        let mut d = FilteredDerivative::default();
        let mut last = 0.0;
        for k in 0..1000 {
            let x = 3.0 * h * k as f64;
            last = d.output(x, tau_d);
            d.advance_by(x, decay(h, tau_d));
        }
        // the closed form of the ramp test above: S h/(1 − a)/τ_d (1 − a^k → 1)
        let a = (-h / tau_d).exp();
        let expected = 3.0 * h / (1.0 - a) / tau_d;
        assert!((last - expected).abs() < 1e-9, "{last} vs {expected}");
        assert!((last - 3.0).abs() < 3.0 * h / tau_d, "close to the slope");
    }
}
