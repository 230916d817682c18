//! From the file's form to a vehicle: every value checked, converted to SI,
//! the files it names read, the propeller model built and calibrated
//! (docs/VEHICLE.md). A fault names the file, the field, the line and the
//! column; nothing is resolved from a file with a fault.
//!
//! | module | resolves |
//! |---|---|
//! | `airframe` | `[frame]` (layout, arm, spins, mass and inertia given or from the parts, drag), `[motor]`, `[landing_gear]` |
//! | `propeller` | `[propeller]`: the geometry (UIUC, PE0, generic planform, rescaled), the airfoils and sections |
//! | `calibration` | `[calibration]`: static data fitted, sweeps predicted, a fit carried over |
//! | `envelope` | `[loadmap]`: the map's axes, given or derived from the vehicle |
//! | `powertrain` | `[powertrain]`: the motors' constants and the battery |

use std::path::{Path, PathBuf};

use rotor_aero::loadmap::Axes;
use rotor_aero::sources::StandPoint;
use rotor_aero::{BladeElementRotor, CalibrationResult, SweepComparison};
use rotor_aero::{MeasuredPropeller, StaticPoint, Sweep};
use toml::Spanned;

use crate::error::VehicleError;
use crate::file::{self, Raw, Q};
use crate::units::{self, Kind};

mod airframe;
mod calibration;
mod envelope;
mod powertrain;
mod propeller;

use airframe::{airframe, gear, motors};
use calibration::calibrated;
use envelope::envelope;
pub use envelope::envelope_scale;
pub use powertrain::Powertrain;
use propeller::propeller;

/// The frame's layout: the plant's and the autopilot's (`layout` =
/// [`Layout::code`]).
pub use conventions::Layout;

/// Spin of rotor 1 (the others alternate): the paper's is clockwise.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpinPattern {
    /// 1 and 3 clockwise, 2 and 4 counter-clockwise seen from above.
    Paper,
    /// The mirror: 1 and 3 counter-clockwise (the plant's and the
    /// autopilot's `spin_mirrored` = true).
    Mirrored,
}

impl SpinPattern {
    /// The plant's and the autopilot's Boolean parameter `spin_mirrored`.
    pub fn mirrored(self) -> bool {
        self == SpinPattern::Mirrored
    }
}

/// The airframe, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Airframe {
    /// The layout.
    pub layout: Layout,
    /// Centre of mass to each rotor axis \[m\].
    pub arm_length: f64,
    /// Rotor planes above the centre of mass \[m\] (≥ 0; the hubs at
    /// z = −h in body FRD).
    pub rotor_height: f64,
    /// The rotors' spins.
    pub spin: SpinPattern,
    /// Mass \[kg\].
    pub mass: f64,
    /// Principal moments of inertia about x, y, z [kg·m²].
    pub inertia: [f64; 3],
    /// Whether mass and inertia were estimated from components.
    pub from_components: bool,
    /// Drag areas C_D·A along x, y, z \[m²\].
    pub drag_area: [f64; 3],
}

/// The motors, in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motors {
    /// Lag time constant \[s\].
    pub time_constant: f64,
    /// Largest rotor speed [rad/s].
    pub max_speed: f64,
    /// Spin inertia of a rotor [kg·m²].
    pub rotor_inertia: f64,
}

/// The landing gear, in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gear {
    /// Foot radius \[m\].
    pub radius: f64,
    /// Foot depth below the centre of mass \[m\].
    pub depth: f64,
    /// Stiffness per foot \[N/m\], when given.
    pub stiffness: Option<f64>,
    /// Damping per foot [N·s/m], when given.
    pub damping: Option<f64>,
    /// Friction coefficient, when given.
    pub friction_coefficient: Option<f64>,
}

/// How the propeller model was calibrated.
#[derive(Debug, Clone)]
pub enum CalibrationOutcome {
    /// No data given: the airfoil polars as they are (the report says so).
    Uncalibrated,
    /// Fitted on static data.
    Fitted(Box<Fitted>),
}

/// A calibration fitted on static data.
#[derive(Debug, Clone)]
pub struct Fitted {
    /// The fit and its errors on the points fitted.
    pub result: CalibrationResult,
    /// The measured propeller (its static points and sweeps).
    pub measured: MeasuredPropeller,
    /// The points fitted (at or above the lowest speed).
    pub fitted: Vec<StaticPoint>,
    /// Fitted on another propeller and carried over to this one.
    pub carried_over: bool,
    /// Thrust-stand rows, when the data came from a stand.
    pub stand: Option<Vec<StandPoint>>,
    /// The sweeps predicted by the calibrated model of the measured
    /// propeller (never fitted to).
    pub predictions: Vec<SweepComparison>,
    /// The calibrated model of the measured propeller: the one fitted to the
    /// static points and predicting the sweeps (for reports of the fit).
    pub model: BladeElementRotor,
}

/// A vehicle, resolved: what the build needs.
#[derive(Debug, Clone)]
pub struct Vehicle {
    /// The vehicle file.
    pub file: PathBuf,
    /// The FMU's model identifier.
    pub name: String,
    /// One line.
    pub description: String,
    /// The airframe.
    pub airframe: Airframe,
    /// The motors.
    pub motors: Motors,
    /// The landing gear, when described.
    pub gear: Option<Gear>,
    /// The powertrain, when described (the plant's `powertrain` on).
    pub powertrain: Option<Powertrain>,
    /// The propeller model (calibrated when data were given).
    pub rotor: BladeElementRotor,
    /// The calibration.
    pub calibration: CalibrationOutcome,
    /// The load map's axes.
    pub envelope: Axes,
    /// Hover and thrust-to-weight, from the propeller model (sea level).
    pub hover: HoverFigures,
}

/// The vehicle's hover, from the propeller model in static conditions at
/// ISA sea level (ρ = 1.225 kg/m³, g = 9.80665 m/s²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoverFigures {
    /// Static thrust at the motor limit over the weight.
    pub thrust_to_weight: f64,
    /// Rotor speed at which four rotors carry the weight [rad/s].
    pub omega_hover: f64,
    /// Shaft torque of one rotor there [N·m].
    pub hover_torque: f64,
    /// Shaft power of the four rotors there \[W\].
    pub hover_power: f64,
}

/// Reads files relative to the vehicle file, and words faults.
struct Ctx<'a> {
    file: &'a Path,
    text: &'a str,
    dir: PathBuf,
}

type R<T> = Result<T, VehicleError>;

impl Ctx<'_> {
    fn err<T>(&self, span: std::ops::Range<usize>, field: &str, message: impl Into<String>) -> R<T> {
        Err(VehicleError::at(self.file, self.text, span.start, Some(field), message))
    }

    /// A quantity of `kind` at `field`.
    fn q(&self, q: &Q, field: &str, kind: Kind) -> R<f64> {
        let text = match q.get_ref() {
            Raw::Text(t) => t.clone(),
            Raw::Number(x) => format!("{x}"),
        };
        units::parse(&text, kind).or_else(|e| self.err(q.span(), field, e))
    }

    /// A positive quantity.
    fn positive(&self, q: &Q, field: &str, kind: Kind) -> R<f64> {
        let v = self.q(q, field, kind)?;
        if v > 0.0 {
            Ok(v)
        } else {
            self.err(q.span(), field, format!("must be positive (is {v} {})", kind.si()))
        }
    }

    /// A quantity ≥ 0.
    fn non_negative(&self, q: &Q, field: &str, kind: Kind) -> R<f64> {
        let v = self.q(q, field, kind)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            self.err(q.span(), field, format!("must not be negative (is {v} {})", kind.si()))
        }
    }

    /// Three quantities.
    fn three(&self, v: &Spanned<Vec<Q>>, field: &str, kind: Kind, positive: bool) -> R<[f64; 3]> {
        if v.get_ref().len() != 3 {
            return self.err(
                v.span(),
                field,
                format!("needs three values (x, y, z), has {}", v.get_ref().len()),
            );
        }
        let mut out = [0.0; 3];
        for (i, q) in v.get_ref().iter().enumerate() {
            let f = format!("{field}[{i}]");
            out[i] = if positive {
                self.positive(q, &f, kind)?
            } else {
                self.q(q, &f, kind)?
            };
        }
        Ok(out)
    }

    /// The text of a file the vehicle file names (relative to it).
    fn read(&self, name: &Spanned<String>, field: &str) -> R<(String, String)> {
        let path = self.dir.join(name.get_ref());
        let text = std::fs::read_to_string(&path)
            .or_else(|e| self.err(name.span(), field, format!("cannot read {}: {e}", path.display())))?;
        let shown = path
            .file_name()
            .map_or_else(|| name.get_ref().clone(), |n| n.to_string_lossy().into_owned());
        Ok((shown, text))
    }
}

/// Resolve a parsed vehicle file; `file` and `text` are where it came from.
pub fn resolve(v: &file::VehicleFile, file: &Path, text: &str) -> R<Vehicle> {
    let c = Ctx {
        file,
        text,
        dir: file.parent().map_or_else(|| PathBuf::from("."), Path::to_path_buf),
    };
    let name = v.name.get_ref();
    let ident_ok = name
        .chars()
        .next()
        .is_some_and(|ch| ch.is_ascii_alphabetic() || ch == '_')
        && name.chars().all(|ch| ch.is_ascii_alphanumeric() || ch == '_');
    if !ident_ok {
        return c.err(
            v.name.span(),
            "name",
            format!("'{name}' is not a model identifier (letters, digits and _, not starting with a digit)"),
        );
    }
    let airframe = airframe(&c, &v.frame)?;
    let motors = motors(&c, &v.motor)?;
    let gear = v.landing_gear.as_ref().map(|g| gear(&c, g)).transpose()?;
    let powertrain = v
        .powertrain
        .as_ref()
        .map(|p| powertrain::powertrain(&c, p))
        .transpose()?;
    let (geometry, airfoils) = propeller(&c, &v.propeller)?;
    let (rotor, calibration) = calibrated(&c, v, geometry, airfoils)?;
    let envelope = envelope(&c, v.loadmap.as_ref(), &motors, rotor.geometry.radius)?;
    let hover = hover_check(&c, v, &rotor, &airframe, &motors)?;
    Ok(Vehicle {
        file: file.to_path_buf(),
        name: name.clone(),
        description: v
            .description
            .clone()
            .unwrap_or_else(|| format!("the vehicle of {}", file.display())),
        airframe,
        motors,
        gear,
        powertrain,
        rotor,
        calibration,
        envelope,
        hover,
    })
}

/// The thrust-to-weight ratio below which a vehicle is refused: at 1.3 a
/// hover leaves the autopilot 30 % of thrust for control and for tilting.
pub const MIN_THRUST_TO_WEIGHT: f64 = 1.3;

/// Standard gravity [m/s²] and ISA sea-level density [kg/m³], the
/// conditions of the thrust-to-weight check.
const G: f64 = 9.80665;
const RHO: f64 = rotor_aero::REFERENCE_DENSITY;

/// Static thrust of the four rotors at the motor limit, against the weight.
fn hover_check(c: &Ctx, v: &file::VehicleFile, rotor: &BladeElementRotor, a: &Airframe, m: &Motors) -> R<HoverFigures> {
    let solve = |omega: f64| {
        rotor
            .solve(&rotor_aero::RotorCondition {
                omega,
                v_inplane: 0.0,
                v_axial: 0.0,
                rho: RHO,
            })
            .map(|s| s.loads)
    };
    let at_max = solve(m.max_speed).or_else(|e| c.err(v.propeller.span(), "propeller", e))?;
    let weight = a.mass * G;
    let thrust_to_weight = 4.0 * at_max.thrust / weight;
    if thrust_to_weight < MIN_THRUST_TO_WEIGHT {
        return c.err(
            v.motor.get_ref().max_speed.span(),
            "motor.max_speed",
            format!(
                "the vehicle cannot fly: at {:.0} rad/s the four rotors give {:.2} N of static thrust (sea level), {:.2} times its weight of {:.2} N; at least {MIN_THRUST_TO_WEIGHT} is needed",
                m.max_speed,
                4.0 * at_max.thrust,
                thrust_to_weight,
                weight
            ),
        );
    }
    // hover speed: bisection on the static thrust (monotonic in Ω)
    let (mut lo, mut hi) = (0.0, m.max_speed);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let t = solve(mid)
            .or_else(|e| c.err(v.propeller.span(), "propeller", e))?
            .thrust;
        if 4.0 * t < weight {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let omega_hover = 0.5 * (lo + hi);
    let q = solve(omega_hover)
        .or_else(|e| c.err(v.propeller.span(), "propeller", e))?
        .torque;
    Ok(HoverFigures {
        thrust_to_weight,
        omega_hover,
        hover_torque: q,
        hover_power: 4.0 * q * omega_hover,
    })
}

/// The sweeps of a fitted calibration, for reports.
pub fn sweeps_of(outcome: &CalibrationOutcome) -> &[Sweep] {
    match outcome {
        CalibrationOutcome::Uncalibrated => &[],
        CalibrationOutcome::Fitted(f) => &f.measured.sweeps,
    }
}
