//! The flights near surfaces and in turbulence: the built-in scenarios
//! (`scenarios`, the files of `examples/scenarios/`) and the
//! variants flown from them, in one list that `quadrotor-fmu demo
//! --confined` draws and tabulates and `crates/cli/tests/confined_scenarios.rs`
//! checks against the design targets (docs/ARCHITECTURE.md §2.6–2.7 for the surfaces and the gear,
//! §14 for the wind).
//!
//! Each flight is judged by the autopilot's altitude error, altitude −
//! `altitude_hold` \[m\]: the altitude loop's own reference, so a hover
//! that the surfaces push up or down shows as the error the loop has not
//! yet taken out.

use cosim::{Recording, Scenario};

type Result<T> = std::result::Result<T, String>;

/// Rotor radius R of the default vehicle \[m\] (the paper's 15″ propeller):
/// the hover heights below are fractions of its diameter.
pub(crate) const ROTOR_RADIUS: f64 = quadrotor_plant::DEFAULT_ROTOR_RADIUS;

/// One flight of the set.
#[derive(Debug, Clone)]
pub struct Flight {
    /// A short key: the stem of the flight's CSV and figure.
    pub key: &'static str,
    /// What is flown, for tables and legends.
    pub title: &'static str,
    /// The scenario, with the variant's start values applied.
    pub scenario: Scenario,
    /// Start of the steady window \[s\]: the error from here to the end is
    /// the flight's steady error (after the start transient, which for a
    /// hover switched on near a surface is the thrust step the surface
    /// factor is, taken out by the altitude loop's integral in about 10 s).
    pub steady_from: f64,
}

/// A hover variant of `hover_near_ground.toml`: start altitude `h` \[m\],
/// with or without the landing gear, under a ceiling at `ceiling` \[m\].
fn hover(base: &Scenario, h: f64, gear: bool, ceiling: Option<f64>) -> Result<Scenario> {
    let mut s = base.clone();
    let e = |e: cosim::Error| e.to_string();
    s.set_start("plant", "z0", -h).map_err(e)?;
    s.set_start("plant", "ground_contact", gear).map_err(e)?;
    if let Some(c) = ceiling {
        s.set_start("plant", "ceiling_present", true).map_err(e)?;
        s.set_start("plant", "ceiling_altitude", c).map_err(e)?;
    }
    Ok(s)
}

/// The flights, in the order flown, from the built-in scenarios (the files
/// of `examples/scenarios/`):
/// * `hover_0_5m`: `hover_near_ground.toml` as it is, 0.5 m above the
///   ground with the gear modelled (its feet do not touch);
/// * `hover_0_2d`, `hover_0_5d`, `hover_1d`: the same at 0.2, 0.5 and 1
///   rotor diameter D = 2R (no gear: the feet would be below the ground;
///   at 0.2 D, z/R = 0.4, the model is clamped at z/R = 0.5 and the plant
///   warns);
/// * `ceiling_0_5d`: 0.5 D below a ceiling at 3 m;
/// * `takeoff`: `takeoff_from_ground.toml`, from rest on the gear to 1 m;
/// * `table_edge`: `table_edge_pass.toml`, 1 m/s at 1 m over a 0.5 m table;
/// * `turbulence`: `hover_turbulence.toml`, with Wind.fmu, for `turbulence_duration` \[s\]
///   (the file's 60 s, or fewer for a test).
pub fn flights(turbulence_duration: Option<f64>) -> Result<Vec<Flight>> {
    let d = 2.0 * ROTOR_RADIUS;
    let scenario = |name: &str| crate::scenarios::builtin(name).expect("a built-in scenario");
    let near_ground = scenario("hover_near_ground")?;
    let mut turbulence = scenario("hover_turbulence")?;
    if let Some(t) = turbulence_duration {
        turbulence.duration = t;
    }
    let flight = |key, title, scenario, steady_from| Flight {
        key,
        title,
        scenario,
        steady_from,
    };
    Ok(vec![
        flight("hover_0_5m", "hover 0.5 m above the ground", near_ground.clone(), 10.0),
        flight(
            "hover_0_2d",
            "hover 0.2 D above the ground (clamped at z/R = 0.5)",
            hover(&near_ground, 0.2 * d, false, None)?,
            10.0,
        ),
        flight(
            "hover_0_5d",
            "hover 0.5 D above the ground",
            hover(&near_ground, 0.5 * d, false, None)?,
            10.0,
        ),
        flight(
            "hover_1d",
            "hover 1 D above the ground",
            hover(&near_ground, d, false, None)?,
            10.0,
        ),
        flight(
            "ceiling_0_5d",
            "hover 0.5 D below a ceiling at 3 m",
            hover(&near_ground, 3.0 - 0.5 * d, false, Some(3.0))?,
            10.0,
        ),
        flight(
            "takeoff",
            "take-off from the ground to 1 m",
            scenario("takeoff_from_ground")?,
            10.0,
        ),
        flight(
            "table_edge",
            "1 m/s pass over a 0.5 m table edge at 1 m",
            scenario("table_edge_pass")?,
            3.0,
        ),
        flight(
            "turbulence",
            "hover at 50 m in moderate turbulence (W20 = 30 kt)",
            turbulence,
            2.0,
        ),
    ])
}

/// The altitude error of `r`, a recording of `f`: altitude −
/// altitude_hold \[m\] at each recorded time (columns `plant.altitude`,
/// `autopilot.altitude_hold`, which every scenario file of the set records).
pub(crate) fn altitude_error(f: &Flight, r: &Recording) -> Result<Vec<f64>> {
    let col = |n: &str| {
        r.column(n)
            .ok_or_else(|| format!("{}: the recording has no column {n}", f.scenario.source.display()))
    };
    let (h, hold) = (col("plant.altitude")?, col("autopilot.altitude_hold")?);
    Ok(h.iter().zip(&hold).map(|(h, r)| h - r).collect())
}

/// The altitude error figures of one flight \[m\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AltitudeError {
    /// Largest |error| over the whole flight (the start transient included).
    pub max: f64,
    /// Largest |error| from [`Flight::steady_from`] to the end.
    pub steady: f64,
    /// Largest |error| over the last 2 s.
    pub end: f64,
    /// Root mean square of the error from [`Flight::steady_from`] to the end.
    pub steady_rms: f64,
}

impl AltitudeError {
    /// The figures of `r`, a recording of `f`.
    pub fn of(f: &Flight, r: &Recording) -> Result<AltitudeError> {
        let e = altitude_error(f, r)?;
        let t_end = r.time.last().copied().unwrap_or(0.0);
        let from = |t0: f64| r.time.iter().position(|&t| t >= t0).unwrap_or(r.time.len());
        let peak = |k: usize| e[k..].iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let k = from(f.steady_from);
        let tail = &e[k..];
        if tail.is_empty() {
            return Err(format!(
                "{}: {}: the recording ends at {t_end} s, before its steady window from {} s",
                f.scenario.source.display(),
                f.key,
                f.steady_from
            ));
        }
        Ok(AltitudeError {
            max: peak(0),
            steady: peak(k),
            end: peak(from(t_end - 2.0)),
            steady_rms: (tail.iter().map(|x| x * x).sum::<f64>() / tail.len() as f64).sqrt(),
        })
    }
}
