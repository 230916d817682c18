//! Measured propeller data (UIUC Propeller Database and a multirotor bench
//! test), embedded from `data/` (see `data/PROVENANCE.md`).
//!
//! UIUC conventions: C_T = T/(ρ n² D⁴), C_P = P/(ρ n³ D⁵), J = V/(n D), with
//! n in rev/s; the torque coefficient is C_Q = C_P/(2π).

/// One static (V = 0) measurement.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticPoint {
    /// Rotor speed \[rpm\].
    pub rpm: f64,
    /// Thrust coefficient C_T.
    pub ct: f64,
    /// Power coefficient C_P.
    pub cp: f64,
}

/// One point of an advance-ratio sweep at a nominal rpm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepPoint {
    /// Advance ratio J = V/(nD).
    pub j: f64,
    /// Thrust coefficient.
    pub ct: f64,
    /// Power coefficient.
    pub cp: f64,
}

/// An advance-ratio sweep.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// Nominal rotor speed \[rpm\].
    pub rpm: f64,
    /// The points, by increasing J.
    pub points: Vec<SweepPoint>,
}

fn rows(name: &str, text: &str, columns: usize) -> Result<Vec<Vec<f64>>, String> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let v: Result<Vec<f64>, _> = line.split_whitespace().map(str::parse::<f64>).collect();
        match v {
            Ok(v) if v.len() >= columns && v.iter().all(|x| x.is_finite()) => out.push(v),
            Ok(_) => return Err(format!("{name}, line {}: expected {columns} finite numbers", n + 1)),
            Err(_) if out.is_empty() => continue, // header line
            Err(e) => return Err(format!("{name}, line {}: {e}", n + 1)),
        }
    }
    if out.is_empty() {
        return Err(format!("{name}: no data rows"));
    }
    Ok(out)
}

/// Parse a UIUC static file (`RPM CT CP`).
pub(crate) fn parse_static(name: &str, text: &str) -> Result<Vec<StaticPoint>, String> {
    Ok(rows(name, text, 3)?
        .into_iter()
        .map(|r| StaticPoint {
            rpm: r[0],
            ct: r[1],
            cp: r[2],
        })
        .collect())
}

/// Parse a UIUC J-sweep file (`J CT CP eta`) measured at `rpm`.
pub(crate) fn parse_sweep(name: &str, rpm: f64, text: &str) -> Result<Sweep, String> {
    let points = rows(name, text, 3)?
        .into_iter()
        .map(|r| SweepPoint {
            j: r[0],
            ct: r[1],
            cp: r[2],
        })
        .collect();
    Ok(Sweep { rpm, points })
}

/// One point of the 14×4.8″ multirotor bench test (thrust and torque
/// measured directly).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BenchPoint {
    /// Rotor speed [rad/s].
    pub omega: f64,
    /// Thrust \[N\].
    pub thrust: f64,
    /// Torque [N·m].
    pub torque: f64,
}

/// Parse `motor_14inch_prop.txt` (columns: ESC µs, torque N·m, thrust N,
/// rpm, current A).
fn parse_bench(name: &str, text: &str) -> Result<Vec<BenchPoint>, String> {
    Ok(rows(name, text, 5)?
        .into_iter()
        .map(|r| BenchPoint {
            omega: r[3] * std::f64::consts::PI / 30.0,
            thrust: r[2],
            torque: r[1],
        })
        .collect())
}

/// A measured propeller: name, diameter, static data and J-sweeps.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredPropeller {
    /// Name.
    pub name: String,
    /// Diameter \[m\].
    pub diameter: f64,
    /// Static test.
    pub static_points: Vec<StaticPoint>,
    /// Advance-ratio sweeps (not used for calibration).
    pub sweeps: Vec<Sweep>,
}

macro_rules! sweep {
    ($dir:literal, $file:literal, $rpm:literal) => {
        (
            $file,
            $rpm as f64,
            include_str!(concat!("../../../data/", $dir, "/", $file)),
        )
    };
}

fn measured(
    name: &'static str,
    diameter_in: f64,
    static_file: (&str, &str),
    sweeps: &[(&str, f64, &str)],
) -> MeasuredPropeller {
    // The embedded files are part of the build; a parse failure is a defect
    // of the repository, caught by the tests.
    let static_points = parse_static(static_file.0, static_file.1).expect("embedded static data parses");
    let sweeps = sweeps
        .iter()
        .map(|(f, rpm, text)| parse_sweep(f, *rpm, text).expect("embedded sweep parses"))
        .collect();
    MeasuredPropeller {
        name: name.to_owned(),
        diameter: diameter_in * 0.0254,
        static_points,
        sweeps,
    }
}

/// APC 11×3.8SF (UIUC Vol. 1): static test and seven J-sweeps.
pub(crate) fn apc_11x3_8sf() -> MeasuredPropeller {
    measured(
        "APC 11x3.8SF",
        11.0,
        (
            "apcsf_11x3.8_static.txt",
            include_str!("../../../data/uiuc_apcsf_11x3.8/apcsf_11x3.8_static.txt"),
        ),
        &[
            sweep!("uiuc_apcsf_11x3.8", "apcsf_11x3.8_Jsweep_3001rpm.txt", 3001),
            sweep!("uiuc_apcsf_11x3.8", "apcsf_11x3.8_Jsweep_3999rpm.txt", 3999),
            sweep!("uiuc_apcsf_11x3.8", "apcsf_11x3.8_Jsweep_4000rpm.txt", 4000),
            sweep!("uiuc_apcsf_11x3.8", "apcsf_11x3.8_Jsweep_4995rpm.txt", 4995),
            sweep!("uiuc_apcsf_11x3.8", "apcsf_11x3.8_Jsweep_5004rpm.txt", 5004),
            sweep!("uiuc_apcsf_11x3.8", "apcsf_11x3.8_Jsweep_6002rpm.txt", 6002),
            sweep!("uiuc_apcsf_11x3.8", "apcsf_11x3.8_Jsweep_6011rpm.txt", 6011),
        ],
    )
}

/// APC 11×4.7SF (UIUC Vol. 1): static test and seven J-sweeps.
pub(crate) fn apc_11x4_7sf() -> MeasuredPropeller {
    measured(
        "APC 11x4.7SF",
        11.0,
        (
            "apcsf_11x4.7_static.txt",
            include_str!("../../../data/uiuc_apcsf_11x4.7/apcsf_11x4.7_static.txt"),
        ),
        &[
            sweep!("uiuc_apcsf_11x4.7", "apcsf_11x4.7_Jsweep_3004rpm.txt", 3004),
            sweep!("uiuc_apcsf_11x4.7", "apcsf_11x4.7_Jsweep_3995rpm.txt", 3995),
            sweep!("uiuc_apcsf_11x4.7", "apcsf_11x4.7_Jsweep_4003rpm.txt", 4003),
            sweep!("uiuc_apcsf_11x4.7", "apcsf_11x4.7_Jsweep_4997rpm.txt", 4997),
            sweep!("uiuc_apcsf_11x4.7", "apcsf_11x4.7_Jsweep_5003rpm.txt", 5003),
            sweep!("uiuc_apcsf_11x4.7", "apcsf_11x4.7_Jsweep_6004rpm.txt", 6004),
            sweep!("uiuc_apcsf_11x4.7", "apcsf_11x4.7_Jsweep_6006rpm.txt", 6006),
        ],
    )
}

/// Aero-naut CAM Carbon 15×6 folding propeller (UIUC Vol. 3), static test:
/// the nearest measured propeller to the paper's 15×4″ by diameter.
pub(crate) fn aeronaut_15x6_static() -> Vec<StaticPoint> {
    parse_static(
        "ancf_15x6_static.txt",
        include_str!("../../../data/uiuc_ancf_15x6/ancf_15x6_static.txt"),
    )
    .expect("embedded 15x6 data parses")
}

/// The 14×4.8″ carbon multirotor propeller bench test (mit-gfx), thrust and
/// torque against rotor speed.
pub(crate) fn bench_14x4_8() -> Vec<BenchPoint> {
    parse_bench(
        "motor_14inch_prop.txt",
        include_str!("../../../data/static_bench_14x4.8_carbon_mitgfx/motor_14inch_prop.txt"),
    )
    .expect("embedded bench data parses")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_data_parses_with_the_documented_sizes() {
        for p in [apc_11x3_8sf(), apc_11x4_7sf()] {
            assert_eq!(p.static_points.len(), 16, "{}", p.name);
            assert_eq!(p.sweeps.len(), 7, "{}", p.name);
            assert!(p.sweeps.iter().all(|s| s.points.len() >= 3));
        }
        assert_eq!(aeronaut_15x6_static().len(), 11);
        let b = bench_14x4_8();
        assert!(b.len() > 20);
        assert!(b.iter().any(|p| p.omega > 570.0));
    }

    #[test]
    fn a_bad_row_is_named() {
        let e = parse_static("x.txt", "RPM CT CP\n1000 0.1 0.04\n2000 0.1\n").unwrap_err();
        assert!(e.contains("x.txt") && e.contains("line 3"), "{e}");
    }
}
