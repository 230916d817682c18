//! The example vehicles of `examples/vehicles/`, as `cargo xtask test`
//! builds them into `target/vehicles/<file stem>/` (`quadrotor-fmu vehicle
//! build`, every file with its tuned autopilot's FMU): the paper's vehicle
//! reproduces the default FMU's map byte for byte and the default autopilot;
//! every vehicle's map meets the accuracy targets and its tuned autopilot
//! the step specifications the paper's meets on the paper's vehicle; the
//! calibrated propellers predict their UIUC sweeps as stated. A vehicle
//! file with a fault writes nothing. Each report page holds its figures
//! (inline SVG, well-formed, every point inside its axes), the JSON the
//! series they draw, and the page is the same byte for byte when built
//! twice.

use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The report of the example vehicle built from `stem`.toml.
fn report(stem: &str) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(report_file(stem, "_report.json")).unwrap()).unwrap()
}

/// The file of the example vehicle built from `stem`.toml whose name ends
/// with `suffix`.
fn report_file(stem: &str, suffix: &str) -> PathBuf {
    let dir = repo().join("target/vehicles").join(stem);
    std::fs::read_dir(&dir)
        .unwrap_or_else(|e| {
            panic!(
                "\n\n*** {}: {e}: `cargo xtask test` builds the example vehicles (or `quadrotor-fmu vehicle build examples/vehicles/{stem}.toml --out target/vehicles/{stem} --autopilot-fmu`) ***\n",
                dir.display()
            )
        })
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.to_string_lossy().ends_with(suffix))
        .unwrap_or_else(|| panic!("no *{suffix} in {}", dir.display()))
}

const EXAMPLES: [&str; 5] = [
    "paper",
    "quad500_apc11x4.7sf",
    "micro_apc4.2x4",
    "heavy_apc16x8e",
    "stand10_pitch_only",
];

/// A member of an FMU archive.
fn member(fmu: &Path, name: &str) -> Vec<u8> {
    use std::io::Read;
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut bytes = Vec::new();
    z.by_name(name)
        .unwrap_or_else(|_| panic!("{name} not in {}", fmu.display()))
        .read_to_end(&mut bytes)
        .unwrap();
    bytes
}

#[test]
fn the_paper_vehicle_is_the_default_fmu_byte_for_byte_in_its_map() {
    let r = report("paper");
    assert_eq!(r["vehicle"], "PaperQuadrotor");
    let fmu = repo().join("target/vehicles/paper/PaperQuadrotor.fmu");
    let built = member(&fmu, "resources/loadmap_PaperQuadrotor.bin");
    let default = member(&repo().join("target/fmu/Quadrotor.fmu"), "resources/loadmap_15x4.bin");
    assert!(
        built == default,
        "the paper vehicle's map differs from the default FMU's"
    );
    // its tuned autopilot is the default autopilot: the tuning of a vehicle
    // equal to the paper's changes no gain (to the 4 digits gains keep)
    assert_eq!(r["autopilot"]["values"], serde_json::json!([]), "{}", r["autopilot"]);
    // the variant changes only the map's name and the quadratic model's
    // coefficients through the same hover point (to rounding)
    let variant = String::from_utf8(member(&fmu, "resources/variant.txt")).unwrap();
    let starts: Vec<&str> = variant.lines().filter(|l| l.starts_with("start ")).collect();
    assert_eq!(starts.len(), 3, "{variant}");
    assert!(starts
        .iter()
        .any(|l| l.starts_with("start loadmap_file = loadmap_PaperQuadrotor.bin")));
}

#[test]
fn every_example_map_meets_the_accuracy_targets() {
    for stem in EXAMPLES {
        let m = &report(stem)["load_map"];
        let f = |k: &str| m[k].as_f64().unwrap();
        println!(
            "{stem}: thrust rms {:.3} % max {:.3} %, torque rms {:.3} % max {:.3} % ({} points)",
            100.0 * f("thrust_rms"),
            100.0 * f("thrust_max"),
            100.0 * f("torque_rms"),
            100.0 * f("torque_max"),
            m["accuracy_points"]
        );
        // the default map's targets (docs/ARCHITECTURE.md §3.6): 1 % rms, 3 % max
        for k in ["thrust", "torque"] {
            assert!(
                f(&format!("{k}_rms")) <= 0.01 && f(&format!("{k}_max")) <= 0.03,
                "{stem}: {m}"
            );
        }
    }
}

/// The flights of `stem`'s report that met (or missed) their specification.
fn specifications(stem: &str) -> Vec<(String, bool, String)> {
    report(stem)["specifications"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            (
                s["flight"].as_str().unwrap().to_owned(),
                s["met"].as_bool().unwrap(),
                s["figures"].as_str().unwrap().to_owned(),
            )
        })
        .collect()
}

#[test]
fn every_tuned_autopilot_meets_the_step_specifications() {
    for stem in EXAMPLES {
        for (flight, met, figures) in specifications(stem) {
            println!("{stem}: {flight}: {figures} ({})", if met { "met" } else { "MISSED" });
            assert!(met, "{stem}: {flight}: {figures}");
        }
    }
}

/// Calibrated on static data only, the advance-ratio sweeps predicted for
/// J ≤ 0.4: the APC 11x4.7SF within 10 % rms in C_T (the target).
#[test]
fn the_11x4_7sf_sweeps_are_predicted_within_10_percent() {
    let rms = report("quad500_apc11x4.7sf")["calibration"]["sweeps_ct_rms_j_le_0_4"]
        .as_f64()
        .unwrap();
    println!("APC 11x4.7SF: C_T rms {:.2} % at J <= 0.4", 100.0 * rms);
    assert!(rms <= 0.10, "{rms}");
}

/// A strict expected failure: the APC 4.2x4's sweeps are predicted 14 % rms
/// off (target 10 %). Its blades run at Reynolds numbers near the bottom of
/// the XFOIL polars (30,000 at 0.75 R below 7,000 rpm), where the polars and
/// the lift and drag factors fitted at higher rpm are least reliable.
#[test]
fn the_4_2x4_sweeps_miss_the_10_percent_target() {
    let rms = report("micro_apc4.2x4")["calibration"]["sweeps_ct_rms_j_le_0_4"]
        .as_f64()
        .unwrap();
    println!("APC 4.2x4: C_T rms {:.2} % at J <= 0.4", 100.0 * rms);
    assert!(
        rms > 0.10,
        "the 4.2x4 now meets the target ({rms}): make this an ordinary test"
    );
}

#[test]
fn a_vehicle_file_with_a_fault_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.toml");
    let good = std::fs::read_to_string(repo().join("examples/vehicles/stand10_pitch_only.toml")).unwrap();
    std::fs::write(&file, good.replace("mass = \"1.0 kg\"", "mass = \"1.0\"")).unwrap();
    let out = dir.path().join("out");
    let e = quadrotor_fmu::vehicle_build::build(&quadrotor_fmu::vehicle_build::BuildArgs {
        file: file.clone(),
        fmu_dir: repo().join("target/fmu"),
        out: Some(out.clone()),
        autopilot_fmu: false,
        quiet: true,
    })
    .unwrap_err();
    assert!(
        e.contains("bad.toml:") && e.contains("frame.mass: '1.0' has no unit"),
        "{e}"
    );
    assert!(!out.exists(), "nothing is written");
}

/// The inline SVG figures of a report page, in order.
fn figures(html: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = html;
    while let Some(a) = rest.find("<svg") {
        let b = rest[a..].find("</svg>").expect("every <svg> is closed") + a + "</svg>".len();
        out.push(&rest[a..b]);
        rest = &rest[b..];
    }
    out
}

/// The titles the page's figures should have, from the JSON report: the
/// static fit, each sweep, a thrust stand's rows when calibrated, then
/// each flight of the step specifications.
fn expected_titles(r: &serde_json::Value) -> Vec<String> {
    let c = &r["calibration"];
    let mut t = Vec::new();
    if c["calibrated"].as_bool().unwrap() {
        let name = c["measured"].as_str().unwrap();
        t.push(format!(
            "Static thrust and power coefficients of the {name} against rotor speed"
        ));
        for s in c["sweeps"].as_array().unwrap() {
            t.push(format!(
                "Advance-ratio sweep of the {name} at {:.0} rpm: predicted, never fitted",
                s["rpm"].as_f64().unwrap()
            ));
        }
        if c["thrust_stand"].as_bool().unwrap() {
            t.push(format!(
                "Thrust-stand rows of the {name}: thrust and torque against rotor speed"
            ));
        }
    }
    for s in r["specifications"].as_array().unwrap() {
        t.push(format!(
            "Step specification \u{201c}{}\u{201d}: {}",
            s["flight"].as_str().unwrap(),
            if s["met"].as_bool().unwrap() { "met" } else { "missed" }
        ));
    }
    t
}

/// A series of a figure: its legend label and its points in pixels (a
/// polyline's vertices, a marker's centre).
type PlottedSeries = (String, Vec<(f64, f64)>);

/// What an SVG figure holds, read by an XML parser (which fails on a
/// document that is not well-formed): its title, and per panel its plot
/// area (x, y, width, height in pixels) and its series.
#[derive(Debug, Default)]
struct Svg {
    title: String,
    panels: Vec<([f64; 4], Vec<PlottedSeries>)>,
}

fn parse_svg(svg: &str) -> Svg {
    use quick_xml::events::{BytesStart, Event};
    let attr = |e: &BytesStart, name: &str| -> Option<String> {
        e.attributes()
            .map(|a| a.expect("a well-formed attribute"))
            .find(|a| a.key.as_ref() == name.as_bytes())
            .map(|a| a.unescape_value().unwrap().into_owned())
    };
    let num =
        |e: &BytesStart, name: &str| -> f64 { attr(e, name).unwrap_or_else(|| panic!("no {name}")).parse().unwrap() };
    let mut reader = quick_xml::Reader::from_str(svg);
    let mut out = Svg::default();
    let mut open: Vec<(String, Option<String>)> = Vec::new();
    loop {
        let ev = reader
            .read_event()
            .unwrap_or_else(|e| panic!("not well-formed XML: {e}\n{svg:.300}"));
        let (e, empty) = match &ev {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                open.pop().expect("an end tag closes an open element");
                continue;
            }
            Event::Text(t) => {
                if open.last().is_some_and(|(n, _)| n == "title") {
                    out.title.push_str(&t.unescape().unwrap());
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
        let class = attr(e, "class");
        let in_series = open
            .iter()
            .rev()
            .find_map(|(n, c)| (n == "g" && c.as_deref() == Some("series")).then_some(()));
        match (name.as_str(), class.as_deref()) {
            ("g", Some("panel")) => out.panels.push(([0.0; 4], Vec::new())),
            ("rect", Some("plot-area")) => {
                out.panels.last_mut().expect("a plot area in a panel").0 =
                    [num(e, "x"), num(e, "y"), num(e, "width"), num(e, "height")];
            }
            ("g", Some("series")) => {
                let label = attr(e, "data-label").unwrap();
                out.panels
                    .last_mut()
                    .expect("a series in a panel")
                    .1
                    .push((label, Vec::new()));
            }
            (shape, _) if in_series.is_some() => {
                let points = &mut out.panels.last_mut().unwrap().1.last_mut().unwrap().1;
                match shape {
                    "polyline" => points.extend(attr(e, "points").unwrap().split(' ').map(|p| {
                        let (x, y) = p.split_once(',').unwrap();
                        (x.parse::<f64>().unwrap(), y.parse::<f64>().unwrap())
                    })),
                    "circle" => points.push((num(e, "cx"), num(e, "cy"))),
                    // a limit's cap: centred on its point
                    "line" => points.push((0.5 * (num(e, "x1") + num(e, "x2")), 0.5 * (num(e, "y1") + num(e, "y2")))),
                    other => panic!("unexpected <{other}> in a series"),
                }
            }
            _ => {}
        }
        if !empty {
            open.push((name, class));
        }
    }
    assert!(open.is_empty(), "unclosed elements: {open:?}");
    out
}

#[test]
fn every_report_page_holds_its_figures_well_formed_with_every_point_inside_its_axes() {
    for stem in EXAMPLES {
        let html = std::fs::read_to_string(report_file(stem, "_report.html")).unwrap();
        let expected = expected_titles(&report(stem));
        let svgs = figures(&html);
        let parsed: Vec<Svg> = svgs.iter().map(|s| parse_svg(s)).collect();
        let titles: Vec<&str> = parsed.iter().map(|s| s.title.as_str()).collect();
        println!(
            "{stem}: {} figures, {} kB of SVG",
            svgs.len(),
            svgs.iter().map(|s| s.len()).sum::<usize>() / 1000
        );
        assert_eq!(titles, expected, "{stem}");
        // self-contained: nothing fetched, nothing run
        for needle in ["<script", "<img", "<link", "href=", "src=", "url("] {
            assert!(!html.contains(needle), "{stem}: the page holds {needle}");
        }
        for (svg, title) in parsed.iter().zip(&titles) {
            assert!(!svg.panels.is_empty(), "{stem}: {title}: no panel");
            for (area, series) in &svg.panels {
                let [x, y, w, h] = *area;
                assert!(w > 0.0 && h > 0.0, "{stem}: {title}: plot area {area:?}");
                // coordinates are written to 0.1 px: a point on the edge
                // may be rounded 0.05 px past it
                let tol = 0.051;
                for (label, points) in series {
                    if label == "flown" || label.starts_with("calibrated model") || label.starts_with("measured") {
                        assert!(points.len() >= 2, "{stem}: {title}: {label}: {} points", points.len());
                    }
                    for &(px, py) in points {
                        assert!(
                            px >= x - tol && px <= x + w + tol && py >= y - tol && py <= y + h + tol,
                            "{stem}: {title}: {label}: ({px}, {py}) outside the axes {area:?}"
                        );
                    }
                }
            }
        }
        // every step figure draws the flown signal, every calibration
        // figure the model and the measurements
        for (svg, title) in parsed.iter().zip(&titles) {
            let labels: Vec<&str> = svg
                .panels
                .iter()
                .flat_map(|p| p.1.iter().map(|s| s.0.as_str()))
                .collect();
            if title.starts_with("Step specification") {
                assert!(
                    labels.contains(&"flown") && labels.iter().any(|l| l.starts_with("limit: ")),
                    "{title}: {labels:?}"
                );
            } else {
                assert!(
                    labels.iter().any(|l| l.starts_with("calibrated model"))
                        && labels.iter().any(|l| l.starts_with("measured")),
                    "{title}: {labels:?}"
                );
            }
        }
    }
}

/// The flights' ends \[s\] (crates/cli/src/specifications.rs).
const FLIGHT_ENDS: [(&str, f64); 6] = [
    ("hover", 35.0),
    ("rotor disturbance", 11.0),
    ("forward 5 m/s step", 11.0),
    ("lateral 5 m/s step", 11.0),
    ("90 deg azimuth step", 9.0),
    ("climb 2 m/s and hold", 16.0),
];

#[test]
fn the_json_series_have_the_lengths_and_times_they_should_and_are_the_flights_judged() {
    for stem in EXAMPLES {
        let r = report(stem);
        let specs = r["specifications"].as_array().unwrap();
        assert_eq!(specs.len(), FLIGHT_ENDS.len());
        for (s, (flight, end)) in specs.iter().zip(FLIGHT_ENDS) {
            assert_eq!(s["flight"], flight);
            let series = &s["series"];
            assert_eq!(series["time_step"].as_f64(), Some(0.01));
            let time: Vec<f64> = series["time"]
                .as_array()
                .unwrap()
                .iter()
                .map(|t| t.as_f64().unwrap())
                .collect();
            // every 10 ms from 0 to the end, both included
            assert_eq!(time.len(), (end * 100.0) as usize + 1, "{stem}: {flight}");
            for (i, t) in time.iter().enumerate() {
                assert_eq!(*t, i as f64 / 100.0, "{stem}: {flight}: sample {i}");
            }
            let signals = series["signals"].as_object().unwrap();
            let signal = |name: &str| -> Vec<f64> {
                signals[name]["values"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|x| x.as_f64().unwrap())
                    .collect()
            };
            for (name, v) in signals {
                assert!(
                    ["m", "m/s", "rad"].contains(&v["unit"].as_str().unwrap()),
                    "{name}: {v:.80}"
                );
                let values = signal(name);
                assert_eq!(values.len(), time.len(), "{stem}: {flight}: {name}");
            }
            for l in s["limits"].as_array().unwrap() {
                assert!(
                    signals.contains_key(l["signal"].as_str().unwrap()),
                    "{stem}: {flight}: {l}"
                );
                assert!(
                    l["from"].as_f64() <= l["to"].as_f64() && l["to"].as_f64() <= Some(end),
                    "{l}"
                );
            }
            // the series are the flights the figures were taken from: the
            // last sample is the state the verdicts read (exactly), and
            // the steps' figures follow from the 10 ms samples as from
            // the 1 ms ones (a subset of them: the settling time is at
            // most 10 ms later and the overshoot no larger, by less than
            // 1e-3 of the step over 5 ms of a smooth peak)
            let value = |k: &str| s["values"][k].as_f64().unwrap();
            let last = |name: &str| *signal(name).last().unwrap();
            match flight {
                "rotor disturbance" => {
                    assert_eq!((last("altitude") - 50.0).abs(), value("altitude_error"));
                    assert_eq!(last("psi").abs(), value("azimuth_error"));
                    assert_eq!(last("horizontal_speed"), value("speed"));
                }
                "climb 2 m/s and hold" => {
                    assert_eq!(last("altitude") - last("altitude_hold"), value("final_error"));
                }
                "forward 5 m/s step" | "lateral 5 m/s step" | "90 deg azimuth step" => {
                    let (name, target) = match flight {
                        "forward 5 m/s step" => ("v_n", 5.0),
                        "lateral 5 m/s step" => ("v_e", 5.0),
                        _ => ("psi", std::f64::consts::FRAC_PI_2),
                    };
                    let y = signal(name);
                    let after: Vec<(f64, f64)> = time
                        .iter()
                        .zip(&y)
                        .filter(|(t, _)| **t > 1.0)
                        .map(|(t, y)| (*t, *y))
                        .collect();
                    let overshoot = after.iter().map(|p| (p.1 - target) / target).fold(0.0f64, f64::max);
                    let settling = after
                        .iter()
                        .filter(|p| ((p.1 - target) / target).abs() > 0.1)
                        .map(|p| p.0 - 1.0)
                        .fold(0.0f64, f64::max);
                    let (s_reported, o_reported) = (value("settling_time"), value("overshoot"));
                    assert!(
                        settling <= s_reported + 1e-9 && settling > s_reported - 0.01,
                        "{stem}: {flight}: settling {settling} from the series, {s_reported} reported"
                    );
                    assert!(
                        overshoot <= o_reported + 1e-12 && overshoot > o_reported - 1e-3,
                        "{stem}: {flight}: overshoot {overshoot} from the series, {o_reported} reported"
                    );
                }
                _ => {}
            }
        }
        // the calibration's series: every static point, the fitted ones
        // counted as the report counts them; the model's curves
        let c = &r["calibration"];
        if c["calibrated"].as_bool().unwrap() {
            let points = c["static_points"].as_array().unwrap();
            let fitted = points.iter().filter(|p| p["fitted"].as_bool().unwrap()).count();
            assert_eq!(Some(fitted as u64), c["points_fitted"].as_u64(), "{stem}");
            for k in ["rpm", "ct", "cp"] {
                assert_eq!(c["static_model"][k].as_array().unwrap().len(), 41, "{stem}: {k}");
            }
            for sw in c["sweeps"].as_array().unwrap() {
                assert!(!sw["points"].as_array().unwrap().is_empty());
                assert_eq!(sw["model"]["j"][0].as_f64(), Some(0.0));
            }
            assert_eq!(
                c["thrust_stand"].as_bool().unwrap(),
                c.get("thrust_stand_rows").is_some(),
                "{stem}"
            );
            if let Some(rows) = c.get("thrust_stand_rows") {
                assert_eq!(rows.as_array().unwrap().len(), points.len(), "{stem}");
            }
        }
    }
}

/// The thrust-stand example's model at the stand's density is its
/// coefficients' model: the stand's own definition C_T = T/(ρ n² D⁴) holds
/// between the model's thrust and C_T at every rotor speed (the density
/// given in the vehicle file, 1.2 kg/m³; D = 10 in).
#[test]
fn the_stand_model_is_the_coefficient_model_at_the_stands_density() {
    let c = report("stand10_pitch_only")["calibration"].clone();
    let m = &c["thrust_stand_model"];
    let rho = m["density"].as_f64().unwrap();
    // recovered from the rows' coefficients: the file's 1.2 kg/m³ to rounding
    assert!((rho - 1.2).abs() < 1e-12, "{rho}");
    let d: f64 = 10.0 * 0.0254;
    let f = |v: &serde_json::Value| -> Vec<f64> { v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect() };
    let (rpm, ct, cp) = (
        f(&c["static_model"]["rpm"]),
        f(&c["static_model"]["ct"]),
        f(&c["static_model"]["cp"]),
    );
    let (thrust, torque) = (f(&m["thrust"]), f(&m["torque"]));
    for k in 0..rpm.len() {
        let n = rpm[k] / 60.0;
        assert!((thrust[k] / (rho * n * n * d.powi(4)) / ct[k] - 1.0).abs() < 1e-12);
        assert!((2.0 * std::f64::consts::PI * torque[k] / (rho * n * n * d.powi(5)) / cp[k] - 1.0).abs() < 1e-12);
    }
}

/// `text` with every path that ends in `tail` cut back to `tail` (a path
/// runs back to a quote, a space, `>` or `(`).
fn without_directory(text: &str, tail: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(k) = rest.find(tail) {
        let head = &rest[..k];
        let start = head.rfind(['"', ' ', '>', '(']).map_or(0, |i| i + 1);
        out.push_str(&head[..start]);
        out.push_str(tail);
        rest = &rest[k + tail.len()..];
    }
    out.push_str(rest);
    out
}

/// Determinism: the page of a build is the same byte for byte when built
/// again, and so is the JSON but for the map's generation time: one build
/// here against the one `cargo xtask test` made into target/vehicles/ (the
/// cheapest example: one build costs 10-30 s).
#[test]
fn the_report_page_is_byte_identical_when_built_again() {
    let dir = tempfile::tempdir().unwrap();
    let file = repo().join("examples/vehicles/stand10_pitch_only.toml");
    quadrotor_fmu::vehicle_build::build(&quadrotor_fmu::vehicle_build::BuildArgs {
        file: file.clone(),
        fmu_dir: repo().join("target/fmu"),
        out: Some(dir.path().to_path_buf()),
        autopilot_fmu: false,
        quiet: true,
    })
    .unwrap();
    let earlier = repo().join("target/vehicles/stand10_pitch_only");
    // the pages name the vehicle file as each build was given it (here by
    // one absolute path, by cargo xtask test by another): compared without
    // what precedes examples/vehicles/
    let read = |d: &Path, ext: &str| {
        let text = std::fs::read_to_string(d.join(format!("Stand10_report.{ext}"))).unwrap();
        without_directory(&text, "examples/vehicles/stand10_pitch_only.toml")
    };
    let (a, b) = (read(dir.path(), "html"), read(&earlier, "html"));
    assert!(a == b, "the two pages differ");
    // the static fit, the stand's rows, six flights
    assert_eq!(figures(&a).len(), 8);
    let json = |d: &Path| {
        let mut v: serde_json::Value = serde_json::from_str(&read(d, "json")).unwrap();
        v["load_map"].as_object_mut().unwrap().remove("generation_seconds");
        v
    };
    assert!(json(dir.path()) == json(&earlier), "the two JSON reports differ");
}
