//! Figures of merit of a recorded run (paper Table 1 and §3).
//!
//! The integral square error is integrated by the **trapezoid rule** over the
//! recorded communication points (t0 included): e² is taken linear between
//! two points, an error of order h² for a smooth error, and at the 1 ms step of docs/ARCHITECTURE.md §6 its difference from the rectangle
//! rule is (e(T)² − e(t0)²)·h/2, far below the differences between the
//! autopilots that the table shows.

use conventions::wrap_angle;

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

/// The figures of merit of one flight of a plant instance `plant` and an
/// autopilot instance `autopilot` (docs/ARCHITECTURE.md §6.2), from its
/// recording: what `cargo xtask demo` tabulates and what a sweep writes per
/// run (`crate::sweep`). Integrals by the trapezoid rule over every
/// recorded communication point ([`ise_trapezoid`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightMetrics {
    /// ISE_h = ∫(h − h(t0))² dt [m²·s]: h_hold is the start altitude (with
    /// `climb_rate_ref` zero all along the autopilot holds the altitude it
    /// started at).
    pub ise_altitude: f64,
    /// ISE_ψ = ∫ wrap(ψ − ψ_ref)² dt [rad²·s].
    pub ise_azimuth: f64,
    /// ISE_v = ∫(−v_d − climb_rate_ref)² dt [m²/s]: the climb-rate error
    /// (v_d is positive down, `climb_rate_ref` positive up); None when the
    /// recording has no `autopilot.climb_rate_ref`.
    pub ise_climb_rate: Option<f64>,
    /// max |h − h(t0)| \[m\].
    pub max_altitude_error: f64,
    /// h(t0) − min h \[m\].
    pub altitude_loss: f64,
    /// max √(v_n² + v_e²) [m/s].
    pub peak_speed: f64,
    /// max |γ| \[rad\].
    pub peak_inclination: f64,
}

impl FlightMetrics {
    /// The columns [`FlightMetrics::of`] reads (`autopilot.climb_rate_ref`
    /// optional).
    pub const COLUMNS: [&'static str; 8] = [
        "plant.altitude",
        "plant.psi",
        "autopilot.psi_ref",
        "plant.v_n",
        "plant.v_e",
        "plant.v_d",
        "plant.inclination",
        "autopilot.climb_rate_ref",
    ];

    /// The figures of a recording with the [`FlightMetrics::COLUMNS`].
    pub fn of(r: &crate::Recording) -> Result<FlightMetrics, String> {
        let column = |name: &str| {
            r.column(name)
                .ok_or_else(|| format!("the recording has no column {name}"))
        };
        let h = column("plant.altitude")?;
        let psi = column("plant.psi")?;
        let psi_ref = column("autopilot.psi_ref")?;
        let h0 = *h.first().ok_or("empty recording")?;
        let eh: Vec<f64> = h.iter().map(|x| x - h0).collect();
        let epsi: Vec<f64> = psi.iter().zip(&psi_ref).map(|(a, b)| wrap_angle(a - b)).collect();
        let ise_climb_rate = match r.column("autopilot.climb_rate_ref") {
            Some(w_ref) => {
                let ev: Vec<f64> = column("plant.v_d")?.iter().zip(&w_ref).map(|(vd, w)| -vd - w).collect();
                Some(ise_trapezoid(&r.time, &ev))
            }
            None => None,
        };
        Ok(FlightMetrics {
            ise_altitude: ise_trapezoid(&r.time, &eh),
            ise_azimuth: ise_trapezoid(&r.time, &epsi),
            ise_climb_rate,
            max_altitude_error: peak_abs(&eh),
            altitude_loss: h0 - h.iter().cloned().fold(f64::INFINITY, f64::min),
            peak_speed: peak_norm(&column("plant.v_n")?, &column("plant.v_e")?),
            peak_inclination: peak_abs(&column("plant.inclination")?),
        })
    }
}

/// Where two runs of one scenario part in one signal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parting {
    /// The first time \[s\] at which |a − b| exceeds the threshold (None:
    /// never).
    pub first: Option<f64>,
    /// The largest |a − b|, in the signal's unit.
    pub largest: f64,
    /// When it occurs \[s\].
    pub at: f64,
}

/// Where the samples a_i and b_i at times t_i part: the first time
/// |a − b| > `threshold` and the largest |a − b|. For an angle pass
/// `angle = true`: the difference is wrapped to (−π, π] first, so ψ = π
/// and ψ = −π do not part.
pub fn parting(t: &[f64], a: &[f64], b: &[f64], threshold: f64, angle: bool) -> Parting {
    assert!(
        t.len() == a.len() && a.len() == b.len(),
        "one sample of each run per time"
    );
    let mut p = Parting {
        first: None,
        largest: 0.0,
        at: t.first().copied().unwrap_or(0.0),
    };
    for ((&t, &a), &b) in t.iter().zip(a).zip(b) {
        let d = if angle { wrap_angle(a - b) } else { a - b }.abs();
        if p.first.is_none() && d > threshold {
            p.first = Some(t);
        }
        if d > p.largest {
            p.largest = d;
            p.at = t;
        }
    }
    p
}

/// The signals of a comparison of two flights and where each counts as
/// parted: (column, threshold in its unit, is an angle). 0.01 rad (0.6°),
/// 0.1 m, 0.1 m/s: a tenth of what the autopilot's tests call on target.
pub const FLIGHT_SIGNALS: [(&str, f64, bool); 7] = [
    ("plant.phi", 0.01, true),
    ("plant.theta", 0.01, true),
    ("plant.psi", 0.01, true),
    ("plant.altitude", 0.1, false),
    ("plant.v_n", 0.1, false),
    ("plant.v_e", 0.1, false),
    ("plant.v_d", 0.1, false),
];

/// Where the recordings `a` and `b` of one scenario part in each of
/// `signals` that both recorded ([`parting`]).
pub fn partings(
    a: &crate::Recording,
    b: &crate::Recording,
    signals: &[(&'static str, f64, bool)],
) -> Vec<(&'static str, f64, Parting)> {
    assert_eq!(a.time, b.time, "two runs of one scenario");
    signals
        .iter()
        .filter_map(|&(name, threshold, angle)| {
            let (x, y) = (a.column(name)?, b.column(name)?);
            Some((name, threshold, parting(&a.time, &x, &y, threshold, angle)))
        })
        .collect()
}

/// [`partings`] as a text table.
pub fn parting_table(rows: &[(&str, f64, Parting)]) -> String {
    let mut s = format!(
        "{:<16} {:>10} {:>12} {:>14} {:>9}\n",
        "signal", "threshold", "parts at", "largest diff.", "at"
    );
    for (name, threshold, p) in rows {
        s.push_str(&format!(
            "{name:<16} {threshold:>10} {:>12} {:>14.4} {:>7.2} s\n",
            p.first.map_or("never".to_owned(), |t| format!("{t:.2} s")),
            p.largest,
            p.at
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn runs_part_where_the_difference_first_exceeds_the_threshold() {
        let t = [0.0, 1.0, 2.0, 3.0];
        let p = parting(&t, &[0.0, 0.05, 0.3, 0.1], &[0.0; 4], 0.1, false);
        assert_eq!(
            p,
            Parting {
                first: Some(2.0),
                largest: 0.3,
                at: 2.0
            }
        );
        // across the ±π cut an angle has not moved
        let p = parting(&t[..2], &[PI, PI], &[-PI + 1e-3, PI], 0.01, true);
        assert!(p.first.is_none() && p.largest < 2e-3, "{p:?}");
        assert!(parting(&t, &[1.0; 4], &[1.0; 4], 0.0, false).first.is_none());
    }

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
