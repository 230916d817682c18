//! The flight-velocity coupling (docs/ARCHITECTURE.md §4.7) on
//! the evaluation manoeuvre (§6: load-map rotors, 1 ms, in-process
//! Gauss–Seidel): basic against enhanced + coupling, and the altitude
//! excursions while accelerating (tilted, 2–14 s) and decelerating (level,
//! coasting, 14–40 s).

use quadrotor_autopilot::Autopilot;
use quadrotor_fmu::closed_loop::{
    manoeuvre_reference, run_manoeuvre, set_by_name, set_real, ClosedLoop, Value, MANOEUVRE_DURATION,
};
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

/// The coupling's targets. Measured on the project's machine (the run is
/// deterministic, in-process, so the figures reproduce to round-off):
/// ISE_h basic 2.7966, enhanced 0.8102, enhanced + coupling 0.0117 (ratio
/// 239, target ≥ 10); ISE_ψ basic 0.0680, enhanced 0.0296, enhanced +
/// coupling 0.0151 (ratio 4.51, target ≥ 3, met by the exact yaw-rate
/// target VC-4); max |Δh| accelerating / decelerating 0.058 / 0.048 m with
/// the coupling (target: deceleration no larger; eq. 14 alone 0.382 /
/// 0.615 m). The ordering is met since the thrust model is smooth and even
/// in the in-plane speed (VC-1, docs/ARCHITECTURE.md §4.7): the model
/// with a linear μ term (a cone at μ = 0) gave 0.032 / 0.048 m.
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
    // the targets (measured 239 and 4.51)
    assert!(basic.ise_altitude / coupled_run.ise_altitude >= 10.0);
    assert!(basic.ise_azimuth / coupled_run.ise_azimuth >= 3.0);
    // the ordering target: the deceleration's excursion no larger than the
    // acceleration's (measured 0.048 against 0.058 m)
    assert!(dec_c <= acc_c, "deceleration {dec_c} m, acceleration {acc_c} m");
    // and both an order of magnitude below eq. 14 alone (measured 6.6x
    // and 12.8x smaller; 5x and 10x are the claims)
    assert!(acc_c < 0.2 * acc_e, "{acc_c} vs {acc_e}");
    assert!(dec_c < 0.1 * dec_e, "{dec_c} vs {dec_e}");
    // no rotor at its limit in any of the runs (measured 0 %): the
    // feed-forward stays within the rotors
    assert_eq!(coupled_run.saturated_fraction, 0.0);
}

// ------------------------------------------------------------ robustness ----

/// A difference between the plant and what the autopilot was tuned for
/// (the robustness cases). The autopilot keeps every default: its
/// hover trim `omega_hover` and its thrust model (VC-1) are those of the
/// default vehicle at ρ = 1.225 kg/m³ in still air.
#[derive(Debug, Clone, Copy)]
enum Case {
    /// The plant's mass times the factor.
    Mass(f64),
    /// A steady wind [m/s] along (positive: with the flight) and across the
    /// manoeuvre's track. The vehicle starts drifting with the air (ground
    /// velocity = wind, airspeed 0), so the flight relative to the air is
    /// the still-air flight; only the coupling, which sees the velocity
    /// over ground, is misinformed by the wind.
    Wind { along: f64, across: f64 },
    /// The plant's air density times the factor: every rotor load (and the
    /// fuselage drag) scales with ρ (the load map stores T/ρ, §3.4), so
    /// 0.9 makes the rotors 10 % weaker at every Ω and inflow than the
    /// autopilot's model believes.
    Density(f64),
}

/// Unit vector (north, east) of the horizontal thrust at φ = θ = 45°, ψ = 0:
/// the track of the evaluation manoeuvre. The disk normal −z_b has the
/// horizontal components (−cos φ sin θ, sin φ) (ZYX, §1.2).
fn track() -> (f64, f64) {
    let a = std::f64::consts::FRAC_PI_4;
    let (n, e) = (-a.cos() * a.sin(), a.sin());
    let norm = n.hypot(e);
    (n / norm, e / norm)
}

fn case_plant(case: Case) -> Quadrotor {
    let mut q = plant();
    match case {
        Case::Mass(f) => {
            let m = quadrotor_fmu::closed_loop::get_real(&q, "mass").unwrap();
            set_real(&mut q, "mass", m * f).unwrap();
        }
        Case::Wind { along, across } => {
            let (dn, de) = track();
            // across: to the right of the track, (−d_e, d_n)
            let (wn, we) = (along * dn - across * de, along * de + across * dn);
            for (input, initial, x) in [("wind_n", "u0", wn), ("wind_e", "v0", we)] {
                set_real(&mut q, input, x).unwrap();
                // ψ0 = φ0 = θ0 = 0: the body axes are the NED axes
                set_real(&mut q, initial, x).unwrap();
            }
        }
        Case::Density(f) => {
            let rho = quadrotor_fmu::closed_loop::get_real(&q, "rho").unwrap();
            set_real(&mut q, "rho", rho * f).unwrap();
        }
    }
    q
}

/// The evaluation manoeuvre with the basic, the enhanced and the enhanced +
/// coupling autopilot on the plant of `case`; prints the row of the
/// robustness table and checks the requirement: the coupling makes
/// neither ISE worse than the basic autopilot's.
///
/// Measured (ISE_h ratio basic/enhanced and basic/(enhanced + coupling);
/// ISE_ψ ratio basic/(enhanced + coupling); share of steps with a rotor
/// clamped), against 3.45 / 239 / 4.51 / 0 % with the nominal plant:
///
/// | case | ISE_h enh. | ISE_h coupl. | ISE_ψ coupl. | clamped |
/// |---|---:|---:|---:|---:|
/// | mass −20 % | 4.14 | 49.3 | 4.25 | 0 % |
/// | mass +20 % | 1.10 | 2.00 | 4.58 | 21 % |
/// | 5 m/s headwind | 3.45 | 44.8 | 4.46 | 0 % |
/// | 5 m/s crosswind | 3.45 | 216 | 4.50 | 0 % |
/// | rotors 10 % weaker (ρ × 0.9) | 3.16 | 196 | 4.33 | 0 % |
///
/// The coupling helps least with the heavier vehicle: at 60° it needs 2.4×
/// the hover thrust of the default vehicle and the rotors reach `omega_max`
/// in 21–22 % of the steps for every autopilot alike, so no feed-forward can
/// add thrust there. Next least in the headwind: the coupling reads the
/// velocity over ground, 5 m/s short of the airspeed along the track, and
/// under-compensates the inflow (§4.7).
fn robustness(case: Case) -> [quadrotor_fmu::closed_loop::ManoeuvreResult; 3] {
    let basic = run_manoeuvre(case_plant(case), Autopilot::default(), false, H).unwrap();
    let enhanced = run_manoeuvre(case_plant(case), Autopilot::default(), true, H).unwrap();
    let coupled_run = run_manoeuvre(case_plant(case), coupled(), true, H).unwrap();
    println!(
        "{case:?}: ISE_h basic {:.4} enhanced {:.4} coupled {:.4} (ratios {:.2} / {:.2}); ISE_psi basic {:.5} enhanced {:.5} coupled {:.5} (ratios {:.2} / {:.2}); clamped {:.1} / {:.1} / {:.1} %",
        basic.ise_altitude,
        enhanced.ise_altitude,
        coupled_run.ise_altitude,
        basic.ise_altitude / enhanced.ise_altitude,
        basic.ise_altitude / coupled_run.ise_altitude,
        basic.ise_azimuth,
        enhanced.ise_azimuth,
        coupled_run.ise_azimuth,
        basic.ise_azimuth / enhanced.ise_azimuth,
        basic.ise_azimuth / coupled_run.ise_azimuth,
        100.0 * basic.saturated_fraction,
        100.0 * enhanced.saturated_fraction,
        100.0 * coupled_run.saturated_fraction,
    );
    assert!(
        coupled_run.ise_altitude <= basic.ise_altitude,
        "{case:?}: the coupling makes ISE_h worse than the basic autopilot"
    );
    assert!(
        coupled_run.ise_azimuth <= basic.ise_azimuth,
        "{case:?}: the coupling makes ISE_psi worse than the basic autopilot"
    );
    // and the azimuth target of the nominal plant holds in every case
    // (measured 4.25 to 4.58: VC-4 uses the measured q and Φ only, which no
    // case misinforms)
    assert!(
        basic.ise_azimuth / coupled_run.ise_azimuth >= 3.0,
        "{case:?}: ISE_psi ratio {}",
        basic.ise_azimuth / coupled_run.ise_azimuth
    );
    [basic, enhanced, coupled_run]
}

#[test]
fn robustness_to_a_lighter_vehicle() {
    robustness(Case::Mass(0.8));
}

#[test]
fn robustness_to_a_heavier_vehicle() {
    robustness(Case::Mass(1.2));
}

#[test]
fn robustness_to_a_headwind() {
    wind_case(Case::Wind {
        along: -5.0,
        across: 0.0,
    });
}

#[test]
fn robustness_to_a_crosswind() {
    wind_case(Case::Wind {
        along: 0.0,
        across: 5.0,
    });
}

#[test]
fn robustness_to_weaker_rotors() {
    robustness(Case::Density(0.9));
}

/// In a steady wind, started drifting with the air, the basic and the
/// enhanced autopilot fly the still-air flight (Galilean invariance: they
/// use no velocity in attitude mode, and the plant's loads depend on the
/// velocity relative to the air only).
fn wind_case(case: Case) {
    let [basic, enhanced, _] = robustness(case);
    let still_basic = run_manoeuvre(plant(), Autopilot::default(), false, H).unwrap();
    let still_enhanced = run_manoeuvre(plant(), Autopilot::default(), true, H).unwrap();
    for (wind, still) in [(basic, still_basic), (enhanced, still_enhanced)] {
        let rel = |a: f64, b: f64| (a - b).abs() / b;
        println!(
            "{case:?}: ISE_h {:.3e}, ISE_psi {:.3e} relative to still air",
            rel(wind.ise_altitude, still.ise_altitude),
            rel(wind.ise_azimuth, still.ise_azimuth)
        );
        // round-off only: v − v_wind is formed from other numbers in wind
        // (measured ≤ 3e-13 in both ISEs); 1e-9 leaves room for other
        // compilers' rounding and would catch any use of the ground velocity
        assert!(rel(wind.ise_altitude, still.ise_altitude) < 1e-9);
        assert!(rel(wind.ise_azimuth, still.ise_azimuth) < 1e-9);
    }
}
