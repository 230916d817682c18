//! Regression tests for the reproducers of the hardening work ("hardened against
//! anything a host or a file throws at them"), each named after its finding,
//! through the C-side functions of the export layer as an importer calls
//! them. Each used to abort the host, hang it, or hand out a non-finite value
//! with fmi2OK; each must now be refused with fmi2Error and a message that
//! names the variable or the cause, leaving the instance usable.

mod common;

use std::os::raw::c_void;

use common::{cstr, resources_dir, Fmu};
use fmi_export::fmi2::ffi;
use fmi_export::fmi2::types::fmi2Status::{self, fmi2Error, fmi2OK};
use fmi_export::fmu_state::{decode, encode, Envelope};
use quadrotor_plant::Quadrotor;

type F = Fmu<Quadrotor>;

fn set_string(f: &F, name: &str, value: &str) -> fmi2Status {
    let vr = F::vr(name);
    let v = cstr(value);
    let p = [v.as_ptr()];
    unsafe { ffi::set_string::<Quadrotor>(f.c, &vr, 1, p.as_ptr()) }
}

fn set_integer(f: &F, name: &str, value: i32) -> fmi2Status {
    let vr = F::vr(name);
    unsafe { ffi::set_integer::<Quadrotor>(f.c, &vr, 1, &value) }
}

fn enter_initialization(f: &F) {
    unsafe {
        assert_eq!(ffi::setup_experiment::<Quadrotor>(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(ffi::enter_initialization_mode::<Quadrotor>(f.c), fmi2OK);
    }
}

/// A load map whose metadata asks for 10¹⁵ radial stations (the
/// blade-element model is rebuilt from it for `rotor_model` 3): an
/// allocation sized from the file used to abort the process at
/// fmi2ExitInitializationMode. The sizes are bounded before anything is
/// allocated.
#[test]
fn huge_station_count_in_a_load_map_is_refused_not_an_abort() {
    let mut map = common::default_map().clone();
    map.radial_stations = 1_000_000_000_000_000;
    let name = "huge_stations.json";
    std::fs::write(resources_dir().join(name), map.to_json()).unwrap();
    let f = F::new();
    assert_eq!(set_string(&f, "loadmap_file", name), fmi2OK);
    // refused when the map is loaded: entering initialization mode (where
    // the initial outputs are computed) or at the latest leaving it
    let status = unsafe {
        assert_eq!(ffi::setup_experiment::<Quadrotor>(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        match ffi::enter_initialization_mode::<Quadrotor>(f.c) {
            fmi2OK => ffi::exit_initialization_mode::<Quadrotor>(f.c),
            refused => refused,
        }
    };
    assert_eq!(status, fmi2Error);
    let e = f.last_error();
    assert!(e.contains(name) && e.contains("radial") && e.contains("exceeds"), "{e}");
}

/// fmi2DoStep with h = 10⁶ s used to run 10⁹ RK4 sub-steps (a hang): the
/// step is refused, saying why and what to do, and a normal step follows.
#[test]
fn a_huge_communication_step_is_refused_not_a_hang() {
    let f = F::new();
    f.init(0.0);
    assert_eq!(f.step(0.0, 1e6), fmi2Error);
    let e = f.last_error();
    assert!(e.contains("sub-steps") && e.contains("max_step"), "{e}");
    // the step was refused before anything changed; Reset recovers the
    // instance from the Error state
    unsafe { ffi::reset::<Quadrotor>(f.c) };
    f.init(0.0);
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
}

/// `max_step = 1e-300` used to be accepted, after which every 1 ms step
/// never returned: the parameter has a range.
#[test]
fn a_vanishing_max_step_is_refused_at_set_time() {
    let f = F::new();
    assert_eq!(f.set_real("max_step", 1e-300), fmi2Error);
    let e = f.last_error();
    assert!(e.contains("max_step") && e.contains("below the minimum"), "{e}");
    // fmi2Error puts the instance in the Error state; Reset recovers it
    unsafe { ffi::reset::<Quadrotor>(f.c) };
    // a tiny motor time constant would shrink the internal step the same
    // way: the step is refused with the reason instead of hanging
    assert_eq!(f.set_real("motor_time_constant", 1e-300), fmi2OK);
    f.init(0.0);
    assert_eq!(f.step(0.0, 1e-3), fmi2Error);
    assert!(f.last_error().contains("motor_time_constant"), "{}", f.last_error());
}

/// `wind_e = -1e300` before initialization made `acc_z` NaN in
/// initialization mode; `wind_n = 1e300` in initialization mode did the same
/// for `acc_x…z`. The wind has the model's speed envelope as its range.
#[test]
fn an_absurd_wind_is_refused_where_it_is_set() {
    let f = F::new();
    assert_eq!(f.set_real("wind_e", -1e300), fmi2Error);
    assert!(f.last_error().contains("wind_e"), "{}", f.last_error());
    // fmi2Error puts the instance in the Error state; Reset recovers it
    unsafe { ffi::reset::<Quadrotor>(f.c) };
    enter_initialization(&f);
    assert_eq!(f.set_real("wind_n", 1e300), fmi2Error);
    assert!(f.last_error().contains("wind_n"), "{}", f.last_error());
    for name in ["acc_x", "acc_y", "acc_z"] {
        assert!(f.get_real(name).is_finite(), "{name}");
    }
}

/// `rotor_model = 1` with `k_thrust = 1.8e308` (or `rho = 1.8e308`: parsed as
/// +inf by a C host, or f64::MAX ≈ 1.7977e308 when written finite) made
/// `thrust_1…4` infinite; `mass = 5e-324` made `acc_z` −∞. Finite but
/// absurd parameters are refused at set time, naming the range.
#[test]
fn parameters_that_would_overflow_are_refused_at_set_time() {
    let f = F::new();
    for (name, value) in [("k_thrust", 1.7e308), ("rho", 1.7e308), ("mass", 5e-324)] {
        assert_eq!(set_integer(&f, "rotor_model", 1), fmi2OK);
        assert_eq!(f.set_real(name, value), fmi2Error, "{name} = {value}");
        let e = f.last_error();
        assert!(
            e.contains(name) && (e.contains("maximum") || e.contains("minimum")),
            "{e}"
        );
        // fmi2Error puts the instance in the Error state; Reset recovers it
        unsafe { ffi::reset::<Quadrotor>(f.c) };
    }
    assert_eq!(set_integer(&f, "rotor_model", 1), fmi2OK);
    f.init(0.0);
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
    for i in 1..=4 {
        assert!(f.get_real(&format!("thrust_{i}")).is_finite());
    }
}

fn serialized(f: &F) -> Vec<u8> {
    let mut s: *mut c_void = std::ptr::null_mut();
    let mut size = 0usize;
    unsafe {
        assert_eq!(ffi::get_fmu_state::<Quadrotor>(f.c, &mut s), fmi2OK);
        assert_eq!(ffi::serialized_fmu_state_size::<Quadrotor>(f.c, s, &mut size), fmi2OK);
        let mut bytes = vec![0i8; size];
        assert_eq!(
            ffi::serialize_fmu_state::<Quadrotor>(f.c, s, bytes.as_mut_ptr(), size),
            fmi2OK
        );
        assert_eq!(ffi::free_fmu_state::<Quadrotor>(f.c, &mut s), fmi2OK);
        bytes.into_iter().map(|b| b as u8).collect()
    }
}

fn deserialize(bytes: &[u8]) -> (fmi2Status, String) {
    let g = F::new();
    let mut s: *mut c_void = std::ptr::null_mut();
    let status =
        unsafe { ffi::deserialize_fmu_state::<Quadrotor>(g.c, bytes.as_ptr() as *const i8, bytes.len(), &mut s) };
    (status, g.last_error())
}

/// A serialized state whose `loadmap_file` was patched to an absolute path
/// used to deserialize, and the FMU read that file: the restore goes
/// through the same check as fmi2SetString.
#[test]
fn a_state_cannot_point_the_load_map_outside_the_resources() {
    let f = F::new();
    f.init(0.0);
    let mut e: Envelope<Quadrotor> = decode(&serialized(&f)).unwrap();
    e.model.parameters_mut().loadmap_file = "/etc/hostname".into();
    let (status, message) = deserialize(&encode(&e).unwrap());
    assert_eq!(status, fmi2Error);
    assert!(message.contains("loadmap_file"), "{message}");
}

/// Serialize, change one 8-byte word to NaN or to the largest double,
/// deserialize and set it: every call used to return fmi2OK and the next
/// fmi2GetReal handed out NaN. The checksum refuses the damaged buffer; a
/// re-checksummed one with a NaN state is refused by the value checks; and
/// no getter returns a non-finite value with fmi2OK in any case.
#[test]
fn a_corrupted_state_is_refused() {
    let f = F::new();
    f.init(0.0);
    for k in 0..10 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), fmi2OK);
    }
    let bytes = serialized(&f);
    let header = 20;
    for word in [f64::NAN, f64::MAX] {
        for at in (header..bytes.len() - 8).step_by(8) {
            let mut b = bytes.clone();
            b[at..at + 8].copy_from_slice(&word.to_bits().to_le_bytes());
            if b == bytes {
                continue;
            }
            let (status, message) = deserialize(&b);
            assert_eq!(status, fmi2Error, "word {word} at byte {at}");
            assert!(message.contains("checksum"), "{message}");
        }
    }
    let mut e: Envelope<Quadrotor> = decode(&bytes).unwrap();
    let (mut x, out) = (*e.model.state(), *e.model.last_outputs());
    x.body.velocity.x = f64::NAN;
    e.model.commit(x, out);
    let (status, message) = deserialize(&encode(&e).unwrap());
    assert_eq!(status, fmi2Error);
    assert!(
        message.contains("out of its range") || message.contains("finite"),
        "{message}"
    );
    let mut e: Envelope<Quadrotor> = decode(&bytes).unwrap();
    e.model.parameters_mut().vehicle.mass = f64::MAX;
    let (status, message) = deserialize(&encode(&e).unwrap());
    assert_eq!(status, fmi2Error);
    assert!(message.contains("mass"), "{message}");
}
