//! Parameters of the autopilot: every gain and limit with its unit, its
//! default, and the reasoning behind the default.
//!
//! # How the defaults were tuned
//!
//! The defaults are tuned for the default plant (`src/plant/params.rs`:
//! m = 7.711 kg, I_xx = I_yy = 0.077, I_zz = 0.142 kg·m², arm l = 0.30 m,
//! motor lag τ_m = 0.03 s, hover at Ω_H = 600 rad/s with the load map) by loop shaping of the
//! linearised loops, from the inside out, each loop's crossover well below
//! the next inner one (bandwidth separation), then checked in the nonlinear
//! closed loop (`tests/autopilot_closed_loop.rs` and the FMU tests). With the
//! weighting w_Ω = 0.5 the control effectiveness per unit of controller
//! output, from the hover slopes of the map (equal to the quadratic model's
//! at hover: dT/dΩ = 2k_TΩ_H = m g/(2Ω_H) = 0.0628 N per rad/s,
//! dQ/dΩ = 2k_QΩ_H = 1.16·10⁻³ N·m per rad/s), is
//!
//! * roll and pitch: b_φ = 4 · 0.33 · (1 − w_Ω) · dT/dΩ · l/√2 / I_xx
//!   = 0.114 rad/s² per rad/s of u_Φ;
//! * yaw: b_ψ = 4 · 0.34 · (1 − w_Ω) · dQ/dΩ / I_zz = 0.0055 rad/s² per
//!   rad/s of u_Ψ, plus the motors' spin-up reaction
//!   4 · 0.34 · (1 − w_Ω) · J_r/I_zz = 0.0017 (rad/s²)/(rad/s²): a zero
//!   that speeds the yaw response up;
//! * climb: b_w = 4 · w_Ω · dT/dΩ / m = 0.0163 m/s² per rad/s of u_W.
//!
//! Margins of the default loops (continuous linear model with the motor lag
//! and 1.5 ms of delay for the 1 ms sample-and-hold), recomputed from the
//! default plant and gains by the test
//! `default_loops_have_margins_and_bandwidth_separation` below:
//!
//! | loop | crossover | phase margin | gain margin |
//! |---|---|---|---|
//! | roll / pitch (PD) | 9.1 rad/s | 53° | 37 dB |
//! | yaw (PID) | 2.4 rad/s | 77° | ∞ (the phase does not fall through −180°) |
//! | vertical speed (PID) | 5.9 rad/s | 77° | 39 dB |
//! | altitude (P, around the closed vertical-speed loop) | 1.4 rad/s | 79° | 29 dB |
//! | velocity (PID, around the closed attitude loop) | 1.5 rad/s | 57° | 17 dB |
//!
//! The motors (1/τ_m = 33 rad/s) are 3.6× faster than the attitude loop, the
//! attitude loop 6× faster than the velocity loop, the vertical-speed loop
//! 4.3× faster than the altitude loop. The attitude and yaw gains were
//! first tuned on a 5.7 kg plant (roll 350/100, yaw 800/400/400) and scaled
//! by the ratio of control effectiveness when the default vehicle became the
//! map's 7.711 kg (×0.77 roll/pitch, ×0.75 yaw), which keeps the loops'
//! crossovers and margins. Thrust drops with axial inflow in a climb (the
//! map): the margins leave room for that, and `omega_hover` is a parameter.

use super::mixer::Layout;
use super::pid::PidGains;
use super::rotor_inflow::ThrustModel;

/// The autopilot's parameters (all tunable during a run, docs/ARCHITECTURE.md §5).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct AutopilotParams {
    /// Ω_H, the rotor speed of hover trim (eq. 5) [rad/s]. Default 600: the
    /// paper's design hover point and the default plant's hover speed.
    pub omega_hover: f64,
    /// w_Ω, the share of the rotor-speed increment allocated to lift
    /// (eq. 6), in (0, 1). Default 0.5: lift and attitude equally weighted;
    /// the loop gains below are scaled for it.
    pub w_omega: f64,
    /// Lower rotor-speed command limit [rad/s]. Default 100: motors kept
    /// spinning (a stopped brushless motor restarts slowly).
    pub omega_min: f64,
    /// Upper rotor-speed command limit [rad/s]. Default 1200: the plant's
    /// `omega_max`.
    pub omega_max: f64,
    /// Limit of the demanded roll and pitch of the velocity controller (each
    /// axis) \[rad\]. Default 30°: g·tan 30° = 5.7 m/s² of horizontal
    /// acceleration while the basic flight level controller can still hold
    /// altitude (cos 30° = 0.87 of the lift left before it reacts).
    pub max_tilt: f64,
    /// Longitudinal velocity PID (heading frame, forward positive):
    /// k_p [rad/(m/s)], k_i [rad/m], k_d [rad/(m/s²)]. Default 0.15, 0.08,
    /// 0.02: crossover 1.5 rad/s (the acceleration per
    /// radian of pitch is g), the integral's zero at 0.53 rad/s, a little
    /// derivative for damping.
    pub velocity_u: PidGains,
    /// Lateral velocity PID (heading frame, right positive), same units and
    /// defaults as [`AutopilotParams::velocity_u`] (the vehicle is symmetric).
    pub velocity_v: PidGains,
    /// e_a of the adaptive integral law k_i,eff = k_i / (1 + (e/e_a)²) of the
    /// velocity loops [m/s], for the "x" layout ("+" uses
    /// [`AutopilotParams::velocity_error_scale`]). Default 1 m/s: full
    /// integral action once the velocity is within about 1 m/s of the
    /// demand (drag, wind), a quarter of it at 2 m/s, 4 % at 5 m/s, so a
    /// large velocity step cannot wind the integral up into an overshoot.
    pub ki_velocity_error_scale: f64,
    /// Time constant of the filtered derivatives of the velocity and
    /// vertical-speed loops \[s\]. Default 0.05 s: an order above the sample
    /// time, below the loops' time constants.
    pub derivative_time_constant: f64,
    /// Altitude P law, demanded climb rate per metre of error [1/s].
    /// Default 1.2: crossover 1.4 rad/s, 4.3× below the vertical-speed loop.
    pub kp_h: f64,
    /// Limit of the climb-rate demand of the altitude law [m/s]. Default 3.
    pub max_climb_rate: f64,
    /// Vertical-speed PID (climb rate up positive, output u_W):
    /// k_p [(rad/s)/(m/s)], k_i [(rad/s)/m], k_d [(rad/s)/(m/s²)].
    /// Default 350, 400, 10: crossover 5.9 rad/s, integral zero at 1.1 rad/s.
    pub vertical_speed: PidGains,
    /// Roll PD (u_Φ, rad/s per rad of error; k_d per rad/s of roll rate p).
    /// Default 270, 0 (PD: the paper's law), 77: crossover ≈ 9 rad/s (see the table above).
    pub roll: PidGains,
    /// Pitch PD, same as roll (symmetric vehicle; q as the rate).
    pub pitch: PidGains,
    /// Yaw PID (u_Ψ per rad of wrapped azimuth error; k_d per rad/s of yaw
    /// rate r). Default 600, 300, 300: crossover ≈ 3 rad/s (table above); k_d kept so that
    /// the spin-up reaction's high-frequency loop gain 0.0017·k_d stays < 1.
    pub yaw: PidGains,
    /// e_a of the yaw integral's adaptive coefficient
    /// k_i,eff = k_i/(1 + (e_ψ/e_a)²) \[rad\]. Default 0.1 rad (5.7°): a
    /// rotor-torque disturbance leaves errors of a few degrees, which the
    /// integral removes at full gain; a 90° step barely charges it.
    pub ki_psi_error_scale: f64,
    /// Limit of the yaw control signal u_Ψ [rad/s] (±0.17·u_Ψ per rotor with
    /// w_Ω = 0.5). Default 500: 85 rad/s per rotor, room left under
    /// `omega_max` at twice the hover thrust (Ω ≈ 850 rad/s).
    pub max_yaw_command: f64,
    /// Enhanced flight level (eqs. 10, 14) on/off.
    pub enhanced_altitude: bool,
    /// k_γ: gain of ΔΩ into the collective u_W. Default 1/w_Ω = 2: the
    /// collective reaches the rotors through w_Ω (eq. 6), so the increment
    /// that reaches every rotor is then exactly ΔΩ of eq. 14.
    pub k_gamma: f64,
    /// Enhanced azimuth (washout of Φ·Θ into the yaw signal) on/off.
    pub enhanced_azimuth: bool,
    /// k_wf [(rad/s)/rad²]: gain of WoF(Φ·Θ) into u_Ψ. Default −1500: see
    /// the crate's `enhancements` module for the derivation (−k_d,ψ/(2τ) with τ = 0.1 s).
    pub k_wf: f64,
    /// τ of WoF(s) = τs/(τs + 1) \[s\]. Default 0.1 s (see
    /// the crate's `enhancements` module).
    pub washout_time_constant: f64,
    /// Flight-velocity coupling (the crate's `rotor_inflow` module) on/off:
    /// the collective increment ΔΩ_v of (VC-3) from the measured velocity
    /// and attitude, times k_γ, added to u_W. With `enhanced_altitude` it
    /// replaces eq. 14's ΔΩ (it includes the inclination); alone it
    /// compensates the inflow only. With `enhanced_azimuth` on as well,
    /// the exact kinematic yaw-rate target r* = −q tan Φ (VC-4,
    /// `kinematic_yaw_rate` of the `enhancements` module) times k_d,ψ replaces the
    /// washout term k_wf·WoF(Φ·Θ). Default off (the published results
    /// unchanged).
    pub enhanced_velocity: bool,
    /// The autopilot's thrust model (VC-1): rotor radius R \[m\] and five
    /// dimensionless coefficients. Defaults: R = 0.1905 m (the default 15″
    /// rotor) and the least-squares fit of `quadrotor-fmu fit-autopilot-rotor`
    /// to the default load map (a test in xtask checks that they equal the
    /// command's output to its printed precision).
    pub thrust_model: ThrustModel,
    /// The rotor layout the mixer's roll and pitch columns are for
    /// (docs/ARCHITECTURE.md §1.3, §4.3). Default "x", the paper's. The "+"
    /// columns have the "x" columns' moment per unit u_Φ, u_Θ, so the
    /// gains above hold for both.
    pub layout: Layout,
    /// The spins mirrored (rotor 1 counter-clockwise seen from above): the
    /// yaw column negated. Default false, the paper's spins.
    pub spin_mirrored: bool,
}

/// The default thrust-model coefficients: the output of
/// `quadrotor-fmu fit-autopilot-rotor` for the default load map.
pub(crate) const DEFAULT_THRUST_MODEL: ThrustModel = ThrustModel {
    radius: 0.1905,
    c_ax: FIT_C_AX,
    c_ax2: FIT_C_AX2,
    c_ip2: FIT_C_IP2,
    c_axip2: FIT_C_AXIP2,
    c_ip4: FIT_C_IP4,
};

impl Default for AutopilotParams {
    fn default() -> Self {
        let velocity = PidGains {
            kp: 0.15,
            ki: 0.08,
            kd: 0.02,
        };
        let attitude = PidGains {
            kp: 270.0,
            ki: 0.0,
            kd: 77.0,
        };
        let yaw = PidGains {
            kp: 600.0,
            ki: 300.0,
            kd: 300.0,
        };
        AutopilotParams {
            omega_hover: 600.0,
            w_omega: 0.5,
            omega_min: 100.0,
            omega_max: 1200.0,
            max_tilt: 30f64.to_radians(),
            velocity_u: velocity,
            velocity_v: velocity,
            ki_velocity_error_scale: 1.0,
            derivative_time_constant: 0.05,
            kp_h: 1.2,
            max_climb_rate: 3.0,
            vertical_speed: PidGains {
                kp: 350.0,
                ki: 400.0,
                kd: 10.0,
            },
            roll: attitude,
            pitch: attitude,
            yaw,
            max_yaw_command: 500.0,
            ki_psi_error_scale: 0.1,
            enhanced_altitude: false,
            k_gamma: 2.0,
            enhanced_azimuth: false,
            k_wf: -1500.0,
            washout_time_constant: 0.1,
            enhanced_velocity: false,
            thrust_model: DEFAULT_THRUST_MODEL,
            layout: Layout::X,
            spin_mirrored: false,
        }
    }
}

/// The factor on the velocity loops' integral error scale for the "+"
/// layout: √2 ([`AutopilotParams::velocity_error_scale`]).
pub const PLUS_ERROR_SCALE: f64 = std::f64::consts::SQRT_2;

impl AutopilotParams {
    /// The e_a the velocity loops' adaptive integral uses [m/s]:
    /// `ki_velocity_error_scale` for "x", √2 times it for "+"
    /// ([`PLUS_ERROR_SCALE`]). The law acts on each heading-frame axis. A
    /// rotor that runs fast or slow (the rotor-disturbance specification)
    /// drifts an "x" vehicle along its diagonal, 1/√2 of the error on each
    /// loop, and a "+" vehicle along the rotor's arm, the whole error on one
    /// loop, whose integral would then fade as for an error √2 times
    /// larger; with e_a·√2 it fades as the "x" loops do (docs/ARCHITECTURE.md
    /// §4.2). Large steps, flown at the tilt limit, keep their integral
    /// nearly off either way (1/13.5 instead of 1/26 of k_i at 5 m/s).
    pub fn velocity_error_scale(&self) -> f64 {
        match self.layout {
            Layout::X => self.ki_velocity_error_scale,
            Layout::Plus => self.ki_velocity_error_scale * PLUS_ERROR_SCALE,
        }
    }

    /// Check the parameters as a whole; the message names the variable.
    pub fn validate(&self) -> Result<(), String> {
        let positive = [
            ("omega_hover", self.omega_hover),
            ("max_tilt", self.max_tilt),
            ("ki_velocity_error_scale", self.ki_velocity_error_scale),
            ("max_climb_rate", self.max_climb_rate),
            ("max_yaw_command", self.max_yaw_command),
            ("ki_psi_error_scale", self.ki_psi_error_scale),
        ];
        for (name, x) in positive {
            if !(x > 0.0 && x.is_finite()) {
                return Err(format!("parameter {name} = {x} must be positive"));
            }
        }
        if !(self.w_omega > 0.0 && self.w_omega < 1.0) {
            return Err(format!(
                "parameter w_omega = {} must lie in (0, 1): 0 leaves no lift control, 1 no attitude control",
                self.w_omega
            ));
        }
        if !(self.omega_min >= 0.0 && self.omega_min < self.omega_max) {
            return Err(format!(
                "parameters omega_min = {} and omega_max = {} must satisfy 0 <= omega_min < omega_max",
                self.omega_min, self.omega_max
            ));
        }
        if !(self.omega_min <= self.omega_hover && self.omega_hover <= self.omega_max) {
            return Err(format!(
                "parameter omega_hover = {} must lie in [omega_min, omega_max] = [{}, {}]",
                self.omega_hover, self.omega_min, self.omega_max
            ));
        }
        if self.max_tilt >= std::f64::consts::FRAC_PI_2 {
            return Err(format!("parameter max_tilt = {} must be below pi/2", self.max_tilt));
        }
        let non_negative = [
            ("derivative_time_constant", self.derivative_time_constant),
            ("washout_time_constant", self.washout_time_constant),
            ("kp_h", self.kp_h),
            ("k_gamma", self.k_gamma),
        ];
        for (name, x) in non_negative {
            if !(x >= 0.0 && x.is_finite()) {
                return Err(format!("parameter {name} = {x} must be zero or positive"));
            }
        }
        for (lp, g) in [
            ("u", &self.velocity_u),
            ("v", &self.velocity_v),
            ("w", &self.vertical_speed),
            ("phi", &self.roll),
            ("theta", &self.pitch),
            ("psi", &self.yaw),
        ] {
            for (k, x) in [("kp", g.kp), ("ki", g.ki), ("kd", g.kd)] {
                if !(x >= 0.0 && x.is_finite()) {
                    return Err(format!("parameter {k}_{lp} = {x} must be zero or positive"));
                }
            }
        }
        if !(self.thrust_model.radius > 0.0 && self.thrust_model.radius.is_finite()) {
            return Err(format!(
                "parameter thrust_model_radius = {} must be positive",
                self.thrust_model.radius
            ));
        }
        let t = &self.thrust_model;
        for (name, x) in [
            ("thrust_model_c_ax", t.c_ax),
            ("thrust_model_c_ax2", t.c_ax2),
            ("thrust_model_c_ip2", t.c_ip2),
            ("thrust_model_c_axip2", t.c_axip2),
            ("thrust_model_c_ip4", t.c_ip4),
        ] {
            if !x.is_finite() {
                return Err(format!("parameter {name} = {x} must be finite"));
            }
        }
        if !self.k_wf.is_finite() {
            return Err(format!("parameter k_wf = {} must be finite", self.k_wf));
        }
        Ok(())
    }
}

// The fit's coefficients (printed by `quadrotor-fmu fit-autopilot-rotor`).
const FIT_C_AX: f64 = -4.78285;
const FIT_C_AX2: f64 = -18.13971;
const FIT_C_IP2: f64 = 13.24727;
const FIT_C_AXIP2: f64 = -47.37755;
const FIT_C_IP4: f64 = -72.24525;
