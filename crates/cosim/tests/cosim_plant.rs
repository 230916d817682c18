//! The co-simulation master on the packaged Quadrotor.fmu alone: results
//! that are known in closed form, so that the master's plumbing (start
//! values, input series, connections, the one-step delay of the Jacobi
//! scheme, recording) is checked against analysis, not against itself.

mod cosim_support;

use std::path::Path;

use cosim::{Endpoint, Fmu, InstantiateOptions, Recording, Scenario, Simulation, Slave, System, Value};
use cosim_support::{fmu_dir, quadrotor_fmu};

fn run(toml: &str) -> Recording {
    let scenario = Scenario::parse(toml, Path::new("<test>")).expect("a valid scenario");
    Simulation::new(&scenario, &fmu_dir())
        .expect("the scenario resolves")
        .run(|_, _| {})
        .expect("the run succeeds")
}

fn col(r: &Recording, name: &str) -> Vec<f64> {
    r.column(name).unwrap_or_else(|| panic!("no column {name}"))
}

/// Rotors stopped, ideal motors, no drag: the vehicle falls freely, and RK4
/// integrates the quadratic z(t) = z0 + g t²/2 exactly (a polynomial of
/// degree ≤ 4), so the master's result must equal it to round-off.
#[test]
fn free_fall_is_g_t_squared_over_two() {
    let rec = run(r#"
        name = "free-fall"
        duration = 2.0
        step = 0.001
        [[fmu]]
        instance = "plant"
        file = "Quadrotor.fmu"
        [fmu.start]
        z0 = -50.0
        rotor_model = 1
        motor_time_constant = 0.0
        drag_area_x = 0.0
        drag_area_y = 0.0
        drag_area_z = 0.0
        omega_cmd_1 = 0.0
        omega_cmd_2 = 0.0
        omega_cmd_3 = 0.0
        omega_cmd_4 = 0.0
        [output]
        variables = ["plant.z", "plant.w", "plant.v_d", "plant.x", "plant.phi", "plant.theta", "plant.acc_z"]
    "#);
    let g = 9.80665; // the plant's default `g` (modelDescription start value)
    assert_eq!(rec.time.len(), 2001, "t0 and every one of the 2000 steps");
    assert_eq!(rec.time[2000], 2.0);
    let (z, w, vd) = (col(&rec, "plant.z"), col(&rec, "plant.w"), col(&rec, "plant.v_d"));
    let mut worst: f64 = 0.0;
    for (k, &t) in rec.time.iter().enumerate() {
        let z_exact = -50.0 + 0.5 * g * t * t;
        // Round-off only: ~2000 steps × 4 stages of additions to |z| ≤ 70 m
        // at 1.1e-16 relative is ~1e-11 m; 1e-9 m leaves margin for the
        // quaternion's rotation of the velocity and still catches any wrong
        // step (one missing 1 ms step at 2 s is 0.02 m).
        assert!((z[k] - z_exact).abs() <= 1e-9, "t = {t}: z = {} vs {z_exact}", z[k]);
        assert!((w[k] - g * t).abs() <= 1e-10, "t = {t}: w = {} vs {}", w[k], g * t);
        assert_eq!(w[k], vd[k], "level attitude: body w is the NED down speed");
        worst = worst.max((z[k] - z_exact).abs());
    }
    println!("free fall: largest |z - (z0 + g t^2/2)| = {worst:e} m over 2 s");
    // nothing but gravity acts: no horizontal motion, no rotation, and an
    // accelerometer in free fall reads zero
    for name in ["plant.x", "plant.phi", "plant.theta", "plant.acc_z"] {
        assert!(col(&rec, name).iter().all(|&x| x == 0.0), "{name} stays exactly 0");
    }
}

/// The default inputs are the hover speed (docs/ARCHITECTURE.md §5): the vehicle stays.
#[test]
fn hover_on_the_default_inputs() {
    let rec = run(r#"
        name = "hover"
        duration = 10.0
        step = 0.001
        [[fmu]]
        instance = "plant"
        file = "Quadrotor.fmu"
        [fmu.start]
        z0 = -50.0
        [output]
        variables = ["plant.altitude", "plant.phi", "plant.theta", "plant.psi"]
    "#);
    let alt = col(&rec, "plant.altitude");
    assert_eq!(alt[0], 50.0, "z0 = -50 set in initialization mode");
    // the plant's own 10 s hover bound (tests/plant_physics.rs): trim to
    // better than 1 mm over 10 s
    assert!(
        alt.iter().all(|a| (a - 50.0).abs() <= 1e-3),
        "hover holds 50 m within 1 mm"
    );
    for name in ["plant.phi", "plant.theta", "plant.psi"] {
        // a symmetric hover has no moment: attitude stays at round-off level
        assert!(col(&rec, name).iter().all(|x| x.abs() <= 1e-9), "{name} level");
    }
}

/// The scenario runner sets a series input at t_k before every step: the
/// same calls made by hand through a Slave give bit-identical results.
#[test]
fn input_series_are_applied_at_the_start_of_each_step() {
    let rec = run(r#"
        name = "rotor-step"
        duration = 2.0
        step = 0.001
        [[fmu]]
        instance = "plant"
        file = "Quadrotor.fmu"
        [fmu.start]
        z0 = -50.0
        [[input]]
        variable = "plant.omega_cmd_1"
        points = [[0.0, 600.0], [1.0, 600.0], [1.5, 605.0]]
        [output]
        variables = ["plant.altitude", "plant.phi", "plant.theta", "plant.omega_1"]
    "#);
    let fmu = Fmu::load(quadrotor_fmu()).unwrap();
    let mut s = Slave::instantiate(&fmu, "by-hand", InstantiateOptions::default()).unwrap();
    s.initialize(0.0, Some(2.0), &[("z0".into(), Value::Real(-50.0))])
        .unwrap();
    let names = ["altitude", "phi", "theta", "omega_1"];
    for k in 0..2000u32 {
        let t = k as f64 * 0.001;
        let cmd = if t <= 1.0 {
            600.0
        } else {
            600.0 + 5.0 * ((t - 1.0) / 0.5).min(1.0)
        };
        s.set_real("omega_cmd_1", cmd).unwrap();
        s.do_step(t, 0.001).unwrap();
        for (j, n) in names.iter().enumerate() {
            let mine = s.get_real(n).unwrap();
            let master = rec.row(k as usize + 1)[j];
            // the series value is the same expression, except for the
            // interpolation's rounding: ≤ 1 ulp of 605 in the command
            assert!(
                (mine - master).abs() <= 1e-9 * mine.abs().max(1.0),
                "step {k}, {n}: by hand {mine} vs master {master}"
            );
        }
    }
    let last = rec.row(rec.time.len() - 1);
    assert!(
        last[1] < 0.0 && last[2] > 0.0,
        "a faster rotor 1 rolls left and pitches up (docs/ARCHITECTURE.md §1)"
    );
}

/// Two plant instances, A's rotor speeds wired to B's rotor commands in a
/// permuted order. With ideal motors B's rotor speed over a step is the
/// command it received at the step's start, i.e. A's rotor speed at t_k: so
/// B.omega_j(t_{k+1}) == A.omega_perm(j)(t_k) exactly (the Jacobi one-step
/// delay), while A's spin-up follows the motor lag in closed form.
#[test]
fn connections_wire_by_name_with_a_one_step_delay() {
    let rec = run(r#"
        name = "two-plants"
        duration = 0.5
        step = 0.001
        [[fmu]]
        instance = "a"
        file = "Quadrotor.fmu"
        [fmu.start]
        z0 = -50.0
        omega_cmd_2 = 605.0
        omega_cmd_3 = 610.0
        omega_cmd_4 = 615.0
        [[fmu]]
        instance = "b"
        file = "Quadrotor.fmu"
        [fmu.start]
        z0 = -80.0
        motor_time_constant = 0.0
        [connections]
        explicit = [
          { from = "a.omega_1", to = "b.omega_cmd_3" },
          { from = "a.omega_2", to = "b.omega_cmd_4" },
          { from = "a.omega_3", to = "b.omega_cmd_1" },
          { from = "a.omega_4", to = "b.omega_cmd_2" },
        ]
        # A's rotor 1 steps from 600 to 650 rad/s between t = 0.100 and 0.101
        [[input]]
        variable = "a.omega_cmd_1"
        points = [[0.0, 600.0], [0.1005, 600.0], [0.1005, 650.0]]
        [output]
        variables = ["a.omega_1", "a.omega_2", "a.omega_3", "a.omega_4",
                     "b.omega_1", "b.omega_2", "b.omega_3", "b.omega_4", "b.altitude"]
    "#);
    let a: Vec<Vec<f64>> = (1..=4).map(|i| col(&rec, &format!("a.omega_{i}"))).collect();
    let b: Vec<Vec<f64>> = (1..=4).map(|i| col(&rec, &format!("b.omega_{i}"))).collect();
    // b.omega_cmd_{1,2,3,4} <- a.omega_{3,4,1,2}
    let from = [2, 3, 0, 1];
    // initialization already carried A's rotor speeds at t0 into B's
    // commands, and B's rotors start at their commands
    for j in 0..4 {
        assert_eq!(b[j][0], a[from[j]][0], "t0: b.omega_{}", j + 1);
    }
    for k in 0..rec.time.len() - 1 {
        for j in 0..4 {
            assert_eq!(
                b[j][k + 1],
                a[from[j]][k],
                "step {k}: b.omega_{} vs a.omega_{}",
                j + 1,
                from[j] + 1
            );
        }
    }
    // A's rotor 1: first-order lag (the plant's default 0.03 s) from 600 to
    // 650 from t = 0.101. The plant integrates the rotor speed with RK4 at
    // h = 1 ms: the local error on a lag of amplitude A is A (h/τ)^5/120 per
    // step, and summed over the decay, k steps in, A k (h/τ)^5 e^(−kh/τ)/120,
    // largest at k = τ/h: A (h/τ)^4 /(120 e) = 1.9e-7 rad/s for A = 50. The
    // bound is 1.5 times that.
    let tau = 0.03;
    let h: f64 = 1e-3;
    let bound = 1.5 * 50.0 * (h / tau).powi(4) / (120.0 * std::f64::consts::E);
    for (k, &t) in rec.time.iter().enumerate() {
        let exact = if t <= 0.101 + 1e-12 {
            600.0
        } else {
            650.0 - 50.0 * (-(t - 0.101) / tau).exp()
        };
        assert!(
            (a[0][k] - exact).abs() <= bound,
            "t = {t}: a.omega_1 = {} vs {exact}",
            a[0][k]
        );
    }
    // the delay is real: during the spin-up B lags A by one step
    let k = 110;
    assert!(b[2][k] < a[0][k] && b[2][k] == a[0][k - 1]);
    // A's rotor 2 holds its start command, and B's rotor 4 has it from t0
    // on: the connections carry A's rotor speeds into B's commands during
    // initialization, and B's rotors start at their commanded speed
    assert!(a[1].iter().all(|&x| x == 605.0));
    assert!(b[3].iter().all(|&x| x == 605.0));
}

/// The system refuses what cannot be wired, naming both ends.
#[test]
fn system_connections_check_causality_and_drive_each_input_once() {
    let fmu = Fmu::load(quadrotor_fmu()).unwrap();
    let mut sys = System::new(0.0, 0.001).unwrap();
    for name in ["a", "b"] {
        sys.add(Slave::instantiate(&fmu, name, InstantiateOptions::default()).unwrap())
            .unwrap();
    }
    let e = |t: &str| Endpoint::parse(t).unwrap();
    let err = sys
        .connect(&e("a.altitude"), &e("b.rotor_model"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("a.altitude -> b.rotor_model") && err.contains("not an input"),
        "{err}"
    );
    let err = sys
        .connect(&e("a.omega_cmd_1"), &e("b.omega_cmd_1"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("a.omega_cmd_1 is not an output"), "{err}");
    sys.connect(&e("a.omega_1"), &e("b.omega_cmd_1")).unwrap();
    let err = sys
        .connect(&e("a.omega_2"), &e("b.omega_cmd_1"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("driven twice"), "{err}");
    let err = sys
        .connect(&e("a.nothing"), &e("b.omega_cmd_2"))
        .unwrap_err()
        .to_string();
    assert!(err.contains("'a' has no variable named 'nothing'"), "{err}");
    // plant → plant by name: the plant has no input named like one of its
    // outputs, so nothing is connected
    assert!(sys.connect_by_name("a", "b").unwrap().is_empty());
    let err = sys.add(Slave::instantiate(&fmu, "a", InstantiateOptions::default()).unwrap());
    assert!(err.unwrap_err().to_string().contains("two instances"));
}

/// With `warnings` (what the master's scenarios use) the FMU's warnings
/// reach the log with loggingOn off, and nothing else does: a rotor
/// commanded past the motor limit is said once; without it, FMI 2.0 has the
/// FMU keep it to itself.
#[test]
fn warnings_reach_the_master_without_debug_logging() {
    let fmu = Fmu::load(quadrotor_fmu()).unwrap();
    for warnings in [true, false] {
        let mut s = Slave::instantiate(
            &fmu,
            "saturated",
            InstantiateOptions {
                warnings,
                ..InstantiateOptions::default()
            },
        )
        .unwrap();
        s.initialize(0.0, None, &[("z0".into(), Value::Real(-50.0))]).unwrap();
        s.set_real("omega_cmd_2", 1300.0).unwrap();
        for k in 0..20 {
            s.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        let log = s.log();
        let said: Vec<_> = log.iter().filter(|m| m.message.contains("motor limit")).collect();
        if warnings {
            assert_eq!(said.len(), 1, "{log:?}");
            assert!(
                said[0].status == 1 && said[0].category == "logStatusWarning" && said[0].message.contains("rotor 2")
            );
            assert!(log.iter().all(|m| m.status >= 1), "only warnings, no events: {log:?}");
        } else {
            assert!(log.is_empty(), "{log:?}");
        }
    }
}

/// Integer, Boolean and String variables go through their own FMI calls
/// and come back as set; with loggingOn the FMU's event messages reach the
/// master's log, formatted.
#[test]
fn typed_values_round_trip_and_logging_on_reaches_the_log() {
    let fmu = Fmu::load(quadrotor_fmu()).unwrap();
    let mut s = Slave::instantiate(
        &fmu,
        "typed",
        InstantiateOptions {
            logging_on: true,
            ..InstantiateOptions::default()
        },
    )
    .unwrap();
    let events = s.log();
    assert!(
        events
            .iter()
            .any(|m| m.status == 0 && m.message.contains("instantiated Quadrotor (GUID")),
        "the FMU's instantiation event, through the variadic logger: {events:?}"
    );
    s.setup_experiment(0.0, None, None).unwrap();
    s.enter_initialization_mode().unwrap();
    for (name, value) in [
        ("rotor_model", Value::Integer(1)),
        ("six_component_loads", Value::Boolean(true)),
        ("loadmap_file", Value::String("maps/ü 15x4.json".into())),
        ("mass", Value::Real(6.25)),
    ] {
        s.set(name, &value).unwrap();
        assert_eq!(s.get(name).unwrap(), value, "{name}");
    }
    assert_eq!(s.phase(), cosim::Phase::Initializing);
}

/// Gauss-Seidel goes slave by slave in the file's order: with `a` first, `b`
/// receives `a`'s rotor speeds of the end of the same step (no delay); with
/// `b` first, the values of the start of the step (the Jacobi delay).
#[test]
fn gauss_seidel_follows_the_order_of_the_instances() {
    let a = r#"
        [[fmu]]
        instance = "a"
        file = "Quadrotor.fmu"
        [fmu.start]
        z0 = -50.0
        [[input]]
        variable = "a.omega_cmd_1"
        points = [[0.0, 600.0], [0.1005, 600.0], [0.1005, 650.0]]
    "#;
    let b = r#"
        [[fmu]]
        instance = "b"
        file = "Quadrotor.fmu"
        [fmu.start]
        z0 = -80.0
        motor_time_constant = 0.0
    "#;
    let tail = r#"
        [connections]
        explicit = [{ from = "a.omega_1", to = "b.omega_cmd_1" }]
        [output]
        variables = ["a.omega_1", "b.omega_1"]
    "#;
    let head = "name = \"gs\"\nduration = 0.3\nstep = 0.001\nalgorithm = \"gauss-seidel\"\n";
    for (first, second, delay) in [(a, b, 0usize), (b, a, 1usize)] {
        let rec = run(&format!("{head}{first}{second}{tail}"));
        let (oa, ob) = (col(&rec, "a.omega_1"), col(&rec, "b.omega_1"));
        assert!(oa[150] > 640.0, "a spins up after 0.1005 s");
        for k in 1..rec.time.len() {
            assert_eq!(ob[k], oa[k - delay], "step {k}, delay {delay}");
        }
    }
}
