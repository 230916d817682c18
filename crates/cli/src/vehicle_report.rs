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

use std::fmt::Write as _;

use quadrotor_linear::{linearize, mode_table, modes, trim, FlightCondition};
use rotor_aero::RotorCondition;
use vehicle::CalibrationOutcome;

use crate::autopilot_tuning::Tuning;
use crate::closed_loop::get_real;
use crate::specifications::{self, Outcome, Pair};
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

/// Build the report.
pub fn report(vp: &VehiclePlant, tuning: &Tuning, map_seconds: f64) -> Result<Report, String> {
    let v = &vp.vehicle;
    // calibration
    let (calibration_json, calibration_html, sweep_ct_rms) = match &v.calibration {
        CalibrationOutcome::Uncalibrated => (
            serde_json::json!({ "calibrated": false }),
            "<p><b>Uncalibrated</b>: no measurements were given, the propeller model uses the airfoil polars as they are.</p>".to_owned(),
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
            (
                serde_json::json!({
                    "calibrated": true,
                    "measured": f.measured.name,
                    "carried_over": f.carried_over,
                    "points_fitted": f.fitted.len(),
                    "ct_rms": r.ct_rms, "ct_max": r.ct_max, "cp_rms": r.cp_rms, "cp_max": r.cp_max,
                    "sweeps_ct_rms_j_le_0_4": rms,
                    "sweeps_ct_worst_j_le_0_4": if rms.is_some() { Some(worst) } else { None },
                    "thrust_stand": f.stand.is_some(),
                }),
                h,
                rms,
            )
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
    let names: Vec<String> = l.states.iter().map(|s| s.name.clone()).collect();
    let m = modes(&l.a, &names);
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
            "effectiveness_ratio": { "roll": pe.roll / me.roll, "pitch": pe.pitch / me.pitch, "yaw": pe.yaw / me.yaw, "climb": pe.climb / me.climb },
            "thrust_model_fit": { "max": tuning.thrust_fit.0, "rms": tuning.thrust_fit.1 },
            "motor_time_constant": { "paper": tuning.motor_time_constant.0, "vehicle": tuning.motor_time_constant.1 },
        },
        "specifications": specs.iter().map(|o| serde_json::json!({
            "flight": o.name, "met": o.met, "figures": o.figures,
            "values": o.values.iter().map(|(k, x)| (k.to_string(), serde_json::json!(x))).collect::<serde_json::Map<_, _>>(),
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
         td,th{{border:1px solid #bbb;padding:2px 6px;text-align:right}}pre{{background:#f4f4f4;padding:0.5em;overflow:auto}}</style></head><body>\n\
         <h1>{name}</h1><p>{}</p><p>From <code>{}</code>.</p>",
        esc(&v.description),
        esc(&v.file.display().to_string()),
        name = esc(&v.name)
    );
    let _ = writeln!(
        h,
        "<h2>Vehicle</h2><table><tr><th>mass</th><td>{:.4} kg{}</td></tr><tr><th>inertia</th><td>{:.4e}, {:.4e}, {:.4e} kg·m²</td></tr>\
         <tr><th>arm</th><td>{:.3} m</td></tr><tr><th>propeller</th><td>{}, {} blades, {:.3} in ({})</td></tr>\
         <tr><th>motor</th><td>{:.0} rad/s, lag {:.3} s</td></tr></table>",
        v.airframe.mass,
        if v.airframe.from_components { " (from the components)" } else { "" },
        v.airframe.inertia[0],
        v.airframe.inertia[1],
        v.airframe.inertia[2],
        v.airframe.arm_length,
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
        "<h2>Load map</h2><p>{} nodes, generated in {map_seconds:.1} s. Against the blade-element model at {ACCURACY_POINTS} random points of the envelope, relative to the hover values: thrust rms {:.2} %, max {:.2} %; torque rms {:.2} %, max {:.2} % (targets 1 % rms, 3 % max).</p>",
        vp.map_file.axes.len(),
        100.0 * map_accuracy[0],
        100.0 * map_accuracy[1],
        100.0 * map_accuracy[2],
        100.0 * map_accuracy[3]
    );
    let _ = writeln!(h, "<h2>Linear model at hover</h2><pre>{}</pre>", esc(&mode_text));
    let _ = write!(
        h,
        "<h2>Autopilot</h2><p>Gains scaled by the control effectiveness of the paper's vehicle over this one's (roll {:.3}, pitch {:.3}, yaw {:.3}, climb {:.3}); motor lag {:.3} s against the paper's {:.3} s; thrust model fitted to the map (max {:.1} %, rms {:.2} % over the evaluation region).</p><table><tr><th>parameter</th><th>value</th></tr>",
        pe.roll / me.roll,
        pe.pitch / me.pitch,
        pe.yaw / me.yaw,
        pe.climb / me.climb,
        tuning.motor_time_constant.1,
        tuning.motor_time_constant.0,
        100.0 * tuning.thrust_fit.0,
        100.0 * tuning.thrust_fit.1
    );
    for (n, x) in &tuning.values {
        let _ = write!(h, "<tr><td>{n}</td><td>{x:.6}</td></tr>");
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
    h.push_str("</table>\n</body></html>\n");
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
