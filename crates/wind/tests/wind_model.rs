//! Wind.fmu's model through the FmuModel interface (docs/ARCHITECTURE.md
//! §14): the components' analytic forms at the outputs, determinism across
//! runs and communication steps, the FMU state round trip and the refusal
//! of bad parameters and steps.

use fmi_export::fmu_state::{decode, encode, Envelope};
use fmi_export::logging::MemoryLog;
use fmi_export::FmuModel;
use wind::dryden::{Scales, FT};
use wind::{shear, Wind};

fn all_on() -> Wind {
    Wind {
        steady_wind: true,
        wind_speed: 6.0,
        wind_direction: 0.7,
        wind_shear: true,
        gust: true,
        gust_amplitude: 2.0,
        gust_length: 15.0,
        gust_start: 0.5,
        gust_direction: -1.2,
        gust_elevation: 0.3,
        turbulence: true,
        airspeed: 8.0,
        seed: 2026,
        altitude: 20.0,
        ..Wind::default()
    }
}

/// Every component off (the defaults are light turbulence with its mean
/// wind).
fn calm() -> Wind {
    Wind {
        steady_wind: false,
        wind_shear: false,
        gust: false,
        turbulence: false,
        ..Wind::default()
    }
}

fn init(mut m: Wind) -> Wind {
    m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap();
    m
}

/// The outputs (bits) after each of `n` steps of `h`.
fn fly(mut m: Wind, h: f64, n: usize) -> Vec<[u64; 3]> {
    let mut log = MemoryLog::default();
    let mut t = 0.0;
    let mut out = Vec::new();
    for k in 0..n {
        m.do_step(t, h, &mut log).unwrap();
        t = (k + 1) as f64 * h;
        out.push(m.out.wind.map(f64::to_bits));
    }
    out
}

#[test]
fn the_same_seed_gives_bit_identical_wind_and_another_seed_another() {
    let a = fly(init(all_on()), 1e-3, 2000);
    let b = fly(init(all_on()), 1e-3, 2000);
    assert_eq!(a, b);
    let c = fly(init(Wind { seed: 2027, ..all_on() }), 1e-3, 2000);
    assert_ne!(a, c);
}

#[test]
fn every_multiple_of_the_internal_step_samples_the_same_wind() {
    // internal step 1 ms; communication steps 1 ms and 10 ms: at the
    // common points (every 10 ms) the outputs are the same bits. 2 s: the
    // gust (0.5 s to 4.25 s) and the turbulence both move.
    let fine = fly(init(all_on()), 1e-3, 2000);
    let coarse = fly(init(all_on()), 1e-2, 200);
    for (k, c) in coarse.iter().enumerate() {
        assert_eq!(*c, fine[10 * k + 9], "at t = {} s", (k + 1) as f64 * 1e-2);
    }
    // and 5 ms, with a 0.5 ms internal step against 0.5 ms
    let half = Wind {
        internal_step: 5e-4,
        ..all_on()
    };
    let a = fly(init(half.clone()), 5e-4, 400);
    let b = fly(init(half), 5e-3, 40);
    for (k, x) in b.iter().enumerate() {
        assert_eq!(*x, a[10 * k + 9]);
    }
}

#[test]
fn a_step_that_is_not_a_multiple_of_the_internal_step_is_refused_and_changes_nothing() {
    let mut m = init(all_on());
    let before = m.clone();
    let mut log = MemoryLog::default();
    for h in [1.5e-3, 5e-4, 0.0105] {
        let e = m.do_step(0.0, h, &mut log).unwrap_err();
        assert!(
            e.contains("communicationStepSize") && e.contains("internal_step") && e.contains("multiple"),
            "{e}"
        );
        assert_eq!(m, before, "a refused step leaves the model as it was");
    }
    let e = m.do_step(0.0, 1e6, &mut log).unwrap_err();
    assert!(e.contains("more than"), "{e}");
    // a multiple within rounding (0.003 = 3 × 0.001 in binary) is taken
    m.do_step(0.0, 0.003, &mut log).unwrap();
    assert_eq!(m.steps, 3);
}

#[test]
fn the_steady_wind_and_the_shear_are_the_analytic_forms() {
    let psi: f64 = 2.0; // from 114.6°: blowing to 294.6°
    let m = init(Wind {
        steady_wind: true,
        wind_speed: 7.0,
        wind_direction: psi,
        altitude: 40.0,
        ..calm()
    });
    let want = [-7.0 * psi.cos(), -7.0 * psi.sin(), 0.0];
    for (got, want) in m.out.wind.iter().zip(want) {
        assert!((got - want).abs() < 1e-14, "{:?}", m.out.wind);
    }
    let z0 = 0.15 * FT;
    let sheared = init(Wind {
        wind_shear: true,
        ..m.clone()
    });
    let u = 7.0 * (40.0 / z0).ln() / ((20.0 * FT) / z0).ln();
    assert!((sheared.out.mean_speed - u).abs() < 1e-12);
    assert!((sheared.out.wind[0] + u * psi.cos()).abs() < 1e-12);
    // below 3 ft the 3 ft speed, not a negative logarithm
    let low = init(Wind {
        altitude: 0.1,
        ..sheared.clone()
    });
    assert_eq!(low.out.mean_speed, shear::log_law(7.0, 20.0 * FT, z0, shear::H_MIN));
    assert!(low.out.mean_speed > 0.0);
}

#[test]
fn the_gust_at_the_outputs_is_the_one_minus_cosine() {
    // v_m 3 m/s, d_m 10 m, V 10 m/s, start 0.2 s: peak at 1.2 s, over at 2.2 s
    let mut m = init(Wind {
        gust: true,
        gust_amplitude: 3.0,
        gust_length: 10.0,
        gust_start: 0.2,
        gust_direction: 0.0,
        gust_elevation: std::f64::consts::FRAC_PI_2, // a downdraft
        airspeed: 10.0,
        ..calm()
    });
    let mut log = MemoryLog::default();
    for k in 0..250 {
        let t = k as f64 * 0.01;
        m.do_step(t, 0.01, &mut log).unwrap();
        let t = (k + 1) as f64 * 0.01;
        let x = 10.0 * (t - 0.2);
        let want = if (0.0..=20.0).contains(&x) {
            1.5 * (1.0 - (std::f64::consts::PI * x / 10.0).cos())
        } else {
            0.0
        };
        // the grid time t_0 + k·dt differs from t by rounding only
        assert!(
            (m.out.wind[2] - want).abs() < 1e-12,
            "t {t}: {} vs {want}",
            m.out.wind[2]
        );
        assert!(m.out.wind[0].abs() < 1e-15 && m.out.wind[1].abs() < 1e-15);
    }
}

#[test]
fn the_turbulence_intensities_are_the_low_altitude_scales_and_along_the_mean_wind() {
    let m = init(Wind {
        turbulence: true,
        wind_direction: 0.0, // u along south
        altitude: 25.0,
        ..calm()
    });
    let s = Scales::at(25.0, m.turbulence_w20);
    assert_eq!((m.out.sigma_u, m.out.sigma_w), (s.sigma_u, s.sigma_w));
    assert_eq!((m.out.length_u, m.out.length_w), (s.l_u, s.l_w));
    // from north: u points south (−n), v to its right: west (−e)
    let [u, v, w] = m.out.turbulence;
    assert!((m.out.wind[0] + u).abs() < 1e-15 && (m.out.wind[1] + v).abs() < 1e-15);
    assert_eq!(m.out.wind[2], w);
    assert!(
        u != 0.0 && v != 0.0 && w != 0.0,
        "drawn from the stationary distribution"
    );
}

#[test]
fn an_fmu_state_restores_the_generator_and_the_filters_exactly() {
    let mut m = init(all_on());
    let mut log = MemoryLog::default();
    for k in 0..321 {
        m.do_step(k as f64 * 1e-3, 1e-3, &mut log).unwrap();
    }
    // through the bytes of a serialized FMU state
    let bytes = encode(&Envelope {
        guid: "g".into(),
        machine_state: 0,
        time: 0.321,
        stop_time: None,
        last_successful_time: 0.321,
        initial_state_stale: false,
        model: m.save_state(),
    })
    .unwrap();
    let mut saved: Wind = decode::<Wind>(&bytes).unwrap().model;
    saved.out.wind = [0.0; 3]; // the outputs are recomputed, not trusted
    let mut restored = Wind::instantiate(None, &mut log).unwrap();
    restored.restore_state(saved).unwrap();
    assert_eq!(restored, m);
    let a = fly(m, 1e-3, 500);
    let b = fly(restored, 1e-3, 500);
    assert_eq!(a, b, "the same future, bit for bit");
    // a corrupt state is refused, naming what is wrong
    let mut bad = init(all_on());
    bad.turb.noise.s = [0; 4];
    let e = Wind::default().restore_state(bad).unwrap_err();
    assert!(e.contains("all zero"), "{e}");
    let bad = Wind {
        turbulence_w20: -1.0,
        ..init(all_on())
    };
    let e = Wind::default().restore_state(bad).unwrap_err();
    assert!(e.contains("turbulence_w20"), "{e}");
    let mut bad = init(all_on());
    bad.turb.w.a[1] = f64::NAN;
    assert!(Wind::default().restore_state(bad).unwrap_err().contains("not finite"));
}

#[test]
fn bad_parameters_fail_initialization_naming_the_variable() {
    for (m, name) in [
        (
            Wind {
                turbulence_w20: -2.0,
                ..Wind::default()
            },
            "turbulence_w20",
        ),
        (
            Wind {
                internal_step: 0.0,
                ..Wind::default()
            },
            "internal_step",
        ),
        (
            Wind {
                internal_step: -1e-3,
                ..Wind::default()
            },
            "internal_step",
        ),
        (
            Wind {
                wind_speed: f64::NAN,
                ..Wind::default()
            },
            "wind_speed",
        ),
        (
            Wind {
                altitude: f64::NAN,
                ..Wind::default()
            },
            "altitude",
        ),
        (
            Wind {
                roughness_length: 0.95,
                ..Wind::default()
            },
            "roughness_length",
        ),
        (
            // a legal z0 just under a legal h_ref: the profile explodes
            Wind {
                roughness_length: 0.9,
                reference_height: shear::H_MIN,
                ..Wind::default()
            },
            "roughness_length",
        ),
    ] {
        let mut m = m;
        let e = m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap_err();
        assert!(e.contains(name), "{name}: {e}");
    }
}

#[test]
fn an_altitude_outside_the_low_altitude_model_is_warned_once() {
    let mut m = init(Wind {
        turbulence: true,
        altitude: 500.0,
        ..Wind::default()
    });
    let mut log = MemoryLog::default();
    m.do_step(0.0, 1e-3, &mut log).unwrap();
    m.do_step(1e-3, 1e-3, &mut log).unwrap();
    assert_eq!(m.out.length_w, 1000.0 * FT, "the 1000 ft scales hold");
    assert!(m.warned_altitude);
    let mut fresh = Wind {
        turbulence: true,
        altitude: 500.0,
        ..Wind::default()
    };
    let mut log = MemoryLog::default();
    fresh.exit_initialization(0.0, &mut log).unwrap();
    fresh.do_step(0.0, 1e-3, &mut log).unwrap();
    assert_eq!(log.warnings.len(), 1, "{:?}", log.warnings);
    assert!(log.warnings[0].contains("1000 ft"));
}
