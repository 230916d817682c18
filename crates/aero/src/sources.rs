//! Propeller data from files a user names (docs/VEHICLE.md): blade geometry
//! from a UIUC geometry file, an APC `PE0` file, or only a diameter and a
//! pitch (a generic planform); measurements from UIUC static and J-sweep
//! files or a thrust-stand table. Every parser names the file and the line
//! of a fault.

use crate::geometry::{PropellerGeometry, Section};
use crate::measurements::{StaticPoint, Sweep, SweepPoint};

/// Station columns r/R, c/R, β \[deg\].
pub type Stations = (Vec<f64>, Vec<f64>, Vec<f64>);

/// A UIUC geometry file (a header line, then rows `r/R c/R beta`).
pub fn uiuc_geometry(file: &str, text: &str) -> Result<Stations, String> {
    let s = PropellerGeometry::parse_uiuc(file, text)?;
    if s.0.len() < 2 {
        return Err(format!("{file}: fewer than two geometry rows (r/R c/R beta)"));
    }
    Ok(s)
}

/// What an APC `PE0` file holds of a blade: the stations (r/R, c/R, the
/// twist as the blade angle β \[deg\]), the radius \[m\] and the blade count
/// the file states.
#[derive(Debug, Clone, PartialEq)]
pub struct ApcBlade {
    /// r/R, c/R, β.
    pub stations: Stations,
    /// `RADIUS` \[m\].
    pub radius: f64,
    /// `BLADES`.
    pub blades: u32,
}

/// An APC `PE0` performance file: the table after the `STATION CHORD …`
/// header (station and chord in inches, `TWIST` in degrees: the blade
/// angle from the plane of rotation between the mould's leading- and
/// trailing-edge datums), and the `RADIUS:` and `BLADES:` lines. The last
/// station (the tip, where APC's chord runs to almost nothing) is kept with
/// its chord floored at 1 % of the largest chord, so that every element has
/// an area.
pub fn apc_pe0(file: &str, text: &str) -> Result<ApcBlade, String> {
    let mut lines = text.lines().enumerate();
    let header = lines
        .by_ref()
        .find(|(_, l)| l.split_whitespace().next() == Some("STATION"))
        .ok_or_else(|| format!("{file}: no 'STATION CHORD …' table: not an APC PE0 file"))?;
    let columns: Vec<&str> = header.1.split_whitespace().collect();
    let col = |name: &str| columns.iter().position(|c| *c == name);
    let (Some(c_chord), Some(c_twist)) = (col("CHORD"), col("TWIST")) else {
        return Err(format!(
            "{file}, line {}: the table has no CHORD or TWIST column",
            header.0 + 1
        ));
    };
    let (mut station, mut chord, mut twist) = (Vec::new(), Vec::new(), Vec::new());
    let mut in_table = true;
    let (mut radius, mut blades) = (None, None);
    for (n, line) in lines {
        let f: Vec<&str> = line.split_whitespace().collect();
        match f.first().copied() {
            Some("RADIUS:") => radius = f.get(1).and_then(|x| x.parse::<f64>().ok()),
            Some("BLADES:") => blades = f.get(1).and_then(|x| x.parse::<u32>().ok()),
            // the table ends at its first blank line after its rows
            None => in_table = in_table && station.is_empty(),
            Some(_) if in_table => {
                let nums: Option<Vec<f64>> = f.iter().map(|x| x.parse::<f64>().ok()).collect();
                // the units line under the header is not numbers
                if let Some(v) = nums.filter(|v| v.len() > c_chord.max(c_twist)) {
                    if v.iter().any(|x| !x.is_finite()) {
                        return Err(format!("{file}, line {}: a value is not finite", n + 1));
                    }
                    station.push(v[0]);
                    chord.push(v[c_chord]);
                    twist.push(v[c_twist]);
                }
            }
            Some(_) => {}
        }
    }
    let radius_in = radius.ok_or_else(|| format!("{file}: no 'RADIUS:' line"))?;
    let blades = blades.ok_or_else(|| format!("{file}: no 'BLADES:' line"))?;
    if station.len() < 2 {
        return Err(format!("{file}: fewer than two stations in the table"));
    }
    if radius_in.is_nan() || radius_in <= 0.0 {
        return Err(format!("{file}: RADIUS {radius_in} in is not positive"));
    }
    let c_max = chord.iter().copied().fold(0.0f64, f64::max);
    let r: Vec<f64> = station.iter().map(|s| s / radius_in).collect();
    let c: Vec<f64> = chord.iter().map(|c| c.max(0.01 * c_max) / radius_in).collect();
    if (r[r.len() - 1] - 1.0).abs() > 1e-3 {
        return Err(format!(
            "{file}: the last station is at {} in, not at the radius {radius_in} in",
            station[station.len() - 1]
        ));
    }
    let mut r = r;
    let last = r.len() - 1;
    r[last] = 1.0;
    Ok(ApcBlade {
        stations: (r, c, twist),
        radius: radius_in * 0.0254,
        blades,
    })
}

/// The generic planform, for a propeller known only by its diameter and
/// pitch: the chord distribution c/R of the measured APC 11×4.7SF (UIUC
/// Vol. 1, a typical APC slow-fly/multirotor blade), and the blade angles
/// of a helix of the given pitch, tan β = P/(2π r) at every station.
pub fn generic_planform(diameter: f64, pitch: f64) -> Stations {
    let (r, c, _) = PropellerGeometry::parse_uiuc(
        "apcsf_11x4.7_geom.txt",
        include_str!("../../../data/uiuc_apcsf_11x4.7/apcsf_11x4.7_geom.txt"),
    )
    .expect("the embedded geometry parses");
    let beta = r
        .iter()
        .map(|x| (pitch / (std::f64::consts::PI * diameter * x)).atan().to_degrees())
        .collect();
    (r, c, beta)
}

/// The four span-wise sections of APC's blades on two airfoils (E63 inboard
/// to r/R 0.55, Clark Y outboard): the default layout of
/// `propellers`.
pub fn apc_sections(hub: f64) -> Vec<Section> {
    sections_from(hub, &[(0.35, 0), (0.55, 0), (0.75, 1), (1.0, 1)])
}

/// Sections from the hub to the tip: each `(outer r/R, airfoil index)`.
pub fn sections_from(hub: f64, edges: &[(f64, usize)]) -> Vec<Section> {
    let mut start = hub;
    edges
        .iter()
        .map(|&(end, airfoil)| {
            let s = Section {
                r_start: start,
                r_end: end,
                airfoil,
            };
            start = end;
            s
        })
        .collect()
}

/// A UIUC static file (`RPM CT CP`).
pub fn uiuc_static(file: &str, text: &str) -> Result<Vec<StaticPoint>, String> {
    crate::measurements::parse_static(file, text)
}

/// A UIUC J-sweep file (`J CT CP eta`) measured at `rpm`.
pub fn uiuc_sweep(file: &str, rpm: f64, text: &str) -> Result<Sweep, String> {
    crate::measurements::parse_sweep(file, rpm, text)
}

/// What a thrust-stand column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StandColumn {
    /// Rotor speed \[rpm\].
    Rpm,
    /// Thrust \[N\].
    Thrust,
    /// Shaft torque [N·m].
    Torque,
    /// Motor current \[A\].
    Current,
    /// Supply voltage \[V\].
    Voltage,
    /// Not used.
    Ignored,
}

impl StandColumn {
    /// The column named `name` (`rpm`, `thrust`, `torque`, `current`,
    /// `voltage`, `-`).
    pub fn named(name: &str) -> Option<StandColumn> {
        Some(match name {
            "rpm" => StandColumn::Rpm,
            "thrust" => StandColumn::Thrust,
            "torque" => StandColumn::Torque,
            "current" => StandColumn::Current,
            "voltage" => StandColumn::Voltage,
            "-" => StandColumn::Ignored,
            _ => return None,
        })
    }
}

/// One row of a thrust stand.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StandPoint {
    /// Rotor speed \[rpm\].
    pub rpm: f64,
    /// Thrust \[N\].
    pub thrust: f64,
    /// Torque [N·m].
    pub torque: f64,
    /// Current \[A\], when measured.
    pub current: Option<f64>,
    /// Voltage \[V\], when measured.
    pub voltage: Option<f64>,
}

/// A thrust-stand table (whitespace or commas between values; lines that
/// are not numbers before the first row are a header), its columns as
/// `columns` say. Rows at rest (rpm or thrust ≤ 0) are skipped: they say
/// nothing about the propeller.
pub fn thrust_stand(file: &str, text: &str, columns: &[StandColumn]) -> Result<Vec<StandPoint>, String> {
    for need in [StandColumn::Rpm, StandColumn::Thrust, StandColumn::Torque] {
        if !columns.contains(&need) {
            return Err(format!(
                "{file}: the columns name no {need:?} column (rpm, thrust and torque are needed)"
            ));
        }
    }
    let at = |c: StandColumn| columns.iter().position(|x| *x == c);
    let mut out = Vec::new();
    let mut seen_row = false;
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let f: Vec<&str> = line
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|s| !s.is_empty())
            .collect();
        let v: Result<Vec<f64>, _> = f.iter().map(|s| s.parse::<f64>()).collect();
        let v = match v {
            Ok(v) => v,
            Err(_) if !seen_row => continue,
            Err(_) => return Err(format!("{file}, line {}: not a row of numbers", n + 1)),
        };
        seen_row = true;
        if v.len() != columns.len() {
            return Err(format!(
                "{file}, line {}: {} values, the columns name {}",
                n + 1,
                v.len(),
                columns.len()
            ));
        }
        if let Some(k) = v.iter().position(|x| !x.is_finite()) {
            return Err(format!("{file}, line {}: value {} is not finite", n + 1, k + 1));
        }
        let get = |c: StandColumn| at(c).map(|i| v[i]);
        let p = StandPoint {
            rpm: get(StandColumn::Rpm).expect("checked"),
            thrust: get(StandColumn::Thrust).expect("checked"),
            torque: get(StandColumn::Torque).expect("checked"),
            current: get(StandColumn::Current),
            voltage: get(StandColumn::Voltage),
        };
        if p.rpm > 0.0 && p.thrust > 0.0 {
            out.push(p);
        }
    }
    if out.is_empty() {
        return Err(format!("{file}: no rows with the rotor turning"));
    }
    Ok(out)
}

/// The static coefficients of thrust-stand rows (UIUC conventions:
/// C_T = T/(ρ n² D⁴), C_P = 2π Q/(ρ n² D⁵), n in rev/s), for a propeller of
/// diameter `diameter` \[m\] in air of density `rho` \[kg/m³\].
pub fn stand_coefficients(points: &[StandPoint], diameter: f64, rho: f64) -> Vec<StaticPoint> {
    points
        .iter()
        .map(|p| {
            let n = p.rpm / 60.0;
            StaticPoint {
                rpm: p.rpm,
                ct: p.thrust / (rho * n * n * diameter.powi(4)),
                cp: 2.0 * std::f64::consts::PI * p.torque / (rho * n * n * diameter.powi(5)),
            }
        })
        .collect()
}

/// The points of a sweep (for tests and reports).
pub fn sweep_points(s: &Sweep) -> &[SweepPoint] {
    &s.points
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_apc_16x8e_pe0_file_reads_as_its_blade() {
        let b = apc_pe0(
            "16x8E-PERF.PE0",
            include_str!("../../../data/uiuc_apce_16x8/16x8E-PERF.PE0"),
        )
        .unwrap();
        assert_eq!(b.blades, 2);
        assert!((b.radius - 8.0 * 0.0254).abs() < 1e-12);
        let (r, c, beta) = &b.stations;
        assert!((r[0] - 1.4 / 8.0).abs() < 1e-12 && r[r.len() - 1] == 1.0);
        // the first row: chord 1.0256 in, twist 42.2773 deg
        assert!((c[0] - 1.0256 / 8.0).abs() < 1e-12 && (beta[0] - 42.2773).abs() < 1e-12);
        // a constant-pitch 8 in blade: tan β ≈ P/(2π r) within the
        // airfoil's flat-bottom offset, a few degrees (PITCH column 8.0000)
        let i = r.iter().position(|x| *x >= 0.75).unwrap();
        let helix = (8.0 / (2.0 * std::f64::consts::PI * r[i] * 8.0)).atan().to_degrees();
        assert!((beta[i] - helix).abs() < 4.0, "{} vs {helix}", beta[i]);
        assert!(r.windows(2).all(|w| w[1] > w[0]));
        assert!(c.iter().all(|x| *x > 0.0));
    }

    #[test]
    fn a_file_that_is_not_pe0_is_refused_by_name() {
        let e = apc_pe0("x.PE0", "r/R c/R beta\n0.2 0.1 30\n").unwrap_err();
        assert!(e.contains("x.PE0") && e.contains("not an APC PE0 file"), "{e}");
    }

    #[test]
    fn the_generic_planform_is_a_helix_of_the_pitch() {
        let (r, c, beta) = generic_planform(10.0 * 0.0254, 4.5 * 0.0254);
        let i = r.iter().position(|x| (*x - 0.75).abs() < 1e-9).unwrap();
        let pitch = std::f64::consts::PI * 10.0 * r[i] * beta[i].to_radians().tan();
        assert!((pitch - 4.5).abs() < 1e-9, "{pitch}");
        assert!(c.iter().all(|x| *x > 0.0) && (r[r.len() - 1] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_mit_bench_file_reads_with_its_columns() {
        use StandColumn::*;
        let p = thrust_stand(
            "motor_10inch_prop.txt",
            include_str!("../../../data/static_bench_14x4.8_carbon_mitgfx/motor_10inch_prop.txt"),
            &[Ignored, Torque, Thrust, Rpm, Current],
        )
        .unwrap();
        // the first row (at rest) is skipped; 1150 µs: 1267 rpm, 0.126 N
        assert_eq!(p[0].rpm, 1267.0);
        assert!((p[0].thrust - 0.12623).abs() < 1e-12 && p[0].current == Some(0.11171));
        let c = stand_coefficients(&p, 0.254, 1.2);
        // C_T of a 10 in propeller: of order 0.1
        assert!(c.iter().all(|s| s.ct > 0.02 && s.ct < 0.2), "{c:?}");
        let e = thrust_stand("m.txt", "1 2 3\n", &[Rpm, Thrust]).unwrap_err();
        assert!(e.contains("no Torque column"), "{e}");
        let e = thrust_stand("m.txt", "1000 2 0.1\n1000 2\n", &[Rpm, Thrust, Torque]).unwrap_err();
        assert!(e.contains("m.txt, line 2: 2 values"), "{e}");
    }
}
