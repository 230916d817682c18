//! Linearization at a trim (docs/ARCHITECTURE.md §12.4):
//! δẋ = A δx + B δu, δy = C δx + D δu, by central differences of the
//! nonlinear derivative and outputs ([`crate::state::Coordinates`]).
//!
//! **Steps.** Each variable gets its own step, 10⁻⁴ of a scale of its kind
//! (1 m, 1 m/s, 0.1 rad, 0.1 rad/s, 100 rad/s for rotor speeds and
//! commands, 1 m/s for the wind; with the powertrain 1 V for the
//! controllers' integrals and the RC voltage, 0.01 for the state of
//! charge): small enough that the truncation error (∝ h²) is negligible,
//! large enough that rounding (∝ ε/h) is, too. The state of charge is read
//! through the open-circuit curve clamped to [0, 1] (§2.8.3): at a full
//! pack, s = 1, a central difference would straddle the clamp and halve
//! the slope, so within a step of 1 its column is the one-sided
//! second-order difference (3 f(s) − 4 f(s − h) + f(s − 2h))/(2h), the
//! slope of a discharging pack.
//! **Check.** Every matrix is computed again with all steps halved; the
//! largest change of an entry,
//! relative to its row's largest response, is reported and must stay below
//! [`STEP_TOLERANCE`]. The load map is
//! C1 but piecewise cubic: its second derivative jumps at the grid nodes,
//! which a step across one shows here at order h, not as a kink.

use nalgebra::DMatrix;
use quadrotor_plant::Quadrotor;
use serde::Serialize;

use crate::modes::{modes_with, Mode};
use crate::state::{Coordinates, INPUTS, SOC, STATES};
use crate::trim::Trim;

/// Largest change of an entry when the steps are halved, relative to the
/// largest response of its row (see [`StepCheck`]). Where the model is
/// smooth the change is of order h² (≪ 10⁻⁸); at exactly zero airspeed the
/// fuselage drag ∝ |v| v has no second derivative and its central
/// difference is h·ρ·C_D·A/(2m) instead of 0, ≈ 4·10⁻⁶ of the rows'
/// response for the default vehicle: the tolerance lets that through and
/// nothing larger.
pub const STEP_TOLERANCE: f64 = 1e-5;

/// A named, unit-carrying variable of the linear model.
#[derive(Debug, Clone, Serialize)]
pub struct Signal {
    /// Name (Quadrotor.fmu's for inputs and outputs).
    pub name: String,
    /// Unit.
    pub unit: String,
    /// Value at the trim.
    pub trim: f64,
}

/// The result of the halving check: every entry J_ij of [A B] and [C D]
/// is computed with the steps h and h/2; its change |ΔJ_ij|·s_j, s_j the
/// column's step scale, is divided by the row's largest response
/// max_j |J_ij|·s_j.
#[derive(Debug, Clone, Serialize)]
pub struct StepCheck {
    /// Largest relative change of an entry of A, B, C or D.
    pub worst: f64,
    /// Where: matrix, row number and column name.
    pub at: String,
    /// The tolerance it was held to.
    pub tolerance: f64,
}

/// The linear model around a trim.
#[derive(Debug, Clone)]
pub struct LinearModel {
    /// The trim.
    pub trim: Trim,
    /// States with their trim values.
    pub states: Vec<Signal>,
    /// Inputs (Quadrotor.fmu's) with their trim values.
    pub inputs: Vec<Signal>,
    /// Outputs (Quadrotor.fmu's Real outputs) with their trim values.
    pub outputs: Vec<Signal>,
    /// ẋ at the trim, f(x_trim, u_trim), in the units of the states per
    /// second: the ground velocity in the position rows, the state of
    /// charge's discharge ṡ₀ = −i/Q \[1/s\] in its row (the powertrain's
    /// one state not at rest in a trim), zero to the trim's tolerance
    /// elsewhere. QuadrotorLinear.fmu integrates the position rows and the
    /// state of charge's row of it as a constant drift.
    pub f0: Vec<f64>,
    /// ∂f/∂x.
    pub a: DMatrix<f64>,
    /// ∂f/∂u.
    pub b: DMatrix<f64>,
    /// ∂g/∂x.
    pub c: DMatrix<f64>,
    /// ∂g/∂u.
    pub d: DMatrix<f64>,
    /// The halving check.
    pub step_check: StepCheck,
}

/// The step of state `k` at `scale` (1 for the documented steps).
fn state_step(k: usize, scale: f64) -> f64 {
    let s = match k {
        0..=5 => 1.0,
        6..=11 => 0.1,
        12..=15 => 100.0,
        SOC => 0.01,
        _ => 1.0,
    };
    1e-4 * s * scale
}

fn input_step(k: usize, scale: f64) -> f64 {
    1e-4 * if k < 4 { 100.0 } else { 1.0 } * scale
}

/// The typical magnitude of a quantity in `unit`.
fn unit_scale(unit: &str) -> f64 {
    match unit {
        "rad" | "rad/s" | "N.m" => 0.1,
        _ => 1.0,
    }
}

type Jacobians = (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>);

fn jacobians(c: &Coordinates<'_>, x0: &[f64], u0: &[f64; 7], scale: f64) -> Result<Jacobians, String> {
    let n = c.n_states();
    let ny = Coordinates::outputs().len();
    let (mut a, mut cm) = (DMatrix::zeros(n, n), DMatrix::zeros(ny, n));
    let (mut b, mut d) = (DMatrix::zeros(n, 7), DMatrix::zeros(ny, 7));
    for k in 0..n {
        let h = state_step(k, scale);
        if c.powertrain() && k == SOC && x0[k] + h > 1.0 {
            // one-sided, below the clamp of the open-circuit curve at s = 1
            let (mut x1, mut x2) = (x0.to_vec(), x0.to_vec());
            x1[k] -= h;
            x2[k] -= 2.0 * h;
            let f = [c.derivative(x0, u0)?, c.derivative(&x1, u0)?, c.derivative(&x2, u0)?];
            let g = [c.output(x0, u0)?, c.output(&x1, u0)?, c.output(&x2, u0)?];
            let back = |v: &[Vec<f64>; 3], i: usize| (3.0 * v[0][i] - 4.0 * v[1][i] + v[2][i]) / (2.0 * h);
            for i in 0..n {
                a[(i, k)] = back(&f, i);
            }
            for i in 0..ny {
                cm[(i, k)] = back(&g, i);
            }
            continue;
        }
        let (mut xp, mut xm) = (x0.to_vec(), x0.to_vec());
        xp[k] += h;
        xm[k] -= h;
        let (fp, fm) = (c.derivative(&xp, u0)?, c.derivative(&xm, u0)?);
        let (gp, gm) = (c.output(&xp, u0)?, c.output(&xm, u0)?);
        for i in 0..n {
            a[(i, k)] = (fp[i] - fm[i]) / (2.0 * h);
        }
        for i in 0..ny {
            cm[(i, k)] = (gp[i] - gm[i]) / (2.0 * h);
        }
    }
    for k in 0..7 {
        let h = input_step(k, scale);
        let (mut up, mut um) = (*u0, *u0);
        up[k] += h;
        um[k] -= h;
        let (fp, fm) = (c.derivative(x0, &up)?, c.derivative(x0, &um)?);
        let (gp, gm) = (c.output(x0, &up)?, c.output(x0, &um)?);
        for i in 0..n {
            b[(i, k)] = (fp[i] - fm[i]) / (2.0 * h);
        }
        for i in 0..ny {
            d[(i, k)] = (gp[i] - gm[i]) / (2.0 * h);
        }
    }
    Ok((a, b, cm, d))
}

/// The largest change between two estimates of [M N] (the rows of one
/// function, the columns of its states and its inputs), each entry scaled
/// by its column's step scale and divided by the largest scaled entry of
/// its row or the row's typical magnitude (`floors`), whichever is larger:
/// the change of a row's response to a perturbation of typical size,
/// relative to that row's largest response (a row that hardly responds to
/// anything is measured against the size of its quantity instead).
fn change(
    pair: [(&DMatrix<f64>, &DMatrix<f64>); 2],
    scales: [&[f64]; 2],
    floors: &[f64],
    matrices: [&str; 2],
    columns: [&[String]; 2],
    worst: &mut (f64, String),
) {
    let rows = pair[0].0.nrows();
    for i in 0..rows {
        let mut row_scale: f64 = floors[i];
        for (m, (a, b)) in pair.iter().enumerate() {
            for j in 0..a.ncols() {
                row_scale = row_scale
                    .max(a[(i, j)].abs() * scales[m][j])
                    .max(b[(i, j)].abs() * scales[m][j]);
            }
        }
        if row_scale == 0.0 {
            continue;
        }
        for (m, (a, b)) in pair.iter().enumerate() {
            for j in 0..a.ncols() {
                let c = (a[(i, j)] - b[(i, j)]).abs() * scales[m][j] / row_scale;
                if c > worst.0 {
                    *worst = (c, format!("{}[{i}, {}]", matrices[m], columns[m][j]));
                }
            }
        }
    }
}

/// Linearize `plant` (the one trimmed) at `trim`.
pub fn linearize(plant: &Quadrotor, trim: &Trim) -> Result<LinearModel, String> {
    let c = Coordinates::new(plant);
    let (x0, u0) = (&trim.x, &trim.u);
    let (a, b, cm, d) = jacobians(&c, x0, u0, 1.0)?;
    let (a2, b2, c2, d2) = jacobians(&c, x0, u0, 0.5)?;
    let state_names: Vec<String> = c.states().iter().map(|s| s.0.to_owned()).collect();
    let input_names: Vec<String> = INPUTS.iter().map(|s| s.0.to_owned()).collect();
    let mut worst = (0.0, "nothing".to_owned());
    let xs: Vec<f64> = (0..c.n_states()).map(|k| state_step(k, 1.0)).collect();
    let us: Vec<f64> = (0..7).map(|k| input_step(k, 1.0)).collect();
    let cols = [&state_names[..], &input_names[..]];
    // typical magnitudes: a state's scale per second for ẋ; for an output
    // its trim value or the scale of its unit
    let x_floor: Vec<f64> = (0..c.n_states()).map(|k| state_step(k, 1.0) * 1e4).collect();
    let y0 = c.output(x0, u0)?;
    let y_floor: Vec<f64> = Coordinates::outputs()
        .iter()
        .zip(&y0)
        .map(|((_, unit), v)| v.abs().max(unit_scale(unit)))
        .collect();
    change(
        [(&a, &a2), (&b, &b2)],
        [&xs, &us],
        &x_floor,
        ["A", "B"],
        cols,
        &mut worst,
    );
    change(
        [(&cm, &c2), (&d, &d2)],
        [&xs, &us],
        &y_floor,
        ["C", "D"],
        cols,
        &mut worst,
    );
    if worst.0 > STEP_TOLERANCE {
        return Err(format!(
            "linearization at {}: halving the finite-difference steps changes {} by {:.2e} of its row's largest response (tolerance {STEP_TOLERANCE:e}): the model is not differentiable there",
            trim.condition, worst.1, worst.0
        ));
    }
    let signal = |(name, unit): &(&str, &str), trim: f64| Signal {
        name: (*name).to_owned(),
        unit: (*unit).to_owned(),
        trim,
    };
    Ok(LinearModel {
        f0: c.derivative(x0, u0)?,
        trim: trim.clone(),
        states: c.states().iter().zip(x0).map(|(s, &v)| signal(s, v)).collect(),
        inputs: INPUTS.iter().zip(u0).map(|(s, &v)| signal(s, v)).collect(),
        outputs: Coordinates::outputs()
            .iter()
            .zip(&y0)
            .map(|(s, &v)| signal(s, v))
            .collect(),
        a,
        b,
        c: cm,
        d,
        step_check: StepCheck {
            worst: worst.0,
            at: worst.1,
            tolerance: STEP_TOLERANCE,
        },
    })
}

impl LinearModel {
    /// The modes of A ([`crate::modes()`]); with the powertrain its motor
    /// poles are named apart (`motor lag` at −1/τ, `motor electrical
    /// pole`), −1/τ read from B as ∂Ω̇_1/∂Ω_cmd,1 = K_p K_t/(R J) = 1/τ
    /// (C.4).
    pub fn modes(&self) -> Vec<Mode> {
        let names: Vec<String> = self.states.iter().map(|s| s.name.clone()).collect();
        let lag = (self.a.nrows() == STATES.len()).then(|| -self.b[(12, 0)]);
        modes_with(&self.a, &names, lag)
    }

    /// Index of the state `name`.
    pub fn state_index(&self, name: &str) -> Option<usize> {
        self.states.iter().position(|s| s.name == name)
    }

    /// Index of the output `name`.
    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|s| s.name == name)
    }
}
