//! The plant against physics: analytic solutions and invariants.

use fmi_export::logging::MemoryLog;
use fmi_export::FmuModel;
use quadrotor_plant::Quadrotor;
use quadrotor_plant::RotorModelKind;
use quadrotor_plant::STANDARD_GRAVITY;

mod common;

fn initialized(setup: impl FnOnce(&mut Quadrotor)) -> Quadrotor {
    let mut log = MemoryLog::default();
    let mut m = Quadrotor::with_aero(common::default_aero());
    setup(&mut m);
    m.exit_initialization(0.0, &mut log).unwrap();
    m
}

fn run(m: &mut Quadrotor, seconds: f64, h: f64) {
    let mut log = MemoryLog::default();
    let n = (seconds / h).round() as usize;
    for k in 0..n {
        m.do_step(k as f64 * h, h, &mut log).unwrap();
    }
}

#[test]
fn free_fall_matches_half_g_t_squared() {
    let mut m = initialized(|m| {
        // Analytic case: no rotor aerodynamics (a stopped map rotor still
        // has blade drag), hence the quadratic model at Ω = 0.
        m.parameters_mut().rotors.rotor_model = RotorModelKind::Quadratic;
        m.inputs_mut().omega_cmd = [0.0; 4];
        m.parameters_mut().vehicle.drag_area = [0.0; 3];
        m.parameters_mut().initial.position[2] = -100.0;
    });
    run(&mut m, 1.0, 1e-3);
    let fallen = m.state().body.position.z + 100.0;
    let expected = 0.5 * STANDARD_GRAVITY;
    // RK4 integrates a constant acceleration exactly: only rounding remains,
    // so the bound is far inside the 0.1 %.
    assert!(
        (fallen / expected - 1.0).abs() < 1e-9,
        "fell {fallen} m, expected {expected} m"
    );
    assert!((m.state().body.velocity.z - STANDARD_GRAVITY).abs() < 1e-9);
    // An accelerometer in free fall reads zero.
    assert!(m.last_outputs().specific_force.iter().all(|a| a.abs() < 1e-12));
}

#[test]
fn falling_with_drag_reaches_terminal_velocity() {
    let mut m = initialized(|m| {
        // Analytic case: no rotor aerodynamics (a stopped map rotor still
        // has blade drag), hence the quadratic model at Ω = 0.
        m.parameters_mut().rotors.rotor_model = RotorModelKind::Quadratic;
        m.inputs_mut().omega_cmd = [0.0; 4];
        m.parameters_mut().initial.position[2] = -5000.0;
    });
    run(&mut m, 40.0, 0.01);
    let (v, r) = (&m.parameters().vehicle, &m.parameters().rotors);
    let v_t = (2.0 * v.mass * v.g / (r.rho * v.drag_area[2])).sqrt();
    // The approach is exponential with time constant ~ v_t / (2 g) ≈ 1.5 s:
    // after 40 s only rounding is left; 1e-6 relative is generous.
    assert!(
        (m.state().body.velocity.z / v_t - 1.0).abs() < 1e-6,
        "w = {}, v_t = {v_t}",
        m.state().body.velocity.z
    );
}

#[test]
fn default_vehicle_hovers_at_600_rad_s_with_map_and_quadratic_rotors() {
    for model in [RotorModelKind::LoadMap, RotorModelKind::Quadratic] {
        let mut m = initialized(|m| {
            m.parameters_mut().rotors.rotor_model = model;
            m.parameters_mut().initial.position[2] = -50.0;
        });
        assert_eq!(m.inputs().omega_cmd, [600.0; 4]);
        run(&mut m, 10.0, 1e-3);
        let drift = (m.state().body.position - nalgebra::Vector3::new(0.0, 0.0, -50.0)).norm();
        // The default mass is 4·T_map(600)/g to 7 significant digits: a
        // thrust mismatch of 5e-8 relative drifts 0.02 mm in 10 s.
        assert!(drift < 1e-3, "{model:?}: drifted {drift} m in 10 s");
        assert!(m.state().body.rates.norm() < 1e-9 && m.last_outputs().euler.iter().all(|a| a.abs() < 1e-9));
        // Accelerometer reads −g along body z in hover.
        assert!((m.last_outputs().specific_force[2] + STANDARD_GRAVITY).abs() < 1e-6);
    }
}

#[test]
fn climbing_at_fixed_rotor_speed_loses_thrust_with_the_map_not_with_the_quadratic_model() {
    // Paper section 2 (Figs. 2, 3): thrust falls with axial inflow at a fixed
    // rotor speed, the quadratic model does not see it.
    for (model, falls) in [(RotorModelKind::LoadMap, true), (RotorModelKind::Quadratic, false)] {
        let mut m = initialized(|m| {
            m.parameters_mut().rotors.rotor_model = model;
            m.parameters_mut().initial.position[2] = -50.0;
            m.parameters_mut().initial.velocity = [0.0, 0.0, -5.0]; // climbing at 5 m/s
        });
        let t0 = m.last_outputs().thrust[0];
        let q0 = m.last_outputs().torque[0];
        let hover = initialized(|m| m.parameters_mut().rotors.rotor_model = model);
        let (th, qh) = (hover.last_outputs().thrust[0], hover.last_outputs().torque[0]);
        if falls {
            assert!(t0 < 0.85 * th, "5 m/s climb: thrust {t0} N vs hover {th} N");
            // Torque is less sensitive than thrust (paper Fig. 3).
            assert!((q0 / qh - 1.0).abs() < (t0 / th - 1.0).abs(), "torque {q0} vs {qh}");
            // At fixed speed the climb decays: the vehicle decelerates upwards.
            run(&mut m, 1.0, 1e-3);
            assert!(
                m.state().body.velocity.z > -5.0 + 0.5,
                "w = {}",
                m.state().body.velocity.z
            );
        } else {
            assert_eq!(t0, th);
        }
    }
}

fn energy_and_momentum(m: &Quadrotor) -> (f64, f64) {
    let w = m.state().body.rates;
    let i = m.parameters().vehicle.inertia;
    let l = nalgebra::Vector3::new(i[0] * w.x, i[1] * w.y, i[2] * w.z);
    (0.5 * w.dot(&l), l.norm())
}

#[test]
fn torque_free_rotation_conserves_energy_and_angular_momentum() {
    let mut m = initialized(|m| {
        // Analytic case: no rotor aerodynamics (a stopped map rotor still
        // has blade drag), hence the quadratic model at Ω = 0.
        m.parameters_mut().rotors.rotor_model = RotorModelKind::Quadratic;
        m.inputs_mut().omega_cmd = [0.0; 4];
        m.parameters_mut().vehicle.g = 0.0;
        m.parameters_mut().vehicle.drag_area = [0.0; 3];
        m.parameters_mut().vehicle.inertia = [0.05, 0.08, 0.11];
        m.parameters_mut().initial.rates = [0.4, 1.5, -0.3];
    });
    let (e0, l0) = energy_and_momentum(&m);
    let q0 = m.state().body.attitude;
    run(&mut m, 10.0, 1e-3);
    let (e1, l1) = energy_and_momentum(&m);
    // RK4 at ω·h ≈ 1.6e-3 has a local error of O((ωh)^5): far below 1e-9
    // relative over 10^4 steps (the bound).
    assert!((e1 / e0 - 1.0).abs() < 1e-9, "energy {e0} -> {e1}");
    assert!((l1 / l0 - 1.0).abs() < 1e-9, "|L| {l0} -> {l1}");
    // The motion is not trivial: near the intermediate axis, the body tumbles.
    assert!((m.state().body.attitude.coords - q0.coords).norm() > 0.1);
    // The angular momentum is also fixed in NED (its direction, not only size).
    let q = m.state().body.unit_attitude();
    let w = m.state().body.rates;
    let i = m.parameters().vehicle.inertia;
    let l_ned = q * nalgebra::Vector3::new(i[0] * w.x, i[1] * w.y, i[2] * w.z);
    let l_ned0 = nalgebra::Vector3::new(0.05 * 0.4, 0.08 * 1.5, 0.11 * -0.3);
    assert!((l_ned - l_ned0).norm() / l0 < 1e-8);
}

#[test]
fn every_rotor_rolls_pitches_and_yaws_the_body_as_the_spec_says() {
    // (roll, pitch, yaw) signs of a speed-up of rotors 1..4 (docs/ARCHITECTURE.md §1): 3 and 4
    // roll right, 1 and 4 pitch up, 2 and 4 yaw right.
    let expected = [(-1.0, 1.0, -1.0), (-1.0, -1.0, 1.0), (1.0, -1.0, -1.0), (1.0, 1.0, 1.0)];
    for (i, (roll, pitch, yaw)) in expected.into_iter().enumerate() {
        let mut m = initialized(|m| {
            m.parameters_mut().vehicle.motor_time_constant = 0.0;
            m.parameters_mut().vehicle.rotor_inertia = 0.0;
            m.parameters_mut().initial.position[2] = -50.0;
        });
        m.inputs_mut().omega_cmd[i] += 20.0;
        run(&mut m, 0.05, 1e-3);
        let w = m.state().body.rates;
        assert_eq!(w.x.signum(), roll, "rotor {} roll rate {}", i + 1, w.x);
        assert_eq!(w.y.signum(), pitch, "rotor {} pitch rate {}", i + 1, w.y);
        assert_eq!(w.z.signum(), yaw, "rotor {} yaw rate {}", i + 1, w.z);
    }
}

#[test]
fn motor_lag_has_the_stated_time_constant() {
    let mut m = initialized(|m| m.parameters_mut().initial.position[2] = -50.0);
    let tau = m.parameters().vehicle.motor_time_constant;
    m.inputs_mut().omega_cmd = [700.0; 4];
    run(&mut m, tau, tau / 30.0);
    let expected = 700.0 - 100.0 * (-1.0f64).exp();
    // The rotor speeds are RK4 states (docs/ARCHITECTURE.md §2.4): over n
    // steps of z = h/τ = 1/30 the deviation from the command is off by the
    // relative n·z⁵/120 (RK4's truncation of e^{−z}), here 1.0e-8 of
    // 100·e^{−1} rad/s, 3.8e-7 rad/s; 1.5 times that is the bound.
    let z: f64 = 1.0 / 30.0;
    let bound = 1.5 * 100.0 * (-1.0f64).exp() * 30.0 * z.powi(5) / 120.0;
    for o in m.state().omega {
        assert!((o - expected).abs() < bound, "{o} vs {expected}");
    }
    // A command beyond omega_max is clamped.
    m.inputs_mut().omega_cmd = [5000.0; 4];
    run(&mut m, 2.0, 1e-3);
    assert!(m
        .state()
        .omega
        .iter()
        .all(|&o| o <= m.parameters().vehicle.omega_max && o > 0.999 * m.parameters().vehicle.omega_max));
}

#[test]
fn gyroscopic_moment_of_unbalanced_rotor_spin() {
    // Rotors 1 and 3 (clockwise, n = +z) faster than 2 and 4: the net rotor
    // angular momentum is h_r = J_r (Ω1 − Ω2 + Ω3 − Ω4) z. A roll rate p then
    // produces the moment −ω × h_r = (0, p·h_z, 0) about body y.
    let m = initialized(|m| {
        m.parameters_mut().vehicle.drag_area = [0.0; 3];
        m.parameters_mut().initial.rates = [1.0, 0.0, 0.0];
    });
    let omega = [650.0, 550.0, 650.0, 550.0];
    let l = m.loads(&m.state().body, &omega, &[0.0; 4]).unwrap().0;
    let h_z = m.parameters().vehicle.rotor_inertia * 200.0;
    let aero_pitch: f64 = {
        let mut m0 = m.clone();
        m0.parameters_mut().vehicle.rotor_inertia = 0.0;
        m0.loads(&m.state().body, &omega, &[0.0; 4]).unwrap().0.moment.y
    };
    assert!(
        (l.moment.y - aero_pitch - h_z).abs() < 1e-12,
        "{} vs {}",
        l.moment.y - aero_pitch,
        h_z
    );
    // Spin-up of the clockwise rotors reacts on the body about −z.
    let l2 = m
        .loads(&m.state().body, &[600.0; 4], &[100.0, 0.0, 0.0, 0.0])
        .unwrap()
        .0;
    let l0 = m.loads(&m.state().body, &[600.0; 4], &[0.0; 4]).unwrap().0;
    assert!((l2.moment.z - l0.moment.z + m.parameters().vehicle.rotor_inertia * 100.0).abs() < 1e-12);
}

#[test]
fn result_does_not_depend_on_the_communication_step() {
    let setup = |m: &mut Quadrotor| {
        m.parameters_mut().initial.position[2] = -50.0;
        m.parameters_mut().initial.velocity = [2.0, -1.0, 0.5];
        m.parameters_mut().initial.rates = [0.2, -0.1, 0.3];
        m.inputs_mut().wind_ned = [3.0, 1.0, 0.0];
    };
    let mut a = initialized(setup);
    let mut b = initialized(setup);
    a.inputs_mut().omega_cmd = [610.0, 590.0, 605.0, 598.0];
    b.inputs_mut().omega_cmd = a.inputs().omega_cmd;
    run(&mut a, 2.0, 1e-3);
    run(&mut b, 2.0, 1e-2);
    let sa = [
        a.state().body.position.as_slice(),
        a.state().body.velocity.as_slice(),
        a.state().body.attitude.coords.as_slice(),
        a.state().body.rates.as_slice(),
        &a.state().omega,
    ]
    .concat();
    let sb = [
        b.state().body.position.as_slice(),
        b.state().body.velocity.as_slice(),
        b.state().body.attitude.coords.as_slice(),
        b.state().body.rates.as_slice(),
        &b.state().omega,
    ]
    .concat();
    for (x, y) in sa.iter().zip(&sb) {
        // Same internal step (1 ms) in both: only rounding differs (docs/ARCHITECTURE.md §2: 1e-6 relative).
        assert!((x - y).abs() <= 1e-6 * x.abs().max(1.0), "{x} vs {y}");
    }
}

#[test]
fn diverging_state_is_refused_and_the_state_kept() {
    let mut m = initialized(|m| {
        // Analytic case: no rotor aerodynamics (a stopped map rotor still
        // has blade drag), hence the quadratic model at Ω = 0.
        m.parameters_mut().rotors.rotor_model = RotorModelKind::Quadratic;
        m.parameters_mut().initial.rates = [0.0, 0.0, 150.0];
        m.parameters_mut().vehicle.inertia = [0.074, 0.074, 0.137];
    });
    let mut log = MemoryLog::default();
    // Spin up the body past the envelope with a huge yaw torque.
    m.parameters_mut().rotors.k_torque = 1e-3;
    m.inputs_mut().omega_cmd = [0.0, 1000.0, 0.0, 1000.0];
    let mut t = 0.0;
    let err = loop {
        let before = m.state().body;
        match m.do_step(t, 0.01, &mut log) {
            Ok(()) => t += 0.01,
            Err(e) => {
                assert_eq!(m.state().body, before, "a refused step leaves the state as it was");
                break e;
            }
        }
        assert!(t < 10.0, "never left the envelope");
    };
    assert!(err.contains("body rate") && err.contains("envelope"), "{err}");
}

/// Everything that defines the model's future, as FmuModel::save_state
/// saves it, encoded as in a serialized FMU state.
fn serialized(m: &Quadrotor) -> Vec<u8> {
    fmi_export::fmu_state::encode(&envelope(m)).unwrap()
}

fn envelope(m: &Quadrotor) -> fmi_export::fmu_state::Envelope<Quadrotor> {
    fmi_export::fmu_state::Envelope {
        guid: String::new(),
        machine_state: 0,
        time: 0.0,
        stop_time: None,
        last_successful_time: 0.0,
        initial_state_stale: false,
        model: m.save_state(),
    }
}

/// The plant with its state's forward velocity set to `u` [m/s] (its
/// outputs as they were).
fn set_velocity_x(m: &mut Quadrotor, u: f64) {
    let (mut x, out) = (*m.state(), *m.last_outputs());
    x.body.velocity.x = u;
    m.commit(x, out);
}

#[test]
fn a_blade_element_failure_refuses_the_step_and_keeps_the_state() {
    let mut m = initialized(|m| {
        m.parameters_mut().rotors.rotor_model = RotorModelKind::BladeElement;
        m.parameters_mut().initial.position[2] = -50.0;
    });
    let mut log = MemoryLog::default();
    m.do_step(0.0, 1e-3, &mut log).unwrap();
    // A state the blade-element model cannot solve (as a diverged stage).
    set_velocity_x(&mut m, f64::NAN);
    let before = serialized(&m);
    let err = m.do_step(1e-3, 1e-3, &mut log).unwrap_err();
    assert!(
        err.contains("t = 0.001 s")
            && err.contains("rotor 1")
            && err.contains("non-finite")
            && err.contains("not taken"),
        "{err}"
    );
    assert_eq!(
        serialized(&m),
        before,
        "nothing committed (the state holds a NaN: compared as bytes)"
    );
    // Nothing is latched either: repaired, the model steps again.
    set_velocity_x(&mut m, 0.0);
    m.do_step(1e-3, 1e-3, &mut log).unwrap();
}

#[test]
fn an_envelope_excursion_is_warned_once_and_the_warning_is_part_of_the_state() {
    let mut m = initialized(|m| m.parameters_mut().initial.position[2] = -50.0);
    let mut fresh = m.clone();
    let mut log = MemoryLog::default();
    // Far above the map's speed range (1200 rad/s).
    m.parameters_mut().vehicle.omega_max = 1500.0;
    m.inputs_mut().omega_cmd = [1500.0; 4];
    let warnings = |log: &MemoryLog| log.warnings.iter().filter(|w| w.contains("envelope")).count();
    for k in 0..200 {
        m.do_step(k as f64 * 1e-3, 1e-3, &mut log).unwrap();
    }
    assert_eq!(warnings(&log), 1, "{:?}", log.warnings);
    assert!(m.envelope_warned());
    // The latched warning travels with the FMU state.
    let bytes = serialized(&m);
    let saved: fmi_export::fmu_state::Envelope<Quadrotor> = fmi_export::fmu_state::decode(&bytes).unwrap();
    fresh.restore_state(saved.model).unwrap();
    assert!(fresh.envelope_warned());
    let mut log2 = MemoryLog::default();
    fresh.do_step(0.2, 1e-3, &mut log2).unwrap();
    assert_eq!(warnings(&log2), 0, "warned once per instance, restored state included");
}

#[test]
fn a_rotor_command_at_the_motor_limit_is_warned_once_per_instance() {
    let mut m = initialized(|m| m.parameters_mut().initial.position[2] = -50.0);
    let limit = m.parameters().vehicle.omega_max;
    let saturated = |log: &MemoryLog| log.warnings.iter().filter(|w| w.contains("motor limit")).count();
    let mut log = MemoryLog::default();
    // Below the limit: nothing said.
    m.inputs_mut().omega_cmd = [limit - 1.0; 4];
    for k in 0..10 {
        m.do_step(k as f64 * 1e-3, 1e-3, &mut log).unwrap();
    }
    assert_eq!(saturated(&log), 0, "{:?}", log.warnings);
    // Rotor 3 commanded past the limit (the autopilot would clip at it):
    // one warning naming the rotor, its command and the limit, however long
    // it stays there.
    m.inputs_mut().omega_cmd[2] = limit + 300.0;
    for k in 10..200 {
        m.do_step(k as f64 * 1e-3, 1e-3, &mut log).unwrap();
    }
    assert_eq!(saturated(&log), 1, "{:?}", log.warnings);
    let w = log.warnings.iter().find(|w| w.contains("motor limit")).unwrap();
    assert!(
        w.contains("rotor 3") && w.contains("omega_cmd_3 = 1500.00") && w.contains(&format!("omega_max = {limit:.2}")),
        "{w}"
    );
    // The rotor runs at the limit, not above (the clip the warning names).
    assert!(m.state().omega[2] <= limit, "{}", m.state().omega[2]);
}
