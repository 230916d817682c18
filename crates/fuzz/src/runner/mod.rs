//! The runner: one case against a freshly `dlopen`ed library (the master's
//! [`FmiLibrary`]) with the master's C logger, every call judged by the
//! oracles ([`crate::oracle`]) against the host's view of each instance.
//!
//! The runner keeps what a careful host keeps: two instance slots with the
//! state the host believes each is in and the time it believes it at, four
//! FMU-state slots (who took each, in which state, at which time), two
//! buffers of serialized states (and whether they are still as the FMU wrote
//! them). One function per kind of call ([`lifecycle`], [`values`],
//! [`fmu_states`], [`optional`]) calls the FMU, says what the oracles should
//! expect, and hands the status to [`Runner::judge`].
//!
//! Aborts and hangs are the process's business: the campaign
//! ([`crate::campaign`]) runs the cases in child processes.

mod api;
mod fmu_states;
mod harness;
mod lifecycle;
pub(crate) mod logger;
mod optional;
mod values;

use std::ffi::{c_char, c_void, CString};
use std::path::{Path, PathBuf};

use cosim::library::{status_name, CallbackFunctions, Component, FmiLibrary, LogEnvironment};

use crate::files;
use crate::generation::{Call, Slot, Target, Text, BUFFER_SLOTS, INSTANCE_SLOTS, STATE_SLOTS};
use crate::oracle::judge::{self, Expect};
use crate::oracle::state_machine::{accepted, next_state, Func, State};
use crate::oracle::{CaseReport, Category, Finding};
use api::Extra;
pub use harness::Harness;

/// One instance slot.
struct Instance {
    component: Component,
    state: State,
    /// The time the host believes the FMU is at \[s\].
    time: f64,
    // Alive until after fmi2FreeInstance (the FMU may keep the pointers).
    _callbacks: Box<CallbackFunctions>,
    _env: Box<LogEnvironment>,
    _name: Option<CString>,
}

/// One FMU-state slot.
struct FmuState {
    ptr: *mut c_void,
    owner: Slot,
    taken_in: State,
    /// \[s\]
    time: f64,
}

/// One buffer of a serialized state.
struct Buffer {
    bytes: Vec<u8>,
    taken_in: State,
    /// \[s\]
    time: f64,
    /// As the FMU wrote it (not damaged, not cut short).
    pristine: bool,
}

/// A string argument as C sees it (None: NULL).
fn c_text(t: &Text, resources: &Path) -> Option<CString> {
    match t {
        Text::Bytes(b) => Some(CString::new(b.clone()).expect("generated texts have no NUL")),
        Text::Repeat(b, n) => Some(CString::new(vec![*b; *n]).expect("no NUL")),
        Text::Resource(name) => {
            Some(CString::new(resources.join(name).as_os_str().as_encoded_bytes()).expect("no NUL in the path"))
        }
        Text::Null => None,
    }
}

fn ptr_of(c: &Option<CString>) -> *const c_char {
    c.as_ref().map_or(std::ptr::null(), |c| c.as_ptr())
}

/// Runs one case against a loaded library.
struct Runner<'a, 't> {
    target: &'a Target,
    lib: &'a FmiLibrary,
    extra: Extra,
    resource_uri: CString,
    /// The extracted resources directory ([`Text::Resource`]).
    resources: PathBuf,
    instances: [Option<Instance>; INSTANCE_SLOTS],
    states: Vec<Option<FmuState>>,
    buffers: Vec<Option<Buffer>>,
    report: CaseReport,
    call_index: usize,
    trace: Option<&'t mut (dyn FnMut(&str) + 't)>,
}

impl Runner<'_, '_> {
    fn find(&mut self, category: Category, text: String) {
        self.report.findings.push(Finding {
            category,
            call: self.call_index,
            text,
        });
    }

    fn traced(&mut self, what: &dyn Fn() -> String, status: i32) {
        if let Some(t) = self.trace.as_mut() {
            t(&format!("  {} -> {}", what(), status_name(status)));
        }
    }

    fn component(&self, slot: Slot) -> Component {
        self.instances[slot as usize]
            .as_ref()
            .map_or(std::ptr::null_mut(), |i| i.component)
    }

    fn state_of(&self, slot: Slot) -> State {
        self.instances[slot as usize]
            .as_ref()
            .map_or(State::StartEnd, |i| i.state)
    }

    /// The time the host believes the instance in `slot` at \[s\] (0 for
    /// none).
    fn time_of(&self, slot: Slot) -> f64 {
        self.instances[slot as usize].as_ref().map_or(0.0, |i| i.time)
    }

    /// Set the host's time of the instance in `slot`, if any \[s\].
    fn set_time(&mut self, slot: Slot, time: f64) {
        if let Some(i) = self.instances[slot as usize].as_mut() {
            i.time = time;
        }
    }

    /// Judge a call on `slot` that returned `status` ([`judge::call`]), and
    /// move the host's view of the instance: the state the table says, or
    /// [`State::Unknown`] when the FMU accepted what it should have refused.
    fn judge(&mut self, slot: Slot, func: Func, status: i32, what: &dyn Fn() -> String, expect: Expect) {
        self.report.calls += 1;
        self.traced(what, status);
        let state = self.state_of(slot);
        let target = self.target;
        let verdict = judge::call(func, state, status, &|flag| target.capable(flag), &expect, what);
        for (category, text) in verdict.findings {
            self.find(category, text);
        }
        if let Some(inst) = self.instances[slot as usize].as_mut() {
            let next = next_state(func, state, status, expect.restored.map(|r| r.0));
            inst.state = if verdict.lost { State::Unknown } else { next };
            if accepted(status) {
                if let Some((_, t)) = expect.restored {
                    inst.time = t;
                }
            }
        }
    }

    /// One call of the case.
    fn step(&mut self, call: &Call) {
        match call {
            Call::Instantiate { .. } => self.instantiate(call),
            Call::FreeInstance { slot } => self.free_instance(*slot),
            Call::SetDebugLogging { .. } => self.set_debug_logging(call),
            Call::SetupExperiment { .. } => self.setup_experiment(call),
            Call::EnterInitializationMode { slot } => self.simple(call, *slot, Func::EnterInitializationMode),
            Call::ExitInitializationMode { slot } => self.simple(call, *slot, Func::ExitInitializationMode),
            Call::Terminate { slot } => self.simple(call, *slot, Func::Terminate),
            Call::Reset { slot } => self.simple(call, *slot, Func::Reset),
            Call::Get { slot, kind, vrs, null } => self.get(call, *slot, *kind, vrs, *null),
            Call::Set {
                slot,
                vrs,
                values,
                null,
            } => self.set(call, *slot, vrs, values, *null),
            Call::DoStep { .. } => self.do_step(call),
            Call::GetFmuState { slot, state, null } => self.get_fmu_state(call, *slot, *state, *null),
            Call::SetFmuState { slot, state } => self.set_fmu_state(call, *slot, *state),
            Call::FreeFmuState { slot, state } => {
                // only a state this instance took
                if self.states[*state as usize].as_ref().is_none_or(|s| s.owner == *slot) {
                    self.free_state(*slot, *state);
                }
            }
            Call::Serialize {
                slot,
                state,
                buffer,
                delta,
            } => self.serialize(call, *slot, *state, *buffer, *delta),
            Call::Mutate { buffer, mutation } => self.mutate(call, *buffer, *mutation),
            Call::DeSerialize { slot, source, state } => self.deserialize(call, *slot, *source, *state),
            Call::Optional { slot, call: opt } => self.optional(call, *slot, opt),
            Call::ModelExchange { slot, call: me } => self.model_exchange(call, *slot, *me),
        }
    }

    /// Free what the case left: the instances (with their states), then the
    /// states whose instance is gone, through a NULL instance (which must be
    /// refused without touching the state).
    fn cleanup(&mut self) {
        for slot in 0..INSTANCE_SLOTS as Slot {
            if self.instances[slot as usize].is_some() {
                self.free_instance(slot);
            }
        }
        for k in 0..self.states.len() {
            if self.states[k].is_some() {
                let mut ptr = self.states[k].take().map_or(std::ptr::null_mut(), |s| s.ptr);
                // SAFETY: NULL instance: must be refused without touching ptr.
                let status = unsafe { (self.extra.free_fmu_state)(std::ptr::null_mut(), &mut ptr) };
                self.judge(
                    0,
                    Func::FreeFMUstate,
                    status,
                    &|| format!("fmi2FreeFMUstate(NULL, #{k})"),
                    Expect::default(),
                );
            }
        }
    }

    /// Report the log messages since the last call that quoted the marker.
    fn leaks(&mut self, during: &dyn Fn() -> String) {
        for leak in files::take_leaks() {
            self.find(
                Category::Leak,
                format!("{}: a log message quotes the planted marker: {leak}", during()),
            );
        }
    }
}

/// Run `calls` against `lib` (the oracles judge every call; see the module
/// documentation), then free what is left. `resource_uri` is what a valid
/// fmi2Instantiate passes, `resources` the directory it names (the hostile
/// files' home); `trace` receives each call and its status as it returns.
pub fn run_case<'t>(
    lib: &FmiLibrary,
    target: &Target,
    resource_uri: &str,
    resources: &Path,
    calls: &[Call],
    trace: Option<&'t mut (dyn FnMut(&str) + 't)>,
) -> Result<CaseReport, String> {
    let extra = Extra::resolve(lib)?;
    let mut runner = Runner {
        target,
        lib,
        extra,
        resource_uri: CString::new(resource_uri).map_err(|_| "the resource URI has a NUL")?,
        resources: resources.to_path_buf(),
        instances: [None, None],
        states: (0..STATE_SLOTS).map(|_| None).collect(),
        buffers: (0..BUFFER_SLOTS).map(|_| None).collect(),
        report: CaseReport::default(),
        call_index: 0,
        trace,
    };
    for (i, call) in calls.iter().enumerate() {
        runner.call_index = i;
        if let Some(t) = runner.trace.as_mut() {
            t(&format!("#{i} {call:?}"));
        }
        runner.step(call);
        runner.leaks(&|| format!("{call:?}"));
    }
    runner.call_index = calls.len();
    runner.cleanup();
    runner.leaks(&|| "cleanup".to_string());
    Ok(runner.report)
}
