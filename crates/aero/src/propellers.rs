//! The built-in propellers and airfoils, from the files in `data/`.
//!
//! **Airfoils.** APC documents its slow-fly and multirotor propellers as an
//! Eppler E63 section inboard blended into a Clark-Y-like section outboard
//! (`data/PROVENANCE.md`). The blade is split into the paper's four
//! span-wise sections with a constant airfoil each:
//!
//! | section | r/R | airfoil |
//! |---|---|---|
//! | 1 | hub…0.35 | Eppler E63 (XFOIL, Ncrit 6, Re 30k–3M) |
//! | 2 | 0.35…0.55 | Eppler E63 |
//! | 3 | 0.55…0.75 | Clark Y (XFOIL, Ncrit 7, Re 30k–500k) |
//! | 4 | 0.75…1 | Clark Y |
//!
//! **The paper's 15×4″.** No measured 15×4″ geometry exists in the data.
//! It is derived from the measured APC 11×3.8SF (the closest pitch-to-
//! diameter ratio with measured geometry): the same c/R at every r/R, the
//! diameter 15″ (R = 0.1905 m), and the blade angles rescaled so that the
//! local pitch keeps the 11×3.8SF's distribution about a 4″ nominal pitch,
//! tan β₁₅(r/R) = tan β₁₁(r/R) · (4/15)/(3.8/11). The 11×3.8SF's
//! calibration is carried over (same airfoils, same manufacturing family);
//! the Reynolds numbers are higher on the larger blade, which the polars'
//! Reynolds interpolation accounts for.

use super::bem::{BladeElementRotor, Calibration, Discretization};
use super::calibration::{calibrate, CalibrationResult};
use super::geometry::PropellerGeometry;
use super::measurements::{apc_11x3_8sf, MeasuredPropeller};
use super::polar::{Airfoil, PolarTable};

macro_rules! polar_files {
    ($dir:literal; $($file:literal),* $(,)?) => {
        &[$(($file, include_str!(concat!("../../../data/airfoil_polars_xfoil/", $dir, "/", $file)))),*]
    };
}

fn airfoil(name: &str, source: &str, files: &[(&str, &str)]) -> Airfoil {
    let tables = files
        .iter()
        .map(|(f, text)| PolarTable::parse_xflr5(f, text).expect("embedded polar parses"))
        .collect();
    Airfoil::new(name, source, tables).expect("embedded polars form an airfoil")
}

/// Eppler E63 (4.25 % thick), XFOIL polars at Ncrit 6.
pub fn eppler_e63() -> Airfoil {
    airfoil(
        "Eppler E63",
        "xflr5 v6.61 (XFOIL) polars, Ncrit 6, Mach 0, data/airfoil_polars_xfoil/eppler_e63_ncrit6",
        polar_files!("eppler_e63_ncrit6";
            "E63_T1_Re0.030_M0.00_N6.0.txt", "E63_T1_Re0.040_M0.00_N6.0.txt", "E63_T1_Re0.060_M0.00_N6.0.txt",
            "E63_T1_Re0.080_M0.00_N6.0.txt", "E63_T1_Re0.100_M0.00_N6.0.txt", "E63_T1_Re0.130_M0.00_N6.0.txt",
            "E63_T1_Re0.160_M0.00_N6.0.txt", "E63_T1_Re0.200_M0.00_N6.0.txt", "E63_T1_Re0.300_M0.00_N6.0.txt",
            "E63_T1_Re0.500_M0.00_N6.0.txt", "E63_T1_Re1.000_M0.00_N6.0.txt", "E63_T1_Re3.000_M0.00_N6.0.txt",
        ),
    )
}

/// Clark Y (11.7 % thick), XFOIL polars at Ncrit 7.
pub fn clark_y() -> Airfoil {
    airfoil(
        "Clark Y",
        "xflr5 v6.61 (XFOIL) polars, Ncrit 7, Mach 0, data/airfoil_polars_xfoil/clark_y_ncrit7",
        polar_files!("clark_y_ncrit7";
            "CLARK_Y_AIRFOIL_T1_Re0.030_M0.00_N7.0.txt", "CLARK_Y_AIRFOIL_T1_Re0.040_M0.00_N7.0.txt",
            "CLARK_Y_AIRFOIL_T1_Re0.060_M0.00_N7.0.txt", "CLARK_Y_AIRFOIL_T1_Re0.080_M0.00_N7.0.txt",
            "CLARK_Y_AIRFOIL_T1_Re0.100_M0.00_N7.0.txt", "CLARK_Y_AIRFOIL_T1_Re0.130_M0.00_N7.0.txt",
            "CLARK_Y_AIRFOIL_T1_Re0.160_M0.00_N7.0.txt", "CLARK_Y_AIRFOIL_T1_Re0.200_M0.00_N7.0.txt",
            "CLARK_Y_AIRFOIL_T1_Re0.300_M0.00_N7.0.txt", "CLARK_Y_AIRFOIL_T1_Re0.500_M0.00_N7.0.txt",
        ),
    )
}

/// The two airfoils, in the order the sections index them.
fn apc_airfoils() -> Vec<Airfoil> {
    vec![eppler_e63(), clark_y()]
}

fn uiuc_geometry(name: &str, file: &str, text: &str, diameter_in: f64) -> PropellerGeometry {
    let (r, chord, beta_deg) = PropellerGeometry::parse_uiuc(file, text).expect("embedded geometry parses");
    let g = PropellerGeometry {
        name: name.to_owned(),
        source: format!("UIUC Propeller Database Vol. 1, measured geometry ({file})"),
        radius: 0.5 * diameter_in * 0.0254,
        blades: 2,
        sections: crate::sources::apc_sections(r[0]),
        r,
        chord,
        beta_deg,
    };
    g.validate().expect("embedded geometry is valid");
    g
}

/// Measured geometry of the APC 11×3.8SF.
pub(crate) fn apc_11x3_8sf_geometry() -> PropellerGeometry {
    uiuc_geometry(
        "APC 11x3.8SF",
        "apcsf_11x3.8_geom.txt",
        include_str!("../../../data/uiuc_apcsf_11x3.8/apcsf_11x3.8_geom.txt"),
        11.0,
    )
}

/// Measured geometry of the APC 11×4.7SF.
pub(crate) fn apc_11x4_7sf_geometry() -> PropellerGeometry {
    uiuc_geometry(
        "APC 11x4.7SF",
        "apcsf_11x4.7_geom.txt",
        include_str!("../../../data/uiuc_apcsf_11x4.7/apcsf_11x4.7_geom.txt"),
        11.0,
    )
}

/// The paper's 15×4″ two-blade propeller, derived from the APC 11×3.8SF
/// (see the module documentation).
pub(crate) fn paper_15x4_geometry() -> PropellerGeometry {
    let base = apc_11x3_8sf_geometry();
    base.rescaled(
        "15x4 (derived from APC 11x3.8SF)",
        "derived: APC 11x3.8SF measured c/R kept, D = 15 in, tan(beta) scaled by (4/15)/(3.8/11) for a 4 in pitch",
        15.0 * 0.0254,
        (4.0 / 15.0) / (3.8 / 11.0),
    )
}

/// Reynolds-number band of the zero-lift correction: where the 11″ blades
/// and the 15×4″ work (0.75 R at 4000–6500 rpm, and the 15×4″ in hover).
pub(crate) const ZERO_LIFT_RE_BAND: (f64, f64) = (80e3, 200e3);

/// Zero-lift angle correction Δα₀ \[deg\] of each section, from its airfoil's
/// polars alone ([`Airfoil::zero_lift_shift_deg`] over
/// `ZERO_LIFT_RE_BAND`): ≈ 3.0° for the E63, ≈ 1.3° for the Clark Y. A
/// modelling correction, not a fit to any propeller measurement.
pub fn zero_lift_shifts(geometry: &PropellerGeometry, airfoils: &[Airfoil]) -> Vec<f64> {
    geometry
        .sections
        .iter()
        .map(|s| {
            airfoils[s.airfoil]
                .zero_lift_shift_deg(ZERO_LIFT_RE_BAND.0, ZERO_LIFT_RE_BAND.1)
                .unwrap_or(0.0)
        })
        .collect()
}

/// Lowest rotor speed of the static points used for calibration \[rpm\]: the
/// J-sweeps to be predicted were measured at 3000–6000 rpm and the paper's
/// 15×4″ hovers at Reynolds numbers above 150 000; below 4000 rpm the 11″
/// blades run at Re < 80 000, where the XFOIL tables are least reliable.
pub const CALIBRATION_MIN_RPM: f64 = 4000.0;

/// Calibrate a geometry on the static points (at or above
/// [`CALIBRATION_MIN_RPM`]) of a measured propeller.
pub(crate) fn calibrated(
    geometry: PropellerGeometry,
    measured: &MeasuredPropeller,
) -> Result<(BladeElementRotor, CalibrationResult), String> {
    let raw = rotor(geometry.clone(), Calibration::identity(geometry.sections.len()));
    let data: Vec<_> = measured
        .static_points
        .iter()
        .copied()
        .filter(|p| p.rpm >= CALIBRATION_MIN_RPM)
        .collect();
    let shifts = zero_lift_shifts(&geometry, &raw.airfoils);
    let fitted_to = format!(
        "{} static thrust and power, {} points at {:.0}-{:.0} rpm (UIUC); zero-lift shifts from the polars",
        measured.name,
        data.len(),
        data.first().map_or(0.0, |p| p.rpm),
        data.last().map_or(0.0, |p| p.rpm),
    );
    let result = calibrate(&[(&raw, &data)], &shifts, &fitted_to)?;
    Ok((rotor(geometry, result.calibration.clone()), result))
}

/// The paper's 15×4″ rotor: the derived geometry with the APC 11×3.8SF's
/// calibration carried over.
pub fn paper_15x4() -> BladeElementRotor {
    let (_, cal) = calibrated(apc_11x3_8sf_geometry(), &apc_11x3_8sf()).expect("the built-in calibration converges");
    let mut c = cal.calibration;
    c.fitted_to = format!("carried over from the APC 11x3.8SF: {}", c.fitted_to);
    rotor(paper_15x4_geometry(), c)
}

/// A blade-element rotor for a geometry with a calibration.
pub(crate) fn rotor(geometry: PropellerGeometry, calibration: Calibration) -> BladeElementRotor {
    BladeElementRotor::new(geometry, apc_airfoils(), calibration, Discretization::default())
        .expect("built-in propeller is consistent")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_derived_15x4_has_a_4_inch_pitch_at_three_quarter_radius() {
        let g11 = apc_11x3_8sf_geometry();
        let g15 = paper_15x4_geometry();
        // The nominal pitch of a UIUC propeller is close to its local pitch at
        // 0.75 R; the derivation scales it by exactly (4/15)/(3.8/11) per
        // diameter, so P₁₅(0.75) = P₁₁(0.75)·4/3.8.
        let p11 = g11.pitch_at(0.75) / 0.0254;
        let p15 = g15.pitch_at(0.75) / 0.0254;
        assert!((p15 / p11 - 4.0 / 3.8).abs() < 1e-12);
        assert!((3.0..5.0).contains(&p15), "pitch at 0.75R {p15} in");
        assert!((g15.radius - 0.1905).abs() < 1e-12);
        assert_eq!(g15.chord, g11.chord);
    }
}
