//! Surfaces near the rotors (docs/ARCHITECTURE.md §2.6): the
//! plant's per-rotor thrust against the published models, written out here
//! independently of `quadrotor_plant::surfaces`.

use fmi_export::logging::MemoryLog;
use fmi_export::FmuModel;
use nalgebra::{UnitQuaternion, Vector3};
use quadrotor_plant::Quadrotor;
use quadrotor_plant::RigidBodyState;
use quadrotor_plant::RotorModelKind;
use quadrotor_plant::SurfaceModel;

mod common;

const R: f64 = 0.1905;

/// Cheeseman & Bennett (1955), T_IGE/T_OGE at height z over the ground.
fn cb(z_over_r: f64) -> f64 {
    1.0 / (1.0 - (1.0 / (4.0 * z_over_r)).powi(2))
}

fn plant(model: RotorModelKind, surfaces: SurfaceModel) -> Quadrotor {
    let mut m = Quadrotor::with_aero(common::default_aero());
    m.parameters_mut().rotors.rotor_model = model;
    m.parameters_mut().rotors.surroundings.model = surfaces;
    m
}

/// A level vehicle with its rotor disks (through the centre of mass) at
/// altitude `h` \[m\], rolled by `roll` \[rad\].
fn body_at(h: f64, roll: f64) -> RigidBodyState {
    let mut s = RigidBodyState::at_rest();
    s.position = Vector3::new(0.0, 0.0, -h);
    s.attitude = *UnitQuaternion::from_euler_angles(roll, 0.0, 0.0).quaternion();
    s
}

fn thrust(m: &Quadrotor, s: &RigidBodyState, omega: f64) -> [f64; 4] {
    m.loads(s, &[omega; 4], &[0.0; 4]).unwrap().0.thrust
}

#[test]
fn one_rotor_over_ground_follows_cheeseman_bennett() {
    for model in [RotorModelKind::Quadratic, RotorModelKind::LoadMap] {
        let off = plant(model, SurfaceModel::Off);
        let on = plant(model, SurfaceModel::CheesemanBennett);
        for z in [0.5, 1.0, 2.0] {
            let s = body_at(z * R, 0.0);
            let t0 = thrust(&off, &s, 600.0);
            let t1 = thrust(&on, &s, 600.0);
            for i in 0..4 {
                let ratio = t1[i] / t0[i];
                // One multiplication and one division of ~19 N values:
                // rounding is ~1e-15; 1e-6 is the target.
                assert!(
                    (ratio - cb(z)).abs() < 1e-6,
                    "{model:?} z/R = {z}: {ratio} vs {}",
                    cb(z)
                );
            }
        }
    }
}

/// The common rotor speed at which the vehicle at rest at altitude `h`
/// hovers (vertical force zero), by bisection to 1e-9 rad/s.
fn trim(m: &Quadrotor, h: f64) -> f64 {
    let s = body_at(h, 0.0);
    let (mut lo, mut hi) = (100.0, 1200.0);
    while hi - lo > 1e-9 {
        let mid = 0.5 * (lo + hi);
        let fz = m.loads(&s, &[mid; 4], &[0.0; 4]).unwrap().0.force.z;
        if fz > 0.0 {
            lo = mid; // still sinking: more speed
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn the_trimmed_hover_speed_falls_as_the_thrust_ratio_predicts() {
    // Quadratic rotors: T = k Ω², so the hover speed in ground effect is
    // Ω_OGE/√k_G exactly. Load map: in hover (no inflow) the map's thrust
    // is C_T ρ A (ΩR)² with C_T nearly constant (its Reynolds-number
    // dependence is weak), so the same prediction holds to the map's local
    // departure from Ω²; the target is the 0.5 %.
    let mut worst_map = 0.0f64;
    for model in [RotorModelKind::Quadratic, RotorModelKind::LoadMap] {
        let off = plant(model, SurfaceModel::Off);
        let on = plant(model, SurfaceModel::CheesemanBennett);
        let omega_oge = trim(&off, 1.0);
        for z in [0.5, 1.0, 2.0] {
            let omega = trim(&on, z * R);
            let predicted = omega_oge / cb(z).sqrt();
            let err = (omega / predicted - 1.0).abs();
            match model {
                // Bisection to 1e-9 rad/s and rounding: 1e-9 relative.
                RotorModelKind::Quadratic => assert!(err < 1e-9, "quadratic z/R = {z}: {omega} vs {predicted}"),
                _ => {
                    assert!(
                        err < 5e-3,
                        "map z/R = {z}: {omega} vs {predicted} ({:.3} %)",
                        err * 100.0
                    );
                    worst_map = worst_map.max(err);
                }
            }
            // Either way, at the trim the thrust in ground effect carries
            // the weight: k_G · T_OGE(Ω) = m g / 4.
            let t_oge = thrust(&off, &body_at(z * R, 0.0), omega)[0];
            let w = on.parameters().vehicle.mass * on.parameters().vehicle.g / 4.0;
            assert!((cb(z) * t_oge / w - 1.0).abs() < 1e-8);
        }
    }
    println!(
        "load map: largest departure of the trimmed speed from Ω_OGE/√k_G: {:.4} %",
        worst_map * 100.0
    );
}

#[test]
fn a_rolled_vehicle_feels_more_thrust_on_its_lower_side() {
    let on = plant(RotorModelKind::Quadratic, SurfaceModel::Multirotor);
    // Rolled 10° right: rotors 1 and 2 (+y, right) are lower.
    let t = thrust(&on, &body_at(1.0 * R, 10f64.to_radians()), 600.0);
    assert!(t[0] > t[3] && t[1] > t[2], "{t:?}");
    // Symmetric pairs agree (to rounding).
    assert!((t[0] - t[1]).abs() < 1e-9 && (t[2] - t[3]).abs() < 1e-9);
}

#[test]
fn half_over_a_table_edge_the_rotors_over_the_table_lift_more() {
    let mut on = plant(RotorModelKind::Quadratic, SurfaceModel::CheesemanBennett);
    let off = plant(RotorModelKind::Quadratic, SurfaceModel::Off);
    // A table north of x = 0 (under rotors 1 and 4, the front), 0.2 m high.
    on.parameters_mut().rotors.surroundings.table_altitude = 0.2;
    on.parameters_mut().rotors.surroundings.table_x = [0.0, 10.0];
    on.parameters_mut().rotors.surroundings.table_y = [-10.0, 10.0];
    let h = 0.2 + 1.0 * R; // front rotors at z/R = 1 over the table
    let s = body_at(h, 0.0);
    let t = thrust(&on, &s, 600.0);
    let t0 = thrust(&off, &s, 600.0)[0];
    assert!(t[0] > t[1] && t[3] > t[2], "{t:?}");
    // The front hubs are 0.212 m from the edge, more than R: fully over it.
    assert!((t[0] / t0 - cb(1.0)).abs() < 1e-9);
    assert!((t[1] / t0 - cb(h / R)).abs() < 1e-9);
    // A rotor centred on the edge: half its disk over each surface.
    let mut s2 = s;
    s2.position.x = -0.3 * std::f64::consts::FRAC_1_SQRT_2; // rotors 1, 4 on x = 0
    let t2 = thrust(&on, &s2, 600.0);
    let half = 0.5 * cb(1.0) + 0.5 * cb(h / R);
    assert!((t2[0] / t0 - half).abs() < 1e-9, "{} vs {half}", t2[0] / t0);
}

#[test]
fn a_ceiling_pulls_the_thrust_up() {
    let mut on = plant(RotorModelKind::Quadratic, SurfaceModel::CheesemanBennett);
    let off = plant(RotorModelKind::Quadratic, SurfaceModel::Off);
    on.parameters_mut().rotors.surroundings.ground_altitude = -1e3; // no ground nearby
    on.parameters_mut().rotors.surroundings.ceiling_present = true;
    on.parameters_mut().rotors.surroundings.ceiling_altitude = 10.0;
    let (k1, k2) = (
        on.parameters().rotors.surroundings.ceiling_k1,
        on.parameters().rotors.surroundings.ceiling_k2,
    );
    for zc in [0.5, 1.0, 2.0] {
        let s = body_at(10.0 - zc * R, 0.0);
        let ratio = thrust(&on, &s, 600.0)[0] / thrust(&off, &s, 600.0)[0];
        let ground = cb((10.0 - zc * R + 1e3) / R); // 1 + 1e-9: the far ground
        let expected = ground / (1.0 - (R / (zc * R + k2)).powi(2) / k1);
        assert!(
            ratio > 1.0 && (ratio - expected).abs() < 1e-9,
            "{zc}: {ratio} vs {expected}"
        );
    }
}

#[test]
fn with_the_switch_off_the_loads_and_the_flight_are_bit_identical() {
    let default = plant(RotorModelKind::LoadMap, SurfaceModel::Off);
    let mut surfaces_set = default.clone();
    surfaces_set.parameters_mut().rotors.surroundings.ground_altitude = 49.9;
    surfaces_set.parameters_mut().rotors.surroundings.ceiling_present = true;
    surfaces_set.parameters_mut().rotors.surroundings.ceiling_altitude = 50.2;
    surfaces_set.parameters_mut().rotors.surroundings.table_x = [-1.0, 1.0];
    surfaces_set.parameters_mut().rotors.surroundings.table_y = [-1.0, 1.0];
    surfaces_set.parameters_mut().rotors.surroundings.table_altitude = 49.95;
    let mut s = body_at(50.0, 0.2);
    s.velocity = Vector3::new(3.0, -1.0, 0.5);
    s.rates = Vector3::new(0.1, -0.2, 0.3);
    let omega = [610.0, 590.0, 620.0, 580.0];
    let a = default.loads(&s, &omega, &[10.0; 4]).unwrap();
    let b = surfaces_set.loads(&s, &omega, &[10.0; 4]).unwrap();
    assert_eq!(a, b);
    // And a second of flight from the same start.
    let mut log = MemoryLog::default();
    let mut runs = [default, surfaces_set].map(|mut m| {
        m.parameters_mut().initial.position[2] = -50.0;
        m.inputs_mut().omega_cmd = omega;
        m.exit_initialization(0.0, &mut log).unwrap();
        for k in 0..1000 {
            m.do_step(k as f64 * 1e-3, 1e-3, &mut log).unwrap();
        }
        m
    });
    let [x, y] = &mut runs;
    assert_eq!((x.state(), x.last_outputs()), (y.state(), y.last_outputs()));
}

#[test]
fn below_the_validity_range_the_distance_is_clamped_and_reported_once() {
    let mut m = plant(RotorModelKind::Quadratic, SurfaceModel::CheesemanBennett);
    let off = plant(RotorModelKind::Quadratic, SurfaceModel::Off);
    let s = body_at(0.3 * R, 0.0);
    let (l, events) = m.loads(&s, &[600.0; 4], &[0.0; 4]).unwrap();
    let clamp = events.surface_clamp.expect("reported");
    assert_eq!(clamp.rotor, 0);
    assert!((clamp.distance - 0.3 * R).abs() < 1e-12 && (clamp.limit - 0.5 * R).abs() < 1e-15);
    // The factor is the model's at the edge, z/R = 0.5, not beyond.
    let t0 = thrust(&off, &s, 600.0)[0];
    assert!((l.thrust[0] / t0 - cb(0.5)).abs() < 1e-9);
    // In flight: warned once per instance.
    let mut log = MemoryLog::default();
    m.parameters_mut().initial.position[2] = -0.3 * R;
    m.inputs_mut().omega_cmd = [300.0; 4]; // it sinks and stays low
    m.exit_initialization(0.0, &mut log).unwrap();
    for k in 0..100 {
        m.do_step(k as f64 * 1e-3, 1e-3, &mut log).unwrap();
    }
    let n = log.warnings.iter().filter(|w| w.contains("validity range")).count();
    assert_eq!(n, 1, "{:?}", log.warnings);
}
