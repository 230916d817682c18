//! The landing gear's ground contact (docs/ARCHITECTURE.md §2.7, issue
//! #12): resting, landing, taking off.

use fmi_export::logging::MemoryLog;
use fmi_export::FmuModel;
use quadrotor_plant::Quadrotor;
use quadrotor_plant::SurfaceModel;

mod common;

/// On the ground at rest with the rotors off: the feet touch the ground
/// at altitude 0 (the centre of mass `gear_depth` above it).
fn on_the_ground(setup: impl FnOnce(&mut Quadrotor)) -> Quadrotor {
    let mut m = Quadrotor::with_aero(common::default_aero());
    m.parameters_mut().gear.enabled = true;
    m.parameters_mut().initial.position[2] = -m.parameters().gear.depth;
    m.inputs_mut().omega_cmd = [0.0; 4];
    setup(&mut m);
    let mut log = MemoryLog::default();
    m.exit_initialization(0.0, &mut log).unwrap();
    assert!(log.warnings.is_empty(), "{log:?}");
    m
}

/// Step `m` for `seconds` at 1 ms, calling `each` after every step.
fn fly(m: &mut Quadrotor, t0: f64, seconds: f64, mut each: impl FnMut(&Quadrotor)) {
    let mut log = MemoryLog::default();
    let n = (seconds / 1e-3).round() as usize;
    for k in 0..n {
        m.do_step(t0 + k as f64 * 1e-3, 1e-3, &mut log).unwrap();
        assert!(m.state().is_finite());
        each(m);
    }
    assert!(log.warnings.is_empty(), "{:?}", log.warnings);
}

#[test]
fn resting_on_the_ground_it_neither_drifts_nor_chatters() {
    for surfaces in [SurfaceModel::Off, SurfaceModel::Multirotor] {
        let mut m = on_the_ground(|m| m.parameters_mut().rotors.surroundings.model = surfaces);
        // Settle from touching (δ = 0) to the static deflection: the heave
        // mode (72 rad/s, ζ = 0.9) decays by e⁻⁶⁵ in 1 s.
        fly(&mut m, 0.0, 1.0, |_| {});
        let start = m.state().body.position;
        let weight = m.parameters().vehicle.mass * m.parameters().vehicle.g;
        let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
        fly(&mut m, 1.0, 10.0, |m| {
            lo = lo.min(m.last_outputs().contact_force);
            hi = hi.max(m.last_outputs().contact_force);
        });
        let drift = (m.state().body.position - start).norm();
        assert!(drift < 1e-3, "{surfaces:?}: drifted {drift} m in 10 s");
        // Steady within 1 % and carrying the weight (rotors off: no thrust).
        assert!((hi - lo) < 0.01 * weight, "{surfaces:?}: contact force {lo}..{hi} N");
        assert!(
            (hi / weight - 1.0).abs() < 1e-3,
            "{surfaces:?}: {hi} N vs m g = {weight} N"
        );
        // The accelerometer senses the ground's push: −g along body z.
        assert!(
            (m.last_outputs().specific_force[2] + m.parameters().vehicle.g).abs() < 1e-3 * m.parameters().vehicle.g
        );
        // Static deflection m g / (4 k) below touching.
        let deflection = -m.parameters().gear.depth - m.state().body.position.z;
        assert!(
            (deflection + weight / (4.0 * m.parameters().gear.stiffness)).abs() < 1e-6,
            "{deflection}"
        );
        println!("{surfaces:?}: drift {drift:.3e} m, contact force {lo:.6}..{hi:.6} N");
    }
}

#[test]
fn a_landing_at_1_m_s_comes_to_rest_without_bouncing() {
    // Feet touching the ground, sinking at 1 m/s, rotors off.
    let mut m = on_the_ground(|m| m.parameters_mut().initial.velocity[2] = 1.0);
    let h0 = -m.state().body.position.z;
    let mut highest = f64::NEG_INFINITY;
    let mut touched = false;
    fly(&mut m, 0.0, 3.0, |m| {
        if m.last_outputs().contact_force > 0.0 {
            touched = true;
        }
        highest = highest.max(-m.state().body.position.z);
    });
    assert!(touched);
    let bounce = highest - h0;
    assert!(bounce < 0.05, "bounced {bounce} m above touchdown");
    assert!(
        m.state().body.velocity.norm() < 1e-3 && m.state().body.rates.norm() < 1e-3,
        "at rest"
    );
    println!("landing at 1 m/s: highest point {bounce:.4} m above touchdown");
}

#[test]
fn it_takes_off_and_lands_again() {
    let mut m = on_the_ground(|m| m.parameters_mut().rotors.surroundings.model = SurfaceModel::Multirotor);
    m.inputs_mut().omega_cmd = [680.0; 4]; // about 1.28 times the weight
    fly(&mut m, 0.0, 1.5, |_| {});
    assert_eq!(m.last_outputs().contact_force, 0.0, "airborne");
    assert!(
        -m.state().body.position.z > 1.0,
        "climbed to {} m",
        -m.state().body.position.z
    );
    // Well below hover (0.56 m g out of ground effect; at 560 rad/s the
    // ground effect would hold it a few centimetres up): it sinks back.
    m.inputs_mut().omega_cmd = [450.0; 4];
    fly(&mut m, 1.5, 8.0, |_| {});
    assert!(m.last_outputs().contact_force > 0.0, "down again");
    assert!(
        m.state().body.velocity.norm() < 1e-3,
        "at rest: {}",
        m.state().body.velocity.norm()
    );
}

#[test]
fn a_stiff_gear_gets_shorter_sub_steps_and_stays_stable() {
    // Defaults: the largest contact rate is the roll/pitch damping 4c a²/I
    // = 519 /s (heave 72 rad/s, roll 144 rad/s, heave damping 130 /s,
    // friction μ g/v_ε (1 + m a²/I) = 491 /s), so the internal step stays at
    // the default 1 ms (1/519 s = 1.9 ms). A 100 times stiffer gear (heave
    // √(4k/m) = 720 rad/s, roll √(4k a²/I) = 1441 rad/s) needs steps of at
    // most 1/1441 s.
    let m = on_the_ground(|_| {});
    assert_eq!(m.internal_step(), 1e-3);
    let (i_min, a2, mass, g) = (0.077, 0.04, m.parameters().vehicle.mass, m.parameters().vehicle.g);
    let bound = m.parameters().gear.rate_bound(mass, i_min, g);
    let damping = 4.0 * 250.0 * a2 / i_min;
    let others = [
        (4e4 / mass).sqrt(),
        (4e4 * a2 / i_min).sqrt(),
        1000.0 / mass,
        0.5 * g / 0.05 * (1.0 + mass * a2 / i_min),
    ];
    assert!(others.iter().all(|&r| r < damping));
    assert!((bound - damping).abs() < 1e-9, "{bound} vs {damping}");
    let mut stiff = on_the_ground(|m| m.parameters_mut().gear.stiffness = 1e6);
    let roll = (4.0f64 * 1e6 * 0.04 / i_min).sqrt();
    assert!((stiff.internal_step() - 1.0 / roll).abs() < 1e-15);
    // Dropped from 1 cm with a 10 ms communication step: no NaN, at rest.
    let mut x = *stiff.state();
    x.body.position.z -= 0.01;
    let out = *stiff.last_outputs();
    stiff.commit(x, out);
    let mut log = MemoryLog::default();
    for k in 0..300 {
        stiff.do_step(k as f64 * 1e-2, 1e-2, &mut log).unwrap();
    }
    assert!(stiff.state().is_finite() && stiff.state().body.velocity.norm() < 1e-3);
    let weight = stiff.parameters().vehicle.mass * stiff.parameters().vehicle.g;
    assert!((stiff.last_outputs().contact_force / weight - 1.0).abs() < 1e-3);
}
