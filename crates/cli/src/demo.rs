//! `quadrotor-fmu demo` (and `cargo xtask demo`, which packages the FMUs
//! first): the paper's section 3 evaluation through the two packaged FMUs.
//!
//! It flies the built-in `evaluation` scenario
//! (`examples/scenarios/evaluation.toml`) five times through the
//! co-simulation master — the basic, the enhanced and
//! the enhanced + flight-velocity coupling autopilot (§4.7) with the
//! load-map rotors of the file (`rotor_model = 2`), the basic and the
//! enhanced again with the quadratic ones (`rotor_model = 1`) — and writes
//! to its output directory (`target/demo/` by default):
//! * `evaluation_<autopilot>_<rotors>.csv`, one row per 10 ms
//!   (`<autopilot>` basic, enhanced or coupled);
//! * `fig15_roll.png` … `fig20_azimuth.png`, the three autopilots on the
//!   same axes (load-map rotors), as the paper's Figs. 15–20;
//! * `table.md` and `table.json`: the table printed at the end;
//! * `replay.html`: the basic and the enhanced flight (load-map rotors) in
//!   3-D with interactive plots and the table, one self-contained page
//!   (`replay.rs`; `quadrotor-fmu replay` writes it again from the CSVs).

use std::path::Path;
use std::time::Instant;

use cosim::{FlightMetrics, Recording, Scenario, Simulation};

use crate::figures::draw_figures;

/// One flight of the evaluation manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Variant {
    /// Both enhancements on (docs/ARCHITECTURE.md §4) or both off.
    pub(crate) enhanced: bool,
    /// The flight-velocity coupling (§4.7, `enhanced_velocity`) on as well;
    /// flown with the load-map rotors only, whose inflow its model is
    /// fitted to (with the quadratic rotors there is no inflow effect to
    /// compensate and the model would add one).
    pub(crate) coupled: bool,
    /// `rotor_model` of the plant: 2 load map, 1 quadratic.
    pub(crate) rotor_model: i64,
}

impl Variant {
    /// The five flights, in the order flown.
    pub(crate) const ALL: [Variant; 5] = [
        Variant::new(false, false, 2),
        Variant::new(true, false, 2),
        Variant::new(true, true, 2),
        Variant::new(false, false, 1),
        Variant::new(true, false, 1),
    ];

    const fn new(enhanced: bool, coupled: bool, rotor_model: i64) -> Variant {
        Variant {
            enhanced,
            coupled,
            rotor_model,
        }
    }

    /// Is this the flight of (enhanced, coupled) with `rotor_model`.
    pub(crate) fn is(self, enhanced: bool, coupled: bool, rotor_model: i64) -> bool {
        self == Variant::new(enhanced, coupled, rotor_model)
    }

    /// "basic" / "enhanced" / "coupled" (enhanced + velocity coupling): the
    /// name in file names and data.
    pub(crate) fn autopilot(self) -> &'static str {
        match (self.enhanced, self.coupled) {
            (_, true) => "coupled",
            (true, false) => "enhanced",
            (false, false) => "basic",
        }
    }

    /// "basic" / "enhanced" / "enhanced + coupling": the name in tables
    /// and legends.
    pub(crate) fn label(self) -> &'static str {
        if self.coupled {
            "enhanced + coupling"
        } else {
            self.autopilot()
        }
    }

    /// "loadmap" / "quadratic".
    pub(crate) fn rotors(self) -> &'static str {
        if self.rotor_model == 1 {
            "quadratic"
        } else {
            "loadmap"
        }
    }

    /// `evaluation_<autopilot>_<rotors>`.
    pub(crate) fn stem(self) -> String {
        format!("evaluation_{}_{}", self.autopilot(), self.rotors())
    }

    /// The scenario with this variant's overrides.
    pub(crate) fn apply(self, base: &Scenario) -> Result<Scenario, String> {
        let mut s = base.clone();
        s.name = self.stem();
        s.set_start("plant", "rotor_model", self.rotor_model)
            .map_err(|e| e.to_string())?;
        for (switch, on) in [
            ("enhanced_altitude", self.enhanced),
            ("enhanced_azimuth", self.enhanced),
            ("enhanced_velocity", self.coupled),
        ] {
            s.set_start("autopilot", switch, on).map_err(|e| e.to_string())?;
        }
        Ok(s)
    }
}

/// The figures of merit of one flight (docs/ARCHITECTURE.md §6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Metrics {
    /// max √(v_n² + v_e²) [m/s].
    pub(crate) peak_speed: f64,
    /// max γ \[rad\].
    pub(crate) peak_inclination: f64,
    /// ∫(h − h(t0))² dt [m²·s]: h_hold is the start altitude (climb_rate_ref
    /// is zero all along, so the autopilot holds the altitude it started at).
    pub(crate) ise_altitude: f64,
    /// ∫ wrap(ψ − ψ_ref)² dt [rad²·s].
    pub(crate) ise_azimuth: f64,
    /// h(t0) − min h \[m\].
    pub(crate) altitude_loss: f64,
}

impl Metrics {
    /// From a recording with `plant.{v_n,v_e,inclination,altitude,psi}` and
    /// `autopilot.psi_ref`: the figures of [`FlightMetrics::of`], the one
    /// implementation the demo and the sweeps use.
    pub(crate) fn of(r: &Recording) -> Result<Metrics, String> {
        let m = FlightMetrics::of(r)?;
        Ok(Metrics {
            peak_speed: m.peak_speed,
            peak_inclination: m.peak_inclination,
            ise_altitude: m.ise_altitude,
            ise_azimuth: m.ise_azimuth,
            altitude_loss: m.altitude_loss,
        })
    }
}

/// The evaluation scenario every variant starts from.
pub(crate) fn evaluation() -> Result<Scenario, String> {
    crate::scenarios::builtin("evaluation").expect("the evaluation scenario is built in")
}

/// `quadrotor-fmu demo`: fly the five variants through the FMUs in
/// `fmu_dir` and write the CSVs, figures, table and page into `out`.
pub fn run(fmu_dir: &Path, out: &Path) -> Result<(), String> {
    run_vehicle(fmu_dir, out, None)
}

/// [`run`] with a vehicle of `vehicle build` (its file, FMU or build
/// directory) in place of Quadrotor.fmu and its tuned autopilot in place of
/// Autopilot.fmu's defaults (`--vehicle`).
pub fn run_vehicle(fmu_dir: &Path, out: &Path, vehicle: Option<&Path>) -> Result<(), String> {
    let started = Instant::now();
    let fmu_dir = crate::fmu_dir_with(fmu_dir, &["Quadrotor", "Autopilot"])?;
    crate::create_dir(out)?;
    let mut base = evaluation()?;
    let mut frame = crate::replay::Frame::default();
    if let Some(v) = vehicle {
        let built = crate::vehicle_use::locate(v, &fmu_dir)?;
        frame = crate::replay::Frame::of_fmu(&built.plant)?;
        crate::vehicle_use::apply(&mut base, &built)?;
        frame.write_to(out)?;
    } else if out.join(crate::replay::FRAME_FILE).is_file() {
        // a demo of another vehicle wrote here before: the page is the paper's now
        std::fs::remove_file(out.join(crate::replay::FRAME_FILE)).map_err(|e| e.to_string())?;
    }
    let steps = base.steps().map_err(|e| e.to_string())?;
    let bar = indicatif::ProgressBar::new(steps * Variant::ALL.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg:<28} [{bar:40}] {percent:>3}% {elapsed_precise}")
            .map_err(|e| e.to_string())?
            .progress_chars("=> "),
    );
    let mut runs = Vec::new();
    for (i, v) in Variant::ALL.iter().enumerate() {
        bar.set_message(v.stem());
        let scenario = v.apply(&base)?;
        let offset = i as u64 * steps;
        let sim = Simulation::new(&scenario, &fmu_dir).map_err(|e| format!("{}: {e}", v.stem()))?;
        let t = Instant::now();
        let rec = sim
            .run(|k, _| {
                if k % 500 == 0 {
                    bar.set_position(offset + k)
                }
            })
            .map_err(|e| format!("{}: {e}", v.stem()))?;
        let wall = t.elapsed().as_secs_f64();
        rec.write_csv(&out.join(format!("{}.csv", v.stem())), Simulation::csv_every(&scenario))
            .map_err(|e| e.to_string())?;
        let m = Metrics::of(&rec)?;
        runs.push((*v, rec, m, wall));
    }
    bar.finish_and_clear();
    let recs: Vec<(&str, &Recording)> = runs
        .iter()
        .filter(|(v, ..)| v.rotor_model == 2)
        .map(|(v, r, ..)| (v.label(), r))
        .collect();
    let figures = draw_figures(out, &recs)?;
    let table = table(
        &runs
            .iter()
            .map(|(v, _, m, wall)| (*v, *m, *wall, steps))
            .collect::<Vec<_>>(),
    );
    std::fs::write(out.join("table.md"), &table).map_err(|e| e.to_string())?;
    std::fs::write(
        out.join("table.json"),
        table_json(&runs.iter().map(|(v, _, m, _)| (*v, *m)).collect::<Vec<_>>()),
    )
    .map_err(|e| e.to_string())?;
    let loadmap = |enhanced: bool| {
        runs.iter()
            .find(|(v, ..)| v.is(enhanced, false, 2))
            .map(|(_, r, ..)| r)
            .ok_or("the demo flew no load-map flight")
    };
    let page_bytes = crate::replay::write_page(
        &out.join("replay.html"),
        &frame,
        loadmap(false)?,
        loadmap(true)?,
        &crate::replay::table_html(
            &runs.iter().map(|(v, _, m, _)| (*v, *m)).collect::<Vec<_>>(),
            crate::replay::DEMO_METRICS_NOTE,
        ),
    )?;
    println!("{table}");
    println!(
        "wrote {} CSVs, {} figures, table.md, table.json and replay.html ({:.0} kB) to {} in {:.1} s",
        runs.len(),
        figures.len(),
        page_bytes as f64 / 1e3,
        out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The table of the demo (Markdown).
pub(crate) fn table(runs: &[(Variant, Metrics, f64, u64)]) -> String {
    let find = |enhanced: bool, coupled: bool| {
        runs.iter()
            .find(|(v, ..)| v.is(enhanced, coupled, 2))
            .map(|(_, m, ..)| *m)
    };
    let mut s = String::new();
    s.push_str(
        "## Evaluation manoeuvre (docs/ARCHITECTURE.md §6): 45°/45° roll and pitch, altitude and azimuth held\n\n",
    );
    s.push_str(
        "Load-map rotors (rotor_model = 2), 1 ms communication step, through Quadrotor.fmu and Autopilot.fmu; \
         the same gains in every column.\n\n",
    );
    s.push_str(
        "| | basic | enhanced | enhanced + coupling | enhanced / basic | (enhanced + coupling) / basic |\n\
         |---|---:|---:|---:|---:|---:|\n",
    );
    if let (Some(b), Some(e), Some(c)) = (find(false, false), find(true, false), find(true, true)) {
        let ratio = |x: f64, b: f64| if b != 0.0 { x / b } else { f64::NAN };
        let deg = 180.0 / std::f64::consts::PI;
        let rows: [crate::replay::TableRow; 4] = [
            ("peak horizontal speed", "m/s", |m| m.peak_speed, 1.0),
            ("peak inclination", "deg", |m| m.peak_inclination, deg),
            ("ISE altitude ∫(h − h_hold)² dt", "m²·s", |m| m.ise_altitude, 1.0),
            ("ISE azimuth ∫(ψ − ψ_ref)² dt", "rad²·s", |m| m.ise_azimuth, 1.0),
        ];
        for (name, unit, value, scale) in rows {
            let (b, e, c) = (value(&b), value(&e), value(&c));
            s.push_str(&format!(
                "| {name} [{unit}] | {:.4} | {:.4} | {:.4} | {:.3} | {:.4} |\n",
                b * scale,
                e * scale,
                c * scale,
                ratio(e, b),
                ratio(c, b)
            ));
        }
    }
    s.push_str(
        "\nPaper (section 3, Table 1): \"Integral Square Errors (ISE) are much lower for enhancement \
         controllers\"; the vehicle \"accelerated to 19 m/s of horizontal velocity at inclination angle of 60°\".\n\n",
    );
    s.push_str("### Rotor model: load map vs quadratic (T = k_T Ω²)\n\n");
    s.push_str("| autopilot | rotors | peak speed [m/s] | altitude loss [m] | ISE altitude [m²·s] |\n|---|---|---:|---:|---:|\n");
    for (v, m, ..) in runs {
        s.push_str(&format!(
            "| {} | {} | {:.3} | {:.3} | {:.4} |\n",
            v.label(),
            v.rotors(),
            m.peak_speed,
            m.altitude_loss,
            m.ise_altitude
        ));
    }
    s.push_str(
        "\nPaper: 19 m/s peak. Its case for the comprehensive rotor model is that thrust depends strongly on \
         inflow: at 60° inclination the rotors see a large axial inflow, which the quadratic model ignores.\n\n",
    );
    s.push_str("| run | wall time [s] | per communication step [µs] |\n|---|---:|---:|\n");
    for (v, _, wall, steps) in runs {
        s.push_str(&format!(
            "| {} | {:.2} | {:.2} |\n",
            v.stem(),
            wall,
            wall / *steps as f64 * 1e6
        ));
    }
    s
}

/// The table as JSON, for the test that re-flies it through fmpy.
pub(crate) fn table_json(runs: &[(Variant, Metrics)]) -> String {
    let runs: Vec<serde_json::Value> = runs
        .iter()
        .map(|(v, m)| {
            serde_json::json!({
                "name": v.stem(),
                "enhanced": v.enhanced,
                "enhanced_velocity": v.coupled,
                "rotor_model": v.rotor_model,
                "peak_speed": m.peak_speed,
                "peak_inclination": m.peak_inclination,
                "ise_altitude": m.ise_altitude,
                "ise_azimuth": m.ise_azimuth,
                "altitude_loss": m.altitude_loss,
            })
        })
        .collect();
    let mut s =
        serde_json::to_string_pretty(&serde_json::json!({ "runs": runs })).expect("numbers and strings serialize");
    s.push('\n');
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use cosim::ise_trapezoid;

    fn recording(scale: f64) -> Recording {
        let names = [
            "plant.phi",
            "plant.theta",
            "plant.psi",
            "plant.inclination",
            "plant.altitude",
            "plant.v_n",
            "plant.v_e",
            "autopilot.psi_ref",
        ];
        let time: Vec<f64> = (0..=400).map(|k| k as f64 * 0.1).collect();
        let rows = time
            .iter()
            .map(|&t| {
                let a = scale * (t / 6.0).sin();
                vec![a, a, 0.01 * a, 1.2 * a.abs(), 50.0 - a, 10.0 * a, 5.0 * a, 0.0]
            })
            .collect();
        Recording::from_rows(names.iter().map(|s| s.to_string()).collect(), time, rows)
    }

    /// Every figure renders with the embedded font (no system font) into a
    /// PNG of the stated size that is not blank.
    #[test]
    fn figures_render_without_system_fonts() {
        let dir = tempfile::tempdir().unwrap();
        let dir = std::env::var_os("DEMO_FIGURE_DIR").map_or(dir.path().to_path_buf(), std::path::PathBuf::from);
        let dir = dir.as_path();
        let (a, b) = (recording(0.7), recording(0.5));
        let files = draw_figures(dir, &[("basic", &a), ("enhanced", &b)]).unwrap();
        assert_eq!(files.len(), 6);
        for f in files {
            let bytes = std::fs::read(&f).unwrap();
            assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{}", f.display());
            // IHDR: width and height, big-endian, at bytes 16..24
            assert_eq!(u32::from_be_bytes(bytes[16..20].try_into().unwrap()), 1000);
            assert_eq!(u32::from_be_bytes(bytes[20..24].try_into().unwrap()), 560);
            // a white 1000 × 560 PNG compresses to ~2 kB; curves, ticks and
            // text make it far larger
            assert!(
                bytes.len() > 20_000,
                "{}: {} bytes, nothing drawn?",
                f.display(),
                bytes.len()
            );
        }
    }

    #[test]
    fn metrics_of_a_recording() {
        let r = recording(0.7);
        let m = Metrics::of(&r).unwrap();
        // peak of √((10a)² + (5a)²) = √125 · 0.7 (a reaches 0.7 at t = 3π ≈ 9.42 s,
        // sampled at 0.1 s: within 1e-4 relative of the peak)
        assert!((m.peak_speed - 125f64.sqrt() * 0.7).abs() < 1e-3, "{m:?}");
        assert!((m.altitude_loss - 0.7).abs() < 1e-3);
        // ∫ a² dt over 40 s by the trapezoid rule, as metrics.rs computes it
        let e: Vec<f64> = r.time.iter().map(|t| 0.7 * (t / 6.0).sin()).collect();
        // (h − h0) = (50 − a) − 50 carries 50's rounding (~7e-15 m) into
        // every sample: relative 1e-12 is that, with margin
        let ise = ise_trapezoid(&r.time, &e);
        assert!(
            (m.ise_altitude - ise).abs() <= 1e-12 * ise,
            "{} vs {ise}",
            m.ise_altitude
        );
        let runs: Vec<_> = Variant::ALL[..3].iter().map(|v| (*v, m, 1.0, 40_000)).collect();
        let text = table(&runs);
        assert!(
            text.contains("| peak horizontal speed [m/s] | 7.8262 | 7.8262 | 7.8262 | 1.000 | 1.0000 |"),
            "{text}"
        );
    }

    #[test]
    fn variants_override_the_scenario() {
        let base = evaluation().unwrap();
        let s = Variant::new(true, false, 1).apply(&base).unwrap();
        let ap = s.fmus.iter().find(|f| f.instance == "autopilot").unwrap();
        assert_eq!(ap.start["enhanced_altitude"], toml::Value::Boolean(true));
        assert_eq!(ap.start["enhanced_azimuth"], toml::Value::Boolean(true));
        assert_eq!(ap.start["enhanced_velocity"], toml::Value::Boolean(false));
        let plant = s.fmus.iter().find(|f| f.instance == "plant").unwrap();
        assert_eq!(plant.start["rotor_model"], toml::Value::Integer(1));
        assert_eq!(s.name, "evaluation_enhanced_quadratic");
        let c = Variant::ALL[2].apply(&base).unwrap();
        let ap = c.fmus.iter().find(|f| f.instance == "autopilot").unwrap();
        for switch in ["enhanced_altitude", "enhanced_azimuth", "enhanced_velocity"] {
            assert_eq!(ap.start[switch], toml::Value::Boolean(true), "{switch}");
        }
        assert_eq!(c.name, "evaluation_coupled_loadmap");
    }
}
