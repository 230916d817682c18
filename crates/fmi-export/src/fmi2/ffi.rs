//! The C side of every `fmi2*` function, generic over the model.
//!
//! Each function here is what an exported symbol calls (see
//! `entry_points.rs`). They share one discipline: a panic boundary
//! (`catch_unwind`) around everything, NULL checks before any dereference,
//! the state-machine check from [`crate::fmi2::state_machine`], a log line naming the
//! function and the fault on every error, and the standard's state transition
//! after the call.

use std::ffi::CStr;
use std::os::raw::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::fmi2::instance::{CallResult, Instance, Snapshot};
use crate::fmi2::state_machine::{state_after_status, Function};
use crate::fmi2::types::*;
use crate::logging::{Category, Logger};
use crate::model::FmuModel;
use crate::resource_uri::resource_path;
use crate::variant::Variant;

use fmi2Status::{fmi2Discard, fmi2Error, fmi2Fatal, fmi2OK};

/// `fmi2GetTypesPlatform`'s answer.
pub static TYPES_PLATFORM: &CStr = c"default";
/// `fmi2GetVersion`'s answer.
pub static VERSION: &CStr = c"2.0";

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_owned()
    }
}

/// The instance behind `c`, if `c` is one of ours.
///
/// # Safety
/// `c` must be NULL or a pointer returned by [`instantiate`] for `M` and not
/// yet freed (a freed or foreign pointer is detected on a best-effort basis).
unsafe fn instance_mut<'a, M: FmuModel>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    let inst = (c as *mut Instance<M>).as_mut()?;
    inst.is_valid().then_some(inst)
}

/// Run `body` on the instance behind `c` with every check of the standard.
///
/// # Safety
/// As `instance_mut`.
pub unsafe fn guarded<M: FmuModel>(
    c: fmi2Component,
    name: &str,
    function: Function,
    body: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> fmi2Status {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let inst = instance_mut::<M>(c)?;
        if !function.allowed_in(inst.state) {
            let message = if function == Function::ModelExchangeOnly {
                "this FMU implements Co-Simulation only; Model Exchange functions are refused".to_owned()
            } else {
                format!("illegal call in state {:?} (FMI 2.0 state machine)", inst.state)
            };
            inst.log_error(name, &message);
            inst.state = state_after_status(inst.state, function, fmi2Error);
            return Some(fmi2Error);
        }
        let status = match body(inst) {
            Ok(s) => s,
            Err(message) => {
                inst.log_error(name, &message);
                fmi2Error
            }
        };
        if status <= fmi2Status::fmi2Warning {
            if let Some(next) = function.next_state(inst.state) {
                inst.state = next;
            }
        }
        inst.state = state_after_status(inst.state, function, status);
        Some(status)
    }));
    match outcome {
        Ok(Some(status)) => status,
        // NULL or foreign component: there is no logger to tell.
        Ok(None) => fmi2Error,
        Err(payload) => {
            let text = panic_text(payload.as_ref());
            let _ = catch_unwind(AssertUnwindSafe(|| {
                if let Some(inst) = instance_mut::<M>(c) {
                    inst.logger.log(
                        Category::Fatal,
                        &format!("{name}: internal error (panic: {text}); the instance is unusable"),
                    );
                    inst.state = crate::fmi2::state_machine::MachineState::Fatal;
                }
            }));
            fmi2Fatal
        }
    }
}

/// A slice from a C array, refusing NULL with a nonzero count.
unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(format!("{what} is NULL but its length is {n}"))
    } else {
        Ok(std::slice::from_raw_parts(ptr, n))
    }
}

unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(format!("{what} is NULL but its length is {n}"))
    } else {
        Ok(std::slice::from_raw_parts_mut(ptr, n))
    }
}

unsafe fn c_str<'a>(ptr: *const c_char, what: &str) -> Result<&'a str, String> {
    if ptr.is_null() {
        return Err(format!("{what} is NULL"));
    }
    CStr::from_ptr(ptr)
        .to_str()
        .map_err(|_| format!("{what} is not valid UTF-8"))
}

// ----- instantiation -------------------------------------------------------

/// fmi2Instantiate.
///
/// # Safety
/// Pointer arguments must be NULL or valid as the standard describes.
pub unsafe fn instantiate<M: FmuModel>(
    instance_name: fmi2String,
    fmu_type: c_int,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    catch_unwind(AssertUnwindSafe(|| {
        let callbacks = functions.as_ref().copied();
        let logger_cb = callbacks.and_then(|f| f.logger);
        let env = callbacks.map(|f| f.componentEnvironment).unwrap_or(std::ptr::null_mut());
        let name = if instance_name.is_null() {
            None
        } else {
            CStr::from_ptr(instance_name).to_str().ok()
        };
        let logger = Logger::new(logger_cb, env, name.unwrap_or(""), logging_on != FMI2_FALSE);
        let fail = |message: String| {
            logger.log(Category::Error, &format!("fmi2Instantiate: {message}"));
            std::ptr::null_mut()
        };
        if callbacks.is_none() {
            return fail("functions (fmi2CallbackFunctions*) is NULL".into());
        }
        let name = match name {
            Some(n) if !n.is_empty() => n,
            Some(_) => return fail("instanceName is empty".into()),
            None if instance_name.is_null() => return fail("instanceName is NULL".into()),
            None => return fail("instanceName is not valid UTF-8".into()),
        };
        if fmu_type != FMI2_CO_SIMULATION {
            let kind = if fmu_type == FMI2_MODEL_EXCHANGE { "Model Exchange" } else { "an unknown fmuType" };
            return fail(format!("{kind} (fmuType = {fmu_type}) was requested; this FMU provides Co-Simulation only"));
        }
        let given_guid = match c_str(guid, "fmuGUID") {
            Ok(g) => g,
            Err(e) => return fail(e),
        };
        let resources = if resource_location.is_null() {
            None
        } else {
            let uri = match c_str(resource_location, "fmuResourceLocation") {
                Ok(u) => u,
                Err(e) => return fail(e),
            };
            let path = match resource_path(uri) {
                Ok(p) => p,
                Err(e) => return fail(format!("fmuResourceLocation: {e}")),
            };
            if !path.is_dir() {
                return fail(format!(
                    "fmuResourceLocation '{uri}' is not a directory ({} does not exist)",
                    path.display()
                ));
            }
            Some(path)
        };
        // a model variant (docs/ARCHITECTURE.md §5.7) brings its identity
        // and start values; its GUID is that of the description they give
        let variant = match resources.as_deref().map(Variant::read).transpose() {
            Ok(v) => v.flatten(),
            Err(e) => return fail(e),
        };
        if variant.is_none() && given_guid != M::interface().guid {
            return fail(format!(
                "fmuGUID '{given_guid}' does not match this binary's GUID '{}' (modelDescription.xml and binary from different builds?)",
                M::interface().guid
            ));
        }
        let mut model_log = logger.clone();
        let mut model = match M::instantiate(resources.as_deref(), &mut model_log) {
            Ok(m) => m,
            Err(e) => return fail(e),
        };
        let (expected, id) = match &variant {
            None => (M::interface().guid.clone(), M::MODEL_IDENTIFIER.to_owned()),
            Some(v) => {
                if let Err(e) = v.apply(&mut model) {
                    return fail(format!("{}: {e}", crate::variant::VARIANT_FILE_NAME));
                }
                (v.model_description(&model).0, v.model_identifier.clone())
            }
        };
        if given_guid != expected {
            return fail(format!(
                "fmuGUID '{given_guid}' does not match the GUID '{expected}' of the model variant {id} its resources describe (modelDescription.xml and {} from different builds, or one of them edited?)",
                crate::variant::VARIANT_FILE_NAME
            ));
        }
        if let Err(e) = model.load_resources(&mut model_log) {
            return fail(e);
        }
        let inst = Instance::with_guid(name, logger.clone(), logging_on != FMI2_FALSE, model, resources, expected.clone());
        inst.log_event(&format!("instantiated {id} (GUID {expected})"));
        Box::into_raw(Box::new(inst)) as fmi2Component
    }))
    .unwrap_or(std::ptr::null_mut())
}

/// fmi2FreeInstance.
///
/// # Safety
/// As [`guarded`]; `c` is invalid afterwards.
pub unsafe fn free_instance<M: FmuModel>(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if let Some(inst) = instance_mut::<M>(c) {
            if !Function::FreeInstance.allowed_in(inst.state) {
                inst.log_error("fmi2FreeInstance", &format!("illegal call in state {:?}", inst.state));
                return;
            }
            inst.invalidate();
            drop(Box::from_raw(c as *mut Instance<M>));
        }
    }));
}

/// fmi2SetDebugLogging.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetDebugLogging", Function::SetDebugLogging, |inst| {
        let ptrs = slice(categories, n, "categories[]")?;
        let mut names = Vec::with_capacity(n);
        for (i, p) in ptrs.iter().enumerate() {
            names.push(c_str(*p, &format!("categories[{i}]"))?.to_owned());
        }
        let unknown = inst.logger.set_debug_logging(logging_on != FMI2_FALSE, &names);
        if unknown.is_empty() {
            Ok(fmi2OK)
        } else {
            inst.logger.log_for_status(
                Category::Warning,
                &format!(
                    "fmi2SetDebugLogging: unknown log categories ignored: {}",
                    unknown.join(", ")
                ),
            );
            Ok(fmi2Status::fmi2Warning)
        }
    })
}

/// fmi2SetupExperiment.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn setup_experiment<M: FmuModel>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetupExperiment", Function::SetupExperiment, |inst| {
        inst.setup_experiment(start_time, (stop_time_defined != FMI2_FALSE).then_some(stop_time))
    })
}

/// fmi2EnterInitializationMode.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn enter_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(
        c,
        "fmi2EnterInitializationMode",
        Function::EnterInitializationMode,
        |inst| inst.enter_initialization(),
    )
}

/// fmi2ExitInitializationMode.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn exit_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(
        c,
        "fmi2ExitInitializationMode",
        Function::ExitInitializationMode,
        |inst| inst.exit_initialization(),
    )
}

/// fmi2Terminate.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn terminate<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2Terminate", Function::Terminate, |inst| {
        inst.log_event(&format!("terminated at t = {} s", inst.time));
        Ok(fmi2OK)
    })
}

/// fmi2Reset.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn reset<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2Reset", Function::Reset, |inst| inst.reset())
}

// ----- getters and setters -------------------------------------------------

/// fmi2GetReal.
///
/// # Safety
/// As [`guarded`]; arrays of length `n` or NULL when `n == 0`.
pub unsafe fn get_real<M: FmuModel>(c: fmi2Component, vr: *const u32, n: usize, value: *mut f64) -> fmi2Status {
    guarded::<M>(c, "fmi2GetReal", Function::GetValues, |inst| {
        inst.get_real(slice(vr, n, "vr[]")?, slice_mut(value, n, "value[]")?)
    })
}

/// fmi2GetInteger.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn get_integer<M: FmuModel>(c: fmi2Component, vr: *const u32, n: usize, value: *mut i32) -> fmi2Status {
    guarded::<M>(c, "fmi2GetInteger", Function::GetValues, |inst| {
        inst.get_integer(slice(vr, n, "vr[]")?, slice_mut(value, n, "value[]")?)
    })
}

/// fmi2GetBoolean.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn get_boolean<M: FmuModel>(c: fmi2Component, vr: *const u32, n: usize, value: *mut i32) -> fmi2Status {
    guarded::<M>(c, "fmi2GetBoolean", Function::GetValues, |inst| {
        inst.get_boolean(slice(vr, n, "vr[]")?, slice_mut(value, n, "value[]")?)
    })
}

/// fmi2GetString.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn get_string<M: FmuModel>(
    c: fmi2Component,
    vr: *const u32,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2GetString", Function::GetValues, |inst| {
        let vrs = slice(vr, n, "vr[]")?;
        let out = slice_mut(value, n, "value[]")?;
        let ptrs = inst.get_string(vrs)?;
        out.copy_from_slice(&ptrs);
        Ok(fmi2OK)
    })
}

/// fmi2SetReal.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn set_real<M: FmuModel>(c: fmi2Component, vr: *const u32, n: usize, value: *const f64) -> fmi2Status {
    guarded::<M>(c, "fmi2SetReal", Function::SetValues, |inst| {
        inst.set_real(slice(vr, n, "vr[]")?, slice(value, n, "value[]")?)
    })
}

/// fmi2SetInteger.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn set_integer<M: FmuModel>(c: fmi2Component, vr: *const u32, n: usize, value: *const i32) -> fmi2Status {
    guarded::<M>(c, "fmi2SetInteger", Function::SetValues, |inst| {
        inst.set_integer(slice(vr, n, "vr[]")?, slice(value, n, "value[]")?)
    })
}

/// fmi2SetBoolean.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn set_boolean<M: FmuModel>(c: fmi2Component, vr: *const u32, n: usize, value: *const i32) -> fmi2Status {
    guarded::<M>(c, "fmi2SetBoolean", Function::SetValues, |inst| {
        let values: Vec<bool> = slice(value, n, "value[]")?.iter().map(|&b| b != FMI2_FALSE).collect();
        inst.set_boolean(slice(vr, n, "vr[]")?, &values)
    })
}

/// fmi2SetString.
///
/// # Safety
/// As [`get_real`].
pub unsafe fn set_string<M: FmuModel>(
    c: fmi2Component,
    vr: *const u32,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SetString", Function::SetValues, |inst| {
        let vrs = slice(vr, n, "vr[]")?;
        let ptrs = slice(value, n, "value[]")?;
        let mut values = Vec::with_capacity(n);
        for (i, (p, r)) in ptrs.iter().zip(vrs).enumerate() {
            let target = match M::interface().table.by_vr(*r) {
                Some(v) => format!("value[{i}] (for '{}', vr {r})", v.name),
                None => format!("value[{i}] (for unknown vr {r})"),
            };
            values.push(c_str(*p, &target)?.to_owned());
        }
        inst.set_string(vrs, &values)
    })
}

// ----- FMU state -------------------------------------------------------------

unsafe fn snapshot_ref<'a, M: FmuModel>(s: fmi2FMUstate) -> Result<&'a mut Snapshot<M>, String> {
    match (s as *mut Snapshot<M>).as_mut() {
        None => Err("FMUstate is NULL".into()),
        Some(snap) if snap.is_valid() => Ok(snap),
        Some(_) => Err("FMUstate is not a state of this FMU (freed, or from another FMU)".into()),
    }
}

unsafe fn store_snapshot<M: FmuModel>(out: *mut fmi2FMUstate, snap: Snapshot<M>) {
    match snapshot_ref::<M>(*out) {
        // fmi2GetFMUstate with *FMUstate != NULL: overwrite in place.
        Ok(existing) => *existing = snap,
        Err(_) => *out = Box::into_raw(Box::new(snap)) as fmi2FMUstate,
    }
}

/// fmi2GetFMUstate.
///
/// # Safety
/// As [`guarded`]; `state` must point to writable storage for one pointer.
pub unsafe fn get_fmu_state<M: FmuModel>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    guarded::<M>(c, "fmi2GetFMUstate", Function::GetFMUstate, |inst| {
        if state.is_null() {
            return Err("FMUstate (fmi2FMUstate*) is NULL".into());
        }
        store_snapshot(state, inst.snapshot());
        Ok(fmi2OK)
    })
}

/// fmi2SetFMUstate.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    guarded::<M>(c, "fmi2SetFMUstate", Function::SetFMUstate, |inst| {
        let snap = snapshot_ref::<M>(state)?;
        inst.restore(snap);
        Ok(fmi2OK)
    })
}

/// fmi2FreeFMUstate.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn free_fmu_state<M: FmuModel>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    guarded::<M>(c, "fmi2FreeFMUstate", Function::FreeFMUstate, |_inst| {
        if state.is_null() {
            return Err("FMUstate (fmi2FMUstate*) is NULL".into());
        }
        if (*state).is_null() {
            return Ok(fmi2OK);
        }
        let snap = snapshot_ref::<M>(*state)?;
        snap.invalidate();
        drop(Box::from_raw(*state as *mut Snapshot<M>));
        *state = std::ptr::null_mut();
        Ok(fmi2OK)
    })
}

/// fmi2SerializedFMUstateSize.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded::<M>(
        c,
        "fmi2SerializedFMUstateSize",
        Function::SerializedFMUstateSize,
        |inst| {
            let snap = snapshot_ref::<M>(state)?;
            let size = size.as_mut().ok_or("size (size_t*) is NULL")?;
            *size = inst.serialize(snap)?.len();
            Ok(fmi2OK)
        },
    )
}

/// fmi2SerializeFMUstate.
///
/// # Safety
/// As [`guarded`]; `bytes` holds `size` bytes.
pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded::<M>(c, "fmi2SerializeFMUstate", Function::SerializeFMUstate, |inst| {
        let snap = snapshot_ref::<M>(state)?;
        let data = inst.serialize(snap)?;
        if data.len() != size {
            return Err(format!(
                "size = {size} but the serialized state has {} bytes (ask fmi2SerializedFMUstateSize)",
                data.len()
            ));
        }
        let out = slice_mut(bytes as *mut u8, size, "serializedState[]")?;
        out.copy_from_slice(&data);
        Ok(fmi2OK)
    })
}

/// fmi2DeSerializeFMUstate.
///
/// # Safety
/// As [`guarded`]; `bytes` holds `size` bytes.
pub unsafe fn deserialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded::<M>(c, "fmi2DeSerializeFMUstate", Function::DeSerializeFMUstate, |inst| {
        if state.is_null() {
            return Err("FMUstate (fmi2FMUstate*) is NULL".into());
        }
        let data = slice(bytes as *const u8, size, "serializedState[]")?;
        let snap = inst.deserialize(data)?;
        store_snapshot(state, snap);
        Ok(fmi2OK)
    })
}

// ----- unsupported optional functions ----------------------------------------

/// fmi2GetDirectionalDerivative (providesDirectionalDerivative = false).
///
/// # Safety
/// As [`guarded`].
pub unsafe fn get_directional_derivative<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(
        c,
        "fmi2GetDirectionalDerivative",
        Function::GetDirectionalDerivative,
        |_| Err("not supported: providesDirectionalDerivative = false".into()),
    )
}

/// fmi2SetRealInputDerivatives (canInterpolateInputs = false).
///
/// # Safety
/// As [`guarded`].
pub unsafe fn set_real_input_derivatives<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(
        c,
        "fmi2SetRealInputDerivatives",
        Function::SetRealInputDerivatives,
        |_| Err("not supported: canInterpolateInputs = false".into()),
    )
}

/// fmi2GetRealOutputDerivatives (maxOutputDerivativeOrder = 0).
///
/// # Safety
/// As [`guarded`].
pub unsafe fn get_real_output_derivatives<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(
        c,
        "fmi2GetRealOutputDerivatives",
        Function::GetRealOutputDerivatives,
        |_| Err("not supported: maxOutputDerivativeOrder = 0".into()),
    )
}

/// fmi2CancelStep (canRunAsynchronuously = false: no step is ever pending).
///
/// # Safety
/// As [`guarded`].
pub unsafe fn cancel_step<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    guarded::<M>(c, "fmi2CancelStep", Function::CancelStep, |_| {
        Err("not supported: canRunAsynchronuously = false".into())
    })
}

/// Any Model Exchange function.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn model_exchange_only<M: FmuModel>(c: fmi2Component, name: &str) -> fmi2Status {
    guarded::<M>(c, name, Function::ModelExchangeOnly, |_| unreachable!("never allowed"))
}

// ----- stepping ---------------------------------------------------------------

/// fmi2DoStep.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn do_step<M: FmuModel>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    guarded::<M>(c, "fmi2DoStep", Function::DoStep, |inst| {
        inst.do_step(current_communication_point, communication_step_size)
    })
}

/// fmi2GetStatus (fmi2DoStepStatus is only defined after fmi2Pending).
///
/// # Safety
/// As [`guarded`].
pub unsafe fn get_status<M: FmuModel>(c: fmi2Component, kind: c_int, value: *mut fmi2Status) -> fmi2Status {
    guarded::<M>(c, "fmi2GetStatus", Function::GetStatus, |_| {
        if value.is_null() {
            return Err("value (fmi2Status*) is NULL".into());
        }
        let _ = kind;
        Ok(fmi2Discard)
    })
}

/// fmi2GetRealStatus: fmi2LastSuccessfulTime.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn get_real_status<M: FmuModel>(c: fmi2Component, kind: c_int, value: *mut fmi2Real) -> fmi2Status {
    guarded::<M>(c, "fmi2GetRealStatus", Function::GetStatus, |inst| {
        let out = value.as_mut().ok_or("value (fmi2Real*) is NULL")?;
        if kind == FMI2_LAST_SUCCESSFUL_TIME {
            *out = inst.last_successful_time();
            Ok(fmi2OK)
        } else {
            Ok(fmi2Discard)
        }
    })
}

/// fmi2GetIntegerStatus: no integer status is defined.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn get_integer_status<M: FmuModel>(c: fmi2Component, _kind: c_int, value: *mut fmi2Integer) -> fmi2Status {
    guarded::<M>(c, "fmi2GetIntegerStatus", Function::GetStatus, |_| {
        value.as_mut().ok_or("value (fmi2Integer*) is NULL")?;
        Ok(fmi2Discard)
    })
}

/// fmi2GetBooleanStatus: fmi2Terminated (the slave never asks to stop).
///
/// # Safety
/// As [`guarded`].
pub unsafe fn get_boolean_status<M: FmuModel>(c: fmi2Component, kind: c_int, value: *mut fmi2Boolean) -> fmi2Status {
    guarded::<M>(c, "fmi2GetBooleanStatus", Function::GetStatus, |_| {
        let out = value.as_mut().ok_or("value (fmi2Boolean*) is NULL")?;
        if kind == FMI2_TERMINATED {
            *out = FMI2_FALSE;
            Ok(fmi2OK)
        } else {
            Ok(fmi2Discard)
        }
    })
}

/// fmi2GetStringStatus: fmi2PendingStatus is only defined after fmi2Pending.
///
/// # Safety
/// As [`guarded`].
pub unsafe fn get_string_status<M: FmuModel>(c: fmi2Component, _kind: c_int, value: *mut fmi2String) -> fmi2Status {
    guarded::<M>(c, "fmi2GetStringStatus", Function::GetStatus, |_| {
        value.as_mut().ok_or("value (fmi2String*) is NULL")?;
        Ok(fmi2Discard)
    })
}
