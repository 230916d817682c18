//! Piecewise signals given by points (docs/ARCHITECTURE.md §13): the input
//! series of a scenario file and the schedules of Manoeuvre.fmu are the same
//! function of time, written once here, so that a flight driven by the
//! master's series and one driven by Manoeuvre.fmu see the same references.
//!
//! A series is a list of points `[t, value]` with times that never decrease.
//! Before the first point it holds the first value, after the last point the
//! last value. In between it is linear for a Real signal and holds the value
//! of the last point at or before `t` for an Integer (or Boolean) signal.
//! Two points at the same time are a jump: at that time, and after it, the
//! later point's value holds.

/// The value at `t` of the series `points` (nondecreasing times, at least one
/// point): linear between points if `linear`, else held from the last point
/// at or before `t`.
///
/// ```
/// use conventions::series::evaluate;
/// let ramp = [[2.0, 0.0], [3.0, 1.0]];
/// assert_eq!(evaluate(&ramp, 0.0, true), 0.0);
/// assert_eq!(evaluate(&ramp, 2.5, true), 0.5);
/// assert_eq!(evaluate(&ramp, 2.5, false), 0.0);
/// assert_eq!(evaluate(&ramp, 9.0, true), 1.0);
/// ```
pub fn evaluate(points: &[[f64; 2]], t: f64, linear: bool) -> f64 {
    // the first point strictly after t
    let after = points.partition_point(|p| p[0] <= t);
    if after == 0 {
        return points[0][1];
    }
    let [t0, v0] = points[after - 1];
    if after == points.len() || !linear {
        return v0;
    }
    let [t1, v1] = points[after];
    v0 + (v1 - v0) * (t - t0) / (t1 - t0)
}

/// Why a list of points is not a series: empty, a non-finite number, or a
/// time before the previous point's. `None` when it is one.
pub fn check(points: &[[f64; 2]]) -> Option<String> {
    if points.is_empty() {
        return Some("no points".into());
    }
    for (i, [t, v]) in points.iter().enumerate() {
        if !t.is_finite() || !v.is_finite() {
            return Some(format!("point {} ({t}, {v}) is not finite", i + 1));
        }
        if i > 0 && *t < points[i - 1][0] {
            return Some(format!(
                "point {} at t = {t} s comes before the previous point's t = {} s: times must not decrease",
                i + 1,
                points[i - 1][0]
            ));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_are_linear_hold_and_jump_as_documented() {
        let p = [[1.0, 0.0], [2.0, 10.0], [2.0, 20.0], [4.0, 0.0]];
        assert_eq!(evaluate(&p, 0.0, true), 0.0); // before the first point
        assert_eq!(evaluate(&p, 1.5, true), 5.0);
        assert_eq!(evaluate(&p, 2.0, true), 20.0); // the jump: the later point
        assert_eq!(evaluate(&p, 3.0, true), 10.0);
        assert_eq!(evaluate(&p, 9.0, true), 0.0); // after the last point
        assert_eq!(evaluate(&p, 1.5, false), 0.0); // Integer: hold
        assert_eq!(evaluate(&p, 3.9, false), 20.0);
        assert_eq!(evaluate(&[[5.0, 7.0]], -1.0, true), 7.0); // one point: a constant
    }

    #[test]
    fn check_names_the_fault() {
        assert_eq!(check(&[[0.0, 1.0], [1.0, 2.0], [1.0, 3.0]]), None);
        assert!(check(&[]).unwrap().contains("no points"));
        assert!(check(&[[0.0, f64::NAN]]).unwrap().contains("point 1"));
        let e = check(&[[0.0, 0.0], [2.0, 0.0], [1.0, 0.0]]).unwrap();
        assert!(e.contains("point 3") && e.contains("must not decrease"), "{e}");
    }
}
