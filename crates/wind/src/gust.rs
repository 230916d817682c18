//! The discrete gust (docs/ARCHITECTURE.md §14.3): the 1-cosine shape of
//! MIL-F-8785C §3.7.4 (Figure 10, "discrete gust"), crossed at the speed V
//! relative to the air:
//!
//! ```text
//! v(x) = (v_m / 2) (1 − cos(π x / d_m))   for 0 ≤ x ≤ 2 d_m, 0 elsewhere,
//! x = V (t − t_0)
//! ```
//!
//! v_m is the amplitude, d_m the gust length (the distance from its start
//! to its peak, as the specification dimensions it); the gust is over at
//! x = 2 d_m (the full 1-cosine, not the ramp-and-hold variant).

/// The gust's speed at time `t` \[m/s\]: amplitude `v_m` \[m/s\], length
/// `d_m` \[m\] (> 0), start `t0` \[s\], crossed at `v_air` \[m/s\] (> 0).
pub(crate) fn one_minus_cosine(v_m: f64, d_m: f64, t0: f64, v_air: f64, t: f64) -> f64 {
    let x = v_air * (t - t0);
    if !(0.0..=2.0 * d_m).contains(&x) {
        return 0.0;
    }
    0.5 * v_m * (1.0 - (std::f64::consts::PI * x / d_m).cos())
}

/// The unit vector (NED) the gust blows to: from azimuth `from` (as the
/// steady wind, meteorological), tilted `down` below the horizontal
/// (π/2: a downdraft, −π/2: an updraft).
pub(crate) fn direction(from: f64, down: f64) -> [f64; 3] {
    let (sd, cd) = down.sin_cos();
    let (sf, cf) = from.sin_cos();
    [-cd * cf, -cd * sf, sd]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gust_is_the_analytic_one_minus_cosine() {
        // v_m 4 m/s, d_m 10 m, start 1 s, V 5 m/s: peak at 3 s, over at 5 s
        let g = |t| one_minus_cosine(4.0, 10.0, 1.0, 5.0, t);
        assert_eq!(g(0.999), 0.0);
        assert_eq!(g(1.0), 0.0);
        assert!((g(2.0) - 2.0).abs() < 1e-15, "half-way up: v_m/2");
        assert!((g(3.0) - 4.0).abs() < 1e-15, "the peak: v_m at x = d_m");
        assert!((g(4.0) - 2.0).abs() < 1e-14);
        assert!(g(5.0).abs() < 1e-15, "back to zero at x = 2 d_m");
        assert_eq!(g(5.001), 0.0);
        for i in 0..=200 {
            let t = 1.0 + 4.0 * i as f64 / 200.0;
            let x = 5.0 * (t - 1.0);
            let want = 2.0 * (1.0 - (std::f64::consts::PI * x / 10.0).cos());
            assert!((g(t) - want).abs() < 1e-14, "t {t}");
        }
    }

    #[test]
    fn the_direction_is_where_the_gust_blows_to() {
        let close = |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-15);
        assert!(close(direction(0.0, 0.0), [-1.0, 0.0, 0.0]), "from north: to south");
        assert!(close(direction(std::f64::consts::FRAC_PI_2, 0.0), [0.0, -1.0, 0.0]));
        assert!(close(direction(0.3, std::f64::consts::FRAC_PI_2), [0.0, 0.0, 1.0]));
    }
}
