//! The FMI export layer through its C-side functions, with a toy model
//! (`Toy`: y integrates gain·u): instantiation and its arguments, the state
//! machine, misuse and its messages, NULL pointers, logging, and stepping on
//! the time grids real hosts send (docs/ARCHITECTURE.md §5.4). What needs
//! the plant (its resources, its parameters' consistency, its FMU state,
//! instances of it side by side) is tested in `crates/plant/tests/`.

mod common;

use std::os::raw::c_void;
use std::path::Path;
use std::sync::OnceLock;

use common::{cstr, Fmu};
use fmi_export::fmi2::ffi;
use fmi_export::fmi2::types::{fmi2Status, FMI2_LAST_SUCCESSFUL_TIME, FMI2_MODEL_EXCHANGE};
use fmi_export::logging::ModelLog;
use fmi_export::variables::{row, Causality, Variability};
use fmi_export::{FmuModel, Interface};
use serde::{Deserialize, Serialize};

use fmi2Status::{fmi2Discard, fmi2Error, fmi2OK};

/// A model with one of each kind of variable the export layer serves:
/// inputs `u` and `u2` (m), the output `y` = ∫ gain·u dt (m) and `calls`
/// (the model's fmi2DoStep calls), a fixed Real parameter `gain` ≥ 0 and a
/// fixed Integer parameter `code` in 1..=3.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Toy {
    u: f64,
    u2: f64,
    gain: f64,
    code: i32,
    y: f64,
    calls: f64,
}

impl Default for Toy {
    fn default() -> Self {
        Toy {
            u: 0.5,
            u2: 0.0,
            gain: 1.0,
            code: 1,
            y: 0.0,
            calls: 0.0,
        }
    }
}

impl FmuModel for Toy {
    const MODEL_IDENTIFIER: &'static str = "Toy";
    const DESCRIPTION: &'static str = "test model";
    fn interface() -> &'static Interface<Self> {
        static CELL: OnceLock<Interface<Toy>> = OnceLock::new();
        CELL.get_or_init(|| {
            let v = vec![
                row::input(
                    "u",
                    1,
                    "m",
                    "input",
                    |m: &Toy| m.u,
                    |m: &mut Toy, x| {
                        m.u = x;
                        Ok(())
                    },
                ),
                row::input(
                    "u2",
                    2,
                    "m",
                    "second input",
                    |m: &Toy| m.u2,
                    |m: &mut Toy, x| {
                        m.u2 = x;
                        Ok(())
                    },
                ),
                row::output(
                    "y",
                    100,
                    "m",
                    "integral of gain·u",
                    |m: &Toy| m.y,
                    fmi_export::variables::Dependencies::NONE,
                ),
                row::real(
                    "calls",
                    101,
                    Causality::Output,
                    Variability::Discrete,
                    "m",
                    "the model's fmi2DoStep calls",
                    |m: &Toy| m.calls,
                    None,
                ),
                row::parameter(
                    "gain",
                    200,
                    Variability::Fixed,
                    "m",
                    (Some(0.0), None),
                    "gain",
                    |m: &Toy| m.gain,
                    |m: &mut Toy, x| {
                        m.gain = x;
                        Ok(())
                    },
                ),
                row::integer_parameter(
                    "code",
                    213,
                    Variability::Fixed,
                    (Some(1.0), Some(3.0)),
                    "a code",
                    |m: &Toy| m.code,
                    |m: &mut Toy, x| {
                        m.code = x;
                        Ok(())
                    },
                ),
            ];
            common::test_interface(v, &Toy::default())
        })
    }
    fn instantiate(_: Option<&Path>, _: &mut dyn ModelLog) -> Result<Self, String> {
        Ok(Toy::default())
    }
    fn exit_initialization(&mut self, _: f64, _: &mut dyn ModelLog) -> Result<(), String> {
        self.y = 0.0;
        self.calls = 0.0;
        Ok(())
    }
    fn do_step(&mut self, _: f64, h: f64, _: &mut dyn ModelLog) -> Result<(), String> {
        assert!(h > 0.0, "the export layer passes only h > 0 (got {h})");
        self.y += self.gain * self.u * h;
        self.calls += 1.0;
        Ok(())
    }
    type State = Toy;
    fn save_state(&self) -> Toy {
        self.clone()
    }
    fn restore_state(&mut self, saved: Toy) -> Result<(), String> {
        *self = saved;
        Ok(())
    }
}

type F = Fmu<Toy>;

fn guid() -> String {
    Toy::interface().guid.clone()
}

fn last_successful_time(f: &F) -> f64 {
    let mut t = f64::NAN;
    assert_eq!(
        unsafe { ffi::get_real_status::<Toy>(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) },
        fmi2OK
    );
    t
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
    let c =
        unsafe { ffi::instantiate::<Toy>(n.as_ptr(), FMI2_MODEL_EXCHANGE, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(c.is_null());
    assert!(logv.lock().unwrap()[0].message.contains("Co-Simulation only"));
    // NULL callbacks: NULL, no crash.
    let c = unsafe { ffi::instantiate::<Toy>(n.as_ptr(), 1, g.as_ptr(), std::ptr::null(), std::ptr::null(), 0, 0) };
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
    let c = unsafe { ffi::instantiate::<Toy>(n.as_ptr(), 1, g.as_ptr(), std::ptr::null(), &cb, 0, 1) };
    assert!(!c.is_null());
    unsafe {
        // An error with no logger: still just fmi2Error.
        assert_eq!(ffi::do_step::<Toy>(c, 0.0, 0.01, 1), fmi2Error);
        ffi::free_instance::<Toy>(c);
    }
}

#[test]
fn null_component_and_null_arrays() {
    unsafe {
        assert_eq!(ffi::do_step::<Toy>(std::ptr::null_mut(), 0.0, 0.01, 1), fmi2Error);
        assert_eq!(
            ffi::get_real::<Toy>(std::ptr::null_mut(), std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2Error
        );
        ffi::free_instance::<Toy>(std::ptr::null_mut());
    }
    let f = F::new();
    f.init(0.0);
    let mut v = 0.0;
    let s = unsafe { ffi::get_real::<Toy>(f.c, std::ptr::null(), 2, &mut v) };
    assert_eq!(s, fmi2Error);
    assert!(
        f.last_error().contains("fmi2GetReal") && f.last_error().contains("vr[] is NULL"),
        "{}",
        f.last_error()
    );
    // Zero-length calls with NULL arrays are fine (after Reset: Error state left).
    unsafe { ffi::reset::<Toy>(f.c) };
    f.init(0.0);
    assert_eq!(
        unsafe { ffi::get_real::<Toy>(f.c, std::ptr::null(), 0, std::ptr::null_mut()) },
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
    assert_eq!(unsafe { ffi::get_real::<Toy>(f.c, &vr, 1, &mut v) }, fmi2Error);
    assert!(
        f.last_error().contains("fmi2GetReal: unknown value reference 9999"),
        "{}",
        f.last_error()
    );
    unsafe { ffi::reset::<Toy>(f.c) };
    f.init(0.0);
    // Wrong type.
    let vr = F::vr("code");
    assert_eq!(unsafe { ffi::get_real::<Toy>(f.c, &vr, 1, &mut v) }, fmi2Error);
    assert!(
        f.last_error().contains("'code' (vr 213) is an Integer, not a Real"),
        "{}",
        f.last_error()
    );
    unsafe { ffi::reset::<Toy>(f.c) };
    f.init(0.0);
    // Setting an output.
    assert_eq!(f.set_real("y", 3.0), fmi2Error);
    assert!(
        f.last_error()
            .contains("fmi2SetReal: cannot set 'y' (vr 100): it is an output"),
        "{}",
        f.last_error()
    );
    unsafe { ffi::reset::<Toy>(f.c) };
    f.init(0.0);
    // A fixed parameter after initialization.
    assert_eq!(f.set_real("gain", 3.0), fmi2Error);
    assert!(
        f.last_error().contains("'gain' (vr 200): it is a fixed parameter"),
        "{}",
        f.last_error()
    );
}

#[test]
fn nan_input_is_refused_and_nothing_changes() {
    let f = F::new();
    f.init(0.0);
    let vrs = [F::vr("u"), F::vr("u2")];
    let vals = [650.0, f64::NAN];
    assert_eq!(
        unsafe { ffi::set_real::<Toy>(f.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        fmi2Error
    );
    assert!(
        f.last_error().contains("'u2' (vr 2): value NaN is not finite"),
        "{}",
        f.last_error()
    );
    // The whole call was refused: u kept its value.
    assert_eq!(f.get_real("u"), 0.5);
}

#[test]
fn range_checked_parameters() {
    let f = F::new();
    assert_eq!(f.set_real("gain", -1.0), fmi2Error);
    assert!(
        f.last_error()
            .contains("'gain' (vr 200): value -1 is below the minimum 0"),
        "{}",
        f.last_error()
    );
    let f = F::new();
    let vr = F::vr("code");
    assert_eq!(unsafe { ffi::set_integer::<Toy>(f.c, &vr, 1, &7) }, fmi2Error);
    assert!(f.last_error().contains("code"));
}

#[test]
fn do_step_checks_time_step_and_stop_time() {
    let f = F::new();
    unsafe {
        assert_eq!(ffi::setup_experiment::<Toy>(f.c, 0, 0.0, 0.0, 1, 0.02), fmi2OK);
        assert_eq!(ffi::enter_initialization_mode::<Toy>(f.c), fmi2OK);
        assert_eq!(ffi::exit_initialization_mode::<Toy>(f.c), fmi2OK);
    }
    // What importers pass for 0.01 after one step.
    assert_eq!(f.step(0.0, 0.01), fmi2OK);
    assert_eq!(f.step(0.01f64.next_down(), 0.01), fmi2OK);
    assert!((last_successful_time(&f) - 0.02).abs() < 1e-15);
    assert_eq!(f.step(0.02, 0.01), fmi2Error);
    assert!(f.last_error().contains("past the stop time"), "{}", f.last_error());

    for (t, h, needle) in [
        (0.0, -0.1, "must be a finite number >= 0"),
        (0.0, -f64::MIN_POSITIVE, "must be a finite number >= 0"),
        (0.0, f64::NAN, "must be a finite number >= 0"),
        (0.0, f64::INFINITY, "must be a finite number >= 0"),
        (0.5, 0.01, "differs from the FMU's time"),
        (0.5, 0.0, "differs from the FMU's time"),
    ] {
        let f = F::new();
        f.init(0.0);
        assert_eq!(f.step(t, h), fmi2Error, "t = {t}, h = {h}");
        assert!(
            f.last_error().contains("fmi2DoStep") && f.last_error().contains(needle),
            "{}",
            f.last_error()
        );
    }
}

/// A step of 0 (which some masters send to exchange values at one instant)
/// is answered fmi2OK by the export layer without calling the model (no
/// model declares direct feedthrough: its outputs at t follow from its
/// state): the time, the outputs and the state machine are as before, an
/// input set before it acts in the next step, and the stop time does not
/// refuse it.
#[test]
fn a_step_of_zero_changes_nothing_and_the_next_step_goes_on() {
    let f = F::new();
    unsafe {
        assert_eq!(ffi::setup_experiment::<Toy>(f.c, 0, 0.0, 0.0, 1, 0.02), fmi2OK);
        assert_eq!(ffi::enter_initialization_mode::<Toy>(f.c), fmi2OK);
        assert_eq!(ffi::exit_initialization_mode::<Toy>(f.c), fmi2OK);
    }
    assert_eq!(f.step(0.0, 0.0), fmi2OK, "{}", f.last_error());
    assert_eq!(
        (f.get_real("calls"), f.get_real("y"), last_successful_time(&f)),
        (0.0, 0.0, 0.0)
    );
    assert_eq!(f.step(0.0, 0.01), fmi2OK);
    let outputs = |f: &F| [f.get_real("y"), f.get_real("calls")];
    let after = outputs(&f);
    assert_eq!(f.set_real("u", 2.0), fmi2OK);
    assert_eq!(f.step(0.01, -0.0), fmi2OK, "a negative zero is a zero");
    assert_eq!(f.step(0.01, 0.0), fmi2OK);
    assert_eq!(outputs(&f), after, "the outputs at t = 0.01 s are as they were");
    assert_eq!(last_successful_time(&f), 0.01);
    assert_eq!(f.step(0.01, 0.01), fmi2OK, "{}", f.last_error());
    assert_eq!(f.get_real("calls"), 2.0);
    assert_eq!(f.get_real("y"), 0.5 * 0.01 + 2.0 * 0.01, "u = 2 acted from 0.01 s on");
    // at the stop time: a zero step is still a step within the experiment
    assert_eq!(f.step(0.02, 0.0), fmi2OK);
    assert_eq!(f.step(0.02, 1e-3), fmi2Error);
}

/// The communication points and steps of real masters reach the model as
/// they are: fmpy's (t_n = n·h, steps t_(n+1) − t_n), OMSimulator's
/// (t += h, then a last step of 1.09e-13 s to the stop time), 0.1 s steps
/// each the sum of ten 0.01; every call is fmi2OK, the model sees every
/// positive step, and y = Σ gain·u·h equals u·T to the rounding of the sum
/// (relative 1e-12: 2001 additions of ulp-sized errors).
#[test]
fn the_time_grids_of_real_masters_are_accepted() {
    let stop = 2.0;
    let fmpy: Vec<(f64, f64)> = (0..2000)
        .map(|n| (n as f64 * 1e-3, (n + 1) as f64 * 1e-3 - n as f64 * 1e-3))
        .collect();
    let mut omsimulator = Vec::new();
    let mut t = 0.0;
    while t < stop {
        let s = f64::min(1e-3, stop - t);
        omsimulator.push((t, s));
        t += s;
    }
    let (last_t, last_h) = *omsimulator.last().unwrap();
    assert!(
        last_h < 2e-13 && last_h > 0.0,
        "OMSimulator's last step: {last_h} s at {last_t} s"
    );
    let tenth = (0..10).fold(0.0, |s, _| s + 0.01);
    let summed: Vec<(f64, f64)> = (0..20).map(|n| (n as f64 * tenth, tenth)).collect();
    for (name, grid) in [("fmpy", fmpy), ("OMSimulator", omsimulator), ("0.01 summed", summed)] {
        let f = F::new();
        unsafe {
            assert_eq!(ffi::setup_experiment::<Toy>(f.c, 0, 0.0, 0.0, 1, stop), fmi2OK);
            assert_eq!(ffi::enter_initialization_mode::<Toy>(f.c), fmi2OK);
            assert_eq!(ffi::exit_initialization_mode::<Toy>(f.c), fmi2OK);
        }
        for &(t, h) in &grid {
            assert_eq!(f.step(t, h), fmi2OK, "{name}: t = {t}, h = {h}: {}", f.last_error());
        }
        let (t, h) = *grid.last().unwrap();
        assert_eq!(f.get_real("calls"), grid.len() as f64, "{name}");
        assert_eq!(last_successful_time(&f), t + h, "{name}");
        let y = f.get_real("y");
        assert!((y - 0.5 * (t + h)).abs() < 1e-12, "{name}: y = {y}");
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
    assert!(f.get_real("y").is_finite());
    assert_eq!(unsafe { ffi::reset::<Toy>(f.c) }, fmi2OK);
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
            ffi::enter_initialization_mode::<Toy>(f.c);
        }),
        ("StepComplete", |f| f.init(0.0)),
        ("Terminated", |f| {
            f.init(0.0);
            unsafe { ffi::terminate::<Toy>(f.c) };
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
            ffi::setup_experiment::<Toy>(f.c, 0, 0.0, 0.0, 0, 0.0)
        }),
        (
            Function::EnterInitializationMode,
            "fmi2EnterInitializationMode",
            |f| unsafe { ffi::enter_initialization_mode::<Toy>(f.c) },
        ),
        (
            Function::ExitInitializationMode,
            "fmi2ExitInitializationMode",
            |f| unsafe { ffi::exit_initialization_mode::<Toy>(f.c) },
        ),
        (Function::Terminate, "fmi2Terminate", |f| unsafe {
            ffi::terminate::<Toy>(f.c)
        }),
        (Function::Reset, "fmi2Reset", |f| unsafe { ffi::reset::<Toy>(f.c) }),
        (Function::GetValues, "fmi2GetReal", |f| {
            let vr = F::vr("y");
            let mut v = 0.0;
            unsafe { ffi::get_real::<Toy>(f.c, &vr, 1, &mut v) }
        }),
        (Function::SetValues, "fmi2SetReal", |f| f.set_real("u", 1.0)),
        (Function::GetFMUstate, "fmi2GetFMUstate", |f| unsafe {
            let mut s: *mut c_void = std::ptr::null_mut();
            let r = ffi::get_fmu_state::<Toy>(f.c, &mut s);
            if !s.is_null() {
                ffi::free_fmu_state::<Toy>(f.c, &mut s);
            }
            r
        }),
        (Function::DoStep, "fmi2DoStep", |f| f.step(0.0, 0.001)),
        (
            Function::GetDirectionalDerivative,
            "fmi2GetDirectionalDerivative",
            |f| unsafe { ffi::get_directional_derivative::<Toy>(f.c) },
        ),
        (Function::CancelStep, "fmi2CancelStep", |f| unsafe {
            ffi::cancel_step::<Toy>(f.c)
        }),
        (Function::GetStatus, "fmi2GetRealStatus", |f| unsafe {
            let mut t = 0.0;
            ffi::get_real_status::<Toy>(f.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t)
        }),
        (Function::SetDebugLogging, "fmi2SetDebugLogging", |f| unsafe {
            ffi::set_debug_logging::<Toy>(f.c, 1, 0, std::ptr::null())
        }),
        (Function::ModelExchangeOnly, "fmi2SetTime", |f| unsafe {
            ffi::model_exchange_only::<Toy>(f.c, "fmi2SetTime")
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
    assert_eq!(unsafe { ffi::get_directional_derivative::<Toy>(f.c) }, fmi2Error);
    assert!(f.last_error().contains("providesDirectionalDerivative = false"));
    let f = F::new();
    f.init(0.0);
    let mut s = fmi2OK;
    assert_eq!(unsafe { ffi::get_status::<Toy>(f.c, 0, &mut s) }, fmi2Discard);
    let mut b = 1;
    assert_eq!(unsafe { ffi::get_boolean_status::<Toy>(f.c, 3, &mut b) }, fmi2OK);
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
        unsafe { ffi::set_debug_logging::<Toy>(f.c, 0, 1, cats.as_ptr()) },
        fmi2OK
    );
    f.clear_log();
    unsafe { ffi::terminate::<Toy>(f.c) };
    assert!(f.messages().is_empty(), "{:?}", f.messages());
    // A '%' in a message is harmless: it is data, not a format.
    let bad = cstr("no%such%n");
    let cats = [bad.as_ptr()];
    assert_eq!(
        unsafe { ffi::set_debug_logging::<Toy>(f.c, 1, 1, cats.as_ptr()) },
        fmi2Status::fmi2Warning
    );
    assert!(f.messages().iter().any(|e| e.message.contains("no%such%n")));
}
