//! The exact discretization of the linear model over one communication step
//! (docs/ARCHITECTURE.md §12.8).
//!
//! With the inputs held over the step h (a zero-order hold, as the plant
//! holds them), ẋ = A x + B u has the exact solution
//! x(t + h) = Φ x(t) + Γ u with Φ = e^{A h} and Γ = ∫₀ʰ e^{A s} ds B. Both
//! come from one matrix exponential of the augmented matrix
//!
//! ```text
//!     exp( [A B] h )  =  [Φ Γ]
//!          [0 0]         [0 I]
//! ```
//!
//! (Van Loan's block form; the exponential is nalgebra's scaling and
//! squaring with a Padé approximant). Unlike an integrator it has no
//! step-size limit and no truncation error: a step of any length is exact
//! for the linear model.

use nalgebra::DMatrix;

/// The lanes of [`Columns`]: four rows at a time.
type Lanes = wide::f64x4;

/// A matrix stored column by column in lanes of four rows (zero-padded),
/// with the list of its columns that hold a nonzero entry, for
/// y ← y + M x: each nonzero column is multiplied by its x_j and added to
/// y four rows at a time (a multiply and an add per lane, not fused), the
/// columns in order; a column of exact zeros is not visited — the linear
/// model's matrices have many (nothing depends on the position, nor on the
/// state of charge while the controllers are unsaturated). Every y_i gets
/// the same sums in the same order as the scalar loop over the nonzero
/// entries, plus the products of the structural zeros of visited columns,
/// 0·x_j, which change no finite nonzero value (at most a −0 into +0).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Columns {
    rows: usize,
    /// Lanes per column, ⌈rows/4⌉.
    lanes: usize,
    data: Vec<Lanes>,
    nonzero: Vec<usize>,
}

impl Columns {
    /// Rows `rows` of `m` (in that order), all its columns.
    pub(crate) fn of(m: &DMatrix<f64>, rows: &[usize]) -> Columns {
        let lanes = rows.len().div_ceil(4);
        let mut data = Vec::with_capacity(lanes * m.ncols());
        let mut nonzero = Vec::new();
        for j in 0..m.ncols() {
            let column: Vec<f64> = rows.iter().map(|&i| m[(i, j)]).collect();
            if column.iter().any(|v| *v != 0.0) {
                nonzero.push(j);
            }
            for l in 0..lanes {
                let at = |k: usize| column.get(4 * l + k).copied().unwrap_or(0.0);
                data.push(Lanes::from([at(0), at(1), at(2), at(3)]));
            }
        }
        Columns {
            rows: rows.len(),
            lanes,
            data,
            nonzero,
        }
    }

    /// y ← y + M x, column by column in a fixed order (the same bits on
    /// every run).
    pub(crate) fn accumulate(&self, y: &mut [f64], x: &[f64]) {
        debug_assert!(y.len() == self.rows && x.len() * self.lanes >= self.data.len());
        // the linear model's heights: 12, 16 or 22 states (3, 4, 6 lanes)
        // and its dense outputs; a fixed count unrolls the lanes' loop
        match self.lanes {
            1 => self.accumulate_in::<1>(y, x),
            2 => self.accumulate_in::<2>(y, x),
            3 => self.accumulate_in::<3>(y, x),
            4 => self.accumulate_in::<4>(y, x),
            5 => self.accumulate_in::<5>(y, x),
            6 => self.accumulate_in::<6>(y, x),
            7 => self.accumulate_in::<7>(y, x),
            8 => self.accumulate_in::<8>(y, x),
            _ => self.accumulate_any(y, x),
        }
    }

    /// [`Columns::accumulate`] for `L` lanes, y held in registers.
    #[inline(always)]
    fn accumulate_in<const L: usize>(&self, y: &mut [f64], x: &[f64]) {
        let mut padded = [0.0; 32];
        padded[..self.rows].copy_from_slice(y);
        let mut acc: [Lanes; L] = std::array::from_fn(|l| {
            Lanes::from([padded[4 * l], padded[4 * l + 1], padded[4 * l + 2], padded[4 * l + 3]])
        });
        for &j in &self.nonzero {
            let xj = Lanes::splat(x[j]);
            let column: &[Lanes; L] = self.data[j * L..(j + 1) * L].try_into().expect("L lanes a column");
            for l in 0..L {
                acc[l] += column[l] * xj;
            }
        }
        for (l, a) in acc.iter().enumerate() {
            padded[4 * l..4 * l + 4].copy_from_slice(&a.to_array());
        }
        y.copy_from_slice(&padded[..self.rows]);
    }

    /// [`Columns::accumulate`] for any height, lane by lane in place.
    fn accumulate_any(&self, y: &mut [f64], x: &[f64]) {
        let lanes = self.lanes;
        for &j in &self.nonzero {
            let xj = Lanes::splat(x[j]);
            for l in 0..lanes {
                let at = |k: usize| y.get(4 * l + k).copied().unwrap_or(0.0);
                let v = Lanes::from([at(0), at(1), at(2), at(3)]) + self.data[j * lanes + l] * xj;
                for (slot, value) in y.iter_mut().skip(4 * l).take(4).zip(v.to_array()) {
                    *slot = value;
                }
            }
        }
    }
}

/// Largest norm of [A B]·h whose exponential is computed: far past any
/// step whose result is finite (e^{λh} overflows f64 at λh ≈ 710), and it
/// bounds the exponential's squarings.
pub(crate) const MAX_NORM: f64 = 1e200;

/// Φ and Γ of one step length ([`Columns`]): a step allocates nothing.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Discrete {
    /// The step length h \[s\] they belong to.
    pub h: f64,
    n: usize,
    m: usize,
    phi: Columns,
    gamma: Columns,
}

impl Discrete {
    /// Φ and Γ of ẋ = A x + B u over `h` \[s\] > 0; an error when they are
    /// not finite (an unstable mode grown past f64 over a very long step).
    pub(crate) fn new(a: &DMatrix<f64>, b: &DMatrix<f64>, h: f64) -> Result<Discrete, String> {
        let (n, m) = (a.nrows(), b.ncols());
        assert!(a.is_square() && b.nrows() == n, "A must be n×n and B n×m");
        let mut aug = DMatrix::<f64>::zeros(n + m, n + m);
        aug.view_mut((0, 0), (n, n)).copy_from(&(a * h));
        aug.view_mut((0, n), (n, m)).copy_from(&(b * h));
        // The exponential squares its Padé approximant log2(‖M h‖ / 4.25)
        // times: bounded here (≤ 660 squarings, a few ms), and never run on
        // an infinite norm, which would make that count unbounded.
        let norm = aug.iter().fold(0.0f64, |a, v| a.max(v.abs())) * (n + m) as f64;
        if norm.is_nan() || norm > MAX_NORM {
            return Err(format!(
                "a communication step of {h} s is too long for the linear model (‖[A B]·h‖ = {norm:e}, more than {MAX_NORM:e}): use a shorter communication step"
            ));
        }
        let e = aug.exp();
        if e.view((0, 0), (n, n + m)).iter().any(|v| !v.is_finite()) {
            return Err(format!(
                "the transition matrix of a {h} s step is not finite (an unstable mode of the linear model grows past the range of f64): use a shorter communication step"
            ));
        }
        let rows: Vec<usize> = (0..n).collect();
        let phi = Columns::of(&e.columns(0, n).into_owned(), &rows);
        let gamma = Columns::of(&e.columns(n, m).into_owned(), &rows);
        Ok(Discrete { h, n, m, phi, gamma })
    }

    /// `next` = Φ `x` + Γ `u`, summed column by column in a fixed order
    /// (the same bits on every run).
    pub(crate) fn step(&self, x: &[f64], u: &[f64], next: &mut [f64]) {
        assert!(x.len() == self.n && u.len() == self.m && next.len() == self.n);
        next.fill(0.0);
        self.phi.accumulate(next, x);
        self.gamma.accumulate(next, u);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DVector;

    /// ẋ = a x + b u: Φ = e^{a h}, Γ = (e^{a h} − 1) b / a. The exponential
    /// is a Padé approximant accurate to the unit roundoff: a few ulps.
    #[test]
    fn a_first_order_lag_is_exact() {
        let (a, b, h) = (-1.0 / 0.05, 3.0, 0.01);
        let d = Discrete::new(&DMatrix::from_element(1, 1, a), &DMatrix::from_element(1, 1, b), h).unwrap();
        let mut next = [0.0];
        d.step(&[2.0], &[0.5], &mut next);
        let phi = (a * h).exp();
        let want = phi * 2.0 + (phi - 1.0) / a * b * 0.5;
        assert!((next[0] - want).abs() < 1e-14 * want.abs(), "{} vs {want}", next[0]);
    }

    /// The double integrator (position, velocity; force input): Φ = [1 h; 0 1],
    /// Γ = [h²/2; h] — the chain of integrators of the hover model.
    #[test]
    fn a_double_integrator_is_exact_for_any_step() {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
        for h in [1e-3, 0.1, 10.0] {
            let d = Discrete::new(&a, &b, h).unwrap();
            let mut next = [0.0; 2];
            d.step(&[1.0, 2.0], &[4.0], &mut next);
            let want = [1.0 + 2.0 * h + 2.0 * h * h, 2.0 + 4.0 * h];
            for k in 0..2 {
                assert!(
                    (next[k] - want[k]).abs() < 1e-13 * want[k].abs(),
                    "h = {h}: {next:?} vs {want:?}"
                );
            }
        }
    }

    /// Columns of exact zeros are skipped: the product equals nalgebra's.
    #[test]
    fn columns_skip_zeros_and_keep_the_product() {
        let m = DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 3.0]);
        let c = Columns::of(&m, &[0, 1, 2]);
        assert_eq!(c.nonzero, vec![1, 2]);
        let x = [5.0, -1.0, 0.5];
        let mut y = [1.0; 3];
        c.accumulate(&mut y, &x);
        let want = DVector::from_element(3, 1.0) + &m * DVector::from_column_slice(&x);
        assert_eq!(y.to_vec(), want.as_slice().to_vec());
        // a subset of rows, in the order given
        let c = Columns::of(&m, &[2, 0]);
        let mut y = [0.0; 2];
        c.accumulate(&mut y, &x);
        assert_eq!(y, [1.5, -1.0]);
    }

    /// Against the scalar sum over the nonzero entries, bit for bit, for
    /// heights with and without padding, in registers and in place (70 rows).
    #[test]
    fn the_lanes_give_the_scalar_sums() {
        for rows in [1, 3, 4, 5, 22, 32, 70] {
            let cols = 9;
            let m = DMatrix::from_fn(rows, cols, |i, j| {
                if (i + 2 * j) % 5 == 0 {
                    0.0
                } else {
                    ((i * 7 + j * 13) as f64).sin() * 10f64.powi((i % 7) as i32 - 3)
                }
            });
            let x: Vec<f64> = (0..cols).map(|j| (j as f64 * 0.37).cos() * 3.0).collect();
            let y0: Vec<f64> = (0..rows).map(|i| i as f64 * 0.25 - 1.0).collect();
            let all: Vec<usize> = (0..rows).collect();
            let mut y = y0.clone();
            Columns::of(&m, &all).accumulate(&mut y, &x);
            let mut want = y0.clone();
            for j in 0..cols {
                for i in 0..rows {
                    if m[(i, j)] != 0.0 {
                        want[i] += m[(i, j)] * x[j];
                    }
                }
            }
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&y), bits(&want), "{rows} rows");
        }
    }

    /// A step so long that [A B]·h overflows is refused at once: the
    /// exponential is never asked for an infinite norm (its squaring count
    /// would be unbounded: a hang at the C boundary).
    #[test]
    fn a_step_beyond_any_finite_result_is_refused_without_computing() {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
        for h in [1e305, f64::MAX] {
            let e = Discrete::new(&a, &b, h).unwrap_err();
            assert!(e.contains("too long"), "{h}: {e}");
        }
    }

    #[test]
    fn a_step_that_overflows_is_refused() {
        let e = Discrete::new(&DMatrix::from_element(1, 1, 10.0), &DMatrix::zeros(1, 1), 1e3).unwrap_err();
        assert!(e.contains("not finite"), "{e}");
    }
}
