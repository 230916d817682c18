//! Figures of merit of a recorded run (paper Table 1 and §3).
//!
//! The integral square error is integrated by the **trapezoid rule** over the
//! recorded communication points (t0 included): e² is taken linear between
//! two points, an error of order h² for a smooth error, and at the 1 ms step of docs/ARCHITECTURE.md §6 its difference from the rectangle
//! rule is (e(T)² − e(t0)²)·h/2, far below the differences between the
//! autopilots that the table shows.

/// ∫ e(t)² dt by the trapezoid rule over the samples (t_i, e_i).
pub fn ise_trapezoid(t: &[f64], e: &[f64]) -> f64 {
    assert_eq!(t.len(), e.len(), "one error sample per time");
    t.windows(2)
        .zip(e.windows(2))
        .map(|(t, e)| 0.5 * (e[0] * e[0] + e[1] * e[1]) * (t[1] - t[0]))
        .sum()
}

/// The largest |x_i| (0 for no samples).
pub fn peak_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m: f64, v| m.max(v.abs()))
}

/// The largest √(x_i² + y_i²): e.g. the horizontal speed from v_n, v_e.
pub fn peak_norm(x: &[f64], y: &[f64]) -> f64 {
    assert_eq!(x.len(), y.len(), "as many x as y samples");
    x.iter().zip(y).fold(0.0, |m: f64, (a, b)| m.max(a.hypot(*b)))
}

pub use conventions::wrap_angle;

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn trapezoid_rule_on_samples() {
        // samples e = 0, 1, 2 at t = 0, 1, 2: e² taken linear between the
        // points gives (0+1)/2 + (1+4)/2 = 3 (not the 8/3 of ∫t²: the rule,
        // not the integral, is what is pinned here)
        assert_eq!(ise_trapezoid(&[0.0, 1.0, 2.0], &[0.0, 1.0, 2.0]), 3.0);
        // a constant error c over T: c² T exactly
        let t: Vec<f64> = (0..=1000).map(|k| k as f64 * 1e-3).collect();
        let e = vec![0.5; t.len()];
        assert!((ise_trapezoid(&t, &e) - 0.25).abs() < 1e-12);
    }

    #[test]
    fn peaks_and_wrapping() {
        assert_eq!(peak_abs(&[1.0, -3.0, 2.0]), 3.0);
        assert_eq!(peak_norm(&[3.0, 0.0], &[4.0, 1.0]), 5.0);
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert!((wrap_angle(3.0 * PI / 2.0) + PI / 2.0).abs() < 1e-15);
        assert!((wrap_angle(-0.1) + 0.1).abs() < 1e-15);
    }
}
