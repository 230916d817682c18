//! An in-process co-simulation of Quadrotor and Autopilot through their
//! [`FmuModel`] implementations (the same code the FMUs run, without the C
//! ABI), and the evaluation manoeuvre of SPEC §6 with its integral square
//! errors.
//!
//! The pair is stepped as a Gauss–Seidel master does (and as the FMU tests
//! of `fmu-tests/` do): at each communication point t the plant's outputs
//! are passed to the autopilot's inputs of the same names, the autopilot
//! steps (its commands computed from the measurements at t), its
//! `omega_cmd_1…4` are passed to the plant, and the plant steps over
//! [t, t + h]. Time is t = k·h from the step index, never accumulated.
//!
//! This is what `cargo xtask evaluate` runs; the FMU tests check the same
//! figures through the packaged FMUs.

use crate::export::logging::MemoryLog;
use crate::export::FmuModel;
use crate::plant::Quadrotor;

use super::attitude_control::wrap_pi;
use super::autopilot::{Autopilot, Mode};

/// Plant and autopilot, connected by name.
#[derive(Debug, Clone)]
pub struct ClosedLoop {
    /// The plant.
    pub plant: Quadrotor,
    /// The autopilot.
    pub autopilot: Autopilot,
    /// Communication step [s].
    pub h: f64,
    /// Steps taken.
    pub steps: u64,
    /// Added to the autopilot's command of each rotor on its way to the plant
    /// [rad/s] (a disturbance; 0 by default).
    pub command_offset: [f64; 4],
    log: MemoryLog,
}

impl ClosedLoop {
    /// Initialize both models (after `setup` has set their parameters) and
    /// pass the plant's initial outputs to the autopilot.
    pub fn new(mut plant: Quadrotor, mut autopilot: Autopilot, h: f64) -> Result<ClosedLoop, String> {
        let mut log = MemoryLog::default();
        plant.exit_initialization(&mut log)?;
        let mut cl = ClosedLoop {
            plant,
            autopilot: Autopilot::default(),
            h,
            steps: 0,
            command_offset: [0.0; 4],
            log,
        };
        cl.connect_measurements(&mut autopilot);
        autopilot.exit_initialization(&mut cl.log)?;
        cl.autopilot = autopilot;
        Ok(cl)
    }

    fn connect_measurements(&self, ap: &mut Autopilot) {
        let p = &self.plant;
        let m = &mut ap.measured;
        m.v_ned = p.out.velocity_ned;
        m.rates = [p.body.rates.x, p.body.rates.y, p.body.rates.z];
        m.euler = p.out.euler;
        m.altitude = -p.body.position.z;
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.h
    }

    /// One communication step of the pair.
    pub fn step(&mut self) -> Result<(), String> {
        let t = self.time();
        let mut ap = std::mem::take(&mut self.autopilot);
        self.connect_measurements(&mut ap);
        let r = ap.do_step(t, self.h, &mut self.log);
        self.autopilot = ap;
        r?;
        for i in 0..4 {
            self.plant.omega_cmd[i] = self.autopilot.out.omega_cmd[i] + self.command_offset[i];
        }
        self.plant.do_step(t, self.h, &mut self.log)?;
        self.steps += 1;
        Ok(())
    }

    /// Altitude h = −z [m].
    pub fn altitude(&self) -> f64 {
        -self.plant.body.position.z
    }

    /// Horizontal speed [m/s].
    pub fn horizontal_speed(&self) -> f64 {
        self.plant.out.velocity_ned[0].hypot(self.plant.out.velocity_ned[1])
    }
}

/// SPEC §6: the attitude references of the evaluation manoeuvre [rad] at
/// time t [s] (φ_ref = θ_ref): 0 until 2 s, a 1 s ramp to 45°, held for 10 s,
/// a 1 s ramp back to 0 (3–13 s hold, 13–14 s ramp down).
pub fn manoeuvre_reference(t: f64) -> f64 {
    let peak = std::f64::consts::FRAC_PI_4;
    if t <= 2.0 {
        0.0
    } else if t < 3.0 {
        peak * (t - 2.0)
    } else if t <= 13.0 {
        peak
    } else if t < 14.0 {
        peak * (14.0 - t)
    } else {
        0.0
    }
}

/// Duration of the evaluation manoeuvre [s].
pub const MANOEUVRE_DURATION: f64 = 40.0;

/// Figures of one run of the evaluation manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ManoeuvreResult {
    /// ISE_h = ∫(h − h_hold)² dt [m²·s].
    pub ise_altitude: f64,
    /// ISE_ψ = ∫ wrap(ψ − ψ_ref)² dt [rad²·s].
    pub ise_azimuth: f64,
    /// Largest |h − h_hold| [m].
    pub max_altitude_error: f64,
    /// Largest |ψ − ψ_ref| [rad].
    pub max_azimuth_error: f64,
    /// Peak horizontal speed [m/s].
    pub peak_speed: f64,
    /// Peak inclination γ [rad].
    pub peak_inclination: f64,
    /// Share of the steps with at least one rotor command clamped.
    pub saturated_fraction: f64,
    /// Altitude and azimuth errors at the end [m], [rad].
    pub final_errors: (f64, f64),
}

/// Run the evaluation manoeuvre of SPEC §6 in-process with `plant` (its
/// rotor data loaded, e.g. [`Quadrotor::with_aero`]): hover at 50 m,
/// ψ = 0, attitude mode, communication step `h`; `enhanced` turns both
/// switches on (every gain shared with the basic autopilot). `configure`
/// may change the plant's and the autopilot's parameters before the run
/// (the same change for the basic and the enhanced run: the SPEC run uses
/// the defaults; a sensitivity study may change e.g. the rotor limit).
pub fn run_manoeuvre(
    plant: Quadrotor,
    enhanced: bool,
    h: f64,
    configure: impl FnOnce(&mut Quadrotor, &mut Autopilot),
) -> Result<ManoeuvreResult, String> {
    let mut plant = plant;
    plant.initial.position[2] = -50.0;
    let mut ap = Autopilot::default();
    configure(&mut plant, &mut ap);
    ap.operator.mode = Mode::Attitude;
    ap.params.enhanced_altitude = enhanced;
    ap.params.enhanced_azimuth = enhanced;
    let mut cl = ClosedLoop::new(plant, ap, h)?;
    let h_hold = cl.altitude();
    let psi_ref = 0.0;
    let n = (MANOEUVRE_DURATION / h).round() as u64;
    let mut r = ManoeuvreResult {
        ise_altitude: 0.0,
        ise_azimuth: 0.0,
        max_altitude_error: 0.0,
        max_azimuth_error: 0.0,
        peak_speed: 0.0,
        peak_inclination: 0.0,
        saturated_fraction: 0.0,
        final_errors: (0.0, 0.0),
    };
    let mut saturated = 0u64;
    for _ in 0..n {
        let t = cl.time();
        let a = manoeuvre_reference(t);
        cl.autopilot.operator.phi_ref = a;
        cl.autopilot.operator.theta_ref = a;
        cl.autopilot.operator.psi_ref = psi_ref;
        cl.step()?;
        let p = &cl.autopilot.params;
        if cl
            .autopilot
            .out
            .omega_cmd
            .iter()
            .any(|&o| o <= p.omega_min || o >= p.omega_max)
        {
            saturated += 1;
        }
        // the errors after the step, integrated over it (rectangle rule)
        let eh = cl.altitude() - h_hold;
        let epsi = wrap_pi(cl.plant.out.euler[2] - psi_ref);
        r.ise_altitude += eh * eh * h;
        r.ise_azimuth += epsi * epsi * h;
        r.max_altitude_error = r.max_altitude_error.max(eh.abs());
        r.max_azimuth_error = r.max_azimuth_error.max(epsi.abs());
        r.peak_speed = r.peak_speed.max(cl.horizontal_speed());
        r.peak_inclination = r.peak_inclination.max(cl.plant.out.inclination);
        r.final_errors = (eh, epsi);
    }
    r.saturated_fraction = saturated as f64 / n as f64;
    Ok(r)
}

/// The comparison table of SPEC §6 (basic vs enhanced) as text.
pub fn report(basic: &ManoeuvreResult, enhanced: &ManoeuvreResult) -> String {
    let deg = 180.0 / std::f64::consts::PI;
    let mut s = String::new();
    s.push_str("SPEC §6 evaluation manoeuvre: hover at 50 m, psi = 0, attitude mode; phi_ref = theta_ref ramp to 45 deg over 1 s at t = 2 s, hold 10 s, ramp back over 1 s, run to 40 s; 1 ms steps\n\n");
    s.push_str(&format!(
        "{:<34} {:>14} {:>14} {:>12}\n",
        "", "basic", "enhanced", "basic/enh."
    ));
    let row = |name: &str, b: f64, e: f64, ratio: bool| {
        if ratio {
            format!("{name:<34} {b:>14.6e} {e:>14.6e} {:>12.2}\n", b / e)
        } else {
            format!("{name:<34} {b:>14.4} {e:>14.4} {:>12}\n", "")
        }
    };
    s.push_str(&row("ISE_h [m^2 s]", basic.ise_altitude, enhanced.ise_altitude, true));
    s.push_str(&row("ISE_psi [rad^2 s]", basic.ise_azimuth, enhanced.ise_azimuth, true));
    s.push_str(&row(
        "max |h - h_hold| [m]",
        basic.max_altitude_error,
        enhanced.max_altitude_error,
        false,
    ));
    s.push_str(&row(
        "max |psi - psi_ref| [deg]",
        basic.max_azimuth_error * deg,
        enhanced.max_azimuth_error * deg,
        false,
    ));
    s.push_str(&row(
        "peak horizontal speed [m/s]",
        basic.peak_speed,
        enhanced.peak_speed,
        false,
    ));
    s.push_str(&row(
        "peak inclination [deg]",
        basic.peak_inclination * deg,
        enhanced.peak_inclination * deg,
        false,
    ));
    s.push_str(&row(
        "steps with a rotor clamped [%]",
        basic.saturated_fraction * 100.0,
        enhanced.saturated_fraction * 100.0,
        false,
    ));
    s.push_str("\nPaper (Table 1): the ISEs are \"much lower\" with the enhanced autopilot.\n");
    s
}
