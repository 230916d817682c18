//! An autopilot tuned for a vehicle by a stated method
//! (docs/ARCHITECTURE.md §4.8): each loop keeps the crossover and the
//! margins it has on the paper's vehicle.
//!
//! The autopilot's inner loops act on the rotor speeds through the mixer
//! (eqs. 5–7). Linearized at hover, a rotor-speed increment of the cyclic
//! or collective signal gives an angular or vertical acceleration in
//! proportion to the loop's control effectiveness (the autopilot's
//! parameter documentation, `quadrotor_autopilot::params`):
//!
//! * roll and pitch: b ∝ dT/dΩ · l / I_xx (I_yy);
//! * yaw: b ∝ dQ/dΩ / I_zz;
//! * climb: b ∝ dT/dΩ / m,
//!
//! with the hover slopes of the vehicle's own load map through its hover
//! point, dT/dΩ = 2 T_H/Ω_H = m g/(2 Ω_H) and dQ/dΩ = 2 Q_H/Ω_H (the
//! slopes of T = k Ω² through the hover point; the default vehicle's
//! documented ones). A loop's open-loop gain is its controller's gain times
//! b, so scaling each loop's gains by b_paper/b_vehicle keeps its open-loop
//! transfer function — crossover, phase and gain margins — as long as the
//! rest of the loop (the motor lag, the sample time) is the same; the
//! report states the vehicle's motor lag against the paper's. The outer
//! loops (velocity, altitude) act through attitude and climb-rate demands
//! whose response the inner loops keep: their gains stay. Where the
//! vehicle's motors are faster than the paper's, the attitude and yaw
//! loops are made faster with them ([`bandwidth_scale`]): the same loop,
//! motor lag included, on a shorter time axis. The command
//! limits follow the vehicle (its hover speed and motor limit), and the
//! flight-velocity coupling's thrust model is fitted to the vehicle's map
//! ([`crate::fit_rotor`]).
//!
//! The vehicle's geometry: the mixer is set for its layout and spins
//! (`layout`, `spin_mirrored`; docs/ARCHITECTURE.md §1.3, §4.3). The "+"
//! mixer's weight 0.33·√2 on its two rotors at l gives the roll (pitch)
//! moment per unit u_Φ (u_Θ) of the "x" mixer's four rotors at l/√2, so
//! the effectiveness above (with l the arm length) holds for both layouts;
//! mirrored spins negate the yaw column and so keep the yaw loop's sign and
//! gain. The autopilot's velocity loops take the layout into their integral
//! error scale themselves (`AutopilotParams::velocity_error_scale`: √2 for
//! "+", where a rotor's drift falls on one loop). Rotor planes above the centre of mass (`rotor_height`) change no
//! hover slope: the H-forces whose moment arm they are vanish in hover, so
//! they enter the flights (and the report's linear model) and not the
//! gains.

use std::fmt::Write as _;

use fmi_export::FmuModel;
use quadrotor_autopilot::Autopilot;

use crate::closed_loop::{get_real, set_by_name, set_real, Value};
use crate::vehicle_build::VehiclePlant;

/// The paper's vehicle, as the autopilot's defaults are tuned for it: the
/// plant's defaults (`quadrotor_plant::VehicleParams::default()` for the
/// inertia and the motor lag).
pub mod paper {
    /// Mass \[kg\].
    pub const MASS: f64 = quadrotor_plant::DEFAULT_MASS;
    /// Arm length \[m\].
    pub const ARM: f64 = quadrotor_plant::DEFAULT_ARM_LENGTH;
    /// Hover rotor speed [rad/s].
    pub const OMEGA_HOVER: f64 = quadrotor_plant::DESIGN_HOVER_OMEGA;
    /// Hover torque of a rotor [N·m].
    pub const HOVER_TORQUE: f64 = quadrotor_plant::DEFAULT_HOVER_TORQUE;
}

/// Standard gravity [m/s²].
const G: f64 = quadrotor_plant::STANDARD_GRAVITY;

/// Control effectiveness of the loops (the common factors of the mixer
/// left out: only ratios are used).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Effectiveness {
    /// dT/dΩ · l / I_xx [1/(rad·s)].
    pub roll: f64,
    /// dT/dΩ · l / I_yy.
    pub pitch: f64,
    /// dQ/dΩ / I_zz.
    pub yaw: f64,
    /// dT/dΩ / m [m/(s·rad)].
    pub climb: f64,
}

impl Effectiveness {
    /// From mass, inertia, arm, hover speed and hover torque.
    pub fn of(mass: f64, inertia: [f64; 3], arm: f64, omega_hover: f64, hover_torque: f64) -> Effectiveness {
        let dt = mass * G / (2.0 * omega_hover);
        let dq = 2.0 * hover_torque / omega_hover;
        Effectiveness {
            roll: dt * arm / inertia[0],
            pitch: dt * arm / inertia[1],
            yaw: dq / inertia[2],
            climb: dt / mass,
        }
    }

    /// The paper's vehicle's.
    pub fn paper() -> Effectiveness {
        Effectiveness::of(
            paper::MASS,
            quadrotor_plant::VehicleParams::default().inertia,
            paper::ARM,
            paper::OMEGA_HOVER,
            paper::HOVER_TORQUE,
        )
    }
}

/// The tuned parameters and how they came about.
#[derive(Debug, Clone)]
pub struct Tuning {
    /// (autopilot parameter, value), every one that differs from the
    /// default, in the table's order.
    pub values: Vec<(String, f64)>,
    /// The paper's and the vehicle's effectiveness.
    pub effectiveness: (Effectiveness, Effectiveness),
    /// The thrust model's fit to the vehicle's map: (max, rms) relative
    /// error over the evaluation region.
    pub thrust_fit: (f64, f64),
    /// The vehicle's motor lag against the paper's \[s\].
    pub motor_time_constant: (f64, f64),
    /// The attitude and yaw loops' bandwidth scale ([`bandwidth_scale`]).
    pub bandwidth_scale: f64,
    /// The mixer's layout, the autopilot's Integer `layout` (1 "x", 2 "+").
    pub layout: i32,
    /// The mixer's spin pattern, the autopilot's Boolean `spin_mirrored`.
    pub spin_mirrored: bool,
}

/// The autopilot parameters scaled with each loop's effectiveness, each
/// with the power of the bandwidth scale a ([`bandwidth_scale`]) that
/// moves its loop's frequencies by a: a PID on a double integrator b/s²
/// gives L(s) = b (k_d s² + k_p s + k_i)/s³, and L(s/a) is the loop with
/// k_d·a, k_p·a², k_i·a³. The attitude loops (PD) and the yaw loop (PID)
/// take it; the azimuth enhancement's `k_wf` is a feed-forward (no loop),
/// the climb loop keeps the paper's frequencies.
const ROLL: [(&str, i32); 2] = [("kp_phi", 2), ("kd_phi", 1)];
const PITCH: [(&str, i32); 2] = [("kp_theta", 2), ("kd_theta", 1)];
const YAW: [(&str, i32); 4] = [("kp_psi", 2), ("ki_psi", 3), ("kd_psi", 1), ("k_wf", 0)];
const CLIMB: [(&str, i32); 3] = [("kp_w", 0), ("ki_w", 0), ("kd_w", 0)];

/// The largest bandwidth scale [`bandwidth_scale`] gives: the derivative
/// filter and the 1 ms sample time add phase in proportion to the
/// crossover, and 3 (the micro example's motors, 0.01 s) is the largest
/// scale the step specifications were flown with.
pub const MAX_BANDWIDTH_SCALE: f64 = 3.0;

/// The factor a by which the attitude and yaw loops' frequencies follow
/// the vehicle's motors: τ_paper/τ_vehicle, at least 1 and at most
/// [`MAX_BANDWIDTH_SCALE`] (docs/ARCHITECTURE.md §4.8). With the motor lag
/// 1/(τ s + 1) in the loop, L(s/a) is then the paper's loop, motor
/// included, on a time axis shortened by a: the same margins at a
/// crossover a times the paper's. Faster motors need it: a disturbance
/// gives a small vehicle an angular acceleration many times the paper's
/// for the same share of the hover speed (the micro example: yaw 14×), and
/// at the paper's crossover the deviation grows with it (the micro's yaw
/// and speed ran away in the rotor disturbance with a = 1). A slower motor
/// (or one without lag, τ = 0) keeps the paper's loops: a = 1.
pub fn bandwidth_scale(tau_paper: f64, tau_vehicle: f64) -> f64 {
    if tau_vehicle > 0.0 {
        (tau_paper / tau_vehicle).clamp(1.0, MAX_BANDWIDTH_SCALE)
    } else {
        1.0
    }
}

/// `x` to 4 significant digits: a gain needs no more, and the paper's own
/// vehicle (whose mass and hover torque are written to 7 digits) gets the
/// defaults exactly.
fn significant(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let e = x.abs().log10().floor() as i32 - 3;
    let scale = 10f64.powi(-e);
    (x * scale).round() / scale
}

/// Tune the autopilot for the vehicle of `vp`.
pub fn tune(vp: &VehiclePlant) -> Result<Tuning, String> {
    let v = &vp.vehicle;
    let paper = Effectiveness::paper();
    let hover_torque = vp
        .map
        .lookup(vp.omega_hover, 0.0, 0.0, crate::vehicle_build::REFERENCE_DENSITY)
        .0
        .torque;
    let mine = Effectiveness::of(
        v.airframe.mass,
        v.airframe.inertia,
        v.airframe.arm_length,
        vp.omega_hover,
        hover_torque,
    );
    let defaults = Autopilot::default();
    let tau = (
        quadrotor_plant::VehicleParams::default().motor_time_constant,
        v.motors.time_constant,
    );
    let a = bandwidth_scale(tau.0, tau.1);
    let mut values: Vec<(String, f64)> = Vec::new();
    let mut push = |name: &str, x: f64| values.push((name.to_owned(), x));
    for (names, ratio) in [
        (&ROLL[..], paper.roll / mine.roll),
        (&PITCH[..], paper.pitch / mine.pitch),
        (&YAW[..], paper.yaw / mine.yaw),
        (&CLIMB[..], paper.climb / mine.climb),
    ] {
        for &(n, power) in names {
            push(n, significant(get_real(&defaults, n)? * ratio * a.powi(power)));
        }
    }
    let omega_hover = (vp.omega_hover * 10.0).round() / 10.0;
    let speed_ratio = omega_hover / paper::OMEGA_HOVER;
    push("omega_hover", omega_hover);
    push("omega_max", v.motors.max_speed);
    push(
        "omega_min",
        significant(get_real(&defaults, "omega_min")? * speed_ratio),
    );
    push(
        "max_yaw_command",
        significant(get_real(&defaults, "max_yaw_command")? * speed_ratio),
    );
    let scale = crate::fit_rotor::Scale::of(v.motors.max_speed, v.rotor.geometry.radius);
    let (fit, _) = crate::fit_rotor::run_scaled(&vp.map_file, Some(vp.omega_hover), scale)?;
    let m = crate::fit_rotor::rounded(&fit.model);
    push("thrust_model_radius", v.rotor.geometry.radius);
    for (n, x) in [
        ("thrust_model_c_ax", m.c_ax),
        ("thrust_model_c_ax2", m.c_ax2),
        ("thrust_model_c_ip2", m.c_ip2),
        ("thrust_model_c_axip2", m.c_axip2),
        ("thrust_model_c_ip4", m.c_ip4),
    ] {
        push(n, x);
    }
    let samples = crate::fit_rotor::samples_scaled(&vp.map, vp.omega_hover, &vp.map_file.axes, scale);
    let (_, max, rms) = crate::fit_rotor::errors(&fit, &samples, &crate::fit_rotor::REGIONS[1].scaled(scale));
    // order as the table, keep what differs from the defaults
    let table = &Autopilot::interface().table;
    let mut ordered: Vec<(String, f64)> = Vec::new();
    for var in table.all() {
        if let Some((n, x)) = values.iter().find(|(n, _)| n == var.name) {
            if get_real(&defaults, n)? != *x {
                ordered.push((n.clone(), *x));
            }
        }
    }
    let t = Tuning {
        values: ordered,
        effectiveness: (paper, mine),
        thrust_fit: (max, rms),
        motor_time_constant: tau,
        bandwidth_scale: a,
        layout: v.airframe.layout.code(),
        spin_mirrored: v.airframe.spin.mirrored(),
    };
    t.autopilot()?; // the values pass the autopilot's own checks
    Ok(t)
}

impl Tuning {
    /// The mixer's parameters that differ from the defaults ("x", the
    /// paper's spins): `layout` and `spin_mirrored`, in the table's order,
    /// as (name, value, its TOML form, its SSP form).
    pub fn mixer(&self) -> Vec<(&'static str, Value, String, String)> {
        let mut m = Vec::new();
        if self.layout != 1 {
            let l = self.layout;
            m.push((
                "layout",
                Value::Integer(l),
                l.to_string(),
                format!("<ssv:Integer value=\"{l}\"/>"),
            ));
        }
        if self.spin_mirrored {
            let b = self.spin_mirrored;
            m.push((
                "spin_mirrored",
                Value::Boolean(b),
                b.to_string(),
                format!("<ssv:Boolean value=\"{b}\"/>"),
            ));
        }
        m
    }

    /// The autopilot with the tuned values (through its table's setters and
    /// ranges).
    pub fn autopilot(&self) -> Result<Autopilot, String> {
        let mut a = Autopilot::default();
        for (n, x) in &self.values {
            set_real(&mut a, n, *x)?;
        }
        for (n, x, _, _) in self.mixer() {
            set_by_name(&mut a, n, x)?;
        }
        Autopilot::interface()
            .table
            .check_values(&a)
            .map_err(|e| format!("the tuned autopilot: {e}"))?;
        Ok(a)
    }

    /// The tuned autopilot's tilt limit `max_tilt` \[rad\].
    pub fn max_tilt(&self) -> Result<f64, String> {
        get_real(&self.autopilot()?, "max_tilt")
    }

    /// The values as an SSP 1.0 parameter set (`.ssv`).
    pub fn ssv(&self, vehicle: &str) -> String {
        let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        let _ = writeln!(
            s,
            "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"{vehicle}_autopilot\">"
        );
        s.push_str("  <ssv:Parameters>\n");
        for (n, x) in &self.values {
            let _ = writeln!(
                s,
                "    <ssv:Parameter name=\"{n}\"><ssv:Real value=\"{}\"/></ssv:Parameter>",
                fmi_export::fmi2::model_description::real(*x)
            );
        }
        for (n, _, _, ssv) in self.mixer() {
            let _ = writeln!(s, "    <ssv:Parameter name=\"{n}\">{ssv}</ssv:Parameter>");
        }
        s.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
        s
    }

    /// The values as the `[fmu.start]` table of a scenario's autopilot.
    pub fn start_table(&self) -> String {
        let mut s =
            String::from("# the autopilot tuned for the vehicle: its [fmu.start] values in a scenario\n[fmu.start]\n");
        self.write_values(&mut s);
        s
    }

    /// The values as `name = value` lines of a `[fmu.start]` table.
    fn write_values(&self, s: &mut String) {
        for (n, x) in &self.values {
            let _ = writeln!(s, "{n} = {x:?}");
        }
        for (n, _, toml, _) in self.mixer() {
            let _ = writeln!(s, "{n} = {toml}");
        }
    }

    /// The evaluation manoeuvre of docs/ARCHITECTURE.md §6 made to fit the
    /// vehicle, with every enhancement on: φ_ref and θ_ref ramp together to
    /// the angle whose combined inclination, acos(cos φ cos θ), is the
    /// autopilot's tilt limit `max_tilt` (30°: 21.47° each, where the paper
    /// flies 45° each), hold 10 s and ramp back; 40 s at 50 m, altitude and
    /// azimuth held, the load-map rotors. The level speed it reaches is the
    /// report's speed at the tilt limit, inside the map's envelope.
    pub fn evaluation_scenario(&self, vehicle: &str, autopilot_fmu: bool, max_tilt: f64) -> String {
        let angle = max_tilt.cos().sqrt().acos();
        let autopilot = if autopilot_fmu {
            format!("{vehicle}Autopilot.fmu")
        } else {
            "Autopilot.fmu".to_owned()
        };
        let mut s = format!(
            "# The evaluation manoeuvre (docs/ARCHITECTURE.md §6) within {vehicle}'s tilt limit, every enhancement on:\n\
             # phi_ref and theta_ref ramp to {deg:.2} deg each (inclination {tilt:.1} deg, the autopilot's max_tilt)\n\
             # from 2 s to 3 s, hold to 13 s, ramp back by 14 s; 40 s at 50 m, altitude and azimuth held.\n\
             # quadrotor-fmu cosim {vehicle}_evaluation.toml --fmu-dir {dir}\n\
             # (the basic autopilot: --set autopilot.enhanced_altitude=false --set autopilot.enhanced_azimuth=false\n\
             #  --set autopilot.enhanced_velocity=false)\n\
             name = \"{vehicle}_evaluation\"\nduration = 40.0\nstep = 0.001\n\n\
             [[fmu]]\ninstance = \"plant\"\nfile = \"{vehicle}.fmu\"\n[fmu.start]\nz0 = -50.0\npsi0 = 0.0\nrotor_model = 2\n\n\
             [[fmu]]\ninstance = \"autopilot\"\nfile = \"{autopilot}\"\n[fmu.start]\nmode = 1\npsi_ref = 0.0\nclimb_rate_ref = 0.0\n\
             enhanced_altitude = true\nenhanced_azimuth = true\nenhanced_velocity = true\n",
            deg = angle.to_degrees(),
            tilt = max_tilt.to_degrees(),
            dir = if autopilot_fmu { "DIR (the directory of this file)" } else { "DIR (holding the vehicle's FMU and Autopilot.fmu)" },
        );
        if !autopilot_fmu {
            self.write_values(&mut s);
        }
        let _ = write!(
            s,
            "\n[connections]\nby_name = [[\"plant\", \"autopilot\"], [\"autopilot\", \"plant\"]]\n"
        );
        for axis in ["phi_ref", "theta_ref"] {
            let _ = write!(
                s,
                "\n[[input]]\nvariable = \"autopilot.{axis}\"\npoints = [[0.0, 0.0], [2.0, 0.0], [3.0, {angle:?}], [13.0, {angle:?}], [14.0, 0.0]]\n"
            );
        }
        s.push_str(
            "\n[output]\nvariables = [\"plant.phi\", \"plant.theta\", \"plant.psi\", \"plant.inclination\", \"plant.altitude\", \
             \"plant.v_n\", \"plant.v_e\", \"plant.omega_1\", \"plant.omega_2\", \"plant.omega_3\", \"plant.omega_4\", \
             \"autopilot.altitude_hold\"]\ncsv_interval = 0.01\n",
        );
        s
    }

    /// A scenario flying the vehicle's FMU with the tuned autopilot: hover
    /// at 20 m for 10 s, then a 2 m/s forward step.
    pub fn hover_scenario(&self, vehicle: &str, autopilot_fmu: bool) -> String {
        let (autopilot, dir) = if autopilot_fmu {
            (
                format!("{vehicle}Autopilot.fmu"),
                "DIR (the directory of this file)".to_owned(),
            )
        } else {
            (
                "Autopilot.fmu".to_owned(),
                format!("DIR (DIR holding {vehicle}.fmu and Autopilot.fmu)"),
            )
        };
        let mut s = format!(
            "# {vehicle} and {autopilot} with the gains tuned for it: a hover at 20 m, then 2 m/s forward from 10 s.\n\
             # quadrotor-fmu cosim {vehicle}_hover.toml --fmu-dir {dir}\n\
             name = \"{vehicle}_hover\"\nduration = 20.0\nstep = 0.001\n\n\
             [[fmu]]\ninstance = \"plant\"\nfile = \"{vehicle}.fmu\"\n[fmu.start]\nz0 = -20.0\n\n\
             [[fmu]]\ninstance = \"autopilot\"\nfile = \"{autopilot}\"\n[fmu.start]\nmode = 0\n"
        );
        self.write_values(&mut s);
        s.push_str(
            "\n[connections]\nby_name = [[\"plant\", \"autopilot\"], [\"autopilot\", \"plant\"]]\n\n\
             [[input]]\nvariable = \"autopilot.u_ref\"\npoints = [[0.0, 0.0], [10.0, 0.0], [10.0, 2.0]]\n\n\
             [output]\nvariables = [\"plant.altitude\", \"plant.v_n\", \"plant.psi\", \"plant.phi\", \"plant.theta\"]\ncsv_interval = 0.01\n",
        );
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bandwidth scale follows τ_paper/τ_vehicle between 1 and its
    /// cap; a motor without lag keeps the paper's loops.
    #[test]
    fn the_bandwidth_scale_follows_faster_motors_only() {
        assert_eq!(bandwidth_scale(0.03, 0.03), 1.0);
        assert_eq!(bandwidth_scale(0.03, 0.015), 2.0);
        assert_eq!(bandwidth_scale(0.03, 0.01), 3.0);
        assert_eq!(bandwidth_scale(0.03, 0.005), MAX_BANDWIDTH_SCALE);
        assert_eq!(
            bandwidth_scale(0.03, 0.04),
            1.0,
            "a slower motor keeps the paper's loops"
        );
        assert_eq!(bandwidth_scale(0.03, 0.0), 1.0, "no lag: the paper's loops");
    }
}
