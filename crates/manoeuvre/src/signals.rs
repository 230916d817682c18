//! The signals Manoeuvre.fmu can schedule (docs/ARCHITECTURE.md §13): each
//! is named after the input of Autopilot.fmu or Quadrotor.fmu it drives, with
//! that input's unit, range and start value, so that a connection by name
//! wires it and an unscheduled signal changes nothing.

/// How a signal's points become its value between them
/// (`conventions::series`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A Real output, linear between points.
    Real,
    /// An Integer output, held from the last point at or before t.
    Integer,
}

/// One output of Manoeuvre.fmu.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Signal {
    /// The output's name: the name of the input it drives.
    pub name: &'static str,
    /// Its value reference.
    pub vr: u32,
    /// Real or Integer.
    pub kind: Kind,
    /// Unit (Reals; a name of the unit table), "" for Integers.
    pub unit: &'static str,
    /// The value when the schedule has no point for it: the driven input's
    /// start value.
    pub unscheduled: f64,
    /// The range a scheduled value must lie in (the driven input's).
    pub range: (f64, f64),
    /// What it is.
    pub description: &'static str,
}

const ANY: (f64, f64) = (f64::NEG_INFINITY, f64::INFINITY);

const fn real(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    unscheduled: f64,
    range: (f64, f64),
    description: &'static str,
) -> Signal {
    Signal {
        name,
        vr,
        kind: Kind::Real,
        unit,
        unscheduled,
        range,
        description,
    }
}

/// Every signal, in value-reference order: Autopilot.fmu's operator inputs
/// (vr 1–7), then Quadrotor.fmu's inputs (vr 8–14). The start values and
/// ranges are those of the driven inputs (checked against the packaged
/// FMUs by `fmu-tests/test_manoeuvre_fmu.py`).
pub const SIGNALS: [Signal; 14] = [
    real(
        "u_ref",
        1,
        "m/s",
        0.0,
        ANY,
        "Autopilot.fmu: demanded forward velocity in the heading frame (mode 0)",
    ),
    real(
        "v_ref",
        2,
        "m/s",
        0.0,
        ANY,
        "Autopilot.fmu: demanded rightward velocity in the heading frame (mode 0)",
    ),
    real(
        "climb_rate_ref",
        3,
        "m/s",
        0.0,
        ANY,
        "Autopilot.fmu: demanded climb rate, up positive (both modes)",
    ),
    real(
        "psi_ref",
        4,
        "rad",
        0.0,
        ANY,
        "Autopilot.fmu: demanded azimuth (both modes)",
    ),
    real(
        "phi_ref",
        5,
        "rad",
        0.0,
        ANY,
        "Autopilot.fmu: demanded roll angle (mode 1)",
    ),
    real(
        "theta_ref",
        6,
        "rad",
        0.0,
        ANY,
        "Autopilot.fmu: demanded pitch angle (mode 1)",
    ),
    Signal {
        name: "mode",
        vr: 7,
        kind: Kind::Integer,
        unit: "",
        unscheduled: 0.0,
        range: (0.0, 1.0),
        description: "Autopilot.fmu: flight mode, 0 velocity, 1 attitude (held from point to point)",
    },
    real(
        "omega_cmd_1",
        8,
        "rad/s",
        600.0,
        ANY,
        "Quadrotor.fmu: commanded speed of rotor 1",
    ),
    real(
        "omega_cmd_2",
        9,
        "rad/s",
        600.0,
        ANY,
        "Quadrotor.fmu: commanded speed of rotor 2",
    ),
    real(
        "omega_cmd_3",
        10,
        "rad/s",
        600.0,
        ANY,
        "Quadrotor.fmu: commanded speed of rotor 3",
    ),
    real(
        "omega_cmd_4",
        11,
        "rad/s",
        600.0,
        ANY,
        "Quadrotor.fmu: commanded speed of rotor 4",
    ),
    real(
        "wind_n",
        12,
        "m/s",
        0.0,
        (-250.0, 250.0),
        "Quadrotor.fmu: wind velocity, north component (NED: where the air moves to)",
    ),
    real(
        "wind_e",
        13,
        "m/s",
        0.0,
        (-250.0, 250.0),
        "Quadrotor.fmu: wind velocity, east component",
    ),
    real(
        "wind_d",
        14,
        "m/s",
        0.0,
        (-250.0, 250.0),
        "Quadrotor.fmu: wind velocity, down component",
    ),
];

/// The index in [`SIGNALS`] of the signal `name`.
pub fn index(name: &str) -> Option<usize> {
    SIGNALS.iter().position(|s| s.name == name)
}

/// The index of the `mode` signal (the one Integer).
pub(crate) const MODE: usize = 6;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_are_the_order_and_mode_is_the_integer() {
        for (i, s) in SIGNALS.iter().enumerate() {
            assert_eq!(s.vr as usize, i + 1, "{}", s.name);
            assert_eq!(index(s.name), Some(i));
            assert_eq!(s.kind == Kind::Integer, i == MODE, "{}", s.name);
            assert!(s.unscheduled >= s.range.0 && s.unscheduled <= s.range.1, "{}", s.name);
        }
        assert_eq!(index("nope"), None);
    }
}
