//! A steady flight condition to trim for (docs/ARCHITECTURE.md §12.1).

use serde::Serialize;

/// A steady, unaccelerated flight condition: constant velocity over the
/// ground, no rotation, an optional steady wind.
///
/// The vehicle's nose points along the track (ψ = `track`); in hover the
/// track is the heading. The air-relative velocity, the only velocity the
/// rotors and the fuselage feel, is v_ned − wind_ned.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct FlightCondition {
    /// Horizontal speed over the ground \[m/s\], ≥ 0.
    pub ground_speed: f64,
    /// Rate of climb \[m/s\], positive up (negative: descent).
    pub climb_rate: f64,
    /// Track over the ground and heading ψ \[rad\], from north towards east.
    pub track: f64,
    /// Steady wind in NED (where the air moves to) \[m/s\].
    pub wind_ned: [f64; 3],
}

impl FlightCondition {
    /// Hover: no velocity over the ground, heading north, no wind.
    pub fn hover() -> Self {
        FlightCondition {
            ground_speed: 0.0,
            climb_rate: 0.0,
            track: 0.0,
            wind_ned: [0.0; 3],
        }
    }

    /// Level flight at `speed` \[m/s\] over the ground, northwards.
    pub fn level(speed: f64) -> Self {
        FlightCondition {
            ground_speed: speed,
            ..Self::hover()
        }
    }

    /// Vertical climb at `rate` \[m/s\] (negative: descent).
    pub fn climb(rate: f64) -> Self {
        FlightCondition {
            climb_rate: rate,
            ..Self::hover()
        }
    }

    /// The same condition on track `track` \[rad\].
    pub fn with_track(self, track: f64) -> Self {
        FlightCondition { track, ..self }
    }

    /// The same condition in the steady wind `wind_ned` \[m/s\].
    pub fn with_wind(self, wind_ned: [f64; 3]) -> Self {
        FlightCondition { wind_ned, ..self }
    }

    /// Parse `hover`, `level:V` (V in m/s over the ground), `climb:R` or
    /// `descent:R` (R in m/s); several joined by `+` add up
    /// (`level:10+climb:2`).
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut c = Self::hover();
        for part in text.split('+') {
            let part = part.trim();
            let (word, value) = match part.split_once(':') {
                Some((w, v)) => {
                    let x: f64 = v
                        .trim()
                        .parse()
                        .map_err(|_| format!("flight condition '{text}': '{v}' is not a number"))?;
                    if !x.is_finite() {
                        return Err(format!("flight condition '{text}': '{v}' is not finite"));
                    }
                    (w.trim(), Some(x))
                }
                None => (part, None),
            };
            match (word, value) {
                ("hover", None) => {}
                ("level", Some(v)) if v >= 0.0 => c.ground_speed = v,
                ("level", Some(v)) => {
                    return Err(format!(
                        "flight condition '{text}': the ground speed {v} m/s must be >= 0 (use the track for the direction)"
                    ))
                }
                ("climb", Some(r)) => c.climb_rate = r,
                ("descent", Some(r)) => c.climb_rate = -r,
                _ => {
                    return Err(format!(
                        "flight condition '{text}': '{part}' is not one of hover, level:V, climb:R, descent:R (V, R in m/s)"
                    ))
                }
            }
        }
        Ok(c)
    }

    /// The velocity over the ground in NED \[m/s\].
    pub fn velocity_ned(&self) -> [f64; 3] {
        let (s, c) = self.track.sin_cos();
        [self.ground_speed * c, self.ground_speed * s, -self.climb_rate]
    }

    /// A short name for files: `hover`, `level15`, `climb2`, `level10_climb-1.5`.
    pub fn file_stem(&self) -> String {
        let mut parts = Vec::new();
        if self.ground_speed != 0.0 {
            parts.push(format!("level{}", self.ground_speed));
        }
        if self.climb_rate != 0.0 {
            parts.push(format!("climb{}", self.climb_rate));
        }
        if parts.is_empty() {
            parts.push("hover".to_owned());
        }
        parts.join("_")
    }
}

impl std::fmt::Display for FlightCondition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "ground speed {} m/s on track {:.1} deg, climb rate {} m/s, wind N/E/D {:?} m/s",
            self.ground_speed,
            self.track.to_degrees(),
            self.climb_rate,
            self.wind_ned
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_documented_forms_and_refuses_the_rest() {
        assert_eq!(FlightCondition::parse("hover").unwrap(), FlightCondition::hover());
        assert_eq!(FlightCondition::parse("level:15").unwrap().ground_speed, 15.0);
        assert_eq!(FlightCondition::parse("climb:2").unwrap().climb_rate, 2.0);
        assert_eq!(FlightCondition::parse("descent:1.5").unwrap().climb_rate, -1.5);
        let c = FlightCondition::parse("level:10+climb:2").unwrap();
        assert_eq!((c.ground_speed, c.climb_rate), (10.0, 2.0));
        for bad in ["", "level", "level:-3", "level:x", "climb:inf", "orbit:3"] {
            let e = FlightCondition::parse(bad).unwrap_err();
            assert!(e.contains("flight condition"), "{bad}: {e}");
        }
    }

    #[test]
    fn velocity_follows_the_track() {
        let c = FlightCondition::level(10.0).with_track(std::f64::consts::FRAC_PI_2);
        let v = c.velocity_ned();
        assert!(v[0].abs() < 1e-12 && (v[1] - 10.0).abs() < 1e-12 && v[2] == 0.0);
        assert_eq!(FlightCondition::climb(2.0).velocity_ned()[2], -2.0);
    }
}
