//! The C types of the FMI 2.0 API (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`),
//! "default" types platform.
//!
//! Enumerations that the *caller* passes in (`fmi2Type`, `fmi2StatusKind`) are
//! taken as plain `c_int` and validated, because an out-of-range value in a Rust
//! enum would be undefined behaviour. `fmi2Status` is only produced by us.
#![allow(non_camel_case_types, non_snake_case)]

use std::os::raw::{c_char, c_int, c_uint, c_void};

/// Opaque pointer to one FMU instance.
pub type fmi2Component = *mut c_void;
/// Opaque pointer the importer passes back to its logger.
pub type fmi2ComponentEnvironment = *mut c_void;
/// Opaque pointer to a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// Value reference of a variable.
pub type fmi2ValueReference = c_uint;
/// Real (IEEE 754 double).
pub type fmi2Real = f64;
/// Integer.
pub type fmi2Integer = c_int;
/// Boolean: 0 is false, anything else true.
pub type fmi2Boolean = c_int;
/// Character.
pub type fmi2Char = c_char;
/// NUL-terminated UTF-8 string.
pub type fmi2String = *const fmi2Char;
/// Byte of a serialized FMU state.
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// `fmi2False`.
pub const FMI2_FALSE: fmi2Boolean = 0;

/// `fmi2Type::fmi2ModelExchange`.
pub const FMI2_MODEL_EXCHANGE: c_int = 0;
/// `fmi2Type::fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: c_int = 1;

/// `fmi2StatusKind::fmi2DoStepStatus`.
pub const FMI2_DO_STEP_STATUS: c_int = 0;
/// `fmi2StatusKind::fmi2PendingStatus`.
pub const FMI2_PENDING_STATUS: c_int = 1;
/// `fmi2StatusKind::fmi2LastSuccessfulTime`.
pub const FMI2_LAST_SUCCESSFUL_TIME: c_int = 2;
/// `fmi2StatusKind::fmi2Terminated`.
pub const FMI2_TERMINATED: c_int = 3;

/// Status returned by every FMI function.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi2Status {
    /// All well.
    fmi2OK = 0,
    /// Things are not quite right, but the computation can continue.
    fmi2Warning = 1,
    /// The call was refused; the instance is unchanged.
    fmi2Discard = 2,
    /// The instance cannot continue without Reset or a restored FMU state.
    fmi2Error = 3,
    /// The instance is irreparably corrupted.
    fmi2Fatal = 4,
    /// An asynchronous step is running (never returned: we step synchronously).
    fmi2Pending = 5,
}

/// The importer's logger. The message is a printf format; we always pass
/// `"%s"` and the text as its argument.
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    componentEnvironment: fmi2ComponentEnvironment,
    instanceName: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
    ...
);
/// The importer's allocator (unused: Rust owns our memory).
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void;
/// The importer's deallocator (unused).
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(obj: *mut c_void);
/// Asynchronous step completion (unused: canRunAsynchronuously = false).
pub type fmi2StepFinished = unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status);

/// `fmi2CallbackFunctions`: copied at instantiation (the caller may free its struct).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Logger (an [`fmi2CallbackLogger`]); may be NULL (we then stay silent).
    pub logger: Option<
        unsafe extern "C" fn(
            componentEnvironment: fmi2ComponentEnvironment,
            instanceName: fmi2String,
            status: fmi2Status,
            category: fmi2String,
            message: fmi2String,
            ...
        ),
    >,
    /// Allocator (unused: Rust owns our memory).
    pub allocateMemory: Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>,
    /// Deallocator (unused).
    pub freeMemory: Option<unsafe extern "C" fn(obj: *mut c_void)>,
    /// Step-finished notification (unused: no asynchronous steps).
    pub stepFinished: Option<unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status)>,
    /// Passed back to the logger as its first argument.
    pub componentEnvironment: fmi2ComponentEnvironment,
}
