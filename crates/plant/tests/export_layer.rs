//! The FMI export layer through its C-side functions, with the plant as the
//! model: state machine, misuse, logging, resources, stepping, FMU states.

mod common;

use std::os::raw::c_void;

use common::{cstr, Fmu};
use fmi_export::fmi2::ffi;
use fmi_export::fmi2::types::{fmi2Status, FMI2_LAST_SUCCESSFUL_TIME, FMI2_MODEL_EXCHANGE};
use fmi_export::FmuModel;
use quadrotor_plant::Quadrotor;

type F = Fmu<Quadrotor>;
use fmi2Status::{fmi2Discard, fmi2Error, fmi2OK};

fn guid() -> String {
    Quadrotor::interface().guid.clone()
}

#[test]
fn version_and_platform() {
    assert_eq!(ffi::VERSION.to_str().unwrap(), "2.0");
    assert_eq!(ffi::TYPES_PLATFORM.to_str().unwrap(), "default");
}

#[test]
fn instantiate_rejects_bad_arguments_with_a_message() {
    let (f, log) = F::try_new("", &guid(), None, false);
    assert!(f.is_none());
    assert!(log[0].message.contains("fmi2Instantiate") && log[0].message.contains("instanceName is empty"));
    let (f, log) = F::try_new("a", "{00000000-0000-0000-0000-000000000000}", None, false);
    assert!(f.is_none());
    assert!(
        log[0].message.contains("fmuGUID") && log[0].message.contains("does not match"),
        "{:?}",
        log
    );
    let (f, log) = F::try_new("a", &guid(), Some("file:///no/such/dir/resources"), false);
    assert!(f.is_none());
    assert!(log[0].message.contains("not a directory"));
    let (f, log) = F::try_new("a", &guid(), Some("http://example.org/r"), false);
    assert!(f.is_none());
    assert!(log[0].message.contains("not a file: URI"));
    // Model Exchange is refused.
    let logv = std::sync::Mutex::new(Vec::new());
    let cb = common::callbacks(&logv);
    let (n, g) = (cstr("me"), cstr(&guid()));
    let c = unsafe {
        ffi::instantiate::<Quadrotor>(n.as_ptr(), FMI2_MODEL_EXCHANGE, g.as_ptr(), std::ptr::null(), &cb, 0, 0)
    };
    assert!(c.is_null());
    assert!(logv.lock().unwrap()[0].message.contains("Co-Simulation only"));
    // NULL callbacks: NULL, no crash.
    let c =
        unsafe { ffi::instantiate::<Quadrotor>(n.as_ptr(), 1, g.as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0) };
    assert!(c.is_null());
}

#[test]
fn a_null_logger_is_tolerated() {
    let (n, g) = (cstr("quiet"), cstr(&guid()));
    let cb = fmi_export::fmi2::types::fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let c = unsafe { ffi::instantiate::<Quadrotor>(n.as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 1) };
    assert!(!c.is_null());
    unsafe {
        // An error with no logger: still just fmi2Error.
        assert_eq!(ffi::do_step::<Quadrotor>(c, 0.0, 0.01, 1), fmi2Error);
        ffi::free_instance::<Quadrotor>(c);
    }
}

#[test]
fn resource_locations_as_real_tools_pass_them() {
    let base = std::env::temp_dir().join(format!("qfmu test ünï {}", std::process::id()));
    let res = base.join("with space").join("resources");
    std::fs::create_dir_all(&res).unwrap();
    // Instantiation reads the load map from the resources: put one there.
    let map = rotor_aero::DEFAULT_LOADMAP_BINARY;
    std::fs::copy(common::resources_dir().join(map), res.join(map)).unwrap();
    let plain = res.to_str().unwrap().to_owned();
    let escaped = plain.replace(' ', "%20").replace('ü', "%C3%BC");
    for uri in [
        format!("file://{plain}"),
        format!("file:{plain}"),
        format!("file://{escaped}"),
        format!("file:///{}", escaped.trim_start_matches('/')).replacen("file:///", "file:////", 1),
        format!("file://localhost{escaped}"),
    ] {
        let (f, log) = F::try_new("r", &guid(), Some(&uri), false);
        assert!(f.is_some(), "{uri}: {log:?}");
    }
    std::fs::remove_dir_all(&base).unwrap();
}

#[test]
fn null_component_and_null_arrays() {
    unsafe {
        assert_eq!(ffi::do_step::<Quadrotor>(std::ptr::null_mut(), 0.0, 0.01, 1), fmi2Error);
        assert_eq!(
            ffi::get_real::<Quadrotor>(std::ptr::null_mut(), std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2Error
        );
        ffi::free_instance::<Quadrotor>(std::ptr::null_mut());
    }
    let f = F::new();
    f.init(0.0);
    let mut v = 0.0;
    let s = unsafe { ffi::get_real::<Quadrotor>(f.c, std::ptr::null(), 2, &mut v) };
    assert_eq!(s, fmi2Error);
    assert!(
        f.last_error().contains("fmi2GetReal") && f.last_error().contains("vr[] is NULL"),
        "{}",
        f.last_error()
    );
    // Zero-length calls with NULL arrays are fine (after Reset: Error state left).
    unsafe { ffi::reset::<Quadrotor>(f.c) };
    f.init(0.0);
    assert_eq!(
        unsafe { ffi::get_real::<Quadrotor>(f.c, std::ptr::null(), 0, std::ptr::null_mut()) },
        fmi2OK
    );
}

#[test]
fn misuse_names_the_function_the_variable_and_the_fault() {
    let f = F::new();
    f.init(0.0);
    // Unknown value reference.
    let vr = 9999u32;
    let mut v = 0.0;
    assert_eq!(unsafe { ffi::get_real::<Quadrotor>(f.c, &vr, 1, &mut v) }, fmi2Error);
    assert!(
        f.last_error().contains("fmi2GetReal: unknown value reference 9999"),
        "{}",
        f.last_error()
    );
    unsafe { ffi::reset::<Quadrotor>(f.c) };
    f.init(0.0);
    // Wrong type.
    let vr = F::vr("rotor_model");
    assert_eq!(unsafe { ffi::get_real::<Quadrotor>(f.c, &vr, 1, &mut v) }, fmi2Error);
    assert!(
        f.last_error()
            .contains("'rotor_model' (vr 213) is an Integer, not a Real"),
        "{}",
        f.last_error()
    );
    unsafe { ffi::reset::<Quadrotor>(f.c) };
    f.init(0.0);
    // Setting an output.
    assert_eq!(f.set_real("altitude", 3.0), fmi2Error);
    assert!(
        f.last_error()
            .contains("fmi2SetReal: cannot set 'altitude' (vr 103): it is an output"),
        "{}",
        f.last_error()
    );
    unsafe { ffi::reset::<Quadrotor>(f.c) };
    f.init(0.0);
    // A fixed parameter after initialization.
    assert_eq!(f.set_real("mass", 3.0), fmi2Error);
    assert!(
        f.last_error().contains("'mass' (vr 200): it is a fixed parameter"),
        "{}",
        f.last_error()
    );
}

#[test]
fn nan_input_is_refused_and_nothing_changes() {
    let f = F::new();
    f.init(0.0);
    let vrs = [F::vr("omega_cmd_1"), F::vr("omega_cmd_2")];
    let vals = [650.0, f64::NAN];
    assert_eq!(
        unsafe { ffi::set_real::<Quadrotor>(f.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        fmi2Error
    );
    assert!(
        f.last_error().contains("'omega_cmd_2' (vr 2): value NaN is not finite"),
        "{}",
        f.last_error()
    );
    // The whole call was refused: omega_cmd_1 kept its value.
    assert_eq!(f.get_real("omega_cmd_1"), 600.0);
}

#[test]
fn range_checked_parameters() {
    let f = F::new();
    assert_eq!(f.set_real("mass", -1.0), fmi2Error);
    assert!(
        f.last_error()
            .contains("'mass' (vr 200): value -1 is below the minimum 0"),
        "{}",
        f.last_error()
    );
    let f = F::new();
    let vr = F::vr("rotor_model");
    assert_eq!(unsafe { ffi::set_integer::<Quadrotor>(f.c, &vr, 1, &7) }, fmi2Error);
    assert!(f.last_error().contains("rotor_model"));
    let f = F::new();
    // Inconsistent parameters are caught at initialization, by name.
    for (n, v) in [("Ixx", 0.01), ("Iyy", 0.01), ("Izz", 0.5)] {
        assert_eq!(f.set_real(n, v), fmi2OK);
    }
    unsafe {
        assert_eq!(ffi::setup_experiment::<Quadrotor>(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(ffi::enter_initialization_mode::<Quadrotor>(f.c), fmi2Error);
    }
    assert!(f.last_error().contains("not physical"), "{}", f.last_error());
}

#[test]
fn do_step_checks_time_step_and_stop_time() {
    let f = F::new();
    unsafe {
        assert_eq!(ffi::setup_experiment::<Quadrotor>(f.c, 0, 0.0, 0.0, 1, 0.02), fmi2OK);
        assert_eq!(ffi::enter_initialization_mode::<Quadrotor>(f.c), fmi2OK);
        assert_eq!(ffi::exit_initialization_mode::<Quadrotor>(f.c), fmi2OK);
    }
    // What importers pass for 0.01 after one step.
    assert_eq!(f.step(0.0, 0.01), fmi2OK);
    assert_eq!(f.step(0.01f64.next_down(), 0.01), fmi2OK);
    let mut t = 0.0;
    assert_eq!(
        unsafe { ffi::get_real_status::<Quadrotor>(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
        fmi2OK
    );
    assert!((t - 0.02).abs() < 1e-15);
    assert_eq!(f.step(0.02, 0.01), fmi2Error);
    assert!(f.last_error().contains("past the stop time"), "{}", f.last_error());

    for (t, h, needle) in [
        (0.0, 0.0, "must be a finite positive"),
        (0.0, -0.1, "must be a finite positive"),
        (0.5, 0.01, "differs from the FMU's time"),
    ] {
        let f = F::new();
        f.init(0.0);
        assert_eq!(f.step(t, h), fmi2Error);
        assert!(
            f.last_error().contains("fmi2DoStep") && f.last_error().contains(needle),
            "{}",
            f.last_error()
        );
    }
}

#[test]
fn errors_move_to_the_error_state_and_reset_recovers() {
    let f = F::new();
    f.init(0.0);
    assert_eq!(f.step(0.0, -1.0), fmi2Error);
    // In Error, DoStep is illegal; Get still works (debugging), Reset recovers.
    assert_eq!(f.step(0.0, 0.01), fmi2Error);
    assert!(
        f.last_error().contains("illegal call in state Error"),
        "{}",
        f.last_error()
    );
    assert!(f.get_real("altitude").is_finite());
    assert_eq!(unsafe { ffi::reset::<Quadrotor>(f.c) }, fmi2OK);
    f.init(0.0);
    assert_eq!(f.step(0.0, 0.01), fmi2OK);
}

#[test]
fn state_machine_is_enforced_in_every_reachable_state() {
    // (state name, how to get there)
    type Setup = fn(&F);
    let setups: [(&str, Setup); 5] = [
        ("Instantiated", |_| {}),
        ("InitializationMode", |f| unsafe {
            ffi::enter_initialization_mode::<Quadrotor>(f.c);
        }),
        ("StepComplete", |f| f.init(0.0)),
        ("Terminated", |f| {
            f.init(0.0);
            unsafe { ffi::terminate::<Quadrotor>(f.c) };
        }),
        ("Error", |f| {
            f.init(0.0);
            f.step(0.0, -1.0);
        }),
    ];
    use fmi_export::fmi2::state_machine::{Function, MachineState};
    let states = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::Terminated,
        MachineState::Error,
    ];
    // Each call is made with valid arguments, so an fmi2Error means the state machine refused it.
    type Call = fn(&F) -> fmi2Status;
    let calls: [(Function, &str, Call); 14] = [
        (Function::SetupExperiment, "fmi2SetupExperiment", |f| unsafe {
            ffi::setup_experiment::<Quadrotor>(f.c, 0, 0.0, 0.0, 0, 0.0)
        }),
        (
            Function::EnterInitializationMode,
            "fmi2EnterInitializationMode",
            |f| unsafe { ffi::enter_initialization_mode::<Quadrotor>(f.c) },
        ),
        (
            Function::ExitInitializationMode,
            "fmi2ExitInitializationMode",
            |f| unsafe { ffi::exit_initialization_mode::<Quadrotor>(f.c) },
        ),
        (Function::Terminate, "fmi2Terminate", |f| unsafe {
            ffi::terminate::<Quadrotor>(f.c)
        }),
        (Function::Reset, "fmi2Reset", |f| unsafe {
            ffi::reset::<Quadrotor>(f.c)
        }),
        (Function::GetValues, "fmi2GetReal", |f| {
            let vr = F::vr("altitude");
            let mut v = 0.0;
            unsafe { ffi::get_real::<Quadrotor>(f.c, &vr, 1, &mut v) }
        }),
        (Function::SetValues, "fmi2SetReal", |f| f.set_real("wind_n", 1.0)),
        (Function::GetFMUstate, "fmi2GetFMUstate", |f| unsafe {
            let mut s: *mut c_void = std::ptr::null_mut();
            let r = ffi::get_fmu_state::<Quadrotor>(f.c, &mut s);
            if !s.is_null() {
                ffi::free_fmu_state::<Quadrotor>(f.c, &mut s);
            }
            r
        }),
        (Function::DoStep, "fmi2DoStep", |f| f.step(0.0, 0.001)),
        (
            Function::GetDirectionalDerivative,
            "fmi2GetDirectionalDerivative",
            |f| unsafe { ffi::get_directional_derivative::<Quadrotor>(f.c) },
        ),
        (Function::CancelStep, "fmi2CancelStep", |f| unsafe {
            ffi::cancel_step::<Quadrotor>(f.c)
        }),
        (Function::GetStatus, "fmi2GetRealStatus", |f| unsafe {
            let mut t = 0.0;
            ffi::get_real_status::<Quadrotor>(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t)
        }),
        (Function::SetDebugLogging, "fmi2SetDebugLogging", |f| unsafe {
            ffi::set_debug_logging::<Quadrotor>(f.c, 1, 0, std::ptr::null())
        }),
        (Function::ModelExchangeOnly, "fmi2SetTime", |f| unsafe {
            ffi::model_exchange_only::<Quadrotor>(f.c, "fmi2SetTime")
        }),
    ];
    for ((state_name, setup), state) in setups.iter().zip(states) {
        for (function, name, call) in &calls {
            let f = F::new();
            setup(&f);
            f.clear_log();
            let status = call(&f);
            let refused = f
                .messages()
                .iter()
                .any(|e| e.message.contains("illegal call") || e.message.contains("Co-Simulation only"));
            if function.allowed_in(state) {
                assert!(!refused, "{name} in {state_name} was refused: {:?}", f.messages());
            } else {
                assert_eq!(status, fmi2Error, "{name} in {state_name}");
                assert!(refused, "{name} in {state_name}: {:?}", f.messages());
                assert!(f.last_error().starts_with(name), "{}", f.last_error());
            }
        }
    }
}

#[test]
fn unsupported_functions_fail_with_a_reason() {
    let f = F::new();
    f.init(0.0);
    assert_eq!(unsafe { ffi::get_directional_derivative::<Quadrotor>(f.c) }, fmi2Error);
    assert!(f.last_error().contains("providesDirectionalDerivative = false"));
    let f = F::new();
    f.init(0.0);
    let mut s = fmi2OK;
    assert_eq!(unsafe { ffi::get_status::<Quadrotor>(f.c, 0, &mut s) }, fmi2Discard);
    let mut b = 1;
    assert_eq!(unsafe { ffi::get_boolean_status::<Quadrotor>(f.c, 3, &mut b) }, fmi2OK);
    assert_eq!(b, 0);
}

#[test]
fn logging_passes_the_message_as_an_argument_and_honours_categories() {
    let (f, _) = F::try_new("log", &guid(), Some(&common::resources_uri()), true);
    let f = f.unwrap();
    f.init(0.0);
    let msgs = f.messages();
    assert!(msgs
        .iter()
        .any(|e| e.category == "logEvents" && e.message.contains("initialized")));
    assert!(msgs.iter().all(|e| e.format == "%s"));
    // Switch events off: no more event messages, errors still come.
    let cat = cstr("logEvents");
    let cats = [cat.as_ptr()];
    assert_eq!(
        unsafe { ffi::set_debug_logging::<Quadrotor>(f.c, 0, 1, cats.as_ptr()) },
        fmi2OK
    );
    f.clear_log();
    unsafe { ffi::terminate::<Quadrotor>(f.c) };
    assert!(f.messages().is_empty(), "{:?}", f.messages());
    // A '%' in a message is harmless: it is data, not a format.
    let bad = cstr("no%such%n");
    let cats = [bad.as_ptr()];
    assert_eq!(
        unsafe { ffi::set_debug_logging::<Quadrotor>(f.c, 1, 1, cats.as_ptr()) },
        fmi2Status::fmi2Warning
    );
    assert!(f.messages().iter().any(|e| e.message.contains("no%such%n")));
}

#[test]
fn fmu_state_round_trip_is_bit_exact_and_serialization_checks_its_input() {
    let f = F::new();
    f.init(0.0);
    f.set_real("omega_cmd_1", 640.0);
    for k in 0..100 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), fmi2OK);
    }
    let mut s: *mut c_void = std::ptr::null_mut();
    assert_eq!(unsafe { ffi::get_fmu_state::<Quadrotor>(f.c, &mut s) }, fmi2OK);
    let run = |f: &F| -> Vec<u64> {
        let mut out = Vec::new();
        for k in 100..300 {
            assert_eq!(f.step(k as f64 * 1e-3, 1e-3), fmi2OK);
            out.extend(f.get_all_reals().iter().map(|x| x.to_bits()));
        }
        out
    };
    let first = run(&f);
    assert_eq!(unsafe { ffi::set_fmu_state::<Quadrotor>(f.c, s) }, fmi2OK);
    assert_eq!(run(&f), first, "SetFMUstate then rerun is bit-identical");

    // Serialize, deserialize into a second instance, rerun.
    let mut size = 0usize;
    assert_eq!(
        unsafe { ffi::serialized_fmu_state_size::<Quadrotor>(f.c, s, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0i8; size];
    assert_eq!(
        unsafe { ffi::serialize_fmu_state::<Quadrotor>(f.c, s, bytes.as_mut_ptr(), size) },
        fmi2OK
    );
    let g = F::new();
    let mut s2: *mut c_void = std::ptr::null_mut();
    assert_eq!(
        unsafe { ffi::deserialize_fmu_state::<Quadrotor>(g.c, bytes.as_ptr(), size, &mut s2) },
        fmi2OK
    );
    assert_eq!(unsafe { ffi::set_fmu_state::<Quadrotor>(g.c, s2) }, fmi2OK);
    assert_eq!(run(&g), first, "a deserialized state continues bit-identically");

    // Wrong size, truncated bytes, foreign GUID: refused with a reason.
    assert_eq!(
        unsafe { ffi::serialize_fmu_state::<Quadrotor>(f.c, s, bytes.as_mut_ptr(), size - 1) },
        fmi2Error
    );
    assert!(f.last_error().contains("serialized state has"));
    let h = F::new();
    let mut s3: *mut c_void = std::ptr::null_mut();
    assert_eq!(
        unsafe { ffi::deserialize_fmu_state::<Quadrotor>(h.c, bytes.as_ptr(), size / 2, &mut s3) },
        fmi2Error
    );
    assert!(h.last_error().contains("truncated"), "{}", h.last_error());
    // One flipped bit anywhere in the payload: the checksum refuses it.
    let mut corrupt = bytes.clone();
    corrupt[size - 9] ^= 0x1;
    let h = F::new();
    assert_eq!(
        unsafe { ffi::deserialize_fmu_state::<Quadrotor>(h.c, corrupt.as_ptr(), size, &mut s3) },
        fmi2Error
    );
    assert!(h.last_error().contains("checksum"), "{}", h.last_error());
    // Well-formed states (valid checksums) that must still be refused: one of
    // another FMU, and one whose loadmap_file points outside the resources
    // (a state buffer is input from outside, like fmi2SetString).
    let raw: Vec<u8> = bytes.iter().map(|&b| b as u8).collect();
    let decoded: fmi_export::fmu_state::Envelope<Quadrotor> = fmi_export::fmu_state::decode(&raw).unwrap();
    let refused = |e: fmi_export::fmu_state::Envelope<Quadrotor>, what: &str| {
        let b = fmi_export::fmu_state::encode(&e).unwrap();
        let h = F::new();
        let mut s4: *mut c_void = std::ptr::null_mut();
        assert_eq!(
            unsafe { ffi::deserialize_fmu_state::<Quadrotor>(h.c, b.as_ptr() as *const i8, b.len(), &mut s4) },
            fmi2Error,
            "{what} accepted"
        );
        h.last_error()
    };
    let mut foreign = decoded.clone();
    foreign.guid = "{00000000-0000-0000-0000-000000000000}".into();
    assert!(refused(foreign, "a foreign GUID").contains("GUID"));
    for path in ["/etc/passwd", "../../loadmap.json", ""] {
        let mut outside = decoded.clone();
        outside.model.parameters_mut().loadmap_file = path.into();
        let e = refused(outside, path);
        assert!(
            e.contains("loadmap_file") && e.contains("inside the FMU's resources"),
            "{e}"
        );
    }
    let mut bad_time = decoded.clone();
    bad_time.time = f64::NAN;
    assert!(refused(bad_time, "a NaN time").contains("time"));
    unsafe {
        assert_eq!(ffi::free_fmu_state::<Quadrotor>(f.c, &mut s), fmi2OK);
        assert!(s.is_null());
        assert_eq!(ffi::free_fmu_state::<Quadrotor>(g.c, &mut s2), fmi2OK);
    }
}

#[test]
fn reset_returns_to_the_instantiated_values_bit_identically() {
    let f = F::new();
    let fresh: Vec<u64> = {
        unsafe { ffi::enter_initialization_mode::<Quadrotor>(f.c) };
        f.get_all_reals().iter().map(|x| x.to_bits()).collect()
    };
    unsafe { ffi::reset::<Quadrotor>(f.c) };
    let run = |f: &F| -> Vec<u64> {
        f.set_real("z0", -10.0);
        f.init(0.0);
        f.set_real("omega_cmd_3", 620.0);
        let mut out = Vec::new();
        for k in 0..200 {
            f.step(k as f64 * 1e-3, 1e-3);
            out.extend(f.get_all_reals().iter().map(|x| x.to_bits()));
        }
        out
    };
    let a = run(&f);
    unsafe { ffi::reset::<Quadrotor>(f.c) };
    unsafe { ffi::enter_initialization_mode::<Quadrotor>(f.c) };
    let after_reset: Vec<u64> = f.get_all_reals().iter().map(|x| x.to_bits()).collect();
    assert_eq!(after_reset, fresh, "Reset restores every start value");
    unsafe { ffi::reset::<Quadrotor>(f.c) };
    assert_eq!(run(&f), a);
}

#[test]
fn two_instances_are_independent() {
    let solo = |cmd: f64| -> Vec<u64> {
        let f = F::new();
        f.init(0.0);
        f.set_real("omega_cmd_2", cmd);
        (0..100)
            .flat_map(|k| {
                f.step(k as f64 * 1e-3, 1e-3);
                f.get_all_reals().into_iter().map(f64::to_bits).collect::<Vec<_>>()
            })
            .collect()
    };
    let (ra, rb) = (solo(610.0), solo(580.0));
    let (a, b) = (F::new(), F::new());
    a.init(0.0);
    b.init(0.0);
    a.set_real("omega_cmd_2", 610.0);
    b.set_real("omega_cmd_2", 580.0);
    let (mut xa, mut xb) = (Vec::new(), Vec::new());
    for k in 0..100 {
        a.step(k as f64 * 1e-3, 1e-3);
        b.step(k as f64 * 1e-3, 1e-3);
        xa.extend(a.get_all_reals().into_iter().map(f64::to_bits));
        xb.extend(b.get_all_reals().into_iter().map(f64::to_bits));
    }
    assert_eq!(xa, ra);
    assert_eq!(xb, rb);
    assert_ne!(ra, rb);
}

#[test]
fn strings_get_and_set() {
    let f = F::new();
    let vr = F::vr("loadmap_file");
    let v = cstr("maps/other.json");
    let p = [v.as_ptr()];
    assert_eq!(unsafe { ffi::set_string::<Quadrotor>(f.c, &vr, 1, p.as_ptr()) }, fmi2OK);
    let bad = cstr("../escape.json");
    let p = [bad.as_ptr()];
    assert_eq!(
        unsafe { ffi::set_string::<Quadrotor>(f.c, &vr, 1, p.as_ptr()) },
        fmi2Error
    );
    assert!(f.last_error().contains("loadmap_file"));
    unsafe { ffi::reset::<Quadrotor>(f.c) };
    unsafe { ffi::enter_initialization_mode::<Quadrotor>(f.c) };
    let mut out: *const std::os::raw::c_char = std::ptr::null();
    assert_eq!(unsafe { ffi::get_string::<Quadrotor>(f.c, &vr, 1, &mut out) }, fmi2OK);
    assert_eq!(
        unsafe { std::ffi::CStr::from_ptr(out) }.to_str().unwrap(),
        "loadmap_15x4.bin"
    );
}
