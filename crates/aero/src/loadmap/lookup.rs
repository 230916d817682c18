//! The map as the plant uses it: validated once, the nodes' slopes
//! computed, then looked up by tensor-product cubic Hermite interpolation
//! (docs/ARCHITECTURE.md §3.7).
//!
//! **Interpolant.** With the one-axis Hermite weights of [`Axis::weights`]
//! (value weights H_a, slope weights G_a of the cell's two nodes a ∈
//! {0, 1}), a load at (Ω, V_ip, V_ax) is
//!
//! ```text
//! f = Σ_{a,b,c} H_a H_b H_c f_abc + G_a H_b H_c ∂_Ω f_abc
//!             + H_a G_b H_c ∂_ip f_abc + H_a H_b G_c ∂_ax f_abc
//! ```
//!
//! over the cell's eight corners: the tricubic Hermite patch whose cross
//! derivatives at the nodes are taken as 0. Along any line parallel to an
//! axis it is the one-axis cubic Hermite of [`super::axis`], and on a face
//! between two cells both give the same values and the same derivatives
//! across it (each depends only on the face's nodes), so the loads are C1
//! everywhere in the envelope (docs/ARCHITECTURE.md §3.7 states the error).
//! The slopes of each load along each axis are computed once, when the map
//! is loaded ([`Axis::slopes`]: Bessel's, limited where the data are
//! monotone), and stored with the values. The V_ip axis is mirrored through
//! 0 (thrust and torque even, the in-plane loads odd), so thrust and torque
//! have zero slope at V_ip = 0 and the in-plane loads are ∝ V_ip there.

use super::axis::{Axis, Parity};
use super::{validate_axes, LoadMapFile, FORMAT, FORMAT_VERSION};
use crate::loads::RotorLoads;

use wide::{f64x2, f64x4};

/// The largest magnitude a load may have [N, N·m]: far beyond any rotor's,
/// and small enough that no sum of the interpolation overflows (its
/// weights and slope terms are bounded by a few times the values).
const LOAD_LIMIT: f64 = 1e300;

/// A validated map, ready for lookups.
#[derive(Debug, Clone)]
pub struct LoadMap {
    omega: Axis,
    v_inplane: Axis,
    v_axial: Axis,
    /// Per node: the paper's four loads T, H, Q, M_r side by side, then
    /// their slopes along Ω, V_ip, V_ax (128 bytes: two cache lines).
    main: Vec<[f64x4; 4]>,
    /// Per node: the two small ones Y, M_p and their slopes (read only for
    /// six components).
    minor: Vec<[f64x2; 4]>,
    /// Reference density [kg/m³].
    pub reference_density: f64,
    /// The file it came from (for messages).
    pub source: String,
}

/// The parity in V_ip of each of the six loads, in the order of
/// [`LoadMap::from_file`]'s arrays: thrust and torque are even (a speed's
/// direction does not change them), the in-plane force and moments odd
/// (they turn with it).
const PARITY: [Parity; 6] = [
    Parity::Even, // thrust
    Parity::Odd,  // h_force
    Parity::Even, // torque
    Parity::Odd,  // roll_moment
    Parity::Odd,  // side_force
    Parity::Odd,  // pitch_moment
];

/// SIMD lanes of loads side by side: four ([`f64x4`], the main loads) or
/// two ([`f64x2`], the minor ones), with plain IEEE multiplies and adds
/// (never fused), so the lanes give the bits scalar code would.
trait Lanes: Copy + std::ops::Add<Output = Self> + std::ops::Mul<Output = Self> + std::ops::AddAssign {
    const ZERO: Self;
    fn splat(x: f64) -> Self;
}

impl Lanes for f64x4 {
    const ZERO: Self = f64x4::ZERO;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        f64x4::splat(x)
    }
}

impl Lanes for f64x2 {
    const ZERO: Self = f64x2::ZERO;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        f64x2::splat(x)
    }
}

/// The tricubic Hermite blend of the module docs for loads side by side
/// (lanes `V`), one axis at a time: along V_ax (each of the four
/// (a, b) edges: the value from the two corners' values and V_ax-slopes,
/// the Ω- and V_ip-slopes from their values), then along V_ip (the value
/// from the edges' values and V_ip-slopes, the Ω-slope from theirs), then
/// along Ω. Expanded, it is the module docs' sum over the eight corners
/// (the same interpolant, 48 multiply-adds per load instead of 128).
/// `node(a, b, c)` is the row of corner (a, b, c): the values, then their
/// slopes along Ω, V_ip and V_ax; `wi`, `wj`, `wk` the
/// axes' weights [H₀, H₁, G₀, G₁] ([`Axis::weights`]).
#[inline(always)]
fn blend<'a, V: Lanes + 'a>(
    node: impl Fn(usize, usize, usize) -> &'a [V; 4],
    wi: &[f64; 4],
    wj: &[f64; 4],
    wk: &[f64; 4],
) -> V {
    let mut f = V::ZERO;
    for a in 0..2 {
        // [value, Ω-slope] along the V_ip edge at this a
        let (mut h_value, mut h_omega) = (V::ZERO, V::ZERO);
        for b in 0..2 {
            // [value, Ω-slope, V_ip-slope] along the V_ax edge at (a, b)
            let (mut g_value, mut g_omega, mut g_ip) = (V::ZERO, V::ZERO, V::ZERO);
            for c in 0..2 {
                let n = node(a, b, c);
                let (h, g) = (V::splat(wk[c]), V::splat(wk[2 + c]));
                g_value += h * n[0] + g * n[3];
                g_omega += h * n[1];
                g_ip += h * n[2];
            }
            let (h, g) = (V::splat(wj[b]), V::splat(wj[2 + b]));
            h_value += h * g_value + g * g_ip;
            h_omega += h * g_omega;
        }
        f += V::splat(wi[a]) * h_value + V::splat(wi[2 + a]) * h_omega;
    }
    f
}

impl LoadMap {
    /// Validate a parsed file and build the lookup table from it: the
    /// loads copied once into the node-interleaved layout of [`LoadMap`]
    /// with their slopes along each axis. `source` names it in messages.
    /// The file is borrowed, so a caller that keeps the file (to rebuild
    /// the blade-element model from it, docs/ARCHITECTURE.md §3) never
    /// clones its ~4 MB of load arrays.
    pub fn from_file(file: &LoadMapFile, source: &str) -> Result<LoadMap, String> {
        let fail = |m: String| Err(format!("load map {source}: {m}"));
        if file.format != FORMAT {
            return fail(format!("its format is not {FORMAT:?}"));
        }
        if file.format_version != FORMAT_VERSION {
            return fail(format!(
                "format version {} is not supported (this FMU reads version {FORMAT_VERSION})",
                file.format_version
            ));
        }
        if let Err(e) = validate_axes(&file.axes) {
            return fail(e);
        }
        if !(file.reference_density > 0.0 && file.reference_density.is_finite()) {
            return fail(format!("reference_density {} is not positive", file.reference_density));
        }
        let n = file.axes.len();
        let l = &file.loads;
        // In the order of PARITY: the four main loads, then the two minor.
        let arrays = [
            ("thrust", &l.thrust),
            ("h_force", &l.h_force),
            ("torque", &l.torque),
            ("roll_moment", &l.roll_moment),
            ("side_force", &l.side_force),
            ("pitch_moment", &l.pitch_moment),
        ];
        for (name, a) in arrays {
            if a.len() != n {
                return fail(format!(
                    "loads.{name} has {} values, the axes need {} × {} × {} = {n}",
                    a.len(),
                    file.axes.omega.len(),
                    file.axes.v_inplane.len(),
                    file.axes.v_axial.len()
                ));
            }
            if let Some(k) = a.iter().position(|x| !x.is_finite()) {
                return fail(format!("loads.{name}[{k}] is not a finite number"));
            }
            if let Some(k) = a.iter().position(|x| x.abs() > LOAD_LIMIT) {
                return fail(format!(
                    "loads.{name}[{k}] is beyond ±{LOAD_LIMIT:e} (no rotor load is; the interpolation would overflow)"
                ));
            }
        }
        let omega = Axis::new(file.axes.omega.clone(), false);
        let v_inplane = Axis::new(file.axes.v_inplane.clone(), true);
        let v_axial = Axis::new(file.axes.v_axial.clone(), false);
        let axes = [&omega, &v_inplane, &v_axial];
        // Node by node in memory order, each node's row written once (the
        // table is 6 MB: passes per load and axis would fetch it 24 times).
        let (nj, nk) = (v_inplane.len(), v_axial.len());
        let mut main = Vec::with_capacity(n);
        let mut minor = Vec::with_capacity(n);
        for node in 0..n {
            let (i, j, k) = (node / (nj * nk), (node / nk) % nj, node % nk);
            let mut loads = [[0.0; 4]; 6];
            for (c, (name, values)) in arrays.iter().enumerate() {
                loads[c] = [
                    values[node],
                    omega.slope_in(values, node, i, nj * nk, Parity::Even),
                    v_inplane.slope_in(values, node, j, nk, PARITY[c]),
                    v_axial.slope_in(values, node, k, 1, Parity::Even),
                ];
                // a slope overflows where large values meet a tiny spacing,
                // and a slope times a cell's width must stay a load's size
                let bad = |d: usize| {
                    let q = [i, j, k][d];
                    let scaled = loads[c][1 + d].abs() * axes[d].spacing_around(q);
                    !scaled.is_finite() || scaled > 10.0 * LOAD_LIMIT
                };
                if let Some(d) = (0..3).find(|&d| bad(d)) {
                    let axis = ["omega", "v_inplane", "v_axial"][d];
                    return fail(format!(
                        "loads.{name}[{node}]: its slope along {axis} is not a finite number (the values change too much for the axis's spacing)"
                    ));
                }
            }
            // value, ∂Ω, ∂ip, ∂ax by quantity, the loads side by side
            main.push(std::array::from_fn(|q| {
                f64x4::new([loads[0][q], loads[1][q], loads[2][q], loads[3][q]])
            }));
            minor.push(std::array::from_fn(|q| f64x2::new([loads[4][q], loads[5][q]])));
        }
        Ok(LoadMap {
            omega,
            v_inplane,
            v_axial,
            main,
            minor,
            reference_density: file.reference_density,
            source: source.to_owned(),
        })
    }

    /// Parse and validate JSON text: the map and the parsed file (whose
    /// metadata rebuilds the blade-element model), without copying the file.
    pub fn from_json(text: &str, source: &str) -> Result<(LoadMap, LoadMapFile), String> {
        let file = LoadMapFile::from_json(text, source)?;
        Ok((LoadMap::from_file(&file, source)?, file))
    }

    /// Read, parse and validate a file.
    pub fn read(path: &std::path::Path) -> Result<(LoadMap, LoadMapFile), String> {
        let file = LoadMapFile::read(path)?;
        Ok((LoadMap::from_file(&file, &path.display().to_string())?, file))
    }

    /// The envelope: (Ω, V_ip, V_ax) ranges.
    pub fn envelope(&self) -> [(f64, f64); 3] {
        [self.omega.range(), self.v_inplane.range(), self.v_axial.range()]
    }

    /// All six loads at (Ω, V_ip, V_ax) for density `rho` (module docs: the
    /// C1 tricubic Hermite interpolant); the flag is true when a coordinate
    /// was clamped to the envelope.
    #[inline]
    pub fn lookup(&self, omega: f64, v_inplane: f64, v_axial: f64, rho: f64) -> (RotorLoads, bool) {
        self.lookup_with(omega, v_inplane, v_axial, rho, true)
    }

    /// [`Self::lookup`], with the side force and pitching moment left at 0
    /// unless `six_components` (the paper's four loads are then all the
    /// plant uses, and the lookup is a third cheaper).
    #[inline]
    pub fn lookup_with(
        &self,
        omega: f64,
        v_inplane: f64,
        v_axial: f64,
        rho: f64,
        six_components: bool,
    ) -> (RotorLoads, bool) {
        let (i, wi, ci) = self.omega.weights(omega);
        let (j, wj, cj) = self.v_inplane.weights(v_inplane);
        let (k, wk, ck) = self.v_axial.weights(v_axial);
        let nk = self.v_axial.len();
        let plane = self.v_inplane.len() * nk;
        let base = (i * self.v_inplane.len() + j) * nk + k;
        // corner (a, b, c) of the cell: a along Ω, b along V_ip, c along V_ax
        let corner = |a: usize, b: usize, c: usize| base + a * plane + b * nk + c;
        let main: [&[f64x4; 4]; 8] = std::array::from_fn(|q| &self.main[corner(q >> 2, (q >> 1) & 1, q & 1)]);
        let acc = blend(|a, b, c| main[4 * a + 2 * b + c], &wi, &wj, &wk).to_array();
        let minor = if six_components {
            blend(|a, b, c| &self.minor[corner(a, b, c)], &wi, &wj, &wk).to_array()
        } else {
            [0.0; 2]
        };
        let s = rho / self.reference_density;
        (
            RotorLoads {
                thrust: s * acc[0],
                h_force: s * acc[1],
                side_force: s * minor[0],
                torque: s * acc[2],
                roll_moment: s * acc[3],
                pitch_moment: s * minor[1],
            },
            ci || cj || ck,
        )
    }

    /// The rotor speed at which the map's static thrust equals `thrust` \[N\]
    /// at density `rho` (bisection on the Ω axis; thrust must be within the
    /// map's static range).
    pub fn hover_speed(&self, thrust: f64, rho: f64) -> Option<f64> {
        let t = |o: f64| self.lookup(o, 0.0, 0.0, rho).0.thrust;
        let (mut lo, mut hi) = self.omega.range();
        if !(t(lo) <= thrust && t(hi) >= thrust) {
            return None;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if t(mid) < thrust {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(0.5 * (lo + hi))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::loadmap::*;

    /// A small map with non-uniform axes and nonlinear loads (the model
    /// records are placeholders: `LoadMap::from_file` does not read them).
    fn small_file() -> LoadMapFile {
        let axes = Axes {
            omega: vec![0.0, 100.0, 250.0, 300.0, 600.0],
            v_inplane: vec![0.0, 1.5, 4.0, 10.0],
            v_axial: vec![-5.0, -1.0, 0.0, 0.5, 3.0, 8.0],
        };
        let mut loads = LoadArrays {
            thrust: vec![],
            h_force: vec![],
            side_force: vec![],
            torque: vec![],
            roll_moment: vec![],
            pitch_moment: vec![],
        };
        for &o in &axes.omega {
            for &p in &axes.v_inplane {
                for &a in &axes.v_axial {
                    loads.thrust.push(1e-5 * o * o - 0.01 * o * a);
                    loads.h_force.push(0.002 * o * p + 0.1 * p * p);
                    loads.side_force.push(-0.001 * o * p * a);
                    loads.torque.push(2e-7 * o * o + 1e-4 * a * a * p);
                    loads.roll_moment.push((0.01 * o).sin() * p);
                    loads.pitch_moment.push(a.exp().ln_1p() - 0.3 * p);
                }
            }
        }
        LoadMapFile {
            format: FORMAT.to_owned(),
            format_version: FORMAT_VERSION,
            generator: "test".to_owned(),
            propeller: PropellerRecord {
                name: String::new(),
                source: String::new(),
                diameter: 0.38,
                blades: 2,
                r_over_radius: vec![],
                chord_over_radius: vec![],
                beta_deg: vec![],
                sections: vec![],
            },
            airfoils: vec![],
            calibration: CalibrationRecord {
                lift_scale: vec![],
                drag_scale: vec![],
                alpha_shift_deg: vec![],
                fitted_to: String::new(),
            },
            radial_stations: 0,
            azimuth_stations: 0,
            reference_density: 1.2,
            axes,
            layout: LAYOUT.to_owned(),
            loads,
        }
    }

    fn loads(l: RotorLoads) -> [f64; 6] {
        [
            l.thrust,
            l.h_force,
            l.side_force,
            l.torque,
            l.roll_moment,
            l.pitch_moment,
        ]
    }

    /// `small_file`'s axes with the loads of `f(Ω, V_ip, V_ax)` (the same
    /// function for all six).
    fn file_of(f: &dyn Fn(f64, f64, f64) -> f64) -> LoadMapFile {
        let mut file = small_file();
        let mut v = vec![];
        for &o in &file.axes.omega {
            for &p in &file.axes.v_inplane {
                for &a in &file.axes.v_axial {
                    v.push(f(o, p, a));
                }
            }
        }
        let l = &mut file.loads;
        for a in [
            &mut l.thrust,
            &mut l.h_force,
            &mut l.side_force,
            &mut l.torque,
            &mut l.roll_moment,
            &mut l.pitch_moment,
        ] {
            a.clone_from(&v);
        }
        file
    }

    /// Points spread over the envelope of `small_file` (and beyond it when
    /// `outside`), deterministic.
    fn points(count: u32, outside: bool) -> impl Iterator<Item = [f64; 3]> {
        let m = if outside { 1.0 } else { 0.0 };
        (0..count).map(move |k| {
            let s = |q: u32, lo: f64, hi: f64| lo + (hi - lo) * ((k * q) % 1009) as f64 / 1008.0;
            [
                s(7, -20.0 * m, 600.0 + 50.0 * m),
                s(13, -m, 10.0 + 2.0 * m),
                s(29, -5.0 - 2.0 * m, 8.0 + 2.0 * m),
            ]
        })
    }

    #[test]
    fn from_file_by_reference_gives_the_nodes_of_the_file_and_leaves_it_unchanged() {
        let file = small_file();
        let before = file.clone();
        let map = LoadMap::from_file(&file, "small.json").unwrap();
        assert_eq!(file, before, "from_file must not change the file it borrows");
        assert_eq!(map.source, "small.json");
        assert_eq!(map.reference_density, 1.2);
        assert_eq!(map.envelope(), [(0.0, 600.0), (0.0, 10.0), (-5.0, 8.0)]);
        // The JSON path (parse, then validate the parsed file) builds the
        // same table and hands back the same file.
        let (from_text, parsed) = LoadMap::from_json(&file.to_json(), "small.json").unwrap();
        assert_eq!(parsed, file);
        // Every node gives the file's values exactly (at ρ = ρ_ref), in the
        // file's flattening order: the weights there are exactly 0 and 1.
        let n = &file.axes;
        let mut idx = 0;
        for &o in &n.omega {
            for &p in &n.v_inplane {
                for &a in &n.v_axial {
                    let (l, clamped) = map.lookup(o, p, a, 1.2);
                    assert!(!clamped);
                    let f = &file.loads;
                    let want = [
                        f.thrust[idx],
                        f.h_force[idx],
                        f.side_force[idx],
                        f.torque[idx],
                        f.roll_moment[idx],
                        f.pitch_moment[idx],
                    ];
                    assert_eq!(loads(l), want, "node {idx}");
                    idx += 1;
                }
            }
        }
        // Off the nodes: the clamping flag, the JSON path, the density
        // scaling (linear in ρ), the four-load lookup.
        for x in points(2000, true) {
            let (l, clamped) = map.lookup(x[0], x[1], x[2], 1.1);
            let outside = x[0] < 0.0 || x[0] > 600.0 || x[1] < 0.0 || x[1] > 10.0 || x[2] < -5.0 || x[2] > 8.0;
            assert_eq!(clamped, outside, "{x:?}");
            let (t, _) = from_text.lookup(x[0], x[1], x[2], 1.1);
            assert_eq!(loads(t), loads(l), "{x:?}: the JSON path differs");
            let (at_ref, _) = map.lookup(x[0], x[1], x[2], 1.2);
            for (a, b) in loads(l).iter().zip(loads(at_ref)) {
                assert!((a - b * 1.1 / 1.2).abs() <= 1e-12 * (1.0 + b.abs()), "{x:?}");
            }
            let (four, _) = map.lookup_with(x[0], x[1], x[2], 1.1, false);
            let f = loads(four);
            assert_eq!([f[0], f[1], f[3], f[4]], [l.thrust, l.h_force, l.torque, l.roll_moment]);
            assert_eq!([f[2], f[5]], [0.0, 0.0]);
            // a clamped coordinate is its edge's: no extrapolation
            let c = [x[0].clamp(0.0, 600.0), x[1].clamp(0.0, 10.0), x[2].clamp(-5.0, 8.0)];
            assert_eq!(loads(map.lookup(c[0], c[1], c[2], 1.1).0), loads(l), "{x:?}");
        }
    }

    /// Bessel's slopes are exact for quadratics and a sum of functions of
    /// one axis each has no cross derivatives, so such a sum is reproduced
    /// to rounding everywhere (each term monotone on its axis, so the
    /// limiter does not act; V_ip enters as V_ip², even through the mirror).
    /// An odd load proportional to V_ip is reproduced too (the ghost node's
    /// chord is the line itself). The tolerance is rounding: a few ulps of
    /// terms that reach 10³.
    #[test]
    fn sums_of_quadratics_along_each_axis_are_reproduced_to_rounding() {
        let even =
            |o: f64, p: f64, a: f64| 3.0 + 2e-3 * (o + 50.0) * (o + 50.0) + 0.7 * p * p + 0.2 * (a + 9.0) * (a + 9.0);
        let odd = |o: f64, p: f64, a: f64| 0.0 * (o + a) + 1.7 * p;
        for (f, name) in [(&even as &dyn Fn(f64, f64, f64) -> f64, "even"), (&odd, "odd")] {
            let map = LoadMap::from_file(&file_of(f), "q.json").unwrap();
            for x in points(3000, false) {
                let got = loads(map.lookup(x[0], x[1], x[2], 1.2).0);
                let want = f(x[0], x[1], x[2]);
                // thrust and torque are even in V_ip: the even function is
                // reproduced there; the odd loads take the odd function
                let (idx, tol): (&[usize], f64) = if name == "even" {
                    (&[0, 3], 1e-12 * 1e3)
                } else {
                    (&[1, 2, 4, 5], 1e-12 * 20.0)
                };
                for &c in idx {
                    assert!(
                        (got[c] - want).abs() < tol,
                        "{name} load {c} at {x:?}: {} vs {want}",
                        got[c]
                    );
                }
            }
        }
    }

    /// The cross derivatives at the nodes are taken as 0: a product of two
    /// axes' coordinates, f = Ω·V_ax, is reproduced but for the twist term
    /// the patch leaves out, −(G₀ + G₁)(t_Ω)·(G₀ + G₁)(t_ax), with
    /// G₀ + G₁ = h·t(2t − 1)(t − 1) (the one-axis slope weights' sum; the
    /// slopes of a linear function are exact). Derived, then checked to
    /// rounding: this pins the interpolant's form, not only its accuracy.
    #[test]
    fn a_product_of_two_axes_differs_by_the_derived_twist_term() {
        let f = |o: f64, _p: f64, a: f64| o * a;
        let map = LoadMap::from_file(&file_of(&f), "xy.json").unwrap();
        let file = small_file();
        let cell = |v: &[f64], x: f64| {
            let i = (0..v.len() - 1).find(|&i| x <= v[i + 1]).unwrap();
            let h = v[i + 1] - v[i];
            let t = (x - v[i]) / h;
            h * t * (2.0 * t - 1.0) * (t - 1.0)
        };
        for x in points(3000, false) {
            let got = map.lookup(x[0], x[1], x[2], 1.2).0.thrust;
            let twist = cell(&file.axes.omega, x[0]) * cell(&file.axes.v_axial, x[2]);
            let want = f(x[0], x[1], x[2]) - twist;
            assert!((got - want).abs() < 1e-12 * 5e3, "{x:?}: {got} vs {want}");
        }
    }

    /// C1 in three dimensions: on every interior node plane of every axis,
    /// at points off the other axes' nodes, the one-sided difference
    /// quotients across the plane converge to one slope (their gap is the
    /// jump-free O(d) term: it halves with the step, where a kink's would
    /// stay), for the nonlinear loads of `small_file`.
    #[test]
    fn the_loads_are_c1_across_every_node_plane() {
        let file = small_file();
        let map = LoadMap::from_file(&file, "small.json").unwrap();
        let axes = [&file.axes.omega, &file.axes.v_inplane, &file.axes.v_axial];
        for d in 0..3 {
            for &node in &axes[d][1..axes[d].len() - 1] {
                for x in points(40, false) {
                    let at = |y: f64| {
                        let mut q = x;
                        q[d] = y;
                        loads(map.lookup(q[0], q[1], q[2], 1.2).0)
                    };
                    let scale = axes[d][axes[d].len() - 1] - axes[d][0];
                    let gap = |h: f64| -> [f64; 6] {
                        let (l, m, r) = (at(node - h), at(node), at(node + h));
                        std::array::from_fn(|c| ((r[c] - m[c]) / h - (m[c] - l[c]) / h).abs())
                    };
                    let (a, b) = (gap(1e-4 * scale), gap(5e-5 * scale));
                    for c in 0..6 {
                        assert!(
                            b[c] <= 0.6 * a[c] + 1e-7,
                            "axis {d} node {node} at {x:?}, load {c}: gap {} at h, {} at h/2",
                            a[c],
                            b[c]
                        );
                    }
                }
            }
        }
    }

    /// At V_ip = 0 thrust and torque have slope 0 (even) and the in-plane
    /// loads grow ∝ V_ip (odd, from their node value there), whatever the
    /// data: the one-sided quotient of an even load falls with the step
    /// (it is O(V_ip)), an odd load's ratio to V_ip converges.
    #[test]
    fn thrust_and_torque_are_even_and_the_in_plane_loads_odd_at_zero_in_plane_speed() {
        let file = small_file();
        let map = LoadMap::from_file(&file, "small.json").unwrap();
        for x in points(200, false) {
            let at = |p: f64| loads(map.lookup(x[0], p, x[2], 1.2).0);
            let zero = at(0.0);
            for c in [0, 3] {
                let q = |h: f64| (at(h)[c] - zero[c]) / h;
                assert!(
                    q(1e-4).abs() <= 0.6 * q(2e-4).abs() + 1e-9,
                    "load {c} at {x:?}: {} {}",
                    q(1e-4),
                    q(2e-4)
                );
            }
            for c in [1, 2, 4, 5] {
                let r = |h: f64| (at(h)[c] - zero[c]) / h;
                let (a, b, e) = (r(4e-4), r(2e-4), r(1e-4));
                assert!(
                    (e - b).abs() <= 0.6 * (b - a).abs() + 1e-9,
                    "load {c} at {x:?}: {a} {b} {e}"
                );
            }
        }
    }

    #[test]
    fn from_file_by_reference_still_names_the_file_and_the_fault() {
        let mut file = small_file();
        file.loads.torque.pop();
        let e = LoadMap::from_file(&file, "short.json").unwrap_err();
        assert!(
            e.contains("short.json") && e.contains("loads.torque has 119 values"),
            "{e}"
        );
        let mut file = small_file();
        file.axes.v_axial[2] = -2.0;
        let e = LoadMap::from_file(&file, "axis.json").unwrap_err();
        assert!(
            e.contains("axis.json") && e.contains("v_axial is not strictly increasing"),
            "{e}"
        );
        let e = LoadMapFile::from_json("{", "cut.json").unwrap_err();
        assert!(e.contains("cut.json") && e.contains("not a valid load-map file"), "{e}");
    }
}
