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
//!
//! Each flight also returns its [`Trace`]: the signals it judged and their
//! references, sampled every [`TRACE_STEP`] (every tenth communication step)
//! from t = 0 to its end, recorded while it flies (reading the models'
//! outputs changes nothing: the figures and verdicts are those of the
//! flight alone), and the [`Judged`] signals with the specification's
//! [`Limit`]s, for figures. The signals, in SI units as the FMUs' variables
//! (angles in rad):
//!
//! | signal | unit | what |
//! |---|---|---|
//! | `altitude` | m | the plant's altitude h |
//! | `altitude_hold` | m | the autopilot's held altitude |
//! | `psi` | rad | the plant's azimuth (wrapped to (−π, π] in the hover and the rotor disturbance, as they judge it) |
//! | `psi_ref` | rad | the autopilot's azimuth demand |
//! | `horizontal_speed` | m/s | √(v_n² + v_e²) |
//! | `v_n`, `v_e` | m/s | the plant's velocity north and east |
//! | `u_ref`, `v_ref` | m/s | the autopilot's forward and lateral velocity demands |
//! | `climb_rate` | m/s | −v_d |
//! | `climb_rate_ref` | m/s | the autopilot's climb-rate demand |

use quadrotor_autopilot::Autopilot;
use quadrotor_plant::Quadrotor;

use crate::closed_loop::{get_real, set_real, ClosedLoop, QuadrotorLoop};

/// The communication step of the flights \[s\].
pub const H: f64 = 1e-3;

/// The start altitude of the flights \[m\].
pub const ALTITUDE: f64 = 50.0;

/// The sampling interval of the traces \[s\]: every [`DECIMATION`]th step.
pub const TRACE_STEP: f64 = 0.01;

/// Communication steps per trace sample (`TRACE_STEP / H`).
pub const DECIMATION: u64 = 10;

/// A flight's signals, sampled every [`TRACE_STEP`] from t = 0 to its end
/// (the module documentation lists them).
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// The sample times \[s\]: sample i at i·[`TRACE_STEP`] (written as
    /// i/100, the nearest double).
    pub time: Vec<f64>,
    /// The signals, one value per sample time.
    pub signals: Vec<Signal>,
}

impl Trace {
    /// The signal named `name`.
    pub fn signal(&self, name: &str) -> Option<&Signal> {
        self.signals.iter().find(|s| s.name == name)
    }
}

/// One signal of a [`Trace`].
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    /// Its name (the module documentation's table).
    pub name: &'static str,
    /// Its unit (SI; angles in rad).
    pub unit: &'static str,
    /// One value per sample time.
    pub values: Vec<f64>,
}

/// A signal a flight judged, with its reference and the specification's
/// limits: what its figure draws.
#[derive(Debug, Clone, PartialEq)]
pub struct Judged {
    /// The trace's signal.
    pub signal: &'static str,
    /// The trace's signal it is to follow, when there is one.
    pub reference: Option<&'static str>,
    /// The value the specification measures the signal from, in its unit
    /// (the altitude held, or 0): a figure draws the signal, its
    /// reference and its limits less it, so that a centimetre band shows.
    pub datum: f64,
    /// What the datum is, in words (empty for 0).
    pub datum_name: &'static str,
    /// The time window the figure shows \[s\].
    pub window: (f64, f64),
    /// The limits of the specification on the signal.
    pub limits: Vec<Limit>,
}

/// A band the specification keeps a signal in: from `lower` to `upper`
/// (absolute, in the signal's unit; `None`: no bound on that side) at every
/// sample from `from` to `to` \[s\] (`from == to`: at that instant alone).
#[derive(Debug, Clone, PartialEq)]
pub struct Limit {
    /// What it is, in words with its figure ("settling band ±10 %").
    pub what: String,
    /// Lower bound.
    pub lower: Option<f64>,
    /// Upper bound.
    pub upper: Option<f64>,
    /// First time it applies \[s\].
    pub from: f64,
    /// Last time it applies \[s\].
    pub to: f64,
}

impl Limit {
    fn band(what: impl Into<String>, centre: f64, half_width: f64, from: f64, to: f64) -> Limit {
        Limit {
            what: what.into(),
            lower: Some(centre - half_width),
            upper: Some(centre + half_width),
            from,
            to,
        }
    }

    /// The settling band (±`band` of the step around `target`) from the
    /// step's settling deadline `t_step + settle` to `t_end`, and the
    /// overshoot limit (`overshoot` of the step past the target) over
    /// `[t_step, t_end]`, of a step from 0 to `target`.
    fn step(target: f64, t_step: f64, t_end: f64, settle: f64, band: f64, overshoot: Option<f64>) -> Vec<Limit> {
        let when = if t_step + settle < t_end { "from" } else { "at" };
        let mut v = vec![Limit::band(
            format!(
                "settling band ±{:.0} % {when} {settle:.0} s after the step",
                100.0 * band
            ),
            target,
            band * target,
            t_step + settle,
            t_end,
        )];
        if let Some(o) = overshoot {
            v.push(Limit {
                what: format!("overshoot limit {:.0} %", 100.0 * o),
                lower: None,
                upper: Some(target * (1.0 + o)),
                from: t_step,
                to: t_end,
            });
        }
        v
    }
}

/// A signal recorded by a [`Recorder`]: (name, unit, how it is read).
type Probe = (&'static str, &'static str, fn(&QuadrotorLoop) -> Result<f64, String>);

const P_ALTITUDE: Probe = ("altitude", "m", |cl| Ok(cl.altitude()));
const P_ALTITUDE_HOLD: Probe = ("altitude_hold", "m", |cl| cl.controller_output("altitude_hold"));
const P_PSI_WRAPPED: Probe = ("psi", "rad", psi);
const P_PSI: Probe = ("psi", "rad", |cl| cl.plant_output("psi"));
const P_PSI_REF: Probe = ("psi_ref", "rad", |cl| cl.controller_output("psi_ref"));
const P_SPEED: Probe = ("horizontal_speed", "m/s", |cl| Ok(cl.horizontal_speed()));
const P_V_N: Probe = ("v_n", "m/s", |cl| cl.plant_output("v_n"));
const P_V_E: Probe = ("v_e", "m/s", |cl| cl.plant_output("v_e"));
const P_U_REF: Probe = ("u_ref", "m/s", |cl| cl.controller_output("u_ref"));
const P_V_REF: Probe = ("v_ref", "m/s", |cl| cl.controller_output("v_ref"));
const P_CLIMB: Probe = ("climb_rate", "m/s", |cl| Ok(-cl.plant_output("v_d")?));
const P_CLIMB_REF: Probe = ("climb_rate_ref", "m/s", |cl| cl.controller_output("climb_rate_ref"));

/// Records a flight's [`Trace`]: its probes at t = 0 and after every
/// [`DECIMATION`]th step.
struct Recorder {
    probes: Vec<Probe>,
    trace: Trace,
    fault: Option<String>,
}

impl Recorder {
    /// A recorder of `probes`, its first sample taken now (t = 0).
    fn new(probes: &[Probe], cl: &QuadrotorLoop) -> Result<Recorder, String> {
        let mut r = Recorder {
            probes: probes.to_vec(),
            trace: Trace {
                time: Vec::new(),
                signals: probes
                    .iter()
                    .map(|&(name, unit, _)| Signal {
                        name,
                        unit,
                        values: Vec::new(),
                    })
                    .collect(),
            },
            fault: None,
        };
        r.sample(cl);
        r.fault.take().map_or(Ok(r), Err)
    }

    /// Sample when the step count is a multiple of [`DECIMATION`].
    fn sample(&mut self, cl: &QuadrotorLoop) {
        let k = cl.steps();
        if !k.is_multiple_of(DECIMATION) || self.fault.is_some() {
            return;
        }
        let i = k / DECIMATION;
        self.trace.time.push(i as f64 / (1.0 / TRACE_STEP).round());
        for (s, (name, _, read)) in self.trace.signals.iter_mut().zip(&self.probes) {
            match read(cl) {
                Ok(x) => s.values.push(x),
                Err(e) => {
                    self.fault = Some(format!("recording {name}: {e}"));
                    return;
                }
            }
        }
    }

    /// The trace, or the first fault reading it.
    fn finish(self) -> Result<Trace, String> {
        self.fault.map_or(Ok(self.trace), Err)
    }
}

/// [`run_until`] `t_end`, calling `each` and sampling `rec` after every
/// step.
fn fly(
    cl: &mut QuadrotorLoop,
    t_end: f64,
    rec: &mut Recorder,
    mut each: impl FnMut(&QuadrotorLoop),
) -> Result<(), String> {
    run_until(cl, t_end, |cl| {
        each(cl);
        rec.sample(cl);
    })
}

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
    /// The flight's signals, every [`TRACE_STEP`].
    pub trace: Trace,
    /// The signals judged, with the specification's limits.
    pub judged: Vec<Judged>,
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

/// The altitude limit of the hover, the rotor disturbance and the hold \[m\].
const ALTITUDE_LIMIT: f64 = 0.01;

/// The altitude limit of the velocity steps \[m\].
const STEP_ALTITUDE_LIMIT: f64 = 0.5;

/// The horizontal-speed limit after the rotor disturbance \[m/s\].
const SPEED_LIMIT: f64 = 0.05;

/// The settling time limit of the steps \[s\].
const SETTLING_LIMIT: f64 = 5.0;

/// The settling band of the steps, a fraction of the step.
const SETTLING_BAND: f64 = 0.1;

/// The overshoot limit of the steps, a fraction of the step.
const OVERSHOOT_LIMIT: f64 = 0.2;

/// The azimuth limit of the hover and the rotor disturbance \[rad\] (0.1°).
fn azimuth_limit() -> f64 {
    0.1f64.to_radians()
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
    let mut rec = Recorder::new(&[P_ALTITUDE, P_ALTITUDE_HOLD, P_PSI_WRAPPED, P_PSI_REF], &cl)?;
    fly(&mut cl, 5.0, &mut rec, |_| {})?;
    let h_hold = cl.controller_output("altitude_hold")?;
    let (mut dh, mut dpsi) = (0.0f64, 0.0f64);
    let mut fault = None;
    fly(&mut cl, 35.0, &mut rec, |cl| {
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
        met: dh < ALTITUDE_LIMIT && dpsi < azimuth_limit(),
        trace: rec.finish()?,
        judged: vec![
            Judged {
                signal: "altitude",
                reference: Some("altitude_hold"),
                datum: h_hold,
                datum_name: "the altitude held at 5 s",
                window: (0.0, 35.0),
                limits: vec![Limit::band("within 1 cm after 5 s", h_hold, ALTITUDE_LIMIT, 5.0, 35.0)],
            },
            Judged {
                signal: "psi",
                reference: Some("psi_ref"),
                datum: 0.0,
                datum_name: "",
                window: (0.0, 35.0),
                limits: vec![Limit::band("within 0.1° after 5 s", 0.0, azimuth_limit(), 5.0, 35.0)],
            },
        ],
    })
}

/// Rotor 1 commanded faster for 10 s: 40 rad/s on the paper's vehicle
/// (6.7 % of its hover speed), the same share of `omega_hover` on another.
pub fn rotor_disturbance(p: &Pair) -> Result<Outcome, String> {
    let omega_hover = get_real(p.autopilot, "omega_hover")?;
    let offset = 40.0 * omega_hover / 600.0;
    let mut cl = p.closed_loop(|_| {})?;
    let mut rec = Recorder::new(&[P_ALTITUDE, P_PSI_WRAPPED, P_PSI_REF, P_SPEED], &cl)?;
    fly(&mut cl, 1.0, &mut rec, |_| {})?;
    cl.set_command_offsets(vec![("omega_cmd_1".into(), offset)]);
    fly(&mut cl, 11.0, &mut rec, |_| {})?;
    let (dh, dpsi, v) = ((cl.altitude() - ALTITUDE).abs(), psi(&cl)?.abs(), cl.horizontal_speed());
    Ok(Outcome {
        name: "rotor disturbance",
        figures: format!(
            "+{offset:.1} rad/s on rotor 1 for 10 s: then dh {dh:.2e} m, dpsi {:.2e} deg, speed {v:.2e} m/s",
            dpsi.to_degrees()
        ),
        values: vec![("altitude_error", dh), ("azimuth_error", dpsi), ("speed", v)],
        met: dh < ALTITUDE_LIMIT && dpsi < azimuth_limit() && v < SPEED_LIMIT,
        trace: rec.finish()?,
        judged: vec![
            Judged {
                signal: "altitude",
                reference: None,
                datum: ALTITUDE,
                datum_name: "the start altitude",
                window: (0.0, 11.0),
                limits: vec![Limit::band("within 1 cm at 11 s", ALTITUDE, ALTITUDE_LIMIT, 11.0, 11.0)],
            },
            Judged {
                signal: "psi",
                reference: Some("psi_ref"),
                datum: 0.0,
                datum_name: "",
                window: (0.0, 11.0),
                limits: vec![Limit::band("within 0.1° at 11 s", 0.0, azimuth_limit(), 11.0, 11.0)],
            },
            Judged {
                signal: "horizontal_speed",
                reference: None,
                datum: 0.0,
                datum_name: "",
                window: (0.0, 11.0),
                limits: vec![Limit {
                    what: "below 5 cm/s at 11 s".into(),
                    lower: Some(0.0),
                    upper: Some(SPEED_LIMIT),
                    from: 11.0,
                    to: 11.0,
                }],
            },
        ],
    })
}

/// A 5 m/s step of `u_ref` (or `v_ref`).
pub fn velocity_step(p: &Pair, lateral: bool) -> Result<Outcome, String> {
    let mut cl = p.closed_loop(|_| {})?;
    let (signal, demand) = if lateral { (P_V_E, P_V_REF) } else { (P_V_N, P_U_REF) };
    let mut rec = Recorder::new(&[signal, demand, P_ALTITUDE], &cl)?;
    fly(&mut cl, 1.0, &mut rec, |_| {})?;
    cl.set_controller(demand.0, 5.0)?;
    let mut samples = Vec::new();
    let mut dh = 0.0f64;
    fly(&mut cl, 11.0, &mut rec, |cl| {
        if let Ok(v) = cl.plant_output(signal.0) {
            samples.push((cl.time(), v));
        }
        dh = dh.max((cl.altitude() - ALTITUDE).abs());
    })?;
    let f = step_figures(&samples, 1.0, 0.0, 5.0, SETTLING_BAND);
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
        met: f.settling_time < SETTLING_LIMIT && f.overshoot < OVERSHOOT_LIMIT && dh < STEP_ALTITUDE_LIMIT,
        trace: rec.finish()?,
        judged: vec![
            Judged {
                signal: signal.0,
                reference: Some(demand.0),
                datum: 0.0,
                datum_name: "",
                window: (0.0, 11.0),
                limits: Limit::step(5.0, 1.0, 11.0, SETTLING_LIMIT, SETTLING_BAND, Some(OVERSHOOT_LIMIT)),
            },
            Judged {
                signal: "altitude",
                reference: None,
                datum: ALTITUDE,
                datum_name: "the start altitude",
                window: (0.0, 11.0),
                limits: vec![Limit::band(
                    "within 0.5 m after the step",
                    ALTITUDE,
                    STEP_ALTITUDE_LIMIT,
                    1.0,
                    11.0,
                )],
            },
        ],
    })
}

/// A 90° azimuth step.
pub fn azimuth_step(p: &Pair) -> Result<Outcome, String> {
    let mut cl = p.closed_loop(|_| {})?;
    let mut rec = Recorder::new(&[P_PSI, P_PSI_REF, P_ALTITUDE], &cl)?;
    fly(&mut cl, 1.0, &mut rec, |_| {})?;
    cl.set_controller("psi_ref", std::f64::consts::FRAC_PI_2)?;
    let mut samples = Vec::new();
    let mut dh = 0.0f64;
    fly(&mut cl, 9.0, &mut rec, |cl| {
        if let Ok(x) = cl.plant_output("psi") {
            samples.push((cl.time(), x));
        }
        dh = dh.max((cl.altitude() - ALTITUDE).abs());
    })?;
    let f = step_figures(&samples, 1.0, 0.0, std::f64::consts::FRAC_PI_2, SETTLING_BAND);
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
        met: f.settling_time < SETTLING_LIMIT && f.overshoot < OVERSHOOT_LIMIT,
        trace: rec.finish()?,
        judged: vec![Judged {
            signal: "psi",
            reference: Some("psi_ref"),
            datum: 0.0,
            datum_name: "",
            window: (0.0, 9.0),
            limits: Limit::step(
                std::f64::consts::FRAC_PI_2,
                1.0,
                9.0,
                SETTLING_LIMIT,
                SETTLING_BAND,
                Some(OVERSHOOT_LIMIT),
            ),
        }],
    })
}

/// A 2 m/s climb for 5 s, then hold.
pub fn climb_and_hold(p: &Pair) -> Result<Outcome, String> {
    let mut cl = p.closed_loop(|_| {})?;
    let mut rec = Recorder::new(&[P_CLIMB, P_CLIMB_REF, P_ALTITUDE, P_ALTITUDE_HOLD], &cl)?;
    fly(&mut cl, 1.0, &mut rec, |_| {})?;
    cl.set_controller("climb_rate_ref", 2.0)?;
    let mut climb = Vec::new();
    fly(&mut cl, 6.0, &mut rec, |cl| {
        if let Ok(vd) = cl.plant_output("v_d") {
            climb.push((cl.time(), -vd));
        }
    })?;
    cl.set_controller("climb_rate_ref", 0.0)?;
    let latched = cl.altitude();
    let mut rise = 0.0f64;
    fly(&mut cl, 16.0, &mut rec, |cl| rise = rise.max(cl.altitude() - latched))?;
    let f = step_figures(&climb, 1.0, 0.0, 2.0, SETTLING_BAND);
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
        met: f.settling_time < SETTLING_LIMIT && hold == latched && error.abs() < ALTITUDE_LIMIT,
        trace: rec.finish()?,
        judged: vec![
            Judged {
                signal: "climb_rate",
                reference: Some("climb_rate_ref"),
                datum: 0.0,
                datum_name: "",
                window: (0.0, 16.0),
                // the climb's samples end at 6 s, 5 s after the step: the
                // band holds at that instant
                limits: Limit::step(2.0, 1.0, 6.0, SETTLING_LIMIT, SETTLING_BAND, None),
            },
            Judged {
                signal: "altitude",
                reference: Some("altitude_hold"),
                datum: latched,
                datum_name: "the altitude where the demand returned to zero",
                window: (6.0, 16.0),
                limits: vec![Limit::band("within 1 cm of it at 16 s", latched, ALTITUDE_LIMIT, 16.0, 16.0)],
            },
        ],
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_trace_sample_is_every_decimation_th_step() {
        assert_eq!(DECIMATION as f64 * H, TRACE_STEP);
        assert_eq!((1.0 / TRACE_STEP).round(), 100.0);
    }

    #[test]
    fn a_step_limit_is_a_settling_band_and_an_overshoot_limit() {
        let l = Limit::step(5.0, 1.0, 11.0, SETTLING_LIMIT, SETTLING_BAND, Some(OVERSHOOT_LIMIT));
        assert_eq!(l.len(), 2);
        assert_eq!(
            (l[0].lower, l[0].upper, l[0].from, l[0].to),
            (Some(4.5), Some(5.5), 6.0, 11.0)
        );
        assert_eq!(l[0].what, "settling band ±10 % from 5 s after the step");
        assert_eq!((l[1].lower, l[1].upper, l[1].from), (None, Some(6.0), 1.0));
        // the climb's samples end at the deadline: the band at that instant
        let c = Limit::step(2.0, 1.0, 6.0, SETTLING_LIMIT, SETTLING_BAND, None);
        assert_eq!((c.len(), c[0].from, c[0].to), (1, 6.0, 6.0));
        assert_eq!(c[0].what, "settling band ±10 % at 5 s after the step");
    }
}
