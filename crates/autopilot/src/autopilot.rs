//! The autopilot as an FMU model: parameters, the sampled inputs, the
//! controller state and the held outputs.
//!
//! **Discrete time, no direct feedthrough.** The autopilot is a sampled
//! controller whose sample time is the communication step. At
//! fmi2DoStep(t, h) it reads the inputs as set for the instant t, runs every
//! law once with the sample time h (integrals advance by k_i·e·h, filters by
//! their exact discretisation for h) and sets the outputs, which the master
//! then holds over the next step. Setting an input therefore changes no
//! output until the next fmi2DoStep: ModelStructure declares no output
//! dependencies (`dependencies=""`), and a loop plant → autopilot → plant
//! has no algebraic loop. With a Gauss–Seidel master (autopilot first, then
//! the plant) the commands computed from the measurements at t drive the
//! plant over [t, t + h]; with a Jacobi master (libcosim, Ecos) they arrive
//! one step later (1 ms of delay, 0.5° of phase at the attitude crossover).
//!
//! **Initialization.** fmi2ExitInitializationMode resets the controller to
//! rest (integrals and filters empty) and sets the outputs to the hover
//! trim: every rotor command = `omega_hover` clamped to
//! [`omega_min`, `omega_max`], the diagnostics 0 except `altitude_hold`,
//! which reports the measured `altitude` input. The first fmi2DoStep latches
//! the altitude hold from the altitude measured then (when `climb_rate_ref`
//! is 0) and primes the filters with the first samples, so a master that
//! passes the plant's initial outputs before that step starts in trim.
//!
//! **Modes** (`mode`): 0 velocity — Γ_D from the velocity controllers; 1
//! attitude — Γ_D = (`phi_ref`, `theta_ref`), limited to ±80° (short of the
//! Euler singularity at 90° of pitch); the velocity integrals are frozen and
//! start from zero when velocity mode is entered again. The flight-level
//! loop (`climb_rate_ref`, altitude hold) and the yaw loop (`psi_ref`) are
//! active in both modes: in the paper's evaluation manoeuvre (mode 1,
//! climb_rate_ref = 0, psi_ref = 0) they hold altitude and azimuth.
//!
//! **Errors.** Non-finite inputs are refused by the export layer; parameter
//! setters refuse out-of-range values with the variable's name; a step whose
//! results are not finite is refused (fmi2Error) and leaves the state as it
//! was.

use std::path::Path;

use super::attitude_control::{pd, YawControl};
use super::enhancements::{delta_omega_gamma_of, kinematic_yaw_rate, AzimuthCoupling};
use super::flight_level::FlightLevel;
use super::mixer::{Mixer, Rows};
use super::params::AutopilotParams;
use super::pid::Pid;
use super::rotor_inflow::delta_omega_velocity;
use super::trig::EulerTrig;
use super::velocity_control::{heading_frame_of, VelocityControl, VelocityInputs};
use fmi_export::logging::ModelLog;
use fmi_export::FmuModel;

/// Limit of the attitude-mode references `phi_ref`, `theta_ref` \[rad\] (80°).
pub(crate) const ATTITUDE_REFERENCE_LIMIT: f64 = 80.0 * std::f64::consts::PI / 180.0;

/// Flight mode (`mode` input).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
pub enum Mode {
    /// 0: the operator sets velocities, climb rate and azimuth.
    #[default]
    Velocity = 0,
    /// 1: the operator sets roll and pitch; altitude and azimuth held.
    Attitude = 1,
}

impl Mode {
    /// From the Integer input, or why not.
    pub fn from_code(code: i32) -> Result<Self, String> {
        match code {
            0 => Ok(Mode::Velocity),
            1 => Ok(Mode::Attitude),
            _ => Err(format!("mode = {code} is not a mode (0 velocity, 1 attitude)")),
        }
    }
}

/// The measured inputs (the plant's outputs of the same names).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Measurements {
    /// Velocity north, east, down (NED) [m/s].
    pub v_ned: [f64; 3],
    /// Body rates p, q, r (FRD) [rad/s].
    pub rates: [f64; 3],
    /// Roll Φ, pitch Θ, yaw Ψ (ZYX Euler) \[rad\].
    pub euler: [f64; 3],
    /// Altitude h = −z \[m\].
    pub altitude: f64,
}

/// The operator's inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct OperatorInputs {
    /// Flight mode.
    pub mode: Mode,
    /// Demanded forward velocity, heading frame [m/s] (mode 0).
    pub u_ref: f64,
    /// Demanded right velocity, heading frame [m/s] (mode 0).
    pub v_ref: f64,
    /// Demanded climb rate, up positive [m/s]; 0 holds the altitude.
    pub climb_rate_ref: f64,
    /// Demanded azimuth \[rad\].
    pub psi_ref: f64,
    /// Demanded roll \[rad\] (mode 1).
    pub phi_ref: f64,
    /// Demanded pitch \[rad\] (mode 1).
    pub theta_ref: f64,
}

/// The controller's memory.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct ControllerState {
    /// Horizontal velocity controllers.
    pub velocity: VelocityControl,
    /// Flight-level controller.
    pub flight_level: FlightLevel,
    /// Yaw controller.
    pub yaw: YawControl,
    /// Enhanced-azimuth washout.
    pub azimuth: AzimuthCoupling,
    /// Mode of the previous sample.
    pub last_mode: Mode,
}

/// The outputs, held between steps.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Outputs {
    /// Rotor speed commands [rad/s].
    pub omega_cmd: [f64; 4],
    /// Φ_D \[rad\].
    pub phi_demand: f64,
    /// Θ_D \[rad\].
    pub theta_demand: f64,
    /// The held altitude (while climbing: the measured altitude) \[m\].
    pub altitude_hold: f64,
    /// Roll control signal u_Φ [rad/s].
    pub u_phi: f64,
    /// Pitch control signal u_Θ [rad/s].
    pub u_theta: f64,
    /// Yaw control signal u_Ψ (coupling included, limited) [rad/s].
    pub u_psi: f64,
    /// Vertical-speed law output u_W [rad/s].
    pub u_w: f64,
    /// ΔΩ of eq. 14 [rad/s] (added, times k_γ, only when enhanced).
    pub delta_omega_gamma: f64,
    /// ΔΩ_v of the flight-velocity coupling (VC-3) [rad/s], with the
    /// inclination when `enhanced_altitude` is on (added, times k_γ, only
    /// when `enhanced_velocity`).
    pub delta_omega_velocity: f64,
}

/// The autopilot: its parameters, inputs, controller state and held
/// outputs. A host reaches them through the variable table (fmi2Set/Get)
/// and the FMU state; Rust code through the accessors below.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Autopilot {
    /// Parameters.
    pub(crate) params: AutopilotParams,
    /// Measured inputs.
    pub(crate) measured: Measurements,
    /// Operator inputs.
    pub(crate) operator: OperatorInputs,
    /// Controller state.
    pub(crate) state: ControllerState,
    /// Outputs of the last step.
    pub(crate) out: Outputs,
    /// Have the parameters been validated as a whole since they last
    /// changed? Every change goes through [`Autopilot::params_mut`] (the
    /// variable table's setters too), which clears it; a step validates
    /// again only then. Not part of a saved FMU state: a restored instance
    /// validates at its first step.
    #[serde(skip)]
    validated: bool,
    /// The filters' decays of the last step length (derived, not saved).
    #[serde(skip)]
    decays: Option<Decays>,
}

/// The decays e^(−h/τ) of one step ([`crate::washout::decay`]): of the
/// three filtered derivatives (τ = `derivative_time_constant`) and of the
/// azimuth washout (τ = `washout_time_constant`), for the step length and
/// time constants in `key` (their bits). A master steps with one length,
/// so the two `exp` are evaluated when the length or a time constant
/// changes, not at every step; each decay is the same function of the same
/// arguments, so the results are the same bits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Decays {
    key: [u64; 3],
    /// e^(−h/τ_d).
    derivative: f64,
    /// e^(−h/τ_w).
    azimuth: f64,
}

impl Decays {
    /// The decays of a step of `h` s with the time constants of `p`.
    fn of(h: f64, p: &AutopilotParams) -> Decays {
        Decays {
            key: Self::key(h, p),
            derivative: crate::washout::decay(h, p.derivative_time_constant),
            azimuth: crate::washout::decay(h, p.washout_time_constant),
        }
    }

    fn key(h: f64, p: &AutopilotParams) -> [u64; 3] {
        [
            h.to_bits(),
            p.derivative_time_constant.to_bits(),
            p.washout_time_constant.to_bits(),
        ]
    }
}

impl Autopilot {
    /// The parameters.
    pub fn params(&self) -> &AutopilotParams {
        &self.params
    }

    /// The parameters, to change (all are tunable: a step validates them
    /// again as a whole when they changed, as after fmi2SetReal).
    pub fn params_mut(&mut self) -> &mut AutopilotParams {
        self.validated = false;
        &mut self.params
    }

    /// The measured inputs.
    pub fn measured(&self) -> &Measurements {
        &self.measured
    }

    /// The measured inputs, to set before a step.
    pub fn measured_mut(&mut self) -> &mut Measurements {
        &mut self.measured
    }

    /// The operator's inputs.
    pub fn operator(&self) -> &OperatorInputs {
        &self.operator
    }

    /// The operator's inputs, to set before a step.
    pub fn operator_mut(&mut self) -> &mut OperatorInputs {
        &mut self.operator
    }

    /// The outputs of the last step (after initialization: the hover trim).
    pub fn outputs(&self) -> &Outputs {
        &self.out
    }

    /// Reset the controller and set the trim outputs (initialization).
    pub(crate) fn initialize(&mut self) -> Result<(), String> {
        self.params.validate()?;
        self.state = ControllerState {
            last_mode: self.operator.mode,
            ..Default::default()
        };
        let p = &self.params;
        self.out = Outputs {
            omega_cmd: [p.omega_hover.clamp(p.omega_min, p.omega_max); 4],
            altitude_hold: self.measured.altitude,
            ..Default::default()
        };
        Ok(())
    }

    /// The decays of a step of `h` s, from the last step's when `h` and the
    /// time constants are the same.
    fn decays(&mut self, h: f64) -> Decays {
        match self.decays {
            Some(d) if d.key == Decays::key(h, &self.params) => d,
            _ => *self.decays.insert(Decays::of(h, &self.params)),
        }
    }

    /// One sample of the controller with sample time `h` \[s\] and its
    /// filters' `decays`: the new state and outputs, not committed.
    pub(crate) fn compute(&self, h: f64, decays: Decays) -> (ControllerState, Outputs) {
        let p = &self.params;
        let m = &self.measured;
        let op = &self.operator;
        let mut s = self.state;
        let [phi, theta, psi] = m.euler;
        let trig = EulerTrig::of(m.euler);
        let [rp, rq, rr] = m.rates;
        let tau_d = p.derivative_time_constant;

        // Velocity Control: Γ_D.
        if op.mode == Mode::Velocity && s.last_mode != Mode::Velocity {
            s.velocity.longitudinal = Pid::default();
            s.velocity.lateral = Pid::default();
        }
        let (u_h, v_h) = heading_frame_of(m.v_ned[0], m.v_ned[1], trig.psi);
        let vin = VelocityInputs {
            u_h,
            v_h,
            u_ref: op.u_ref,
            v_ref: op.v_ref,
        };
        let vel = s.velocity.evaluate(
            &vin,
            &p.velocity_u,
            &p.velocity_v,
            p.velocity_error_scale(),
            tau_d,
            p.max_tilt,
            h,
        );
        let (phi_d, theta_d) = match op.mode {
            Mode::Velocity => (vel.phi, vel.theta),
            Mode::Attitude => (
                op.phi_ref.clamp(-ATTITUDE_REFERENCE_LIMIT, ATTITUDE_REFERENCE_LIMIT),
                op.theta_ref.clamp(-ATTITUDE_REFERENCE_LIMIT, ATTITUDE_REFERENCE_LIMIT),
            ),
        };

        // Flight level: u_W.
        let climb = -m.v_ned[2];
        let fl = s.flight_level.evaluate(
            m.altitude,
            climb,
            op.climb_rate_ref,
            p.kp_h,
            p.max_climb_rate,
            &p.vertical_speed,
            tau_d,
            h,
        );

        // Enhancements.
        let d_omega = delta_omega_gamma_of(trig.cos_inclination(), p.omega_hover);
        let wof = s.azimuth.washout_output(phi, theta);
        // With the third switch the exact rate target (VC-4) replaces the
        // washout's small-angle one (docs/ARCHITECTURE.md §4.7).
        let coupling = match (p.enhanced_azimuth, p.enhanced_velocity) {
            (true, true) => p.yaw.kd * kinematic_yaw_rate(rq, phi),
            (true, false) => p.k_wf * wof,
            (false, _) => 0.0,
        };
        // ΔΩ_v includes the inclination when both are on, so it replaces
        // eq. 14's ΔΩ then (docs/ARCHITECTURE.md §4.7).
        let d_omega_v = delta_omega_velocity(&p.thrust_model, m.v_ned, &trig, p.omega_hover, p.enhanced_altitude);
        let feed_forward = match (p.enhanced_velocity, p.enhanced_altitude) {
            (true, _) => d_omega_v,
            (false, true) => d_omega,
            (false, false) => 0.0,
        };
        let collective = fl.pid.u + p.k_gamma * feed_forward;

        // Attitude Control.
        let u_phi = pd(&p.roll, phi_d, phi, rp);
        let u_theta = pd(&p.pitch, theta_d, theta, rq);
        let yaw = s.yaw.evaluate(
            &p.yaw,
            op.psi_ref,
            psi,
            rr,
            coupling,
            p.max_yaw_command,
            p.ki_psi_error_scale,
            h,
        );

        // Control Signal Formation.
        let rows = Rows::of(p.layout, p.spin_mirrored);
        let mix = Mixer::form(
            &rows,
            p.omega_hover,
            p.w_omega,
            collective,
            u_phi,
            u_theta,
            yaw.u,
            p.omega_min,
            p.omega_max,
        );

        // Anti-windup and the state update.
        // With no rotor at a limit and no collective shift every integral
        // may advance ([`Mixer::constrains`]): the sensitivities are needed
        // only when the mixer constrains.
        let velocity_mode = op.mode == Mode::Velocity;
        let (allow_w, allow_psi, allow_u, allow_v) = if mix.constrains() {
            let cyc = 1.0 - p.w_omega;
            let sens_collective = [p.w_omega; 4];
            let sens_yaw: [f64; 4] = std::array::from_fn(|i| cyc * rows.yaw[i]);
            // I_u raises a_u, lowers Θ_D, lowers u_Θ; I_v raises Φ_D and u_Φ.
            let sens_u: [f64; 4] = std::array::from_fn(|i| -cyc * p.pitch.kp * rows.pitch[i]);
            let sens_v: [f64; 4] = std::array::from_fn(|i| cyc * p.roll.kp * rows.roll[i]);
            (
                mix.allows(&sens_collective, fl.pid.integral_increment),
                mix.allows(&sens_yaw, yaw.unlimited.integral_increment),
                velocity_mode && mix.allows(&sens_u, vel.longitudinal.integral_increment),
                velocity_mode && mix.allows(&sens_v, vel.lateral.integral_increment),
            )
        } else {
            (true, true, velocity_mode, velocity_mode)
        };
        // one decay e^(−h/τ_d) for the three filtered derivatives
        let decay_d = decays.derivative;
        s.velocity.advance(&vin, &vel, p.max_tilt, decay_d, (allow_u, allow_v));
        s.flight_level.advance(&fl, climb, decay_d, allow_w);
        s.yaw.advance(&yaw, p.max_yaw_command, allow_psi);
        s.azimuth.advance_by(phi, theta, decays.azimuth);
        s.last_mode = op.mode;

        let out = Outputs {
            omega_cmd: mix.command,
            phi_demand: phi_d,
            theta_demand: theta_d,
            altitude_hold: if s.flight_level.holding {
                s.flight_level.altitude_hold
            } else {
                m.altitude
            },
            u_phi,
            u_theta,
            u_psi: yaw.u,
            u_w: fl.pid.u,
            delta_omega_gamma: d_omega,
            delta_omega_velocity: d_omega_v,
        };
        (s, out)
    }
}

fn outputs_finite(o: &Outputs) -> bool {
    o.omega_cmd.iter().all(|x| x.is_finite())
        && [
            o.phi_demand,
            o.theta_demand,
            o.altitude_hold,
            o.u_phi,
            o.u_theta,
            o.u_psi,
            o.u_w,
            o.delta_omega_gamma,
            o.delta_omega_velocity,
        ]
        .iter()
        .all(|x| x.is_finite())
}

fn state_finite(s: &ControllerState) -> bool {
    [
        s.velocity.longitudinal.integral,
        s.velocity.lateral.integral,
        s.velocity.du.washout.lowpass,
        s.velocity.dv.washout.lowpass,
        s.flight_level.altitude_hold,
        s.flight_level.vertical_speed.integral,
        s.flight_level.dc.washout.lowpass,
        s.yaw.pid.integral,
        s.azimuth.washout.lowpass,
    ]
    .iter()
    .all(|x| x.is_finite())
}

impl FmuModel for Autopilot {
    const MODEL_IDENTIFIER: &'static str = "Autopilot";
    const DESCRIPTION: &'static str = "Quadrotor flight control system after Bibik et al., WUT (section 3, eqs. 5-14): velocity, flight-level and attitude PID control, control signal formation, inclination and azimuth enhancements";

    fn interface() -> &'static fmi_export::Interface<Self> {
        super::interface::interface()
    }

    fn instantiate(_resources: Option<&Path>, _log: &mut dyn ModelLog) -> Result<Self, String> {
        Ok(Autopilot::default())
    }

    /// Every input and parameter within the ranges of the table (the same
    /// check a restored FMU state gets), then the controller's reset to rest and the trim outputs.
    fn exit_initialization(&mut self, _start_time: f64, _log: &mut dyn ModelLog) -> Result<(), String> {
        Self::interface().table.check_values(self)?;
        self.initialize()
    }

    fn do_step(&mut self, time: f64, h: f64, _log: &mut dyn ModelLog) -> Result<(), String> {
        // Tunable parameters may have been changed one by one: check them
        // as a whole before they are used (when they changed).
        if !self.validated {
            self.params.validate()?;
            self.validated = true;
        }
        let decays = self.decays(h);
        let (state, out) = self.compute(h, decays);
        if !outputs_finite(&out) || !state_finite(&state) {
            return Err(format!(
                "the controller's outputs or state became non-finite at t = {time} s; the step was not taken"
            ));
        }
        self.state = state;
        self.out = out;
        Ok(())
    }

    /// The whole model: parameters, measurements, operator inputs, the
    /// controller's integrators and filters, and the held outputs.
    type State = Autopilot;

    fn save_state(&self) -> Autopilot {
        self.clone()
    }

    fn restore_state(&mut self, saved: Autopilot) -> Result<(), String> {
        *self = saved;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::enhancements::delta_omega_gamma;
    use fmi_export::logging::MemoryLog;

    fn initialized(setup: impl FnOnce(&mut Autopilot)) -> Autopilot {
        let mut a = Autopilot::default();
        a.measured.altitude = 50.0;
        setup(&mut a);
        a.exit_initialization(0.0, &mut MemoryLog::default()).unwrap();
        a
    }

    fn step(a: &mut Autopilot) {
        a.do_step(0.0, 1e-3, &mut MemoryLog::default()).unwrap();
    }

    /// With the default k_γ = 1/w_Ω the enhanced flight level puts exactly
    /// ΔΩ of eq. 14 on every rotor: the same sample with the switch off and
    /// on differs by ΔΩ on each command (to round-off, 1e-12 rad/s).
    #[test]
    fn the_inclination_compensation_reaches_the_rotors_as_delta_omega() {
        let tilt = |a: &mut Autopilot| {
            a.measured.euler = [0.3, -0.2, 0.0];
            a.operator.mode = Mode::Attitude;
            a.operator.phi_ref = 0.3;
            a.operator.theta_ref = -0.2;
        };
        let mut basic = initialized(tilt);
        let mut enhanced = initialized(|a| {
            tilt(a);
            a.params.enhanced_altitude = true;
        });
        step(&mut basic);
        step(&mut enhanced);
        let d = delta_omega_gamma(0.3, -0.2, 600.0);
        assert!(d > 10.0, "a real increment: {d}");
        for i in 0..4 {
            let inc = enhanced.out.omega_cmd[i] - basic.out.omega_cmd[i];
            assert!((inc - d).abs() < 1e-12, "rotor {}: {inc} vs {d}", i + 1);
        }
        assert_eq!(basic.out.delta_omega_gamma, d, "reported in both");
    }

    /// The flight-velocity coupling: with both switches on, the commands
    /// carry ΔΩ_v (VC-3) instead of eq. 14's ΔΩ, on every rotor (round-off
    /// 1e-12 rad/s); at speed nose-down it asks for more than eq. 14 (the
    /// disk meets the air from above and loses thrust).
    #[test]
    fn the_velocity_coupling_replaces_eq_14_when_both_are_on() {
        let tilt = |a: &mut Autopilot| {
            a.measured.euler = [0.3, -0.3, 0.0];
            // moving along the tilt (north and east, nose down, right wing down)
            a.measured.v_ned = [12.0, 12.0, 0.0];
            a.operator.mode = Mode::Attitude;
            a.operator.phi_ref = 0.3;
            a.operator.theta_ref = -0.3;
            a.params.enhanced_altitude = true;
        };
        let mut eq14 = initialized(tilt);
        let mut coupled = initialized(|a| {
            tilt(a);
            a.params.enhanced_velocity = true;
        });
        step(&mut eq14);
        step(&mut coupled);
        let d14 = eq14.out.delta_omega_gamma;
        let dv = coupled.out.delta_omega_velocity;
        assert_eq!(eq14.out.delta_omega_velocity, dv, "reported whether on or not");
        assert!(dv > d14 + 10.0, "{dv} vs {d14}");
        for i in 0..4 {
            let inc = coupled.out.omega_cmd[i] - eq14.out.omega_cmd[i];
            assert!((inc - (dv - d14)).abs() < 1e-12, "rotor {}: {inc}", i + 1);
        }
    }

    /// Velocity mode: a forward demand gives θ_D < 0 (nose down), a right
    /// demand φ_D > 0, both within max_tilt; a heading of 90° turns a north
    /// velocity into a leftward one.
    #[test]
    fn velocity_mode_demands_the_right_attitude() {
        let mut a = initialized(|a| {
            a.operator.u_ref = 5.0;
            a.operator.v_ref = 0.5;
        });
        step(&mut a);
        assert_eq!(a.out.theta_demand, -a.params.max_tilt, "kp·5 m/s is beyond the limit");
        assert!(a.out.phi_demand > 0.0 && a.out.phi_demand < a.params.max_tilt);
        // heading east, moving north = moving left: roll left to stop it
        let mut b = initialized(|a| {
            a.measured.euler[2] = std::f64::consts::FRAC_PI_2;
            a.measured.v_ned = [1.0, 0.0, 0.0];
        });
        step(&mut b);
        assert!(b.out.phi_demand > 0.0, "{}", b.out.phi_demand);
        assert!(b.out.theta_demand.abs() < 1e-12);
    }

    /// Leaving velocity mode freezes its integrals; entering it again starts
    /// them from zero.
    #[test]
    fn mode_switch_resets_the_velocity_integrals() {
        let mut a = initialized(|a| a.operator.u_ref = 0.5);
        for _ in 0..100 {
            step(&mut a);
        }
        let i = a.state.velocity.longitudinal.integral;
        assert!(i > 0.0);
        a.operator.mode = Mode::Attitude;
        step(&mut a);
        assert_eq!(a.state.velocity.longitudinal.integral, i, "frozen in attitude mode");
        a.operator.mode = Mode::Velocity;
        step(&mut a);
        let expected = adaptive_increment(&a, 0.5);
        assert_eq!(a.state.velocity.longitudinal.integral, expected, "restarted from zero");
    }

    fn adaptive_increment(a: &Autopilot, e: f64) -> f64 {
        let g = &a.params.velocity_u;
        super::super::velocity_control::adaptive_ki(g.ki, e, a.params.velocity_error_scale()) * e * 1e-3
    }

    /// A step whose result would not be finite is refused and changes
    /// nothing (here an input so large that the heading-frame rotation
    /// overflows).
    #[test]
    fn a_non_finite_result_is_an_error_and_leaves_the_state() {
        let mut a = initialized(|_| {});
        step(&mut a);
        let before = (a.state, a.out);
        a.measured.v_ned = [f64::MAX, f64::MAX, 0.0];
        a.measured.euler[2] = 0.7;
        let e = a.do_step(1e-3, 1e-3, &mut MemoryLog::default()).unwrap_err();
        assert!(e.contains("non-finite"), "{e}");
        assert_eq!((a.state, a.out), before);
    }

    /// Parameters changed one by one into an inconsistent set are caught
    /// by the step (the setters check each against the others too).
    #[test]
    fn inconsistent_parameters_are_refused_at_the_step() {
        let mut a = initialized(|_| {});
        a.params_mut().omega_min = 2000.0;
        let e = a.do_step(0.0, 1e-3, &mut MemoryLog::default()).unwrap_err();
        assert!(e.contains("omega_min") && e.contains("omega_max"), "{e}");
        // after good steps too (a step re-validates what changed since the last)
        a.params_mut().omega_min = AutopilotParams::default().omega_min;
        step(&mut a);
        step(&mut a);
        a.params_mut().omega_min = 2000.0;
        let e = a.do_step(0.0, 1e-3, &mut MemoryLog::default()).unwrap_err();
        assert!(e.contains("omega_min") && e.contains("omega_max"), "{e}");
        a.params_mut().omega_min = AutopilotParams::default().omega_min;
        step(&mut a);
    }

    /// The initial outputs are the hover trim.
    #[test]
    fn initialization_gives_the_trim() {
        let a = initialized(|a| a.params.omega_hover = 610.0);
        assert_eq!(a.out.omega_cmd, [610.0; 4]);
        assert_eq!(a.out.altitude_hold, 50.0);
    }
}
