//! A minimal FMI master over the export layer's C-side functions, with a
//! logger that records every message: one source for the tests of
//! `fmi_export` (with toy models) and of the models built on it (the plant's
//! tests include this file by path). The including module provides
//! `resources_uri()`, the resource location [`Fmu::new`] passes.
#![allow(dead_code)]

use std::ffi::{CStr, CString};
use std::os::raw::{c_char, c_void};
use std::sync::Mutex;

use fmi_export::fmi2::ffi;
use fmi_export::fmi2::types::*;
use fmi_export::FmuModel;

/// One logged message.
#[derive(Debug, Clone)]
pub struct Entry {
    pub status: fmi2Status,
    pub category: String,
    pub format: String,
    pub message: String,
}

pub type Log = Mutex<Vec<Entry>>;

/// The logger. It is declared with the fixed arguments of our calls
/// (environment, instance, status, category, "%s", message): on x86-64 System
/// V and AArch64 Linux a variadic callee receives its arguments in the same
/// registers, and stable Rust cannot define a C-variadic function. The real
/// variadic path is exercised by the C host and fmpy tests in fmu-tests/.
unsafe extern "C" fn capture(
    env: *mut c_void,
    _instance: *const c_char,
    status: fmi2Status,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let log = &*(env as *const Log);
    let s = |p: *const c_char| CStr::from_ptr(p).to_string_lossy().into_owned();
    log.lock().unwrap().push(Entry {
        status,
        category: s(category),
        format: s(format),
        message: s(message),
    });
}

pub fn callbacks(log: &Log) -> fmi2CallbackFunctions {
    type Fixed =
        unsafe extern "C" fn(*mut c_void, *const c_char, fmi2Status, *const c_char, *const c_char, *const c_char);
    let f: Fixed = capture;
    fmi2CallbackFunctions {
        // SAFETY: see `capture`.
        logger: Some(unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(f) }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    }
}

/// An instance of model `M` through the C-side functions.
pub struct Fmu<M: FmuModel> {
    pub c: fmi2Component,
    pub log: Box<Log>,
    _m: std::marker::PhantomData<M>,
}

pub fn cstr(s: &str) -> CString {
    CString::new(s).unwrap()
}

impl<M: FmuModel> Fmu<M> {
    pub fn try_new(name: &str, guid: &str, resources: Option<&str>, logging_on: bool) -> (Option<Self>, Vec<Entry>) {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let cb = callbacks(&log);
        let name = cstr(name);
        let guid = cstr(guid);
        let res = resources.map(cstr);
        let c = unsafe {
            ffi::instantiate::<M>(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                res.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                &cb,
                0,
                logging_on as i32,
            )
        };
        let entries = log.lock().unwrap().clone();
        if c.is_null() {
            (None, entries)
        } else {
            (
                Some(Fmu {
                    c,
                    log,
                    _m: Default::default(),
                }),
                entries,
            )
        }
    }

    pub fn new() -> Self {
        Self::try_new("test", &M::interface().guid, Some(&super::resources_uri()), false)
            .0
            .expect("instantiates")
    }

    pub fn vr(name: &str) -> u32 {
        M::interface()
            .table
            .by_name(name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .vr
    }

    pub fn messages(&self) -> Vec<Entry> {
        self.log.lock().unwrap().clone()
    }

    pub fn last_error(&self) -> String {
        self.messages()
            .iter()
            .rev()
            .find(|e| e.status >= fmi2Status::fmi2Error)
            .map(|e| e.message.clone())
            .unwrap_or_default()
    }

    pub fn clear_log(&self) {
        self.log.lock().unwrap().clear();
    }

    pub fn init(&self, start: f64) {
        unsafe {
            assert_eq!(
                ffi::setup_experiment::<M>(self.c, 0, 0.0, start, 0, 0.0),
                fmi2Status::fmi2OK
            );
            assert_eq!(ffi::enter_initialization_mode::<M>(self.c), fmi2Status::fmi2OK);
            assert_eq!(ffi::exit_initialization_mode::<M>(self.c), fmi2Status::fmi2OK);
        }
    }

    pub fn set_real(&self, name: &str, v: f64) -> fmi2Status {
        let vr = Self::vr(name);
        unsafe { ffi::set_real::<M>(self.c, &vr, 1, &v) }
    }

    pub fn get_real(&self, name: &str) -> f64 {
        let vr = Self::vr(name);
        let mut v = f64::NAN;
        let s = unsafe { ffi::get_real::<M>(self.c, &vr, 1, &mut v) };
        assert_eq!(s, fmi2Status::fmi2OK, "get {name}: {}", self.last_error());
        v
    }

    pub fn get_all_reals(&self) -> Vec<f64> {
        let vrs: Vec<u32> = M::interface()
            .table
            .all()
            .iter()
            .filter(|v| v.base_type() == fmi_export::variables::BaseType::Real)
            .map(|v| v.vr)
            .collect();
        let mut out = vec![0.0; vrs.len()];
        let s = unsafe { ffi::get_real::<M>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(s, fmi2Status::fmi2OK);
        out
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { ffi::do_step::<M>(self.c, t, h, 1) }
    }
}

impl<M: FmuModel> Drop for Fmu<M> {
    fn drop(&mut self) {
        unsafe { ffi::free_instance::<M>(self.c) }
    }
}
