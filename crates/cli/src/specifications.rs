//! The autopilot's step specifications, flown in-process on a plant and an
//! autopilot (the paper's pair, or a vehicle's with its tuned autopilot):
//! the specifications the paper's autopilot meets on the paper's vehicle,
//! each flight's figures and whether it met them.
//!
//! | flight | specification |
//! |---|---|
//! | hover, 3 % heavier than trimmed, tilted start | after 5 s: altitude within 1 cm and azimuth within 0.1° for 30 s |
//! | rotor 1 commanded 6.7 % of the hover speed faster for 10 s | after it: altitude within 1 cm, azimuth within 0.1°, speed below 5 cm/s |
//! | 5 m/s forward and lateral steps | settling (10 %) within 5 s, overshoot below 20 %, altitude within 0.5 m |
//! | 90° azimuth step | settling (10 %) within 5 s, overshoot below 20 % |
//! | 2 m/s climb for 5 s, then hold | settling (10 %) within 5 s, the hold is the altitude where the demand returned to zero, within 1 cm 10 s later |

use quadrotor_autopilot::Autopilot;
use quadrotor_plant::Quadrotor;

use crate::closed_loop::{get_real, set_real, ClosedLoop, QuadrotorLoop};

/// The communication step of the flights \[s\].
pub const H: f64 = 1e-3;

/// The start altitude of the flights \[m\].
pub const ALTITUDE: f64 = 50.0;

/// Step-response figures of a signal towards `target` from `start`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepFigures {
    /// Largest excess over the target, as a fraction of the step.
    pub overshoot: f64,
    /// Time after the step until the signal stays within the band \[s\].
    pub settling_time: f64,
}

/// The step figures of `samples` (t, y) for a step at `t_step` from `start`
/// to `target`, settling band `band` (a fraction of the step).
pub fn step_figures(samples: &[(f64, f64)], t_step: f64, start: f64, target: f64, band: f64) -> StepFigures {
    let span = target - start;
    let mut overshoot: f64 = 0.0;
    let mut settling_time = 0.0;
    for &(t, y) in samples {
        if t < t_step {
            continue;
        }
        overshoot = overshoot.max((y - target) / span);
        if ((y - target) / span).abs() > band {
            settling_time = t - t_step;
        }
    }
    StepFigures {
        overshoot,
        settling_time,
    }
}

/// One flight's figures and verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// The flight.
    pub name: &'static str,
    /// Its figures, in words with units.
    pub figures: String,
    /// (figure name, value) for the JSON report.
    pub values: Vec<(&'static str, f64)>,
    /// Did it meet the specification?
    pub met: bool,
}

/// A pair to fly: the plant (with its parameters) and the autopilot.
pub struct Pair<'a> {
    /// The plant, its initial conditions to be set by the flights.
    pub plant: &'a Quadrotor,
    /// The autopilot.
    pub autopilot: &'a Autopilot,
}

impl Pair<'_> {
    fn closed_loop(&self, adjust: impl FnOnce(&mut Quadrotor)) -> Result<QuadrotorLoop, String> {
        let mut q = self.plant.clone();
        set_real(&mut q, "z0", -ALTITUDE)?;
        adjust(&mut q);
        ClosedLoop::new(q, self.autopilot.clone(), H)
    }
}

/// Run until `t_end`, calling `each` after every step.
pub fn run_until(cl: &mut QuadrotorLoop, t_end: f64, mut each: impl FnMut(&QuadrotorLoop)) -> Result<(), String> {
    let n = (t_end / H).round() as u64;
    while cl.steps() < n {
        cl.step()?;
        each(cl);
    }
    Ok(())
}

/// The wrapped azimuth error.
fn psi(cl: &QuadrotorLoop) -> Result<f64, String> {
    Ok(conventions::wrap_angle(cl.plant_output("psi")?))
}

/// Hover with a plant 3 % heavier than the autopilot's trim and a tilted
/// start.
pub fn hover(p: &Pair) -> Result<Outcome, String> {
    let mut cl = p.closed_loop(|q| {
        if let Ok(m) = get_real(q, "mass") {
            let _ = set_real(q, "mass", m * 1.03);
        }
        let _ = set_real(q, "phi0", 0.03);
        let _ = set_real(q, "theta0", -0.02);
    })?;
    run_until(&mut cl, 5.0, |_| {})?;
    let h_hold = cl.controller_output("altitude_hold")?;
    let (mut dh, mut dpsi) = (0.0f64, 0.0f64);
    let mut fault = None;
    run_until(&mut cl, 35.0, |cl| {
        dh = dh.max((cl.altitude() - h_hold).abs());
        match psi(cl) {
            Ok(x) => dpsi = dpsi.max(x.abs()),
            Err(e) => fault = Some(e),
        }
    })?;
    if let Some(e) = fault {
        return Err(e);
    }
    Ok(Outcome {
        name: "hover",
        figures: format!("max |dh| {dh:.2e} m, max |dpsi| {:.2e} deg", dpsi.to_degrees()),
        values: vec![("max_altitude_error", dh), ("max_azimuth_error", dpsi)],
        met: dh < 0.01 && dpsi < 0.1f64.to_radians(),
    })
}

/// Rotor 1 commanded faster for 10 s: 40 rad/s on the paper's vehicle
/// (6.7 % of its hover speed), the same share of `omega_hover` on another.
pub fn rotor_disturbance(p: &Pair) -> Result<Outcome, String> {
    let omega_hover = get_real(p.autopilot, "omega_hover")?;
    let offset = 40.0 * omega_hover / 600.0;
    let mut cl = p.closed_loop(|_| {})?;
    run_until(&mut cl, 1.0, |_| {})?;
    cl.set_command_offsets(vec![("omega_cmd_1".into(), offset)]);
    run_until(&mut cl, 11.0, |_| {})?;
    let (dh, dpsi, v) = ((cl.altitude() - ALTITUDE).abs(), psi(&cl)?.abs(), cl.horizontal_speed());
    Ok(Outcome {
        name: "rotor disturbance",
        figures: format!(
            "+{offset:.1} rad/s on rotor 1 for 10 s: then dh {dh:.2e} m, dpsi {:.2e} deg, speed {v:.2e} m/s",
            dpsi.to_degrees()
        ),
        values: vec![("altitude_error", dh), ("azimuth_error", dpsi), ("speed", v)],
        met: dh < 0.01 && dpsi < 0.1f64.to_radians() && v < 0.05,
    })
}

/// A 5 m/s step of `u_ref` (or `v_ref`).
pub fn velocity_step(p: &Pair, lateral: bool) -> Result<Outcome, String> {
    let mut cl = p.closed_loop(|_| {})?;
    run_until(&mut cl, 1.0, |_| {})?;
    cl.set_controller(if lateral { "v_ref" } else { "u_ref" }, 5.0)?;
    let mut samples = Vec::new();
    let mut dh = 0.0f64;
    let signal = if lateral { "v_e" } else { "v_n" };
    run_until(&mut cl, 11.0, |cl| {
        if let Ok(v) = cl.plant_output(signal) {
            samples.push((cl.time(), v));
        }
        dh = dh.max((cl.altitude() - ALTITUDE).abs());
    })?;
    let f = step_figures(&samples, 1.0, 0.0, 5.0, 0.1);
    Ok(Outcome {
        name: if lateral {
            "lateral 5 m/s step"
        } else {
            "forward 5 m/s step"
        },
        figures: format!(
            "settling (10 %) {:.2} s, overshoot {:.1} %, max |dh| {dh:.3} m",
            f.settling_time,
            100.0 * f.overshoot
        ),
        values: vec![
            ("settling_time", f.settling_time),
            ("overshoot", f.overshoot),
            ("max_altitude_error", dh),
        ],
        met: f.settling_time < 5.0 && f.overshoot < 0.2 && dh < 0.5,
    })
}

/// A 90° azimuth step.
pub fn azimuth_step(p: &Pair) -> Result<Outcome, String> {
    let mut cl = p.closed_loop(|_| {})?;
    run_until(&mut cl, 1.0, |_| {})?;
    cl.set_controller("psi_ref", std::f64::consts::FRAC_PI_2)?;
    let mut samples = Vec::new();
    let mut dh = 0.0f64;
    run_until(&mut cl, 9.0, |cl| {
        if let Ok(x) = cl.plant_output("psi") {
            samples.push((cl.time(), x));
        }
        dh = dh.max((cl.altitude() - ALTITUDE).abs());
    })?;
    let f = step_figures(&samples, 1.0, 0.0, std::f64::consts::FRAC_PI_2, 0.1);
    Ok(Outcome {
        name: "90 deg azimuth step",
        figures: format!(
            "settling (10 %) {:.2} s, overshoot {:.1} %, max |dh| {dh:.3} m",
            f.settling_time,
            100.0 * f.overshoot
        ),
        values: vec![
            ("settling_time", f.settling_time),
            ("overshoot", f.overshoot),
            ("max_altitude_error", dh),
        ],
        met: f.settling_time < 5.0 && f.overshoot < 0.2,
    })
}

/// A 2 m/s climb for 5 s, then hold.
pub fn climb_and_hold(p: &Pair) -> Result<Outcome, String> {
    let mut cl = p.closed_loop(|_| {})?;
    run_until(&mut cl, 1.0, |_| {})?;
    cl.set_controller("climb_rate_ref", 2.0)?;
    let mut climb = Vec::new();
    run_until(&mut cl, 6.0, |cl| {
        if let Ok(vd) = cl.plant_output("v_d") {
            climb.push((cl.time(), -vd));
        }
    })?;
    cl.set_controller("climb_rate_ref", 0.0)?;
    let latched = cl.altitude();
    let mut rise = 0.0f64;
    run_until(&mut cl, 16.0, |cl| rise = rise.max(cl.altitude() - latched))?;
    let f = step_figures(&climb, 1.0, 0.0, 2.0, 0.1);
    let hold = cl.controller_output("altitude_hold")?;
    let error = cl.altitude() - hold;
    Ok(Outcome {
        name: "climb 2 m/s and hold",
        figures: format!(
            "settling {:.2} s, overshoot {:.1} %; hold {hold:.3} m (latched {latched:.3} m), rise past it {rise:.3} m, final error {error:.2e} m",
            f.settling_time,
            100.0 * f.overshoot
        ),
        values: vec![("settling_time", f.settling_time), ("overshoot", f.overshoot), ("final_error", error)],
        met: f.settling_time < 5.0 && hold == latched && error.abs() < 0.01,
    })
}

/// Every flight of the table above.
pub fn all(p: &Pair) -> Result<Vec<Outcome>, String> {
    Ok(vec![
        hover(p)?,
        rotor_disturbance(p)?,
        velocity_step(p, false)?,
        velocity_step(p, true)?,
        azimuth_step(p)?,
        climb_and_hold(p)?,
    ])
}
