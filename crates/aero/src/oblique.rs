//! The blade-element model in oblique flow against Gill & D'Andrea's
//! multinomial fits of wind-tunnel measurements (docs/ARCHITECTURE.md §3.9;
//! data and provenance in `data/oblique_flow_gill2019/`).
//!
//! **The data.** Gill & D'Andrea (Drones 2019, 3(4), 77, CC BY 4.0),
//! Appendix A: for each propeller measured in oblique flow, the coefficients
//! of a multinomial in the advance ratio μ and the climb inflow ratio λ_c,
//! fitted by the authors to their measurements. The raw measurements could
//! not be had; the coefficients are a secondary transcription (MIT). They
//! validate; nothing here is fitted to them. The model is calibrated on
//! UIUC static data only (`calibration`).
//!
//! **Normalisation** (Gill's; twice the helicopter C_T), with R the tip
//! radius [m], Ω the rotor speed [rad/s], ρ the density [kg/m³]:
//!
//! ```text
//! F = C_F · ½ρπR²(ΩR)²,   M = C_M · ½ρπR²(ΩR)²·R
//! μ = V_ip/(ΩR),          λ_c = V_ax/(ΩR)   (V_ax > 0 climbing: air through the disk from the front)
//! ```
//!
//! and the multinomial (their eqs. 95, 99, 100, 101, as the transcriber's
//! code cites them):
//!
//! ```text
//! C_FT = C_FT0 + k1 λ_c + k2 μ² + k3 λ_c²        (thrust, along the rotor axis)
//! C_FH = k4 μ + k5 λ_c μ                          (in-plane force, with the relative wind)
//! C_MQ = C_MQ0 + k6 λ_c + k7 μ² + k8 λ_c²        (shaft torque)
//! C_MR = k9 μ + k10 λ_c μ                         (rolling moment, about the in-plane airspeed)
//! ```
//!
//! **Signs, from physics.** The in-plane flow adds to the advancing blade's
//! speed and subtracts from the retreating one's: the advancing side lifts
//! more, and its profile drag is larger. So, whatever the spin, the disk
//! rolls towards the retreating side and the in-plane force is a drag,
//! along the relative wind. Gill's k4 and k9 are positive for all twenty
//! propellers of every make, so their C_FH > 0 is that drag and their
//! C_MR > 0 is that roll towards the retreating side. Ours are the same
//! quantities: [`RotorLoads::h_force`](crate::RotorLoads) > 0 along the
//! relative wind, [`RotorLoads::roll_moment`](crate::RotorLoads) > 0
//! towards the retreating blade (+x_w for the reference clockwise rotor,
//! whose advancing blade is on −y_w): no sign is flipped. λ_c and our V_ax
//! share the sign (k1 < 0: climbing unloads the blades). The pitching
//! moment C_MP is left out: Gill's comes mostly from the sections' own
//! pitching moment (their blade-element parameters C_m0, C_mα), which our
//! model does not have, and its axis sign is not established by the
//! transcription.

use std::fmt::Write;

use crate::bem::{BladeElementRotor, RotorCondition};
use crate::measurements::{apc_11x4_7sf, MeasuredPropeller};
use crate::propellers::{apc_11x4_7sf_geometry, calibrated};

/// The oblique-flow multinomial fits (Gill & D'Andrea, Appendix A, section 5).
const OBLIQUE_FILE: (&str, &str) = (
    "gill2019_appA_multinomial_oblique.csv",
    include_str!("../../../data/oblique_flow_gill2019/gill2019_appA_multinomial_oblique.csv"),
);
/// The same multinomial fitted to UIUC axial J-sweeps (only C_FT0, k1, k3,
/// C_MQ0, k6, k8 identifiable).
const AXIAL_FILE: (&str, &str) = (
    "gill2019_appA_multinomial_axial_uiuc.csv",
    include_str!("../../../data/oblique_flow_gill2019/gill2019_appA_multinomial_axial_uiuc.csv"),
);
/// The columns both files must have, in this order.
const COLUMNS: [&str; 17] = [
    "propeller_code",
    "diameter_in",
    "pitch_in",
    "CFT0",
    "k1",
    "k2",
    "k3",
    "k4",
    "k5",
    "CMQ0",
    "k6",
    "k7",
    "k8",
    "k9",
    "k10",
    "k11",
    "k12",
];

/// Rotor speed of the comparison \[rpm\]: inside the UIUC calibration band
/// of the 11×4.7SF (4290–6021 rpm) and in the 5000–6000 rpm range a 10–11″
/// propeller is tested at. Gill's test speeds are not known here.
pub const OBLIQUE_RPM: f64 = 5000.0;
/// Air density of the comparison [kg/m³] (ISA sea level).
pub const OBLIQUE_DENSITY: f64 = 1.225;
/// Disk angles β between the freestream and the rotor axis \[deg\]
/// (0 axial, 90 edgewise).
pub const DISK_ANGLES_DEG: [f64; 5] = [0.0, 30.0, 60.0, 75.0, 90.0];
/// Largest total advance ratio V/(ΩR) of the grid (μ up to 0.3).
pub const ADVANCE_RATIO_MAX: f64 = 0.3;
/// Step of V/(ΩR) on the grid.
const ADVANCE_RATIO_STEP: f64 = 0.025;
/// Largest λ_c of the grid: 0.13, an advance ratio J = πλ_c ≈ 0.41, the
/// range in which the model was validated in axial flow against the UIUC
/// J-sweeps (`validation`, RESULTS §3); beyond it the 11×4.7SF's thrust
/// nears zero (J ≈ 0.5) and a quadratic in λ_c no longer describes it.
pub const LAMBDA_C_MAX: f64 = 0.13;

/// One propeller's multinomial coefficients, Gill's normalisation.
#[derive(Debug, Clone, PartialEq)]
pub struct Multinomial {
    /// Propeller code (UIUC style, e.g. `apcsf-10x4.7`) or what was fitted.
    pub propeller: String,
    /// Diameter \[in\] (from the code).
    pub diameter_in: f64,
    /// Nominal pitch \[in\] (from the code).
    pub pitch_in: f64,
    /// Thrust: [C_FT0, k1, k2, k3].
    pub thrust: [f64; 4],
    /// In-plane force: [k4, k5].
    pub h_force: [f64; 2],
    /// Torque: [C_MQ0, k6, k7, k8].
    pub torque: [f64; 4],
    /// Rolling moment: [k9, k10].
    pub roll: [f64; 2],
    /// Pitching moment: [k11, k12] (read, not compared: module docs).
    pub pitch: [f64; 2],
}

impl Multinomial {
    /// C_FT at (μ, λ_c), eq. 95.
    pub fn c_ft(&self, mu: f64, lc: f64) -> f64 {
        let [c0, k1, k2, k3] = self.thrust;
        c0 + k1 * lc + k2 * mu * mu + k3 * lc * lc
    }
    /// C_FH at (μ, λ_c), eq. 99.
    pub fn c_fh(&self, mu: f64, lc: f64) -> f64 {
        let [k4, k5] = self.h_force;
        k4 * mu + k5 * lc * mu
    }
    /// C_MQ at (μ, λ_c), eq. 100.
    pub fn c_mq(&self, mu: f64, lc: f64) -> f64 {
        let [c0, k6, k7, k8] = self.torque;
        c0 + k6 * lc + k7 * mu * mu + k8 * lc * lc
    }
    /// C_MR at (μ, λ_c), eq. 101.
    pub fn c_mr(&self, mu: f64, lc: f64) -> f64 {
        let [k9, k10] = self.roll;
        k9 * mu + k10 * lc * mu
    }
    /// The coefficients that the comparison reports as ratios to the static
    /// thrust coefficient C_FT0 (which removes the size and Reynolds
    /// effects on it): k1, k2, k3, k4, k5, k9, k10 over C_FT0, in that order.
    pub fn thrust_ratios(&self) -> [f64; 7] {
        let c0 = self.thrust[0];
        [
            self.thrust[1] / c0,
            self.thrust[2] / c0,
            self.thrust[3] / c0,
            self.h_force[0] / c0,
            self.h_force[1] / c0,
            self.roll[0] / c0,
            self.roll[1] / c0,
        ]
    }
}

/// Names of [`Multinomial::thrust_ratios`], for tables.
pub const RATIO_NAMES: [&str; 7] = [
    "k1/C_FT0",
    "k2/C_FT0",
    "k3/C_FT0",
    "k4/C_FT0",
    "k5/C_FT0",
    "k9/C_FT0",
    "k10/C_FT0",
];

/// Parse a multinomial table of `data/oblique_flow_gill2019/` (comment
/// lines `#`, one header line with [`COLUMNS`], then one row per
/// propeller). Errors name the file and the line.
pub(crate) fn parse_multinomial(file: &str, text: &str) -> Result<Vec<Multinomial>, String> {
    let mut header = false;
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let at = |m: String| format!("{file}, line {}: {m}", n + 1);
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if !header {
            if cells != COLUMNS {
                return Err(at(format!("expected the header {}", COLUMNS.join(","))));
            }
            header = true;
            continue;
        }
        if cells.len() != COLUMNS.len() {
            return Err(at(format!("{} fields, expected {}", cells.len(), COLUMNS.len())));
        }
        let mut v = [0.0; 16];
        for (k, cell) in cells[1..].iter().enumerate() {
            v[k] = match cell.parse::<f64>() {
                Ok(x) if x.is_finite() => x,
                _ => return Err(at(format!("{} = {cell:?} is not a finite number", COLUMNS[k + 1]))),
            };
        }
        if v[2] <= 0.0 {
            return Err(at(format!("CFT0 = {} is not positive", v[2])));
        }
        out.push(Multinomial {
            propeller: cells[0].to_owned(),
            diameter_in: v[0],
            pitch_in: v[1],
            thrust: [v[2], v[3], v[4], v[5]],
            h_force: [v[6], v[7]],
            torque: [v[8], v[9], v[10], v[11]],
            roll: [v[12], v[13]],
            pitch: [v[14], v[15]],
        });
    }
    if out.is_empty() {
        return Err(format!("{file}: no data rows"));
    }
    Ok(out)
}

/// Gill & D'Andrea's oblique-flow fits (20 wind-tunnel propellers).
pub fn gill_oblique_fits() -> Vec<Multinomial> {
    parse_multinomial(OBLIQUE_FILE.0, OBLIQUE_FILE.1).expect("embedded oblique-flow table parses")
}

/// Gill & D'Andrea's axial-flow fits of UIUC J-sweeps (180 propellers;
/// μ terms 0).
pub fn gill_axial_fits() -> Vec<Multinomial> {
    parse_multinomial(AXIAL_FILE.0, AXIAL_FILE.1).expect("embedded axial-flow table parses")
}

fn find(fits: &[Multinomial], code: &str) -> Multinomial {
    fits.iter()
        .find(|f| f.propeller == code)
        .cloned()
        .unwrap_or_else(|| panic!("{code} is in the embedded table"))
}

/// One model point in Gill's normalisation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObliquePoint {
    /// Disk angle β \[deg\].
    pub disk_angle_deg: f64,
    /// Total advance ratio V/(ΩR).
    pub advance_ratio: f64,
    /// μ = V sin β/(ΩR).
    pub mu: f64,
    /// λ_c = V cos β/(ΩR).
    pub lambda_c: f64,
    /// Thrust coefficient C_FT.
    pub c_ft: f64,
    /// In-plane force coefficient C_FH.
    pub c_fh: f64,
    /// Torque coefficient C_MQ.
    pub c_mq: f64,
    /// Rolling-moment coefficient C_MR.
    pub c_mr: f64,
}

/// The comparison: the model over the grid, the multinomial fitted to it,
/// and Gill's fits for the APC Slow Flyers.
#[derive(Debug, Clone)]
pub struct ObliqueComparison {
    /// The propeller modelled.
    pub propeller: String,
    /// The model's points (β in [`DISK_ANGLES_DEG`], V/(ΩR) in steps of
    /// 0.025 up to [`ADVANCE_RATIO_MAX`], λ_c ≤ [`LAMBDA_C_MAX`]), by β
    /// then V/(ΩR): the first is the static point.
    pub points: Vec<ObliquePoint>,
    /// The multinomial fitted to the model by least squares over `points`.
    pub fit: Multinomial,
    /// RMS residual of that fit per coefficient family (C_FT, C_FH, C_MQ,
    /// C_MR), relative to the static C_FT0 (C_MQ: to C_MQ0).
    pub fit_rms: [f64; 4],
    /// Gill's oblique-flow fit of the APC 10×4.7SF.
    pub apcsf_10x4_7: Multinomial,
    /// Gill's oblique-flow fit of the APC 8×3.5SF.
    pub apcsf_8x3_5: Multinomial,
    /// Gill's axial fit of the UIUC 11×4.7SF J-sweeps (our propeller's own
    /// axial data; μ terms 0).
    pub uiuc_11x4_7_axial: Multinomial,
    /// The measured static point nearest [`OBLIQUE_RPM`] of the propeller
    /// modelled, when known: (rpm, C_FT = C_T,UIUC · 8/π³).
    pub measured_static: Option<(f64, f64)>,
}

/// The model's loads at (β, V/(ΩR)) in Gill's normalisation.
pub fn model_point(rotor: &BladeElementRotor, disk_angle_deg: f64, advance_ratio: f64) -> Result<ObliquePoint, String> {
    let omega = OBLIQUE_RPM * std::f64::consts::PI / 30.0;
    let r = rotor.geometry.radius;
    let tip = omega * r;
    let (s, c) = disk_angle_deg.to_radians().sin_cos();
    let (mu, lambda_c) = (advance_ratio * s, advance_ratio * c);
    let sol = rotor.solve(&RotorCondition {
        omega,
        v_inplane: mu * tip,
        v_axial: lambda_c * tip,
        rho: OBLIQUE_DENSITY,
    })?;
    let force = 0.5 * OBLIQUE_DENSITY * std::f64::consts::PI * r * r * tip * tip;
    let moment = force * r;
    Ok(ObliquePoint {
        disk_angle_deg,
        advance_ratio,
        mu,
        lambda_c,
        c_ft: sol.loads.thrust / force,
        c_fh: sol.loads.h_force / force,
        c_mq: sol.loads.torque / moment,
        c_mr: sol.loads.roll_moment / moment,
    })
}

/// Least squares: the coefficients x minimising Σ (Σ_j a_ij x_j − b_i)²,
/// by the normal equations (at most four well-scaled columns) solved by
/// Gaussian elimination with partial pivoting.
fn least_squares<const N: usize>(rows: &[([f64; N], f64)]) -> [f64; N] {
    let mut m = [[0.0; N]; N];
    let mut y = [0.0; N];
    for (a, b) in rows {
        for i in 0..N {
            for j in 0..N {
                m[i][j] += a[i] * a[j];
            }
            y[i] += a[i] * b;
        }
    }
    for col in 0..N {
        let p = (col..N)
            .max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))
            .unwrap_or(col);
        m.swap(col, p);
        y.swap(col, p);
        let (pivot, below) = m.split_at_mut(col + 1);
        let pivot = pivot[col];
        for (k, row) in below.iter_mut().enumerate() {
            let f = row[col] / pivot[col];
            for (a, p) in row.iter_mut().zip(&pivot).skip(col) {
                *a -= f * p;
            }
            y[col + 1 + k] -= f * y[col];
        }
    }
    let mut x = [0.0; N];
    for i in (0..N).rev() {
        let s: f64 = (i + 1..N).map(|k| m[i][k] * x[k]).sum();
        x[i] = (y[i] - s) / m[i][i];
    }
    x
}

fn rms<const N: usize>(rows: &[([f64; N], f64)], x: &[f64; N]) -> f64 {
    let s: f64 = rows
        .iter()
        .map(|(a, b)| {
            let e = a.iter().zip(x).map(|(a, x)| a * x).sum::<f64>() - b;
            e * e
        })
        .sum();
    (s / rows.len() as f64).sqrt()
}

/// Evaluate `rotor` over the grid and fit the multinomial to it.
pub fn compare_oblique(rotor: &BladeElementRotor) -> Result<ObliqueComparison, String> {
    let steps = (ADVANCE_RATIO_MAX / ADVANCE_RATIO_STEP).round() as usize;
    let mut points = Vec::new();
    for beta in DISK_ANGLES_DEG {
        for k in 0..=steps {
            let nu = k as f64 * ADVANCE_RATIO_STEP;
            if nu * beta.to_radians().cos() > LAMBDA_C_MAX + 1e-12 {
                break;
            }
            points.push(model_point(rotor, beta, nu)?);
        }
    }
    let ft: Vec<_> = points
        .iter()
        .map(|p| ([1.0, p.lambda_c, p.mu * p.mu, p.lambda_c * p.lambda_c], p.c_ft))
        .collect();
    let mq: Vec<_> = points
        .iter()
        .map(|p| ([1.0, p.lambda_c, p.mu * p.mu, p.lambda_c * p.lambda_c], p.c_mq))
        .collect();
    let fh: Vec<_> = points.iter().map(|p| ([p.mu, p.lambda_c * p.mu], p.c_fh)).collect();
    let mr: Vec<_> = points.iter().map(|p| ([p.mu, p.lambda_c * p.mu], p.c_mr)).collect();
    let (t, h, q, m) = (
        least_squares(&ft),
        least_squares(&fh),
        least_squares(&mq),
        least_squares(&mr),
    );
    let g = &rotor.geometry;
    let fit = Multinomial {
        propeller: format!("{} (blade-element model, {OBLIQUE_RPM:.0} rpm)", g.name),
        diameter_in: 2.0 * g.radius / 0.0254,
        pitch_in: g.pitch_at(0.75) / 0.0254,
        thrust: t,
        h_force: h,
        torque: q,
        roll: m,
        pitch: [0.0; 2],
    };
    let fit_rms = [
        rms(&ft, &t) / t[0],
        rms(&fh, &h) / t[0],
        rms(&mq, &q) / q[0],
        rms(&mr, &m) / t[0],
    ];
    let oblique = gill_oblique_fits();
    Ok(ObliqueComparison {
        propeller: g.name.clone(),
        points,
        fit,
        fit_rms,
        apcsf_10x4_7: find(&oblique, "apcsf-10x4.7"),
        apcsf_8x3_5: find(&oblique, "apcsf-8x3.5"),
        uiuc_11x4_7_axial: find(&gill_axial_fits(), "apcsf-11x4.7"),
        measured_static: None,
    })
}

/// [`compare_oblique`] for the APC 11×4.7SF calibrated on its UIUC
/// static data (the report's propeller): our nearest geometry to Gill's
/// APC Slow Flyers.
pub fn compare_apc_11x4_7sf() -> Result<ObliqueComparison, String> {
    let measured = apc_11x4_7sf();
    let (rotor, _) = calibrated(apc_11x4_7sf_geometry(), &measured)?;
    let mut c = compare_oblique(&rotor)?;
    c.measured_static = nearest_static(&measured);
    Ok(c)
}

/// The static point of `measured` nearest [`OBLIQUE_RPM`]: (rpm, C_FT =
/// C_T,UIUC · 8/π³, the UIUC coefficient in Gill's normalisation).
pub(crate) fn nearest_static(measured: &MeasuredPropeller) -> Option<(f64, f64)> {
    measured
        .static_points
        .iter()
        .min_by(|a, b| (a.rpm - OBLIQUE_RPM).abs().total_cmp(&(b.rpm - OBLIQUE_RPM).abs()))
        .map(|p| (p.rpm, p.ct * 8.0 / std::f64::consts::PI.powi(3)))
}

/// The band a ratio of the model is expected in: the span of the two
/// measured APC Slow Flyers' ratios, widened on each side by
/// [`RATIO_MARGIN`] times the larger of their magnitudes.
pub fn ratio_band(a: f64, b: f64) -> (f64, f64) {
    let w = RATIO_MARGIN * a.abs().max(b.abs());
    (a.min(b) - w, a.max(b) + w)
}

/// Relative widening of the ratio band: the model's worst validated
/// error, 20 % on C_T in the UIUC J-sweeps (RESULTS §3). The span of the
/// two measured propellers stands for the family's variation with size
/// and pitch-to-diameter ratio.
pub const RATIO_MARGIN: f64 = 0.20;

/// Largest relative difference of the model's static C_FT0 from each of
/// Gill's: 15 % = 3 % between facilities (the same 10×4.7SF: ETH 0.032,
/// UIUC 0.031), 7 % between the 10″ and our 11″ (UIUC 0.031 against
/// 0.029), 4 % the model's static fit (RESULTS §3), rounded up.
pub const C_FT0_TOLERANCE: f64 = 0.15;

impl ObliqueComparison {
    /// The report's "Oblique flow" section.
    pub fn report(&self) -> String {
        let mut o = String::new();
        let (a, b, u, f) = (
            &self.apcsf_10x4_7,
            &self.apcsf_8x3_5,
            &self.uiuc_11x4_7_axial,
            &self.fit,
        );
        let _ = writeln!(
            o,
            "== Oblique flow: {} blade-element model against Gill & D'Andrea (Drones 2019) ==",
            self.propeller
        );
        let _ = writeln!(
            o,
            "  data: their Appendix A multinomial fits of wind-tunnel measurements (secondary transcription; raw data not available),\n  data/oblique_flow_gill2019/. Validation only: the model is calibrated on UIUC static data. Serrano et al.: no numbers found."
        );
        let _ = writeln!(
            o,
            "  model at {OBLIQUE_RPM:.0} rpm, rho {OBLIQUE_DENSITY}, disk angles {DISK_ANGLES_DEG:?} deg, V/(OmegaR) 0..{ADVANCE_RATIO_MAX} step {ADVANCE_RATIO_STEP}, lambda_c <= {LAMBDA_C_MAX} ({} points)",
            self.points.len()
        );
        let _ = writeln!(
            o,
            "  normalisation F = C 0.5 rho pi R^2 (Omega R)^2, M = C ... R; C_FH > 0 drag along the relative wind, C_MR > 0 rolls towards the retreating side"
        );
        let _ = writeln!(
            o,
            "  multinomial fitted to the model by least squares; rms residual / C_FT0: C_FT {:.4}, C_FH {:.4}, C_MR {:.4}; C_MQ / C_MQ0 {:.4}",
            self.fit_rms[0], self.fit_rms[1], self.fit_rms[3], self.fit_rms[2]
        );
        let _ = write!(
            o,
            "  static C_FT of the model at {OBLIQUE_RPM:.0} rpm: {:.4} (the fit's C_FT0 below is the intercept over the grid)",
            self.points[0].c_ft
        );
        match self.measured_static {
            Some((rpm, c)) => {
                let _ = writeln!(o, "; UIUC measured at {rpm:.0} rpm: {c:.4}");
            }
            None => {
                let _ = writeln!(o);
            }
        }
        let _ = writeln!(
            o,
            "  bands (fixed before the comparison): C_FT0 within {:.0} % of both SF; a ratio within the two SF's span +- {:.0} % of the larger",
            100.0 * C_FT0_TOLERANCE,
            100.0 * RATIO_MARGIN
        );
        let _ = writeln!(
            o,
            "  coefficient      model 11x4.7SF   Gill 10x4.7SF   Gill 8x3.5SF   Gill UIUC 11x4.7SF axial   band                    in band"
        );
        let c0 = [f.thrust[0], a.thrust[0], b.thrust[0], u.thrust[0]];
        let tol = C_FT0_TOLERANCE;
        let _ = writeln!(
            o,
            "  C_FT0            {:>12.4}     {:>11.4}    {:>11.4}    {:>11.4}                 {:.4} .. {:.4}        {}",
            c0[0],
            c0[1],
            c0[2],
            c0[3],
            c0[1].max(c0[2]) * (1.0 - tol),
            c0[1].min(c0[2]) * (1.0 + tol),
            yes(self.c_ft0_within())
        );
        let (rf, ra, rb, ru) = (
            f.thrust_ratios(),
            a.thrust_ratios(),
            b.thrust_ratios(),
            u.thrust_ratios(),
        );
        for (i, name) in RATIO_NAMES.iter().enumerate() {
            let axial = matches!(i, 0 | 2);
            let (lo, hi) = ratio_band(ra[i], rb[i]);
            let compared = !matches!(i, 4 | 6);
            let gill = |r: f64| {
                if compared {
                    format!("{r:>11.4}")
                } else {
                    format!("{r:>11.1e}")
                }
            };
            let _ = writeln!(
                o,
                "  {name:<16} {:>12.4}     {}    {}    {:>11}                 {}        {}",
                rf[i],
                gill(ra[i]),
                gill(rb[i]),
                if axial { format!("{:.4}", ru[i]) } else { "-".to_owned() },
                if compared {
                    format!("{lo:+.3} .. {hi:+.3}")
                } else {
                    "(~0 in the data)".to_owned()
                },
                if compared { yes((lo..=hi).contains(&rf[i])) } else { "-" }
            );
        }
        let _ = writeln!(
            o,
            "  C_MQ0            {:>12.5}     {:>11.5}    {:>11.5}    {:>11.5}",
            f.torque[0], a.torque[0], b.torque[0], u.torque[0]
        );
        for (i, name) in ["k6/C_MQ0", "k7/C_MQ0", "k8/C_MQ0"].iter().enumerate() {
            let r = |m: &Multinomial| m.torque[i + 1] / m.torque[0];
            let _ = writeln!(
                o,
                "  {name:<16} {:>12.4}     {:>11.4}    {:>11.4}    {:>11}",
                r(f),
                r(a),
                r(b),
                if i == 1 { "-".to_owned() } else { format!("{:.4}", r(u)) }
            );
        }
        let _ = writeln!(
            o,
            "  where they part (docs/ARCHITECTURE.md §3.9): C_FH, the model's 32-41 % of the data's (no radial drag, flapping or hub drag);\n  C_MR, 1.5-1.7 times the data's (rigid blades, inflow uniform across the disk); the torque's rise with mu (k7)."
        );
        let _ = writeln!(
            o,
            "  loads at the disk angles (model / Gill 10x4.7SF / Gill 8x3.5SF at the same mu, lambda_c):"
        );
        let _ = writeln!(
            o,
            "   beta  V/OR     mu  lam_c   C_FT model  10x4.7  8x3.5    C_FH model  10x4.7  8x3.5    C_MR model  10x4.7  8x3.5"
        );
        for p in self.points.iter().filter(|p| {
            [0.05, 0.1, 0.2, 0.3]
                .iter()
                .any(|nu| (p.advance_ratio - nu).abs() < 1e-9)
        }) {
            let (m, l) = (p.mu, p.lambda_c);
            let _ = writeln!(
                o,
                "   {:4.0}  {:.3}  {:.3}  {:.3}      {:.4}  {:.4} {:.4}        {:.4}  {:.4} {:.4}        {:.4}  {:.4} {:.4}",
                p.disk_angle_deg,
                p.advance_ratio,
                m,
                l,
                p.c_ft,
                a.c_ft(m, l),
                b.c_ft(m, l),
                p.c_fh,
                a.c_fh(m, l),
                b.c_fh(m, l),
                p.c_mr,
                a.c_mr(m, l),
                b.c_mr(m, l)
            );
        }
        o
    }

    /// Whether the model's C_FT0 is within [`C_FT0_TOLERANCE`] of both of
    /// Gill's APC Slow Flyers.
    pub fn c_ft0_within(&self) -> bool {
        let c = self.fit.thrust[0];
        [&self.apcsf_10x4_7, &self.apcsf_8x3_5]
            .iter()
            .all(|g| (c / g.thrust[0] - 1.0).abs() <= C_FT0_TOLERANCE)
    }
}

fn yes(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "NO"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tables_parse_with_the_documented_rows() {
        let o = gill_oblique_fits();
        assert_eq!(o.len(), 20);
        let a = find(&o, "apcsf-10x4.7");
        // the values of data/oblique_flow_gill2019/PROVENANCE.md
        assert_eq!(a.thrust, [0.032, -0.065, 0.17, -0.41]);
        assert_eq!((a.h_force[0], a.roll[0], a.pitch[0]), (0.025, 0.026, 0.015));
        assert_eq!(a.torque, [4.2e-3, 2.8e-3, 0.012, -0.062]);
        assert_eq!((a.diameter_in, a.pitch_in), (10.0, 4.7));
        let u = gill_axial_fits();
        assert_eq!(u.len(), 180);
        assert_eq!(find(&u, "apcsf-11x4.7").thrust, [0.029, -0.060, 0.0, -0.47]);
    }

    #[test]
    fn a_bad_row_names_file_line_and_field() {
        let h = COLUMNS.join(",");
        let e = parse_multinomial("x.csv", &format!("# c\n{h}\na,1,2,0.03,x,0,0,0,0,0,0,0,0,0,0,0,0\n")).unwrap_err();
        assert!(e.contains("x.csv, line 3") && e.contains("k1"), "{e}");
        let e = parse_multinomial("x.csv", &format!("{h}\na,1,2,0.03\n")).unwrap_err();
        assert!(e.contains("line 2") && e.contains("4 fields"), "{e}");
        let e = parse_multinomial("y.csv", "code,d\n").unwrap_err();
        assert!(e.contains("y.csv, line 1") && e.contains("header"), "{e}");
        assert!(parse_multinomial("z.csv", &h).unwrap_err().contains("no data rows"));
    }

    #[test]
    fn least_squares_recovers_an_exact_multinomial() {
        let x = [0.03, -0.06, 0.17, -0.4];
        let rows: Vec<_> = (0..30)
            .map(|i| {
                let (m, l) = (0.01 * i as f64, 0.004 * (i % 7) as f64);
                let a = [1.0, l, m * m, l * l];
                (a, a.iter().zip(&x).map(|(a, x)| a * x).sum())
            })
            .collect();
        let y = least_squares(&rows);
        for (a, b) in x.iter().zip(&y) {
            assert!((a - b).abs() < 1e-12, "{x:?} {y:?}");
        }
        assert!(rms(&rows, &y) < 1e-15);
    }
}
