//! Load maps (paper section 2, docs/ARCHITECTURE.md §3): the six rotor loads tabulated by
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
//! (`thrust`, `h_force`, `side_force` \[N\], `torque`, `roll_moment`,
//! `pitch_moment` [N·m]) in the frame and sign convention of
//! [`crate::loads::RotorLoads`], flattened with
//! index = (i_omega·n_inplane + i_inplane)·n_axial + i_axial.
//!
//! **Lookup.** Trilinear in the three axes; loads scale with ρ/ρ_ref.
//! Outside the envelope every coordinate is clamped to the axis range (the
//! lookup reports that it clamped, so the plant can warn once): a map never
//! extrapolates.

use serde::{Deserialize, Serialize};

use super::bem::{check_parts, BladeElementRotor, Calibration, Discretization, RotorCondition};
use super::geometry::{PropellerGeometry, Section};
use super::polar::{Airfoil, PolarTable};
use crate::loads::RotorLoads;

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
    /// Diameter \[m\].
    pub diameter: f64,
    /// Blade count.
    pub blades: u32,
    /// Stations r/R.
    pub r_over_radius: Vec<f64>,
    /// Chord c/R.
    pub chord_over_radius: Vec<f64>,
    /// Blade angle \[deg\].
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
    /// α \[deg\].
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
    /// Zero-lift angle shift per section \[deg\].
    pub alpha_shift_deg: Vec<f64>,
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
    /// Number of nodes (saturating: axes from a file whose product does not
    /// fit are reported by the size check, never wrapped).
    pub fn len(&self) -> usize {
        self.omega
            .len()
            .saturating_mul(self.v_inplane.len())
            .saturating_mul(self.v_axial.len())
    }

    /// Is any axis empty?
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Uniform axis from `lo` to `hi` with `n` nodes.
    pub fn uniform(lo: f64, hi: f64, n: usize) -> Vec<f64> {
        (0..n).map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64).collect()
    }

    /// The default envelope of docs/ARCHITECTURE.md §3: Ω 0…1200 rad/s in 50 rad/s steps,
    /// 25 rad/s from 200 to 800 rad/s where the vehicle flies and the
    /// windmilling of a slow rotor in a fast climb bends the torque
    /// (600 rad/s, the hover point, is a node), V_ip 0…30 m/s in 1.5 m/s
    /// steps, V_ax −15…+20 m/s in 0.5 m/s steps through the descent states
    /// (down to −4 m/s, where the vortex-ring and windmill-brake
    /// transitions bend the loads) and 1 m/s steps above: 37 × 21 × 47 =
    /// 36 519 nodes. The resolution is set by the interpolation error
    /// against the direct blade-element solution at 1000 random off-grid
    /// points (a test): RMS 0.15 % (thrust) and 0.19 % (torque) of the
    /// hover values, maximum 1.2 % and 1.6 %, against the targets of 1 %
    /// (RMS) and 3 % (maximum).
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
    /// Thrust \[N\].
    pub thrust: Vec<f64>,
    /// In-plane drag H \[N\].
    pub h_force: Vec<f64>,
    /// Side force \[N\].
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
        fitted_to: c.fitted_to.clone(),
    };
    (propeller, airfoils, calibration)
}

/// Generate a map: solve the blade-element model at every node, on all
/// available cores. Rows of constant Ω are independent tasks written to
/// their place, so the result does not depend on the number of threads;
/// within a row each node's search starts from its neighbour's solution
/// (about half the iterations of a cold start).
/// `progress(done, total)` is called after each row.
pub fn generate(
    rotor: &BladeElementRotor,
    axes: &Axes,
    reference_density: f64,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<LoadMapFile, String> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    generate_with_threads(rotor, axes, reference_density, threads, progress)
}

/// [`generate`] on `threads` worker threads (at least one; no more than
/// there are rows of constant Ω). The result is the same, bit for bit, for
/// every thread count: each row is computed by one thread, in a fixed
/// order, from a start that depends only on the row.
pub fn generate_with_threads(
    rotor: &BladeElementRotor,
    axes: &Axes,
    reference_density: f64,
    threads: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<LoadMapFile, String> {
    validate_axes(axes)?;
    let rows = axes.omega.len();
    let per_row = axes.v_inplane.len() * axes.v_axial.len();
    let mut out = vec![[0.0f64; 6]; axes.len()];
    let next = std::sync::atomic::AtomicUsize::new(0);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let threads = threads.clamp(1, rows);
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
                // Warm start along each line of constant V_ip from the
                // previous node; each line starts from the previous line's
                // first node. The order is fixed, so the result is too.
                let mut line_start: Vec<f64> = Vec::new();
                'row: for &v_ip in &axes.v_inplane {
                    let mut guess = line_start.clone();
                    for (k, &v_ax) in axes.v_axial.iter().enumerate() {
                        let c = RotorCondition {
                            omega: axes.omega[i],
                            v_inplane: v_ip,
                            v_axial: v_ax,
                            rho: reference_density,
                        };
                        let solved = rotor.solve_from(&c, &mut guess);
                        if k == 0 {
                            line_start = guess.clone();
                        }
                        match solved {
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

/// A JSON parse error of a load map in words that quote nothing of the
/// file (docs/ARCHITECTURE.md §5.6): what kind of fault, and where. A
/// missing field is named (the name is the format's, not the file's).
pub(crate) fn json_fault(e: &serde_json::Error) -> String {
    use serde_json::error::Category;
    let at = format!("line {} column {}", e.line(), e.column());
    match e.classify() {
        Category::Io => format!("cannot be read at {at}"),
        Category::Syntax => format!("not valid JSON at {at}"),
        Category::Eof => format!("the JSON ends early, at {at}"),
        Category::Data => {
            let text = e.to_string();
            match text.strip_prefix("missing field `").and_then(|r| r.split('`').next()) {
                Some(field) if field.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') => {
                    format!("the field {field:?} is missing (at {at})")
                }
                _ => format!("a value does not have the load-map format's type or name at {at}"),
            }
        }
    }
}

impl LoadMapFile {
    /// Parse JSON text (not yet validated: [`LoadMap::from_file`] does
    /// that). `source` names the text in messages.
    pub fn from_json(text: &str, source: &str) -> Result<LoadMapFile, String> {
        serde_json::from_str(text)
            .map_err(|e| format!("load map {source}: not a valid load-map file: {}", json_fault(&e)))
    }

    /// The largest load-map file read \[bytes\]: 64 MiB, 15 × the
    /// default map's JSON form (4.2 MB), far more than any envelope needs.
    /// The file's size is checked before it is read and the read stops at
    /// the bound, so a huge, endless or growing file cannot exhaust the
    /// host's memory.
    pub const MAX_FILE_BYTES: u64 = 64 << 20;

    /// Read and parse a file (not yet validated: [`LoadMap::from_file`]
    /// does that); messages name the path. For tools that read a map the
    /// user names; an FMU opens its map by its parameter's policy
    /// (`fmi_export::parameter_file`), then [`LoadMapFile::from_reader`].
    pub fn read(path: &std::path::Path) -> Result<LoadMapFile, String> {
        let name = path.display().to_string();
        let fault = |e: &dyn std::fmt::Display| format!("load map {name}: cannot be read: {e}");
        let file = std::fs::File::open(path).map_err(|e| fault(&e))?;
        let meta = file.metadata().map_err(|e| fault(&e))?;
        if !meta.is_file() {
            return Err(format!("load map {name}: not a regular file"));
        }
        if meta.len() > Self::MAX_FILE_BYTES {
            return Err(format!(
                "load map {name}: {} bytes, more than the {} a load-map file may have",
                meta.len(),
                Self::MAX_FILE_BYTES
            ));
        }
        // `take` also bounds a file that grows after the size was read
        let mut bounded = std::io::Read::take(file, Self::MAX_FILE_BYTES + 1);
        let parsed = LoadMapFile::from_reader(&mut bounded, &name, &|e| fault(e));
        if bounded.limit() == 0 {
            return Err(format!(
                "load map {name}: more than the {} bytes a load-map file may have",
                Self::MAX_FILE_BYTES
            ));
        }
        parsed
    }

    /// Parse a file's contents, binary ([`crate::loadmap_binary`], told
    /// by its magic) or JSON (first non-blank byte `{`); anything else is
    /// refused naming both forms. Not yet validated: [`LoadMap::from_file`]
    /// does that. `source` names the contents in messages, which quote
    /// nothing of them (docs/ARCHITECTURE.md §5.6).
    pub fn from_bytes(bytes: &[u8], source: &str) -> Result<LoadMapFile, String> {
        LoadMapFile::from_reader(&mut &bytes[..], source, &|e| {
            format!("load map {source}: cannot be read: {e}")
        })
    }

    /// Parse a map as it is read from `reader`, binary or JSON as in
    /// [`LoadMapFile::from_bytes`], holding no more of it than the map
    /// needs: a binary map's header says its length (a file that is no map
    /// is refused after 8 bytes, one that declares more than
    /// [`LoadMapFile::MAX_FILE_BYTES`] before its body), a JSON map is
    /// parsed as it streams. `io_fault` words a read error.
    pub fn from_reader(
        reader: &mut dyn std::io::Read,
        source: &str,
        io_fault: &dyn Fn(&std::io::Error) -> String,
    ) -> Result<LoadMapFile, String> {
        use std::io::{BufRead, Read};
        let mut head = Vec::with_capacity(8);
        Read::take(&mut *reader, 8)
            .read_to_end(&mut head)
            .map_err(|e| io_fault(&e))?;
        if crate::loadmap_binary::is_binary(&head) {
            return crate::loadmap_binary::read_rest(&head, reader, Self::MAX_FILE_BYTES, source, io_fault);
        }
        let mut json = std::io::BufReader::new(std::io::Cursor::new(head).chain(reader));
        let mut total = 0u64;
        let first = loop {
            let buf = json.fill_buf().map_err(|e| io_fault(&e))?;
            if buf.is_empty() {
                break None;
            }
            match buf.iter().position(|b| !b.is_ascii_whitespace()) {
                Some(i) => {
                    let b = buf[i];
                    json.consume(i);
                    break Some(b);
                }
                None => {
                    let n = buf.len();
                    total += n as u64;
                    json.consume(n);
                }
            }
        };
        if first != Some(b'{') {
            return Err(format!(
                "load map {source}: not a valid load-map file: neither the binary form (its first 8 bytes are not the magic {:?}) nor JSON (an object){}",
                String::from_utf8_lossy(&crate::loadmap_binary::MAGIC),
                if first.is_none() {
                    format!(": {total} bytes of blanks or nothing")
                } else {
                    String::new()
                }
            ));
        }
        serde_json::from_reader(json).map_err(|e| {
            if e.is_io() {
                // the reader's own words (a bound, a device error)
                format!("load map {source}: not a valid load-map file: {e}")
            } else {
                format!("load map {source}: not a valid load-map file: {}", json_fault(&e))
            }
        })
    }

    /// Serialize to JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a load map serializes")
    }

    /// Rebuild the blade-element model the map was computed from.
    pub fn rotor(&self) -> Result<BladeElementRotor, String> {
        self.rotor_record().rotor()
    }

    /// The records the blade-element model is rebuilt from (a copy of the
    /// file's metadata, a few kB: no load arrays), for a model built later
    /// or not at all ([`RotorRecord::rotor`]).
    pub fn rotor_record(&self) -> RotorRecord {
        RotorRecord {
            propeller: self.propeller.clone(),
            airfoils: self.airfoils.clone(),
            calibration: self.calibration.clone(),
            radial_stations: self.radial_stations,
            azimuth_stations: self.azimuth_stations,
        }
    }
}

/// The part of a load-map file that describes the blade-element model it
/// was computed from: propeller, airfoils, calibration and discretization
/// (docs/ARCHITECTURE.md §3.5).
#[derive(Debug, Clone, PartialEq)]
pub struct RotorRecord {
    /// Propeller geometry.
    pub propeller: PropellerRecord,
    /// Airfoils.
    pub airfoils: Vec<AirfoilRecord>,
    /// Calibration.
    pub calibration: CalibrationRecord,
    /// Radial stations of the blade-element model.
    pub radial_stations: usize,
    /// Azimuth stations.
    pub azimuth_stations: usize,
}

impl RotorRecord {
    /// The checks of the model's parts that need no parsed polar
    /// ([`crate::bem::check_parts`]: geometry, calibration, sections,
    /// discretization bounds) and equal polar column lengths: what a reader
    /// that builds the model only on demand checks at once.
    pub fn validate(&self) -> Result<(), String> {
        for a in &self.airfoils {
            if a.polars
                .iter()
                .any(|t| t.alpha_deg.len() != t.cl.len() || t.alpha_deg.len() != t.cd.len())
            {
                return Err(format!("airfoil {}: polar columns of different lengths", a.name));
            }
        }
        check_parts(
            &self.geometry(),
            self.airfoils.len(),
            &self.calibration(),
            self.discretization(),
        )
    }

    /// Rebuild the blade-element model (the polars parsed and extended,
    /// and every check of [`BladeElementRotor::new`]: about 13·10⁶
    /// instructions for the default map, twice the rest of reading it).
    pub fn rotor(&self) -> Result<BladeElementRotor, String> {
        self.validate()?;
        let airfoils = self
            .airfoils
            .iter()
            .map(|a| {
                let tables = a
                    .polars
                    .iter()
                    .map(|t| {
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
        BladeElementRotor::new(self.geometry(), airfoils, self.calibration(), self.discretization())
    }

    fn geometry(&self) -> PropellerGeometry {
        let p = &self.propeller;
        PropellerGeometry {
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
        }
    }

    fn calibration(&self) -> Calibration {
        let c = &self.calibration;
        Calibration {
            lift_scale: c.lift_scale.clone(),
            drag_scale: c.drag_scale.clone(),
            alpha_shift_deg: c.alpha_shift_deg.clone(),
            fitted_to: c.fitted_to.clone(),
        }
    }

    fn discretization(&self) -> Discretization {
        Discretization {
            radial: self.radial_stations,
            azimuth: self.azimuth_stations,
        }
    }
}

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
