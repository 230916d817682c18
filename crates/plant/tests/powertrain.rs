//! The powertrain (docs/ARCHITECTURE.md §2.8) against analytic cases and a
//! measurement: the steady current, the energy balance, hover to cut-off,
//! the faults, and the MIT static bench of the KDE2814XF-775.

use fmi_export::logging::MemoryLog;
use fmi_export::FmuModel;
use quadrotor_plant::{cell_open_circuit_voltage, MotorParams, Quadrotor, RotorModelKind};

mod common;

/// A plant with the powertrain on (defaults otherwise, `setup` first),
/// initialized.
fn powered(setup: impl FnOnce(&mut Quadrotor)) -> Quadrotor {
    let mut m = Quadrotor::with_aero(common::default_aero());
    m.parameters_mut().powertrain.enabled = true;
    setup(&mut m);
    m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap();
    m
}

/// Simpson's rule for ∫_a^b f with 2n intervals.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / (2 * n) as f64;
    let mut s = f(a) + f(b);
    for k in 1..2 * n {
        s += f(a + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

#[test]
fn off_by_default_the_powertrain_is_not_there() {
    let mut m = Quadrotor::with_aero(common::default_aero());
    assert!(!m.parameters().powertrain.enabled);
    m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap();
    let mut log = MemoryLog::default();
    for k in 0..100 {
        m.do_step(k as f64 * 1e-3, 1e-3, &mut log).unwrap();
    }
    let out = m.last_outputs();
    assert_eq!(out.battery_voltage, 0.0);
    assert_eq!(out.motor_current, [0.0; 4]);
    assert_eq!(m.state().power, Default::default(), "carried with a zero derivative");
    assert!(log.warnings.is_empty(), "{:?}", log.warnings);
}

/// In steady state Ω̇ = 0, so M.2 and M.4 give i = Q_aero/K_t + I₀: the
/// powered plant, started in trim at the default 600 rad/s hover, holds it
/// and its currents are the map's torques over K_t plus the no-load
/// current. The residual is J Ω̇/K_t, Ω̇ what the falling voltage leaves
/// the PI to catch up (measured below 10⁻⁶ of the current).
#[test]
fn the_steady_hover_current_is_the_torque_over_kt_plus_the_no_load_current() {
    let mut m = powered(|_| {});
    let mut log = MemoryLog::default();
    for k in 0..2000 {
        m.do_step(k as f64 * 1e-3, 1e-3, &mut log).unwrap();
    }
    let pt = m.parameters().powertrain;
    let out = *m.last_outputs();
    for i in 0..4 {
        let expected = out.torque[i] / pt.motor.kt + pt.motor.no_load_current;
        let rel = (out.motor_current[i] - expected).abs() / expected;
        assert!(
            rel < 1e-6,
            "rotor {}: {} A vs {expected} A ({rel:e})",
            i + 1,
            out.motor_current[i]
        );
        assert!(
            (m.state().omega[i] - 600.0).abs() < 1e-6,
            "the speed is held: {}",
            m.state().omega[i]
        );
    }
    // The vehicle hovers (the map's mass lifts at 600 rad/s exactly).
    assert!(m.state().body.velocity.z.abs() < 1e-6, "{}", m.state().body.velocity.z);
    // The lossless controllers: the pack's power is the motors' (P.1).
    let p: f64 = out.motor_power.iter().sum();
    assert!((p - out.battery_voltage * out.battery_current).abs() < 1e-9 * p);
    assert!(log.warnings.is_empty(), "{:?}", log.warnings);
}

/// Energy: what the pack's chemistry gives, Q ∫ E(s) ds from the final to
/// the initial state of charge (E the open-circuit curve, the integral by
/// Simpson's rule, exact here to 10⁻¹²), is what the terminals deliver
/// (`energy_used`) plus the losses in R₀ and in the RC pair, ∫ (R₀ i² +
/// v₁ i) dt. The losses are integrated here by the trapezoidal rule over
/// each 1 ms step (the inputs held over it), whose O(h²) error bounds the
/// agreement: 10⁻⁶ relative (measured 4.7·10⁻⁸). And `energy_used`,
/// integrated by the plant's RK4, is the same trapezoid of V i to 10⁻⁶
/// (measured 2.7·10⁻⁷).
#[test]
fn the_energy_drawn_is_the_electrical_power_plus_the_losses() {
    let mut m = powered(|_| {});
    let b = m.parameters().powertrain.battery;
    let mut log = MemoryLog::default();
    let h = 1e-3;
    let (mut terminal, mut losses) = (0.0, 0.0);
    // the integrands from outputs `o` at the state `m`
    let sample = |o: &quadrotor_plant::Outputs, m: &Quadrotor| {
        let i = o.battery_current;
        (o.battery_voltage * i, b.r0() * i * i + m.state().power.v_rc * i)
    };
    let soc0 = m.state().power.soc;
    for k in 0..3000 {
        // a smooth yaw manoeuvre, rotors 1 and 3 against 2 and 4: the
        // currents vary (a step in a command would make the power jump
        // within a step, which the trapezoid over the outputs misses)
        let t = k as f64 * h;
        let d = 40.0 * (std::f64::consts::PI * t / 1.5).sin();
        m.inputs_mut().omega_cmd = [600.0 + d, 600.0 - d, 600.0 + d, 600.0 - d];
        // the integrands at the step's start with its inputs (held over
        // the step: the power jumps where they change), then at its end
        let start = sample(&m.outputs(m.state()).unwrap().0, &m);
        m.do_step(t, h, &mut log).unwrap();
        let end = sample(m.last_outputs(), &m);
        terminal += 0.5 * h * (start.0 + end.0);
        losses += 0.5 * h * (start.1 + end.1);
        let o = m.last_outputs();
        let p: f64 = o.motor_power.iter().sum();
        assert!((p - o.battery_voltage * o.battery_current).abs() <= 1e-12 * p.abs().max(1.0));
    }
    let used = m.last_outputs().energy_used;
    assert!(
        (used - terminal).abs() < 1e-6 * used,
        "{used} J vs ∫ V i dt = {terminal} J"
    );
    let soc1 = m.state().power.soc;
    let chemistry = b.capacity() * simpson(|s| b.open_circuit_voltage(s), soc1, soc0, 50);
    let balance = (chemistry - used - losses) / chemistry;
    eprintln!(
        "energy: terminals {used} J, ∫ V i dt {terminal} J ({:e}), chemistry {chemistry} J, losses {losses} J ({balance:e})",
        (used - terminal) / used
    );
    assert!(
        balance.abs() < 1e-6,
        "chemistry {chemistry} J, terminals {used} J, losses {losses} J: {balance:e}"
    );
    assert!(losses > 0.0 && losses < 0.2 * used, "losses {losses} J of {used} J");
}

/// Hover until the cut-off: with the power P constant (the PI holds the
/// speeds, so the motors' power does not change as the pack sags) the
/// flight lasts t = Q Ē/P_chem, Ē = n_s ∫₀¹ E_oc ds the curve's mean, if
/// the pack were emptied; the back-of-envelope estimate is
/// capacity × voltage / hover power, Q Ē/P with P the terminal power.
///
/// Target: within 5 % of that estimate. Measured (quadratic rotors, 5 ms
/// steps, the default 8S1P pack of 6000 mAh cells): 656.8 s against
/// 686.9 s, −4.4 %: the pack's R₀ + R₁ = 29 mΩ dissipate 3.0 % of the
/// chemistry's energy at about 33 A, and the cut-off at 3.0 V per cell
/// under that load comes at a state of charge of 0.018, whose last 1.8 %
/// of charge would have given 1.4 % more. The flight is
/// shorter than the estimate by nature (losses, charge left), so the
/// bound is one-sided below and the estimate an upper limit.
#[test]
fn hover_to_cut_off_against_capacity_times_voltage_over_hover_power() {
    let mut m = powered(|m| {
        m.parameters_mut().rotors.rotor_model = RotorModelKind::Quadratic;
        m.parameters_mut().max_step = 5e-3;
    });
    let b = m.parameters().powertrain.battery;
    let o = *m.last_outputs();
    let p_hover = o.battery_voltage * o.battery_current;
    let mean_voltage = f64::from(b.series) * simpson(cell_open_circuit_voltage, 0.0, 1.0, 500);
    let estimate = b.capacity() * mean_voltage / p_hover;
    let mut log = MemoryLog::default();
    let h = 0.05;
    let mut t = 0.0;
    while !m.state().power.cut_off {
        m.do_step(t, h, &mut log).unwrap();
        t += h;
        assert!(t < 2.0 * estimate, "no cut-off after {t} s (estimate {estimate} s)");
    }
    let cut = log
        .warnings
        .iter()
        .find(|w| w.contains("cut-off"))
        .expect("the cut-off is warned about");
    let ratio = t / estimate;
    eprintln!(
        "hover to cut-off: {t:.1} s against Q*E/P = {estimate:.1} s ({:.1} %); hover power {p_hover:.1} W, soc at cut-off {:.4}, energy {:.0} J; {cut}",
        100.0 * (ratio - 1.0),
        m.state().power.soc,
        m.last_outputs().energy_used
    );
    assert!(
        (0.95..1.0).contains(&ratio),
        "flight time {t} s against the estimate {estimate} s: {:.1} %",
        100.0 * (ratio - 1.0)
    );
    // What the flight time is made of: the chemistry's energy from the
    // initial to the cut-off state of charge, less the losses, is what the
    // terminals gave at the hover power (held by the PI to within its
    // tracking), to 0.5 %.
    let chemistry = b.capacity() * simpson(|s| b.open_circuit_voltage(s), m.state().power.soc, 1.0, 200);
    let used = m.last_outputs().energy_used;
    assert!(
        (used / (p_hover * t) - 1.0).abs() < 0.005,
        "{used} J vs {} J",
        p_hover * t
    );
    assert!(used < chemistry && used > 0.8 * chemistry, "{used} of {chemistry} J");
    // After the cut-off the controllers hold the pack at its cut-off
    // voltage and give what it then delivers: less than hover, the vehicle
    // sinks.
    for _ in 0..200 {
        m.do_step(t, h, &mut log).unwrap();
        t += h;
        let v = m.last_outputs().battery_voltage;
        assert!(v >= b.cutoff_voltage() * (1.0 - 1e-12), "{v} V");
    }
    assert!(
        m.state().body.velocity.z > 0.1,
        "sinking: {}",
        m.state().body.velocity.z
    );
    assert_eq!(log.warnings.iter().filter(|w| w.contains("cut-off")).count(), 1);
}

/// The faults act with and without the powertrain: a propeller off makes
/// no thrust at once, a stopped motor spins down, a torque-constant factor
/// lowers the speed a saturated motor reaches.
#[test]
fn faults_act_with_and_without_the_powertrain() {
    for on in [false, true] {
        let mut m = Quadrotor::with_aero(common::default_aero());
        m.parameters_mut().powertrain.enabled = on;
        m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap();
        let mut log = MemoryLog::default();
        m.parameters_mut().rotors.rotor_model = RotorModelKind::Quadratic;
        m.inputs_mut().faults.prop_off[0] = 1.0;
        m.inputs_mut().faults.motor_stop[1] = 1.0;
        let t_end = 0.5;
        for k in 0..500 {
            m.do_step(k as f64 * 1e-3, 1e-3, &mut log).unwrap();
        }
        let out = m.last_outputs();
        assert_eq!((out.thrust[0], out.torque[0]), (0.0, 0.0), "powertrain {on}");
        let omega = m.state().omega[1];
        if on {
            // Coast-down of the stopped motor: J Ω̇ = −k_Q Ω² − K_t I₀
            // (M.2, M.4 with no current, σ = 1): with c = K_t I₀,
            // Ω(t) = √(c/k) tan(atan(Ω₀ √(k/c)) − √(k c) t/J). RK4 at 1 ms
            // on a motion whose time scale is J/(k Ω₀) = 0.6 s: 10⁻⁹.
            let pt = m.parameters().powertrain.motor;
            let (j, k, c) = (
                m.parameters().vehicle.rotor_inertia,
                m.parameters().rotors.k_torque,
                pt.kt * pt.no_load_current,
            );
            let exact = (c / k).sqrt() * ((600.0 * (k / c).sqrt()).atan() - (k * c).sqrt() * t_end / j).tan();
            assert!(
                (omega - exact).abs() < 1e-9 * exact,
                "rotor 2 at {omega} rad/s, exact {exact}"
            );
        } else {
            // the lag to 0 after 0.5 s = 16.7 τ: 600 e^(−16.7)
            let exact = 600.0 * (-t_end / m.parameters().vehicle.motor_time_constant).exp();
            assert!(
                (omega - exact).abs() < 1e-6 * 600.0,
                "rotor 2 at {omega} rad/s, exact {exact}"
            );
        }
        if on {
            assert_eq!(out.motor_current[1], 0.0);
            // no aerodynamic load: rotor 1 still tracks its command, to 1 %
            // after 0.5 s (unloaded, the PI's zero no longer cancels the
            // plant's pole, now at K_t²/(R J): a slower tail), at the
            // no-load current (M.2 with Q_aero = 0: i = I₀ + J Ω̇/K_t, the
            // tail's Ω̇ a small fraction of I₀)
            let pt = m.parameters().powertrain.motor;
            assert!((m.state().omega[0] - 600.0).abs() < 6.0, "{}", m.state().omega[0]);
            assert!(
                (out.motor_current[0] - pt.no_load_current).abs() < 0.01 * pt.no_load_current,
                "{} A against I₀ = {} A",
                out.motor_current[0],
                pt.no_load_current
            );
        }
    }
    // A weakened motor (torque constant and back-EMF × f). Without the
    // powertrain, commanded to full speed it saturates lower (√f ·
    // omega_max, §2.8.4). With it, it holds a speed the pack can give at
    // 1/f the torque per ampere: the current for the same load is
    // (Q/K_t + I₀)/f (M.2 in steady state: f K_t i = Q + K_t I₀, the
    // no-load loss unchanged). (It is not speed-limited lower:
    // its back-EMF is f times smaller, so where the pack's voltage, not a
    // current limit, bounds the speed it may even turn faster, at a
    // current no real controller would give; the model has no current
    // limit.)
    let run = |f: f64, on: bool, command: f64, steps: usize| {
        let mut m = Quadrotor::with_aero(common::default_aero());
        m.parameters_mut().powertrain.enabled = on;
        m.parameters_mut().rotors.rotor_model = RotorModelKind::Quadratic;
        m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap();
        m.inputs_mut().omega_cmd[0] = command;
        m.inputs_mut().faults.kt_factor[0] = f;
        let mut log = MemoryLog::default();
        for k in 0..steps {
            m.do_step(k as f64 * 1e-3, 1e-3, &mut log).unwrap();
        }
        (
            m.state().omega[0],
            m.last_outputs().motor_current[0],
            m.last_outputs().torque[0],
            m,
        )
    };
    let (healthy, _, _, _) = run(1.0, false, 1200.0, 300);
    let (weak, _, _, _) = run(0.5, false, 1200.0, 300);
    assert!(weak < 0.9 * healthy, "lag model: {weak} vs {healthy} rad/s");
    assert!((weak - 0.5f64.sqrt() * 1200.0).abs() < 1.0, "{weak} rad/s");
    for f in [1.0, 0.5, 0.25] {
        let (omega, current, torque, m) = run(f, true, 800.0, 2000);
        let pt = m.parameters().powertrain.motor;
        let expected = (torque / pt.kt + pt.no_load_current) / f;
        // 2 s after the command (the PI is tuned for f = 1: with f < 1 its
        // loop gain falls as f² and the approach is slower): the speed
        // within 0.1 %, and the current of the steady state (M.2) to 1 %
        // (what J Ω̇/(f K_t) of the remaining tail adds)
        assert!((omega - 800.0).abs() < 0.8, "f = {f}: {omega} rad/s");
        assert!(
            (current / expected - 1.0).abs() < 0.01,
            "f = {f}: {current} A against (Q/K_t + I₀)/f = {expected} A"
        );
    }
}

/// The MIT static bench (T. Du et al., Computational multicopter design,
/// 2016; `data/static_bench_14x4.8_carbon_mitgfx/motor_14inch_prop.txt`:
/// KDE2814XF-775, Castle 35 A controller, 14x4.8 propeller, 3S pack):
/// the model's pack current at each measured torque and speed, in steady
/// state (i_m = Q/K_t + I₀, V_m = K_t Ω + R i_m, i = V_m i_m/V, M.1–M.3 and
/// P.1), with the motor's datasheet constants
/// (`MotorParams::kde2814xf_775`: K_v 775 rpm/V, R 69 mΩ, I₀ 0.5 A) and
/// the pack at the LiPo nominal 3 × 3.7 V (the bench did not record its
/// voltage). Nothing is fitted to these rows.
///
/// Target: within 10 % over the measured range. Measured: it is not — the
/// model draws 31 % less than measured at the lowest throttle, 15 % less
/// above 5 A and 30 % less at full throttle; the lossless averaged
/// controller and a constant I₀ do not carry the part-throttle losses
/// (switching, iron losses growing with speed) that dominate at low
/// throttle, nor the 2200 mAh pack's sag under 13 A at the top (the model
/// holds 11.1 V). A strict expected failure: the test fails the day the
/// model reaches the target, to be made a passing test then.
#[test]
fn the_mit_bench_current_within_10_percent_is_not_reached() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/static_bench_14x4.8_carbon_mitgfx/motor_14inch_prop.txt"
    ))
    .unwrap();
    let motor = MotorParams::kde2814xf_775();
    let pack = 3.0 * 3.7;
    let (mut worst, mut worst_above_5a) = (0.0f64, 0.0f64);
    let mut rows = 0;
    for line in text.lines() {
        let c: Vec<f64> = line.split_whitespace().map(|x| x.parse().unwrap()).collect();
        let (torque, rpm, measured) = (c[1], c[3], c[4]);
        if rpm < 1000.0 {
            continue; // the motor is not turning steadily below
        }
        rows += 1;
        let omega = rpm * std::f64::consts::PI / 30.0;
        let v = motor.steady_voltage(omega, torque);
        let i_motor = motor.current(v, omega, 1.0);
        let model = v * i_motor / pack;
        let e = (model / measured - 1.0).abs();
        worst = worst.max(e);
        if measured > 5.0 {
            worst_above_5a = worst_above_5a.max(e);
        }
    }
    eprintln!(
        "MIT bench, 14x4.8: {rows} rows, worst {:.1} %, above 5 A {:.1} %",
        100.0 * worst,
        100.0 * worst_above_5a
    );
    assert_eq!(rows, 24);
    assert!(
        worst > 0.10,
        "the bench current is now within 10 % ({:.1} %): make this a passing test",
        100.0 * worst
    );
    // what the model does reach, so that a regression shows
    assert!(worst < 0.33 && worst_above_5a < 0.16, "{worst} {worst_above_5a}");
}
