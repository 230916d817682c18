//! Load maps (paper section 2, SPEC §3): the six rotor loads tabulated by
//! the blade-element model over (rotor speed, in-plane inflow, axial
//! inflow), stored as JSON, validated on loading and interpolated
//! trilinearly by the plant in real time.
//!
//! **File format** (`format = "quadrotor-fmu load map"`, `format_version`
//! [`FORMAT_VERSION`]): the generator's name and version, the complete
//! blade-element model the map was computed from (propeller geometry, the
//! airfoils' polar tables, the calibration, the discretization — enough to
//! rebuild the model, which `rotor_model = 3` does), the reference density
//! ρ_ref [kg/m³], the three axes (`omega` [rad/s], `v_inplane` [m/s],
//! `v_axial` [m/s], each strictly increasing) and the six load arrays
//! (`thrust`, `h_force`, `side_force` [N], `torque`, `roll_moment`,
//! `pitch_moment` [N·m]) in the frame and sign convention of
//! [`crate::plant::rotor::RotorLoads`], flattened with
//! index = (i_omega·n_inplane + i_inplane)·n_axial + i_axial.
//!
//! **Lookup.** Trilinear in the three axes; loads scale with ρ/ρ_ref.
//! Outside the envelope every coordinate is clamped to the axis range (the
//! lookup reports that it clamped, so the plant can warn once): a map never
//! extrapolates.

use serde::{Deserialize, Serialize};

use super::bem::{BladeElementRotor, Calibration, Discretization, RotorCondition};
use super::geometry::{PropellerGeometry, Section};
use super::polar::{Airfoil, PolarTable};
use crate::plant::rotor::RotorLoads;

/// The `format` field of a load-map file.
pub const FORMAT: &str = "quadrotor-fmu load map";
/// The format version this code reads and writes.
pub const FORMAT_VERSION: u32 = 1;
/// The flattening rule, written into every file.
pub const LAYOUT: &str = "index = (i_omega * n_inplane + i_inplane) * n_axial + i_axial";

/// Propeller geometry as stored in the file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PropellerRecord {
    /// Name.
    pub name: String,
    /// Where the geometry comes from.
    pub source: String,
    /// Diameter [m].
    pub diameter: f64,
    /// Blade count.
    pub blades: u32,
    /// Stations r/R.
    pub r_over_radius: Vec<f64>,
    /// Chord c/R.
    pub chord_over_radius: Vec<f64>,
    /// Blade angle [deg].
    pub beta_deg: Vec<f64>,
    /// Sections: (r/R start, r/R end, airfoil index).
    pub sections: Vec<SectionRecord>,
}

/// One span-wise section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SectionRecord {
    /// Inner edge r/R.
    pub r_start: f64,
    /// Outer edge r/R.
    pub r_end: f64,
    /// Index into `airfoils`.
    pub airfoil: usize,
}

/// One airfoil with its source polar tables.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AirfoilRecord {
    /// Name.
    pub name: String,
    /// Source of the tables.
    pub source: String,
    /// Tables by Reynolds number.
    pub polars: Vec<PolarRecord>,
}

/// One polar table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PolarRecord {
    /// Reynolds number.
    pub reynolds: f64,
    /// α [deg].
    pub alpha_deg: Vec<f64>,
    /// C_L.
    pub cl: Vec<f64>,
    /// C_D.
    pub cd: Vec<f64>,
}

/// Calibration as stored.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CalibrationRecord {
    /// Lift factor per section.
    pub lift_scale: Vec<f64>,
    /// Drag factor per section.
    pub drag_scale: Vec<f64>,
    /// Zero-lift angle shift per section [deg].
    pub alpha_shift_deg: Vec<f64>,
    /// Elastic twist at ΩR = 100 m/s [deg].
    pub flex_deg: f64,
    /// What it was fitted to.
    pub fitted_to: String,
}

/// The axes of the map.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Axes {
    /// Rotor speed Ω [rad/s].
    pub omega: Vec<f64>,
    /// In-plane inflow V_ip [m/s].
    pub v_inplane: Vec<f64>,
    /// Axial inflow V_ax [m/s], positive climbing.
    pub v_axial: Vec<f64>,
}

impl Axes {
    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.omega.len() * self.v_inplane.len() * self.v_axial.len()
    }

    /// Is any axis empty?
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Uniform axis from `lo` to `hi` with `n` nodes.
    pub fn uniform(lo: f64, hi: f64, n: usize) -> Vec<f64> {
        (0..n).map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64).collect()
    }

    /// The default envelope of SPEC §3: Ω 0…1200 rad/s in 50 rad/s steps,
    /// 25 rad/s from 200 to 800 rad/s where the vehicle flies and the
    /// windmilling of a slow rotor in a fast climb bends the torque
    /// (600 rad/s, the hover point, is a node), V_ip 0…30 m/s in 1.5 m/s
    /// steps, V_ax −15…+20 m/s in 0.5 m/s steps through the descent states
    /// (down to −4 m/s, where the vortex-ring and windmill-brake
    /// transitions bend the loads) and 1 m/s steps above: 37 × 21 × 47 =
    /// 36 519 nodes. The resolution is set by the interpolation error
    /// against the direct blade-element solution at 1000 random off-grid
    /// points (a test), against the targets of 1 % (RMS) and 3 % (maximum)
    /// of the hover thrust and torque.
    pub fn default_envelope() -> Axes {
        let mut v_axial = Axes::uniform(-15.0, -4.0, 23);
        v_axial.extend(Axes::uniform(-3.0, 20.0, 24));
        let mut omega = Axes::uniform(0.0, 150.0, 4);
        omega.extend(Axes::uniform(200.0, 800.0, 25));
        omega.extend(Axes::uniform(850.0, 1200.0, 8));
        Axes {
            omega,
            v_inplane: Axes::uniform(0.0, 30.0, 21),
            v_axial,
        }
    }
}

/// The six load arrays.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoadArrays {
    /// Thrust [N].
    pub thrust: Vec<f64>,
    /// In-plane drag H [N].
    pub h_force: Vec<f64>,
    /// Side force [N].
    pub side_force: Vec<f64>,
    /// Shaft torque [N·m].
    pub torque: Vec<f64>,
    /// Rolling moment [N·m].
    pub roll_moment: Vec<f64>,
    /// Pitching moment [N·m].
    pub pitch_moment: Vec<f64>,
}

/// A load-map file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LoadMapFile {
    /// Always [`FORMAT`].
    pub format: String,
    /// [`FORMAT_VERSION`].
    pub format_version: u32,
    /// Program and version that wrote the file.
    pub generator: String,
    /// Propeller geometry.
    pub propeller: PropellerRecord,
    /// Airfoils.
    pub airfoils: Vec<AirfoilRecord>,
    /// Calibration.
    pub calibration: CalibrationRecord,
    /// Radial and azimuth stations of the blade-element model.
    pub radial_stations: usize,
    /// Azimuth stations.
    pub azimuth_stations: usize,
    /// Reference density ρ_ref [kg/m³] of the tabulated loads.
    pub reference_density: f64,
    /// Axes.
    pub axes: Axes,
    /// Flattening rule ([`LAYOUT`]).
    pub layout: String,
    /// The loads.
    pub loads: LoadArrays,
}

fn record_rotor(rotor: &BladeElementRotor) -> (PropellerRecord, Vec<AirfoilRecord>, CalibrationRecord) {
    let g = &rotor.geometry;
    let propeller = PropellerRecord {
        name: g.name.clone(),
        source: g.source.clone(),
        diameter: 2.0 * g.radius,
        blades: g.blades,
        r_over_radius: g.r.clone(),
        chord_over_radius: g.chord.clone(),
        beta_deg: g.beta_deg.clone(),
        sections: g
            .sections
            .iter()
            .map(|s| SectionRecord {
                r_start: s.r_start,
                r_end: s.r_end,
                airfoil: s.airfoil,
            })
            .collect(),
    };
    let airfoils = rotor
        .airfoils
        .iter()
        .map(|a| AirfoilRecord {
            name: a.name.clone(),
            source: a.source.clone(),
            polars: a
                .tables
                .iter()
                .map(|t| PolarRecord {
                    reynolds: t.reynolds,
                    alpha_deg: t.alpha_deg.clone(),
                    cl: t.cl.clone(),
                    cd: t.cd.clone(),
                })
                .collect(),
        })
        .collect();
    let c = &rotor.calibration;
    let calibration = CalibrationRecord {
        lift_scale: c.lift_scale.clone(),
        drag_scale: c.drag_scale.clone(),
        alpha_shift_deg: c.alpha_shift_deg.clone(),
        flex_deg: c.flex_deg,
        fitted_to: c.fitted_to.clone(),
    };
    (propeller, airfoils, calibration)
}

/// Generate a map: solve the blade-element model at every node, on all
/// available cores. Rows of constant Ω are independent tasks written to
/// their place, so the result does not depend on the number of threads.
/// `progress(done, total)` is called after each row.
pub fn generate(
    rotor: &BladeElementRotor,
    axes: &Axes,
    reference_density: f64,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<LoadMapFile, String> {
    validate_axes(axes)?;
    let rows = axes.omega.len();
    let per_row = axes.v_inplane.len() * axes.v_axial.len();
    let mut out = vec![[0.0f64; 6]; axes.len()];
    let next = std::sync::atomic::AtomicUsize::new(0);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(rows);
    let mut first_error: Option<String> = None;
    std::thread::scope(|scope| {
        let (tx, rx) = std::sync::mpsc::channel::<(usize, Result<Vec<[f64; 6]>, String>)>();
        for _ in 0..threads {
            let tx = tx.clone();
            let next = &next;
            scope.spawn(move || loop {
                let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                if i >= rows {
                    break;
                }
                let mut row = Vec::with_capacity(per_row);
                let mut result = Ok(());
                'row: for &v_ip in &axes.v_inplane {
                    for &v_ax in &axes.v_axial {
                        let c = RotorCondition {
                            omega: axes.omega[i],
                            v_inplane: v_ip,
                            v_axial: v_ax,
                            rho: reference_density,
                        };
                        match rotor.solve(&c) {
                            Ok(s) => {
                                let l = s.loads;
                                row.push([
                                    l.thrust,
                                    l.h_force,
                                    l.side_force,
                                    l.torque,
                                    l.roll_moment,
                                    l.pitch_moment,
                                ]);
                            }
                            Err(e) => {
                                result = Err(e);
                                break 'row;
                            }
                        }
                    }
                }
                if tx.send((i, result.map(|_| row))).is_err() {
                    break;
                }
            });
        }
        drop(tx);
        for (i, row) in rx {
            match row {
                Ok(row) => out[i * per_row..(i + 1) * per_row].copy_from_slice(&row),
                Err(e) => {
                    first_error.get_or_insert(e);
                }
            }
            let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(d, rows);
        }
    });
    if let Some(e) = first_error {
        return Err(format!("load-map generation failed: {e}"));
    }
    let (propeller, airfoils, calibration) = record_rotor(rotor);
    let col = |k: usize| out.iter().map(|v| v[k]).collect::<Vec<f64>>();
    Ok(LoadMapFile {
        format: FORMAT.to_owned(),
        format_version: FORMAT_VERSION,
        generator: format!("quadrotor-fmu {} (aero::loadmap::generate)", env!("CARGO_PKG_VERSION")),
        propeller,
        airfoils,
        calibration,
        radial_stations: rotor.discretization.radial,
        azimuth_stations: rotor.discretization.azimuth,
        reference_density,
        axes: axes.clone(),
        layout: LAYOUT.to_owned(),
        loads: LoadArrays {
            thrust: col(0),
            h_force: col(1),
            side_force: col(2),
            torque: col(3),
            roll_moment: col(4),
            pitch_moment: col(5),
        },
    })
}

fn validate_axes(axes: &Axes) -> Result<(), String> {
    for (name, a) in [
        ("omega", &axes.omega),
        ("v_inplane", &axes.v_inplane),
        ("v_axial", &axes.v_axial),
    ] {
        if a.len() < 2 {
            return Err(format!("axis {name} has {} nodes (at least 2 needed)", a.len()));
        }
        if let Some(k) = a.iter().position(|x| !x.is_finite()) {
            return Err(format!("axis {name} has a non-finite value at index {k}"));
        }
        if let Some(k) = a.windows(2).position(|w| w[1] <= w[0]) {
            return Err(format!(
                "axis {name} is not strictly increasing at index {} ({} then {})",
                k + 1,
                a[k],
                a[k + 1]
            ));
        }
    }
    if axes.omega[0] < 0.0 || axes.v_inplane[0] < 0.0 {
        return Err("axes omega and v_inplane must start at a non-negative value".to_owned());
    }
    Ok(())
}

impl LoadMapFile {
    /// Serialize to JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a load map serializes")
    }

    /// Rebuild the blade-element model the map was computed from.
    pub fn rotor(&self) -> Result<BladeElementRotor, String> {
        let p = &self.propeller;
        let geometry = PropellerGeometry {
            name: p.name.clone(),
            source: p.source.clone(),
            radius: 0.5 * p.diameter,
            blades: p.blades,
            r: p.r_over_radius.clone(),
            chord: p.chord_over_radius.clone(),
            beta_deg: p.beta_deg.clone(),
            sections: p
                .sections
                .iter()
                .map(|s| Section {
                    r_start: s.r_start,
                    r_end: s.r_end,
                    airfoil: s.airfoil,
                })
                .collect(),
        };
        let airfoils = self
            .airfoils
            .iter()
            .map(|a| {
                let tables = a
                    .polars
                    .iter()
                    .map(|t| {
                        if t.alpha_deg.len() != t.cl.len() || t.alpha_deg.len() != t.cd.len() {
                            return Err(format!("airfoil {}: polar columns of different lengths", a.name));
                        }
                        let rows = t
                            .alpha_deg
                            .iter()
                            .zip(&t.cl)
                            .zip(&t.cd)
                            .map(|((a, l), d)| format!("{a} {l} {d}"))
                            .collect::<Vec<_>>()
                            .join("\n");
                        PolarTable::parse_columns(&a.name, t.reynolds, &rows)
                    })
                    .collect::<Result<Vec<_>, String>>()?;
                Airfoil::new(&a.name, &a.source, tables)
            })
            .collect::<Result<Vec<_>, String>>()?;
        let c = &self.calibration;
        BladeElementRotor::new(
            geometry,
            airfoils,
            Calibration {
                lift_scale: c.lift_scale.clone(),
                drag_scale: c.drag_scale.clone(),
                alpha_shift_deg: c.alpha_shift_deg.clone(),
                flex_deg: c.flex_deg,
                fitted_to: c.fitted_to.clone(),
            },
            Discretization {
                radial: self.radial_stations,
                azimuth: self.azimuth_stations,
            },
        )
    }
}

/// A validated map, ready for lookups.
#[derive(Debug, Clone)]
pub struct LoadMap {
    omega: Vec<f64>,
    v_inplane: Vec<f64>,
    v_axial: Vec<f64>,
    /// Loads per node: T, H, Y, Q, M_r, M_p.
    nodes: Vec<[f64; 6]>,
    /// Reference density [kg/m³].
    pub reference_density: f64,
    /// The file it came from (for messages).
    pub source: String,
}

/// Find the cell of `x` on `axis` and the weight in it; clamps.
#[inline]
fn locate(axis: &[f64], x: f64) -> (usize, f64, bool) {
    let n = axis.len();
    if x.is_nan() || x <= axis[0] {
        return (0, 0.0, x.is_nan() || x < axis[0]);
    }
    if x >= axis[n - 1] {
        return (n - 2, 1.0, x > axis[n - 1]);
    }
    let i = axis.partition_point(|&a| a <= x) - 1;
    (i, (x - axis[i]) / (axis[i + 1] - axis[i]), false)
}

impl LoadMap {
    /// Validate a parsed file. `source` names it in messages.
    pub fn from_file(file: LoadMapFile, source: &str) -> Result<LoadMap, String> {
        let fail = |m: String| Err(format!("load map {source}: {m}"));
        if file.format != FORMAT {
            return fail(format!("format is {:?}, not {FORMAT:?}", file.format));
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
        let nodes = (0..n)
            .map(|k| {
                [
                    l.thrust[k],
                    l.h_force[k],
                    l.side_force[k],
                    l.torque[k],
                    l.roll_moment[k],
                    l.pitch_moment[k],
                ]
            })
            .collect();
        Ok(LoadMap {
            omega: file.axes.omega,
            v_inplane: file.axes.v_inplane,
            v_axial: file.axes.v_axial,
            nodes,
            reference_density: file.reference_density,
            source: source.to_owned(),
        })
    }

    /// Parse and validate JSON text.
    pub fn from_json(text: &str, source: &str) -> Result<(LoadMap, LoadMapFile), String> {
        let file: LoadMapFile =
            serde_json::from_str(text).map_err(|e| format!("load map {source}: not a valid load-map file: {e}"))?;
        Ok((LoadMap::from_file(file.clone(), source)?, file))
    }

    /// Read, parse and validate a file.
    pub fn read(path: &std::path::Path) -> Result<(LoadMap, LoadMapFile), String> {
        let text =
            std::fs::read_to_string(path).map_err(|e| format!("load map {}: cannot be read: {e}", path.display()))?;
        LoadMap::from_json(&text, &path.display().to_string())
    }

    /// The envelope: (Ω, V_ip, V_ax) ranges.
    pub fn envelope(&self) -> [(f64, f64); 3] {
        let r = |a: &[f64]| (a[0], a[a.len() - 1]);
        [r(&self.omega), r(&self.v_inplane), r(&self.v_axial)]
    }

    /// Trilinear lookup at (Ω, V_ip, V_ax) for density `rho`; the flag is
    /// true when a coordinate was clamped to the envelope.
    #[inline]
    pub fn lookup(&self, omega: f64, v_inplane: f64, v_axial: f64, rho: f64) -> (RotorLoads, bool) {
        let (i, ti, ci) = locate(&self.omega, omega);
        let (j, tj, cj) = locate(&self.v_inplane, v_inplane);
        let (k, tk, ck) = locate(&self.v_axial, v_axial);
        let nj = self.v_inplane.len();
        let nk = self.v_axial.len();
        let idx = |a: usize, b: usize| (a * nj + b) * nk + k;
        let mut acc = [0.0f64; 6];
        for (a, wa) in [(i, 1.0 - ti), (i + 1, ti)] {
            for (b, wb) in [(j, 1.0 - tj), (j + 1, tj)] {
                let base = idx(a, b);
                let n0 = &self.nodes[base];
                let n1 = &self.nodes[base + 1];
                let w = wa * wb;
                for c in 0..6 {
                    acc[c] += w * (n0[c] + tk * (n1[c] - n0[c]));
                }
            }
        }
        let s = rho / self.reference_density;
        (
            RotorLoads {
                thrust: s * acc[0],
                h_force: s * acc[1],
                side_force: s * acc[2],
                torque: s * acc[3],
                roll_moment: s * acc[4],
                pitch_moment: s * acc[5],
            },
            ci || cj || ck,
        )
    }

    /// The rotor speed at which the map's static thrust equals `thrust` [N]
    /// at density `rho` (bisection on the Ω axis; thrust must be within the
    /// map's static range).
    pub fn hover_speed(&self, thrust: f64, rho: f64) -> Option<f64> {
        let t = |o: f64| self.lookup(o, 0.0, 0.0, rho).0.thrust;
        let (mut lo, mut hi) = (self.omega[0], self.omega[self.omega.len() - 1]);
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
