//! Calibration of the blade-element model against measured static thrust
//! and power (the paper's "validation", section 2), and the prediction of
//! measurements not used in the fit.
//!
//! **What is fitted.** One lift scale factor k_L and one drag scale factor
//! k_D, the same on all four sections, by Levenberg–Marquardt on the
//! relative errors of C_T and C_P at every static point used. Static data
//! vary only the Reynolds number, which does not separate the sections, so
//! per-section factors would not be identifiable from them: the factors are
//! stored per section (the load-map format carries them so) but fitted as
//! one. A zero-lift angle shift per section is applied too, but it is not
//! fitted: it comes from each airfoil's polars alone
//! ([`super::polar::Airfoil::zero_lift_shift_deg`]). Fitting it as a third
//! parameter is ill-posed on static data (it trades off against k_L; the
//! free fit runs to k_L ≈ 3, Δα₀ ≈ −3°).
//!
//! **What is not fitted.** The J-sweeps (wind-tunnel runs at forward
//! speed) are only predicted, never used here.

use super::bem::{BladeElementRotor, Calibration, RotorCondition};
use super::measurements::{StaticPoint, SweepPoint};

/// Density used for the non-dimensional comparisons [kg/m³] (the UIUC
/// coefficients are density-free; ρ only enters the Reynolds number).
pub(crate) const TEST_DENSITY: f64 = 1.225;

/// Number of fitted parameters: ln k_L, ln k_D.
const N: usize = 2;

/// Model C_T and C_P at rotor speed `rpm` and advance ratio `j`.
pub(crate) fn coefficients(rotor: &BladeElementRotor, rpm: f64, j: f64) -> Result<(f64, f64), String> {
    let n = rpm / 60.0;
    let d = 2.0 * rotor.geometry.radius;
    let rho = TEST_DENSITY;
    let s = rotor.solve(&RotorCondition {
        omega: 2.0 * std::f64::consts::PI * n,
        v_inplane: 0.0,
        v_axial: j * n * d,
        rho,
    })?;
    let ct = s.loads.thrust / (rho * n * n * d.powi(4));
    let cp = 2.0 * std::f64::consts::PI * s.loads.torque / (rho * n * n * d.powi(5));
    Ok((ct, cp))
}

/// Result of a calibration.
#[derive(Debug, Clone)]
pub struct CalibrationResult {
    /// The fitted calibration.
    pub calibration: Calibration,
    /// RMS of the relative C_T errors over the static points.
    pub ct_rms: f64,
    /// RMS of the relative C_P errors.
    pub cp_rms: f64,
    /// Largest relative C_T error.
    pub ct_max: f64,
    /// Largest relative C_P error.
    pub cp_max: f64,
}

fn with(rotor: &BladeElementRotor, x: &[f64; N], shifts: &[f64], fitted_to: &str) -> Result<BladeElementRotor, String> {
    let ns = rotor.geometry.sections.len();
    let c = Calibration {
        lift_scale: vec![x[0].exp(); ns],
        drag_scale: vec![x[1].exp(); ns],
        alpha_shift_deg: shifts.to_vec(),
        fitted_to: fitted_to.to_owned(),
    };
    BladeElementRotor::new(rotor.geometry.clone(), rotor.airfoils.clone(), c, rotor.discretization)
}

fn residuals(
    sets: &[(&BladeElementRotor, &[StaticPoint])],
    x: &[f64; N],
    shifts: &[f64],
    fitted_to: &str,
) -> Result<Vec<f64>, String> {
    let mut r = Vec::new();
    for (rotor, data) in sets {
        let rotor = with(rotor, x, shifts, fitted_to)?;
        for p in data.iter() {
            let (ct, cp) = coefficients(&rotor, p.rpm, 0.0)?;
            r.push(ct / p.ct - 1.0);
            r.push(cp / p.cp - 1.0);
        }
    }
    Ok(r)
}

/// Fit k_L, k_D and Δα₀ to the static data (see the module documentation).
pub fn calibrate(
    sets: &[(&BladeElementRotor, &[StaticPoint])],
    shifts: &[f64],
    fitted_to: &str,
) -> Result<CalibrationResult, String> {
    // Parameters: ln k_L, ln k_D (the zero-lift shifts are given).
    let mut x = [0.0f64; N];
    let cost = |r: &[f64]| r.iter().map(|e| e * e).sum::<f64>();
    let mut r = residuals(sets, &x, shifts, fitted_to)?;
    let mut c = cost(&r);
    let mut lambda = 1e-3;
    for _ in 0..50 {
        // Jacobian by central differences.
        let h = [1e-4, 1e-4];
        let mut jac = vec![[0.0f64; N]; r.len()];
        for k in 0..N {
            let (mut xp, mut xm) = (x, x);
            xp[k] += h[k];
            xm[k] -= h[k];
            let rp = residuals(sets, &xp, shifts, fitted_to)?;
            let rm = residuals(sets, &xm, shifts, fitted_to)?;
            for i in 0..r.len() {
                jac[i][k] = (rp[i] - rm[i]) / (2.0 * h[k]);
            }
        }
        let mut improved = false;
        for _ in 0..20 {
            // (JᵀJ + λ diag(JᵀJ)) δ = −Jᵀ r
            let mut a = [[0.0f64; N]; N];
            let mut g = [0.0f64; N];
            for (i, row) in jac.iter().enumerate() {
                for p in 0..N {
                    g[p] -= row[p] * r[i];
                    for q in 0..N {
                        a[p][q] += row[p] * row[q];
                    }
                }
            }
            for (p, row) in a.iter_mut().enumerate() {
                row[p] *= 1.0 + lambda;
            }
            let Some(delta) = solve(a, g) else { break };
            let xn: [f64; N] = std::array::from_fn(|k| x[k] + delta[k]);
            let rn = residuals(sets, &xn, shifts, fitted_to)?;
            let cn = cost(&rn);
            if cn < c {
                let done = (c - cn) < 1e-12 * c.max(1e-30);
                x = xn;
                r = rn;
                c = cn;
                lambda = (lambda * 0.3).max(1e-9);
                improved = !done;
                break;
            }
            lambda *= 10.0;
        }
        if !improved {
            break;
        }
    }
    let fitted = with(sets[0].0, &x, shifts, fitted_to)?;
    let ct: Vec<f64> = r.iter().step_by(2).map(|e| e.abs()).collect();
    let cp: Vec<f64> = r.iter().skip(1).step_by(2).map(|e| e.abs()).collect();
    let rms = |v: &[f64]| (v.iter().map(|e| e * e).sum::<f64>() / v.len() as f64).sqrt();
    Ok(CalibrationResult {
        calibration: fitted.calibration,
        ct_rms: rms(&ct),
        cp_rms: rms(&cp),
        ct_max: ct.iter().copied().fold(0.0, f64::max),
        cp_max: cp.iter().copied().fold(0.0, f64::max),
    })
}

fn solve(mut a: [[f64; N]; N], mut b: [f64; N]) -> Option<[f64; N]> {
    for col in 0..N {
        let piv = (col..N).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        let pivot_row = a[col];
        for row in col + 1..N {
            let f = a[row][col] / pivot_row[col];
            for (x, p) in a[row][col..].iter_mut().zip(&pivot_row[col..]) {
                *x -= f * p;
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; N];
    for row in (0..N).rev() {
        let s: f64 = (row + 1..N).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    Some(x)
}

/// One predicted J-sweep point beside the measurement.
#[derive(Debug, Clone, Copy)]
pub struct SweepComparison {
    /// Nominal rpm of the sweep.
    pub rpm: f64,
    /// The measurement.
    pub measured: SweepPoint,
    /// Model C_T.
    pub ct: f64,
    /// Model C_P.
    pub cp: f64,
}

impl SweepComparison {
    /// Relative C_T error.
    pub fn ct_error(&self) -> f64 {
        self.ct / self.measured.ct - 1.0
    }
    /// Relative C_P error.
    pub fn cp_error(&self) -> f64 {
        self.cp / self.measured.cp - 1.0
    }
    /// Absolute C_T error.
    pub fn ct_abs_error(&self) -> f64 {
        self.ct - self.measured.ct
    }
}

/// Predict every point of the sweeps.
pub fn predict_sweeps(
    rotor: &BladeElementRotor,
    sweeps: &[super::measurements::Sweep],
) -> Result<Vec<SweepComparison>, String> {
    let mut out = Vec::new();
    for s in sweeps {
        for p in &s.points {
            let (ct, cp) = coefficients(rotor, s.rpm, p.j)?;
            out.push(SweepComparison {
                rpm: s.rpm,
                measured: *p,
                ct,
                cp,
            });
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_linear_solver_solves() {
        let a = [[4.0, 1.0], [1.0, 3.0]];
        let x = solve(a, [1.0, 2.0]).unwrap();
        for (row, b) in a.iter().zip([1.0, 2.0]) {
            let s: f64 = row.iter().zip(&x).map(|(p, q)| p * q).sum();
            assert!((s - b).abs() < 1e-12);
        }
    }
}
