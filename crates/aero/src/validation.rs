//! The validation of the rotor model against measurements and momentum
//! theory, as figures (asserted by tests) and as the printed report of
//! `quadrotor-fmu rotor-report`.

use std::fmt::Write;

use super::bem::{BladeElementRotor, RotorCondition};
use super::calibration::{coefficients, predict_sweeps, CalibrationResult, SweepComparison};
use super::measurements::{aeronaut_15x6_static, apc_11x3_8sf, apc_11x4_7sf, bench_14x4_8, MeasuredPropeller};
use super::oblique::{compare_oblique, nearest_static};
use super::propellers::{apc_11x3_8sf_geometry, apc_11x4_7sf_geometry, calibrated, paper_15x4};

/// Largest advance ratio of the J-sweep target.
pub(crate) const SWEEP_J_MAX: f64 = 0.4;
/// Below this measured |C_T| the sweep target is absolute (0.01), not 10 %.
pub(crate) const NEAR_ZERO_CT: f64 = 0.02;

/// The validation of one APC propeller.
#[derive(Debug, Clone)]
pub struct PropellerValidation {
    /// The measurements.
    pub measured: MeasuredPropeller,
    /// The calibrated model.
    pub rotor: BladeElementRotor,
    /// The fit and its residuals on the static points used.
    pub calibration: CalibrationResult,
    /// Model against every static point (rpm, C_T error, C_P error), also
    /// those below the calibration band.
    pub statics: Vec<(f64, f64, f64, f64, f64)>,
    /// Every J-sweep point predicted.
    pub sweeps: Vec<SweepComparison>,
}

impl PropellerValidation {
    /// Worst relative C_T error over the sweep points with J ≤ 0.4 and
    /// |C_T| ≥ `NEAR_ZERO_CT` (0.02), and the worst absolute error of the others.
    pub fn sweep_ct_worst(&self) -> (f64, f64) {
        let mut rel: f64 = 0.0;
        let mut abs: f64 = 0.0;
        for c in self.sweeps.iter().filter(|c| c.measured.j <= SWEEP_J_MAX) {
            if c.measured.ct.abs() >= NEAR_ZERO_CT {
                rel = rel.max(c.ct_error().abs());
            } else {
                abs = abs.max(c.ct_abs_error().abs());
            }
        }
        (rel, abs)
    }

    /// RMS of the relative C_T errors over the sweep points with J ≤ 0.4.
    pub fn sweep_ct_rms(&self) -> f64 {
        let e: Vec<f64> = self
            .sweeps
            .iter()
            .filter(|c| c.measured.j <= SWEEP_J_MAX && c.measured.ct.abs() >= NEAR_ZERO_CT)
            .map(|c| c.ct_error())
            .collect();
        (e.iter().map(|x| x * x).sum::<f64>() / e.len() as f64).sqrt()
    }

    /// Worst relative C_P error over the sweep points with J ≤ 0.4.
    pub fn sweep_cp_worst(&self) -> f64 {
        self.sweeps
            .iter()
            .filter(|c| c.measured.j <= SWEEP_J_MAX)
            .map(|c| c.cp_error().abs())
            .fold(0.0, f64::max)
    }
}

/// Calibrate on the static data and predict everything else.
pub(crate) fn validate(
    measured: MeasuredPropeller,
    geometry: super::geometry::PropellerGeometry,
) -> PropellerValidation {
    let (rotor, calibration) = calibrated(geometry, &measured).expect("calibration converges");
    let statics = measured
        .static_points
        .iter()
        .map(|p| {
            let (ct, cp) = coefficients(&rotor, p.rpm, 0.0).expect("static solution");
            (p.rpm, p.ct, ct, p.cp, cp)
        })
        .collect();
    let sweeps = predict_sweeps(&rotor, &measured.sweeps).expect("sweep solutions");
    PropellerValidation {
        measured,
        rotor,
        calibration,
        statics,
        sweeps,
    }
}

/// Both APC propellers.
pub fn validate_apc() -> [PropellerValidation; 2] {
    [
        validate(apc_11x3_8sf(), apc_11x3_8sf_geometry()),
        validate(apc_11x4_7sf(), apc_11x4_7sf_geometry()),
    ]
}

/// Hover figures of a rotor at Ω [rad/s]: thrust \[N\], torque [N·m],
/// figure of merit T^1.5/(√(2ρA)·QΩ), ideal induced power T·√(T/(2ρA)) \[W\]
/// and shaft power QΩ \[W\].
pub fn hover_figures(rotor: &BladeElementRotor, omega: f64, rho: f64) -> (f64, f64, f64, f64, f64) {
    let s = rotor
        .solve(&RotorCondition {
            omega,
            v_inplane: 0.0,
            v_axial: 0.0,
            rho,
        })
        .expect("hover solution");
    let a = rotor.geometry.disk_area();
    let (t, q) = (s.loads.thrust, s.loads.torque);
    let ideal = t * (t / (2.0 * rho * a)).sqrt();
    let shaft = q * omega;
    (t, q, ideal / shaft, ideal, shaft)
}

/// The printed report.
pub fn report() -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "Rotor model validation (blade-element model of src/aero, data in data/, see data/PROVENANCE.md)\n"
    );
    let apc = validate_apc();
    for v in &apc {
        let c = &v.calibration.calibration;
        let _ = writeln!(o, "== {} ==", v.measured.name);
        let _ = writeln!(
            o,
            "calibration on static data only: k_L = {:.4}, k_D = {:.4} (all sections); zero-lift shifts {:?} deg (from the polars, not fitted)",
            c.lift_scale[0],
            c.drag_scale[0],
            c.alpha_shift_deg.iter().map(|a| (a * 100.0).round() / 100.0).collect::<Vec<_>>()
        );
        let _ = writeln!(o, "  fitted to: {}", c.fitted_to);
        let _ = writeln!(
            o,
            "  fit residual: C_T rms {:.2} % max {:.2} %, C_P rms {:.2} % max {:.2} %  (target 3 %)",
            100.0 * v.calibration.ct_rms,
            100.0 * v.calibration.ct_max,
            100.0 * v.calibration.cp_rms,
            100.0 * v.calibration.cp_max
        );
        let _ = writeln!(
            o,
            "  static:    rpm   CT meas  CT model   err %   CP meas  CP model   err %"
        );
        for (rpm, ctm, ct, cpm, cp) in &v.statics {
            let _ = writeln!(
                o,
                "          {rpm:5.0}   {ctm:.4}    {ct:.4}  {:+6.1}    {cpm:.4}    {cp:.4}  {:+6.1}",
                100.0 * (ct / ctm - 1.0),
                100.0 * (cp / cpm - 1.0)
            );
        }
        let _ = writeln!(o, "  J-sweeps (predicted, not fitted):");
        let _ = writeln!(
            o,
            "     rpm      J   CT meas  CT model   err %  abs err   CP meas  CP model   err %"
        );
        for s in &v.sweeps {
            let _ = writeln!(
                o,
                "    {:5.0}  {:.3}   {:.4}   {:+.4}  {:+6.1}  {:+.4}    {:.4}   {:+.4}  {:+6.1}",
                s.rpm,
                s.measured.j,
                s.measured.ct,
                s.ct,
                100.0 * s.ct_error(),
                s.ct_abs_error(),
                s.measured.cp,
                s.cp,
                100.0 * s.cp_error()
            );
        }
        let (rel, abs) = v.sweep_ct_worst();
        let _ = writeln!(
            o,
            "  J <= {SWEEP_J_MAX}: C_T worst {:.1} % (|C_T| >= {NEAR_ZERO_CT}), rms {:.1} %, worst abs {:.4} near zero thrust; C_P worst {:.1} %  (targets: 10 %, 0.01)\n",
            100.0 * rel,
            100.0 * v.sweep_ct_rms(),
            abs,
            100.0 * v.sweep_cp_worst()
        );
    }
    let r = paper_15x4();
    let _ = writeln!(o, "== {} ==", r.geometry.name);
    let _ = writeln!(o, "  geometry: {}", r.geometry.source);
    let _ = writeln!(o, "  calibration: {}", r.calibration.fitted_to);
    let (t, q, fm, ideal, shaft) = hover_figures(&r, 600.0, 1.225);
    let _ = writeln!(
        o,
        "  hover at 600 rad/s, rho 1.225: T = {t:.3} N, Q = {q:.4} N.m, shaft power {shaft:.1} W, ideal induced power {ideal:.1} W, figure of merit {fm:.3}"
    );
    let n = 600.0 / (2.0 * std::f64::consts::PI);
    let d = 2.0 * r.geometry.radius;
    let ct = t / (1.225 * n * n * d.powi(4));
    let cp = 2.0 * std::f64::consts::PI * q / (1.225 * n * n * d.powi(5));
    let _ = writeln!(o, "  C_T = {ct:.4}, C_P = {cp:.4}");
    let bench = bench_14x4_8();
    let b = bench
        .iter()
        .max_by(|a, b| a.omega.total_cmp(&b.omega))
        .expect("bench data");
    let (tb, qb, ..) = hover_figures(&r, b.omega, 1.2);
    let _ = writeln!(
        o,
        "  vs 14x4.8 carbon bench test at {:.0} rad/s (rho 1.2 assumed): measured T = {:.2} N, Q = {:.4} N.m; 15x4 model T = {tb:.2} N ({:+.0} %), Q = {qb:.4} N.m ({:+.0} %)",
        b.omega,
        b.thrust,
        b.torque,
        100.0 * (tb / b.thrust - 1.0),
        100.0 * (qb / b.torque - 1.0)
    );
    let an = aeronaut_15x6_static();
    let last = an.last().expect("15x6 data");
    let (ct15, cp15) = coefficients(&r, last.rpm, 0.0).expect("static");
    let _ = writeln!(
        o,
        "  vs Aero-naut 15x6 folding (static, {:.0} rpm): measured C_T = {:.4}, C_P = {:.4}; 15x4 model C_T = {ct15:.4} ({:+.0} %), C_P = {cp15:.4} ({:+.0} %)",
        last.rpm,
        last.ct,
        last.cp,
        100.0 * (ct15 / last.ct - 1.0),
        100.0 * (cp15 / last.cp - 1.0)
    );
    let _ = writeln!(
        o,
        "  why they differ: the derived 15x4 keeps the APC slow-flyer's wide blades (c/R up to 0.23, solidity {:.3}); multirotor carbon\n  and folding blades are narrower, so they give less thrust at the same speed (C_T 0.067-0.072 against {ct:.3}).",
        r.geometry.solidity()
    );
    let _ = writeln!(o);
    match compare_oblique(&apc[1].rotor) {
        Ok(mut c) => {
            c.measured_static = nearest_static(&apc[1].measured);
            o.push_str(&c.report());
        }
        Err(e) => {
            let _ = writeln!(o, "== Oblique flow: the model failed: {e} ==");
        }
    }
    o
}
