//! One axis of the map's lookup: where a coordinate falls, the Hermite
//! weights there, and the nodes' slopes along the axis
//! (docs/ARCHITECTURE.md §3.7).
//!
//! **Interpolant.** Along an axis, on the cell [x_i, x_{i+1}] of width h
//! at t = (x − x_i)/h, the cubic Hermite interpolant of the node values f
//! and slopes s:
//!
//! ```text
//! f(x) = h00(t) f_i + h01(t) f_{i+1} + h·(h10(t) s_i + h11(t) s_{i+1})
//! h00 = 2t³ − 3t² + 1,  h01 = −2t³ + 3t²,  h10 = t³ − 2t² + t,  h11 = t³ − t²
//! ```
//!
//! It is C1 across every node whatever the slopes, as long as a node has
//! one slope for both its cells. [`Axis::weights`] gives the four weights
//! (h00, h01, h·h10, h·h11); the lookup blends the nodes' values and
//! slopes with their tensor product (the slopes of each node along each
//! axis are stored with its values, the cross derivatives taken as 0).
//!
//! **Slopes** ([`Axis::slopes`]): at an interior node Bessel's, the slope
//! of the parabola through the node and its two neighbours,
//!
//! ```text
//! s_m = (h₊ d₋ + h₋ d₊)/(h₋ + h₊),   d₋ = (f_m − f_{m−1})/h₋,  d₊ = (f_{m+1} − f_m)/h₊,
//! ```
//!
//! exact for a quadratic; at the first and last node the slope of the
//! parabola through the three end nodes; with two nodes the secant. Then
//! limited so that no cell overshoots where the data are monotone
//! (Fritsch & Carlson's condition, in Hyman's form): where d₋ and d₊ have
//! the same sign, |s_m| ≤ 3·min(|d₋|, |d₊|); where one of them is 0, s_m =
//! 0; where they have opposite signs (the data turn: an extremum near the
//! node) Bessel's slope is kept, so a smooth extremum keeps its shape. An
//! end slope of the wrong sign next to monotone data is 0, and it too is
//! at most 3 times its secant. The limiter acts only where a secant is
//! below a third of its neighbour's: at a jump in the data, such as the
//! blade-element model's descent states give (§3.3), not on smooth loads.
//!
//! **Mirror.** The in-plane speed V_ip is a magnitude: an axis that starts
//! at 0 and is mirrored gets a ghost node at −x_1 holding +f_1 for an even
//! load (thrust, torque: slope 0 at V_ip = 0) and −f_1 for an odd one (the
//! in-plane loads, f_0 = 0: slope f_1/x_1), so node 0 is an interior node.
//!
//! **Exactness.** At t = 0 and t = 1 the weights are exactly 0 and 1 (the
//! basis evaluated in Horner form has integer coefficients), so a lookup at
//! a node returns the node's value bit for bit.

/// One axis of a map: its nodes and a uniform-bin index, so that finding
/// the cell of a coordinate is one multiplication and at most one
/// comparison (no branchy binary search in the plant's inner loop).
#[derive(Debug, Clone)]
pub(super) struct Axis {
    values: Vec<f64>,
    /// Cell index at the start of each bin.
    bins: Vec<u32>,
    /// 1 / bin width.
    inv_bin: f64,
    mirrored: bool,
    /// 1/h of each cell.
    inv_h: Vec<f64>,
    /// Bessel's weights (h₊, h₋)/(h₋ + h₊) of the left and right secants
    /// at each node (unused at the ends, (½, ½) at a mirrored node 0).
    bessel: Vec<[f64; 2]>,
    /// The end parabolas' factors h₀/(h₀ + h₁) at node 0 and
    /// h_b/(h_a + h_b) at the last node (a ghost counts as a node).
    end_factor: [f64; 2],
}

/// Parity of a load in V_ip (how the mirror extends it through 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Parity {
    /// f(−x) = f(x): thrust, torque.
    Even,
    /// f(−x) = −f(x): the in-plane force and moments.
    Odd,
}

impl Axis {
    /// From validated (strictly increasing, ≥ 2) values; `mirror` (taken
    /// only for an axis that starts at 0) puts the ghost node −x_1 before
    /// it.
    pub(super) fn new(values: Vec<f64>, mirror: bool) -> Axis {
        let n = values.len();
        let mirrored = mirror && values[0] == 0.0;
        let (lo, hi) = (values[0], values[n - 1]);
        let min_spacing = values.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
        let n_bins = (((hi - lo) / (0.5 * min_spacing)).ceil() as usize).clamp(1, 1 << 20);
        let inv_bin = n_bins as f64 / (hi - lo);
        let bins = (0..n_bins)
            .map(|b| {
                let x = lo + b as f64 / inv_bin;
                (values.partition_point(|&v| v <= x).saturating_sub(1)).min(n - 2) as u32
            })
            .collect();
        let h: Vec<f64> = values.windows(2).map(|w| w[1] - w[0]).collect();
        let mut bessel = vec![[0.5, 0.5]; n];
        for m in 1..n - 1 {
            bessel[m] = [h[m] / (h[m - 1] + h[m]), h[m - 1] / (h[m - 1] + h[m])];
        }
        let first = if n > 2 { h[0] / (h[0] + h[1]) } else { 0.5 };
        let last = if n > 2 { h[n - 2] / (h[n - 3] + h[n - 2]) } else { 0.5 };
        Axis {
            values,
            bins,
            inv_bin,
            mirrored,
            inv_h: h.iter().map(|h| 1.0 / h).collect(),
            bessel,
            end_factor: [first, last],
        }
    }

    pub(super) fn range(&self) -> (f64, f64) {
        (self.values[0], self.values[self.values.len() - 1])
    }

    /// Number of nodes.
    pub(super) fn len(&self) -> usize {
        self.values.len()
    }

    /// Is node 0 mirrored (a ghost at −x_1)?
    #[cfg(test)]
    pub(super) fn mirrored(&self) -> bool {
        self.mirrored
    }

    /// The cell of `x` and the position t ∈ [0, 1] in it; clamps (and
    /// says so). Inlined into each of the lookup's three axes (a call each
    /// cost a fifth of a lookup).
    #[inline(always)]
    fn locate(&self, x: f64) -> (usize, f64, bool) {
        let v = &self.values;
        let n = v.len();
        let (lo, hi) = (v[0], v[n - 1]);
        if x.is_nan() || x <= lo {
            return (0, 0.0, x.is_nan() || x < lo);
        }
        if x >= hi {
            return (n - 2, 1.0, x > hi);
        }
        // lo < x < hi, so the bin is in [0, bins.len()] (the cast cannot
        // saturate); a bin is at most half a cell wide, so the cell at its
        // start is x's or the one before
        let b = (((x - lo) * self.inv_bin) as u32 as usize).min(self.bins.len() - 1);
        let mut i = self.bins[b] as usize;
        while i + 2 < n && v[i + 1] <= x {
            i += 1;
        }
        (i, (x - v[i]) * self.inv_h[i], false)
    }

    /// The cell of `x` and its Hermite weights [h00, h01, h·h10, h·h11]:
    /// of node i's value, node i+1's value, node i's slope and node i+1's
    /// slope. Clamps to the axis (and says so).
    #[inline(always)]
    pub(super) fn weights(&self, x: f64) -> (usize, [f64; 4], bool) {
        let (i, t, clamped) = self.locate(x);
        let h = self.values[i + 1] - self.values[i];
        let t2 = t * t;
        let w = [
            (2.0 * t - 3.0) * t2 + 1.0,
            (3.0 - 2.0 * t) * t2,
            h * (((t - 2.0) * t + 1.0) * t),
            h * ((t - 1.0) * t2),
        ];
        (i, w, clamped)
    }

    /// The limited slopes of the node values `f` (one per node, in the
    /// axis's order) for a load of `parity` (it matters only on a mirrored
    /// axis), into `out`: [`Self::slope_at`] on slices.
    #[cfg(test)]
    pub(super) fn slopes(&self, f: &[f64], parity: Parity, out: &mut [f64]) {
        for (q, s) in out.iter_mut().enumerate() {
            *s = self.slope_at(q, |r| f[r], parity);
        }
    }

    /// The wider of the (one or two) cells next to node `q` [axis unit].
    pub(super) fn spacing_around(&self, q: usize) -> f64 {
        let n = self.values.len();
        let left = if q > 0 {
            self.values[q] - self.values[q - 1]
        } else {
            0.0
        };
        let right = if q + 1 < n {
            self.values[q + 1] - self.values[q]
        } else {
            0.0
        };
        left.max(right)
    }

    /// [`Self::slope_at`] for the node at `index` of the flattened array
    /// `values`, whose coordinate on this axis is `q` and whose neighbours
    /// along it are `stride` apart.
    #[inline(always)]
    pub(super) fn slope_in(&self, values: &[f64], index: usize, q: usize, stride: usize, parity: Parity) -> f64 {
        let first = index - q * stride;
        self.slope_at(q, |r| values[first + r * stride], parity)
    }

    /// The limited slope of node `q` from the node values `f(r)`, r = 0 …
    /// n − 1 (it reads at most q − 2 … q + 2), for a load of `parity`
    /// (module docs: Bessel's inside, the end parabola's at an end, the
    /// ghost node's at a mirrored node 0). The spacings are precomputed: no
    /// division. Node by node, so that the map's loading can sweep the
    /// nodes in memory order (a grid line along Ω is 987 nodes apart
    /// between neighbours in the default map).
    #[inline(always)]
    pub(super) fn slope_at(&self, q: usize, f: impl Fn(usize) -> f64, parity: Parity) -> f64 {
        let n = self.values.len();
        let secant = |r: usize| (f(r + 1) - f(r)) * self.inv_h[r];
        // Node 0's left secant when mirrored: the ghost's (at −x_1, ±f_1).
        let ghost = || {
            let sign = if parity == Parity::Even { 1.0 } else { -1.0 };
            (f(0) - sign * f(1)) * self.inv_h[0]
        };
        if q > 0 && q + 1 < n {
            let (dm, dp) = (secant(q - 1), secant(q));
            let [wm, wp] = self.bessel[q];
            interior(dm, dp, wm * dm + wp * dp)
        } else if q == 0 {
            let d0 = secant(0);
            if self.mirrored {
                // the ghost makes node 0 interior, with equal spacings
                let dg = ghost();
                interior(dg, d0, 0.5 * (dg + d0))
            } else if n > 2 {
                let d1 = secant(1);
                end(d0, d1, d0 - self.end_factor[0] * (d1 - d0))
            } else {
                d0
            }
        } else {
            // the last node: the parabola through it and the two before it
            // (the ghost counts as one on a two-node mirrored axis)
            let db = secant(q - 1);
            let da = if n > 2 {
                secant(q - 2)
            } else if self.mirrored {
                ghost()
            } else {
                return db;
            };
            end(db, da, db + self.end_factor[1] * (db - da))
        }
    }
}

/// An interior node's slope `s` (Bessel's) between the secants `dm` and
/// `dp`, limited where the data are monotone (module docs).
fn interior(dm: f64, dp: f64, s: f64) -> f64 {
    if dm * dp > 0.0 {
        // s lies between dm and dp, so it has their sign: limit |s| (plain
        // comparisons: the values are finite, and f64::min's NaN rules
        // cost the map's loading a third of its time)
        let (am, ap) = (dm.abs(), dp.abs());
        let limit = 3.0 * if am < ap { am } else { ap };
        if s.abs() > limit {
            limit.copysign(s)
        } else {
            s
        }
    } else if dm == 0.0 || dp == 0.0 {
        0.0
    } else {
        s
    }
}

/// An end node's slope `s` (the end parabola's) next to the secant `d0`
/// of its cell and `d1` of the next (module docs).
fn end(d0: f64, d1: f64, s: f64) -> f64 {
    if s * d0 > 0.0 {
        let limit = 3.0 * d0.abs();
        if s.abs() > limit {
            limit.copysign(s)
        } else {
            s
        }
    } else if d0 * d1 > 0.0 || d0 == 0.0 {
        0.0
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loadmap::Axes;

    /// The 1-D interpolant of `f` on `axis` at `x` with the axis's limited
    /// slopes of `f`'s node values.
    fn interpolate(axis: &Axis, f: &dyn Fn(f64) -> f64, x: f64, parity: Parity) -> f64 {
        let values: Vec<f64> = axis.values.iter().map(|&v| f(v)).collect();
        let mut s = vec![0.0; values.len()];
        axis.slopes(&values, parity, &mut s);
        let (i, w, _) = axis.weights(x);
        w[0] * values[i] + w[1] * values[i + 1] + w[2] * s[i] + w[3] * s[i + 1]
    }

    fn non_uniform() -> Vec<f64> {
        vec![
            -15.0, -14.5, -14.0, -13.5, -13.0, -12.0, -9.0, -8.5, -4.0, -3.0, 0.0, 0.7, 2.0,
        ]
    }

    #[test]
    fn nodes_are_reproduced_bit_for_bit() {
        for values in [
            non_uniform(),
            vec![0.0, 1.5, 3.0, 4.5, 6.0],
            vec![0.0, 5.0],
            vec![1.0, 2.0, 4.0],
        ] {
            for mirror in [false, true] {
                let axis = Axis::new(values.clone(), mirror);
                let f = |x: f64| (0.37 * x).sin() + 0.01 * x * x;
                for &x in &values {
                    for parity in [Parity::Even, Parity::Odd] {
                        assert_eq!(interpolate(&axis, &f, x, parity), f(x), "{values:?} {mirror}: node {x}");
                    }
                }
            }
        }
    }

    /// Bessel's slopes are exact for a parabola, so where the limiter does
    /// not act the interpolant of one is the parabola itself, on a
    /// non-uniform axis too. This one's vertex is at x = −25, off the
    /// axis: its secants grow steadily and never differ by 3×. The
    /// tolerance is rounding (a few ulps of terms that reach 10²).
    #[test]
    fn a_quadratic_is_reproduced_to_rounding() {
        let axis = Axis::new(non_uniform(), false);
        let f = |x: f64| 3.0 + 0.2 * (x + 25.0) * (x + 25.0);
        for k in 0..=1700 {
            let x = -15.0 + 17.0 * k as f64 / 1700.0;
            let got = interpolate(&axis, &f, x, Parity::Even);
            assert!((got - f(x)).abs() < 1e-12 * 300.0, "{x}: {got} vs {}", f(x));
        }
    }

    /// A cubic is not reproduced: on a uniform axis the interpolant of x³
    /// is x³ + h³ t(2t − 1)(t − 1) in every interior cell of monotone data
    /// (Bessel's slope of x³ is 3x² + h², and h·(h10 + h11)·h² is that
    /// cubic in t), an error below h³/(6√3) ≈ 0.096 h³. The derivation is
    /// checked here, on nodes 0.5 … 6 (x³ increasing, no limiting: the
    /// secants of neighbouring cells differ by less than 3× from the
    /// second cell on).
    #[test]
    fn a_cubic_differs_by_the_derived_third_order_term() {
        let h = 0.5;
        let axis = Axis::new((0..12).map(|k| 0.5 + h * k as f64).collect(), false);
        let f = |x: f64| x * x * x;
        for k in 0..=800 {
            let x = 1.5 + 4.0 * k as f64 / 800.0; // cells 2 … 9: interior slopes only
            let i = ((x - 0.5) / h).floor();
            let t = (x - 0.5) / h - i;
            let want = f(x) + h * h * h * t * (2.0 * t - 1.0) * (t - 1.0);
            let got = interpolate(&axis, &f, x, Parity::Even);
            assert!((got - want).abs() < 1e-13, "{x}: {got} vs {want}");
        }
    }

    /// C1 across nodes: one-sided difference quotients on each side of
    /// an interior node converge to the same slope. Their gap is
    /// (f''₋ + f''₊)·d/2 for a step d (the second derivative may jump, the
    /// first does not; a kink would leave a gap that does not shrink):
    /// with |f''| ≤ 0.11 for this f (and its interpolant's within a few
    /// times that) it is below 10⁻⁴ at d = 10⁻⁴, and halving the step
    /// halves it (0.6: the O(d²) rest and rounding).
    #[test]
    fn the_interpolant_is_c1_across_nodes() {
        let values = non_uniform();
        let axis = Axis::new(values.clone(), false);
        let f = |x: f64| (0.3 * x).sin() + 0.01 * x * x;
        for &x in &values[1..values.len() - 1] {
            let at = |y: f64| interpolate(&axis, &f, y, Parity::Even);
            let gap = |d: f64| ((at(x + d) - at(x)) / d - (at(x) - at(x - d)) / d).abs();
            let (a, b) = (gap(1e-4), gap(5e-5));
            assert!(a < 1e-4, "node {x}: slopes part by {a}");
            assert!(b < 0.6 * a + 1e-9, "node {x}: gap {a} at 1e-4, {b} at 5e-5");
        }
    }

    /// The mirror: an even function of x gets the slope 0 at 0 and its
    /// interpolant near 0 is f(0) + O(x²); an odd one (f(0) = 0) is ∝ x,
    /// with the slope f(x₁)/x₁ of the ghost's chord.
    #[test]
    fn a_mirrored_axis_is_even_or_odd_at_zero() {
        let axis = Axis::new(vec![0.0, 1.5, 3.0, 4.5, 6.0, 9.0], true);
        assert!(axis.mirrored());
        let even = |x: f64| 10.0 + 0.3 * x * x - 0.01 * x.powi(4);
        let odd = |x: f64| 0.7 * x + 0.02 * x * x * x;
        for d in [1e-2, 1e-3, 1e-4] {
            let slope = (interpolate(&axis, &even, d, Parity::Even) - even(0.0)) / d;
            // f(d) − f(0) = c·d² + …, |c| ≈ 0.41 for these nodes
            assert!(slope.abs() < 1.0 * d, "{d}: even slope {slope}");
            let ratio = interpolate(&axis, &odd, d, Parity::Odd) / d;
            let next = interpolate(&axis, &odd, 0.5 * d, Parity::Odd) / (0.5 * d);
            // f(d)/d = s₀ + c·d + …, s₀ = 0.7 + 0.02·x₁², |c| ≈ 0.09
            assert!((ratio - (0.7 + 0.02 * 2.25)).abs() < 1.0 * d, "{d}: odd ratio {ratio}");
            assert!((next - ratio).abs() < 0.6 * d, "{d}: {next} vs {ratio}");
        }
        // not mirrored: the end slope is the parabola's through three nodes
        let open = Axis::new(vec![0.0, 1.5, 3.0, 4.5], false);
        assert!(!open.mirrored());
        let d = 1e-6;
        let slope = (interpolate(&open, &even, d, Parity::Even) - even(0.0)) / d;
        assert!(slope > 0.1, "{slope}");
    }

    /// Where the data are monotone the interpolant is monotone between
    /// them, also across a jump (a step of 100 between smooth parts); at
    /// a turn of the data Bessel's slope is kept (a smooth extremum is
    /// followed, and may exceed the nodes, as the function does).
    #[test]
    fn monotone_data_give_a_monotone_interpolant() {
        let axis = Axis::new(non_uniform(), false);
        let step = |x: f64| 0.1 * x + if x > -10.0 { 100.0 } else { 0.0 };
        let mut prev = f64::NEG_INFINITY;
        for k in 0..=17_000 {
            let x = -15.0 + 17.0 * k as f64 / 17_000.0;
            let y = interpolate(&axis, &step, x, Parity::Even);
            assert!(y >= prev, "{x}: {y} after {prev}");
            prev = y;
        }
        // Without the limiter Bessel's slope at −9 (between secants 33.4
        // and 0.1) would make the cubic dip below f(−8.5) … it must not.
        // At a turn of the data the extremum between the nodes is kept:
        // −(x + 13.7)² peaks at −13.7, between the nodes −14 (−0.09) and
        // −13.5 (−0.04); the interpolant rises above both, and not above
        // the peak.
        let turn = |x: f64| -(x + 13.7) * (x + 13.7);
        let top = interpolate(&axis, &turn, -13.7, Parity::Even);
        assert!(top > turn(-13.5) && top <= 0.0, "the extremum is kept: {top}");
    }

    #[test]
    fn the_binned_locate_agrees_with_a_search_on_a_nonuniform_axis() {
        let mut values = Axes::uniform(-15.0, -4.0, 23);
        values.extend(Axes::uniform(-3.0, 20.0, 24));
        let axis = Axis::new(values.clone(), false);
        for k in 0..=7000 {
            let x = -15.5 + 36.0 * k as f64 / 7000.0;
            let (i, t, clamped) = axis.locate(x);
            assert_eq!(clamped, !(-15.0..=20.0).contains(&x), "{x}");
            let xc = x.clamp(-15.0, 20.0);
            assert!(values[i] <= xc && xc <= values[i + 1], "{x}: cell {i}");
            assert!((values[i] + t * (values[i + 1] - values[i]) - xc).abs() < 1e-12);
        }
        // Every node is found exactly.
        for (n, &v) in values.iter().enumerate() {
            let (i, t, _) = axis.locate(v);
            assert!(
                (values[i] + t * (values[i + 1] - values[i]) - v).abs() < 1e-15,
                "node {n}"
            );
        }
        assert_eq!(axis.len(), 47);
    }
}
