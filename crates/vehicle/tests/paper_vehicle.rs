//! The paper's vehicle from its file is the default vehicle: the same
//! propeller model (geometry, airfoils, calibration, discretization: what
//! the load map is computed from, so the same map bytes) and the default
//! envelope.

use std::path::PathBuf;

use vehicle::Vehicle;

fn examples() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/vehicles")
}

#[test]
fn the_paper_vehicle_file_gives_the_default_rotor_and_envelope() {
    let v = Vehicle::load(&examples().join("paper.toml")).unwrap_or_else(|e| panic!("{e}"));
    let default = rotor_aero::paper_15x4();
    assert_eq!(v.rotor.geometry, default.geometry);
    assert_eq!(v.rotor.calibration, default.calibration);
    assert_eq!(v.rotor.discretization, default.discretization);
    let names = |r: &rotor_aero::BladeElementRotor| r.airfoils.iter().map(|a| a.name.clone()).collect::<Vec<_>>();
    assert_eq!(names(&v.rotor), names(&default));
    assert_eq!(v.envelope, rotor_aero::loadmap::Axes::default_envelope());
    assert_eq!(v.airframe.mass, 7.711171);
    assert_eq!(v.airframe.inertia, [0.077, 0.077, 0.142]);
    assert_eq!(v.motors.max_speed, 1200.0);
    assert!(
        matches!(v.calibration, vehicle::CalibrationOutcome::Fitted(ref f) if f.carried_over && f.predictions.len() > 50)
    );
    // the mass is what four rotors lift at 600 rad/s, written to 7
    // significant digits: a rounding of at most 5e-7 of the weight moves
    // the hover speed (T ∝ Ω²) by at most 2.5e-7 of it, 1.5e-4 rad/s
    assert!((v.hover.omega_hover - 600.0).abs() < 1.5e-4, "{:?}", v.hover);
    // DEFAULT_HOVER_TORQUE of the plant, also to 7 digits
    assert!((v.hover.hover_torque - 0.3470439).abs() < 5e-7, "{:?}", v.hover);
    assert!(v.hover.thrust_to_weight > 2.0, "{:?}", v.hover);
}
