//! One FMU instance driven through its C ABI.
//!
//! [`Fmu`] is an extracted archive plus its loaded library; any number of
//! [`Slave`]s (instances) share one (FMI 2.0 allows it unless
//! `canBeInstantiatedOnlyOncePerProcess`, and it is what libcosim and
//! OMSimulator do). A slave is created with `fmi2Instantiate` (the GUID of
//! the modelDescription, the percent-encoded `file://` URI of the extracted
//! `resources/`), and freed with `fmi2FreeInstance` when dropped. Every
//! status other than fmi2OK — fmi2Warning included — is an [`Error::Fmi`]
//! naming the function and the instance, with what the FMU logged during
//! the call.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use super::error::{Error, Result};
use super::fmu_archive::{FmuArchive, ModelDescription, ScalarVariable, VarType};
use super::library::{
    callbacks, expand_references, status_name, CallbackFunctions, Component, FmiLibrary, LogEnvironment,
};

/// An extracted `.fmu` with its binary loaded.
#[derive(Debug)]
pub struct Fmu {
    /// The library (declared first: unloaded before the files go).
    pub library: FmiLibrary,
    /// The extracted archive and its model description.
    pub archive: FmuArchive,
}

impl Fmu {
    /// Extract `path` (into a temporary directory) and load its binary.
    pub fn load(path: impl AsRef<Path>) -> Result<Arc<Fmu>> {
        let archive = FmuArchive::open(path)?;
        Self::from_archive(archive)
    }

    /// Load the binary of an already extracted archive.
    pub fn from_archive(archive: FmuArchive) -> Result<Arc<Fmu>> {
        let library = FmiLibrary::load(&archive.binary_path())?;
        Ok(Arc::new(Fmu { library, archive }))
    }

    /// The model description.
    pub fn model(&self) -> &ModelDescription {
        &self.archive.model
    }
}

/// A value of any FMI 2.0 base type.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// fmi2Real.
    Real(f64),
    /// fmi2Integer (and Enumeration).
    Integer(i32),
    /// fmi2Boolean.
    Boolean(bool),
    /// fmi2String.
    String(String),
}

impl Value {
    /// The base type of the value.
    pub fn kind(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }
}

/// The log category FMUs commonly declare for warnings (the FMI 2.0
/// standard's suggested name).
const WARNING_CATEGORY: &str = "logStatusWarning";

/// One message the FMU logged.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    /// The status the FMU gave the message (as the raw fmi2Status number).
    pub status: i32,
    /// The log category.
    pub category: String,
    /// The formatted message, value references replaced by names.
    pub message: String,
}

/// Where an instance's messages go (the logger's context).
struct SlaveLog {
    model: Arc<Fmu>,
    records: Mutex<Vec<LogRecord>>,
    /// `records.len()`, kept beside it so that every call into the FMU can
    /// note where its messages will start without taking the lock.
    len: AtomicUsize,
    echo: bool,
}

unsafe extern "C" fn sink(
    context: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // No panic may unwind into the FMU's C frames.
    let _ = std::panic::catch_unwind(|| {
        let text = |p: *const c_char| {
            if p.is_null() {
                String::new()
            } else {
                // SAFETY: the FMU passes NUL-terminated strings (logger.c
                // formatted `message` itself).
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        // SAFETY: context is the SlaveLog boxed by the Slave that owns the
        // instance, alive until after fmi2FreeInstance.
        let log = unsafe { &*(context as *const SlaveLog) };
        let record = LogRecord {
            status,
            category: text(category),
            message: expand_references(&text(message), log.model.model()),
        };
        if log.echo || status >= 1 {
            eprintln!(
                "[{}] {} {}: {}",
                text(instance),
                status_name(status),
                record.category,
                record.message
            );
        }
        if let Ok(mut records) = log.records.lock() {
            records.push(record);
            log.len.store(records.len(), Ordering::Release);
        }
    });
}

/// Options of `fmi2Instantiate`.
#[derive(Debug, Clone, Copy, Default)]
pub struct InstantiateOptions {
    /// `loggingOn`: the FMU logs its debug categories too, and the master
    /// prints every message (without it, only status ≥ fmi2Warning ones).
    pub logging_on: bool,
    /// Without `logging_on`: switch on the FMU's warning category alone
    /// (`logStatusWarning`, when its modelDescription declares it, with
    /// fmi2SetDebugLogging), so that its warnings — a rotor at its limit, a
    /// load map's envelope left — reach the master's log and its stderr.
    /// FMI 2.0 otherwise has an FMU deliver no warning while logging is off.
    pub warnings: bool,
}

/// Where an instance is in the FMI 2.0 life cycle (as far as the master
/// drove it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// After fmi2Instantiate.
    Instantiated,
    /// After fmi2SetupExperiment.
    SetUp,
    /// In initialization mode.
    Initializing,
    /// Stepping.
    Stepping,
    /// After fmi2Terminate.
    Terminated,
}

/// One FMU instance.
pub struct Slave {
    name: String,
    fmu: Arc<Fmu>,
    component: Component,
    phase: Phase,
    // Kept alive for the instance's lifetime (the FMU may keep pointers).
    _callbacks: Box<CallbackFunctions>,
    _env: Box<LogEnvironment>,
    log: Box<SlaveLog>,
    _c_name: CString,
}

impl std::fmt::Debug for Slave {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Slave({} of {})", self.name, self.fmu.archive.path().display())
    }
}

fn cstring(s: &str, what: &str) -> Result<CString> {
    CString::new(s).map_err(|_| Error::variable(what, "contains a NUL character"))
}

impl Slave {
    /// `fmi2Instantiate` a Co-Simulation instance called `name`.
    pub fn instantiate(fmu: &Arc<Fmu>, name: &str, options: InstantiateOptions) -> Result<Slave> {
        let log = Box::new(SlaveLog {
            model: fmu.clone(),
            records: Mutex::new(Vec::new()),
            len: AtomicUsize::new(0),
            echo: options.logging_on,
        });
        let mut env = Box::new(LogEnvironment {
            sink,
            context: (&*log as *const SlaveLog).cast_mut().cast(),
        });
        let cb = Box::new(callbacks(&mut *env));
        let c_name = cstring(name, "instance name")?;
        let guid = cstring(&fmu.model().guid, "guid")?;
        let uri = cstring(&fmu.archive.resource_uri(), "resource URI")?;
        // SAFETY: every pointer is valid for the call; the callbacks and
        // the environment outlive the instance (owned by the Slave).
        let component = unsafe {
            (fmu.library.functions.instantiate)(
                c_name.as_ptr(),
                1, // fmi2CoSimulation
                guid.as_ptr(),
                uri.as_ptr(),
                &*cb,
                0, // visible = fmi2False
                options.logging_on as c_int,
            )
        };
        if component.is_null() {
            let messages = log
                .records
                .lock()
                .map(|r| r.iter().map(|m| m.message.clone()).collect())
                .unwrap_or_default();
            return Err(Error::Fmi {
                instance: name.to_string(),
                function: "fmi2Instantiate",
                status: "NULL".into(),
                messages,
            });
        }
        let slave = Slave {
            name: name.to_string(),
            fmu: fmu.clone(),
            component,
            phase: Phase::Instantiated,
            _callbacks: cb,
            _env: env,
            log,
            _c_name: c_name,
        };
        if options.warnings && !options.logging_on && fmu.model().log_categories.iter().any(|c| c == WARNING_CATEGORY) {
            let category = cstring(WARNING_CATEGORY, "log category")?;
            let categories = [category.as_ptr()];
            let before = slave.log_len();
            // SAFETY: a live instance; one valid C string for the call.
            let status = unsafe { (fmu.library.functions.set_debug_logging)(component, 1, 1, categories.as_ptr()) };
            slave.check("fmi2SetDebugLogging", status, before)?;
        }
        Ok(slave)
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The FMU this is an instance of.
    pub fn fmu(&self) -> &Arc<Fmu> {
        &self.fmu
    }

    /// Where the instance is in its life cycle.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// Every message logged so far.
    pub fn log(&self) -> Vec<LogRecord> {
        self.log.records.lock().map(|r| r.clone()).unwrap_or_default()
    }

    fn log_len(&self) -> usize {
        self.log.len.load(Ordering::Acquire)
    }

    /// Turn a returned status into a Result.
    fn check(&self, function: &'static str, status: c_int, log_before: usize) -> Result<()> {
        if status == 0 {
            return Ok(());
        }
        let messages = self
            .log
            .records
            .lock()
            .map(|r| {
                r.iter()
                    .skip(log_before)
                    .filter(|m| m.status >= 1)
                    .map(|m| m.message.clone())
                    .collect()
            })
            .unwrap_or_default();
        Err(Error::Fmi {
            instance: self.name.clone(),
            function,
            status: status_name(status),
            messages,
        })
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable> {
        self.fmu.model().variable(name).ok_or_else(|| Error::UnknownVariable {
            instance: self.name.clone(),
            name: name.to_string(),
        })
    }

    /// `fmi2SetupExperiment(tolerance, startTime, stopTime)`.
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>, tolerance: Option<f64>) -> Result<()> {
        let before = self.log_len();
        // SAFETY: a live instance.
        let s = unsafe {
            (self.fmu.library.functions.setup_experiment)(
                self.component,
                tolerance.is_some() as c_int,
                tolerance.unwrap_or(0.0),
                start_time,
                stop_time.is_some() as c_int,
                stop_time.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s, before)?;
        self.phase = Phase::SetUp;
        Ok(())
    }

    fn simple(
        &mut self,
        function: &'static str,
        f: unsafe extern "C" fn(Component) -> c_int,
        next: Phase,
    ) -> Result<()> {
        let before = self.log_len();
        // SAFETY: a live instance.
        let s = unsafe { f(self.component) };
        self.check(function, s, before)?;
        self.phase = next;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<()> {
        let f = self.fmu.library.functions.enter_initialization_mode;
        self.simple("fmi2EnterInitializationMode", f, Phase::Initializing)
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        let f = self.fmu.library.functions.exit_initialization_mode;
        self.simple("fmi2ExitInitializationMode", f, Phase::Stepping)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<()> {
        let f = self.fmu.library.functions.terminate;
        self.simple("fmi2Terminate", f, Phase::Terminated)
    }

    /// `fmi2Reset` (back to just instantiated).
    pub fn reset(&mut self) -> Result<()> {
        let f = self.fmu.library.functions.reset;
        self.simple("fmi2Reset", f, Phase::Instantiated)
    }

    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = fmi2True)`: the
    /// master never rolls back.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        let before = self.log_len();
        // SAFETY: a live instance.
        let s = unsafe { (self.fmu.library.functions.do_step)(self.component, t, h, 1) };
        self.check("fmi2DoStep", s, before)
    }

    /// `fmi2GetReal` of several value references at once.
    pub fn get_reals(&self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        assert_eq!(vrs.len(), out.len(), "one value per value reference");
        let before = self.log_len();
        // SAFETY: both arrays hold vrs.len() elements.
        let s =
            unsafe { (self.fmu.library.functions.get_real)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s, before)
    }

    /// `fmi2SetReal` of several value references at once.
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        let before = self.log_len();
        // SAFETY: both arrays hold vrs.len() elements.
        let s =
            unsafe { (self.fmu.library.functions.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s, before)
    }

    /// `fmi2GetInteger` of several value references.
    pub fn get_integers(&self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        assert_eq!(vrs.len(), out.len(), "one value per value reference");
        let before = self.log_len();
        // SAFETY: both arrays hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.library.functions.get_integer)(self.component, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        self.check("fmi2GetInteger", s, before)
    }

    /// `fmi2SetInteger` of several value references.
    pub fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        let before = self.log_len();
        // SAFETY: both arrays hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.library.functions.set_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check("fmi2SetInteger", s, before)
    }

    /// `fmi2GetBoolean` of several value references.
    pub fn get_booleans(&self, vrs: &[u32], out: &mut [bool]) -> Result<()> {
        assert_eq!(vrs.len(), out.len(), "one value per value reference");
        let mut raw = vec![0 as c_int; vrs.len()];
        let before = self.log_len();
        // SAFETY: both arrays hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.library.functions.get_boolean)(self.component, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr())
        };
        self.check("fmi2GetBoolean", s, before)?;
        for (o, r) in out.iter_mut().zip(raw) {
            *o = r != 0;
        }
        Ok(())
    }

    /// `fmi2SetBoolean` of several value references.
    pub fn set_booleans(&mut self, vrs: &[u32], values: &[bool]) -> Result<()> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        let raw: Vec<c_int> = values.iter().map(|&b| b as c_int).collect();
        let before = self.log_len();
        // SAFETY: both arrays hold vrs.len() elements.
        let s =
            unsafe { (self.fmu.library.functions.set_boolean)(self.component, vrs.as_ptr(), vrs.len(), raw.as_ptr()) };
        self.check("fmi2SetBoolean", s, before)
    }

    /// `fmi2GetString` of one value reference (copied out at once: the
    /// FMU's pointer is valid only until its next call).
    pub fn get_string_vr(&self, vr: u32) -> Result<String> {
        let mut p: *const c_char = std::ptr::null();
        let before = self.log_len();
        // SAFETY: one value reference, one output slot.
        let s = unsafe { (self.fmu.library.functions.get_string)(self.component, &vr, 1, &mut p) };
        self.check("fmi2GetString", s, before)?;
        if p.is_null() {
            return Ok(String::new());
        }
        // SAFETY: a NUL-terminated string owned by the FMU.
        Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }

    /// `fmi2SetString` of one value reference.
    pub fn set_string_vr(&mut self, vr: u32, value: &str) -> Result<()> {
        let c = cstring(value, "string value")?;
        let p = c.as_ptr();
        let before = self.log_len();
        // SAFETY: one value reference, one string, valid for the call.
        let s = unsafe { (self.fmu.library.functions.set_string)(self.component, &vr, 1, &p) };
        self.check("fmi2SetString", s, before)
    }

    /// Set a variable by name; the value's type must be the variable's.
    pub fn set(&mut self, name: &str, value: &Value) -> Result<()> {
        let v = self.variable(name)?.clone();
        if v.kind.access() != value.kind() {
            return Err(Error::variable(
                format!("{}.{name}", self.name),
                format!(
                    "is {}, cannot take the {} value {value:?}",
                    v.kind.label(),
                    value.kind().name()
                ),
            ));
        }
        match value {
            Value::Real(x) => self.set_reals(&[v.vr], &[*x]),
            Value::Integer(x) => self.set_integers(&[v.vr], &[*x]),
            Value::Boolean(x) => self.set_booleans(&[v.vr], &[*x]),
            Value::String(x) => self.set_string_vr(v.vr, x),
        }
    }

    /// Get a variable by name.
    pub fn get(&self, name: &str) -> Result<Value> {
        let v = self.variable(name)?;
        Ok(match v.kind.access() {
            VarType::Real => {
                let mut x = [0.0];
                self.get_reals(&[v.vr], &mut x)?;
                Value::Real(x[0])
            }
            VarType::Integer | VarType::Enumeration => {
                let mut x = [0];
                self.get_integers(&[v.vr], &mut x)?;
                Value::Integer(x[0])
            }
            VarType::Boolean => {
                let mut x = [false];
                self.get_booleans(&[v.vr], &mut x)?;
                Value::Boolean(x[0])
            }
            VarType::String => Value::String(self.get_string_vr(v.vr)?),
        })
    }

    /// A Real variable by name.
    pub fn get_real(&self, name: &str) -> Result<f64> {
        match self.get(name)? {
            Value::Real(x) => Ok(x),
            other => Err(Error::variable(
                format!("{}.{name}", self.name),
                format!("is {}, not Real", other.kind().name()),
            )),
        }
    }

    /// Set a Real variable by name.
    pub fn set_real(&mut self, name: &str, x: f64) -> Result<()> {
        self.set(name, &Value::Real(x))
    }

    /// setup, enter initialization mode, set `start` values, exit: the usual
    /// initialization of a stand-alone instance.
    pub fn initialize(&mut self, start_time: f64, stop_time: Option<f64>, start: &[(String, Value)]) -> Result<()> {
        self.setup_experiment(start_time, stop_time, None)?;
        self.enter_initialization_mode()?;
        for (name, value) in start {
            self.set(name, value)?;
        }
        self.exit_initialization_mode()
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        // SAFETY: the instance is live and freed exactly once; the log
        // context outlives the call (dropped after this body).
        unsafe { (self.fmu.library.functions.free_instance)(self.component) }
    }
}
