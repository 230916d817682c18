//! The "+" layout and the mirrored spins in the closed loop: a plant and an
//! autopilot configured alike (plant `layout`/`spin_mirrored`, autopilot
//! `layout`/`spin_mirrored`; docs/ARCHITECTURE.md §1.3, §4.3), flown
//! in-process at 1 ms with the default load map and the default gains,
//! meet the specifications the paper's pair meets
//! (`quadrotor_fmu::specifications`: hover, 5 m/s steps, 90° azimuth step),
//! the "+" pair's rotor disturbance with the velocity loops' √2 larger
//! integral error scale for "+" (below, with the cause, and the "x" law's
//! scale missing it). The "+" mixer's
//! weight 0.33·√2 gives the roll and pitch moment per unit u_Φ, u_Θ of the
//! "x" mixer, so the gains tuned for "x" hold unchanged.
//!
//! The control case shows what the autopilot's parameter is for: with the
//! mirrored plant and the paper's yaw column the yaw loop's sign is
//! reversed, and the azimuth step fails.

use quadrotor_autopilot::Autopilot;
use quadrotor_autopilot::PLUS_ERROR_SCALE;
use quadrotor_fmu::closed_loop::{set_by_name, set_real, Value};
use quadrotor_fmu::specifications::{azimuth_step, hover, rotor_disturbance, velocity_step, Outcome, Pair};
use quadrotor_plant::Quadrotor;

mod common;

/// The default plant (map rotors) with `layout` and `spin_mirrored`.
fn plant(layout: i32, mirrored: bool) -> Quadrotor {
    let mut q = Quadrotor::with_aero(common::default_aero());
    set_by_name(&mut q, "layout", Value::Integer(layout)).unwrap();
    set_by_name(&mut q, "spin_mirrored", Value::Boolean(mirrored)).unwrap();
    q
}

/// The default autopilot with the mixer for `layout` and `spin_mirrored`.
fn autopilot(layout: i32, mirrored: bool) -> Autopilot {
    let mut a = Autopilot::default();
    set_by_name(&mut a, "layout", Value::Integer(layout)).unwrap();
    set_by_name(&mut a, "spin_mirrored", Value::Boolean(mirrored)).unwrap();
    a
}

fn check(what: &str, o: Outcome) {
    println!(
        "{what}, {}: {} ({})",
        o.name,
        o.figures,
        if o.met { "met" } else { "missed" }
    );
    assert!(o.met, "{what}, {}: {}", o.name, o.figures);
}

#[test]
fn a_plus_pair_holds_hover_and_follows_5_m_s_steps() {
    let (q, a) = (plant(2, false), autopilot(2, false));
    let p = Pair {
        plant: &q,
        autopilot: &a,
    };
    check("+", hover(&p).unwrap());
    check("+", velocity_step(&p, false).unwrap());
    check("+", velocity_step(&p, true).unwrap());
}

/// The rotor disturbance ([`rotor_disturbance`]: rotor 1 commanded
/// 40 rad/s faster for 10 s) flown by the pair of `layout` with the
/// velocity loops' integral error scale `ki_velocity_error_scale` [m/s].
fn disturbed(layout: i32, error_scale: f64) -> Outcome {
    let (q, mut a) = (plant(layout, false), autopilot(layout, false));
    set_real(&mut a, "ki_velocity_error_scale", error_scale).unwrap();
    rotor_disturbance(&Pair {
        plant: &q,
        autopilot: &a,
    })
    .unwrap()
}

/// A figure of an outcome.
fn value(o: &Outcome, name: &str) -> f64 {
    o.values.iter().find(|v| v.0 == name).expect("the figure").1
}

/// The rotor disturbance on "+": the autopilot's velocity loops use √2
/// times `ki_velocity_error_scale` for "+" (`PLUS_ERROR_SCALE`,
/// `AutopilotParams::velocity_error_scale`). With the "x" law's e_a
/// (here: the parameter at 1/√2 m/s, so that "+" uses 1 m/s) the "+" pair
/// does not bring the speed below 5 cm/s within 10 s (7.8 cm/s; the
/// altitude and azimuth are held, 0.35 mm and 0.03°): the adaptive integral
/// k_i/(1 + (e/e_a)²) acts per axis, rotor 1 of "x" is on a diagonal and
/// drifts the vehicle on both axes with 1/√2 of the error each, where rotor
/// 1 of "+" is on the x axis and puts the whole error on one, whose
/// integral then fades more. With the integral linear (e_a = 1000 m/s) the
/// two layouts' flights have the same speed to 1 mm/s, so the mixer is not
/// the cause; with e_a·√2 the "+" loop fades as the "x" loops do, and the
/// specification is met (0.56 cm/s, as "x").
#[test]
fn a_plus_pair_meets_the_rotor_disturbance_with_its_error_scale() {
    let tuned = disturbed(2, 1.0);
    println!("+, e_a·√2, rotor disturbance: {}", tuned.figures);
    assert!(tuned.met, "{}", tuned.figures);
    let plus = disturbed(2, 1.0 / PLUS_ERROR_SCALE);
    println!("+, e_a = 1 m/s, rotor disturbance: {}", plus.figures);
    assert!(
        !plus.met && value(&plus, "speed") > 0.05,
        "the \"+\" pair with the \"x\" law's e_a now meets the rotor disturbance ({}): the √2 of velocity_error_scale is no longer needed",
        plus.figures
    );
    // altitude within 1 cm and azimuth within 0.1° all the same
    assert!(
        value(&plus, "altitude_error") < 0.01 && value(&plus, "azimuth_error") < 0.1f64.to_radians(),
        "{}",
        plus.figures
    );
    let x = disturbed(1, 1.0);
    println!("x, rotor disturbance: {}", x.figures);
    assert!(x.met, "{}", x.figures);
    // the tuned "+" drifts as "x" does: the same fading for the same drift
    // (within 1 mm/s, the linear integral's agreement below)
    assert!(
        (value(&tuned, "speed") - value(&x, "speed")).abs() < 1e-3,
        "{} vs {}",
        tuned.figures,
        x.figures
    );
    let (plus_linear, x_linear) = (disturbed(2, 1e3 / PLUS_ERROR_SCALE), disturbed(1, 1e3));
    println!("integral linear: +: {}; x: {}", plus_linear.figures, x_linear.figures);
    let (a, b) = (value(&plus_linear, "speed"), value(&x_linear, "speed"));
    assert!((a - b).abs() < 1e-3, "{a} vs {b}");
}

#[test]
fn a_mirrored_pair_turns_90_degrees_and_holds_hover() {
    for layout in [1, 2] {
        let (q, a) = (plant(layout, true), autopilot(layout, true));
        let p = Pair {
            plant: &q,
            autopilot: &a,
        };
        let what = format!("layout {layout}, mirrored");
        check(&what, azimuth_step(&p).unwrap());
        check(&what, hover(&p).unwrap());
    }
}

/// The mirrored plant with the paper's yaw column: +u_Ψ now speeds up the
/// rotors whose reaction yaws the body the other way, the yaw loop feeds
/// back positively, and the 90° step is missed (or the flight fails).
#[test]
fn a_mirrored_plant_with_the_papers_yaw_column_misses_the_azimuth_step() {
    let (q, a) = (plant(1, true), autopilot(1, false));
    let p = Pair {
        plant: &q,
        autopilot: &a,
    };
    match azimuth_step(&p) {
        Ok(o) => {
            println!("mismatched spins, {}: {}", o.name, o.figures);
            assert!(!o.met, "{}", o.figures);
        }
        Err(e) => println!("mismatched spins: the flight failed: {e}"),
    }
}
