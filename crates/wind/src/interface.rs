//! The FMI variable table of Wind.fmu (docs/ARCHITECTURE.md §14): the one
//! source from which fmi2Get*/fmi2Set*, modelDescription.xml and
//! documentation/index.html are generated.
//!
//! Value references: the input `altitude` 1 (Quadrotor.fmu's output of that
//! name), outputs 100–111 (`wind_n, wind_e, wind_d` first: Quadrotor.fmu's
//! inputs of those names), parameters 200–216. Every parameter is `fixed`:
//! the turbulence is seeded and its states drawn at
//! fmi2ExitInitializationMode. Setters refuse a value out of its range
//! (bounds in the table, checked by the export layer, and again here),
//! naming the variable; what depends on two parameters is checked at
//! fmi2ExitInitializationMode.

use std::sync::OnceLock;

use fmi_export::fmi2::model_description::{DefaultExperiment, UnitDefinition};
use fmi_export::variables::{row, Dependencies, Variability, Variable, VariableTable};
use fmi_export::Interface;

use crate::model::{Wind, WIND_RANGE};
use crate::shear;

type W = Wind;

/// The bound of the steady wind's and the gust's speeds: with the
/// turbulence, their sum stays inside the plant's ±250 m/s wind range.
const MAX_SPEED: f64 = 100.0;

/// Every output depends, at initialization, on the altitude and the
/// parameters (declaring too many is the safe error, §5.3).
const ON_ALL: Dependencies = Dependencies::AllKnownsExcept(&[]);

/// Refuse a value outside [min, max] (the layer does too; a model used
/// without it — a test, the master in-process — gets the same message).
fn within(x: f64, min: f64, max: f64) -> Result<f64, String> {
    if x.is_finite() && x >= min && x <= max {
        Ok(x)
    } else {
        Err(format!("value {x} is out of its range [{min}, {max}]"))
    }
}

#[allow(clippy::too_many_arguments)]
fn param(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    (min, max): (f64, f64),
    description: &'static str,
    get: fn(&W) -> f64,
    set: fn(&mut W, f64) -> Result<(), String>,
) -> Variable<W> {
    let range = |x: f64| x.is_finite().then_some(x);
    let mut v = row::parameter(
        name,
        vr,
        Variability::Fixed,
        unit,
        (range(min), range(max)),
        description,
        get,
        set,
    );
    if unit == "rad" {
        v.display_unit = Some("deg");
    }
    v
}

fn switch(
    name: &'static str,
    vr: u32,
    description: &'static str,
    get: fn(&W) -> bool,
    set: fn(&mut W, bool) -> Result<(), String>,
) -> Variable<W> {
    row::boolean_parameter(name, vr, Variability::Fixed, description, get, set)
}

fn output(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    get: fn(&W) -> f64,
) -> Variable<W> {
    row::output(name, vr, unit, description, get, ON_ALL)
}

/// A wind component: with the range of the plant's input it drives.
fn wind(name: &'static str, vr: u32, description: &'static str, get: fn(&W) -> f64) -> Variable<W> {
    Variable {
        min: Some(-WIND_RANGE),
        max: Some(WIND_RANGE),
        ..output(name, vr, "m/s", description, get)
    }
}

fn variables() -> Vec<Variable<W>> {
    let mut v = Vec::new();
    macro_rules! real {
        ($name:literal, $vr:literal, $unit:literal, $min:expr, $max:expr, $desc:literal, $field:ident) => {
            v.push(param(
                $name,
                $vr,
                $unit,
                ($min, $max),
                $desc,
                |m| m.parameters.$field,
                |m, x| {
                    m.parameters.$field = within(x, $min, $max)?;
                    Ok(())
                },
            ))
        };
    }
    macro_rules! boolean {
        ($name:literal, $vr:literal, $desc:literal, $field:ident) => {
            v.push(switch(
                $name,
                $vr,
                $desc,
                |m| m.parameters.$field,
                |m, x| {
                    m.parameters.$field = x;
                    Ok(())
                },
            ))
        };
    }
    // ----- input -----
    v.push(Variable {
        min: Some(-1e6),
        max: Some(1e6),
        ..row::input_field::<W>(
            "altitude",
            1,
            "m",
            "Altitude h = -z of the vehicle (Quadrotor.fmu's output of that name): the height of the shear profile and of the turbulence scales",
            fmi_export::real_field!(|m: &W| m.altitude, |m: &mut W| m.altitude),
        )
    });
    // ----- outputs -----
    v.push(wind(
        "wind_n",
        100,
        "Wind velocity, north component (NED: where the air moves to): the sum of the components",
        |m| m.out.wind[0],
    ));
    v.push(wind("wind_e", 101, "Wind velocity, east component (NED)", |m| {
        m.out.wind[1]
    }));
    v.push(wind("wind_d", 102, "Wind velocity, down component (NED)", |m| {
        m.out.wind[2]
    }));
    v.push(output(
        "mean_wind_speed",
        103,
        "m/s",
        "Steady wind speed at the altitude (with the shear profile when wind_shear is on; 0 when steady_wind is off)",
        |m| m.out.mean_speed,
    ));
    v.push(output(
        "gust_speed",
        104,
        "m/s",
        "Speed of the 1-cosine discrete gust (0 when gust is off)",
        |m| m.out.gust_speed,
    ));
    v.push(output(
        "turbulence_u",
        105,
        "m/s",
        "Dryden turbulence along the mean wind's direction (horizontal; 0 when turbulence is off)",
        |m| m.out.turbulence[0],
    ));
    v.push(output(
        "turbulence_v",
        106,
        "m/s",
        "Dryden turbulence across the mean wind, horizontal, 90 deg to its right",
        |m| m.out.turbulence[1],
    ));
    v.push(output(
        "turbulence_w",
        107,
        "m/s",
        "Dryden turbulence, vertical (positive down)",
        |m| m.out.turbulence[2],
    ));
    v.push(output(
        "sigma_u",
        108,
        "m/s",
        "Turbulence intensity sigma_u = sigma_v at the altitude (0 when turbulence is off)",
        |m| m.out.sigma_u,
    ));
    v.push(output(
        "sigma_w",
        109,
        "m/s",
        "Turbulence intensity sigma_w = 0.1 W20 (0 when turbulence is off)",
        |m| m.out.sigma_w,
    ));
    v.push(output(
        "length_u",
        110,
        "m",
        "Turbulence scale length L_u = L_v at the altitude",
        |m| m.out.length_u,
    ));
    v.push(output(
        "length_w",
        111,
        "m",
        "Turbulence scale length L_w = h at the altitude",
        |m| m.out.length_w,
    ));
    // ----- steady wind and shear -----
    boolean!(
        "steady_wind",
        200,
        "Switch: the steady wind of wind_speed from wind_direction",
        steady_wind
    );
    real!(
        "wind_speed",
        201,
        "m/s",
        0.0,
        MAX_SPEED,
        "Steady wind speed (at reference_height when wind_shear is on)",
        wind_speed
    );
    real!("wind_direction", 202, "rad", -10.0, 10.0, "Direction the steady wind blows FROM, clockwise from north (meteorological: 0 = a north wind, blowing south); also the axis of turbulence_u", wind_direction);
    real!(
        "reference_height",
        203,
        "m",
        shear::H_MIN,
        shear::H_MAX,
        "Height at which wind_speed holds when wind_shear is on (MIL-F-8785C: 20 ft = 6.096 m)",
        reference_height
    );
    boolean!("wind_shear", 204, "Switch: the steady wind follows the log law U(h) = wind_speed ln(h/z0)/ln(reference_height/z0) (MIL-F-8785C; h clamped to [3, 1000] ft)", wind_shear);
    real!("roughness_length", 205, "m", 1e-5, 0.9, "Surface roughness length z0 of the log law, below 3 ft (MIL-F-8785C: 0.15 ft = 0.04572 m for Category C flight phases, 2 ft otherwise)", roughness_length);
    // ----- gust -----
    boolean!("gust", 206, "Switch: the 1-cosine discrete gust (MIL-F-8785C)", gust);
    real!(
        "gust_amplitude",
        207,
        "m/s",
        0.0,
        MAX_SPEED,
        "Gust amplitude v_m (its peak speed)",
        gust_amplitude
    );
    real!(
        "gust_length",
        208,
        "m",
        1e-3,
        1e5,
        "Gust length d_m: distance from the gust's start to its peak; it is over after 2 d_m, crossed at airspeed",
        gust_length
    );
    real!(
        "gust_start",
        209,
        "s",
        -1e9,
        1e9,
        "Time at which the gust starts",
        gust_start
    );
    real!(
        "gust_direction",
        210,
        "rad",
        -10.0,
        10.0,
        "Direction the gust blows FROM, clockwise from north (as wind_direction)",
        gust_direction
    );
    real!(
        "gust_elevation",
        211,
        "rad",
        -std::f64::consts::FRAC_PI_2,
        std::f64::consts::FRAC_PI_2,
        "Angle below the horizontal of the direction the gust blows to (pi/2: a downdraft, -pi/2: an updraft)",
        gust_elevation
    );
    // ----- turbulence -----
    boolean!(
        "turbulence",
        212,
        "Switch: Dryden turbulence, low-altitude form (MIL-F-8785C; altitude clamped to [10, 1000] ft)",
        turbulence
    );
    real!("turbulence_w20", 213, "m/s", 0.0, 50.0, "Turbulence intensity as the wind speed W20 at 20 ft: sigma_w = 0.1 W20 (15 kt = 7.72 m/s light, 30 kt = 15.43 m/s moderate, 45 kt = 23.15 m/s severe)", turbulence_w20);
    real!("airspeed", 214, "m/s", 0.1, 300.0, "Speed V of the vehicle relative to the air mass: turns the turbulence's and the gust's lengths into times (Taylor's frozen turbulence); for a hover in a mean wind, that wind's speed", airspeed);
    v.push(row::integer_parameter(
        "seed",
        215,
        Variability::Fixed,
        (None, None),
        "Seed of the turbulence's white noise (xoshiro256** seeded by splitmix64): the same seed gives the same turbulence in every importer",
        |m| m.parameters.seed,
        |m, x| {
            m.parameters.seed = x;
            Ok(())
        },
    ));
    real!("internal_step", 216, "s", 1e-6, 1.0, "Sample time of the wind: the outputs are the wind at the last grid point t0 + k*internal_step at or before the communication point (any communication step is taken, the remainder carried)", internal_step);
    v
}

/// The units (SI base-unit exponents kg, m, s, A, K, mol, cd, rad).
pub(crate) fn units() -> Vec<UnitDefinition> {
    fmi_export::units::named(&["m", "m/s", "s", "rad"])
}

/// The model's interface, built once per process (immutable afterwards).
pub(crate) fn interface() -> &'static Interface<Wind> {
    static CELL: OnceLock<Interface<Wind>> = OnceLock::new();
    Interface::cached(&CELL, || {
        Interface::build(
            VariableTable::new(variables()),
            units(),
            DefaultExperiment {
                start_time: 0.0,
                stop_time: 20.0,
                tolerance: 1e-6,
                step_size: 1e-3,
            },
            &Wind::default(),
        )
    })
}

/// The model's part of documentation/index.html.
pub const DOCUMENTATION_HTML: &str = include_str!("wind_doc.html");

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_export::variables::{Access, Causality};

    #[test]
    fn the_outputs_are_named_after_the_plants_wind_inputs() {
        let t = &interface().table;
        for (name, vr) in [("wind_n", 100), ("wind_e", 101), ("wind_d", 102)] {
            let v = t.by_name(name).unwrap();
            assert_eq!((v.vr, v.causality, v.unit), (vr, Causality::Output, Some("m/s")));
        }
        let h = t.by_name("altitude").unwrap();
        assert_eq!((h.causality, h.unit), (Causality::Input, Some("m")));
    }

    #[test]
    fn bad_parameters_are_refused_naming_the_fault() {
        let t = &interface().table;
        let set = |name: &str, x: f64| -> Result<(), String> {
            let mut m = Wind::default();
            match &t.by_name(name).unwrap().access {
                Access::Real { set: Some(set), .. } => set(&mut m, x),
                _ => panic!("{name}"),
            }
        };
        for (name, x) in [
            ("turbulence_w20", -1.0),
            ("internal_step", 0.0),
            ("internal_step", -1e-3),
            ("airspeed", 0.0),
            ("wind_speed", f64::NAN),
            ("gust_amplitude", -0.5),
            ("gust_length", 0.0),
        ] {
            let e = set(name, x).unwrap_err();
            assert!(e.contains(&format!("{x}")) && e.contains("range"), "{name}: {e}");
        }
        assert!(set("turbulence_w20", 15.0).is_ok());
        // the altitude is a plain field: its range is the table's, which the
        // export layer checks before the store (finite and within it)
        let h = t.by_name("altitude").unwrap();
        assert_eq!((h.min, h.max), (Some(-1e6), Some(1e6)));
        // the defaults pass the table's own check
        t.check_values(&Wind::default()).unwrap();
    }
}
