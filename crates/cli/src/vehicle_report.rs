//! The report of `quadrotor-fmu vehicle build`: what the build made of the
//! vehicle file, measured, as JSON and as an HTML page.
//!
//! * the calibration against the data given (C_T and C_P at the points
//!   fitted; the advance-ratio sweeps predicted, never fitted), or that the
//!   model is uncalibrated;
//! * hover speed, torque and power, the thrust-to-weight ratio;
//! * the largest level speed at the tilt limit of the velocity controller
//!   (the plant trimmed in level flight, `quadrotor_linear::trim`);
//! * the load map against the direct blade-element model at random points
//!   inside its envelope;
//! * the modes of the linear model at hover;
//! * the tuned autopilot ([`crate::autopilot_tuning`]) and its step
//!   specifications ([`crate::specifications`]) flown in-process.
//!
//! The page is one self-contained file: its figures are inline SVG
//! (the crate's `svg_plot`), no script, no external asset. It shows the
//! calibration against the data given (C_T and C_P against rotor speed for
//! the static points and against J for each advance-ratio sweep, measured
//! points and the calibrated model's curve, the points fitted told apart
//! from those not fitted; thrust and torque against rotor speed for a
//! thrust stand's rows) and each step specification's flight (the signal
//! judged against its reference, the specification's limits drawn). The
//! page is a function of the vehicle file alone (the load map's generation
//! time is in the JSON only): built twice, it is the same byte for byte.
//!
//! # The JSON report's series
//!
//! Beside the figures' keys, the JSON holds what the figures draw, so
//! that a user can plot them. Under `calibration`, when calibrated (C_T,
//! C_P and J as UIUC defines them, `rotor_aero::measurements`; the model
//! is that of the measured propeller, evaluated as in the fit, at
//! ρ = 1.225 kg/m³ for the Reynolds number):
//!
//! | key | holds |
//! |---|---|
//! | `static_points` | every measured static point: `rpm`, `ct`, `cp`, `fitted` (at or above the lowest speed fitted) |
//! | `static_model` | the calibrated model at J = 0: arrays `rpm`, `ct`, `cp` ([`CURVE_POINTS`] rotor speeds over the measured ones) |
//! | `sweeps` | per advance-ratio sweep: its `rpm`, its `points` (`j`, `ct`, `cp` measured, `ct_model`, `cp_model` predicted) and the model's curve `model` (arrays `j`, `ct`, `cp`, J from 0 to the sweep's last) |
//! | `thrust_stand_rows` | a thrust stand's rows, when the data are a stand's: `rpm`, `thrust` \[N\], `torque` \[N·m\], `fitted` |
//! | `thrust_stand_model` | the model at the stand's density: `density` \[kg/m³\] and arrays `rpm`, `thrust` \[N\], `torque` \[N·m\] |
//!
//! Under each entry of `specifications` (the module documentation of
//! [`crate::specifications`] names the signals and their units):
//!
//! | key | holds |
//! |---|---|
//! | `series` | `time_step` \[s\] (0.01), `time` \[s\] (i·0.01 from 0 to the flight's end), `signals`: per signal its `unit` and `values`, one per time |
//! | `limits` | the specification's limits: `signal`, `what`, `lower`, `upper` (null: no bound), `from`, `to` \[s\] (equal: at that instant) |

use std::fmt::Write as _;

use quadrotor_linear::{linearize, mode_table, trim, FlightCondition};
use rotor_aero::{predict_sweeps, BladeElementRotor, RotorCondition, StaticPoint, Sweep, SweepPoint};
use vehicle::{CalibrationOutcome, Fitted};

use crate::autopilot_tuning::Tuning;
use crate::closed_loop::get_real;
use crate::specifications::{self, Outcome, Pair};
use crate::svg_plot::{Figure, Panel, Series, Shape, Style};
use crate::vehicle_build::{VehiclePlant, REFERENCE_DENSITY};

/// The report, in its two forms, and the figures it found.
pub struct Report {
    /// JSON.
    pub json: String,
    /// HTML.
    pub html: String,
    /// The step specifications.
    pub specifications: Vec<Outcome>,
    /// C_T rms error of the sweeps predicted at J ≤ 0.4 (None without
    /// sweeps).
    pub sweep_ct_rms: Option<f64>,
    /// The map against the blade-element model: (thrust rms, thrust max,
    /// torque rms, torque max) relative to the hover values.
    pub map_accuracy: [f64; 4],
    /// The largest level speed at the tilt limit [m/s].
    pub max_level_speed: f64,
}

/// Advance ratio up to which the sweeps' C_T is judged (the and the
/// rotor report's target region).
pub const J_MAX: f64 = 0.4;

/// Random points of the map-accuracy check.
const ACCURACY_POINTS: usize = 300;

/// Points of each of the calibrated model's curves.
pub const CURVE_POINTS: usize = 41;

/// Build the report.
pub fn report(vp: &VehiclePlant, tuning: &Tuning, map_seconds: f64) -> Result<Report, String> {
    let v = &vp.vehicle;
    // calibration
    let (calibration_json, calibration_html, sweep_ct_rms) = match &v.calibration {
        CalibrationOutcome::Uncalibrated => (
            serde_json::json!({ "calibrated": false }),
            "<p><b>Uncalibrated</b>: no measurements were given, the propeller model uses the airfoil polars as they are.</p>\n".to_owned(),
            None,
        ),
        CalibrationOutcome::Fitted(f) => {
            let r = &f.result;
            let judged: Vec<f64> = f
                .predictions
                .iter()
                .filter(|p| p.measured.j <= J_MAX)
                .map(|p| p.ct_error())
                .collect();
            let rms = (!judged.is_empty()).then(|| (judged.iter().map(|e| e * e).sum::<f64>() / judged.len() as f64).sqrt());
            let worst = judged.iter().fold(0.0f64, |m, e| m.max(e.abs()));
            let mut h = format!(
                "<p>Fitted on {} static points of the {} ({}): C_T rms {:.2} % (max {:.2} %), C_P rms {:.2} % (max {:.2} %).</p>",
                f.fitted.len(),
                f.measured.name,
                if f.carried_over { "another propeller: the calibration is carried over" } else { "this propeller" },
                100.0 * r.ct_rms,
                100.0 * r.ct_max,
                100.0 * r.cp_rms,
                100.0 * r.cp_max
            );
            if let Some(rms) = rms {
                let _ = write!(
                    h,
                    "<p>Advance-ratio sweeps predicted (never fitted), J &le; {J_MAX}: C_T rms {:.2} %, worst {:.2} % over {} points.</p>\n<table><tr><th>rpm</th><th>J</th><th>C_T measured</th><th>C_T model</th><th>error</th></tr>",
                    100.0 * rms,
                    100.0 * worst,
                    judged.len()
                );
                for p in &f.predictions {
                    let _ = write!(
                        h,
                        "<tr><td>{:.0}</td><td>{:.3}</td><td>{:.4}</td><td>{:.4}</td><td>{:+.1} %</td></tr>",
                        p.rpm,
                        p.measured.j,
                        p.measured.ct,
                        p.ct,
                        100.0 * p.ct_error()
                    );
                }
                h.push_str("</table>\n");
            }
            let (figures, series) = calibration_figures(f)?;
            for fig in &figures {
                let _ = writeln!(h, "<figure>{}</figure>", fig.svg());
            }
            let mut json = serde_json::json!({
                    "calibrated": true,
                    "measured": f.measured.name,
                    "carried_over": f.carried_over,
                    "points_fitted": f.fitted.len(),
                    "ct_rms": r.ct_rms, "ct_max": r.ct_max, "cp_rms": r.cp_rms, "cp_max": r.cp_max,
                    "sweeps_ct_rms_j_le_0_4": rms,
                    "sweeps_ct_worst_j_le_0_4": if rms.is_some() { Some(worst) } else { None },
                    "thrust_stand": f.stand.is_some(),
            });
            if let (serde_json::Value::Object(m), serde_json::Value::Object(extra)) = (&mut json, series) {
                m.extend(extra);
            }
            (json, h, rms)
        }
    };
    // the map against the blade-element model
    let map_accuracy = map_accuracy(vp)?;
    // level speed at the tilt limit
    let max_tilt = get_real(&tuning.autopilot()?, "max_tilt")?;
    let max_level_speed = max_level_speed(vp, max_tilt)?;
    // linear model at hover
    let t = trim(&vp.plant, &FlightCondition::hover())?;
    let l = linearize(&vp.plant, &t)?;
    let m = l.modes();
    let mode_text = mode_table(&m);
    // the tuned autopilot's steps
    let autopilot = tuning.autopilot()?;
    let specs = specifications::all(&Pair {
        plant: &vp.plant,
        autopilot: &autopilot,
    })?;
    let (pe, me) = tuning.effectiveness;
    let json = serde_json::json!({
        "vehicle": v.name,
        "description": v.description,
        "file": v.file.display().to_string(),
        "mass": v.airframe.mass,
        "inertia": v.airframe.inertia,
        "arm_length": v.airframe.arm_length,
        "layout": v.airframe.layout.code(),
        "rotor_height": v.airframe.rotor_height,
        "spin_mirrored": v.airframe.spin.mirrored(),
        "propeller": { "name": v.rotor.geometry.name, "source": v.rotor.geometry.source,
                       "diameter": 2.0 * v.rotor.geometry.radius, "blades": v.rotor.geometry.blades },
        "calibration": calibration_json,
        "hover": { "omega": v.hover.omega_hover, "torque": v.hover.hover_torque, "power": v.hover.hover_power,
                   "thrust_to_weight": v.hover.thrust_to_weight },
        "max_level_speed_at_tilt_limit": { "speed": max_level_speed, "tilt_limit": max_tilt },
        "load_map": { "nodes": vp.map_file.axes.len(), "generation_seconds": map_seconds,
                      "omega_max": vp.map_file.axes.omega.last(),
                      "accuracy_points": ACCURACY_POINTS,
                      "thrust_rms": map_accuracy[0], "thrust_max": map_accuracy[1],
                      "torque_rms": map_accuracy[2], "torque_max": map_accuracy[3] },
        "linear_model_modes": m.iter().map(|x| serde_json::json!({"name": x.name, "re": x.re, "im": x.im})).collect::<Vec<_>>(),
        "autopilot": {
            "values": tuning.values.iter().map(|(n, x)| serde_json::json!({"name": n, "value": x})).collect::<Vec<_>>(),
            "mixer": { "layout": tuning.layout, "spin_mirrored": tuning.spin_mirrored },
            "effectiveness_ratio": { "roll": pe.roll / me.roll, "pitch": pe.pitch / me.pitch, "yaw": pe.yaw / me.yaw, "climb": pe.climb / me.climb },
            "thrust_model_fit": { "max": tuning.thrust_fit.0, "rms": tuning.thrust_fit.1 },
            "motor_time_constant": { "paper": tuning.motor_time_constant.0, "vehicle": tuning.motor_time_constant.1 },
            "bandwidth_scale": tuning.bandwidth_scale,
        },
        "specifications": specs.iter().map(|o| serde_json::json!({
            "flight": o.name, "met": o.met, "figures": o.figures,
            "values": o.values.iter().map(|(k, x)| (k.to_string(), serde_json::json!(x))).collect::<serde_json::Map<_, _>>(),
            "series": series_json(o),
            "limits": o.judged.iter().flat_map(|j| j.limits.iter().map(move |l| serde_json::json!({
                "signal": j.signal, "what": l.what, "lower": l.lower, "upper": l.upper, "from": l.from, "to": l.to,
            }))).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    });
    let mut json_text = serde_json::to_string_pretty(&json).map_err(|e| e.to_string())?;
    json_text.push('\n');
    let mut h = String::new();
    let esc = fmi_export::fmi2::model_description::escape;
    let _ = writeln!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{name}</title>\
         <style>body{{font-family:sans-serif;max-width:62em;margin:2em auto;line-height:1.4}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #bbb;padding:2px 6px;text-align:right}}pre{{background:#f4f4f4;padding:0.5em;overflow:auto}}\
         figure{{margin:1.5em 0}}figure svg{{max-width:100%;height:auto}}figcaption{{font-size:0.9em;color:#333}}</style></head><body>\n\
         <h1>{name}</h1><p>{}</p><p>From <code>{}</code>.</p>",
        esc(&v.description),
        esc(&v.file.display().to_string()),
        name = esc(&v.name)
    );
    let _ = writeln!(
        h,
        "<h2>Vehicle</h2><table><tr><th>mass</th><td>{:.4} kg{}</td></tr><tr><th>inertia</th><td>{:.4e}, {:.4e}, {:.4e} kg·m²</td></tr>\
         <tr><th>arm</th><td>{:.3} m</td></tr><tr><th>rotors</th><td>{} layout, planes {:.3} m above the centre of mass, rotor 1 {}</td></tr><tr><th>propeller</th><td>{}, {} blades, {:.3} in ({})</td></tr>\
         <tr><th>motor</th><td>{:.0} rad/s, lag {:.3} s</td></tr></table>",
        v.airframe.mass,
        if v.airframe.from_components { " (from the components)" } else { "" },
        v.airframe.inertia[0],
        v.airframe.inertia[1],
        v.airframe.inertia[2],
        v.airframe.arm_length,
        match v.airframe.layout {
            vehicle::Layout::X => "\"x\"",
            vehicle::Layout::Plus => "\"+\"",
        },
        v.airframe.rotor_height,
        if v.airframe.spin.mirrored() { "counter-clockwise (mirrored spins)" } else { "clockwise (the paper's spins)" },
        esc(&v.rotor.geometry.name),
        v.rotor.geometry.blades,
        2.0 * v.rotor.geometry.radius / 0.0254,
        esc(&v.rotor.geometry.source),
        v.motors.max_speed,
        v.motors.time_constant
    );
    let _ = write!(h, "<h2>Calibration</h2>{calibration_html}");
    let _ = writeln!(
        h,
        "<h2>Hover and performance</h2><table><tr><th>hover speed</th><td>{:.1} rad/s</td></tr><tr><th>hover torque</th><td>{:.4} N·m per rotor</td></tr>\
         <tr><th>hover power</th><td>{:.1} W (shaft, four rotors)</td></tr><tr><th>thrust / weight at the motor limit</th><td>{:.2}</td></tr>\
         <tr><th>largest level speed at the {:.0}° tilt limit</th><td>{:.1} m/s</td></tr></table>",
        v.hover.omega_hover,
        v.hover.hover_torque,
        v.hover.hover_power,
        v.hover.thrust_to_weight,
        max_tilt.to_degrees(),
        max_level_speed
    );
    let _ = writeln!(
        h,
        "<h2>Load map</h2><p>{} nodes. Against the blade-element model at {ACCURACY_POINTS} random points of the envelope, relative to the hover values: thrust rms {:.2} %, max {:.2} %; torque rms {:.2} %, max {:.2} % (targets 1 % rms, 3 % max).</p>",
        vp.map_file.axes.len(),
        100.0 * map_accuracy[0],
        100.0 * map_accuracy[1],
        100.0 * map_accuracy[2],
        100.0 * map_accuracy[3]
    );
    let _ = writeln!(h, "<h2>Linear model at hover</h2><pre>{}</pre>", esc(&mode_text));
    let _ = write!(
        h,
        "<h2>Autopilot</h2><p>Gains scaled by the control effectiveness of the paper's vehicle over this one's (roll {:.3}, pitch {:.3}, yaw {:.3}, climb {:.3}); motor lag {:.3} s against the paper's {:.3} s, so the attitude and yaw loops' frequencies scaled by {:.2}; thrust model fitted to the map (max {:.1} %, rms {:.2} % over the evaluation region).</p><table><tr><th>parameter</th><th>value</th></tr>",
        pe.roll / me.roll,
        pe.pitch / me.pitch,
        pe.yaw / me.yaw,
        pe.climb / me.climb,
        tuning.motor_time_constant.1,
        tuning.motor_time_constant.0,
        tuning.bandwidth_scale,
        100.0 * tuning.thrust_fit.0,
        100.0 * tuning.thrust_fit.1
    );
    for (n, x) in &tuning.values {
        let _ = write!(h, "<tr><td>{n}</td><td>{x:.6}</td></tr>");
    }
    for (n, _, x, _) in tuning.mixer() {
        let _ = write!(h, "<tr><td>{n}</td><td>{x}</td></tr>");
    }
    h.push_str("</table>\n<h3>Step specifications</h3><table><tr><th>flight</th><th>figures</th><th>met</th></tr>");
    for o in &specs {
        let _ = write!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{}</td></tr>",
            o.name,
            esc(&o.figures),
            if o.met { "yes" } else { "<b>no</b>" }
        );
    }
    h.push_str("</table>\n<h3>Step responses</h3>\n");
    for o in &specs {
        let _ = writeln!(
            h,
            "<figure>{}<figcaption>{}</figcaption></figure>",
            specification_figure(o)?.svg(),
            esc(&specification_caption(o))
        );
    }
    h.push_str("</body></html>\n");
    Ok(Report {
        json: json_text,
        html: h,
        specifications: specs,
        sweep_ct_rms,
        map_accuracy,
        max_level_speed,
    })
}

/// The map against the blade-element model at seeded random points inside
/// its envelope (Ω from the lowest flying speed up): (thrust rms, max,
/// torque rms, max), each relative to the hover value.
fn map_accuracy(vp: &VehiclePlant) -> Result<[f64; 4], String> {
    let axes = &vp.map_file.axes;
    let rotor = &vp.vehicle.rotor;
    let hover = rotor
        .solve(&RotorCondition {
            omega: vp.vehicle.hover.omega_hover,
            v_inplane: 0.0,
            v_axial: 0.0,
            rho: REFERENCE_DENSITY,
        })?
        .loads;
    // xorshift64*: a fixed seed, the same points every build
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut uniform = |lo: f64, hi: f64| {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        let u = (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    };
    let range = |a: &[f64]| (a[0], a[a.len() - 1]);
    let (o_hi, ip, ax) = (range(&axes.omega).1, range(&axes.v_inplane), range(&axes.v_axial));
    let o_lo = 0.5 * vp.vehicle.hover.omega_hover;
    let (mut t2, mut tm, mut q2, mut qm) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..ACCURACY_POINTS {
        let c = RotorCondition {
            omega: uniform(o_lo, o_hi),
            v_inplane: uniform(ip.0, ip.1),
            v_axial: uniform(ax.0, ax.1),
            rho: REFERENCE_DENSITY,
        };
        let direct = rotor.solve(&c)?.loads;
        let (mapped, _) = vp.map.lookup(c.omega, c.v_inplane, c.v_axial, c.rho);
        let et = (mapped.thrust - direct.thrust) / hover.thrust;
        let eq = (mapped.torque - direct.torque) / hover.torque;
        t2 += et * et;
        q2 += eq * eq;
        tm = tm.max(et.abs());
        qm = qm.max(eq.abs());
    }
    let n = ACCURACY_POINTS as f64;
    Ok([(t2 / n).sqrt(), tm, (q2 / n).sqrt(), qm])
}

/// The largest level speed whose trim needs no more tilt than `max_tilt`
/// (bisection on the trimmed inclination, which grows with speed).
fn max_level_speed(vp: &VehiclePlant, max_tilt: f64) -> Result<f64, String> {
    let tilt = |speed: f64| -> Option<f64> {
        let t = trim(&vp.plant, &FlightCondition::level(speed)).ok()?;
        let e = t.euler();
        Some((e[0].cos() * e[1].cos()).clamp(-1.0, 1.0).acos())
    };
    let (mut lo, mut hi) = (0.0f64, 5.0f64);
    while tilt(hi).is_some_and(|g| g < max_tilt) && hi < 200.0 {
        lo = hi;
        hi *= 1.5;
    }
    for _ in 0..30 {
        let mid = 0.5 * (lo + hi);
        if tilt(mid).is_some_and(|g| g < max_tilt) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(lo)
}

/// The colour of the model's curves and of the flown signals.
const BLUE: &str = "#1f77b4";
/// The colour of the measurements.
const ORANGE: &str = "#d95f02";
/// The colour of references.
const GREY: &str = "#555";
/// The colours of the specifications' limits, in turn.
const LIMIT_COLOURS: [&str; 3] = ["#d62728", "#9467bd", "#2ca02c"];

/// `n` equally spaced values from `lo` to `hi`.
fn grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64).collect()
}

/// The calibrated model's (C_T, C_P) at each (rpm, J) of `at`: rotor-aero's
/// own prediction, which evaluates the model at a point's rotor speed and
/// advance ratio as the fit does (the points' measured values, NaN here,
/// are not read).
fn model_coefficients(model: &BladeElementRotor, at: &[(f64, f64)]) -> Result<Vec<(f64, f64)>, String> {
    let sweeps: Vec<Sweep> = at
        .iter()
        .map(|&(rpm, j)| Sweep {
            rpm,
            points: vec![SweepPoint {
                j,
                ct: f64::NAN,
                cp: f64::NAN,
            }],
        })
        .collect();
    Ok(predict_sweeps(model, &sweeps)?.iter().map(|c| (c.ct, c.cp)).collect())
}

fn model_line(label: &str, points: Vec<(f64, f64)>) -> Series {
    Series {
        label: label.to_owned(),
        style: Style::Line {
            colour: BLUE,
            width: 1.8,
            dash: None,
        },
        points,
    }
}

fn measured_markers(label: &str, filled: bool, points: Vec<(f64, f64)>) -> Series {
    Series {
        label: label.to_owned(),
        style: Style::Markers {
            colour: ORANGE,
            shape: Shape::Circle,
            filled,
        },
        points,
    }
}

/// Measured points split into fitted (filled) and not fitted (hollow), and
/// the model's curve, on one panel.
fn fit_panel(
    x_label: &str,
    y_label: &str,
    measured: &[(f64, f64, bool)],
    not_fitted: &str,
    model: Vec<(f64, f64)>,
) -> Panel {
    let pick = |fitted: bool| {
        measured
            .iter()
            .filter(|p| p.2 == fitted)
            .map(|p| (p.0, p.1))
            .collect::<Vec<_>>()
    };
    let mut series = vec![model_line("calibrated model", model)];
    let (yes, no) = (pick(true), pick(false));
    if !yes.is_empty() {
        series.push(measured_markers("measured, fitted", true, yes));
    }
    if !no.is_empty() {
        series.push(measured_markers(not_fitted, false, no));
    }
    Panel {
        x_label: x_label.to_owned(),
        y_label: y_label.to_owned(),
        series,
    }
}

/// The calibration's figures and the JSON series they draw (the module
/// documentation lists the keys).
fn calibration_figures(f: &Fitted) -> Result<(Vec<Figure>, serde_json::Value), String> {
    let name = &f.measured.name;
    let points = &f.measured.static_points;
    let fitted = |p: &StaticPoint| f.fitted.contains(p);
    let (lo, hi) = points.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
        (a.min(p.rpm), b.max(p.rpm))
    });
    let rpm = grid(lo, hi, CURVE_POINTS);
    let curve = model_coefficients(&f.model, &rpm.iter().map(|&r| (r, 0.0)).collect::<Vec<_>>())?;
    let not_fitted = "measured, not fitted (below min_speed)";
    let measured = |c: fn(&StaticPoint) -> f64| points.iter().map(|p| (p.rpm, c(p), fitted(p))).collect::<Vec<_>>();
    let mut figures = vec![Figure {
        title: format!("Static thrust and power coefficients of the {name} against rotor speed"),
        panels: vec![
            fit_panel(
                "rotor speed [rpm]",
                "thrust coefficient C_T",
                &measured(|p| p.ct),
                not_fitted,
                rpm.iter().zip(&curve).map(|(r, c)| (*r, c.0)).collect(),
            ),
            fit_panel(
                "rotor speed [rpm]",
                "power coefficient C_P",
                &measured(|p| p.cp),
                not_fitted,
                rpm.iter().zip(&curve).map(|(r, c)| (*r, c.1)).collect(),
            ),
        ],
    }];
    let mut json = serde_json::Map::new();
    json.insert(
        "static_points".into(),
        points
            .iter()
            .map(|p| serde_json::json!({"rpm": p.rpm, "ct": p.ct, "cp": p.cp, "fitted": fitted(p)}))
            .collect(),
    );
    json.insert(
        "static_model".into(),
        serde_json::json!({"rpm": rpm, "ct": curve.iter().map(|c| c.0).collect::<Vec<_>>(),
                           "cp": curve.iter().map(|c| c.1).collect::<Vec<_>>()}),
    );
    // the sweeps: predicted, never fitted
    let mut sweeps_json = Vec::new();
    // the predictions are the sweeps' points in order, sweep by sweep
    let mut predictions = f.predictions.as_slice();
    for s in &f.measured.sweeps {
        let (predicted, rest) = predictions.split_at(s.points.len().min(predictions.len()));
        predictions = rest;
        let j_max = s.points.iter().map(|p| p.j).fold(0.0, f64::max);
        let j = grid(0.0, j_max, CURVE_POINTS);
        let curve = model_coefficients(&f.model, &j.iter().map(|&x| (s.rpm, x)).collect::<Vec<_>>())?;
        // the line at J_MAX, across the measured and predicted values
        let judged = |values: Vec<f64>| {
            let (a, b) = values
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(*x), b.max(*x)));
            Series {
                label: format!("J = {J_MAX}: the error is judged up to here"),
                style: Style::Line {
                    colour: GREY,
                    width: 1.0,
                    dash: Some("4 3"),
                },
                points: vec![(J_MAX, a), (J_MAX, b)],
            }
        };
        let panel = |y_label: &str, c: fn(&SweepPoint) -> f64, m: fn(&(f64, f64)) -> f64| {
            let mut p = fit_panel(
                "advance ratio J",
                y_label,
                &s.points.iter().map(|p| (p.j, c(p), false)).collect::<Vec<_>>(),
                "measured (not fitted)",
                j.iter().zip(&curve).map(|(x, c)| (*x, m(c))).collect(),
            );
            p.series[0].label = "calibrated model (predicted)".into();
            if j_max > J_MAX {
                p.series
                    .push(judged(s.points.iter().map(c).chain(curve.iter().map(m)).collect()));
            }
            p
        };
        figures.push(Figure {
            title: format!(
                "Advance-ratio sweep of the {name} at {:.0} rpm: predicted, never fitted",
                s.rpm
            ),
            panels: vec![
                panel("thrust coefficient C_T", |p| p.ct, |c| c.0),
                panel("power coefficient C_P", |p| p.cp, |c| c.1),
            ],
        });
        sweeps_json.push(serde_json::json!({
            "rpm": s.rpm,
            "points": predicted.iter().map(|p| serde_json::json!({
                "j": p.measured.j, "ct": p.measured.ct, "cp": p.measured.cp, "ct_model": p.ct, "cp_model": p.cp,
            })).collect::<Vec<_>>(),
            "model": {"j": j, "ct": curve.iter().map(|c| c.0).collect::<Vec<_>>(), "cp": curve.iter().map(|c| c.1).collect::<Vec<_>>()},
        }));
    }
    json.insert("sweeps".into(), sweeps_json.into());
    // a thrust stand's rows, in newtons and newton-metres
    if let Some(rows) = &f.stand {
        let d = f.measured.diameter;
        // the rows' coefficients were computed as C_T = T/(ρ n² D⁴) with the
        // stand's density, row by row in order: ρ follows from any row
        let n2 = |rpm: f64| (rpm / 60.0).powi(2);
        let rho = rows
            .first()
            .zip(points.first())
            .map(|(r, p)| r.thrust / (p.ct * n2(r.rpm) * d.powi(4)))
            .ok_or("the thrust stand has no rows")?;
        let thrust = |rpm: f64, ct: f64| ct * rho * n2(rpm) * d.powi(4);
        let torque = |rpm: f64, cp: f64| cp * rho * n2(rpm) * d.powi(5) / (2.0 * std::f64::consts::PI);
        let row_fitted: Vec<bool> = points.iter().map(fitted).collect();
        let model_t: Vec<(f64, f64)> = rpm.iter().zip(&curve).map(|(r, c)| (*r, thrust(*r, c.0))).collect();
        let model_q: Vec<(f64, f64)> = rpm.iter().zip(&curve).map(|(r, c)| (*r, torque(*r, c.1))).collect();
        let measured_t: Vec<_> = rows
            .iter()
            .zip(&row_fitted)
            .map(|(r, k)| (r.rpm, r.thrust, *k))
            .collect();
        let measured_q: Vec<_> = rows
            .iter()
            .zip(&row_fitted)
            .map(|(r, k)| (r.rpm, r.torque, *k))
            .collect();
        let label = format!("calibrated model at the stand's ρ = {rho:.3} kg/m³");
        let mut pt = fit_panel(
            "rotor speed [rpm]",
            "thrust [N]",
            &measured_t,
            not_fitted,
            model_t.clone(),
        );
        let mut pq = fit_panel(
            "rotor speed [rpm]",
            "torque [N·m]",
            &measured_q,
            not_fitted,
            model_q.clone(),
        );
        pt.series[0].label.clone_from(&label);
        pq.series[0].label = label;
        figures.push(Figure {
            title: format!("Thrust-stand rows of the {name}: thrust and torque against rotor speed"),
            panels: vec![pt, pq],
        });
        json.insert(
            "thrust_stand_rows".into(),
            rows.iter()
                .zip(&row_fitted)
                .map(|(r, k)| serde_json::json!({"rpm": r.rpm, "thrust": r.thrust, "torque": r.torque, "fitted": k}))
                .collect(),
        );
        json.insert(
            "thrust_stand_model".into(),
            serde_json::json!({"density": rho, "rpm": rpm,
                               "thrust": model_t.iter().map(|p| p.1).collect::<Vec<_>>(),
                               "torque": model_q.iter().map(|p| p.1).collect::<Vec<_>>()}),
        );
    }
    Ok((figures, serde_json::Value::Object(json)))
}

/// A flight's trace as JSON (the module documentation's `series`).
fn series_json(o: &Outcome) -> serde_json::Value {
    serde_json::json!({
        "time_step": specifications::TRACE_STEP,
        "time": o.trace.time,
        "signals": o.trace.signals.iter().map(|s| (s.name.to_owned(), serde_json::json!({"unit": s.unit, "values": s.values})))
            .collect::<serde_json::Map<_, _>>(),
    })
}

/// A signal's words and its display: (name, unit shown, factor from SI).
fn display(signal: &str, unit: &'static str) -> (&'static str, &'static str, f64) {
    let name = match signal {
        "altitude" => "altitude h",
        "psi" => "azimuth ψ",
        "horizontal_speed" => "horizontal speed",
        "v_n" => "velocity north v_n",
        "v_e" => "velocity east v_e",
        "climb_rate" => "climb rate −v_d",
        _ => "signal",
    };
    if unit == "rad" {
        (name, "deg", 180.0 / std::f64::consts::PI)
    } else {
        (name, unit, 1.0)
    }
}

/// The title of a flight's figure.
pub fn specification_title(o: &Outcome) -> String {
    format!(
        "Step specification \u{201c}{}\u{201d}: {}",
        o.name,
        if o.met { "met" } else { "missed" }
    )
}

/// The figure of a flight: a panel per signal judged, the signal and its
/// reference less the datum over the window, the limits drawn.
fn specification_figure(o: &Outcome) -> Result<Figure, String> {
    let t = &o.trace.time;
    let mut panels = Vec::new();
    for j in &o.judged {
        let signal = o
            .trace
            .signal(j.signal)
            .ok_or_else(|| format!("{}: no signal {} in its trace", o.name, j.signal))?;
        let (name, unit, k) = display(j.signal, signal.unit);
        let shown = |x: f64| k * (x - j.datum);
        let inside = |time: f64| time >= j.window.0 - 1e-9 && time <= j.window.1 + 1e-9;
        let line = |values: &[f64]| -> Vec<(f64, f64)> {
            t.iter()
                .zip(values)
                .filter(|(time, _)| inside(**time))
                .map(|(time, x)| (*time, shown(*x)))
                .collect()
        };
        let mut series = Vec::new();
        if let Some(r) = j.reference {
            let reference = o
                .trace
                .signal(r)
                .ok_or_else(|| format!("{}: no signal {r} in its trace", o.name))?;
            series.push(Series {
                label: "reference (the autopilot's demand or hold)".into(),
                style: Style::Line {
                    colour: GREY,
                    width: 1.3,
                    dash: Some("6 4"),
                },
                points: line(&reference.values),
            });
        }
        series.push(Series {
            label: "flown".into(),
            style: Style::Line {
                colour: BLUE,
                width: 1.6,
                dash: None,
            },
            points: line(&signal.values),
        });
        for (n, l) in j.limits.iter().enumerate() {
            let colour = LIMIT_COLOURS[n % LIMIT_COLOURS.len()];
            let bounds: Vec<f64> = [l.lower, l.upper].into_iter().flatten().map(shown).collect();
            if l.from == l.to {
                // at an instant: a bar across the band, capped at its bounds
                // (one-sided: from the bound to the signal's last value)
                let (lo, hi) = match (l.lower, l.upper) {
                    (Some(a), Some(b)) => (shown(a), shown(b)),
                    (Some(b), None) | (None, Some(b)) => {
                        let at = line(&signal.values).last().map_or(shown(b), |p| p.1);
                        (at.min(shown(b)), at.max(shown(b)))
                    }
                    (None, None) => continue,
                };
                series.push(Series {
                    label: format!("limit: {}", l.what),
                    style: Style::Line {
                        colour,
                        width: 2.0,
                        dash: None,
                    },
                    points: vec![(l.from, lo), (l.from, hi)],
                });
                series.push(Series {
                    label: String::new(),
                    style: Style::Markers {
                        colour,
                        shape: Shape::Bar,
                        filled: true,
                    },
                    points: bounds.iter().map(|b| (l.from, *b)).collect(),
                });
            } else {
                for b in bounds {
                    series.push(Series {
                        label: format!("limit: {}", l.what),
                        style: Style::Line {
                            colour,
                            width: 1.4,
                            dash: Some(if n == 0 { "3 3" } else { "8 3 2 3" }),
                        },
                        points: vec![(l.from, b), (l.to, b)],
                    });
                }
            }
        }
        let y_label = if j.datum_name.is_empty() {
            format!("{name} [{unit}]")
        } else {
            format!("{name} \u{2212} {:.4} {} [{unit}]", j.datum, signal.unit)
        };
        panels.push(Panel {
            x_label: "time [s]".into(),
            y_label,
            series,
        });
    }
    Ok(Figure {
        title: specification_title(o),
        panels,
    })
}

/// The caption under a flight's figure: its figures and the datums.
fn specification_caption(o: &Outcome) -> String {
    let mut c = format!("{}.", o.figures);
    for j in o.judged.iter().filter(|j| !j.datum_name.is_empty()) {
        let (name, _, _) = display(j.signal, "");
        let _ = write!(c, " The {name} is drawn less {:.4} m, {}.", j.datum, j.datum_name);
    }
    c
}
