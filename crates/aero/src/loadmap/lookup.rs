//! The map as the plant uses it: validated once, then looked up
//! trilinearly (docs/ARCHITECTURE.md §3.7).

use super::{validate_axes, LoadMapFile, FORMAT, FORMAT_VERSION};
use crate::loads::RotorLoads;

/// A validated map, ready for lookups.
#[derive(Debug, Clone)]
pub struct LoadMap {
    omega: Axis,
    v_inplane: Axis,
    v_axial: Axis,
    /// The paper's four loads per node: T, H, Q, M_r (32 bytes: two
    /// neighbours along V_ax share a cache line).
    main: Vec<[f64; 4]>,
    /// The two small ones per node: Y, M_p (read only for six components).
    minor: Vec<[f64; 2]>,
    /// Reference density [kg/m³].
    pub reference_density: f64,
    /// The file it came from (for messages).
    pub source: String,
}

/// One axis of a map with a uniform-bin index, so that finding the cell of
/// a coordinate is one multiplication and at most one comparison (no
/// branchy binary search in the plant's inner loop).
#[derive(Debug, Clone)]
struct Axis {
    values: Vec<f64>,
    /// Cell index at the start of each bin.
    bins: Vec<u32>,
    /// 1 / bin width.
    inv_bin: f64,
}

impl Axis {
    /// From validated (strictly increasing, ≥ 2) values. Bins are half the
    /// smallest spacing wide, so a bin spans at most one node.
    fn new(values: Vec<f64>) -> Axis {
        let (lo, hi) = (values[0], values[values.len() - 1]);
        let min_spacing = values.windows(2).map(|w| w[1] - w[0]).fold(f64::INFINITY, f64::min);
        let n_bins = (((hi - lo) / (0.5 * min_spacing)).ceil() as usize).clamp(1, 1 << 20);
        let inv_bin = n_bins as f64 / (hi - lo);
        let bins = (0..n_bins)
            .map(|b| {
                let x = lo + b as f64 / inv_bin;
                (values.partition_point(|&v| v <= x).saturating_sub(1)).min(values.len() - 2) as u32
            })
            .collect();
        Axis { values, bins, inv_bin }
    }

    fn range(&self) -> (f64, f64) {
        (self.values[0], self.values[self.values.len() - 1])
    }

    fn len(&self) -> usize {
        self.values.len()
    }

    /// The cell of `x` and the weight in it; clamps (and says so).
    /// Inlined into each of the lookup's three axes (a call each cost a
    /// fifth of a lookup).
    #[inline(always)]
    fn locate(&self, x: f64) -> (usize, f64, bool) {
        let v = &self.values;
        let n = v.len();
        if x.is_nan() || x <= v[0] {
            return (0, 0.0, x.is_nan() || x < v[0]);
        }
        if x >= v[n - 1] {
            return (n - 2, 1.0, x > v[n - 1]);
        }
        let b = (((x - v[0]) * self.inv_bin) as usize).min(self.bins.len() - 1);
        let mut i = self.bins[b] as usize;
        while i + 2 < n && v[i + 1] <= x {
            i += 1;
        }
        (i, (x - v[i]) / (v[i + 1] - v[i]), false)
    }
}

impl LoadMap {
    /// Validate a parsed file and build the lookup table from it. `source`
    /// names it in messages. The file is borrowed: the loads are copied
    /// once, into the node-interleaved layout of [`LoadMap`] (which the
    /// lookup needs anyway), so a caller that keeps the file (to rebuild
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
        let arrays = [
            ("thrust", &l.thrust),
            ("h_force", &l.h_force),
            ("side_force", &l.side_force),
            ("torque", &l.torque),
            ("roll_moment", &l.roll_moment),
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
        }
        let main = (0..n)
            .map(|k| [l.thrust[k], l.h_force[k], l.torque[k], l.roll_moment[k]])
            .collect();
        let minor = (0..n).map(|k| [l.side_force[k], l.pitch_moment[k]]).collect();
        Ok(LoadMap {
            omega: Axis::new(file.axes.omega.clone()),
            v_inplane: Axis::new(file.axes.v_inplane.clone()),
            v_axial: Axis::new(file.axes.v_axial.clone()),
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

    /// Trilinear lookup of all six loads at (Ω, V_ip, V_ax) for density
    /// `rho`; the flag is true when a coordinate was clamped to the envelope.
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
        let (i, ti, ci) = self.omega.locate(omega);
        let (j, tj, cj) = self.v_inplane.locate(v_inplane);
        let (k, tk, ck) = self.v_axial.locate(v_axial);
        let nj = self.v_inplane.len();
        let nk = self.v_axial.len();
        let corners = [
            ((i * nj + j) * nk + k, (1.0 - ti) * (1.0 - tj)),
            ((i * nj + j + 1) * nk + k, (1.0 - ti) * tj),
            (((i + 1) * nj + j) * nk + k, ti * (1.0 - tj)),
            (((i + 1) * nj + j + 1) * nk + k, ti * tj),
        ];
        let mut acc = [0.0f64; 4];
        for &(base, w) in &corners {
            let (n0, n1) = (&self.main[base], &self.main[base + 1]);
            for c in 0..4 {
                acc[c] += w * (n0[c] + tk * (n1[c] - n0[c]));
            }
        }
        let mut minor = [0.0f64; 2];
        if six_components {
            for &(base, w) in &corners {
                let (n0, n1) = (&self.minor[base], &self.minor[base + 1]);
                for c in 0..2 {
                    minor[c] += w * (n0[c] + tk * (n1[c] - n0[c]));
                }
            }
        }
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

    /// Trilinear interpolation straight from the file's flattened arrays
    /// (cell found by a linear search, coordinates clamped): the reference
    /// the restructured table must reproduce.
    fn reference_lookup(f: &LoadMapFile, x: [f64; 3], rho: f64) -> [f64; 6] {
        let axes = [&f.axes.omega, &f.axes.v_inplane, &f.axes.v_axial];
        let mut cell = [(0usize, 0.0f64); 3];
        for d in 0..3 {
            let v = axes[d];
            let xc = x[d].clamp(v[0], v[v.len() - 1]);
            let i = (0..v.len() - 1).find(|&i| xc <= v[i + 1]).unwrap();
            cell[d] = (i, (xc - v[i]) / (v[i + 1] - v[i]));
        }
        let (nj, nk) = (axes[1].len(), axes[2].len());
        let l = &f.loads;
        let arrays = [
            &l.thrust,
            &l.h_force,
            &l.side_force,
            &l.torque,
            &l.roll_moment,
            &l.pitch_moment,
        ];
        let mut out = [0.0; 6];
        for di in 0..2 {
            for dj in 0..2 {
                for dk in 0..2 {
                    let w = |d: usize, b: usize| if b == 1 { cell[d].1 } else { 1.0 - cell[d].1 };
                    let weight = w(0, di) * w(1, dj) * w(2, dk);
                    let idx = ((cell[0].0 + di) * nj + cell[1].0 + dj) * nk + cell[2].0 + dk;
                    for (c, a) in arrays.iter().enumerate() {
                        out[c] += weight * a[idx];
                    }
                }
            }
        }
        out.map(|v| v * rho / f.reference_density)
    }

    #[test]
    fn from_file_by_reference_gives_the_lookups_of_the_file_and_leaves_it_unchanged() {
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
        let loads = |l: RotorLoads| {
            [
                l.thrust,
                l.h_force,
                l.side_force,
                l.torque,
                l.roll_moment,
                l.pitch_moment,
            ]
        };
        // Every node gives the file's values exactly (at ρ = ρ_ref), in the
        // file's flattening order.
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
        // Off the nodes (inside and outside the envelope, at another
        // density) the lookup is the trilinear interpolation of the file.
        for k in 0..2000u32 {
            let s = |m: u32, lo: f64, hi: f64| lo + (hi - lo) * ((k * m) % 1009) as f64 / 1008.0;
            let x = [s(7, -20.0, 650.0), s(13, -1.0, 12.0), s(29, -7.0, 10.0)];
            let (l, clamped) = map.lookup(x[0], x[1], x[2], 1.1);
            let outside = x[0] < 0.0 || x[0] > 600.0 || x[1] < 0.0 || x[1] > 10.0 || x[2] < -5.0 || x[2] > 8.0;
            assert_eq!(clamped, outside, "{x:?}");
            let want = reference_lookup(&file, x, 1.1);
            for (c, (got, want)) in loads(l).iter().zip(want).enumerate() {
                assert!(
                    (got - want).abs() <= 1e-12 * (1.0 + want.abs()),
                    "{x:?} load {c}: {got} vs {want}"
                );
            }
            let (t, _) = from_text.lookup(x[0], x[1], x[2], 1.1);
            assert_eq!(loads(t), loads(l), "{x:?}: the JSON path differs");
            let (four, _) = map.lookup_with(x[0], x[1], x[2], 1.1, false);
            let f = loads(four);
            assert_eq!([f[0], f[1], f[3], f[4]], [l.thrust, l.h_force, l.torque, l.roll_moment]);
            assert_eq!([f[2], f[5]], [0.0, 0.0]);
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

    #[test]
    fn the_binned_locate_agrees_with_a_search_on_a_nonuniform_axis() {
        let mut values = Axes::uniform(-15.0, -4.0, 23);
        values.extend(Axes::uniform(-3.0, 20.0, 24));
        let axis = Axis::new(values.clone());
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
