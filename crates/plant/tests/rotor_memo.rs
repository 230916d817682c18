//! The rotor-load memo of `fmi2DoStep` (docs/ARCHITECTURE.md §8 step 8)
//! changes no bit. A plant stepped through `FmuModel::do_step`, which takes
//! the first RK4 stage's rotor loads from the previous step's outputs when
//! their arguments and the memo's key (the rotor-load inputs and the map)
//! are the same, against the same plant stepped by hand with `integrate`
//! and `outputs`, which compute every evaluation.
//!
//! **How a parameter changes.** Every parameter of the plant is fixed: an
//! importer sets it only before fmi2ExitInitializationMode, on a fresh
//! instance or after fmi2Reset (which goes back to the instantiated model,
//! its memo empty), or restores a whole FMU state (whose model, memo and
//! key come together). A Rust user of the library may change any parameter
//! between two steps ([`Quadrotor::parameters_mut`], the table's setters),
//! which is also what a tunable parameter would do: there the memo's entry
//! was made at exactly the state where the next step starts, the strictest
//! case. So every parameter of the table is tested both ways: changed
//! between steps (the next step must be the memo-free one, and the memo
//! must be dropped exactly when the change reaches the rotor loads), and
//! changed after fmi2Reset and re-initialized through the C API (the flight
//! must be a fresh instance's with the new value from the start).

mod common;

use std::collections::BTreeSet;

use fmi_export::fmi2::ffi;
use fmi_export::fmi2::types::fmi2Status::fmi2OK;
use fmi_export::logging::MemoryLog;
use fmi_export::variables::{Access, Causality, Variable};
use fmi_export::FmuModel;
use quadrotor_plant::{Quadrotor, RotorModelKind, SurfaceModel};

/// Every number of the state and the outputs, as bits.
fn bits(x: &Quadrotor) -> Vec<u64> {
    let b = &x.state().body;
    let o = x.last_outputs();
    b.position
        .iter()
        .chain(b.velocity.iter())
        .chain(b.attitude.coords.iter())
        .chain(b.rates.iter())
        .chain(x.state().omega.iter())
        .chain(o.euler.iter())
        .chain(o.velocity_ned.iter())
        .chain(o.thrust.iter())
        .chain(o.torque.iter())
        .chain(o.specific_force.iter())
        .chain([o.inclination, o.contact_force].iter())
        .map(|v| v.to_bits())
        .collect()
}

/// One step of `b` computed without the memo: every evaluation made.
fn step_by_hand(b: &mut Quadrotor, h: f64) {
    let (x, _) = b.integrate(h).unwrap();
    let (out, _) = b.outputs(&x).unwrap();
    b.commit(x, out);
}

/// Step `a` through do_step and `b` by hand for `n` steps, varying the
/// inputs; returns the memo's hits.
fn fly_both(a: &mut Quadrotor, b: &mut Quadrotor, n: usize) -> u64 {
    let h = 1e-3;
    let mut log = MemoryLog::default();
    let hover = a.state().omega[0];
    for k in 0..n {
        let s = (k as f64 * 0.01).sin();
        let cmd = [hover + 20.0 * s, hover - 15.0 * s, hover + 10.0 * s, hover - 5.0 * s];
        let gust = (k / 50) as f64 * 0.1;
        for p in [&mut *a, &mut *b] {
            p.inputs_mut().omega_cmd = cmd;
            p.inputs_mut().wind_ned = [gust, -0.5 * gust, 0.2];
        }
        a.do_step(k as f64 * h, h, &mut log).unwrap();
        step_by_hand(b, h);
        assert_eq!(bits(a), bits(b), "step {k}: the memo changed a bit");
    }
    a.rotor_memo_hits()
}

#[test]
fn the_rotor_load_memo_changes_no_bit_and_is_used() {
    for model in [RotorModelKind::Quadratic, RotorModelKind::LoadMap] {
        let mut a = Quadrotor::with_aero(common::default_aero());
        a.parameters_mut().rotors.rotor_model = model;
        a.parameters_mut().initial.position = [0.0, 0.0, -50.0];
        // a motor lag: the rotor speeds are states, so the first stage of a
        // step is at the outputs' rotor speeds (with an ideal motor they
        // are the new commands and the memo never hits)
        assert!(a.parameters().vehicle.motor_time_constant > 0.0);
        a.initialize().unwrap();
        let mut b = a.clone();
        let n = 1000;
        let hits = fly_both(&mut a, &mut b, n);
        // every step but the first, whose preceding evaluation was at
        // initialization (outside do_step), and those whose wind changed
        // (every 50th): 1000 − 1 − 19
        assert_eq!(hits, (n - 1 - (n - 1) / 50) as u64, "{model:?}: memo hits");
    }
}

/// A plant where every input of the rotor loads shapes them: moving and
/// turning in a wind (the inflow, the arm), 0.5 m over the ground with the
/// multirotor model, a ceiling 0.7 m above, a table whose four edges cut
/// rotor disks (rotors 1 and 4 are at x = +0.21 m, rotors 1 and 2 at
/// y = +0.21 m, radius 0.19 m), the gear on but not touching; stepped until
/// the memo is used.
fn busy_plant(model: RotorModelKind) -> Quadrotor {
    let mut q = Quadrotor::with_aero(common::default_aero());
    let p = q.parameters_mut();
    p.rotors.rotor_model = model;
    let s = &mut p.rotors.surroundings;
    s.model = SurfaceModel::Multirotor;
    s.ceiling_present = true;
    s.ceiling_altitude = 1.2;
    s.table_altitude = 0.1;
    s.table_x = [0.1, 0.3];
    s.table_y = [-0.3, 0.2];
    p.gear.enabled = true;
    p.initial.position = [0.0, 0.0, -0.5];
    p.initial.velocity = [1.0, -0.5, 0.2];
    p.initial.rates = [0.2, -0.1, 0.3];
    q.inputs_mut().wind_ned = [2.0, 1.0, 0.3];
    q.initialize().unwrap();
    let mut log = MemoryLog::default();
    for k in 0..5 {
        q.do_step(k as f64 * 1e-3, 1e-3, &mut log).unwrap();
    }
    assert_eq!(q.rotor_memo_hits(), 4, "the memo is used from the second step on");
    q
}

/// Set the parameter `v` of `m` to another value its setter accepts: a
/// Real moved by 1 % (at least 10⁻³ of its unit), a switch flipped, an
/// Integer code to a neighbouring one, the load-map file to the JSON form
/// of the same map.
fn change(v: &Variable<Quadrotor>, m: &mut Quadrotor) {
    match v.access {
        Access::Real {
            get, set: Some(set), ..
        } => {
            // up by 1 %, or down where that leaves the row's range
            let x = get(m);
            let d = 0.01 * x.abs().max(0.1);
            let y = if v.max.is_some_and(|max| x + d > max) {
                x - d
            } else {
                x + d
            };
            set(m, y).unwrap()
        }
        Access::Boolean { get, set: Some(set) } => {
            let x = get(m);
            set(m, !x).unwrap()
        }
        Access::Integer { get, set: Some(set) } => {
            // rotor_model 1 <-> 2, surface_effects 0 or 2 -> 1
            let x = get(m);
            set(m, if x == 1 { 2 } else { 1 }).unwrap()
        }
        Access::String { set: Some(set), .. } => set(m, rotor_aero::DEFAULT_LOADMAP_FILE).unwrap(),
        _ => panic!("{} cannot be set", v.name),
    }
}

fn parameters() -> impl Iterator<Item = &'static Variable<Quadrotor>> {
    Quadrotor::interface()
        .table
        .all()
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
}

/// Every parameter of the table, changed between two steps of a plant
/// whose memo holds the evaluation the next step starts with: the next
/// do_step gives the bits of a step that computes every evaluation. The
/// memo is dropped on that step exactly when the change reaches the rotor
/// loads' inputs, and kept (and used) otherwise; and every parameter that
/// is a rotor-load input changes the step in one of the two rotor models
/// (so a stale memo would have shown).
#[test]
fn every_parameter_changed_between_steps_never_meets_a_stale_memo() {
    let h = 1e-3;
    let mut log = MemoryLog::default();
    let (mut rotor_inputs, mut reached) = (BTreeSet::new(), BTreeSet::new());
    for model in [RotorModelKind::Quadratic, RotorModelKind::LoadMap] {
        let base = busy_plant(model);
        let mut unchanged = base.clone();
        unchanged.do_step(5.0 * h, h, &mut log).unwrap();
        assert_eq!(unchanged.rotor_memo_hits(), base.rotor_memo_hits() + 1);
        for v in parameters() {
            let mut a = base.clone();
            change(v, &mut a);
            let is_rotor_input = a.parameters().rotors != base.parameters().rotors;
            let mut b = a.clone();
            a.do_step(5.0 * h, h, &mut log).unwrap();
            step_by_hand(&mut b, h);
            assert_eq!(bits(&a), bits(&b), "{model:?}, {} changed: a stale rotor load", v.name);
            let kept = a.rotor_memo_hits() - base.rotor_memo_hits();
            assert_eq!(
                kept,
                u64::from(!is_rotor_input),
                "{model:?}, {} changed: the memo is dropped iff a rotor-load input changed",
                v.name
            );
            if is_rotor_input {
                rotor_inputs.insert(v.name);
                if bits(&a) != bits(&unchanged) {
                    reached.insert(v.name);
                }
            }
        }
    }
    assert_eq!(reached, rotor_inputs, "a rotor-load input that changed no step");
    // the rotor loads read the geometry, the air, the rotor model, the
    // surfaces; not the mass, the gear or the internal step
    for name in [
        "arm_length",
        "layout",
        "rotor_height",
        "spin_mirrored",
        "rho",
        "rotor_model",
        "ceiling_k2",
    ] {
        assert!(rotor_inputs.contains(name), "{name} {rotor_inputs:?}");
    }
    for name in ["mass", "gear_radius", "max_step", "loadmap_file"] {
        assert!(!rotor_inputs.contains(name), "{name} {rotor_inputs:?}");
    }
}

/// A plant instance through the C API, with the default map.
struct Instance(common::Fmu<Quadrotor>);

impl Instance {
    fn new() -> Instance {
        Instance(common::Fmu::new())
    }

    /// Set parameter `v` to its changed value, through the fmi2Set* of its
    /// type.
    fn set_changed(&self, v: &Variable<Quadrotor>) {
        let mut m = Quadrotor::default();
        change(v, &mut m);
        let c = self.0.c;
        let s = unsafe {
            match v.access {
                Access::Real { get, .. } => ffi::set_real::<Quadrotor>(c, &v.vr, 1, &get(&m)),
                Access::Boolean { get, .. } => ffi::set_boolean::<Quadrotor>(c, &v.vr, 1, &i32::from(get(&m))),
                Access::Integer { get, .. } => ffi::set_integer::<Quadrotor>(c, &v.vr, 1, &get(&m)),
                Access::String { get, .. } => {
                    let s = common::cstr(get(&m));
                    ffi::set_string::<Quadrotor>(c, &v.vr, 1, &s.as_ptr())
                }
                _ => unreachable!(),
            }
        };
        assert_eq!(s, fmi2OK, "set {}: {}", v.name, self.0.last_error());
    }

    /// Initialize and take `n` steps of 1 ms; every Real as bits.
    fn fly(&self, n: usize) -> Vec<u64> {
        self.0.init(0.0);
        for k in 0..n {
            assert_eq!(self.0.step(k as f64 * 1e-3, 1e-3), fmi2OK, "{}", self.0.last_error());
        }
        self.0.get_all_reals().iter().map(|x| x.to_bits()).collect()
    }
}

/// Every parameter of the table the way FMI changes a fixed one: an
/// instance that flew is reset (fmi2Reset), given the new value and
/// initialized again; its flight is the one of a fresh instance that had
/// the new value from the start, bit for bit (nothing of the first flight,
/// its memo included, survives).
#[test]
fn every_parameter_set_after_a_reset_flies_as_a_fresh_instance() {
    let reused = Instance::new();
    reused.fly(3);
    for v in parameters() {
        assert_eq!(unsafe { ffi::reset::<Quadrotor>(reused.0.c) }, fmi2OK);
        reused.set_changed(v);
        let again = reused.fly(3);
        let fresh = Instance::new();
        fresh.set_changed(v);
        assert_eq!(again, fresh.fly(3), "{} set after fmi2Reset", v.name);
    }
}
