//! # flight-conventions
//!
//! The conventions of docs/ARCHITECTURE.md §1 that more than one crate
//! computes with, written once: the aerodynamics wraps angles of attack, the
//! plant wraps the Euler angles it outputs, the autopilot wraps its azimuth
//! error, the co-simulation metrics wrap ψ − ψ_ref — all to the same
//! half-open interval (−π, π], by the same function. And [`series`]: how a
//! schedule of points becomes a signal, for the co-simulation master's input
//! series and for Manoeuvre.fmu, which must give the same value at the same
//! time. And [`wiring`]: the names the plant, the autopilot and the wind
//! are wired by. And [`Layout`]: the rotor arrangement the plant's
//! geometry, the autopilot's mixer and the vehicle file share, with its
//! code in their `layout` parameters.
#![warn(missing_docs)]

pub mod series;
pub mod wiring;

use std::f64::consts::PI;

/// The arrangement of the four rotors (docs/ARCHITECTURE.md §1.3): the
/// plant's and the autopilot's Integer parameter `layout` ([`Layout::code`])
/// and the vehicle file's `frame.layout`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Layout {
    /// 1: "x", the paper's: rotors on the diagonals, 1 front-right, 2
    /// rear-right, 3 rear-left, 4 front-left.
    X = 1,
    /// 2: "+": rotors on the body axes, 1 front, 2 right, 3 rear, 4 left.
    Plus = 2,
}

impl Layout {
    /// The Integer parameter `layout`: 1 "x", 2 "+".
    pub fn code(self) -> i32 {
        self as i32
    }

    /// From the Integer parameter `layout`, or why not.
    ///
    /// ```
    /// use conventions::Layout;
    /// assert_eq!(Layout::from_code(Layout::Plus.code()), Ok(Layout::Plus));
    /// assert!(Layout::from_code(3).unwrap_err().contains("layout = 3"));
    /// ```
    pub fn from_code(code: i32) -> Result<Self, String> {
        match code {
            1 => Ok(Layout::X),
            2 => Ok(Layout::Plus),
            _ => Err(format!("layout = {code} is not a rotor layout (1 \"x\", 2 \"+\")")),
        }
    }
}

/// An angle \[rad\] wrapped to the half-open interval (−π, π].
///
/// The identity (bit for bit) on (−π, π]; −π maps to +π; non-finite input
/// stays non-finite.
///
/// ```
/// use conventions::wrap_angle;
/// use std::f64::consts::PI;
/// assert_eq!(wrap_angle(-0.1), -0.1);
/// assert_eq!(wrap_angle(-PI), PI);
/// assert!((wrap_angle(1.5 * PI) + 0.5 * PI).abs() < 1e-15);
/// ```
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    if a > -PI && a <= PI {
        return a;
    }
    let w = a.rem_euclid(2.0 * PI); // [0, 2π)
    if w > PI {
        w - 2.0 * PI
    } else {
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_open_interval_and_identity_inside() {
        for k in -1000..=1000 {
            let a = k as f64 * 0.0123;
            let w = wrap_angle(a);
            assert!(w > -PI && w <= PI, "{a} -> {w}");
            // the same direction: a − w is a whole number of turns
            let turns = (a - w) / (2.0 * PI);
            assert!((turns - turns.round()).abs() < 1e-9, "{a} -> {w}");
            if a > -PI && a <= PI {
                assert_eq!(w.to_bits(), a.to_bits());
            }
        }
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert_eq!(wrap_angle(3.0 * PI), PI);
        assert!(wrap_angle(f64::NAN).is_nan());
    }
}
