//! `quadrotor-fmu replay`: the evaluation flight as one self-contained HTML
//! page, `target/demo/replay.html`.
//!
//! The page shows the basic and the enhanced autopilot (load-map rotors)
//! side by side in two 3-D views — the flown vehicle's frame ("x" or "+",
//! its arm length and rotor radius: `Frame`) with its four rotor disks
//! at the recorded attitude and position, its path, a ground grid — with a
//! time slider and play/pause that move both, the paper's Figs. 15–20 as
//! interactive plots (hover readout, a cursor at the slider's time, a click
//! sets the time) and the demo's table of figures of merit.
//!
//! Everything is inline: the script (`replay/replay.js`), the style sheet
//! (`replay/replay.css`) and the template (`replay/replay.html`) are
//! compiled in with `include_str!`, the recordings are embedded as JSON in
//! `<script type="application/json" id="replay-data">`, decimated to one
//! row per `SPACING` (20 ms). The page loads nothing: it opens from
//! `file://` with no network. The same recordings give a byte-identical page
//! (no time stamps, no paths, fixed decimals).
//!
//! `quadrotor-fmu demo` writes the page from its recordings after the
//! figures; `quadrotor-fmu replay [--from DIR] [--out FILE]` writes it from the
//! demo's CSVs (`evaluation_{basic,enhanced}_loadmap.csv` in DIR), so a test
//! need not fly the demo. The embedded JSON (units as in the CSVs):
//!
//! ```json
//! { "spacing": 0.02,                          // s between rows
//!   "vehicle": { "arm_length": 0.3, "rotor_radius": 0.1905 },   // m; "layout": 2 for "+"
//!   "flights": [ { "name": "basic", "label": "Basic autopilot", "source": "evaluation_basic_loadmap.csv",
//!                  "columns": { "t": [...], "x": [...], ... } }, ... ] }
//! ```
//!
//! Columns: see `COLUMNS`. Frames: NED world (x north, y east, altitude
//! h = −z up), ZYX Euler angles of the FRD body frame (docs/ARCHITECTURE.md
//! §1.2).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use cosim::Recording;

use crate::demo::{Metrics, Variant};

/// Time between the rows embedded in the page \[s\].
pub(crate) const SPACING: f64 = 0.02;

/// Tip radius of the rotor disks drawn \[m\]: the 15-inch propellers of the
/// plant (`rotor_aero::paper_15x4`, R = 0.1905 m).
pub(crate) const ROTOR_RADIUS: f64 = 0.1905;

/// The frame drawn: the flown plant's rotor geometry (docs/ARCHITECTURE.md
/// §1.3). The default is the paper's vehicle; a vehicle's FMU gives its own
/// ([`Frame::of_fmu`]), and `demo` writes it beside its CSVs
/// (`vehicle.json`, [`FRAME_FILE`]) for `replay --from`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Frame {
    /// Hub distance from the centre of mass \[m\] (`arm_length`).
    pub(crate) arm_length: f64,
    /// Rotor tip radius \[m\] (`rotor_radius`).
    pub(crate) rotor_radius: f64,
    /// Rotor layout (`layout`): 1 "x" (rotor 1 front-right), 2 "+" (rotor 1
    /// front).
    pub(crate) layout: i32,
}

/// The file in a demo's output directory that holds the [`Frame`] it flew.
pub(crate) const FRAME_FILE: &str = "vehicle.json";

impl Default for Frame {
    fn default() -> Frame {
        Frame {
            arm_length: quadrotor_plant::RotorLoadInputs::default().arm_length,
            rotor_radius: ROTOR_RADIUS,
            layout: conventions::Layout::X.code(),
        }
    }
}

impl Frame {
    /// The start values of `arm_length`, `rotor_radius` and `layout` in the
    /// modelDescription of the plant FMU `fmu` (a vehicle's, as `vehicle
    /// build` writes them).
    pub(crate) fn of_fmu(fmu: &Path) -> Result<Frame, String> {
        let archive = cosim::FmuArchive::open(fmu).map_err(|e| e.to_string())?;
        let layout: i32 = crate::start_value(&archive, "layout")?;
        conventions::Layout::from_code(layout).map_err(|e| format!("{}: layout: {e}", fmu.display()))?;
        Ok(Frame {
            arm_length: crate::start_value(&archive, "arm_length")?,
            rotor_radius: crate::start_value(&archive, "rotor_radius")?,
            layout,
        })
    }

    /// The frame a demo wrote into `dir` ([`FRAME_FILE`]); the paper's
    /// where there is none (a demo of the default plant).
    pub(crate) fn read_from(dir: &Path) -> Result<Frame, String> {
        let path = dir.join(FRAME_FILE);
        if !path.is_file() {
            return Ok(Frame::default());
        }
        let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Write the frame into `dir` ([`FRAME_FILE`]).
    pub(crate) fn write_to(&self, dir: &Path) -> Result<(), String> {
        let path = dir.join(FRAME_FILE);
        let mut text = serde_json::to_string_pretty(self).expect("numbers serialize");
        text.push('\n');
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))
    }
}

const TEMPLATE: &str = include_str!("replay/replay.html");
const SCRIPT: &str = include_str!("replay/replay.js");
const STYLE: &str = include_str!("replay/replay.css");

/// One embedded column: its key in the page's JSON, the recording's column
/// and the decimals kept.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Column {
    /// Key in `flights[i].columns`.
    pub(crate) key: &'static str,
    /// The recording's column (`instance.variable`); `time` for the time.
    pub(crate) source: &'static str,
    /// Decimal places written (0.001 m, 10⁻⁵ rad ≈ 0.0006°, 0.001 m/s, 0.1 rad/s).
    pub(crate) decimals: usize,
}

const fn col(key: &'static str, source: &'static str, decimals: usize) -> Column {
    Column { key, source, decimals }
}

/// The columns embedded, in order: time t \[s\]; position x north, y east,
/// altitude h (up) \[m\]; roll φ, pitch θ, yaw ψ, inclination γ \[rad\];
/// velocity v_n, v_e, v_d (NED) \[m/s\]; rotor speeds w1…w4 \[rad/s\]
/// (docs/ARCHITECTURE.md §1.3 numbering); the autopilot's references φ_ref,
/// θ_ref, ψ_ref \[rad\] and its altitude hold h_hold \[m\].
pub(crate) const COLUMNS: [Column; 19] = [
    col("t", "time", 3),
    col("x", "plant.x", 3),
    col("y", "plant.y", 3),
    col("h", "plant.altitude", 3),
    col("phi", "plant.phi", 5),
    col("theta", "plant.theta", 5),
    col("psi", "plant.psi", 5),
    col("gamma", "plant.inclination", 5),
    col("vn", "plant.v_n", 3),
    col("ve", "plant.v_e", 3),
    col("vd", "plant.v_d", 3),
    col("w1", "plant.omega_1", 1),
    col("w2", "plant.omega_2", 1),
    col("w3", "plant.omega_3", 1),
    col("w4", "plant.omega_4", 1),
    col("phi_ref", "autopilot.phi_ref", 5),
    col("theta_ref", "autopilot.theta_ref", 5),
    col("psi_ref", "autopilot.psi_ref", 5),
    col("h_hold", "autopilot.altitude_hold", 3),
];

/// One flight shown on the page.
pub(crate) struct Flight<'a> {
    /// Short name ("basic", "enhanced"): `window.replay.vehicles[i].name`.
    pub(crate) name: &'a str,
    /// Label of its view and legend entries.
    pub(crate) label: &'a str,
    /// Where the data came from, shown on the page (a file name, no path).
    pub(crate) source: &'a str,
    /// The recording: at least the columns of [`COLUMNS`].
    pub(crate) recording: &'a Recording,
}

/// The indices of the rows kept at one per `spacing` \[s\]: the first row,
/// then each row at least `spacing` after the last one kept, and the last
/// row always (so the page ends where the flight ends).
pub(crate) fn decimate(time: &[f64], spacing: f64) -> Vec<usize> {
    let mut kept: Vec<usize> = Vec::new();
    for (k, &t) in time.iter().enumerate() {
        // 1e-6 relative: two 0.01 s rows may be 0.019999999999999997 s apart
        let due = match kept.last() {
            None => true,
            Some(&j) => t - time[j] >= spacing * (1.0 - 1e-6),
        };
        if due {
            kept.push(k);
        }
    }
    if let (Some(&j), Some(last)) = (kept.last(), time.len().checked_sub(1)) {
        if j != last {
            kept.push(last);
        }
    }
    kept
}

/// `x` with `decimals` places, trailing zeros dropped, −0 as 0, non-finite
/// as `null` (a gap in the plots).
fn number(out: &mut String, x: f64, decimals: usize) {
    if !x.is_finite() {
        out.push_str("null");
        return;
    }
    let mut s = format!("{x:.decimals$}");
    if s.contains('.') {
        let trimmed = s.trim_end_matches('0').trim_end_matches('.').len();
        s.truncate(trimmed);
    }
    if s == "-0" {
        s = "0".into();
    }
    out.push_str(&s);
}

fn json_string(s: &str) -> String {
    serde_json::to_string(s).expect("a string serializes")
}

/// The page's data (JSON, see the module docs): every flight's [`COLUMNS`]
/// at the rows [`decimate`] keeps.
pub(crate) fn data_json(flights: &[Flight], frame: &Frame, spacing: f64) -> Result<String, String> {
    let mut out = String::new();
    out.push_str("{\"spacing\":");
    number(&mut out, spacing, 6);
    out.push_str(",\"vehicle\":{\"arm_length\":");
    number(&mut out, frame.arm_length, 6);
    out.push_str(",\"rotor_radius\":");
    number(&mut out, frame.rotor_radius, 6);
    if frame.layout != conventions::Layout::X.code() {
        let _ = write!(out, ",\"layout\":{}", frame.layout);
    }
    out.push_str("},\"flights\":[");
    for (i, f) in flights.iter().enumerate() {
        let r = f.recording;
        let rows = decimate(&r.time, spacing);
        if rows.is_empty() {
            return Err(format!("{}: the recording is empty", f.source));
        }
        if i > 0 {
            out.push(',');
        }
        let _ = write!(
            out,
            "{{\"name\":{},\"label\":{},\"source\":{},\"columns\":{{",
            json_string(f.name),
            json_string(f.label),
            json_string(f.source)
        );
        for (c, column) in COLUMNS.iter().enumerate() {
            let values = if column.source == "time" {
                r.time.clone()
            } else {
                r.column(column.source)
                    .ok_or_else(|| format!("{}: no column {}", f.source, column.source))?
            };
            if c > 0 {
                out.push(',');
            }
            let _ = write!(out, "\"{}\":[", column.key);
            for (n, &k) in rows.iter().enumerate() {
                if n > 0 {
                    out.push(',');
                }
                number(&mut out, values[k], column.decimals);
            }
            out.push(']');
        }
        out.push_str("}}");
    }
    out.push_str("]}");
    Ok(out)
}

fn escape_html(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// A row of the table: the metric's name, its unit, its value and the
/// factor to that unit.
pub(crate) type TableRow = (&'static str, &'static str, fn(&Metrics) -> f64, f64);

/// The table of figures of merit (HTML): one row per metric, a column per
/// flight, and enhanced / basic for each rotor model flown with both.
/// `source` says where the metrics came from.
pub(crate) fn table_html(runs: &[(Variant, Metrics)], source: &str) -> String {
    let deg = 1f64.to_degrees();
    let rows: [TableRow; 5] = [
        ("peak horizontal speed", "m/s", |m| m.peak_speed, 1.0),
        ("peak inclination γ", "deg", |m| m.peak_inclination, deg),
        ("ISE altitude ∫(h − h_hold)² dt", "m²·s", |m| m.ise_altitude, 1.0),
        ("ISE azimuth ∫(ψ − ψ_ref)² dt", "rad²·s", |m| m.ise_azimuth, 1.0),
        ("altitude loss h(0) − min h", "m", |m| m.altitude_loss, 1.0),
    ];
    // columns: each run in the order given, then each enhanced run's
    // ratio to the basic run with the same rotors
    let ratios: Vec<(Variant, Metrics, Metrics)> = runs
        .iter()
        .filter(|(v, _)| v.enhanced)
        .filter_map(|(v, m)| {
            let basic = runs.iter().find(|(b, _)| b.is(false, false, v.rotor_model))?;
            Some((*v, basic.1, *m))
        })
        .collect();
    let mut s = String::from("<table id=\"ise-table\">\n<thead><tr><th></th>");
    for (v, _) in runs {
        let _ = write!(
            s,
            "<th data-run=\"{}\">{}<br><small>{} rotors</small></th>",
            v.stem(),
            escape_html(v.label()),
            if v.rotor_model == 1 { "quadratic" } else { "load-map" }
        );
    }
    for (v, ..) in &ratios {
        let _ = write!(
            s,
            "<th>{} / basic<br><small>{} rotors</small></th>",
            escape_html(v.label()),
            if v.rotor_model == 1 { "quadratic" } else { "load-map" }
        );
    }
    s.push_str("</tr></thead>\n<tbody>\n");
    for (name, unit, value, scale) in rows {
        let _ = write!(s, "<tr><th>{} [{}]</th>", escape_html(name), unit);
        for (v, m) in runs {
            let _ = write!(s, "<td data-run=\"{}\">{:.4}</td>", v.stem(), value(m) * scale);
        }
        for (_, b, e) in &ratios {
            let (b, e) = (value(b), value(e));
            let _ = write!(s, "<td>{:.3}</td>", if b != 0.0 { e / b } else { f64::NAN });
        }
        s.push_str("</tr>\n");
    }
    let _ = write!(s, "</tbody>\n</table>\n<p class=\"note\">{}</p>", escape_html(source));
    s
}

/// The whole page: the template with the style, the data, the table and
/// the script in place.
pub(crate) fn page(flights: &[Flight], frame: &Frame, table: &str) -> Result<String, String> {
    // "</" inside a <script> would end it: JSON allows "\/" for "/"
    let data = data_json(flights, frame, SPACING)?.replace("</", "<\\/");
    let sources: Vec<String> = flights.iter().map(|f| escape_html(f.source)).collect();
    let mut html = TEMPLATE.to_string();
    for (placeholder, value) in [
        ("/*REPLAY_CSS*/", STYLE),
        ("/*REPLAY_DATA*/", data.as_str()),
        ("<!--REPLAY_TABLE-->", table),
        ("<!--REPLAY_SOURCES-->", &sources.join(", ")),
        ("/*REPLAY_JS*/", SCRIPT),
    ] {
        if !html.contains(placeholder) {
            return Err(format!("replay.html has no {placeholder}"));
        }
        html = html.replacen(placeholder, value, 1);
    }
    Ok(html)
}

/// Write the page for the basic and the enhanced flight (load-map rotors)
/// to `out`; returns its size in bytes.
pub(crate) fn write_page(
    out: &Path,
    frame: &Frame,
    basic: &Recording,
    enhanced: &Recording,
    table: &str,
) -> Result<usize, String> {
    let flights = [
        Flight {
            name: "basic",
            label: "Basic autopilot",
            source: "evaluation_basic_loadmap.csv",
            recording: basic,
        },
        Flight {
            name: "enhanced",
            label: "Enhanced autopilot",
            source: "evaluation_enhanced_loadmap.csv",
            recording: enhanced,
        },
    ];
    let html = page(&flights, frame, table)?;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(out, &html).map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(html.len())
}

/// The metrics of `table.json` as `cargo xtask demo` wrote it (every 1 ms
/// point), in its order.
fn read_table_json(path: &Path) -> Result<Vec<(Variant, Metrics)>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let runs = v["runs"]
        .as_array()
        .ok_or_else(|| format!("{}: no runs", path.display()))?;
    runs.iter()
        .map(|r| {
            let f = |k: &str| {
                r[k].as_f64()
                    .ok_or_else(|| format!("{}: a run has no number {k}", path.display()))
            };
            let variant = Variant {
                enhanced: r["enhanced"]
                    .as_bool()
                    .ok_or_else(|| format!("{}: a run has no enhanced", path.display()))?,
                // absent from tables written before the coupling was flown
                coupled: r["enhanced_velocity"].as_bool().unwrap_or(false),
                rotor_model: r["rotor_model"]
                    .as_i64()
                    .ok_or_else(|| format!("{}: a run has no rotor_model", path.display()))?,
            };
            Ok((
                variant,
                Metrics {
                    peak_speed: f("peak_speed")?,
                    peak_inclination: f("peak_inclination")?,
                    ise_altitude: f("ise_altitude")?,
                    ise_azimuth: f("ise_azimuth")?,
                    altitude_loss: f("altitude_loss")?,
                },
            ))
        })
        .collect()
}

/// The note under the table when the demo's own metrics are shown.
pub(crate) const DEMO_METRICS_NOTE: &str = "Figures of merit as cargo xtask demo computed them (table.json): \
     trapezoid rule over every 1 ms communication point.";

/// The arguments of `quadrotor-fmu replay`.
#[derive(clap::Args)]
pub struct ReplayArgs {
    /// The directory with evaluation_{basic,enhanced}_loadmap.csv (and the
    /// quadratic ones and table.json, if there), as `demo` writes it.
    #[arg(long, default_value = "target/demo")]
    from: PathBuf,
    /// The page to write [default: FROM/replay.html].
    #[arg(long)]
    out: Option<PathBuf>,
}

/// `quadrotor-fmu replay [--from DIR] [--out FILE]`: the page from the demo's
/// CSVs. The table shows `DIR/table.json` when it exists (the demo's
/// metrics, from every 1 ms point); otherwise the metrics of every
/// `evaluation_*.csv` in DIR, computed from its rows (10 ms apart: the
/// integrals differ from the demo's in the third or fourth digit).
pub fn replay(args: ReplayArgs) -> Result<(), String> {
    let from = args.from;
    let out = args.out.unwrap_or_else(|| from.join("replay.html"));
    let read = |v: Variant| {
        let path = from.join(format!("{}.csv", v.stem()));
        path.is_file()
            .then(|| Recording::read_csv(&path).map_err(|e| e.to_string()))
            .transpose()
    };
    let mut recordings = Vec::new();
    for v in Variant::ALL {
        if let Some(r) = read(v)? {
            recordings.push((v, r));
        }
    }
    let find = |enhanced: bool| {
        recordings
            .iter()
            .find(|(v, _)| v.is(enhanced, false, 2))
            .map(|(_, r)| r)
            .ok_or_else(|| {
                format!(
                    "{} has no evaluation_{}_loadmap.csv (quadrotor-fmu demo writes it)",
                    from.display(),
                    if enhanced { "enhanced" } else { "basic" }
                )
            })
    };
    let (basic, enhanced) = (find(false)?, find(true)?);
    let table_json = from.join("table.json");
    let table = if table_json.is_file() {
        table_html(&read_table_json(&table_json)?, DEMO_METRICS_NOTE)
    } else {
        let runs = recordings
            .iter()
            .map(|(v, r)| Metrics::of(r).map(|m| (*v, m)))
            .collect::<Result<Vec<_>, _>>()?;
        table_html(
            &runs,
            "Figures of merit computed from the CSVs' rows (trapezoid rule over their 10 ms points; \
             the demo integrates every 1 ms point).",
        )
    };
    let bytes = write_page(&out, &Frame::read_from(&from)?, basic, enhanced, &table)?;
    println!("wrote {} ({:.0} kB)", out.display(), bytes as f64 / 1e3);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A flight-like recording every `dt` s over 40 s with every column the
    /// page embeds (`scale` sets the attitude amplitude).
    fn recording(dt: f64, scale: f64) -> Recording {
        let names: Vec<String> = COLUMNS[1..].iter().map(|c| c.source.to_string()).collect();
        let n = (40.0 / dt).round() as usize;
        let time: Vec<f64> = (0..=n).map(|k| k as f64 * dt).collect();
        let rows = time
            .iter()
            .map(|&t| {
                let a = scale * (t / 6.0).sin();
                names
                    .iter()
                    .enumerate()
                    .map(|(j, name)| match name.as_str() {
                        "plant.altitude" | "autopilot.altitude_hold" => 50.0 - a,
                        n if n.starts_with("plant.omega") => 600.0 + 10.0 * a * j as f64,
                        _ => a * (1.0 + 0.1 * j as f64),
                    })
                    .collect()
            })
            .collect();
        Recording::from_rows(names, time, rows)
    }

    fn embedded_json(html: &str) -> serde_json::Value {
        let start = html
            .find("<script type=\"application/json\" id=\"replay-data\">")
            .expect("the data script");
        let rest = &html[start..];
        let open = rest.find('>').unwrap() + 1;
        let close = rest.find("</script>").unwrap();
        serde_json::from_str(&rest[open..close]).expect("the embedded data are JSON")
    }

    #[test]
    fn decimation_keeps_the_first_and_the_last_row() {
        let t: Vec<f64> = (0..=4000).map(|k| k as f64 * 0.01).collect();
        let kept = decimate(&t, 0.02);
        assert_eq!(kept.len(), 2001);
        assert_eq!(kept.first(), Some(&0));
        assert_eq!(kept.last(), Some(&4000));
        assert!(kept.windows(2).all(|w| w[1] - w[0] == 2), "every second 10 ms row");
        // a length that is not a multiple: the last row is still kept
        let t: Vec<f64> = (0..=4001).map(|k| k as f64 * 0.01).collect();
        let kept = decimate(&t, 0.02);
        assert_eq!(kept.last(), Some(&4001));
        assert_eq!(kept[kept.len() - 2], 4000);
        // 1 ms rows keep the same times as 10 ms rows
        let fine: Vec<f64> = (0..=40_000).map(|k| k as f64 * 0.001).collect();
        let kept_fine: Vec<f64> = decimate(&fine, 0.02).iter().map(|&k| fine[k]).collect();
        let coarse: Vec<f64> = (0..=4000).map(|k| k as f64 * 0.01).collect();
        let kept_coarse: Vec<f64> = decimate(&coarse, 0.02).iter().map(|&k| coarse[k]).collect();
        assert_eq!(kept_fine.len(), kept_coarse.len());
        assert!(kept_fine.iter().zip(&kept_coarse).all(|(a, b)| (a - b).abs() < 1e-9));
        assert!(decimate(&[], 0.02).is_empty());
        assert_eq!(decimate(&[0.0], 0.02), vec![0]);
    }

    #[test]
    fn numbers_are_short_and_deterministic() {
        let s = |x: f64, d: usize| {
            let mut out = String::new();
            number(&mut out, x, d);
            out
        };
        assert_eq!(s(50.0, 3), "50");
        assert_eq!(s(-0.0, 3), "0");
        assert_eq!(s(-0.00001, 3), "0");
        assert_eq!(s(std::f64::consts::FRAC_PI_4, 5), "0.7854");
        assert_eq!(s(600.04, 1), "600");
        assert_eq!(s(-1.25, 1), "-1.2"); // round half to even, as format! does
        assert_eq!(s(f64::NAN, 3), "null");
    }

    #[test]
    fn the_page_draws_the_frame_it_is_given() {
        let (a, b) = (recording(0.01, 0.7), recording(0.01, 0.5));
        let dir = tempfile::tempdir().unwrap();
        // no vehicle.json: the paper's "x" frame, and no layout key
        assert_eq!(Frame::read_from(dir.path()).unwrap(), Frame::default());
        let plus = Frame {
            arm_length: 0.225,
            rotor_radius: 0.127,
            layout: 2,
        };
        plus.write_to(dir.path()).unwrap();
        assert_eq!(Frame::read_from(dir.path()).unwrap(), plus);
        let out = dir.path().join("page.html");
        write_page(&out, &plus, &a, &b, "").unwrap();
        let data = embedded_json(&std::fs::read_to_string(&out).unwrap());
        assert_eq!(
            data["vehicle"],
            serde_json::json!({"arm_length": 0.225, "rotor_radius": 0.127, "layout": 2})
        );
        write_page(&out, &Frame::default(), &a, &b, "").unwrap();
        let data = embedded_json(&std::fs::read_to_string(&out).unwrap());
        assert_eq!(
            data["vehicle"],
            serde_json::json!({"arm_length": 0.3, "rotor_radius": 0.1905})
        );
        // a misspelt key is refused, naming the file
        std::fs::write(dir.path().join(FRAME_FILE), r#"{"arm_lenght": 1}"#).unwrap();
        let e = Frame::read_from(dir.path()).unwrap_err();
        assert!(e.contains("vehicle.json") && e.contains("arm_lenght"), "{e}");
    }

    #[test]
    fn the_page_embeds_the_flights_as_json() {
        let (a, b) = (recording(0.01, 0.7), recording(0.01, 0.5));
        let table = table_html(&[(Variant::ALL[0], Metrics::of(&a).unwrap())], "note");
        let html = write_page_string(&a, &b, &table);
        let data = embedded_json(&html);
        assert_eq!(data["spacing"], 0.02);
        assert_eq!(data["vehicle"]["arm_length"], 0.3);
        let flights = data["flights"].as_array().unwrap();
        assert_eq!(flights.len(), 2);
        assert_eq!(flights[0]["name"], "basic");
        assert_eq!(flights[1]["name"], "enhanced");
        for (f, r) in flights.iter().zip([&a, &b]) {
            let cols = f["columns"].as_object().unwrap();
            assert_eq!(cols.len(), COLUMNS.len());
            let t: Vec<f64> = cols["t"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            assert_eq!(t.len(), 2001);
            assert_eq!((t[0], t[1], t[2000]), (0.0, 0.02, 40.0));
            for c in &COLUMNS[1..] {
                let v = cols[c.key].as_array().unwrap();
                assert_eq!(v.len(), t.len(), "{}", c.key);
                // row 1000 of the page is row 2000 of the recording, rounded
                let want = r.column(c.source).unwrap()[2000];
                let got = v[1000].as_f64().unwrap();
                assert!(
                    (got - want).abs() <= 0.5 * 10f64.powi(-(c.decimals as i32)) + 1e-12,
                    "{}: {got} vs {want}",
                    c.key
                );
            }
        }
        // everything inline: no external script, style sheet or image
        for needle in ["src=", "href=", "http://", "https://", "@import", "url("] {
            assert!(!html.contains(needle), "the page refers to something outside: {needle}");
        }
        for id in ["time-slider", "play-pause", "view-basic", "view-enhanced", "ise-table"] {
            assert!(html.contains(&format!("id=\"{id}\"")), "{id}");
        }
        assert!(html.contains("<td data-run=\"evaluation_basic_loadmap\">"));
        assert!(!html.contains("/*REPLAY_") && !html.contains("<!--REPLAY_"));
    }

    fn write_page_string(a: &Recording, b: &Recording, table: &str) -> String {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("replay.html");
        let n = write_page(&out, &Frame::default(), a, b, table).unwrap();
        let html = std::fs::read_to_string(&out).unwrap();
        assert_eq!(n, html.len());
        html
    }

    /// The demo writes the page from its 1 ms recordings, `cargo xtask
    /// replay` from the CSVs it wrote (every 10 ms): the same page, byte
    /// for byte; and the same input gives the same page.
    #[test]
    fn the_page_from_the_csvs_is_the_demos_page() {
        let (a, b) = (recording(0.001, 0.7), recording(0.001, 0.5));
        let dir = tempfile::tempdir().unwrap();
        a.write_csv(&dir.path().join("evaluation_basic_loadmap.csv"), 10)
            .unwrap();
        b.write_csv(&dir.path().join("evaluation_enhanced_loadmap.csv"), 10)
            .unwrap();
        let runs = [
            (Variant::ALL[0], Metrics::of(&a).unwrap()),
            (Variant::ALL[1], Metrics::of(&b).unwrap()),
        ];
        std::fs::write(dir.path().join("table.json"), crate::demo::table_json(&runs)).unwrap();
        let from_memory = write_page_string(&a, &b, &table_html(&runs, DEMO_METRICS_NOTE));
        let out = dir.path().join("page.html");
        for _ in 0..2 {
            replay(ReplayArgs {
                from: dir.path().to_path_buf(),
                out: Some(out.clone()),
            })
            .unwrap();
            assert!(
                std::fs::read_to_string(&out).unwrap() == from_memory,
                "the pages differ"
            );
        }
        // without table.json: the metrics of the CSVs' rows
        std::fs::remove_file(dir.path().join("table.json")).unwrap();
        replay(ReplayArgs {
            from: dir.path().to_path_buf(),
            out: Some(out.clone()),
        })
        .unwrap();
        let html = std::fs::read_to_string(&out).unwrap();
        assert!(html.contains("computed from the CSVs' rows"));
        // a directory without the CSVs is an error naming the file
        let empty = tempfile::tempdir().unwrap();
        let e = replay(ReplayArgs {
            from: empty.path().to_path_buf(),
            out: Some(out),
        })
        .unwrap_err();
        assert!(e.contains("evaluation_basic_loadmap.csv"), "{e}");
    }

    #[test]
    fn the_table_shows_every_run_and_the_ratios() {
        let m = |ise: f64| Metrics {
            peak_speed: 19.9,
            peak_inclination: 1.05,
            ise_altitude: ise,
            ise_azimuth: 0.05,
            altitude_loss: 0.5,
        };
        let html = table_html(&[(Variant::ALL[0], m(2.0)), (Variant::ALL[1], m(0.5))], "from a test");
        assert!(
            html.contains("<td data-run=\"evaluation_basic_loadmap\">2.0000</td>"),
            "{html}"
        );
        assert!(
            html.contains("<td data-run=\"evaluation_enhanced_loadmap\">0.5000</td><td>0.250</td>"),
            "{html}"
        );
        // 1.05 rad in degrees
        assert!(
            html.contains("<td data-run=\"evaluation_basic_loadmap\">60.1606</td>"),
            "{html}"
        );
        assert!(html.contains("<p class=\"note\">from a test</p>"));
    }
}
