//! The FMI variable table of Autopilot.fmu (docs/ARCHITECTURE.md §5): the one source from
//! which fmi2Get*/fmi2Set*, modelDescription.xml and documentation/index.html
//! are generated.
//!
//! Value references: measured inputs 1–10, operator inputs 11–17, outputs
//! 100–112, parameters 200–242. Every parameter is `tunable` (gains,
//! limits and switches can be changed during a run; the next fmi2DoStep
//! uses them). Setters refuse a value that is out of range on its own
//! (bounds in the table, checked by the export layer, and the setters'
//! checks) or inconsistent with the others (omega_min < omega_hover <
//! omega_max), naming the variable.

use std::sync::OnceLock;

use super::autopilot::{Autopilot, Mode};
use super::mixer::Layout;
use fmi_export::fmi2::model_description::{DefaultExperiment, UnitDefinition};
use fmi_export::variables::{row, Access, Causality, Variability, Variable, VariableTable};
use fmi_export::Interface;

type A = Autopilot;
type Setter = fn(&mut A, f64) -> Result<(), String>;

use fmi_export::real_field;
use fmi_export::variables::row::{input_field, rpm};

#[allow(clippy::too_many_arguments)]
fn param(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    min: Option<f64>,
    max: Option<f64>,
    description: &'static str,
    get: fn(&A) -> f64,
    set: Setter,
) -> Variable<A> {
    let mut v = row::parameter(name, vr, Variability::Tunable, unit, (min, max), description, get, set);
    if unit == "1" {
        v.display_unit = None;
    }
    v
}

fn boolean(
    name: &'static str,
    vr: u32,
    description: &'static str,
    get: fn(&A) -> bool,
    set: fn(&mut A, bool) -> Result<(), String>,
) -> Variable<A> {
    row::boolean_parameter(name, vr, Variability::Tunable, description, get, set)
}

const DEPS_OMEGA: &[&str] = &["omega_hover", "omega_min", "omega_max"];

/// An output: piecewise constant between communication points (the
/// autopilot is a sampled controller: its outputs change in fmi2DoStep only).
fn output(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
    get: fn(&A) -> f64,
    deps: &'static [&'static str],
) -> Variable<A> {
    row::discrete(row::output(name, vr, unit, description, get, deps))
}

/// A finite value ≥ 0 (the table's `min = 0` says the same to the importer).
fn non_negative(x: f64) -> Result<f64, String> {
    if x >= 0.0 {
        Ok(x)
    } else {
        Err(format!("value {x} must be zero or positive"))
    }
}

/// A value > 0.
fn positive(x: f64) -> Result<f64, String> {
    if x > 0.0 {
        Ok(x)
    } else {
        Err(format!("value {x} must be positive"))
    }
}

fn variables() -> Vec<Variable<A>> {
    let mut v = Vec::new();
    // ----- measured inputs (the plant's outputs of the same names) -----
    macro_rules! meas {
        ($name:literal, $vr:literal, $unit:literal, $desc:literal, $($field:tt)+) => {
            v.push(input_field::<A>(
                $name,
                $vr,
                $unit,
                $desc,
                real_field!(|m: &A| m.measured.$($field)+, |m: &mut A| m.measured.$($field)+),
            ))
        };
    }
    meas!("v_n", 1, "m/s", "Measured velocity north (NED)", v_ned[0]);
    meas!("v_e", 2, "m/s", "Measured velocity east (NED)", v_ned[1]);
    meas!("v_d", 3, "m/s", "Measured velocity down (NED)", v_ned[2]);
    meas!("p", 4, "rad/s", "Measured roll rate (body x, FRD)", rates[0]);
    meas!("q", 5, "rad/s", "Measured pitch rate (body y, FRD)", rates[1]);
    meas!("r", 6, "rad/s", "Measured yaw rate (body z, FRD)", rates[2]);
    meas!("phi", 7, "rad", "Measured roll angle (ZYX Euler)", euler[0]);
    meas!("theta", 8, "rad", "Measured pitch angle (ZYX Euler)", euler[1]);
    meas!("psi", 9, "rad", "Measured yaw angle, azimuth (ZYX Euler)", euler[2]);
    meas!("altitude", 10, "m", "Measured altitude h = -z", altitude);

    // ----- operator inputs -----
    v.push(Variable {
        name: "mode",
        vr: 11,
        causality: Causality::Input,
        variability: Variability::Discrete,
        initial: None,
        unit: None,
        display_unit: None,
        min: Some(0.0),
        max: Some(1.0),
        description: "Flight mode: 0 velocity (u_ref, v_ref, climb_rate_ref, psi_ref), 1 attitude (phi_ref, theta_ref; altitude and azimuth held)",
        access: Access::Integer {
            get: |m| m.operator.mode as i32,
            set: Some(|m, x| {
                m.operator.mode = Mode::from_code(x)?;
                Ok(())
            }),
        },
        initial_dependencies: fmi_export::variables::Dependencies::NONE,
    });
    macro_rules! opin {
        ($name:literal, $vr:literal, $unit:literal, $desc:literal, $field:ident) => {
            v.push(input_field::<A>(
                $name,
                $vr,
                $unit,
                $desc,
                real_field!(|m: &A| m.operator.$field, |m: &mut A| m.operator.$field),
            ))
        };
    }
    opin!(
        "u_ref",
        12,
        "m/s",
        "Demanded forward velocity in the heading frame (mode 0)",
        u_ref
    );
    opin!(
        "v_ref",
        13,
        "m/s",
        "Demanded rightward velocity in the heading frame (mode 0)",
        v_ref
    );
    opin!(
        "climb_rate_ref",
        14,
        "m/s",
        "Demanded climb rate, up positive; 0 holds the altitude where it became 0 (both modes)",
        climb_rate_ref
    );
    opin!("psi_ref", 15, "rad", "Demanded azimuth (both modes)", psi_ref);
    opin!(
        "phi_ref",
        16,
        "rad",
        "Demanded roll angle (mode 1; limited to +-80 deg)",
        phi_ref
    );
    opin!(
        "theta_ref",
        17,
        "rad",
        "Demanded pitch angle (mode 1; limited to +-80 deg)",
        theta_ref
    );

    // ----- outputs -----
    macro_rules! cmd {
        ($name:literal, $vr:literal, $i:literal) => {
            v.push(rpm::<A>(output(
                $name,
                $vr,
                "rad/s",
                concat!(
                    "Speed command of rotor ",
                    $i,
                    " (eq. 5, clamped to [omega_min, omega_max]); connect to the plant's input of the same name"
                ),
                |m| m.out.omega_cmd[$i - 1],
                DEPS_OMEGA,
            )))
        };
    }
    cmd!("omega_cmd_1", 100, 1);
    cmd!("omega_cmd_2", 101, 2);
    cmd!("omega_cmd_3", 102, 3);
    cmd!("omega_cmd_4", 103, 4);
    v.push(output(
        "phi_demand",
        104,
        "rad",
        "Demanded roll Phi_D (velocity controller in mode 0, phi_ref in mode 1)",
        |m| m.out.phi_demand,
        &[],
    ));
    v.push(output(
        "theta_demand",
        105,
        "rad",
        "Demanded pitch Theta_D (velocity controller in mode 0, theta_ref in mode 1; negative to fly forward)",
        |m| m.out.theta_demand,
        &[],
    ));
    v.push(output(
        "altitude_hold",
        106,
        "m",
        "Altitude held by the flight-level controller (while climbing: the measured altitude)",
        |m| m.out.altitude_hold,
        &["altitude"],
    ));
    v.push(output(
        "u_phi",
        107,
        "rad/s",
        "Roll control signal u_Phi (eq. 7)",
        |m| m.out.u_phi,
        &[],
    ));
    v.push(output(
        "u_theta",
        108,
        "rad/s",
        "Pitch control signal u_Theta (eq. 7)",
        |m| m.out.u_theta,
        &[],
    ));
    v.push(output(
        "u_psi",
        109,
        "rad/s",
        "Yaw control signal u_Psi (eq. 7; azimuth enhancement included, limited to +-max_yaw_command)",
        |m| m.out.u_psi,
        &[],
    ));
    v.push(output(
        "u_w",
        110,
        "rad/s",
        "Collective signal u_W of the vertical-speed law (eq. 8), before the inclination compensation",
        |m| m.out.u_w,
        &[],
    ));
    v.push(output(
        "delta_omega_gamma",
        111,
        "rad/s",
        "Inclination compensation Delta_Omega = (1/sqrt(cos(phi) cos(theta)) - 1) omega_hover (eq. 14); added times k_gamma to the collective when enhanced_altitude",
        |m| m.out.delta_omega_gamma,
        &[],
    ));
    v.push(output(
        "delta_omega_velocity",
        112,
        "rad/s",
        "Flight-velocity coupling Delta_Omega_v: the collective increment at which the thrust model (thrust_model_*) at the inflow estimated from v_n, v_e, v_d and the attitude (no wind) gives the hover thrust's vertical component (with the inclination when enhanced_altitude); added times k_gamma, replacing delta_omega_gamma, when enhanced_velocity",
        |m| m.out.delta_omega_velocity,
        &[],
    ));

    // ----- parameters (all tunable) -----
    macro_rules! gain {
        ($name:literal, $vr:literal, $unit:literal, $desc:literal, $($field:tt)+) => {
            v.push(param($name, $vr, $unit, Some(0.0), None, $desc, |m| m.params.$($field)+, |m, x| {
                m.params_mut().$($field)+ = non_negative(x)?;
                Ok(())
            }))
        };
    }
    macro_rules! positive_param {
        ($name:literal, $vr:literal, $unit:literal, $desc:literal, $($field:tt)+) => {
            v.push(param($name, $vr, $unit, Some(0.0), None, $desc, |m| m.params.$($field)+, |m, x| {
                m.params_mut().$($field)+ = positive(x)?;
                Ok(())
            }))
        };
    }
    v.push(rpm::<A>(param(
        "omega_hover",
        200,
        "rad/s",
        Some(0.0),
        None,
        "Rotor speed of hover trim Omega_H (eq. 5)",
        |m| m.params.omega_hover,
        |m, x| {
            let p = &m.params;
            if !(x > 0.0 && p.omega_min <= x && x <= p.omega_max) {
                return Err(format!(
                    "value {x} must be positive and within [omega_min, omega_max] = [{}, {}]",
                    p.omega_min, p.omega_max
                ));
            }
            m.params_mut().omega_hover = x;
            Ok(())
        },
    )));
    v.push(param(
        "w_omega",
        201,
        "1",
        Some(0.0),
        Some(1.0),
        "Weight of the collective against the cyclic signal (eq. 6), in (0, 1)",
        |m| m.params.w_omega,
        |m, x| {
            if !(x > 0.0 && x < 1.0) {
                return Err(format!(
                    "value {x} must lie strictly between 0 and 1 (0: no lift control, 1: no attitude control)"
                ));
            }
            m.params_mut().w_omega = x;
            Ok(())
        },
    ));
    v.push(rpm::<A>(param(
        "omega_min",
        202,
        "rad/s",
        Some(0.0),
        None,
        "Lower limit of the rotor speed commands",
        |m| m.params.omega_min,
        |m, x| {
            let p = &m.params;
            if !(x >= 0.0 && x < p.omega_max && x <= p.omega_hover) {
                return Err(format!(
                    "value {x} must be >= 0, below omega_max = {} and not above omega_hover = {}",
                    p.omega_max, p.omega_hover
                ));
            }
            m.params_mut().omega_min = x;
            Ok(())
        },
    )));
    v.push(rpm::<A>(param(
        "omega_max",
        203,
        "rad/s",
        Some(0.0),
        None,
        "Upper limit of the rotor speed commands",
        |m| m.params.omega_max,
        |m, x| {
            let p = &m.params;
            if !(x > p.omega_min && x >= p.omega_hover) {
                return Err(format!(
                    "value {x} must be above omega_min = {} and not below omega_hover = {}",
                    p.omega_min, p.omega_hover
                ));
            }
            m.params_mut().omega_max = x;
            Ok(())
        },
    )));
    v.push(param(
        "max_tilt",
        204,
        "rad",
        Some(0.0),
        Some(std::f64::consts::FRAC_PI_2),
        "Limit of the velocity controller's roll and pitch demands (each axis), below pi/2",
        |m| m.params.max_tilt,
        |m, x| {
            if !(x > 0.0 && x < std::f64::consts::FRAC_PI_2) {
                return Err(format!("value {x} must lie in (0, pi/2)"));
            }
            m.params_mut().max_tilt = x;
            Ok(())
        },
    ));
    gain!(
        "kp_u",
        205,
        "rad.s/m",
        "Longitudinal velocity law: pitch demand per m/s of forward-velocity error",
        velocity_u.kp
    );
    gain!(
        "ki_u",
        206,
        "rad/m",
        "Longitudinal velocity law: integral gain (before the adaptive reduction)",
        velocity_u.ki
    );
    gain!(
        "kd_u",
        207,
        "rad.s2/m",
        "Longitudinal velocity law: gain on the filtered forward acceleration",
        velocity_u.kd
    );
    gain!(
        "kp_v",
        208,
        "rad.s/m",
        "Lateral velocity law: roll demand per m/s of rightward-velocity error",
        velocity_v.kp
    );
    gain!(
        "ki_v",
        209,
        "rad/m",
        "Lateral velocity law: integral gain (before the adaptive reduction)",
        velocity_v.ki
    );
    gain!(
        "kd_v",
        210,
        "rad.s2/m",
        "Lateral velocity law: gain on the filtered rightward acceleration",
        velocity_v.kd
    );
    positive_param!(
        "ki_velocity_error_scale",
        211,
        "m/s",
        "Adaptive integral law of the velocity loops: ki_eff = ki / (1 + (e / ki_velocity_error_scale)^2) for layout 1 (x); layout 2 (+) uses sqrt(2) times this scale (a rotor's drift falls on one loop there)",
        ki_velocity_error_scale
    );
    gain!(
        "derivative_time_constant",
        212,
        "s",
        "Time constant of the filtered derivatives s/(T s + 1) of the velocity and vertical-speed laws (0: no D action)",
        derivative_time_constant
    );
    gain!(
        "kp_h",
        213,
        "1/s",
        "Altitude P law: demanded climb rate per metre of altitude error",
        kp_h
    );
    positive_param!(
        "max_climb_rate",
        214,
        "m/s",
        "Limit of the climb rate demanded by the altitude law",
        max_climb_rate
    );
    gain!(
        "kp_w",
        215,
        "rad/m",
        "Vertical-speed law: u_W per m/s of climb-rate error",
        vertical_speed.kp
    );
    gain!(
        "ki_w",
        216,
        "rad/(m.s)",
        "Vertical-speed law: integral gain",
        vertical_speed.ki
    );
    gain!(
        "kd_w",
        217,
        "rad.s/m",
        "Vertical-speed law: gain on the filtered vertical acceleration",
        vertical_speed.kd
    );
    gain!("kp_phi", 218, "1/s", "Roll PD: u_Phi per rad of roll error", roll.kp);
    gain!("kd_phi", 219, "1", "Roll PD: u_Phi per rad/s of roll rate p", roll.kd);
    gain!(
        "kp_theta",
        220,
        "1/s",
        "Pitch PD: u_Theta per rad of pitch error",
        pitch.kp
    );
    gain!(
        "kd_theta",
        221,
        "1",
        "Pitch PD: u_Theta per rad/s of pitch rate q",
        pitch.kd
    );
    gain!(
        "kp_psi",
        222,
        "1/s",
        "Yaw PID: u_Psi per rad of wrapped azimuth error",
        yaw.kp
    );
    gain!("ki_psi", 223, "1/s2", "Yaw PID: integral gain", yaw.ki);
    gain!("kd_psi", 224, "1", "Yaw PID: u_Psi per rad/s of yaw rate r", yaw.kd);
    positive_param!(
        "ki_psi_error_scale",
        231,
        "rad",
        "Adaptive integral law of the yaw loop: ki_eff = ki_psi / (1 + (e / ki_psi_error_scale)^2)",
        ki_psi_error_scale
    );
    positive_param!(
        "max_yaw_command",
        225,
        "rad/s",
        "Limit of the yaw control signal u_Psi",
        max_yaw_command
    );
    v.push(boolean(
        "enhanced_altitude",
        226,
        "Enhanced flight level: add k_gamma * delta_omega_gamma (eq. 14) to the collective",
        |m| m.params.enhanced_altitude,
        |m, x| {
            m.params_mut().enhanced_altitude = x;
            Ok(())
        },
    ));
    gain!(
        "k_gamma",
        227,
        "1",
        "Gain of the inclination compensation into the collective (default 1/w_omega: exactly Delta_Omega on every rotor)",
        k_gamma
    );
    v.push(boolean(
        "enhanced_azimuth",
        228,
        "Enhanced azimuth: add k_wf * WoF(phi * theta) to the yaw control signal",
        |m| m.params.enhanced_azimuth,
        |m, x| {
            m.params_mut().enhanced_azimuth = x;
            Ok(())
        },
    ));
    v.push(param(
        "k_wf",
        229,
        "1/(rad.s)",
        None,
        None,
        "Gain of the washout-filtered product phi*theta into u_Psi (negative: yaws against the azimuth the attitude change induces)",
        |m| m.params.k_wf,
        |m, x| {
            m.params_mut().k_wf = x;
            Ok(())
        },
    ));
    v.push(boolean(
        "enhanced_velocity",
        232,
        "Flight-velocity coupling: add k_gamma * delta_omega_velocity to the collective (replacing delta_omega_gamma when enhanced_altitude is on too); with enhanced_azimuth, the exact yaw-rate target r* = -q tan(phi) times kd_psi replaces k_wf * WoF(phi*theta)",
        |m| m.params.enhanced_velocity,
        |m, x| {
            m.params_mut().enhanced_velocity = x;
            Ok(())
        },
    ));
    v.push(param(
        "thrust_model_radius",
        233,
        "m",
        Some(0.0),
        None,
        "Rotor radius R of the autopilot's thrust model T = k_T Omega^2 (1 + c_ax l + c_ax2 l^2 + c_ip2 m^2 + c_axip2 l m^2 + c_ip4 m^4), l = V_ax/(Omega R), m = V_ip/(Omega R)",
        |m| m.params.thrust_model.radius,
        |m, x| {
            m.params_mut().thrust_model.radius = positive(x)?;
            Ok(())
        },
    ));
    macro_rules! coefficient {
        ($name:literal, $vr:literal, $desc:literal, $field:ident) => {
            v.push(param(
                $name,
                $vr,
                "1",
                None,
                None,
                $desc,
                |m| m.params.thrust_model.$field,
                |m, x| {
                    m.params_mut().thrust_model.$field = x;
                    Ok(())
                },
            ))
        };
    }
    coefficient!(
        "thrust_model_c_ax",
        234,
        "Thrust model: coefficient of the axial inflow ratio V_ax/(Omega R) (V_ax > 0: air enters the disk from above); fitted by quadrotor-fmu fit-autopilot-rotor",
        c_ax
    );
    coefficient!(
        "thrust_model_c_ax2",
        236,
        "Thrust model: coefficient of the squared axial inflow ratio",
        c_ax2
    );
    coefficient!(
        "thrust_model_c_ip2",
        237,
        "Thrust model: coefficient of the squared advance ratio (V_ip/(Omega R))^2, V_ip the in-plane inflow",
        c_ip2
    );
    coefficient!(
        "thrust_model_c_axip2",
        239,
        "Thrust model: coefficient of the axial inflow ratio times the squared advance ratio",
        c_axip2
    );
    coefficient!(
        "thrust_model_c_ip4",
        240,
        "Thrust model: coefficient of the advance ratio to the fourth power",
        c_ip4
    );
    v.push(row::integer_parameter(
        "layout",
        241,
        Variability::Tunable,
        (Some(1.0), Some(2.0)),
        "Rotor layout of the mixer (eq. 7): 1 x (the paper's: rotor 1 front-right, 2 rear-right, 3 rear-left, 4 front-left), 2 + (rotor 1 front, 2 right, 3 rear, 4 left; roll on rotors 2 and 4, pitch on 1 and 3, weight 0.33*sqrt(2): the moment per unit u_Phi, u_Theta of x)",
        |m| m.params.layout as i32,
        |m, x| {
            m.params_mut().layout = Layout::from_code(x)?;
            Ok(())
        },
    ));
    v.push(boolean(
        "spin_mirrored",
        242,
        "Spin pattern of the rotors: false the paper's (rotors 1 and 3 clockwise seen from above), true mirrored (rotor 1 counter-clockwise): the mixer's yaw column negated",
        |m| m.params.spin_mirrored,
        |m, x| {
            m.params_mut().spin_mirrored = x;
            Ok(())
        },
    ));
    gain!(
        "washout_time_constant",
        230,
        "s",
        "Time constant tau of the washout filter WoF(s) = tau s / (tau s + 1)",
        washout_time_constant
    );
    v
}

/// The units the table uses, with SI base-unit exponents
/// (kg, m, s, A, K, mol, cd, rad).
pub(crate) fn units() -> Vec<UnitDefinition> {
    fmi_export::units::named(&[
        "1",
        "m",
        "m/s",
        "s",
        "1/s",
        "1/s2",
        "rad",
        "rad/s",
        "rad/m",
        "rad.s/m",
        "rad.s2/m",
        "rad/(m.s)",
        "1/(rad.s)",
    ])
}

/// The model's interface, built once per process (immutable afterwards).
pub(crate) fn interface() -> &'static Interface<Autopilot> {
    static CELL: OnceLock<Interface<Autopilot>> = OnceLock::new();
    Interface::cached(&CELL, || {
        Interface::build(
            VariableTable::new(variables()),
            units(),
            DefaultExperiment {
                start_time: 0.0,
                stop_time: 10.0,
                tolerance: 1e-6,
                step_size: 1e-3,
            },
            &Autopilot::default(),
        )
    })
}

/// The model's part of documentation/index.html: laws, frames, choices.
pub const DOCUMENTATION_HTML: &str = include_str!("autopilot_doc.html");
