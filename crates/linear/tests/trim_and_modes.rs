//! Trim, linearization and modes against physics (docs/ARCHITECTURE.md §12):
//! balance residuals, an independent formulation of the same flight (hover
//! in a headwind = level flight in still air), hand derivations of the hover
//! eigenvalues, and the nonlinear plant's own response to small steps.

mod common;

use quadrotor_linear::{
    linearize, mode_table, modes, trim, typical_size as typical, Coordinates, FlightCondition, LinearModel,
};
use quadrotor_plant::{euler_from_quaternion, Quadrotor, RotorInflow, RotorModelKind};

use common::map_plant;

fn quadratic_plant_without_drag() -> Quadrotor {
    let mut m = Quadrotor::default();
    m.parameters_mut().rotors.rotor_model = RotorModelKind::Quadratic;
    m.parameters_mut().vehicle.drag_area = [0.0; 3];
    m
}

/// Newton stops at 1e-12; the target is 1e-9 of the weight and of
/// the rotor torque.
const RESIDUAL: f64 = 1e-9;

#[test]
fn trims_balance_forces_and_moments_to_1e_9() {
    let m = map_plant();
    for cond in [
        FlightCondition::hover(),
        FlightCondition::level(5.0),
        FlightCondition::level(15.0).with_track(0.7),
        FlightCondition::climb(2.0),
        FlightCondition::climb(-1.0),
        FlightCondition::hover().with_wind([3.0, -2.0, 0.0]),
    ] {
        let t = trim(&m, &cond).unwrap_or_else(|e| panic!("{cond}: {e}"));
        assert!(
            t.force_residual < RESIDUAL && t.moment_residual < RESIDUAL,
            "{cond}: residuals {:e} (force / weight), {:e} (moment / rotor torque)",
            t.force_residual,
            t.moment_residual
        );
        for o in t.omega() {
            assert!(o > 0.0 && o < m.parameters().vehicle.omega_max, "{cond}: {o} rad/s");
        }
    }
    // forward flight north: the thrust tilts forward, nose down (θ < 0 in FRD/NED)
    let t = trim(&m, &FlightCondition::level(15.0)).unwrap();
    assert!(t.euler()[1] < -0.05, "pitch {} rad at 15 m/s", t.euler()[1]);
    // the hover trim is level to within the rotors' small asymmetries
    let h = trim(&m, &FlightCondition::hover()).unwrap();
    assert!(
        h.euler()[0].abs() < 0.01 && h.euler()[1].abs() < 0.01,
        "{:?}",
        h.euler()
    );
}

/// The rotors and the fuselage feel only the air-relative velocity: hovering
/// in a 10 m/s wind from the north is flying north at 10 m/s in still air,
/// nose into the wind. Two trims on different paths must agree; 1e-8
/// relative covers the two Newton solutions' 1e-12 residuals through a
/// Jacobian of order one.
#[test]
fn hover_in_a_headwind_is_level_flight_in_still_air() {
    let m = map_plant();
    let a = trim(&m, &FlightCondition::hover().with_wind([-10.0, 0.0, 0.0])).unwrap();
    let b = trim(&m, &FlightCondition::level(10.0)).unwrap();
    for k in 0..2 {
        assert!(
            (a.euler()[k] - b.euler()[k]).abs() < 1e-8,
            "{:?} vs {:?}",
            a.euler(),
            b.euler()
        );
    }
    for i in 0..4 {
        assert!((a.omega()[i] - b.omega()[i]).abs() < 1e-8 * b.omega()[i]);
    }
}

#[test]
fn a_condition_beyond_the_vehicle_is_refused_with_the_reason() {
    let m = map_plant();
    let e = trim(&m, &FlightCondition::level(80.0)).unwrap_err();
    assert!(e.contains("cannot be trimmed") || e.contains("did not converge"), "{e}");
    assert!(e.contains("80"), "the message names the condition: {e}");
    let mut q = quadratic_plant_without_drag();
    q.parameters_mut().vehicle.omega_max = 500.0; // below the 600 rad/s hover speed
    let e = trim(&q, &FlightCondition::hover()).unwrap_err();
    assert!(e.contains("omega_max"), "{e}");
}

fn names(l: &LinearModel) -> Vec<String> {
    l.states.iter().map(|s| s.name.clone()).collect()
}

/// Quadratic rotors, no fuselage drag, hover: nothing depends on velocity,
/// the gyroscopic moment vanishes (the spins cancel at equal speeds), so
/// the rigid body is a chain of integrators (12 eigenvalues 0) and the
/// motors are first-order lags (4 at −1/τ). 1e-9: the eigenvalues of a
/// nilpotent chain computed in floating point scatter by ~ε^(1/k) of the
/// entries for a chain of length k; the chains here are at most 4 long and
/// the finite differences are exact for these polynomials.
#[test]
fn quadratic_hover_is_integrators_and_motor_lags() {
    let m = quadratic_plant_without_drag();
    let t = trim(&m, &FlightCondition::hover()).unwrap();
    let l = linearize(&m, &t).unwrap();
    let ev = l.a.clone().complex_eigenvalues();
    let tau = m.parameters().vehicle.motor_time_constant;
    let mut zeros = 0;
    let mut lags = 0;
    for e in ev.iter() {
        if e.norm() < 1e-6 {
            zeros += 1;
        } else if (e.re + 1.0 / tau).abs() < 1e-9 && e.im.abs() < 1e-9 {
            lags += 1;
        }
    }
    assert_eq!((zeros, lags), (12, 4), "{ev}");
    // the chain's entries themselves are exact: u̇ = −g θ, v̇ = g φ
    let (u, v, phi, theta) = (3, 4, 6, 7);
    // and each of the twelve rigid-body states is one named integrator
    let named_first = modes(&l.a, &names(&l));
    for state in [
        "north position",
        "altitude",
        "forward speed",
        "pitch angle",
        "pitch rate",
        "heading",
        "yaw rate",
    ] {
        let name = format!("{state} (integrator)");
        assert!(
            named_first.iter().any(|m| m.name == name),
            "{name}\n{}",
            mode_table(&named_first)
        );
    }
    assert!((l.a[(u, theta)] + m.parameters().vehicle.g).abs() < 1e-9);
    assert!((l.a[(v, phi)] - m.parameters().vehicle.g).abs() < 1e-9);
    let named = modes(&l.a, &names(&l));
    assert_eq!(
        named.iter().filter(|m| m.name.starts_with("motor lag")).count(),
        4,
        "{}",
        mode_table(&named)
    );
}

/// A "+" vehicle (rotor 1 front, 2 right, 3 rear, 4 left, each at l):
/// quadratic rotors, no drag, hover. The trim has four equal speeds (the
/// moments cancel pairwise), and the roll and pitch effectiveness are those
/// of rotors at l on the axes: a thrust T = k_T Ω² at r = (x, y, 0) gives
/// the moment (−y T, x T, 0), so ∂ṗ/∂Ω_2 = −2 l k_T Ω/Ixx, ∂ṗ/∂Ω_4 =
/// +2 l k_T Ω/Ixx, ∂q̇/∂Ω_1 = +2 l k_T Ω/Iyy, and rotors 1 and 3 do not
/// roll. Tolerances: the trim's Newton stops at 1e-12, and central
/// differences are exact for the quadratic thrust, so 1e-9 relative.
#[test]
fn a_plus_vehicle_trims_level_and_rolls_on_its_side_rotors() {
    let mut m = quadratic_plant_without_drag();
    m.parameters_mut().rotors.layout = quadrotor_plant::Layout::Plus;
    let t = trim(&m, &FlightCondition::hover()).unwrap();
    let o = t.omega();
    for w in o {
        assert!((w - o[0]).abs() < 1e-9 * o[0], "{o:?}");
    }
    let l = linearize(&m, &t).unwrap();
    let p = m.parameters();
    let (arm, k_t, [ixx, iyy, _]) = (p.rotors.arm_length, p.rotors.k_thrust, p.vehicle.inertia);
    let e = 2.0 * arm * k_t * o[0];
    let i = |n: &str| l.state_index(n).unwrap();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1e-3);
    assert!(
        close(l.a[(i("p"), i("omega_2"))], -e / ixx),
        "{}",
        l.a[(i("p"), i("omega_2"))]
    );
    assert!(close(l.a[(i("p"), i("omega_4"))], e / ixx));
    assert!(close(l.a[(i("q"), i("omega_1"))], e / iyy));
    assert!(close(l.a[(i("q"), i("omega_3"))], -e / iyy));
    for (rate, rotor) in [("p", "omega_1"), ("p", "omega_3"), ("q", "omega_2"), ("q", "omega_4")] {
        assert!(l.a[(i(rate), i(rotor))].abs() < 1e-9 * e / ixx, "{rate}/{rotor}");
    }
}

/// With the map rotors the heave pole is λ = 4 (∂T/∂V_ax)(∂V_ax/∂w)/m =
/// 4 (∂T/∂V_ax)/m (V_ax = −w: a descent makes air enter from below), the
/// derivative taken from the map itself. 1 %: the map is interpolated
/// linearly, so both are slopes of the same cell; the rest is the heave
/// mode's weak coupling to the others.
#[test]
fn map_heave_pole_is_the_maps_axial_thrust_slope() {
    let m = map_plant();
    let t = trim(&m, &FlightCondition::hover()).unwrap();
    let l = linearize(&m, &t).unwrap();
    let omega = t.omega();
    let h = 1e-3;
    let mut slope = 0.0;
    for o in omega {
        let thrust = |v_ax: f64| {
            m.with_plant(|p| {
                let inflow = RotorInflow {
                    axial: v_ax,
                    in_plane: 0.0,
                    direction: [1.0, 0.0],
                };
                Ok(p.rotors
                    .model
                    .loads(o, &inflow, p.rotors.inputs.rho, false)
                    .unwrap()
                    .loads
                    .thrust)
            })
            .unwrap()
        };
        slope += (thrust(h) - thrust(-h)) / (2.0 * h);
    }
    let expected = slope / m.parameters().vehicle.mass; // Σ_i ∂T_i/∂V_ax / m
    assert!(expected < 0.0, "more axial inflow, less thrust: {expected}");
    let named = modes(&l.a, &names(&l));
    let heave = named
        .iter()
        .filter(|m| m.im == 0.0)
        .min_by(|a, b| (a.re - expected).abs().total_cmp(&(b.re - expected).abs()))
        .unwrap();
    assert!(
        (heave.re - expected).abs() < 0.01 * expected.abs(),
        "heave pole {} 1/s, from the map {expected} 1/s\n{}",
        heave.re,
        mode_table(&named)
    );
    assert!(heave.name.starts_with("heave subsidence"), "{}", heave.name);
    assert!(l.step_check.worst < l.step_check.tolerance);
}

/// δx of the nonlinear plant flown from the trim with inputs u0 + du, and of
/// the linear model, every 1 ms over `seconds`.
fn responses(m: &Quadrotor, l: &LinearModel, du: [f64; 7], seconds: f64) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let dt = 1e-3;
    let n = (seconds / dt).round() as usize;
    let c = Coordinates::new(m);
    let x0 = &l.trim.x;
    let u: [f64; 7] = std::array::from_fn(|k| l.trim.u[k] + du[k]);
    let mut q = m.clone();
    let s = c.plant_state(x0, &l.trim.u);
    let out = *q.last_outputs();
    q.commit(s, out);
    *q.inputs_mut() = quadrotor_linear::inputs(&u);
    let nx = x0.len();
    let mut dx = vec![0.0; nx];
    let du = nalgebra::DVector::from_column_slice(&du);
    let f = |x: &[f64]| -> Vec<f64> {
        let xv = nalgebra::DVector::from_column_slice(x);
        (&l.a * xv + &l.b * &du).iter().copied().collect()
    };
    let (mut nl, mut lin) = (Vec::new(), Vec::new());
    for _ in 0..n {
        let (x, _) = q.integrate(dt).unwrap();
        let out = *q.last_outputs();
        q.commit(x, out);
        let (phi, theta, psi) = euler_from_quaternion(&x.body.unit_attitude());
        let b = &x.body;
        let mut v = vec![
            b.position.x,
            b.position.y,
            b.position.z,
            b.velocity.x,
            b.velocity.y,
            b.velocity.z,
            phi,
            theta,
            psi,
            b.rates.x,
            b.rates.y,
            b.rates.z,
        ];
        if nx == 16 {
            v.extend_from_slice(&x.omega);
        }
        nl.push(v.iter().zip(x0).map(|(a, b)| a - b).collect());
        // RK4 on the linear model
        let k1 = f(&dx);
        let k2 = f(&dx.iter().zip(&k1).map(|(a, k)| a + 0.5 * dt * k).collect::<Vec<_>>());
        let k3 = f(&dx.iter().zip(&k2).map(|(a, k)| a + 0.5 * dt * k).collect::<Vec<_>>());
        let k4 = f(&dx.iter().zip(&k3).map(|(a, k)| a + dt * k).collect::<Vec<_>>());
        for i in 0..nx {
            dx[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        lin.push(dx.clone());
    }
    (nl, lin)
}

/// For each state that responds to first order — its peak, measured in its
/// typical size, at least a tenth of the largest — the largest difference
/// between the responses relative to the nonlinear peak. The states left
/// out move by second-order effects (the altitude lost to a 2° tilt, say)
/// that no linearization contains.
fn disagreement(nl: &[Vec<f64>], lin: &[Vec<f64>], names: &[String]) -> Vec<(String, f64, f64)> {
    let nx = names.len();
    let peak: Vec<f64> = (0..nx)
        .map(|k| nl.iter().map(|v| v[k].abs()).fold(0.0, f64::max))
        .collect();
    let largest = (0..nx).map(|k| peak[k] / typical(k)).fold(0.0, f64::max);
    (0..nx)
        .filter(|&k| peak[k] / typical(k) >= 0.1 * largest)
        .map(|k| {
            let diff = nl.iter().zip(lin).map(|(a, b)| (a[k] - b[k]).abs()).fold(0.0, f64::max);
            (names[k].clone(), diff / peak[k], peak[k])
        })
        .collect()
}

const ONE_ROTOR: [f64; 7] = [0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
const ALL_FOUR: [f64; 7] = [1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0];

/// The largest disagreement of the responses to `steps` from the hover
/// trim of `m` over 2 s, and the report of every state.
fn hover_steps(m: &Quadrotor, steps: &[(&str, [f64; 7])]) -> (f64, String) {
    let t = trim(m, &FlightCondition::hover()).unwrap();
    let l = linearize(m, &t).unwrap();
    let names = names(&l);
    let mut report = String::new();
    let mut worst: f64 = 0.0;
    for (what, du) in steps {
        let (nl, lin) = responses(m, &l, *du, 2.0);
        for (name, rel, peak) in disagreement(&nl, &lin, &names) {
            report.push_str(&format!(
                "{what}: {name} differs by {:.3} % of its peak {peak:.3e}\n",
                100.0 * rel
            ));
            worst = worst.max(rel);
        }
    }
    (worst, report)
}

/// Hover, 1 rad/s on all four rotor commands (the second step):
/// the linear and nonlinear responses agree within 1 % of the peak over
/// 2 s on every state that responds to first order.
#[test]
fn a_collective_step_from_hover_matches_the_nonlinear_plant_within_1_percent() {
    let (worst, report) = hover_steps(&map_plant(), &[("1 rad/s on all four", ALL_FOUR)]);
    assert!(worst < 0.01, "largest disagreement {:.3} %:\n{report}", 100.0 * worst);
}

/// The quadratic rotors, whose loads are smooth in the inflow: the one-rotor
/// and the collective step within 1 %.
#[test]
fn rotor_steps_match_the_nonlinear_plant_within_1_percent_with_smooth_rotors() {
    let mut m = Quadrotor::default();
    m.parameters_mut().rotors.rotor_model = RotorModelKind::Quadratic;
    let (worst, report) = hover_steps(
        &m,
        &[("0.1 rad/s on rotor 1", ONE_ROTOR), ("1 rad/s on all four", ALL_FOUR)],
    );
    assert!(worst < 0.01, "largest disagreement {:.3} %:\n{report}", 100.0 * worst);
}

/// One step's comparison: the largest relative disagreement over the
/// first-order states, each such state's (name, disagreement relative to
/// its peak, peak), and the peak of every state by index in each model.
struct Comparison {
    worst: f64,
    states: Vec<(String, f64, f64)>,
    peaks: Vec<f64>,
    linear_peaks: Vec<f64>,
}

/// `du` from the hover trim of `m` over 2 s, compared.
fn compare(m: &Quadrotor, du: [f64; 7]) -> Comparison {
    let t = trim(m, &FlightCondition::hover()).unwrap();
    let l = linearize(m, &t).unwrap();
    let (nl, lin) = responses(m, &l, du, 2.0);
    let states = disagreement(&nl, &lin, &names(&l));
    let peak = |r: &[Vec<f64>]| -> Vec<f64> {
        (0..r[0].len())
            .map(|k| r.iter().map(|v| v[k].abs()).fold(0.0, f64::max))
            .collect()
    };
    Comparison {
        worst: states.iter().map(|s| s.1).fold(0.0, f64::max),
        states,
        peaks: peak(&nl),
        linear_peaks: peak(&lin),
    }
}

fn report(c: &Comparison) -> String {
    c.states
        .iter()
        .map(|(name, rel, peak)| format!("{name} differs by {:.4} % of its peak {peak:.3e}\n", 100.0 * rel))
        .collect()
}

/// The map rotors, 0.1 and 0.05 rad/s on rotor 1 from the hover trim: every
/// state that responds to first order — the heading ψ apart, below — within
/// 1 % of its own peak over 2 s, and the largest disagreement, with ψ and
/// without, falling with the step as a linearization's must. The linear
/// model is the plant's first-order part, so what it leaves out is second
/// order: relative to a peak that is itself ∝ the step, the error is ∝ the
/// step, and halving the step halves it (0.6 allows for the higher-order
/// rest; a kink in the loads — the cone T0 + k·|V_ip| of a map interpolated
/// linearly from V_ip = 0 — keeps it constant or lets it grow: measured
/// with that map, 6.6 % in ψ at 0.1 rad/s and more at 0.05). The loads are
/// C1 at hover (docs/ARCHITECTURE.md §3.7), which is what this measures.
/// Measured: at most 0.34 % (u) at 0.1 rad/s, 0.16 % at 0.05 (ψ 5.97 % and
/// 3.07 %). A state's own error near 0.05 % need not halve (q: 0.075 % →
/// 0.045 %): the ratio is asked of the largest.
#[test]
fn one_rotor_steps_from_hover_match_the_map_plant_to_first_order() {
    let m = map_plant();
    let full = compare(&m, ONE_ROTOR);
    let half = compare(&m, ONE_ROTOR.map(|v| 0.5 * v));
    let text = format!("0.1 rad/s:\n{}0.05 rad/s:\n{}", report(&full), report(&half));
    let worst_but_psi = |c: &Comparison| {
        c.states
            .iter()
            .filter(|s| s.0 != "psi")
            .map(|s| s.1)
            .fold(0.0, f64::max)
    };
    for (a, b) in full.states.iter().zip(&half.states) {
        assert_eq!(a.0, b.0, "the same states respond:\n{text}");
    }
    assert!(
        worst_but_psi(&full) < 0.01 && worst_but_psi(&half) < 0.01,
        "not within 1 %:\n{text}"
    );
    for (what, a, b) in [
        ("every state", full.worst, half.worst),
        ("every state but psi", worst_but_psi(&full), worst_but_psi(&half)),
    ] {
        assert!(
            b <= 0.6 * a,
            "{what}: the error does not fall with the step ({:.4} % at 0.1 rad/s, {:.4} % at 0.05):\n{text}",
            100.0 * a,
            100.0 * b
        );
    }
}

/// STRICT EXPECTED FAILURE (the target for ψ, missed by a second-
/// order effect that is not the rotor loads'): ψ within 1 % of its peak
/// after 0.1 and 0.05 rad/s on rotor 1. Measured 5.97 % and 3.07 %: the
/// error halves with the step (the test above), so it is second order, and
/// the yaw rate r agrees to 0.017 %. What the linear ψ̇ = r leaves out is the
/// Euler kinematics' q·sin φ/cos θ: the step rolls and pitches the vehicle
/// (φ, θ ≈ 0.015 rad, q ≈ 0.01 rad/s) while ψ's own peak is only 1.9 mrad,
/// so q·φ is a tenth of r. A step of 0.017 rad/s or less would meet 1 %.
/// Passes (as `should_panic`) while the target is missed.
#[test]
#[should_panic(expected = "psi differs")]
fn the_heading_after_a_one_rotor_step_parts_by_more_than_1_percent_through_the_euler_kinematics() {
    let m = map_plant();
    for du in [ONE_ROTOR, ONE_ROTOR.map(|v| 0.5 * v)] {
        let c = compare(&m, du);
        let (_, rel, _) = c
            .states
            .iter()
            .find(|s| s.0 == "psi")
            .expect("psi responds to first order");
        assert!(
            *rel < 0.01,
            "expected failure (measured 5.97 % and 3.07 %): psi differs by {:.3} %",
            100.0 * rel
        );
    }
}

/// Gusts of 0.1 and 0.05 m/s from the north at hover, the fuselage drag
/// areas at 0 (drag ∝ |v|·v has no linear part at zero airspeed, so no
/// linear model follows it; without it the test isolates the rotor loads).
/// The rotors' H-forces are odd in V_ip (∝ V_ip near 0), so the north speed
/// and position respond to first order: within 2 % of their peaks
/// (measured 0.076 % and 0.039 %). The pitch and the pitch rate would too
/// if the loads gave a pitching moment, but the hubs are at the centre of
/// mass's height and the rolling moments of the two spin directions cancel:
/// neither model moves them (below 10⁻²⁰ rad, rad/s). Thrust and torque are
/// even in V_ip (slope 0 at V_ip = 0): the altitude and the down speed
/// respond to second order only, so when the gust halves they fall 4×
/// (measured 4.02×; at least 3× asked); a cone in V_ip makes them fall 2×.
#[test]
fn gusts_at_hover_without_fuselage_drag_are_first_order_in_the_north_and_second_order_in_height() {
    let mut m = map_plant();
    m.parameters_mut().vehicle.drag_area = [0.0; 3];
    let gust = |w: f64| [0.0, 0.0, 0.0, 0.0, -w, 0.0, 0.0];
    let full = compare(&m, gust(0.1));
    let half = compare(&m, gust(0.05));
    let text = format!("0.1 m/s:\n{}0.05 m/s:\n{}", report(&full), report(&half));
    for c in [&full, &half] {
        for want in ["x", "u"] {
            let (_, rel, _) = c
                .states
                .iter()
                .find(|s| s.0 == want)
                .unwrap_or_else(|| panic!("{want} does not respond to first order:\n{text}"));
            assert!(*rel < 0.02, "{want}: {:.3} %:\n{text}", 100.0 * rel);
        }
        // theta (index 7) and q (10): still, in both models
        for k in [7, 10] {
            assert!(c.peaks[k] < 1e-20 && c.linear_peaks[k] < 1e-20, "state {k}:\n{text}");
        }
    }
    // altitude (z, index 2) and down speed (w, index 5)
    for k in [2, 5] {
        let fall = full.peaks[k] / half.peaks[k];
        assert!(
            fall >= 3.0,
            "state {k} falls {fall:.2}x when the gust halves ({:.3e} → {:.3e}):\n{text}",
            full.peaks[k],
            half.peaks[k]
        );
    }
}
