//! The life-cycle calls: fmi2Instantiate, fmi2FreeInstance,
//! fmi2SetDebugLogging, fmi2SetupExperiment, the mode changes
//! (fmi2EnterInitializationMode, fmi2ExitInitializationMode,
//! fmi2Terminate, fmi2Reset) and fmi2DoStep.

use std::ffi::{c_char, c_int, CString};

use cosim::library::{callbacks, CallbackFunctions, LogEnvironment};

use super::logger::count_sink;
use super::{c_text, ptr_of, Instance, Runner};
use crate::generation::{Call, Callbacks, Guid, Slot, StepTime, Uri};
use crate::oracle::judge::{self, Expect};
use crate::oracle::state_machine::{accepted, status, Func, State};
use crate::oracle::Category;

impl Runner<'_, '_> {
    /// fmi2Instantiate into the call's slot (an instance already there is
    /// freed first, with its FMU states). An instance returned for a wrong
    /// GUID or a Model Exchange request is a finding, and its state unknown.
    pub(super) fn instantiate(&mut self, call: &Call) {
        let Call::Instantiate {
            slot,
            name,
            fmu_type,
            guid,
            uri,
            callbacks: cb,
            visible,
            logging_on,
        } = call
        else {
            return;
        };
        if self.instances[*slot as usize].is_some() {
            self.free_instance(*slot);
        }
        let name = c_text(name, &self.resources);
        let guid_c = match guid {
            Guid::Right => Some(CString::new(self.target.model.guid.clone()).expect("GUID")),
            Guid::Wrong(g) => Some(CString::new(g.clone()).expect("no NUL")),
            Guid::Null => None,
        };
        let uri_c = match uri {
            Uri::Valid => Some(self.resource_uri.clone()),
            Uri::Garbage(u) => Some(CString::new(u.clone()).expect("no NUL")),
            Uri::Null => None,
        };
        let mut env = Box::new(LogEnvironment {
            sink: count_sink,
            context: std::ptr::null_mut(),
        });
        let mut callbacks = Box::new(callbacks(&mut *env));
        if *cb == Callbacks::NoLogger {
            callbacks.logger = None;
        }
        let cb_ptr: *const CallbackFunctions = if *cb == Callbacks::Null {
            std::ptr::null()
        } else {
            &*callbacks
        };
        // SAFETY: every pointer is valid or NULL for the call; the
        // callbacks and environment outlive the instance.
        let component = unsafe {
            (self.lib.functions.instantiate)(
                ptr_of(&name),
                *fmu_type,
                ptr_of(&guid_c),
                ptr_of(&uri_c),
                cb_ptr,
                *visible,
                *logging_on,
            )
        };
        self.report.calls += 1;
        self.traced(
            &|| format!("{call:?}"),
            if component.is_null() { status::ERROR } else { status::OK },
        );
        if component.is_null() {
            return;
        }
        let bad = judge::instantiated(*guid == Guid::Right, *fmu_type);
        if let Some(why) = bad {
            self.find(Category::BadInputOk, format!("{call:?} returned an instance: {why}"));
        }
        self.instances[*slot as usize] = Some(Instance {
            component,
            state: if bad.is_some() {
                State::Unknown
            } else {
                State::Instantiated
            },
            time: 0.0,
            _callbacks: callbacks,
            _env: env,
            _name: name,
        });
    }

    /// fmi2FreeInstance of the slot's instance after its FMU states; of
    /// NULL (which must be harmless) when the slot is empty.
    pub(super) fn free_instance(&mut self, slot: Slot) {
        if self.instances[slot as usize].is_none() {
            // SAFETY: NULL is a legal argument to check for.
            unsafe { (self.lib.functions.free_instance)(std::ptr::null_mut()) };
            self.report.calls += 1;
            self.traced(&|| "fmi2FreeInstance(NULL)".into(), status::OK);
            return;
        }
        self.free_states_of(slot);
        let inst = self.instances[slot as usize].take().expect("checked");
        // SAFETY: a live instance, freed once.
        unsafe { (self.lib.functions.free_instance)(inst.component) };
        self.report.calls += 1;
        self.traced(&|| format!("fmi2FreeInstance(#{slot})"), status::OK);
    }

    /// fmi2SetDebugLogging; a NULL category array with a count is bad input.
    pub(super) fn set_debug_logging(&mut self, call: &Call) {
        let Call::SetDebugLogging {
            slot,
            on,
            categories,
            null_array,
        } = call
        else {
            return;
        };
        let texts: Vec<Option<CString>> = categories.iter().map(|t| c_text(t, &self.resources)).collect();
        let ptrs: Vec<*const c_char> = texts.iter().map(ptr_of).collect();
        let array = if *null_array { std::ptr::null() } else { ptrs.as_ptr() };
        let n = if *null_array { ptrs.len().max(1) } else { ptrs.len() };
        // SAFETY: n pointers behind `array` (or NULL, to be refused).
        let status = unsafe { (self.lib.functions.set_debug_logging)(self.component(*slot), *on, n, array) };
        let bad = (*null_array).then(|| "categories[] is NULL with nCategories > 0".to_string());
        self.judge(
            *slot,
            Func::SetDebugLogging,
            status,
            &|| format!("{call:?}"),
            Expect {
                bad_input: bad,
                ..Expect::default()
            },
        );
    }

    /// fmi2SetupExperiment; accepted, it sets the host's time to the start.
    pub(super) fn setup_experiment(&mut self, call: &Call) {
        let Call::SetupExperiment {
            slot,
            tolerance,
            start,
            stop,
        } = call
        else {
            return;
        };
        // SAFETY: plain values.
        let status = unsafe {
            (self.lib.functions.setup_experiment)(
                self.component(*slot),
                tolerance.is_some() as c_int,
                tolerance.unwrap_or(0.0),
                *start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        };
        self.judge(
            *slot,
            Func::SetupExperiment,
            status,
            &|| format!("{call:?}"),
            Expect::default(),
        );
        if accepted(status) {
            self.set_time(*slot, *start);
        }
    }

    /// A mode change of the instance alone: fmi2EnterInitializationMode,
    /// fmi2ExitInitializationMode, fmi2Terminate, fmi2Reset (accepted, it
    /// sets the host's time back to 0).
    pub(super) fn simple(&mut self, call: &Call, slot: Slot, func: Func) {
        let f = &self.lib.functions;
        let function = match func {
            Func::EnterInitializationMode => f.enter_initialization_mode,
            Func::ExitInitializationMode => f.exit_initialization_mode,
            Func::Terminate => f.terminate,
            _ => f.reset,
        };
        // SAFETY: a live instance or NULL.
        let status = unsafe { function(self.component(slot)) };
        self.judge(slot, func, status, &|| format!("{call:?}"), Expect::default());
        if func == Func::Reset && accepted(status) {
            self.set_time(slot, 0.0);
        }
    }

    /// fmi2DoStep from the host's time (or the call's); a step size that is
    /// negative or not finite, or a time that is not finite, is bad input.
    /// Accepted, it moves the host's time to t + h.
    pub(super) fn do_step(&mut self, call: &Call) {
        let Call::DoStep {
            slot,
            time,
            h,
            no_prior,
        } = call
        else {
            return;
        };
        let t = match time {
            StepTime::Current => self.time_of(*slot),
            StepTime::Value(v) => *v,
        };
        // SAFETY: plain values.
        let status = unsafe { (self.lib.functions.do_step)(self.component(*slot), t, *h, *no_prior) };
        let bad = if !h.is_finite() || *h < 0.0 {
            Some(format!("communicationStepSize = {h:e}"))
        } else if !t.is_finite() {
            Some(format!("currentCommunicationPoint = {t:e}"))
        } else {
            None
        };
        self.judge(
            *slot,
            Func::DoStep,
            status,
            &|| format!("{call:?} at t = {t:e}"),
            Expect {
                bad_input: bad,
                ..Expect::default()
            },
        );
        if accepted(status) {
            self.set_time(*slot, t + h);
        }
    }
}
