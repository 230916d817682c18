//! The linear model with the plant's powertrain (docs/ARCHITECTURE.md
//! §2.8, §12.2–12.5): the trim's controller integrals and RC voltage, the
//! motor and speed-controller poles, the battery's poles and the rigid
//! body's modes against the lag model's — every expected value computed
//! from the parameters (none of today's defaults is written here).

mod common;

use fmi_export::logging::MemoryLog;
use fmi_export::FmuModel;
use nalgebra::{Complex, DMatrix, DVector};
use quadrotor_linear::{linearize, mode_table, trim, FlightCondition, LinearModel, QuadrotorLinear};
use quadrotor_plant::{Quadrotor, RotorModelKind};

use common::map_plant;

fn powered(mut m: Quadrotor) -> Quadrotor {
    m.parameters_mut().powertrain.enabled = true;
    m
}

fn quadratic_plant_without_drag() -> Quadrotor {
    let mut m = Quadrotor::default();
    m.parameters_mut().rotors.rotor_model = RotorModelKind::Quadratic;
    m.parameters_mut().vehicle.drag_area = [0.0; 3];
    m
}

fn hover(m: &Quadrotor) -> LinearModel {
    let t = trim(m, &FlightCondition::hover()).unwrap();
    linearize(m, &t).unwrap()
}

fn eigenvalues(a: &DMatrix<f64>) -> Vec<Complex<f64>> {
    a.clone().complex_eigenvalues().iter().copied().collect()
}

/// dE/ds of the pack \[V\]: n_s times the derivative of Chen &
/// Rincón-Mora's curve (`quadrotor_plant::cell_open_circuit_voltage`),
/// E_oc' = 36.085 e^(−35 s) + 0.2156 − 0.2356 s + 0.9603 s².
fn pack_emf_slope(m: &Quadrotor, s: f64) -> f64 {
    let ns = f64::from(m.parameters().powertrain.battery.series);
    ns * (35.0 * 1.031 * (-35.0 * s).exp() + 0.2156 - 2.0 * 0.1178 * s + 3.0 * 0.3201 * s * s)
}

/// The battery's two poles for the trim of `l` (hover, no controller
/// saturated): with the motors' power P fixed by the rotors, the pack
/// current is i = P/V with V² − (E(s) − v₁) V + R₀ P = 0 (P.2), so
/// ∂i/∂v₁ = g = i/(V − R₀ i) and ∂i/∂s = −g E'(s); B.1 and B.2 then give
/// the block [[g E'/Q, −g/Q], [−g E'/C₁, g/C₁ − 1/(R₁ C₁)]] (pack values),
/// whose eigenvalues are returned (RC pole, charge pole). The current and
/// voltage are the trim's: i = −Q ṡ₀, V = E(s) − v₁ − R₀ i (B.3).
fn battery_poles(m: &Quadrotor, l: &LinearModel) -> (f64, f64) {
    let b = &m.parameters().powertrain.battery;
    let (soc, v1) = (
        l.states[l.state_index("soc").unwrap()].trim,
        l.states[l.state_index("v_rc").unwrap()].trim,
    );
    let q = b.capacity();
    let i = -q * l.f0[l.state_index("soc").unwrap()];
    let v = b.open_circuit_voltage(soc) - v1 - b.r0() * i;
    let g = i / (v - b.r0() * i);
    let e1 = pack_emf_slope(m, soc);
    let (a11, a12, a21, a22) = (
        g * e1 / q,
        -g / q,
        -g * e1 / b.c1(),
        g / b.c1() - 1.0 / (b.r1() * b.c1()),
    );
    let tr = a11 + a22;
    let det = a11 * a22 - a12 * a21;
    let disc = (tr * tr - 4.0 * det).sqrt();
    ((tr - disc) / 2.0, (tr + disc) / 2.0)
}

/// The trim is an equilibrium of every state but the state of charge: each
/// controller's integral is the voltage K_t Ω + R (Q/K_t + I₀) that holds
/// the trim speed against the rotor's shaft torque Q (M.1, M.2 at Ω̇ = 0;
/// Q the trim's `torque_i` output), v₁ = R₁,pack i (B.2 at rest, i the pack
/// current −Q_cap ṡ₀), and the rates of the body, the rotors and the
/// controllers vanish. Tolerances: 1e-12 relative for ξ and v₁ (the same
/// arithmetic in another order, and the fixed point's 1e-15 stop); the
/// rates 1e-9 of their scales (Newton's 1e-12 balance); ṡ₀ < 0. Hover and
/// level flight at 10 m/s.
#[test]
fn the_trim_holds_the_speeds_and_only_the_charge_drifts() {
    let m = powered(map_plant());
    for cond in [FlightCondition::hover(), FlightCondition::level(10.0).with_track(0.5)] {
        let t = trim(&m, &cond).unwrap();
        trim_is_an_equilibrium_but_for_the_charge(&m, &linearize(&m, &t).unwrap());
    }
}

fn trim_is_an_equilibrium_but_for_the_charge(m: &Quadrotor, l: &LinearModel) {
    assert_eq!(l.states.len(), 22);
    let pt = &m.parameters().powertrain;
    let (kt, r, i0) = (pt.motor.kt, pt.motor.resistance, pt.motor.no_load_current);
    for k in 1..=4 {
        let omega = l.states[l.state_index(&format!("omega_{k}")).unwrap()].trim;
        let torque = l.outputs[l.output_index(&format!("torque_{k}")).unwrap()].trim.abs();
        let xi = l.states[l.state_index(&format!("xi_{k}")).unwrap()].trim;
        let expected = kt * omega + r * (torque / kt + i0);
        assert!(
            (xi - expected).abs() < 1e-12 * expected,
            "xi_{k} {xi} V vs {expected} V"
        );
    }
    let soc = l.state_index("soc").unwrap();
    let current = -pt.battery.capacity() * l.f0[soc];
    assert!(current > 0.0 && l.f0[soc] < 0.0, "the pack discharges: {current} A");
    let v_rc = l.states[l.state_index("v_rc").unwrap()].trim;
    assert!(
        (v_rc - pt.battery.r1() * current).abs() < 1e-12 * v_rc,
        "{v_rc} V vs R1 i = {} V",
        pt.battery.r1() * current
    );
    assert_eq!(l.states[soc].trim, pt.battery.initial_soc);
    let g = m.parameters().vehicle.g;
    for k in 3..20 {
        let scale = match k {
            3..=5 => g,
            12..=15 => 1.0 / m.parameters().vehicle.motor_time_constant * 10.0,
            _ => 1.0,
        };
        assert!(l.f0[k].abs() < 1e-9 * scale, "{} rate {:e}", l.states[k].name, l.f0[k]);
    }
    assert!(l.f0[20].abs() < 1e-12, "v_rc rate {:e} V/s", l.f0[20]);
}

/// Quadratic rotors (Q = k_Q Ω², so ∂Q/∂Ω = 2Q/Ω exactly, the slope the
/// controller's gains assume), no fuselage drag, hover: the rigid body is
/// its chain of integrators and each rotor's (Ω, ξ) block has the
/// eigenvalues of (s + 1/τ)(s + a), a = (K_t²/R + 2Q/Ω)/J (C.4): the closed
/// loop −1/τ as designed, and the motor's electrical pole −a, cancelled in
/// Ω/Ω_cmd by the PI's zero but present in A. The battery's pair is that
/// of [`battery_poles`]. Tolerances: 1e-9 relative for the motor poles
/// (central differences of these polynomials are exact up to rounding,
/// ε·|Ω̇|/h ≈ 1e-10 of the entries); the battery's 1e-6 relative (its
/// block comes from differences of the bus's square root P.2, truncation
/// h² ≈ 1e-8 of the steps' relative size, and the backward difference at
/// s = 1).
#[test]
fn quadratic_hover_has_the_designed_motor_poles_and_the_battery_poles() {
    let m = powered(quadratic_plant_without_drag());
    let l = hover(&m);
    let p = m.parameters();
    let (pt, tau, j) = (&p.powertrain, p.vehicle.motor_time_constant, p.vehicle.rotor_inertia);
    let omega = l.trim.omega()[0];
    let torque = l.outputs[l.output_index("torque_1").unwrap()].trim.abs();
    let a = (pt.motor.kt * pt.motor.kt / pt.motor.resistance + 2.0 * torque / omega) / j;
    let (rc, charge) = battery_poles(&m, &l);
    let ev = eigenvalues(&l.a);
    let count = |target: f64, tol: f64| {
        ev.iter()
            .filter(|e| e.im.abs() <= tol * target.abs() && (e.re - target).abs() <= tol * target.abs())
            .count()
    };
    assert_eq!(count(-1.0 / tau, 1e-9), 4, "-1/tau = {}: {ev:?}", -1.0 / tau);
    assert_eq!(count(-a, 1e-9), 4, "-a = {}: {ev:?}", -a);
    assert_eq!(count(rc, 1e-6), 1, "RC pole {rc}: {ev:?}");
    assert_eq!(count(charge, 1e-6), 1, "charge pole {charge}: {ev:?}");
    assert_eq!(ev.iter().filter(|e| e.norm() < 1e-6).count(), 12, "{ev:?}");
    // the constant-power load moves the RC pole off −1/(R1 C1) by g/C1
    // (a few per cent) and the charge's pole off 0
    let b = &pt.battery;
    let plain = -1.0 / (b.r1() * b.c1());
    println!(
        "-1/tau = {:.4}, -a = {:.4}, RC {rc:.6} (-1/(R1 C1) = {plain:.6}), charge {charge:.3e} 1/s",
        -1.0 / tau,
        -a
    );
    assert!((rc - plain).abs() < 0.2 * plain.abs() && charge > 0.0);
    let named = l.modes();
    let with = |s: &str| named.iter().filter(|m| m.name.starts_with(s)).count();
    let table = mode_table(&named);
    println!("{table}");
    assert_eq!(with("motor lag"), 4, "{table}");
    assert_eq!(with("motor electrical pole"), 4, "{table}");
    assert_eq!(with("battery RC subsidence"), 1, "{table}");
    assert_eq!(with("state of charge"), 1, "{table}");
    let lag = named.iter().find(|m| m.name.starts_with("motor lag")).unwrap();
    assert!((lag.time_constant - tau).abs() < 1e-9 * tau);
}

/// The battery RC pole with the map rotors as well: the block of
/// [`battery_poles`], 1e-6 relative (as above); and against the plain
/// −1/(R₁,pack C₁,pack), R₁,pack = n_s R₁/n_p, C₁,pack = n_p C₁/n_s, from
/// the cell's parameters: λ R₁C₁ = −(1 − g R₁ − c) to second order in the
/// constant-power coupling, g = i/(V − R₀ i), c = g² E' R₁/(Q λ) the
/// charge's share (Q the capacity); the third order is below 1e-4 of it.
#[test]
fn the_battery_rc_pole_is_the_packs_time_constant_under_constant_power() {
    let m = powered(map_plant());
    let l = hover(&m);
    let (rc, _) = battery_poles(&m, &l);
    let b = &m.parameters().powertrain.battery;
    let (ns, np) = (f64::from(b.series), f64::from(b.parallel));
    let (r1, c1) = (ns * b.cell_r1 / np, np * b.cell_c1 / ns);
    let ev = eigenvalues(&l.a);
    let nearest = ev
        .iter()
        .min_by(|x, y| (x.re - rc).abs().total_cmp(&(y.re - rc).abs()))
        .unwrap();
    assert!(
        (nearest.re - rc).abs() < 1e-6 * rc.abs() && nearest.im == 0.0,
        "{nearest} vs {rc}"
    );
    let soc = l.states[l.state_index("soc").unwrap()].trim;
    let i = -b.capacity() * l.f0[l.state_index("soc").unwrap()];
    let v = b.open_circuit_voltage(soc) - l.states[l.state_index("v_rc").unwrap()].trim - b.r0() * i;
    let g = i / (v - b.r0() * i);
    let c = g * g * pack_emf_slope(&m, soc) * r1 / (b.capacity() * nearest.re);
    let ratio = -nearest.re * r1 * c1;
    println!(
        "RC pole {:.6} 1/s, -1/(R1 C1) = {:.6} 1/s: ratio {ratio:.6} = 1 - g R1 - c = {:.6}",
        nearest.re,
        -1.0 / (r1 * c1),
        1.0 - g * r1 - c
    );
    assert!(
        (ratio - (1.0 - g * r1 - c)).abs() < 1e-4,
        "{ratio} vs {}",
        1.0 - g * r1 - c
    );
}

/// With the map rotors the rotor's load depends on the body's motion and
/// the speed controller only rejects it (the lag model's speed follows the
/// command exactly), so the rigid body's modes move a little: each of the
/// lag model's rigid-body eigenvalues (its motor lags aside) has one of the
/// powertrain's within 2 % of its magnitude plus 1e-6 1/s (measured:
/// 0.18 %; the integrators are exact); and the table names four motor lags
/// and four electrical poles.
#[test]
fn the_rigid_body_modes_are_the_lag_models() {
    let lag = hover(&map_plant());
    let pt = hover(&powered(map_plant()));
    let tau = map_plant().parameters().vehicle.motor_time_constant;
    let ev_pt = eigenvalues(&pt.a);
    let mut worst: f64 = 0.0;
    for e in eigenvalues(&lag.a) {
        if (e.re + 1.0 / tau).abs() < 1e-6 / tau && e.im == 0.0 {
            continue;
        }
        let d = ev_pt.iter().map(|f| (f - e).norm()).fold(f64::INFINITY, f64::min);
        assert!(d <= 0.02 * e.norm() + 1e-6, "{e}: nearest at {d}\n{ev_pt:?}");
        if e.norm() > 1e-6 {
            worst = worst.max(d / e.norm());
        }
    }
    println!("largest relative shift of a rigid-body eigenvalue: {worst:.2e}");
    println!("lag model:\n{}", mode_table(&lag.modes()));
    let named = pt.modes();
    let table = mode_table(&named);
    println!("powertrain:\n{table}");
    // the names hold with the map's ∂Q/∂Ω as well (2 % of the poles)
    for name in ["motor lag", "motor electrical pole"] {
        assert_eq!(named.iter().filter(|m| m.name.starts_with(name)).count(), 4, "{table}");
    }
}

/// QuadrotorLinear.fmu follows the model's 22 states and integrates the
/// discharge: a step of 0.5 s from the trim with the trim's inputs is, to
/// 1e-9 of the state of charge's change, the linear model δẋ = A δx + f₀
/// (f₀ the discharge ṡ₀ in the state of charge's row; hover: no position
/// drift) integrated by RK4 at 1 ms (its error (λh)⁵/120 ≈ 1e-19 per step
/// for the battery's slow poles, the only ones excited). The battery's
/// states move (s by ṡ₀ h and its own pole's growth, v₁ through the
/// charge's coupling); nothing else does (1e-12).
#[test]
fn the_fmu_carries_the_powertrain_states_and_the_discharge() {
    let mut m = QuadrotorLinear::with_plant(powered(map_plant()));
    m.plant_mut().parameters_mut().initial.position = [0.0, 0.0, -50.0];
    m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap();
    let lin = m.linearization().unwrap();
    assert_eq!(lin.n(), 22);
    let soc = lin.model.state_index("soc").unwrap();
    let a = lin.model.a.clone();
    let mut f0 = DVector::zeros(22);
    f0[soc] = lin.model.f0[soc];
    let omega = lin.model.trim.omega();
    m.plant_mut().inputs_mut().omega_cmd = omega;
    let h = 0.5;
    m.do_step(0.0, h, &mut MemoryLog::default()).unwrap();
    let rate = |x: &DVector<f64>| &a * x + &f0;
    let mut x = DVector::zeros(22);
    let dt = 1e-3;
    for _ in 0..500 {
        let k1 = rate(&x);
        let k2 = rate(&(&x + &k1 * (dt / 2.0)));
        let k3 = rate(&(&x + &k2 * (dt / 2.0)));
        let k4 = rate(&(&x + &k3 * dt));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
    }
    let dx = m.deviation();
    let scale = (f0[soc] * h).abs();
    for (k, (d, e)) in dx.iter().zip(x.iter()).enumerate() {
        assert!((d - e).abs() < 1e-9 * scale, "state {k}: {d} vs {e}");
        if k < 20 {
            assert!(d.abs() < 1e-12, "state {k} moved by {d}");
        }
    }
    println!(
        "after {h} s: soc {:e} (s0' h = {:e}), v_rc {:e} V",
        dx[soc],
        f0[soc] * h,
        dx[soc - 1]
    );
}
