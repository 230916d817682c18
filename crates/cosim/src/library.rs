//! An FMU's shared library, opened with `dlopen` (libloading), and the
//! `fmi2*` functions of the Co-Simulation subset the master calls.
//!
//! The function types are those of `fmi2FunctionTypes.h` with one deliberate
//! difference: every status *returned by the FMU* is taken as a plain
//! `c_int` and checked, never as the export layer's Rust enum `fmi2Status`,
//! because a foreign FMU returning an out-of-range value would otherwise be
//! undefined behaviour in Rust.
//!
//! # The logger
//! `fmi2CallbackLogger` is C-variadic. The master passes
//! `quadrotor_cosim_logger` from `logger.c` (compiled by `build.rs`), which
//! formats the message with the C library's `vsnprintf` — every printf
//! conversion an FMU may use, not only the `"%s"` our own export layer
//! always passes — and forwards the text to a fixed-arity Rust function
//! through the component environment ([`LogEnvironment`]). The FMI 2.0
//! variable references in messages (`#r12#`, `#i3#`, `#b0#`, `#s1#`; `##`
//! for `#`) are then replaced by the variable names (`expand_references`).

use std::ffi::{c_char, c_int, c_uint, c_void, CStr};
use std::path::{Path, PathBuf};

use super::error::{Error, Result};
use super::fmu_archive::{ModelDescription, VarType};

/// `fmi2Component`.
pub type Component = *mut c_void;

/// The C-variadic logger type of `fmi2FunctionTypes.h` (status as `c_int`).
pub type LoggerFn = unsafe extern "C" fn(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
    ...
);

/// `fmi2CallbackFunctions`, with the status of the callbacks as `c_int`.
#[repr(C)]
pub struct CallbackFunctions {
    /// The variadic logger.
    pub logger: Option<LoggerFn>,
    /// `allocateMemory` (calloc semantics).
    pub allocate_memory: Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>,
    /// `freeMemory`.
    pub free_memory: Option<unsafe extern "C" fn(obj: *mut c_void)>,
    /// `stepFinished` (unused: the master steps synchronously).
    pub step_finished: Option<unsafe extern "C" fn(env: *mut c_void, status: c_int)>,
    /// Passed back to the logger: a [`LogEnvironment`].
    pub component_environment: *mut c_void,
}

/// The fixed-arity function `logger.c` hands the formatted text to.
pub type LogSink = unsafe extern "C" fn(
    context: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
);

/// What the master passes as `fmi2ComponentEnvironment` (the C struct
/// `quadrotor_cosim_log_environment` of `logger.c`).
#[repr(C)]
pub struct LogEnvironment {
    /// Receives every formatted message.
    pub sink: LogSink,
    /// Passed to `sink`.
    pub context: *mut c_void,
}

extern "C" {
    /// The variadic logger of `logger.c`.
    pub(crate) fn quadrotor_cosim_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

unsafe extern "C" fn calloc_cb(nobj: usize, size: usize) -> *mut c_void {
    extern "C" {
        fn calloc(nobj: usize, size: usize) -> *mut c_void;
    }
    calloc(nobj, size)
}

unsafe extern "C" fn free_cb(obj: *mut c_void) {
    extern "C" {
        fn free(obj: *mut c_void);
    }
    free(obj)
}

/// The callback struct for one instance, logging into `env`.
pub fn callbacks(env: *mut LogEnvironment) -> CallbackFunctions {
    CallbackFunctions {
        logger: Some(quadrotor_cosim_logger),
        allocate_memory: Some(calloc_cb),
        free_memory: Some(free_cb),
        step_finished: None,
        component_environment: env.cast(),
    }
}

// The function-pointer types of `fmi2FunctionTypes.h`, one per signature,
// statuses as `c_int` (see the module docs): the one set of the workspace's
// importers (the master here, the fuzzer `fmi-fuzz` for the rest of the
// API). Enumerations passed in (`fmi2Type`, `fmi2StatusKind`) are `c_int`,
// `fmi2FMUstate` is `*mut c_void`, `fmi2EventInfo` an opaque pointer.

/// `fmi2InstantiateTYPE`.
pub type FnInstantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const CallbackFunctions,
    c_int,
    c_int,
) -> Component;
/// `fmi2FreeInstanceTYPE`.
pub type FnFree = unsafe extern "C" fn(Component);
/// A function of the instance alone: `fmi2EnterInitializationModeTYPE`,
/// `fmi2ExitInitializationModeTYPE`, `fmi2TerminateTYPE`, `fmi2ResetTYPE`,
/// `fmi2CancelStepTYPE`, `fmi2EnterEventModeTYPE`,
/// `fmi2EnterContinuousTimeModeTYPE`.
pub type FnSimple = unsafe extern "C" fn(Component) -> c_int;
/// `fmi2SetupExperimentTYPE`.
pub type FnSetup = unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> c_int;
/// `fmi2SetDebugLoggingTYPE`.
pub type FnDebug = unsafe extern "C" fn(Component, c_int, usize, *const *const c_char) -> c_int;
/// `fmi2GetRealTYPE`.
pub type FnGetReal = unsafe extern "C" fn(Component, *const c_uint, usize, *mut f64) -> c_int;
/// `fmi2SetRealTYPE`.
pub type FnSetReal = unsafe extern "C" fn(Component, *const c_uint, usize, *const f64) -> c_int;
/// `fmi2GetIntegerTYPE`, `fmi2GetBooleanTYPE`.
pub type FnGetInt = unsafe extern "C" fn(Component, *const c_uint, usize, *mut c_int) -> c_int;
/// `fmi2SetIntegerTYPE`, `fmi2SetBooleanTYPE`.
pub type FnSetInt = unsafe extern "C" fn(Component, *const c_uint, usize, *const c_int) -> c_int;
/// `fmi2GetStringTYPE`.
pub type FnGetString = unsafe extern "C" fn(Component, *const c_uint, usize, *mut *const c_char) -> c_int;
/// `fmi2SetStringTYPE`.
pub type FnSetString = unsafe extern "C" fn(Component, *const c_uint, usize, *const *const c_char) -> c_int;
/// `fmi2DoStepTYPE`.
pub type FnDoStep = unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int;
/// `fmi2GetVersionTYPE`, `fmi2GetTypesPlatformTYPE`.
pub type FnVersion = unsafe extern "C" fn() -> *const c_char;
/// `fmi2GetFMUstateTYPE`, `fmi2FreeFMUstateTYPE`.
pub type FnGetFmuState = unsafe extern "C" fn(Component, *mut *mut c_void) -> c_int;
/// `fmi2SetFMUstateTYPE`.
pub type FnSetFmuState = unsafe extern "C" fn(Component, *mut c_void) -> c_int;
/// `fmi2SerializedFMUstateSizeTYPE`.
pub type FnStateSize = unsafe extern "C" fn(Component, *mut c_void, *mut usize) -> c_int;
/// `fmi2SerializeFMUstateTYPE`.
pub type FnSerialize = unsafe extern "C" fn(Component, *mut c_void, *mut u8, usize) -> c_int;
/// `fmi2DeSerializeFMUstateTYPE`.
pub type FnDeSerialize = unsafe extern "C" fn(Component, *const u8, usize, *mut *mut c_void) -> c_int;
/// `fmi2GetDirectionalDerivativeTYPE`.
pub type FnDirectionalDerivative =
    unsafe extern "C" fn(Component, *const c_uint, usize, *const c_uint, usize, *const f64, *mut f64) -> c_int;
/// `fmi2SetRealInputDerivativesTYPE`.
pub type FnSetInputDerivatives =
    unsafe extern "C" fn(Component, *const c_uint, usize, *const c_int, *const f64) -> c_int;
/// `fmi2GetRealOutputDerivativesTYPE`.
pub type FnGetOutputDerivatives =
    unsafe extern "C" fn(Component, *const c_uint, usize, *const c_int, *mut f64) -> c_int;
/// `fmi2GetStatusTYPE`, `fmi2GetRealStatusTYPE`, `fmi2GetIntegerStatusTYPE`,
/// `fmi2GetBooleanStatusTYPE`, `fmi2GetStringStatusTYPE` (the value as an
/// untyped pointer: each writes its own type).
pub type FnStatus = unsafe extern "C" fn(Component, c_int, *mut c_void) -> c_int;
/// `fmi2SetTimeTYPE`.
pub type FnSetTime = unsafe extern "C" fn(Component, f64) -> c_int;
/// `fmi2NewDiscreteStatesTYPE` (the `fmi2EventInfo` struct as an opaque pointer).
pub type FnNewDiscreteStates = unsafe extern "C" fn(Component, *mut c_void) -> c_int;
/// `fmi2CompletedIntegratorStepTYPE`.
pub type FnCompletedIntegratorStep = unsafe extern "C" fn(Component, c_int, *mut c_int, *mut c_int) -> c_int;
/// `fmi2SetContinuousStatesTYPE`.
pub type FnSetContinuousStates = unsafe extern "C" fn(Component, *const f64, usize) -> c_int;
/// `fmi2GetDerivativesTYPE`, `fmi2GetEventIndicatorsTYPE`,
/// `fmi2GetContinuousStatesTYPE`, `fmi2GetNominalsOfContinuousStatesTYPE`.
pub type FnGetArray = unsafe extern "C" fn(Component, *mut f64, usize) -> c_int;

/// The `fmi2*` functions the master calls.
#[derive(Clone, Copy)]
#[allow(missing_docs)]
pub struct Functions {
    pub get_version: FnVersion,
    pub get_types_platform: FnVersion,
    pub instantiate: FnInstantiate,
    pub free_instance: FnFree,
    pub set_debug_logging: FnDebug,
    pub setup_experiment: FnSetup,
    pub enter_initialization_mode: FnSimple,
    pub exit_initialization_mode: FnSimple,
    pub terminate: FnSimple,
    pub reset: FnSimple,
    pub get_real: FnGetReal,
    pub set_real: FnSetReal,
    pub get_integer: FnGetInt,
    pub set_integer: FnSetInt,
    pub get_boolean: FnGetInt,
    pub set_boolean: FnSetInt,
    pub get_string: FnGetString,
    pub set_string: FnSetString,
    pub do_step: FnDoStep,
}

/// A loaded FMU binary. Instances ([`super::Slave`]) share it.
pub struct FmiLibrary {
    /// The resolved functions (valid while `_lib` is loaded: declared first,
    /// so dropped first).
    pub functions: Functions,
    path: PathBuf,
    _lib: libloading::Library,
}

impl std::fmt::Debug for FmiLibrary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "FmiLibrary({})", self.path.display())
    }
}

impl FmiLibrary {
    /// `dlopen` the library at `path` and resolve the functions; checks
    /// `fmi2GetVersion() == "2.0"` and the "default" types platform.
    pub fn load(path: &Path) -> Result<Self> {
        if !path.is_file() {
            return Err(Error::library(
                path,
                "no such file: the FMU has no binary for this platform",
            ));
        }
        // SAFETY: loading a shared library runs its initialisers; an FMU's
        // binary is code the user asked to run.
        let lib =
            unsafe { libloading::Library::new(path) }.map_err(|e| Error::library(path, format!("dlopen: {e}")))?;
        macro_rules! sym {
            ($name:literal) => {{
                // SAFETY: the type is the one fmi2FunctionTypes.h declares
                // for this symbol (statuses as c_int, see the module docs).
                let s = unsafe { lib.get(concat!($name, "\0").as_bytes()) }
                    .map_err(|e| Error::library(path, format!("does not export {}: {e}", $name)))?;
                *s
            }};
        }
        let functions = Functions {
            get_version: sym!("fmi2GetVersion"),
            get_types_platform: sym!("fmi2GetTypesPlatform"),
            instantiate: sym!("fmi2Instantiate"),
            free_instance: sym!("fmi2FreeInstance"),
            set_debug_logging: sym!("fmi2SetDebugLogging"),
            setup_experiment: sym!("fmi2SetupExperiment"),
            enter_initialization_mode: sym!("fmi2EnterInitializationMode"),
            exit_initialization_mode: sym!("fmi2ExitInitializationMode"),
            terminate: sym!("fmi2Terminate"),
            reset: sym!("fmi2Reset"),
            get_real: sym!("fmi2GetReal"),
            set_real: sym!("fmi2SetReal"),
            get_integer: sym!("fmi2GetInteger"),
            set_integer: sym!("fmi2SetInteger"),
            get_boolean: sym!("fmi2GetBoolean"),
            set_boolean: sym!("fmi2SetBoolean"),
            get_string: sym!("fmi2GetString"),
            set_string: sym!("fmi2SetString"),
            do_step: sym!("fmi2DoStep"),
        };
        let text = |p: *const c_char| {
            if p.is_null() {
                "NULL".to_string()
            } else {
                // SAFETY: the standard returns a static NUL-terminated string.
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        // SAFETY: argument-less functions returning static strings.
        let version = text(unsafe { (functions.get_version)() });
        if version != "2.0" {
            return Err(Error::library(
                path,
                format!("fmi2GetVersion() = \"{version}\", not \"2.0\""),
            ));
        }
        let platform = text(unsafe { (functions.get_types_platform)() });
        if platform != "default" {
            return Err(Error::library(
                path,
                format!("fmi2GetTypesPlatform() = \"{platform}\": this master uses the \"default\" types"),
            ));
        }
        Ok(FmiLibrary {
            functions,
            path: path.to_path_buf(),
            _lib: lib,
        })
    }

    /// The library file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Resolve a further exported function by name (`fmi2GetFMUstate`, …,
    /// which the master itself does not call); None when the library does
    /// not export it.
    ///
    /// # Safety
    /// `T` must be the function-pointer type `fmi2FunctionTypes.h` declares
    /// for `name` (with statuses as `c_int`); the pointer is valid while
    /// this library is loaded.
    pub unsafe fn symbol<T: Copy>(&self, name: &str) -> Option<T> {
        let mut bytes = name.as_bytes().to_vec();
        bytes.push(0);
        self._lib.get::<T>(&bytes).ok().map(|s| *s)
    }
}

/// `fmi2Status` as text; an out-of-range value is shown as a number.
pub fn status_name(status: c_int) -> String {
    match status {
        0 => "fmi2OK".into(),
        1 => "fmi2Warning".into(),
        2 => "fmi2Discard".into(),
        3 => "fmi2Error".into(),
        4 => "fmi2Fatal".into(),
        5 => "fmi2Pending".into(),
        n => format!("{n} (not an fmi2Status)"),
    }
}

/// Replace the FMI 2.0 value-reference escapes of a log message, `#<t><vr>#`
/// with t one of `r i b s` (Real, Integer, Boolean, String), by the variable
/// names; `##` becomes `#`. A reference to no variable, or anything else
/// between `#`s, is left as written.
pub(crate) fn expand_references(message: &str, model: &ModelDescription) -> String {
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while let Some(start) = rest.find('#') {
        out.push_str(&rest[..start]);
        let after = &rest[start + 1..];
        if let Some(stripped) = after.strip_prefix('#') {
            out.push('#');
            rest = stripped;
            continue;
        }
        let end = after.find('#');
        let replaced = end.and_then(|end| {
            let token = &after[..end];
            let mut chars = token.chars();
            let kind = match chars.next()? {
                'r' => VarType::Real,
                'i' => VarType::Integer,
                'b' => VarType::Boolean,
                's' => VarType::String,
                _ => return None,
            };
            let vr: u32 = chars.as_str().parse().ok()?;
            model.name_of(kind, vr).map(|name| (name.to_string(), end))
        });
        match replaced {
            Some((name, end)) => {
                out.push_str(&name);
                rest = &after[end + 1..];
            }
            None => {
                out.push('#');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CString;
    use std::sync::Mutex;

    unsafe extern "C" fn sink(
        context: *mut c_void,
        _instance: *const c_char,
        status: c_int,
        _category: *const c_char,
        message: *const c_char,
    ) {
        let log = &*(context as *const Mutex<Vec<(c_int, String)>>);
        let text = CStr::from_ptr(message).to_string_lossy().into_owned();
        log.lock().unwrap().push((status, text));
    }

    #[test]
    fn the_c_logger_formats_printf_messages() {
        let log: Mutex<Vec<(c_int, String)>> = Mutex::new(Vec::new());
        let mut env = LogEnvironment {
            sink,
            context: (&log as *const Mutex<Vec<(c_int, String)>>).cast_mut().cast(),
        };
        let cb = callbacks(&mut env);
        let logger = cb.logger.unwrap();
        let inst = CString::new("i").unwrap();
        let cat = CString::new("logAll").unwrap();
        let long = "x".repeat(5000);
        let long_c = CString::new(long.clone()).unwrap();
        unsafe {
            logger(
                cb.component_environment,
                inst.as_ptr(),
                3,
                cat.as_ptr(),
                c"%s: %d steps, h = %.3f, %5.1e%%".as_ptr(),
                c"doStep".as_ptr(),
                42 as c_int,
                0.001f64,
                12345.0f64,
            );
            // longer than the shim's stack buffer: the heap path
            logger(
                cb.component_environment,
                inst.as_ptr(),
                0,
                cat.as_ptr(),
                c"%s!".as_ptr(),
                long_c.as_ptr(),
            );
        }
        let log = log.into_inner().unwrap();
        assert_eq!(log[0], (3, "doStep: 42 steps, h = 0.001, 1.2e+04%".to_string()));
        assert_eq!(log[1], (0, format!("{long}!")));
    }

    #[test]
    fn value_references_in_messages_become_names() {
        let md = ModelDescription::parse(
            r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g">
                 <CoSimulation modelIdentifier="M"/>
                 <ModelVariables>
                   <ScalarVariable name="h" valueReference="7"><Real/></ScalarVariable>
                   <ScalarVariable name="n" valueReference="7"><Integer/></ScalarVariable>
                 </ModelVariables></fmiModelDescription>"#,
            Path::new("m.xml"),
        )
        .unwrap();
        assert_eq!(
            expand_references("#r7# = 3, #i7# = 2, ## #r99# #x# #", &md),
            "h = 3, n = 2, # #r99# #x# #"
        );
    }
}
