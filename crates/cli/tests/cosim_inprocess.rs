//! The master through the C ABI against the in-process closed loop of the
//! FMU models (`quadrotor_fmu::closed_loop`, the two models wired by variable name). The in-process loop calls the autopilot, then the plant
//! with the fresh commands: the master's Gauss-Seidel scheme with the
//! autopilot first makes the very same calls on the very same models, so
//! the figures of merit must agree; in the master's default Jacobi scheme
//! the commands reach the plant one 1 ms step later, and the difference is
//! that of a 1 ms extra delay.

mod cosim_support;

use std::sync::Arc;

use conventions::wrap_angle;
use cosim::{ise_trapezoid, peak_norm, Algorithm, FmuArchive, Recording, Scenario, Simulation};
use cosim_support::{autopilot_fmu, fmu_dir, quadrotor_fmu, repo};
use quadrotor_autopilot::Autopilot;
use quadrotor_fmu::closed_loop::run_manoeuvre;
use quadrotor_plant::Quadrotor;
use quadrotor_plant::RotorAero;

/// The in-process figures, computed as closed_loop.rs does: every
/// communication point from t0, trapezoid rule, h_hold the start altitude.
fn figures(r: &Recording) -> [f64; 4] {
    let c = |n: &str| r.column(n).unwrap();
    let (h, psi, vn, ve, gamma) = (
        c("plant.altitude"),
        c("plant.psi"),
        c("plant.v_n"),
        c("plant.v_e"),
        c("plant.inclination"),
    );
    let eh: Vec<f64> = h.iter().map(|x| x - h[0]).collect();
    let epsi: Vec<f64> = psi.iter().map(|x| wrap_angle(*x)).collect();
    [
        ise_trapezoid(&r.time, &eh),
        ise_trapezoid(&r.time, &epsi),
        peak_norm(&vn, &ve),
        gamma.iter().fold(0.0, |m: f64, g| m.max(*g)),
    ]
}

#[test]
fn gauss_seidel_through_the_fmus_is_the_in_process_closed_loop() {
    let _ = autopilot_fmu();
    // the plant's load map, as the FMU carries it
    let archive = FmuArchive::open(quadrotor_fmu()).unwrap();
    let resources = archive.dir().join("resources");
    let aero = Arc::new(RotorAero::read(&resources, rotor_aero::DEFAULT_LOADMAP_FILE).unwrap());
    let inprocess = run_manoeuvre(Quadrotor::with_aero(aero), Autopilot::default(), false, 1e-3).unwrap();
    let expected = [
        inprocess.ise_altitude,
        inprocess.ise_azimuth,
        inprocess.peak_speed,
        inprocess.peak_inclination,
    ];

    let base = Scenario::load(repo().join("examples/scenarios/evaluation.toml")).unwrap();
    let mut gs = base.clone();
    gs.algorithm = Algorithm::GaussSeidel;
    gs.fmus.reverse(); // autopilot first
    assert_eq!(gs.fmus[0].instance, "autopilot");
    let through_fmus = figures(&Simulation::new(&gs, &fmu_dir()).unwrap().run(|_, _| {}).unwrap());
    let jacobi = figures(&Simulation::new(&base, &fmu_dir()).unwrap().run(|_, _| {}).unwrap());
    println!(
        "in-process {expected:?}\nGauss-Seidel through the FMUs {through_fmus:?}\nJacobi through the FMUs {jacobi:?}"
    );
    for (i, name) in ["ISE_h", "ISE_psi", "peak speed", "peak inclination"]
        .iter()
        .enumerate()
    {
        // The same models and calls; the one difference is the reference
        // ramp back to 0 at 13-14 s: the scenario interpolates 45° + (0 −
        // 45°)(t − 13), closed_loop.rs computes 45°·(14 − t), an ulp apart,
        // and that rounding grows through 27 s of nonlinear flight (seen:
        // ISE_h bit-identical, ISE_psi 3e-15 relative): 1e-12 bounds it.
        let rel = (through_fmus[i] - expected[i]).abs() / expected[i].abs();
        assert!(
            rel <= 1e-12,
            "{name}: {} through the FMUs vs {} in-process ({rel:e})",
            through_fmus[i],
            expected[i]
        );
        // Jacobi is a different (one-step-delayed) loop: close, not equal
        let rel_j = (jacobi[i] - expected[i]).abs() / expected[i].abs();
        assert!(
            rel_j > 0.0 && rel_j < 1e-2,
            "{name}: Jacobi {} vs in-process {}",
            jacobi[i],
            expected[i]
        );
    }
}
