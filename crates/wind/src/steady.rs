//! The steady wind (docs/ARCHITECTURE.md §14.1): a horizontal mean wind of
//! speed U from the azimuth ψ_w, meteorological convention — ψ_w is where
//! the wind comes FROM, clockwise from north (0: a north wind, blowing
//! south; π/2: from the east). In NED, the air moves to ψ_w + π:
//!
//! ```text
//! wind_n = −U cos ψ_w,   wind_e = −U sin ψ_w,   wind_d = 0
//! ```

/// The horizontal unit vector (north, east) the wind blows to.
pub(crate) fn to_direction(from: f64) -> [f64; 2] {
    let (s, c) = from.sin_cos();
    [-c, -s]
}

/// The steady wind velocity (NED) of speed `speed` from azimuth `from`.
pub(crate) fn velocity(speed: f64, from: f64) -> [f64; 3] {
    let [n, e] = to_direction(from);
    [speed * n, speed * e, 0.0]
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    #[test]
    fn the_components_follow_from_the_direction_it_blows_from() {
        let close = |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-14);
        assert!(close(velocity(5.0, 0.0), [-5.0, 0.0, 0.0]), "north wind blows south");
        assert!(
            close(velocity(5.0, FRAC_PI_2), [0.0, -5.0, 0.0]),
            "east wind blows west"
        );
        assert!(close(velocity(5.0, PI), [5.0, 0.0, 0.0]), "south wind blows north");
        assert!(
            close(velocity(5.0, -FRAC_PI_2), [0.0, 5.0, 0.0]),
            "west wind blows east"
        );
        let s = 5.0 * FRAC_PI_4.cos();
        assert!(
            close(velocity(5.0, 5.0 * FRAC_PI_4), [s, s, 0.0]),
            "from south-west: to north-east"
        );
    }
}
