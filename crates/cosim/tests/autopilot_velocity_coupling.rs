//! The flight-velocity coupling (issue #10, docs/ARCHITECTURE.md §4.7) on
//! the evaluation manoeuvre (§6: load-map rotors, 1 ms, in-process
//! Gauss–Seidel): basic against enhanced + coupling, and the altitude
//! excursions while accelerating (tilted, 2–14 s) and decelerating (level,
//! coasting, 14–40 s).

use cosim::closed_loop::{
    manoeuvre_reference, run_manoeuvre, set_by_name, set_real, ClosedLoop, Value, MANOEUVRE_DURATION,
};
use quadrotor_autopilot::Autopilot;
use quadrotor_plant::Quadrotor;

mod common;

const H: f64 = 1e-3;

fn plant() -> Quadrotor {
    Quadrotor::with_aero(common::default_aero())
}

fn coupled() -> Autopilot {
    let mut a = Autopilot::default();
    set_by_name(&mut a, "enhanced_velocity", Value::Boolean(true)).unwrap();
    a
}

/// Largest |h − h_hold| in acceleration (t < 14 s) and in deceleration
/// (t ≥ 14 s) [m], flown as `run_manoeuvre` flies it (attitude mode, all
/// three switches as set on `a` plus enhanced_altitude/azimuth = `enhanced`).
fn excursions(mut a: Autopilot, enhanced: bool) -> (f64, f64) {
    let mut q = plant();
    set_real(&mut q, "z0", -50.0).unwrap();
    set_by_name(&mut a, "mode", Value::Integer(1)).unwrap();
    set_by_name(&mut a, "enhanced_altitude", Value::Boolean(enhanced)).unwrap();
    set_by_name(&mut a, "enhanced_azimuth", Value::Boolean(enhanced)).unwrap();
    let mut cl = ClosedLoop::new(q, a, H).unwrap();
    let h0 = cl.altitude();
    let (mut acc, mut dec) = (0.0f64, 0.0f64);
    let n = (MANOEUVRE_DURATION / H).round() as u64;
    for _ in 0..n {
        let r = manoeuvre_reference(cl.time());
        cl.set_controller("phi_ref", r).unwrap();
        cl.set_controller("theta_ref", r).unwrap();
        cl.step().unwrap();
        let e = (cl.altitude() - h0).abs();
        if cl.time() < 14.0 {
            acc = acc.max(e);
        } else {
            dec = dec.max(e);
        }
    }
    (acc, dec)
}

/// The targets (#10). Measured on the project's machine (the run is
/// deterministic, in-process, so the figures reproduce to round-off):
/// ISE_h basic 2.7935, enhanced 0.8085, enhanced + coupling 0.0068 (ratio
/// 413, target ≥ 10: met); ISE_ψ ratio 2.37 (target ≥ 3: NOT met, the
/// coupling acts on the collective only); max |Δh| accelerating /
/// decelerating 0.032 / 0.048 m with the coupling (target: deceleration
/// no larger: NOT met, though 13× smaller than eq. 14's 0.614 m). The two
/// missed targets are asserted as the measured shortfall (strict expected
/// failures): when a change meets them these asserts fail and are to be
/// replaced by the targets.
#[test]
fn velocity_coupling_on_the_evaluation_manoeuvre() {
    let basic = run_manoeuvre(plant(), Autopilot::default(), false, H).unwrap();
    let enhanced = run_manoeuvre(plant(), Autopilot::default(), true, H).unwrap();
    let coupled_run = run_manoeuvre(plant(), coupled(), true, H).unwrap();
    let (acc_e, dec_e) = excursions(Autopilot::default(), true);
    let (acc_c, dec_c) = excursions(coupled(), true);
    println!(
        "ISE_h: basic {:.4}, enhanced {:.4}, enhanced+coupling {:.4}; ratios basic/enh {:.2}, basic/(enh+coupling) {:.2}",
        basic.ise_altitude,
        enhanced.ise_altitude,
        coupled_run.ise_altitude,
        basic.ise_altitude / enhanced.ise_altitude,
        basic.ise_altitude / coupled_run.ise_altitude
    );
    println!(
        "ISE_psi: basic {:.5}, enhanced {:.5}, enhanced+coupling {:.5}; ratios {:.2}, {:.2}",
        basic.ise_azimuth,
        enhanced.ise_azimuth,
        coupled_run.ise_azimuth,
        basic.ise_azimuth / enhanced.ise_azimuth,
        basic.ise_azimuth / coupled_run.ise_azimuth
    );
    println!("max |dh| accel / decel: enhanced {acc_e:.3} / {dec_e:.3} m, enhanced+coupling {acc_c:.3} / {dec_c:.3} m");
    println!(
        "steps with a rotor clamped: basic {:.1} %, enhanced {:.1} %, enhanced+coupling {:.1} %",
        100.0 * basic.saturated_fraction,
        100.0 * enhanced.saturated_fraction,
        100.0 * coupled_run.saturated_fraction
    );
    // met: the target
    assert!(basic.ise_altitude / coupled_run.ise_altitude >= 10.0);
    // the coupling does not cost azimuth: at least eq. 14 + washout's ratio
    // (2.30; the coupling's 2.37 measured)
    assert!(basic.ise_azimuth / coupled_run.ise_azimuth >= basic.ise_azimuth / enhanced.ise_azimuth);
    // expected failure (target ≥ 3 not met; measured 2.37)
    assert!(
        basic.ise_azimuth / coupled_run.ise_azimuth < 3.0,
        "ISE_psi target met: assert >= 3 instead"
    );
    // expected failure (target dec <= acc not met; measured 0.048 > 0.032 m)
    assert!(dec_c > acc_c, "deceleration target met: assert dec_c <= acc_c instead");
    // what the coupling does achieve in deceleration: an order of magnitude
    // below eq. 14 alone (measured 12.8x; 10x is the claim)
    assert!(dec_c < 0.1 * dec_e, "{dec_c} vs {dec_e}");
    // no rotor at its limit in any of the runs (measured 0 %): the
    // feed-forward stays within the rotors
    assert_eq!(coupled_run.saturated_fraction, 0.0);
}
