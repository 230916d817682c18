//! The autopilot against the plant, co-simulated in-process at 1 ms (the
//! same models the FMUs run, without the C ABI): hover, disturbance
//! rejection, velocity, azimuth and climb steps, and the evaluation
//! manoeuvre of docs/ARCHITECTURE.md §6. The same specifications are checked through the
//! packaged FMUs in `fmu-tests/test_autopilot_closed_loop.py`.
//!
//! Every specification test flies twice: with the default autopilot (every
//! enhancement off) and with all three enhancements on (inclination
//! compensation, washout azimuth coupling and the flight-velocity coupling
//! of §4.7, the demo's third column), the same gains: the coupling must meet
//! the specifications the default autopilot meets ("no
//! regression elsewhere").

use conventions::wrap_angle as wrap_pi;
use quadrotor_autopilot::Autopilot;
use quadrotor_fmu::closed_loop::{
    get_real, report, run_manoeuvre, set_by_name, set_real, ClosedLoop, QuadrotorLoop, Value,
};
use quadrotor_plant::Quadrotor;

const H: f64 = 1e-3;

mod common;

/// The default plant with the default load map (rotor_model = 2).
fn default_plant() -> Quadrotor {
    Quadrotor::with_aero(common::default_aero())
}

/// The two autopilots every specification is checked with.
#[derive(Debug, Clone, Copy)]
enum Config {
    /// The default parameters: every enhancement off.
    Default,
    /// `enhanced_altitude`, `enhanced_azimuth` and `enhanced_velocity` on.
    Coupled,
}

const CONFIGS: [Config; 2] = [Config::Default, Config::Coupled];

impl Config {
    fn autopilot(self) -> Autopilot {
        let mut a = Autopilot::default();
        if let Config::Coupled = self {
            for switch in ["enhanced_altitude", "enhanced_azimuth", "enhanced_velocity"] {
                set_by_name(&mut a, switch, Value::Boolean(true)).unwrap();
            }
        }
        a
    }
}

fn closed_loop(config: Config, plant: impl FnOnce(&mut Quadrotor)) -> QuadrotorLoop {
    let mut q = default_plant();
    set_real(&mut q, "z0", -50.0).unwrap();
    plant(&mut q);
    ClosedLoop::new(q, config.autopilot(), H).unwrap()
}

/// Run until `t_end`, calling `each` after every step.
fn run_until(cl: &mut QuadrotorLoop, t_end: f64, mut each: impl FnMut(&QuadrotorLoop)) {
    let n = (t_end / H).round() as u64;
    while cl.steps() < n {
        cl.step().unwrap();
        each(cl);
    }
}

/// Step-response figures of a signal y(t) towards `target` from `start`.
use quadrotor_fmu::specifications::{step_figures, StepFigures};

/// Hover in velocity mode with a plant 3 % heavier than the autopilot's
/// trim assumes and a tilted start: after 5 s of settling the altitude stays
/// within 1 cm and the azimuth within 0.1° for 30 s.
#[test]
fn hover_holds_altitude_and_azimuth() {
    for config in CONFIGS {
        let mut cl = closed_loop(config, |q| {
            let mass = get_real(q, "mass").unwrap();
            set_real(q, "mass", mass * 1.03).unwrap();
            set_real(q, "phi0", 0.03).unwrap();
            set_real(q, "theta0", -0.02).unwrap();
        });
        run_until(&mut cl, 5.0, |_| {});
        let h_hold = cl.controller_output("altitude_hold").unwrap();
        let (mut dh, mut dpsi) = (0.0f64, 0.0f64);
        run_until(&mut cl, 35.0, |cl| {
            dh = dh.max((cl.altitude() - h_hold).abs());
            dpsi = dpsi.max(wrap_pi(cl.plant_output("psi").unwrap()).abs());
        });
        println!(
            "{config:?} hover: max |dh| = {dh:.3e} m, max |dpsi| = {:.3e} deg",
            dpsi.to_degrees()
        );
        assert!(dh < 0.01, "{config:?}: {dh}");
        assert!(dpsi < 0.1f64.to_radians(), "{config:?}: {dpsi}");
    }
}

/// A +40 rad/s offset on rotor 1's command (a weak motor's opposite: a
/// rotor that runs fast) for 10 s: velocity, altitude and azimuth come back.
#[test]
fn rotor_speed_disturbance_is_rejected() {
    for config in CONFIGS {
        let mut cl = closed_loop(config, |_| {});
        run_until(&mut cl, 1.0, |_| {});
        cl.set_command_offsets(vec![("omega_cmd_1".into(), 40.0)]);
        let (mut dh, mut dpsi, mut dv) = (0.0f64, 0.0f64, 0.0f64);
        run_until(&mut cl, 11.0, |cl| {
            dh = dh.max((cl.altitude() - 50.0).abs());
            dpsi = dpsi.max(wrap_pi(cl.plant_output("psi").unwrap()).abs());
            dv = dv.max(cl.horizontal_speed());
        });
        let (h_end, psi_end, v_end) = (cl.altitude(), cl.plant_output("psi").unwrap(), cl.horizontal_speed());
        println!(
            "{config:?} disturbance: peak dh {dh:.3} m, dpsi {:.2} deg, speed {dv:.3} m/s; after 10 s: dh {:.2e} m, dpsi {:.2e} deg, speed {:.2e} m/s",
            dpsi.to_degrees(),
            h_end - 50.0,
            psi_end.to_degrees(),
            v_end
        );
        assert!((h_end - 50.0).abs() < 0.01, "{config:?}");
        assert!(psi_end.abs() < 0.1f64.to_radians(), "{config:?}");
        assert!(v_end < 0.05, "{config:?}");
    }
}

fn velocity_step(config: Config, lateral: bool) -> (StepFigures, f64) {
    let mut cl = closed_loop(config, |_| {});
    run_until(&mut cl, 1.0, |_| {});
    if lateral {
        cl.set_controller("v_ref", 5.0).unwrap();
    } else {
        cl.set_controller("u_ref", 5.0).unwrap();
    }
    let mut samples = Vec::new();
    let mut dh = 0.0f64;
    run_until(&mut cl, 11.0, |cl| {
        let v = cl.plant_output(if lateral { "v_e" } else { "v_n" }).unwrap();
        samples.push((cl.time(), v));
        dh = dh.max((cl.altitude() - 50.0).abs());
    });
    (step_figures(&samples, 1.0, 0.0, 5.0, 0.1), dh)
}

#[test]
fn forward_velocity_step() {
    for config in CONFIGS {
        let (f, dh) = velocity_step(config, false);
        println!(
            "{config:?} forward 0->5 m/s: settling (10 %) {:.2} s, overshoot {:.1} %, max |dh| {dh:.3} m",
            f.settling_time,
            f.overshoot * 100.0
        );
        assert!(f.settling_time < 5.0 && f.overshoot < 0.2 && dh < 0.5, "{config:?}");
    }
}

#[test]
fn lateral_velocity_step() {
    for config in CONFIGS {
        let (f, dh) = velocity_step(config, true);
        println!(
            "{config:?} lateral 0->5 m/s: settling (10 %) {:.2} s, overshoot {:.1} %, max |dh| {dh:.3} m",
            f.settling_time,
            f.overshoot * 100.0
        );
        assert!(f.settling_time < 5.0 && f.overshoot < 0.2 && dh < 0.5, "{config:?}");
    }
}

#[test]
fn azimuth_step_of_90_degrees() {
    for config in CONFIGS {
        let mut cl = closed_loop(config, |_| {});
        run_until(&mut cl, 1.0, |_| {});
        cl.set_controller("psi_ref", std::f64::consts::FRAC_PI_2).unwrap();
        let mut samples = Vec::new();
        let mut dh = 0.0f64;
        run_until(&mut cl, 9.0, |cl| {
            samples.push((cl.time(), cl.plant_output("psi").unwrap()));
            dh = dh.max((cl.altitude() - 50.0).abs());
        });
        let f = step_figures(&samples, 1.0, 0.0, std::f64::consts::FRAC_PI_2, 0.1);
        println!(
            "{config:?} azimuth 0->90 deg: settling (10 %) {:.2} s, overshoot {:.1} %, max |dh| {dh:.3} m",
            f.settling_time,
            f.overshoot * 100.0
        );
        assert!(f.settling_time < 5.0 && f.overshoot < 0.2, "{config:?}");
    }
}

#[test]
fn climb_then_hold() {
    for config in CONFIGS {
        let mut cl = closed_loop(config, |_| {});
        run_until(&mut cl, 1.0, |_| {});
        cl.set_controller("climb_rate_ref", 2.0).unwrap();
        let mut climb = Vec::new();
        run_until(&mut cl, 6.0, |cl| {
            climb.push((cl.time(), -cl.plant_output("v_d").unwrap()))
        });
        cl.set_controller("climb_rate_ref", 0.0).unwrap();
        let latched_at = cl.altitude();
        let mut overshoot = 0.0f64;
        run_until(&mut cl, 16.0, |cl| {
            overshoot = overshoot.max(cl.altitude() - latched_at)
        });
        let f = step_figures(&climb, 1.0, 0.0, 2.0, 0.1);
        let hold = cl.controller_output("altitude_hold").unwrap();
        println!(
            "{config:?} climb 2 m/s: settling {:.2} s, overshoot {:.1} %; latched {latched_at:.3} m, hold {hold:.3} m, rise past it {overshoot:.3} m, final error {:.2e} m",
            f.settling_time,
            f.overshoot * 100.0,
            cl.altitude() - hold
        );
        assert_eq!(
            hold, latched_at,
            "{config:?}: the hold is the altitude where the demand returned to zero"
        );
        assert!(f.settling_time < 5.0, "{config:?}");
        assert!((cl.altitude() - hold).abs() < 0.01, "{config:?}");
    }
}

/// docs/ARCHITECTURE.md §6 with the default plant and gains: both autopilots fly it
/// through and recover (no saturation-induced loss of control), and the
/// enhanced azimuth halves the ISE of azimuth at least. The altitude ratio
/// is printed here; eq. 14's shortfall with the load-map rotors (no rotor
/// reaches its limit: measured 0 % of the steps) is asserted in
/// `autopilot_velocity_coupling.rs` and fmu-tests/test_autopilot_closed_loop.py.
#[test]
fn evaluation_manoeuvre_basic_vs_enhanced() {
    let basic = run_manoeuvre(default_plant(), Autopilot::default(), false, H).unwrap();
    let enhanced = run_manoeuvre(default_plant(), Autopilot::default(), true, H).unwrap();
    println!("{}", report(&basic, &enhanced));
    for r in [&basic, &enhanced] {
        // the paper's 60° of inclination was flown
        assert!((r.peak_inclination - 60f64.to_radians()).abs() < 2f64.to_radians());
        // and control was recovered by the end: on the held altitude (10 cm)
        // and azimuth (0.5°) after 26 s of the coast
        assert!(r.final_errors.0.abs() < 0.1, "{:?}", r.final_errors);
        assert!(r.final_errors.1.abs() < 0.5f64.to_radians(), "{:?}", r.final_errors);
    }
    assert!(basic.ise_azimuth / enhanced.ise_azimuth >= 2.0);
}

/// With thrust margin (rotor limit 1300 rad/s on plant and autopilot, the
/// same for both runs) nothing saturates, and the inclination compensation
/// shows what it does on its own: a clear reduction of ISE_h.
#[test]
fn evaluation_manoeuvre_with_thrust_margin() {
    let margin = || {
        let mut q = default_plant();
        let mut a = Autopilot::default();
        set_real(&mut q, "omega_max", 1300.0).unwrap();
        set_real(&mut a, "omega_max", 1300.0).unwrap();
        (q, a)
    };
    let (q, a) = margin();
    let basic = run_manoeuvre(q, a, false, H).unwrap();
    let (q, a) = margin();
    let enhanced = run_manoeuvre(q, a, true, H).unwrap();
    println!("with omega_max = 1300 rad/s:\n{}", report(&basic, &enhanced));
    assert_eq!(basic.saturated_fraction, 0.0);
    assert_eq!(enhanced.saturated_fraction, 0.0);
    assert!(basic.ise_altitude / enhanced.ise_altitude > 2.0);
    assert!(enhanced.max_altitude_error < basic.max_altitude_error);
}
