//! Hover in moderate turbulence (`examples/scenarios/hover_turbulence.toml`):
//! Quadrotor.fmu, Autopilot.fmu and Wind.fmu through the master, connected
//! by name (the plant's altitude to the wind, the wind to the plant). The
//! flight must end without an error (an envelope error of the plant fails
//! the step, and the run), and the autopilot's altitude error is reported
//! and bounded.

mod cosim_support;

use cosim::Simulation;
use cosim_support::{autopilot_fmu, fmu_dir, wind_fmu};
use quadrotor_fmu::confined::{self, AltitudeError};

#[test]
fn the_autopilot_holds_its_hover_in_moderate_turbulence() {
    autopilot_fmu();
    wind_fmu();
    // 30 s of the file's 60: the turbulence's longest time scale is
    // L_u/V ≈ 28 s, so the run sees its whole spectrum once
    let f = confined::flights(Some(30.0))
        .unwrap()
        .into_iter()
        .find(|f| f.key == "turbulence")
        .expect("the set flies the turbulence scenario");
    let s = &f.scenario;
    let r = Simulation::new(s, &fmu_dir())
        .unwrap_or_else(|e| panic!("{e}"))
        .run(|_, _| {})
        .unwrap_or_else(|e| panic!("the hover in turbulence failed: {e}"));
    let col = |n: &str| r.column(n).unwrap_or_else(|| panic!("no column {n}"));
    let h = col("plant.altitude");
    let (wn, we, wd) = (col("wind.wind_n"), col("wind.wind_e"), col("wind.wind_d"));
    // non-vacuous: the wind blows east at about the mean, and turbulent
    let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
    let sd = |x: &[f64]| {
        let m = mean(x);
        (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len() as f64).sqrt()
    };
    eprintln!(
        "wind: mean (n, e, d) = ({:.2}, {:.2}, {:.2}) m/s, sd ({:.2}, {:.2}, {:.2}) m/s",
        mean(&wn),
        mean(&we),
        mean(&wd),
        sd(&wn),
        sd(&we),
        sd(&wd)
    );
    assert!(mean(&we) > 3.0 && sd(&wd) > 0.5, "the wind blew");
    let e = AltitudeError::of(&f, &r).unwrap();
    let (max, rms) = (e.steady, e.steady_rms);
    eprintln!(
        "altitude error (h - altitude_hold) from {} s to {} s: rms {rms:.3} m, max {max:.3} m; altitude {:.2}..{:.2} m",
        f.steady_from,
        s.duration,
        h.iter().cloned().fold(f64::INFINITY, f64::min),
        h.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
    );
    // Measured (seed 12, deterministic): rms 0.062 m, max 0.140 m. The
    // bounds are about 3x that: a regression guard with room for a retuned
    // autopilot, far below the metre a flight-level loop that stopped
    // rejecting σ_w = 1.5 m/s updrafts would show (w alone moves the air
    // by ~1.7 m/s rms here; unrejected, its integral is metres in seconds).
    assert!(max < 0.5, "altitude error max {max} m");
    assert!(rms < 0.2, "altitude error rms {rms} m");
}
