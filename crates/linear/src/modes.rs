//! Modes of the linear model (docs/ARCHITECTURE.md §12.5): the eigenvalues
//! of A with their eigenvectors, frequency, damping and a name in words.
//!
//! Eigenvalues come from nalgebra's real Schur decomposition; each
//! eigenvector from inverse iteration on (A − λ̃ I) in complex arithmetic,
//! λ̃ a hair off λ. A mode is named after the group of states that carries
//! most of its eigenvector — horizontal translation (x, y, u, v), heave
//! (z, w), roll (φ, p), pitch (θ, q), yaw (ψ, r), the motors (Ω_1…Ω_4);
//! with the powertrain the speed controllers (ξ_1…ξ_4), the battery's RC
//! pair (v₁) and its state of charge (s) — each component measured against
//! a scale of its kind (1 m, 1 m/s, 0.1 rad, 0.1 rad/s, 10 rad/s, 1 V, 1 V,
//! 0.01), and after the eigenvalue's kind: an integrator (λ = 0), a
//! subsidence (real, negative), a divergence (real, positive) or an
//! oscillation (a complex pair; one entry per pair).
//!
//! **Powertrain** (docs/ARCHITECTURE.md §12.5). Each rotor's motor and PI
//! speed controller give two real poles: the designed closed loop −1/τ
//! (`motor lag`, as the lag model's) and the motor's own electrical pole
//! −a = −(K_t²/R + ∂Q/∂Ω)/J, which the PI's zero at −K_i/K_p cancels in
//! Ω/Ω_cmd (the mode is not excited by the command, but it is in A:
//! `motor electrical pole`). A alone cannot tell the two apart (the pair's
//! block is symmetric in them), so [`modes`] names both `motor
//! subsidence`; `LinearModel::modes` knows −1/τ from B (∂Ω̇/∂Ω_cmd = 1/τ)
//! and names them. The battery gives `battery RC subsidence`, near
//! −1/(R₁,pack C₁,pack), and the state of charge's mode, near 0: a small
//! divergence, because the controllers draw constant power, so a lower
//! open-circuit voltage draws more current.

use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;

/// Eigenvalues closer to 0 than this (times 1 + ‖A‖) are integrators.
pub(crate) const ZERO: f64 = 1e-9;

/// One mode.
#[derive(Debug, Clone, Serialize)]
pub struct Mode {
    /// Its name in words (`heave subsidence`, `motor lag`, …).
    pub name: String,
    /// Real part of the eigenvalue \[1/s\].
    pub re: f64,
    /// Imaginary part, ≥ 0 (the pair's other member is implied) \[rad/s\].
    pub im: f64,
    /// Natural frequency |λ| \[rad/s\].
    pub frequency: f64,
    /// Damping ratio −Re λ / |λ| (1 for a subsidence, NaN for λ = 0).
    pub damping: f64,
    /// Time constant −1/λ of a real mode \[s\] (infinite for λ = 0, NaN for
    /// a pair).
    pub time_constant: f64,
    /// The largest scaled eigenvector components: (state, share of the
    /// vector's squared norm), largest first, shares ≥ 1 %.
    pub participation: Vec<(String, f64)>,
}

const GROUPS: [(&str, &[usize]); 9] = [
    ("horizontal translation", &[0, 1, 3, 4]),
    ("heave", &[2, 5]),
    ("roll", &[6, 9]),
    ("pitch", &[7, 10]),
    ("yaw", &[8, 11]),
    ("motor", &[12, 13, 14, 15]),
    ("speed controller", &[16, 17, 18, 19]),
    ("battery RC", &[20]),
    ("state of charge", &[21]),
];

/// The groups of a rotor's motor and its speed controller, named together.
const MOTOR_FAMILY: [&str; 2] = ["motor", "speed controller"];

use crate::state::typical_size as scale;

/// The eigenvector of `a` for `lambda` by inverse iteration.
fn eigenvector(a: &DMatrix<f64>, lambda: Complex<f64>) -> DVector<Complex<f64>> {
    let n = a.nrows();
    let shift = lambda + Complex::new(1e-10 * (1.0 + lambda.norm()), 1e-10 * (1.0 + lambda.norm()));
    let m: DMatrix<Complex<f64>> = DMatrix::from_fn(n, n, |i, j| {
        Complex::new(a[(i, j)], 0.0) - if i == j { shift } else { Complex::new(0.0, 0.0) }
    });
    let lu = m.lu();
    let mut v = DVector::from_fn(n, |i, _| Complex::new(1.0 + 0.1 * i as f64, 0.05 * i as f64));
    for _ in 0..4 {
        match lu.solve(&v) {
            Some(w) if w.iter().all(|c| c.re.is_finite() && c.im.is_finite()) => {
                let norm = w.norm();
                if norm == 0.0 {
                    break;
                }
                v = w.unscale(norm);
            }
            _ => break,
        }
    }
    v
}

/// What a state is, in words.
fn phrase(state: usize) -> &'static str {
    [
        "north position",
        "east position",
        "altitude",
        "forward speed",
        "lateral speed",
        "vertical speed",
        "roll angle",
        "pitch angle",
        "heading",
        "roll rate",
        "pitch rate",
        "yaw rate",
        "rotor speed",
        "rotor speed",
        "rotor speed",
        "rotor speed",
        "speed controller integral",
        "speed controller integral",
        "speed controller integral",
        "speed controller integral",
        "battery RC voltage",
        "state of charge",
    ]
    .get(state)
    .copied()
    .unwrap_or("rotor speed")
}

/// What the powertrain's motor poles are: the designed closed loop −1/τ
/// and the motor's electrical pole −a it cancels \[1/s\], when known.
#[derive(Debug, Clone, Copy)]
pub(crate) struct MotorPoles {
    lag: f64,
    electrical: f64,
}

impl MotorPoles {
    /// From A with the powertrain's states and the closed-loop pole
    /// `lag` = −1/τ: rotor 1's (Ω_1, ξ_1) block has the eigenvalues −1/τ
    /// and −a, whose product is its determinant.
    pub(crate) fn of(a: &DMatrix<f64>, lag: f64) -> MotorPoles {
        let (w, x) = (12, 16);
        let det = a[(w, w)] * a[(x, x)] - a[(w, x)] * a[(x, w)];
        MotorPoles {
            lag,
            electrical: det / lag,
        }
    }
}

/// The name of a powertrain mode carried by the motors and controllers, a
/// real subsidence at `re`.
fn motor_name(re: f64, poles: Option<MotorPoles>) -> &'static str {
    match poles {
        Some(p) if (re - p.lag).abs() <= (re - p.electrical).abs() => "motor lag",
        Some(_) => "motor electrical pole",
        None => "motor subsidence",
    }
}

/// The kind of a mode from its eigenvalue (`zero`: what counts as 0).
fn kind_of(lambda: Complex<f64>, zero: f64) -> &'static str {
    if lambda.im.abs() > zero {
        if lambda.re > zero {
            "unstable oscillation"
        } else {
            "oscillation"
        }
    } else if lambda.re > 0.0 {
        "divergence"
    } else {
        "subsidence"
    }
}

/// The mode's name from its eigenvalue, the shares of the state groups
/// (largest first), its dominant state and the motors' pole −1/τ if any.
fn name_of(
    lambda: Complex<f64>,
    zero: f64,
    groups: &[(&str, f64)],
    dominant: usize,
    motor_pole: Option<f64>,
    powertrain: Option<Option<MotorPoles>>,
) -> String {
    let (first, share) = groups[0];
    if lambda.norm() < zero {
        return format!("{} (integrator)", phrase(dominant));
    }
    if let Some(poles) = powertrain {
        return powertrain_name(lambda, zero, groups, poles);
    }
    let kind = kind_of(lambda, zero);
    let motor_share = groups.iter().find(|g| g.0 == "motor").map_or(0.0, |g| g.1);
    let is_motor_pole = motor_pole.is_some_and(|m| lambda.im == 0.0 && (lambda.re - m).abs() <= 1e-6 * m.abs());
    let motor = (is_motor_pole && motor_share >= 0.05) || (first == "motor" && kind == "subsidence");
    let (base, main) = if motor {
        ("motor lag".to_owned(), "motor")
    } else {
        (format!("{first} {kind}"), first)
    };
    let second = groups.iter().find(|g| g.0 != main);
    match second {
        Some(&(second, s2)) if s2 > 0.25 && s2 > 0.4 * share.max(motor_share) => format!("{base}, with {second}"),
        _ => base,
    }
}

/// [`name_of`] for a model with the powertrain: a mode carried mostly by
/// the motors and their controllers together is named by [`motor_name`],
/// the others as without it.
fn powertrain_name(lambda: Complex<f64>, zero: f64, groups: &[(&str, f64)], poles: Option<MotorPoles>) -> String {
    let family: f64 = groups.iter().filter(|g| MOTOR_FAMILY.contains(&g.0)).map(|g| g.1).sum();
    let (first, share) = groups[0];
    let kind = kind_of(lambda, zero);
    // as the lag model: near a motor pole (2 %: the map rotors' ∂Q/∂Ω is
    // not quite the 2Q/Ω of the gains, and the rotors feel the body) with
    // 5 % of the vector on the motors and controllers (a differential
    // pair's vector is mostly the body rate it drives), or mostly theirs
    let near = poles.is_some_and(|p| {
        lambda.im == 0.0
            && [p.lag, p.electrical]
                .iter()
                .any(|&m| (lambda.re - m).abs() <= 0.02 * m.abs())
    });
    let motor = kind == "subsidence" && ((near && family >= 0.05) || family > 0.5);
    let (base, main_share) = if motor {
        (motor_name(lambda.re, poles).to_owned(), family)
    } else {
        (format!("{first} {kind}"), share)
    };
    let second = groups.iter().find(|g| {
        if motor {
            !MOTOR_FAMILY.contains(&g.0)
        } else {
            g.0 != first
        }
    });
    match second {
        Some(&(second, s2)) if s2 > 0.25 && s2 > 0.4 * main_share => format!("{base}, with {second}"),
        _ => base,
    }
}

/// The battery's block of A when nothing else reads its states (the
/// controllers unsaturated: their voltages do not depend on the bus): A is
/// block lower-triangular, the battery's modes are those of its 2×2 block
/// A_bb (with no vehicle component) and a vehicle mode v_t of the leading
/// block A_tt carries the battery's response v_b = (λ I − A_bb)⁻¹ A_bt v_t.
/// A repeated eigenvalue's generalized eigenspace is then taken of A_tt
/// alone: with the battery's slow poles (10⁻⁴–10⁻² 1/s) inside, the
/// null space of (A − λI)^k of [`eigenspace`] for the twelve integrators
/// of hover would take in their directions too (λ^k is below rounding).
struct Battery {
    /// Index of its first state (v₁; then s).
    at: usize,
    /// Its eigenvalues.
    poles: Vec<Complex<f64>>,
}

impl Battery {
    fn of(a: &DMatrix<f64>) -> Option<Battery> {
        let at = crate::state::V_RC;
        let n = a.nrows();
        let reads = (0..at).any(|i| (at..n).any(|j| a[(i, j)] != 0.0));
        if reads {
            return None;
        }
        let block = a.view((at, at), (n - at, n - at)).clone_owned();
        Some(Battery {
            at,
            poles: block.complex_eigenvalues().iter().copied().collect(),
        })
    }

    /// The `k` vectors of the cluster at `lambda`, an eigenvalue of the
    /// battery's block (`battery`) or of the leading block.
    fn vectors(&self, a: &DMatrix<f64>, lambda: Complex<f64>, k: usize, battery: bool) -> Vec<DVector<Complex<f64>>> {
        if battery || k == 1 || lambda.im != 0.0 {
            return vec![eigenvector(a, lambda); k];
        }
        let (n, at) = (a.nrows(), self.at);
        let top = a.view((0, 0), (at, at)).clone_owned();
        let a_bt = a.view((at, 0), (n - at, at)).clone_owned();
        let a_bb = a.view((at, at), (n - at, n - at)).clone_owned();
        let shifted = DMatrix::identity(n - at, n - at) * lambda.re - a_bb;
        let lu = shifted.lu();
        eigenspace(&top, lambda.re, k)
            .into_iter()
            .map(|v| {
                let vb = lu.solve(&(&a_bt * &v)).unwrap_or_else(|| DVector::zeros(n - at));
                DVector::from_fn(n, |r, _| Complex::new(if r < at { v[r] } else { vb[r - at] }, 0.0))
            })
            .collect()
    }

    /// The eigenvalues of A: the leading block's (false) and the battery's
    /// (true), kept apart so that no cluster mixes the two (the battery's
    /// slow poles, 10⁻⁴ 1/s, are within the clustering's tolerance of the
    /// hover integrators when A's norm is large).
    fn eigenvalues(&self, a: &DMatrix<f64>) -> Vec<(Complex<f64>, bool)> {
        let top = a.view((0, 0), (self.at, self.at)).clone_owned();
        let mut out: Vec<(Complex<f64>, bool)> = top.complex_eigenvalues().iter().map(|&l| (l, false)).collect();
        out.extend(self.poles.iter().map(|&l| (l, true)));
        out
    }
}

/// A basis of the generalized eigenspace of the real eigenvalue `lambda`
/// of multiplicity `k`: the null space of (A − λI)^k from its singular
/// value decomposition, turned by a pivoted Gram–Schmidt so that each
/// vector is dominated by one state (in its typical size): a repeated
/// eigenvalue (the integrators of hover, four equal motors) then gives one
/// nameable mode per state instead of k copies of an arbitrary mixture.
fn eigenspace(a: &DMatrix<f64>, lambda: f64, k: usize) -> Vec<DVector<f64>> {
    let n = a.nrows();
    let shifted = a - DMatrix::identity(n, n) * lambda;
    let mut p = DMatrix::identity(n, n);
    for _ in 0..k {
        p = &p * &shifted;
    }
    let svd = p.svd(false, true);
    let vt = svd.v_t.expect("requested");
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]));
    // columns: the k right singular vectors of the smallest singular values,
    // in scaled coordinates
    let mut basis = DMatrix::from_fn(n, k, |r, c| vt[(order[c], r)] / scale(r));
    let mut out = Vec::new();
    for _ in 0..k {
        let (row, _) = (0..n)
            .map(|r| (r, basis.row(r).norm()))
            .max_by(|x, y| x.1.total_cmp(&y.1))
            .expect("n > 0");
        let coeff = basis.row(row).transpose();
        let norm = coeff.norm();
        if norm < 1e-12 {
            break;
        }
        let v = &basis * &coeff / norm;
        let unit = v.normalize();
        // project the direction out of the basis
        let proj = &unit * (unit.transpose() * &basis);
        basis -= proj;
        out.push(DVector::from_fn(n, |r, _| unit[r] * scale(r)));
    }
    out
}

/// The modes of `a` whose states are `names` (the first 12, 16 or 22 of
/// [`crate::state::STATES`]), slowest first. With the powertrain's states
/// the motors' two poles are both named `motor subsidence` (see the module
/// docs; `LinearModel::modes` names them apart).
pub fn modes(a: &DMatrix<f64>, names: &[String]) -> Vec<Mode> {
    modes_with(a, names, None)
}

/// [`modes`], with the powertrain's designed motor pole −1/τ \[1/s\] when
/// known.
pub(crate) fn modes_with(a: &DMatrix<f64>, names: &[String], lag: Option<f64>) -> Vec<Mode> {
    let zero = ZERO * (1.0 + a.norm());
    // the motors' lag −1/τ: the diagonal of the rotor-speed rows
    let motor_pole = (a.nrows() == 16).then(|| a[(12, 12)]).filter(|&m| m < 0.0);
    let powertrain = (a.nrows() == crate::state::STATES.len()).then(|| lag.map(|l| MotorPoles::of(a, l)));
    let downstream = powertrain.and_then(|_| Battery::of(a));
    let eigenvalues: Vec<(Complex<f64>, bool)> = match &downstream {
        Some(d) => d.eigenvalues(a),
        None => a.clone().complex_eigenvalues().iter().map(|&l| (l, false)).collect(),
    };
    // clusters of (numerically) equal eigenvalues of one block; one entry
    // per complex pair
    let same = |x: Complex<f64>, y: Complex<f64>| (x - y).norm() <= 1e-6 * (1.0 + x.norm()) + zero;
    let mut clusters: Vec<(Complex<f64>, usize, bool)> = Vec::new();
    for &(l, battery) in &eigenvalues {
        if l.im < -zero {
            continue;
        }
        let l = if l.im.abs() <= zero { Complex::new(l.re, 0.0) } else { l };
        match clusters.iter_mut().find(|c| c.2 == battery && same(c.0, l)) {
            Some(c) => c.1 += 1,
            None => clusters.push((l, 1, battery)),
        }
    }
    let mut out = Vec::new();
    for (lambda, k, battery) in clusters {
        let vectors: Vec<DVector<Complex<f64>>> = match &downstream {
            Some(d) => d.vectors(a, lambda, k, battery),
            None if lambda.im == 0.0 && k > 1 => eigenspace(a, lambda.re, k)
                .into_iter()
                .map(|v| v.map(|x| Complex::new(x, 0.0)))
                .collect(),
            None => vec![eigenvector(a, lambda); k],
        };
        for v in vectors {
            out.push(mode(lambda, &v, names, zero, motor_pole, powertrain));
        }
    }
    out.sort_by(|x, y| x.frequency.total_cmp(&y.frequency).then(x.name.cmp(&y.name)));
    out
}

fn mode(
    lambda: Complex<f64>,
    v: &DVector<Complex<f64>>,
    names: &[String],
    zero: f64,
    motor_pole: Option<f64>,
    powertrain: Option<Option<MotorPoles>>,
) -> Mode {
    let n = v.len();
    let weights: Vec<f64> = (0..n).map(|k| (v[k] / scale(k)).norm_sqr()).collect();
    let total: f64 = weights.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    let mut groups: Vec<(&str, f64)> = GROUPS
        .iter()
        .map(|(g, idx)| {
            (
                *g,
                idx.iter().filter(|&&k| k < n).map(|&k| weights[k]).sum::<f64>() / total,
            )
        })
        .collect();
    groups.sort_by(|x, y| y.1.total_cmp(&x.1));
    let mut participation: Vec<(String, f64)> = (0..n)
        .map(|k| (names[k].clone(), weights[k] / total))
        .filter(|p| p.1 >= 0.01)
        .collect();
    participation.sort_by(|x, y| y.1.total_cmp(&x.1));
    let dominant = (0..n).max_by(|&i, &j| weights[i].total_cmp(&weights[j])).unwrap_or(0);
    let frequency = lambda.norm();
    let integrator = frequency < zero;
    Mode {
        name: name_of(lambda, zero, &groups, dominant, motor_pole, powertrain),
        re: lambda.re,
        im: lambda.im,
        frequency,
        damping: if integrator { f64::NAN } else { -lambda.re / frequency },
        time_constant: if integrator {
            f64::INFINITY
        } else if lambda.im == 0.0 {
            -1.0 / lambda.re
        } else {
            f64::NAN
        },
        participation,
    }
}

/// The mode table as text, one line per mode.
pub fn table(modes: &[Mode]) -> String {
    let mut s = format!(
        "{:<44} {:>12} {:>11} {:>10} {:>8} {:>9}  {}\n",
        "mode", "Re λ [1/s]", "Im λ [rad/s]", "ω_n [rad/s]", "ζ", "τ [s]", "largest components"
    );
    for m in modes {
        let part: Vec<String> = m
            .participation
            .iter()
            .take(3)
            .map(|(n, w)| format!("{n} {:.0}%", 100.0 * w))
            .collect();
        let fmt = |x: f64| {
            if x.is_nan() {
                "-".to_owned()
            } else if x.is_infinite() {
                "inf".to_owned()
            } else {
                format!("{x:.4}")
            }
        };
        s.push_str(&format!(
            "{:<44} {:>12.5} {:>11.5} {:>10.5} {:>8} {:>9}  {}\n",
            m.name,
            m.re,
            m.im,
            m.frequency,
            fmt(m.damping),
            fmt(m.time_constant),
            part.join(", ")
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped oscillator in (φ, p) and a first-order lag in Ω_1, the rest
    /// integrators: the names and figures follow from the matrix by hand.
    #[test]
    fn a_hand_built_matrix_gives_its_modes() {
        let mut a = DMatrix::zeros(16, 16);
        // φ̇ = p, ṗ = −4 φ − 0.8 p: ω_n = 2, ζ = 0.2
        a[(6, 9)] = 1.0;
        a[(9, 6)] = -4.0;
        a[(9, 9)] = -0.8;
        // Ω̇_1 = −Ω_1 / 0.03
        a[(12, 12)] = -1.0 / 0.03;
        let names: Vec<String> = crate::state::STATES.iter().map(|s| s.0.to_owned()).collect();
        let m = modes(&a, &names);
        assert_eq!(m.len(), 15, "16 eigenvalues, one pair listed once");
        let roll = m.iter().find(|m| m.im > 0.0).unwrap();
        assert!(roll.name.starts_with("roll oscillation"), "{}", roll.name);
        assert!((roll.frequency - 2.0).abs() < 1e-9 && (roll.damping - 0.2).abs() < 1e-9);
        let lag = m.iter().find(|m| m.name == "motor lag").unwrap();
        assert!((lag.time_constant - 0.03).abs() < 1e-12);
        assert_eq!(m.iter().filter(|m| m.name.contains("integrator")).count(), 13);
        // one integrator per free state, each named after it
        assert!(m.iter().any(|m| m.name == "altitude (integrator)"));
        assert!(m.iter().any(|m| m.name == "heading (integrator)"));
    }
}
