//! Wind.fmu's model through the FmuModel interface (docs/ARCHITECTURE.md
//! §14): the components' analytic forms at the outputs, determinism across
//! runs and communication steps, the outputs on real hosts' time grids,
//! the FMU state round trip and the refusal of bad parameters.

use fmi_export::fmu_state::{decode, encode, Envelope};
use fmi_export::logging::MemoryLog;
use fmi_export::FmuModel;
use wind::{Wind, WindParameters, FT};

/// The model of `parameters` with the altitude input `altitude` [m].
fn model(parameters: WindParameters, altitude: f64) -> Wind {
    let mut m = Wind::new(parameters);
    m.set_altitude(altitude);
    m
}

/// `m` with its parameters changed by `change`.
fn with(mut m: Wind, change: impl FnOnce(&mut WindParameters)) -> Wind {
    change(m.parameters_mut());
    m
}

fn all_on_parameters() -> WindParameters {
    WindParameters {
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
        ..WindParameters::default()
    }
}

fn all_on() -> Wind {
    model(all_on_parameters(), 20.0)
}

/// Every component off (the defaults are light turbulence with its mean
/// wind).
fn calm() -> WindParameters {
    WindParameters {
        steady_wind: false,
        wind_shear: false,
        gust: false,
        turbulence: false,
        ..WindParameters::default()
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
        out.push(m.outputs().wind.map(f64::to_bits));
    }
    out
}

#[test]
fn the_same_seed_gives_bit_identical_wind_and_another_seed_another() {
    let a = fly(init(all_on()), 1e-3, 2000);
    let b = fly(init(all_on()), 1e-3, 2000);
    assert_eq!(a, b);
    let c = fly(init(with(all_on(), |p| p.seed = 2027)), 1e-3, 2000);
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
    let half = with(all_on(), |p| p.internal_step = 5e-4);
    let a = fly(init(half.clone()), 5e-4, 400);
    let b = fly(init(half), 5e-3, 40);
    for (k, x) in b.iter().enumerate() {
        assert_eq!(*x, a[10 * k + 9]);
    }
}

/// A host's time grid: the (communication point, step) pairs it sends.
type Grid = Vec<(f64, f64)>;

/// fmpy's: t_n = n·h, each step computed as t_(n+1) − t_n (steps that
/// differ from h by a few ulps).
fn fmpy_grid(h: f64, n: usize) -> Grid {
    (0..n)
        .map(|k| (k as f64 * h, (k + 1) as f64 * h - k as f64 * h))
        .collect()
}

/// OMSimulator's: t += h, and a last step to the stop time of what the sum
/// fell short (1.09e-13 s after 2000 steps of 1 ms).
fn omsimulator_grid(h: f64, stop: f64) -> Grid {
    let mut grid = Vec::new();
    let mut t = 0.0;
    while t < stop {
        let s = h.min(stop - t);
        grid.push((t, s));
        t += s;
    }
    grid
}

/// Steps a hair short of the internal step (0.9999999 ms), each followed by
/// its remainder to the next millisecond.
fn short_and_remainder_grid(n: usize) -> Grid {
    let mut grid = Vec::new();
    for k in 0..n {
        let t = k as f64 * 1e-3;
        grid.push((t, 0.9999999e-3));
        grid.push((t + 0.9999999e-3, (k + 1) as f64 * 1e-3 - (t + 0.9999999e-3)));
    }
    grid
}

/// 0.1 s steps, each the sum of ten 0.01 (0.09999999999999999).
fn summed_grid(n: usize) -> Grid {
    let h = (0..10).fold(0.0, |s, _| s + 0.01);
    assert_ne!(h, 0.1, "the sum is not 0.1: the case this grid is for");
    let mut t = 0.0;
    (0..n)
        .map(|_| {
            let p = (t, h);
            t += h;
            p
        })
        .collect()
}

/// Steps that are no multiple of the internal step at all.
fn irregular_grid(stop: f64) -> Grid {
    let steps = [1.5e-3, 3e-4, 2.7e-3, 1e-3, 4.1e-3, 7e-5];
    let mut grid = Vec::new();
    let mut t = 0.0;
    for k in 0.. {
        let s = steps[k % steps.len()];
        if t + s > stop {
            break;
        }
        grid.push((t, s));
        t += s;
    }
    grid
}

/// The communication points and the output bits after each step of `grid`.
fn fly_grid(mut m: Wind, grid: &Grid) -> Vec<(f64, [u64; 3], u64)> {
    let mut log = MemoryLog::default();
    grid.iter()
        .map(|&(t, h)| {
            m.do_step(t, h, &mut log).unwrap();
            (t + h, m.outputs().wind.map(f64::to_bits), m.steps())
        })
        .collect()
}

/// The invariant of docs/ARCHITECTURE.md §14.5: the outputs at a
/// communication point T are those of the clean 1 ms grid after k(T)
/// internal steps, bit for bit, whatever steps led to T — fmpy's, OMSimulator's
/// (its 1.09e-13 s last step), 0.9999999 ms steps with their remainders,
/// 0.1 s steps summed from 0.01, and steps that are no multiple of 1 ms.
/// k(T) is the nearest whole number of milliseconds for the grids that
/// mean to hit them (their error, a few ulps or the 1e-10 s the short steps
/// fall short, is inside `GRID_SLACK`), the whole milliseconds passed for
/// the irregular one.
#[test]
fn the_outputs_at_a_time_do_not_depend_on_how_the_host_chopped_the_time_before_it() {
    let clean = fly(init(all_on()), 1e-3, 2100);
    let at = |k: u64| {
        if k == 0 {
            init(all_on()).outputs().wind.map(f64::to_bits)
        } else {
            clean[k as usize - 1]
        }
    };
    let grids: [(&str, Grid); 5] = [
        ("fmpy", fmpy_grid(1e-3, 2000)),
        ("OMSimulator", omsimulator_grid(1e-3, 2.0)),
        ("0.9999999 ms + remainder", short_and_remainder_grid(2000)),
        ("0.1 s summed from 0.01", summed_grid(20)),
        ("irregular", irregular_grid(2.0)),
    ];
    for (name, grid) in &grids {
        let mut moved = 0;
        let mut last = None;
        for (t, bits, k) in fly_grid(init(all_on()), grid) {
            assert_eq!(k as f64, (t / 1e-3 + wind::GRID_SLACK).floor(), "{name}: t = {t} s");
            if *name != "irregular" {
                // a grid meant to hit whole milliseconds hits them: its
                // error (ulps; 1e-10 s for the short steps) is inside the slack
                assert_eq!(k as f64, (t / 1e-3).round(), "{name}: t = {t} s");
            }
            assert_eq!(bits, at(k), "{name}: at t = {t} s ({k} internal steps)");
            if last != Some(bits) {
                moved += 1;
            }
            last = Some(bits);
        }
        assert!(moved > 19, "{name}: the wind moved at only {moved} points");
    }
    // the OMSimulator grid's last step of 1.09e-13 s crosses no grid point
    let oms = omsimulator_grid(1e-3, 2.0);
    let (t, h) = *oms.last().unwrap();
    assert!(h < 2e-13 && t + h == 2.0, "{t} + {h}");
}

#[test]
fn a_step_shorter_than_the_internal_step_holds_the_outputs_and_carries_the_remainder() {
    let mut m = init(all_on());
    let mut log = MemoryLog::default();
    let at_start = *m.outputs();
    // 0.4 ms + 0.4 ms: no grid point crossed, the outputs hold, also for
    // another altitude (sampled only at grid points)
    m.do_step(0.0, 4e-4, &mut log).unwrap();
    m.set_altitude(35.0);
    m.do_step(4e-4, 4e-4, &mut log).unwrap();
    assert_eq!((m.steps(), *m.outputs()), (0, at_start));
    // the third 0.4 ms crosses 1 ms: one internal step, with the altitude
    // held over the step
    m.do_step(8e-4, 4e-4, &mut log).unwrap();
    assert_eq!(m.steps(), 1);
    let mut reference = init(all_on());
    reference.set_altitude(35.0);
    reference.do_step(0.0, 1e-3, &mut log).unwrap();
    assert_eq!(
        m.outputs(),
        reference.outputs(),
        "the same as one 1 ms step at that altitude"
    );
}

#[test]
fn only_a_step_that_would_hang_the_host_is_refused_and_it_changes_nothing() {
    let mut m = init(all_on());
    let before = m.clone();
    let mut log = MemoryLog::default();
    let e = m.do_step(0.0, 1e6, &mut log).unwrap_err();
    assert!(
        e.contains("communicationStepSize") && e.contains("internal_step") && e.contains("more than"),
        "{e}"
    );
    assert_eq!(m, before, "a refused step leaves the model as it was");
    // the largest step taken: 1e7 internal steps (10⁴ s at 1 ms)
    let coarse = with(all_on(), |p| p.internal_step = 1.0);
    let mut m = init(coarse);
    m.do_step(0.0, 1e7, &mut log).unwrap();
    assert_eq!(m.steps(), 10_000_000);
    // a host time a hair behind the FMU's never steps the grid back
    let mut m = init(all_on());
    m.do_step(0.0, 3e-3, &mut log).unwrap();
    let held = m.clone();
    m.do_step(3e-3 - 1e-12, 1e-13, &mut log).unwrap();
    assert_eq!(m, held);
}

/// A saved state in the middle of a remainder continues on the same grid:
/// 10.5 ms in, saved and restored, then stepped to 20 ms, is bit-identical
/// to the run that never stopped.
#[test]
fn an_fmu_state_saved_between_grid_points_continues_on_the_grid() {
    let mut log = MemoryLog::default();
    let mut m = init(all_on());
    m.do_step(0.0, 0.0105, &mut log).unwrap();
    assert_eq!(m.steps(), 10);
    let mut restored = Wind::instantiate(None, &mut log).unwrap();
    restored.restore_state(m.save_state()).unwrap();
    let a = fly_grid(m, &vec![(0.0105, 0.0045), (0.015, 0.005)]);
    let b = fly_grid(restored, &vec![(0.0105, 0.0045), (0.015, 0.005)]);
    assert_eq!(a, b);
    let clean = fly(init(all_on()), 1e-3, 20);
    assert_eq!(a[0].1, clean[14], "at 15 ms: 15 internal steps");
    assert_eq!(a[1].1, clean[19]);
}

#[test]
fn the_steady_wind_and_the_shear_are_the_analytic_forms() {
    let psi: f64 = 2.0; // from 114.6°: blowing to 294.6°
    let steady = WindParameters {
        steady_wind: true,
        wind_speed: 7.0,
        wind_direction: psi,
        ..calm()
    };
    let m = init(model(steady, 40.0));
    let want = [-7.0 * psi.cos(), -7.0 * psi.sin(), 0.0];
    for (got, want) in m.outputs().wind.iter().zip(want) {
        assert!((got - want).abs() < 1e-14, "{:?}", m.outputs().wind);
    }
    let z0 = 0.15 * FT;
    let sheared = init(with(m.clone(), |p| p.wind_shear = true));
    let u = 7.0 * (40.0 / z0).ln() / ((20.0 * FT) / z0).ln();
    assert!((sheared.outputs().mean_speed - u).abs() < 1e-12);
    assert!((sheared.outputs().wind[0] + u * psi.cos()).abs() < 1e-12);
    // below 3 ft (0.9144 m) the 3 ft speed, not a negative logarithm
    // (round-off only: the same formula at the bound)
    let mut low = sheared.clone();
    low.set_altitude(0.1);
    let low = init(low);
    let at_3_ft = 7.0 * ((3.0 * FT) / z0).ln() / ((20.0 * FT) / z0).ln();
    assert!((low.outputs().mean_speed - at_3_ft).abs() < 1e-12);
    assert!(low.outputs().mean_speed > 0.0);
}

#[test]
fn the_gust_at_the_outputs_is_the_one_minus_cosine() {
    // v_m 3 m/s, d_m 10 m, V 10 m/s, start 0.2 s: peak at 1.2 s, over at 2.2 s
    let gust = WindParameters {
        gust: true,
        gust_amplitude: 3.0,
        gust_length: 10.0,
        gust_start: 0.2,
        gust_direction: 0.0,
        gust_elevation: std::f64::consts::FRAC_PI_2, // a downdraft
        airspeed: 10.0,
        ..calm()
    };
    let mut m = init(model(gust, 50.0));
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
            (m.outputs().wind[2] - want).abs() < 1e-12,
            "t {t}: {} vs {want}",
            m.outputs().wind[2]
        );
        assert!(m.outputs().wind[0].abs() < 1e-15 && m.outputs().wind[1].abs() < 1e-15);
    }
}

#[test]
fn the_turbulence_intensities_are_the_low_altitude_scales_and_along_the_mean_wind() {
    let turbulence = WindParameters {
        turbulence: true,
        wind_direction: 0.0, // u along south
        ..calm()
    };
    let m = init(model(turbulence, 25.0));
    // MIL-F-8785C §3.7.3.4 at h = 25 m = 82.02 ft: L_w = h,
    // L_u = h/(0.177 + 0.000823 h)^1.2, σ_w = 0.1 W20,
    // σ_u = σ_w/(0.177 + 0.000823 h)^0.4 (h in ft); round-off only
    let h_ft = 25.0 / FT;
    let d = 0.177 + 0.000823 * h_ft;
    let sigma_w = 0.1 * m.parameters().turbulence_w20;
    let o = m.outputs();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    assert!(
        close(o.sigma_w, sigma_w) && close(o.sigma_u, sigma_w / d.powf(0.4)),
        "{o:?}"
    );
    assert!(
        close(o.length_w, 25.0) && close(o.length_u, h_ft / d.powf(1.2) * FT),
        "{o:?}"
    );
    // from north: u points south (−n), v to its right: west (−e)
    let [u, v, w] = o.turbulence;
    assert!((o.wind[0] + u).abs() < 1e-15 && (o.wind[1] + v).abs() < 1e-15);
    assert_eq!(o.wind[2], w);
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
    let saved: Wind = decode::<Wind>(&bytes).unwrap().model;
    let mut restored = Wind::instantiate(None, &mut log).unwrap();
    restored.restore_state(saved).unwrap();
    assert_eq!(restored, m);
    let a = fly(m, 1e-3, 500);
    let b = fly(restored, 1e-3, 500);
    assert_eq!(a, b, "the same future, bit for bit");
    // a state whose parameters are out of range is refused, naming the
    // variable (the corrupt generator and filter states: the model's unit
    // tests)
    let bad = with(init(all_on()), |p| p.turbulence_w20 = -1.0);
    let e = Wind::default().restore_state(bad).unwrap_err();
    assert!(e.contains("turbulence_w20"), "{e}");
}

#[test]
fn bad_parameters_fail_initialization_naming_the_variable() {
    let default = |change: fn(&mut WindParameters)| with(Wind::default(), change);
    let mut no_altitude = Wind::default();
    no_altitude.set_altitude(f64::NAN);
    for (m, name) in [
        (default(|p| p.turbulence_w20 = -2.0), "turbulence_w20"),
        (default(|p| p.internal_step = 0.0), "internal_step"),
        (default(|p| p.internal_step = -1e-3), "internal_step"),
        (default(|p| p.wind_speed = f64::NAN), "wind_speed"),
        (no_altitude, "altitude"),
        (default(|p| p.roughness_length = 0.95), "roughness_length"),
        (
            // a legal z0 just under a legal h_ref (3 ft): the profile explodes
            default(|p| {
                p.roughness_length = 0.9;
                p.reference_height = 3.0 * FT;
            }),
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
    let high = || {
        let turbulence = WindParameters {
            turbulence: true,
            ..WindParameters::default()
        };
        model(turbulence, 500.0)
    };
    let mut m = init(high());
    let mut log = MemoryLog::default();
    m.do_step(0.0, 1e-3, &mut log).unwrap();
    m.do_step(1e-3, 1e-3, &mut log).unwrap();
    assert_eq!(m.outputs().length_w, 1000.0 * FT, "the 1000 ft scales hold");
    assert!(
        log.warnings.is_empty(),
        "warned at initialization already: {:?}",
        log.warnings
    );
    let mut fresh = high();
    let mut log = MemoryLog::default();
    fresh.exit_initialization(0.0, &mut log).unwrap();
    fresh.do_step(0.0, 1e-3, &mut log).unwrap();
    assert_eq!(log.warnings.len(), 1, "{:?}", log.warnings);
    assert!(log.warnings[0].contains("1000 ft"));
}
