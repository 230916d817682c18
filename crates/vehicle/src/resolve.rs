//! From the file's form to a vehicle: every value checked, converted to SI,
//! the files it names read, the propeller model built and calibrated
//! (docs/VEHICLE.md). A fault names the file, the field, the line and the
//! column; nothing is resolved from a file with a fault.

use std::path::{Path, PathBuf};

use rotor_aero::loadmap::Axes;
use rotor_aero::sources::{self, StandColumn, StandPoint};
use rotor_aero::PropellerGeometry;
use rotor_aero::{calibrate, predict_sweeps, CalibrationResult, SweepComparison};
use rotor_aero::{Airfoil, PolarTable};
use rotor_aero::{BladeElementRotor, Calibration, Discretization};
use rotor_aero::{MeasuredPropeller, StaticPoint, Sweep};
use toml::Spanned;

use crate::error::VehicleError;
use crate::file::{self, Raw, Q};
use crate::units::{self, Kind};

/// The frame's layout.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// Rotors on the diagonals: 1 front-right, 2 rear-right, 3 rear-left,
    /// 4 front-left (docs/ARCHITECTURE.md §1.3).
    X,
}

/// Spin of rotor 1 (the others alternate): the paper's is clockwise.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpinPattern {
    /// 1 and 3 clockwise, 2 and 4 counter-clockwise seen from above.
    Paper,
    /// The mirror: 1 and 3 counter-clockwise.
    Mirrored,
}

/// The airframe, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Airframe {
    /// The layout.
    pub layout: Layout,
    /// Centre of mass to each rotor axis \[m\].
    pub arm_length: f64,
    /// Rotor planes above the centre of mass \[m\].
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
const RHO: f64 = 1.225;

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

fn airframe(c: &Ctx, f: &Spanned<file::Frame>) -> R<Airframe> {
    let fr = f.get_ref();
    let layout = match fr.layout.as_ref().map(|l| (l.get_ref().as_str(), l.span())) {
        None | Some(("x", _)) => Layout::X,
        Some(("+", span)) => {
            return c.err(
                span,
                "frame.layout",
                "the \"+\" layout is not supported by this version of the plant and the autopilot (their mixer is the paper's \"x\")",
            )
        }
        Some((other, span)) => return c.err(span, "frame.layout", format!("'{other}' is not a layout: \"x\" or \"+\"")),
    };
    let Some(arm) = &fr.arm_length else {
        return c.err(
            f.span(),
            "frame.arm_length",
            "missing: the distance from the centre of mass to each rotor axis",
        );
    };
    let arm_length = c.positive(arm, "frame.arm_length", Kind::Length)?;
    let rotor_height = fr
        .rotor_height
        .as_ref()
        .map(|q| c.q(q, "frame.rotor_height", Kind::Length))
        .transpose()?
        .unwrap_or(0.0);
    if rotor_height != 0.0 {
        let span = fr.rotor_height.as_ref().expect("given").span();
        return c.err(
            span,
            "frame.rotor_height",
            "a rotor plane off the centre of mass is not supported by this version of the plant (its rotors are in the body x-y plane): give 0 m or leave it out",
        );
    }
    let spin = match &fr.spin {
        None => SpinPattern::Paper,
        Some(s) => {
            let words: Vec<&str> = s.get_ref().iter().map(|w| w.get_ref().as_str()).collect();
            match words.as_slice() {
                ["cw", "ccw", "cw", "ccw"] => SpinPattern::Paper,
                ["ccw", "cw", "ccw", "cw"] => SpinPattern::Mirrored,
                _ => {
                    return c.err(
                        s.span(),
                        "frame.spin",
                        "the spins of rotors 1-4 must alternate: [\"cw\", \"ccw\", \"cw\", \"ccw\"] (the paper's) or [\"ccw\", \"cw\", \"ccw\", \"cw\"]",
                    )
                }
            }
        }
    };
    if spin == SpinPattern::Mirrored {
        return c.err(
            fr.spin.as_ref().expect("given").span(),
            "frame.spin",
            "mirrored spins are not supported by this version of the plant and the autopilot: give [\"cw\", \"ccw\", \"cw\", \"ccw\"] (rotor 1 front-right clockwise)",
        );
    }
    let (mass, inertia, from_components) = mass_properties(c, f)?;
    let drag_area = {
        let d = c.three(&fr.drag_areas, "frame.drag_areas", Kind::Area, false)?;
        if let Some(i) = d.iter().position(|x| *x < 0.0) {
            return c.err(
                fr.drag_areas.get_ref()[i].span(),
                &format!("frame.drag_areas[{i}]"),
                "must not be negative",
            );
        }
        d
    };
    Ok(Airframe {
        layout,
        arm_length,
        rotor_height,
        spin,
        mass,
        inertia,
        from_components,
        drag_area,
    })
}

/// Mass and principal inertia: given, or from the components (point masses
/// and uniform boxes about their common centre of mass; the products of
/// inertia are checked to be negligible, as the plant takes principal axes
/// along the body axes).
fn mass_properties(c: &Ctx, f: &Spanned<file::Frame>) -> R<(f64, [f64; 3], bool)> {
    let fr = f.get_ref();
    match (&fr.mass, &fr.inertia, fr.component.is_empty()) {
        (Some(m), Some(i), true) => {
            let mass = c.positive(m, "frame.mass", Kind::Mass)?;
            let inertia = c.three(i, "frame.inertia", Kind::Inertia, true)?;
            let [a, b, cc] = inertia;
            if a + b < cc || b + cc < a || a + cc < b {
                return c.err(i.span(), "frame.inertia", format!(
                    "({a}, {b}, {cc}) kg·m² violate the triangle inequality (Ixx + Iyy >= Izz, ...): no rigid body has them"
                ));
            }
            Ok((mass, inertia, false))
        }
        (None, None, false) => {
            let mut parts = Vec::new();
            for (k, comp) in fr.component.iter().enumerate() {
                let p = comp.get_ref();
                let at = |s: &str| format!("frame.component[{k}].{s}");
                let m = c.positive(&p.mass, &at("mass"), Kind::Mass)?;
                let pos = c.three(&p.position, &at("position"), Kind::Length, false)?;
                let size = p
                    .size
                    .as_ref()
                    .map(|s| c.three(s, &at("size"), Kind::Length, true))
                    .transpose()?;
                parts.push((m, pos, size));
            }
            let mass: f64 = parts.iter().map(|p| p.0).sum();
            let mut cg = [0.0; 3];
            for (m, pos, _) in &parts {
                for i in 0..3 {
                    cg[i] += m * pos[i] / mass;
                }
            }
            let mut j = [[0.0f64; 3]; 3];
            for (m, pos, size) in &parts {
                let d = [pos[0] - cg[0], pos[1] - cg[1], pos[2] - cg[2]];
                let d2 = d.iter().map(|x| x * x).sum::<f64>();
                for a in 0..3 {
                    for b in 0..3 {
                        j[a][b] += m * (if a == b { d2 } else { 0.0 } - d[a] * d[b]);
                    }
                }
                if let Some(s) = size {
                    // a uniform box about its own centre
                    j[0][0] += m * (s[1] * s[1] + s[2] * s[2]) / 12.0;
                    j[1][1] += m * (s[0] * s[0] + s[2] * s[2]) / 12.0;
                    j[2][2] += m * (s[0] * s[0] + s[1] * s[1]) / 12.0;
                }
            }
            let diag = [j[0][0], j[1][1], j[2][2]];
            let largest = diag.iter().copied().fold(0.0f64, f64::max);
            let off = j[0][1].abs().max(j[0][2].abs()).max(j[1][2].abs());
            if off > 0.01 * largest {
                return c.err(f.span(), "frame.component", format!(
                    "the components' products of inertia (up to {off:.3e} kg·m², {:.1} % of the largest moment) are not negligible: the plant takes the body axes as principal axes; place the components symmetrically or give frame.inertia",
                    100.0 * off / largest
                ));
            }
            if diag.iter().any(|x| *x <= 0.0) {
                return c.err(
                    f.span(),
                    "frame.component",
                    "the components give a zero moment of inertia: give them sizes or spread them out",
                );
            }
            Ok((mass, diag, true))
        }
        (_, _, false) => c.err(
            f.span(),
            "frame.component",
            "give either mass and inertia, or components to compute them from, not both",
        ),
        (None, _, true) => c.err(
            f.span(),
            "frame.mass",
            "missing (give mass and inertia, or [[frame.component]])",
        ),
        (Some(_), None, true) => c.err(
            f.span(),
            "frame.inertia",
            "missing (three principal moments, or [[frame.component]])",
        ),
    }
}

fn motors(c: &Ctx, m: &Spanned<file::Motor>) -> R<Motors> {
    let mo = m.get_ref();
    Ok(Motors {
        time_constant: c.non_negative(&mo.time_constant, "motor.time_constant", Kind::Time)?,
        max_speed: c.positive(&mo.max_speed, "motor.max_speed", Kind::AngularSpeed)?,
        rotor_inertia: c.positive(&mo.rotor_inertia, "motor.rotor_inertia", Kind::Inertia)?,
    })
}

fn gear(c: &Ctx, g: &Spanned<file::LandingGear>) -> R<Gear> {
    let gg = g.get_ref();
    let friction_coefficient = match &gg.friction_coefficient {
        Some(f) if !(*f.get_ref() >= 0.0 && f.get_ref().is_finite()) => {
            return c.err(f.span(), "landing_gear.friction_coefficient", "must be a number >= 0")
        }
        f => f.as_ref().map(|f| *f.get_ref()),
    };
    Ok(Gear {
        radius: c.positive(&gg.radius, "landing_gear.radius", Kind::Length)?,
        depth: c.positive(&gg.depth, "landing_gear.depth", Kind::Length)?,
        stiffness: gg
            .stiffness
            .as_ref()
            .map(|q| c.positive(q, "landing_gear.stiffness", Kind::Stiffness))
            .transpose()?,
        damping: gg
            .damping
            .as_ref()
            .map(|q| c.non_negative(q, "landing_gear.damping", Kind::Damping))
            .transpose()?,
        friction_coefficient,
    })
}

/// The built-in airfoils by name.
fn builtin_airfoil(name: &str) -> Option<Airfoil> {
    match name {
        "eppler_e63" => Some(rotor_aero::eppler_e63()),
        "clark_y" => Some(rotor_aero::clark_y()),
        _ => None,
    }
}

/// The geometry of `g` (for a propeller of diameter `diameter`), its name
/// and source.
fn geometry(
    c: &Ctx,
    g: &Spanned<file::Geometry>,
    field: &str,
    diameter: f64,
    blades: u32,
    name: Option<&str>,
) -> R<PropellerGeometry> {
    let gg = g.get_ref();
    let given = [gg.uiuc.is_some(), gg.apc_pe0.is_some()].iter().filter(|x| **x).count();
    let pitch = gg
        .pitch
        .as_ref()
        .map(|q| c.positive(q, &format!("{field}.pitch"), Kind::Length))
        .transpose()?;
    let (stations, default_name, default_source, file_blades) = if let Some(f) = &gg.uiuc {
        let (shown, text) = c.read(f, &format!("{field}.uiuc"))?;
        let s = sources::uiuc_geometry(&shown, &text).or_else(|e| c.err(f.span(), &format!("{field}.uiuc"), e))?;
        (s, shown.clone(), format!("UIUC geometry file {shown}"), None)
    } else if let Some(f) = &gg.apc_pe0 {
        let (shown, text) = c.read(f, &format!("{field}.apc_pe0"))?;
        let b = sources::apc_pe0(&shown, &text).or_else(|e| c.err(f.span(), &format!("{field}.apc_pe0"), e))?;
        if (b.radius - 0.5 * diameter).abs() > 1e-3 * diameter {
            return c.err(
                f.span(),
                &format!("{field}.apc_pe0"),
                format!(
                    "the file is of a propeller of {:.3} in diameter, the vehicle's is {:.3} in",
                    2.0 * b.radius / 0.0254,
                    diameter / 0.0254
                ),
            );
        }
        (
            b.stations,
            shown.clone(),
            format!("APC PE0 file {shown}"),
            Some(b.blades),
        )
    } else {
        let Some(p) = pitch else {
            return c.err(
                g.span(),
                field,
                "give one of uiuc (a geometry file), apc_pe0 (an APC PE0 file) or pitch (a generic planform)",
            );
        };
        let s = sources::generic_planform(diameter, p);
        (
            s,
            format!("{:.3}x{:.3} generic", diameter / 0.0254, p / 0.0254),
            format!(
                "generic planform: the APC 11x4.7SF's measured c/R (UIUC Vol. 1), blade angles of a {:.3} in pitch helix",
                p / 0.0254
            ),
            None,
        )
    };
    if given > 1 {
        return c.err(g.span(), field, "give only one of uiuc and apc_pe0");
    }
    if let Some(fb) = file_blades {
        if fb != blades {
            return c.err(
                g.span(),
                field,
                format!("the PE0 file's propeller has {fb} blades, the vehicle's {blades}"),
            );
        }
    }
    let (r, chord, beta) = stations;
    let base = PropellerGeometry {
        name: gg.from_name.clone().unwrap_or_else(|| default_name.clone()),
        source: gg.source.clone().unwrap_or(default_source),
        radius: 0.5 * diameter,
        blades,
        sections: sources::apc_sections(r[0]),
        r,
        chord,
        beta_deg: beta,
    };
    let geometry = match (
        &gg.from_diameter,
        &gg.from_pitch,
        gg.uiuc.is_some() || gg.apc_pe0.is_some(),
    ) {
        (Some(fd), Some(fp), true) => {
            let from_d = c.positive(fd, &format!("{field}.from_diameter"), Kind::Length)?;
            let from_p = c.positive(fp, &format!("{field}.from_pitch"), Kind::Length)?;
            let Some(p) = pitch else {
                return c.err(
                    g.span(),
                    &format!("{field}.pitch"),
                    "missing: the pitch to rescale the file's blade angles to",
                );
            };
            let inch = |x: f64| x / 0.0254;
            let name = name
                .map(str::to_owned)
                .unwrap_or_else(|| format!("{}x{} (derived from {})", inch(diameter), inch(p), base.name));
            let source = format!(
                "derived: {} measured c/R kept, D = {} in, tan(beta) scaled by ({}/{})/({}/{}) for a {} in pitch",
                base.name,
                inch(diameter),
                inch(p),
                inch(diameter),
                inch(from_p),
                inch(from_d),
                inch(p)
            );
            base.rescaled(&name, &source, diameter, (p / diameter) / (from_p / from_d))
        }
        (None, None, _) => {
            if pitch.is_some() && given == 1 {
                return c.err(
                    g.span(),
                    &format!("{field}.pitch"),
                    "a pitch with a geometry file rescales it: give from_diameter and from_pitch too",
                );
            }
            PropellerGeometry {
                name: name.map(str::to_owned).unwrap_or(base.name.clone()),
                ..base
            }
        }
        _ => {
            return c.err(
                g.span(),
                field,
                "from_diameter and from_pitch go together, with a geometry file",
            )
        }
    };
    geometry.validate().or_else(|e| c.err(g.span(), field, e))?;
    Ok(geometry)
}

fn propeller(c: &Ctx, p: &Spanned<file::Propeller>) -> R<(PropellerGeometry, Vec<Airfoil>)> {
    let pr = p.get_ref();
    let blades = *pr.blades.get_ref();
    if !(2..=8).contains(&blades) {
        return c.err(
            pr.blades.span(),
            "propeller.blades",
            format!("{blades} blades: 2 to 8 are modelled"),
        );
    }
    let diameter = c.positive(&pr.diameter, "propeller.diameter", Kind::Length)?;
    let mut geometry = geometry(
        c,
        &pr.geometry,
        "propeller.geometry",
        diameter,
        blades,
        pr.name.as_deref(),
    )?;
    let airfoils = match &pr.airfoils {
        None => vec![rotor_aero::eppler_e63(), rotor_aero::clark_y()],
        Some(list) => {
            let mut out = Vec::new();
            for (k, a) in list.get_ref().iter().enumerate() {
                let field = format!("propeller.airfoils[{k}]");
                out.push(match a.get_ref() {
                    file::AirfoilSpec::Builtin(n) => builtin_airfoil(n).map_or_else(
                        || c.err(a.span(), &field, format!("'{n}' is not a built-in airfoil (eppler_e63, clark_y); give {{ name, files }} for your own polars")),
                        Ok,
                    )?,
                    file::AirfoilSpec::Files(f) => {
                        let mut tables = Vec::new();
                        for name in &f.files {
                            let spanned = Spanned::new(a.span(), name.clone());
                            let (shown, text) = c.read(&spanned, &field)?;
                            tables.push(PolarTable::parse_xflr5(&shown, &text).or_else(|e| c.err(a.span(), &field, e))?);
                        }
                        Airfoil::new(&f.name, f.source.as_deref().unwrap_or("polar files of the vehicle"), tables)
                            .or_else(|e| c.err(a.span(), &field, e))?
                    }
                });
            }
            if out.is_empty() {
                return c.err(list.span(), "propeller.airfoils", "no airfoils");
            }
            out
        }
    };
    if let Some(sections) = &pr.sections {
        let edges: Vec<(f64, usize)> = sections
            .get_ref()
            .iter()
            .map(|s| (s.get_ref().to, s.get_ref().airfoil))
            .collect();
        for (k, (s, &(_, a))) in sections.get_ref().iter().zip(&edges).enumerate() {
            if a == 0 || a > airfoils.len() {
                return c.err(
                    s.span(),
                    &format!("propeller.sections[{k}].airfoil"),
                    format!("{a}: the airfoils are numbered 1 to {}", airfoils.len()),
                );
            }
        }
        geometry.sections = sources::sections_from(
            geometry.r[0],
            &edges.iter().map(|&(t, a)| (t, a - 1)).collect::<Vec<_>>(),
        );
        geometry
            .validate()
            .or_else(|e| c.err(sections.span(), "propeller.sections", e))?;
    } else if airfoils.len() != 2 {
        return c.err(
            p.span(),
            "propeller.sections",
            format!("{} airfoils: give the sections that use them", airfoils.len()),
        );
    }
    Ok((geometry, airfoils))
}

/// The lowest rotor speed of the UIUC static points fitted, as the built-in
/// calibration uses (`rotor_aero::CALIBRATION_MIN_RPM`).
const UIUC_MIN_RPM: f64 = rotor_aero::CALIBRATION_MIN_RPM;

fn calibrated(
    c: &Ctx,
    v: &file::VehicleFile,
    geometry: PropellerGeometry,
    airfoils: Vec<Airfoil>,
) -> R<(BladeElementRotor, CalibrationOutcome)> {
    let build = |g: PropellerGeometry, cal: Calibration| {
        BladeElementRotor::new(g, airfoils.clone(), cal, Discretization::default())
    };
    let Some(cal) = &v.calibration else {
        let n = geometry.sections.len();
        let rotor = build(geometry, Calibration::identity(n)).or_else(|e| c.err(v.propeller.span(), "propeller", e))?;
        return Ok((rotor, CalibrationOutcome::Uncalibrated));
    };
    let cf = cal.get_ref();
    let diameter = 2.0 * geometry.radius;
    // the measured propeller: this one, or another whose geometry is given
    let (measured_geometry, measured_diameter) = match (&cf.geometry, &cf.diameter) {
        (Some(g), Some(d)) => {
            let md = c.positive(d, "calibration.diameter", Kind::Length)?;
            (geometry_for_calibration(c, g, md, geometry.blades)?, md)
        }
        (None, None) => (geometry.clone(), diameter),
        (None, Some(d)) => {
            let md = c.positive(d, "calibration.diameter", Kind::Length)?;
            if (md - diameter).abs() > 1e-6 * diameter {
                return c.err(d.span(), "calibration.diameter", format!(
                    "the data are of a {:.2} in propeller, the vehicle's is {:.2} in: give calibration.geometry (the measured propeller's) to carry its calibration over",
                    md / 0.0254,
                    diameter / 0.0254
                ));
            }
            (geometry.clone(), diameter)
        }
        (Some(g), None) => {
            return c.err(
                g.span(),
                "calibration.diameter",
                "missing: the measured propeller's diameter goes with its geometry",
            )
        }
    };
    let carried_over = cf.geometry.is_some();
    let (static_points, stand, default_min) = match (&cf.uiuc_static, &cf.thrust_stand) {
        (Some(f), None) => {
            let (shown, text) = c.read(f, "calibration.uiuc_static")?;
            (
                sources::uiuc_static(&shown, &text).or_else(|e| c.err(f.span(), "calibration.uiuc_static", e))?,
                None,
                UIUC_MIN_RPM,
            )
        }
        (None, Some(s)) => {
            let st = s.get_ref();
            let mut cols = Vec::new();
            for w in st.columns.get_ref() {
                cols.push(StandColumn::named(w.get_ref()).map_or_else(
                    || {
                        c.err(
                            w.span(),
                            "calibration.thrust_stand.columns",
                            format!(
                                "'{}' is not a column: rpm, thrust, torque, current, voltage or -",
                                w.get_ref()
                            ),
                        )
                    },
                    Ok,
                )?);
            }
            let rho = c.positive(&st.density, "calibration.thrust_stand.density", Kind::Density)?;
            let (shown, text) = c.read(&st.file, "calibration.thrust_stand.file")?;
            let rows = sources::thrust_stand(&shown, &text, &cols)
                .or_else(|e| c.err(st.file.span(), "calibration.thrust_stand.file", e))?;
            (
                sources::stand_coefficients(&rows, measured_diameter, rho),
                Some(rows),
                0.0,
            )
        }
        (None, None) => {
            return c.err(
                cal.span(),
                "calibration",
                "give uiuc_static or thrust_stand (or leave [calibration] out: the model is then uncalibrated)",
            )
        }
        (Some(_), Some(_)) => return c.err(cal.span(), "calibration", "give uiuc_static or thrust_stand, not both"),
    };
    let min_rpm = cf
        .min_speed
        .as_ref()
        .map(|q| {
            c.non_negative(q, "calibration.min_speed", Kind::AngularSpeed)
                .map(|w| w * 30.0 / std::f64::consts::PI)
        })
        .transpose()?
        .unwrap_or(default_min);
    let mut sweeps = Vec::new();
    for (k, s) in cf.uiuc_sweeps.iter().enumerate() {
        let sf = s.get_ref();
        let field = format!("calibration.uiuc_sweeps[{k}]");
        let rpm = c.positive(&sf.speed, &format!("{field}.speed"), Kind::AngularSpeed)? * 30.0 / std::f64::consts::PI;
        let (shown, text) = c.read(&sf.file, &format!("{field}.file"))?;
        sweeps.push(
            sources::uiuc_sweep(&shown, rpm, &text).or_else(|e| c.err(sf.file.span(), &format!("{field}.file"), e))?,
        );
    }
    let measured = MeasuredPropeller {
        name: cf.name.clone(),
        diameter: measured_diameter,
        static_points: static_points.clone(),
        sweeps: sweeps.clone(),
    };
    let fitted: Vec<StaticPoint> = static_points.iter().copied().filter(|p| p.rpm >= min_rpm).collect();
    if fitted.len() < 3 {
        return c.err(
            cal.span(),
            "calibration",
            format!(
                "{} static points at or above {min_rpm:.0} rpm: at least 3 are needed to fit the lift and drag factors",
                fitted.len()
            ),
        );
    }
    let raw = build(
        measured_geometry.clone(),
        Calibration::identity(measured_geometry.sections.len()),
    )
    .or_else(|e| c.err(cal.span(), "calibration", e))?;
    let shifts = rotor_aero::zero_lift_shifts(&measured_geometry, &raw.airfoils);
    let fitted_to = format!(
        "{} static thrust and power, {} points at {:.0}-{:.0} rpm ({}); zero-lift shifts from the polars",
        cf.name,
        fitted.len(),
        fitted.first().map_or(0.0, |p| p.rpm),
        fitted.last().map_or(0.0, |p| p.rpm),
        if stand.is_some() { "thrust stand" } else { "UIUC" },
    );
    let result = calibrate(&[(&raw, &fitted)], &shifts, &fitted_to).or_else(|e| c.err(cal.span(), "calibration", e))?;
    let measured_rotor =
        build(measured_geometry, result.calibration.clone()).or_else(|e| c.err(cal.span(), "calibration", e))?;
    let predictions =
        predict_sweeps(&measured_rotor, &sweeps).or_else(|e| c.err(cal.span(), "calibration.uiuc_sweeps", e))?;
    let mut calibration = result.calibration.clone();
    if carried_over {
        calibration.fitted_to = format!("carried over from the {}: {}", cf.name, calibration.fitted_to);
    }
    let rotor = build(geometry, calibration).or_else(|e| c.err(cal.span(), "calibration", e))?;
    Ok((
        rotor,
        CalibrationOutcome::Fitted(Box::new(Fitted {
            result,
            measured,
            fitted,
            carried_over,
            stand,
            predictions,
            model: measured_rotor,
        })),
    ))
}

/// The measured propeller's geometry for a carried-over calibration.
fn geometry_for_calibration(c: &Ctx, g: &Spanned<file::Geometry>, diameter: f64, blades: u32) -> R<PropellerGeometry> {
    geometry(c, g, "calibration.geometry", diameter, blades, None)
}

/// The load map's axes: given as segments, or derived from the vehicle
/// (docs/VEHICLE.md): the default envelope's node pattern with rotor speeds
/// scaled to the motor's limit and inflow speeds to the rotor's tip speed
/// at that limit (so the advance ratios covered are the default map's).
/// For the paper's vehicle (1200 rad/s, R = 0.1905 m) that is exactly the
/// default envelope.
fn envelope(c: &Ctx, spec: Option<&Spanned<file::LoadMapSpec>>, m: &Motors, radius: f64) -> R<Axes> {
    let default = Axes::default_envelope();
    let k_omega = m.max_speed / 1200.0;
    let k_speed = m.max_speed * radius / (1200.0 * 0.1905);
    let scale = |v: &[f64], k: f64| -> Vec<f64> {
        if k == 1.0 {
            v.to_vec()
        } else {
            v.iter().map(|x| x * k).collect()
        }
    };
    let mut axes = Axes {
        omega: scale(&default.omega, k_omega),
        v_inplane: scale(&default.v_inplane, k_speed),
        v_axial: scale(&default.v_axial, k_speed),
    };
    if let Some(s) = spec {
        let sp = s.get_ref();
        for (name, given, kind, target) in [
            ("loadmap.omega", &sp.omega, Kind::AngularSpeed, &mut axes.omega),
            ("loadmap.v_inplane", &sp.v_inplane, Kind::Speed, &mut axes.v_inplane),
            ("loadmap.v_axial", &sp.v_axial, Kind::Speed, &mut axes.v_axial),
        ] {
            if let Some(segments) = given {
                let mut nodes = Vec::new();
                for (k, seg) in segments.get_ref().iter().enumerate() {
                    let g = seg.get_ref();
                    let field = format!("{name}[{k}]");
                    let (a, b) = (
                        c.q(&g.from, &format!("{field}.from"), kind)?,
                        c.q(&g.to, &format!("{field}.to"), kind)?,
                    );
                    if g.nodes < 2 || b <= a {
                        return c.err(seg.span(), &field, "a segment needs to > from and at least 2 nodes");
                    }
                    nodes.extend(Axes::uniform(a, b, g.nodes));
                }
                if nodes.windows(2).any(|w| w[1] <= w[0]) {
                    return c.err(
                        segments.span(),
                        name,
                        "the segments overlap: each must start after the previous one ends",
                    );
                }
                *target = nodes;
            }
        }
    }
    if axes.omega.last().copied().unwrap_or(0.0) < m.max_speed * (1.0 - 1e-12) {
        return c.err(
            spec.map_or(0..0, |s| s.span()),
            "loadmap.omega",
            format!(
                "the map ends at {:.1} rad/s, below motor.max_speed {:.1} rad/s",
                axes.omega.last().copied().unwrap_or(0.0),
                m.max_speed
            ),
        );
    }
    Ok(axes)
}

/// The sweeps of a fitted calibration, for reports.
pub fn sweeps_of(outcome: &CalibrationOutcome) -> &[Sweep] {
    match outcome {
        CalibrationOutcome::Uncalibrated => &[],
        CalibrationOutcome::Fitted(f) => &f.measured.sweeps,
    }
}
