//! `quadrotor-fmu sweep SWEEP.toml`: a grid or a seeded Monte Carlo of a
//! scenario through the packaged FMUs on all cores (`cosim::sweep`).
//!
//! Writes into `--out` (default `target/sweep/`):
//! * `<name>.csv`: one row per run (`cosim::sweep::csv`), in run order;
//!   with `--runs a..b` only those runs, as `<name>.runs_a_b.csv` (the data
//!   lines of slices concatenated in order are those of the whole sweep);
//!   `--csv FILE` names the file instead, `--csv -` writes the CSV to
//!   stdout (what a distributed worker reads, `examples/dask_sweep.py`);
//! * `<name>.summary.json`: count, mean, std, min, percentiles, max per
//!   metric over the runs that flew (also printed);
//! * `<name>_<metric>.png`: a histogram of `--histogram` (default ise_h)
//!   over the runs that flew, for a whole sweep (not a slice).
//!
//! `--count` prints the number of runs of the whole sweep and exits.
//!
//! The FMUs are not built here: `--fmu-dir` names them (in a clone,
//! `cargo xtask package` writes them to `target/fmu`; the command says so
//! when one is missing). A progress bar goes to stderr when
//! it is a terminal and `--quiet` is not given.

use std::io::{IsTerminal, Write};
use std::ops::Range;
use std::path::{Path, PathBuf};
use std::time::Instant;

use cosim::load_fmus;
use cosim::sweep::{self, Summary, Sweep, SweepFile, METRICS};
use cosim::Scenario;

/// Arguments of `quadrotor-fmu sweep`.
#[derive(clap::Args, Debug, Clone)]
pub struct SweepArgs {
    /// The sweep file (TOML), e.g. examples/sweeps/monte_carlo_mass_gains.toml.
    pub(crate) file: PathBuf,
    /// Where the scenario's FMUs are.
    #[arg(long, default_value = crate::DEFAULT_FMU_DIR)]
    pub(crate) fmu_dir: PathBuf,
    /// Threads [default: the number of cores].
    #[arg(long)]
    pub(crate) jobs: Option<usize>,
    /// Fly only runs a..b (0-based, b excluded), e.g. for one worker of a cluster.
    #[arg(long)]
    pub(crate) runs: Option<String>,
    /// Override the scenario's duration, in seconds (e.g. short test sweeps).
    #[arg(long)]
    pub(crate) duration: Option<f64>,
    /// Output directory.
    #[arg(long, default_value = "target/sweep")]
    pub(crate) out: PathBuf,
    /// The CSV file [default: OUT/NAME.csv, NAME the sweep's]; `-` writes it to stdout.
    #[arg(long)]
    pub(crate) csv: Option<PathBuf>,
    /// The metric of the histogram figure (a CSV column: ise_h, ise_psi, ise_v, ...).
    #[arg(long, default_value = "ise_h")]
    pub(crate) histogram: String,
    /// No progress bar and no summary table.
    #[arg(long)]
    pub(crate) quiet: bool,
    /// Print the number of runs of the whole sweep and exit (for a distributed driver).
    #[arg(long)]
    pub(crate) count: bool,
    /// Fly a vehicle of `vehicle build` in place of Quadrotor.fmu (and its tuned autopilot in
    /// place of Autopilot.fmu): its vehicle file, its FMU or the directory the build wrote.
    #[arg(long)]
    pub(crate) vehicle: Option<PathBuf>,
}

/// Parse `a..b` into a range within 0..total.
pub(crate) fn parse_runs(text: &str, total: u64) -> Result<Range<u64>, String> {
    let bad = || format!("--runs {text}: expected a..b with 0 ≤ a ≤ b ≤ {total} (the sweep's runs)");
    let (a, b) = text.split_once("..").ok_or_else(bad)?;
    let a: u64 = if a.is_empty() {
        0
    } else {
        a.trim().parse().map_err(|_| bad())?
    };
    let b: u64 = if b.is_empty() {
        total
    } else {
        b.trim().parse().map_err(|_| bad())?
    };
    if a > b || b > total {
        return Err(bad());
    }
    Ok(a..b)
}

/// `quadrotor-fmu sweep`.
pub fn sweep(args: SweepArgs) -> Result<(), String> {
    let fmu_dir = crate::absolute(&args.fmu_dir);
    let file = SweepFile::load(crate::absolute(&args.file)).map_err(|e| e.to_string())?;
    let mut base = Scenario::load(file.scenario_path()).map_err(|e| e.to_string())?;
    if let Some(v) = &args.vehicle {
        crate::vehicle_use::apply(&mut base, &crate::vehicle_use::locate(v, &fmu_dir)?)?;
    }
    for entry in &base.fmus {
        let f = cosim::fmu_file(entry, &fmu_dir);
        if !f.is_file() {
            return Err(format!(
                "{} is missing: give the directory of the packaged FMUs with --fmu-dir (in a clone, `cargo xtask package` writes them to target/fmu)",
                f.display()
            ));
        }
    }
    let fmus = load_fmus(&base, &fmu_dir).map_err(|e| e.to_string())?;
    let plan = Sweep::plan(&file, &base, &fmus, &fmu_dir, args.duration).map_err(|e| e.to_string())?;
    if args.count {
        println!("{}", plan.runs);
        return Ok(());
    }
    let runs = match &args.runs {
        Some(text) => parse_runs(text, plan.runs)?,
        None => 0..plan.runs,
    };
    let whole = runs == (0..plan.runs);
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .max(1);
    let out = crate::absolute(&args.out);
    let to_stdout = args.csv.as_deref() == Some(Path::new("-"));

    let show_bar = !args.quiet && std::io::stderr().is_terminal();
    let bar = if show_bar {
        let b = indicatif::ProgressBar::new(runs.end - runs.start);
        b.set_style(
            indicatif::ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} runs {elapsed_precise} (eta {eta})")
                .map_err(|e| e.to_string())?
                .progress_chars("=> "),
        );
        b.set_message(plan.name.clone());
        b
    } else {
        indicatif::ProgressBar::hidden()
    };
    let started = Instant::now();
    let rows = plan.fly_all(runs.clone(), jobs, &fmus, &fmu_dir, &|| bar.inc(1));
    bar.finish_and_clear();
    let wall = started.elapsed().as_secs_f64();

    let text = sweep::csv(&plan, &rows);
    let summary = sweep::summarize(&rows);
    if to_stdout {
        std::io::stdout()
            .write_all(text.as_bytes())
            .map_err(|e| e.to_string())?;
    } else {
        std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
        let csv_path = match &args.csv {
            Some(p) => crate::absolute(p),
            None if whole => out.join(format!("{}.csv", plan.name)),
            None => out.join(format!("{}.runs_{}_{}.csv", plan.name, runs.start, runs.end)),
        };
        std::fs::write(&csv_path, &text).map_err(|e| format!("{}: {e}", csv_path.display()))?;
        let stem = if whole {
            plan.name.clone()
        } else {
            format!("{}.runs_{}_{}", plan.name, runs.start, runs.end)
        };
        let json_path = out.join(format!("{stem}.summary.json"));
        std::fs::write(&json_path, summary_json(&plan, &runs, &summary))
            .map_err(|e| format!("{}: {e}", json_path.display()))?;
        let mut written = vec![csv_path, json_path];
        if whole && summary.ok > 0 {
            let png = out.join(format!("{}_{}.png", plan.name, args.histogram));
            histogram(&png, &plan, &rows, &args.histogram)?;
            written.push(png);
        }
        if !args.quiet {
            for w in &written {
                eprintln!("sweep: wrote {}", w.display());
            }
        }
    }
    if !args.quiet {
        let mut report = std::io::stderr();
        let _ = write!(report, "{}", summary.table());
        let _ = writeln!(
            report,
            "{} runs in {wall:.1} s on {jobs} thread(s): {:.3} s per run, {:.2} runs/s",
            rows.len(),
            wall / rows.len().max(1) as f64,
            rows.len() as f64 / wall.max(1e-9)
        );
    }
    Ok(())
}

/// The summary as JSON (NaN as null): a function of the rows alone (no
/// times), so the same seed gives the same file.
pub(crate) fn summary_json(plan: &Sweep, runs: &Range<u64>, s: &Summary) -> String {
    let num = |x: f64| {
        if x.is_finite() {
            serde_json::json!(x)
        } else {
            serde_json::Value::Null
        }
    };
    let metrics: serde_json::Map<String, serde_json::Value> = s
        .metrics
        .iter()
        .map(|m| {
            let mut o = serde_json::Map::new();
            o.insert("unit".into(), serde_json::json!(m.unit));
            o.insert("count".into(), serde_json::json!(m.count));
            o.insert("mean".into(), num(m.mean));
            o.insert("std".into(), num(m.std));
            o.insert("min".into(), num(m.min));
            for (p, v) in m.percentiles {
                o.insert(format!("p{p}"), num(v));
            }
            o.insert("max".into(), num(m.max));
            (m.metric.to_string(), serde_json::Value::Object(o))
        })
        .collect();
    let design = match plan.design {
        sweep::Design::Grid => serde_json::json!({"kind": "grid"}),
        sweep::Design::MonteCarlo { seed } => serde_json::json!({"kind": "monte_carlo", "seed": seed}),
    };
    let v = serde_json::json!({
        "sweep": plan.name,
        "scenario": plan.base.name,
        "duration_s": plan.base.duration,
        "design": design,
        "runs_in_sweep": plan.runs,
        "runs": [runs.start, runs.end],
        "ok": s.ok,
        "failed": s.failed,
        "metrics": metrics,
    });
    serde_json::to_string_pretty(&v).expect("JSON of numbers and strings") + "\n"
}

/// A histogram (PNG, 1000 × 560) of `metric` over the runs that flew.
pub(crate) fn histogram(path: &Path, plan: &Sweep, rows: &[sweep::RunRow], metric: &str) -> Result<(), String> {
    use plotters::prelude::*;
    let (_, unit, get) = METRICS.iter().find(|(n, _, _)| *n == metric).ok_or_else(|| {
        format!(
            "--histogram {metric}: not a metric ({})",
            METRICS.iter().map(|m| m.0).collect::<Vec<_>>().join(", ")
        )
    })?;
    let x: Vec<f64> = rows
        .iter()
        .filter_map(|r| r.outcome.as_ref().ok().map(get))
        .filter(|x| x.is_finite())
        .collect();
    if x.is_empty() {
        return Err(format!("{metric}: no finite value to draw"));
    }
    crate::figures::register_font()?;
    let (lo, hi) = x
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    // √n bins (10 to 60): the usual square-root choice
    let bins = ((x.len() as f64).sqrt().round() as usize).clamp(10, 60);
    let width = if hi > lo {
        (hi - lo) / bins as f64
    } else {
        lo.abs().max(1.0) * 1e-3
    };
    let mut counts = vec![0u32; bins];
    for v in &x {
        counts[(((v - lo) / width) as usize).min(bins - 1)] += 1;
    }
    let top = *counts.iter().max().expect("bins") as f64;
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let root = BitMapBackend::new(path, (1000, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let title = format!(
        "{}: {metric} over {} runs ({} failed)",
        plan.name,
        x.len(),
        rows.len() - x.len()
    );
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(14)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(lo..(lo + width * bins as f64), 0.0..top * 1.08)
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc(format!("{metric} [{unit}]"))
        .y_desc("runs")
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(|e| err(&e))?;
    let fill = RGBColor(20, 80, 200);
    chart
        .draw_series(counts.iter().enumerate().map(|(i, &c)| {
            let x0 = lo + width * i as f64;
            Rectangle::new([(x0, 0.0), (x0 + width, c as f64)], fill.mix(0.7).filled())
        }))
        .map_err(|e| err(&e))?;
    chart
        .draw_series(counts.iter().enumerate().map(|(i, &c)| {
            let x0 = lo + width * i as f64;
            Rectangle::new([(x0, 0.0), (x0 + width, c as f64)], WHITE.stroke_width(1))
        }))
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use cosim::sweep::{Design, Law, Parameter, RunRow};
    use cosim::FlightMetrics;

    fn rows_and_plan() -> (Sweep, Vec<RunRow>) {
        let base = Scenario::parse(
            "name = \"s\"\nduration = 1.0\nstep = 0.001\n[[fmu]]\ninstance = \"plant\"\nfile = \"Quadrotor.fmu\"\n",
            Path::new("s.toml"),
        )
        .unwrap();
        let plan = Sweep {
            name: "t".into(),
            base,
            parameters: vec![Parameter {
                at: cosim::Endpoint::parse("plant.mass").unwrap(),
                law: Law::Uniform { lo: 1.0, hi: 2.0 },
            }],
            design: Design::MonteCarlo { seed: 3 },
            runs: 101,
        };
        let m = |x: f64| FlightMetrics {
            ise_altitude: x,
            ise_azimuth: 2.0 * x,
            ise_climb_rate: None,
            max_altitude_error: 0.0,
            altitude_loss: 0.0,
            peak_speed: 1.0,
            peak_inclination: 0.5,
        };
        let mut rows: Vec<RunRow> = (0..100)
            .map(|i| RunRow {
                run: i,
                values: vec![toml::Value::Float(1.0 + i as f64 / 100.0)],
                outcome: Ok(m(i as f64)),
            })
            .collect();
        rows.push(RunRow {
            run: 100,
            values: vec![toml::Value::Float(-1.0)],
            outcome: Err("refused".into()),
        });
        (plan, rows)
    }

    #[test]
    fn the_summary_json_holds_the_statistics_and_no_nan() {
        let (plan, rows) = rows_and_plan();
        let s = sweep::summarize(&rows);
        let v: serde_json::Value = serde_json::from_str(&summary_json(&plan, &(0..101), &s)).unwrap();
        assert_eq!(v["ok"], 100);
        assert_eq!(v["failed"], 1);
        assert_eq!(v["design"]["seed"], 3);
        let h = &v["metrics"]["ise_h"];
        // the values 0..=99: mean 49.5, median 49.5, p95 = 94.05 (type 7:
        // 99 · 0.95 = 94.05), sample std √(100·101/12) = 29.01
        assert_eq!(h["mean"], 49.5);
        assert_eq!(h["p50"], 49.5);
        assert!((h["p95"].as_f64().unwrap() - 94.05).abs() < 1e-9);
        assert!((h["std"].as_f64().unwrap() - (100.0f64 * 101.0 / 12.0).sqrt()).abs() < 1e-9);
        assert_eq!((h["min"].clone(), h["max"].clone()), (0.0.into(), 99.0.into()));
        // ISE_v was not recorded: no values, null statistics (not NaN, which
        // is not JSON)
        assert_eq!(v["metrics"]["ise_v"]["count"], 0);
        assert!(v["metrics"]["ise_v"]["mean"].is_null());
    }

    #[test]
    fn the_histogram_is_drawn() {
        let (plan, rows) = rows_and_plan();
        let dir = tempfile::tempdir().unwrap();
        let png = dir.path().join("h.png");
        histogram(&png, &plan, &rows, "ise_h").unwrap();
        let bytes = std::fs::read(&png).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        // a blank 1000 × 560 PNG is ~2 kB: bars, ticks and text make it larger
        assert!(bytes.len() > 10_000, "{} bytes", bytes.len());
        assert!(histogram(&png, &plan, &rows, "ise_x")
            .unwrap_err()
            .contains("not a metric"));
    }

    #[test]
    fn run_ranges_parse_within_the_sweep() {
        assert_eq!(parse_runs("2..5", 10).unwrap(), 2..5);
        assert_eq!(parse_runs("..5", 10).unwrap(), 0..5);
        assert_eq!(parse_runs("7..", 10).unwrap(), 7..10);
        assert_eq!(parse_runs("3..3", 10).unwrap(), 3..3);
        for bad in ["5..2", "0..11", "a..b", "5"] {
            assert!(parse_runs(bad, 10).is_err(), "{bad}");
        }
    }
}
