//! `[calibration]`: the lift and drag factors fitted to static data (UIUC
//! or a thrust stand), the advance-ratio sweeps predicted (never fitted), a
//! fit on another propeller carried over.

use rotor_aero::sources::{self, StandColumn};
use rotor_aero::{calibrate, predict_sweeps};
use rotor_aero::{Airfoil, BladeElementRotor, Calibration, Discretization, PropellerGeometry};
use rotor_aero::{MeasuredPropeller, StaticPoint};
use toml::Spanned;

use super::propeller::geometry;
use super::{CalibrationOutcome, Fitted};
use super::{Ctx, R};
use crate::file::{self};
use crate::units::Kind;

/// The lowest rotor speed of the UIUC static points fitted, as the built-in
/// calibration uses (`rotor_aero::CALIBRATION_MIN_RPM`).
const UIUC_MIN_RPM: f64 = rotor_aero::CALIBRATION_MIN_RPM;

pub(super) fn calibrated(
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
