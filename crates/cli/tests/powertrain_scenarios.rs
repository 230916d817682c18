//! The powertrain (docs/ARCHITECTURE.md §2.8) in closed loop with the
//! paper's autopilot, in-process at 1 ms: rotor 1 losing its propeller in
//! hover, and the evaluation manoeuvre on a full and on emptier packs. The
//! figures are printed and recorded in docs/RESULTS.md §14.

use quadrotor_autopilot::Autopilot;
use quadrotor_fmu::closed_loop::{run_manoeuvre, set_real, ClosedLoop};
use quadrotor_plant::Quadrotor;

mod common;

const H: f64 = 1e-3;

fn plant(powertrain: bool) -> Quadrotor {
    let mut q = Quadrotor::with_aero(common::default_aero());
    q.parameters_mut().powertrain.enabled = powertrain;
    set_real(&mut q, "z0", -50.0).unwrap();
    q
}

/// Rotor 1 loses its propeller after 2 s of hover at 50 m (velocity mode,
/// the default autopilot, which has no failure handling: the paper's
/// design does not consider it). What happens, with and without the
/// powertrain: the thrust and torque of rotor 1 vanish, the vehicle rolls
/// and pitches towards rotor 1 (front right) and yaws; the autopilot
/// drives the opposite rotor down and the others up into their limits but
/// cannot hold the attitude with three rotors and no yaw authority, so
/// the inclination passes 90° within about a second and the vehicle falls
/// (or the step fails at the model's rate envelope, 200 rad/s).
#[test]
fn rotor_1_failing_in_hover_is_not_survived_by_the_papers_autopilot() {
    for powertrain in [false, true] {
        let mut cl = ClosedLoop::new(plant(powertrain), Autopilot::default(), H).unwrap();
        while cl.time() < 2.0 - 1e-9 {
            cl.step().unwrap();
        }
        cl.set_plant("prop_off_1", 1.0).unwrap();
        let (t0, h0) = (cl.time(), cl.altitude());
        let mut upset = None; // time the inclination passes 90°
        let mut ended = None;
        let mut peak_rate = 0.0f64;
        while cl.time() < t0 + 5.0 {
            if let Err(e) = cl.step() {
                ended = Some((cl.time(), e));
                break;
            }
            let gamma = cl.plant_output("inclination").unwrap();
            if upset.is_none() && gamma > std::f64::consts::FRAC_PI_2 {
                upset = Some(cl.time() - t0);
            }
            let r = ["p", "q", "r"].map(|n| cl.plant_output(n).unwrap());
            peak_rate = peak_rate.max((r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt());
            assert_eq!(cl.plant_output("thrust_1").unwrap(), 0.0);
        }
        let fallen = h0 - cl.altitude();
        println!(
            "rotor 1 off at {t0:.1} s (powertrain {powertrain}): inclination past 90 deg after {:?} s, peak body rate {peak_rate:.1} rad/s, altitude lost {fallen:.1} m by {:.2} s{}",
            upset.map(|t| (t * 1e3).round() / 1e3),
            cl.time(),
            ended.as_ref().map_or(String::new(), |(t, e)| format!("; the plant stopped at {t:.3} s: {e}"))
        );
        let upset = upset.expect("the attitude is lost");
        assert!(upset < 2.0, "powertrain {powertrain}: {upset} s");
        assert!(fallen > 5.0 || ended.is_some(), "powertrain {powertrain}: {fallen} m");
    }
}

/// The evaluation manoeuvre (45° for 10 s, docs/ARCHITECTURE.md §6) with
/// the powertrain on, on a full pack and on emptier ones. The manoeuvre
/// holds the rotors near 1120–1135 rad/s for 8 s (60° of inclination at up
/// to 20 m/s, the rotors' axial inflow large). The default powertrain
/// (T-Motor AT4130 KV300 on a 12S 6000 mAh pack, §2.8.5) gives that on a
/// full pack and down to a 15 % charge: the flight is the lag model's (the
/// PI's closed loop is the lag, C.4) to a millimetre. At 10 % the pack
/// gets through the manoeuvre, but its 75 kJ (8 % of the pack) bring it
/// to the cut-off at 37.3 s, in the hover after it: the controllers are
/// held there and the vehicle sinks (5.6 m by 40 s). At 5 % the cut-off
/// comes at 7.0 s, in the hold: all four controllers are held, the four
/// rotors turn at one speed, and the paper's autopilot (whose mixer does
/// not put the attitude before the collective) loses the attitude and the
/// height. (`quadrotor-fmu powertrain` flies the same through the
/// packaged FMUs, with figures.)
#[test]
fn the_manoeuvre_on_a_full_and_on_emptier_packs() {
    let lag = run_manoeuvre(plant(false), Autopilot::default(), false, H).unwrap();
    println!(
        "manoeuvre, lag model: max |dh| = {:.3} m, ISE_h = {:.3} m2 s",
        lag.max_altitude_error, lag.ise_altitude
    );
    assert!(lag.max_altitude_error < 1.2, "{}", lag.max_altitude_error);
    let mut figures = Vec::new();
    for soc in [1.0, 0.3, 0.1, 0.05] {
        let mut q = plant(true);
        set_real(&mut q, "battery_initial_soc", soc).unwrap();
        let r = run_manoeuvre(q, Autopilot::default(), false, H).unwrap();
        println!(
            "manoeuvre, pack at {soc}: max |dh| = {:.3} m, ISE_h = {:.3} m2 s, peak speed {:.1} m/s, saturated {:.1} % of the steps",
            r.max_altitude_error,
            r.ise_altitude,
            r.peak_speed,
            100.0 * r.saturated_fraction
        );
        figures.push(r);
    }
    // full and 30 %: unsaturated, the lag model's flight (to 1 cm: the
    // PI's closed loop is the lag exactly only for Q ∝ Ω², C.4)
    for r in &figures[..2] {
        assert_eq!(r.saturated_fraction, 0.0);
        assert!((r.max_altitude_error - lag.max_altitude_error).abs() < 0.01);
    }
    // 10 %: at the cut-off after the manoeuvre, metres lost; 5 %: at the
    // cut-off in the hold, the height lost by the tens of metres
    assert!(figures[2].saturated_fraction > 0.0 && figures[2].max_altitude_error > 2.0 * lag.max_altitude_error);
    assert!(figures[3].max_altitude_error > 10.0 * figures[2].max_altitude_error);
}

/// A vehicle file's `[powertrain]` section reaches the vehicle's plant
/// (`quadrotor-fmu vehicle build`): the switch on, each given value set
/// through the plant's table, the plant's default for each one left out.
#[test]
fn a_vehicle_files_powertrain_section_reaches_its_plant() {
    let text = r#"name = "Small"
[frame]
arm_length = "0.225 m"
mass = "1.2 kg"
inertia = ["0.012 kg m2", "0.012 kg m2", "0.022 kg m2"]
drag_areas = ["0.02 m2", "0.02 m2", "0.04 m2"]
[motor]
time_constant = "0.02 s"
max_speed = "1100 rad/s"
rotor_inertia = "2e-5 kg m2"
[propeller]
blades = 2
diameter = "10 in"
[propeller.geometry]
pitch = "4.5 in"
[powertrain]
kv = "920 rpm/V"
resistance = "0.12 Ohm"
no_load_current = "0.4 A"
cells_series = 3
cell_capacity = "2200 mAh"
initial_soc = 0.5
"#;
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/vehicles");
    let v = vehicle::Vehicle::parse(text, &dir.join("small.toml")).unwrap_or_else(|e| panic!("{e}"));
    let map = rotor_aero::default_loadmap_cached(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/loadmap"),
    )
    .unwrap();
    let plant = quadrotor_fmu::vehicle_build::plant_of(v, map).unwrap().plant;
    let p = plant.parameters().powertrain;
    let default = quadrotor_plant::PowertrainParams::default();
    assert!(p.enabled);
    assert!((p.motor.kt - 60.0 / (2.0 * std::f64::consts::PI * 920.0)).abs() < 1e-15);
    assert_eq!((p.motor.resistance, p.motor.no_load_current), (0.12, 0.4));
    assert_eq!((p.battery.series, p.battery.parallel), (3, default.battery.parallel));
    assert!((p.battery.cell_capacity - 2200.0 * 3.6).abs() < 1e-9);
    assert_eq!(p.battery.initial_soc, 0.5);
    assert_eq!(p.battery.cell_r0, default.battery.cell_r0);
}
