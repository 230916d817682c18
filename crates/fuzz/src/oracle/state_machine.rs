//! The fuzzer's own model of the FMI 2.0 Co-Simulation state machine
//! (FMI 2.0.4 §4.2.4, the table "calling sequence of Co-Simulation C
//! functions"; §2.1.3 for what a returned status does to the instance),
//! written from the standard independently of the export layer's table: it
//! judges the FMU, so it must not share the FMU's mistakes.

use cosim::{Causality, ScalarVariable, Variability};

/// Where a Co-Simulation slave is in the standard's state machine, as the
/// host sees it from the statuses it got back.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// No instance (before fmi2Instantiate, after fmi2FreeInstance): only
    /// fmi2GetTypesPlatform, fmi2GetVersion and fmi2Instantiate.
    StartEnd,
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Between communication steps.
    StepComplete,
    /// fmi2DoStep returned fmi2Pending.
    StepInProgress,
    /// fmi2DoStep returned fmi2Discard.
    StepFailed,
    /// fmi2CancelStep was called in StepInProgress.
    StepCanceled,
    /// After fmi2Terminate.
    Terminated,
    /// A function returned fmi2Error.
    Error,
    /// A function returned fmi2Fatal.
    Fatal,
    /// The host no longer knows (the FMU accepted something it should not
    /// have): calls are not judged against the table until a known state
    /// returns (fmi2Reset, fmi2FreeInstance).
    Unknown,
}

/// The C functions of FMI 2.0 that act on an instance, as rows of the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Func {
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// fmi2GetReal, fmi2GetInteger, fmi2GetBoolean, fmi2GetString.
    Get,
    /// fmi2SetReal, fmi2SetInteger, fmi2SetBoolean, fmi2SetString.
    Set,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    /// fmi2GetStatus, fmi2GetRealStatus, fmi2GetIntegerStatus,
    /// fmi2GetBooleanStatus, fmi2GetStringStatus.
    GetStatus,
    /// A Model Exchange function (fmi2SetTime, fmi2EnterEventMode, …): never
    /// part of the Co-Simulation state machine.
    ModelExchange,
}

/// The table, one row per function, one character per state in the order
/// start/end, instantiated, initializationMode, stepComplete,
/// stepInProgress, stepFailed, stepCanceled, terminated, error, fatal
/// (`x` = may be called), as printed in the standard.
#[rustfmt::skip]
const TABLE: &[(Func, &str)] = &[
    (Func::SetDebugLogging,          ".xxxxxxxx."),
    (Func::Instantiate,              "x........."),
    (Func::FreeInstance,             ".xxx.xxxx."),
    (Func::SetupExperiment,          ".x........"),
    (Func::EnterInitializationMode,  ".x........"),
    (Func::ExitInitializationMode,   "..x......."),
    (Func::Terminate,                "...x.x...."),
    (Func::Reset,                    ".xxx.xxxx."),
    (Func::Get,                      "..xx.xxxx."),
    (Func::Set,                      ".xxx......"),
    (Func::GetFMUstate,              ".xxx.xxxx."),
    (Func::SetFMUstate,              ".xxx.xxxx."),
    (Func::FreeFMUstate,             ".xxx.xxxx."),
    (Func::SerializedFMUstateSize,   ".xxx.xxxx."),
    (Func::SerializeFMUstate,        ".xxx.xxxx."),
    (Func::DeSerializeFMUstate,      ".xxx.xxxx."),
    (Func::GetDirectionalDerivative, "..xx.xxxx."),
    (Func::SetRealInputDerivatives,  ".xxx......"),
    (Func::GetRealOutputDerivatives, "...x.xxxx."),
    (Func::DoStep,                   "...x......"),
    (Func::CancelStep,               "....x....."),
    (Func::GetStatus,                "...xxx.x.."),
    (Func::ModelExchange,            ".........."),
];

fn column(state: State) -> Option<usize> {
    Some(match state {
        State::StartEnd => 0,
        State::Instantiated => 1,
        State::InitializationMode => 2,
        State::StepComplete => 3,
        State::StepInProgress => 4,
        State::StepFailed => 5,
        State::StepCanceled => 6,
        State::Terminated => 7,
        State::Error => 8,
        State::Fatal => 9,
        State::Unknown => return None,
    })
}

/// May the host call `func` in `state`? None when the state is unknown.
pub fn permitted(func: Func, state: State) -> Option<bool> {
    let col = column(state)?;
    let row = TABLE
        .iter()
        .find(|(f, _)| *f == func)
        .map(|(_, r)| r.as_bytes())
        .expect("every function has a row");
    Some(row[col] == b'x')
}

/// A capability flag of `<CoSimulation>` a function needs (the standard:
/// the function must not be called when the flag is false or absent).
pub fn capability(func: Func) -> Option<&'static str> {
    match func {
        Func::GetFMUstate | Func::SetFMUstate | Func::FreeFMUstate => Some("canGetAndSetFMUstate"),
        Func::SerializedFMUstateSize | Func::SerializeFMUstate | Func::DeSerializeFMUstate => {
            Some("canSerializeFMUstate")
        }
        Func::GetDirectionalDerivative => Some("providesDirectionalDerivative"),
        Func::SetRealInputDerivatives => Some("canInterpolateInputs"),
        Func::CancelStep => Some("canRunAsynchronuously"),
        _ => None,
    }
}

/// The `initial` of a variable: as written, else the standard's default for
/// its causality and variability (FMI 2.0.4 §2.2.7, the table of
/// combinations).
pub fn initial(v: &ScalarVariable) -> &str {
    if let Some(i) = v.initial.as_deref() {
        return i;
    }
    match (v.causality, v.variability) {
        (_, Variability::Constant) => "exact",
        (Causality::Parameter, _) => "exact",
        (Causality::CalculatedParameter, _) => "calculated",
        (Causality::Input, _) | (Causality::Independent, _) => "none",
        (Causality::Output, _) | (Causality::Local, _) => "calculated",
    }
}

/// May this variable be set in `state` (footnotes 1-3 of the table:
/// instantiated — variability ≠ constant with initial exact or approx;
/// initialization mode — variability ≠ constant with initial exact, or an
/// input; step complete — an input or a tunable parameter)?
pub fn settable(v: &ScalarVariable, state: State) -> bool {
    let init = initial(v);
    let not_constant = v.variability != Variability::Constant;
    match state {
        State::Instantiated => not_constant && (init == "exact" || init == "approx"),
        State::InitializationMode => not_constant && (init == "exact" || v.causality == Causality::Input),
        State::StepComplete => {
            v.causality == Causality::Input
                || (v.causality == Causality::Parameter && v.variability == Variability::Tunable)
        }
        _ => false,
    }
}

/// `fmi2Status` values.
pub mod status {
    /// fmi2OK.
    pub const OK: i32 = 0;
    /// fmi2Warning.
    pub const WARNING: i32 = 1;
    /// fmi2Discard.
    pub const DISCARD: i32 = 2;
    /// fmi2Error.
    pub const ERROR: i32 = 3;
    /// fmi2Fatal.
    pub const FATAL: i32 = 4;
    /// fmi2Pending.
    pub const PENDING: i32 = 5;
}

/// Did the FMU accept the call (fmi2OK, or fmi2Warning: "the computation
/// can continue")?
pub fn accepted(status: i32) -> bool {
    status == status::OK || status == status::WARNING
}

/// The state after `func` returned `status` in `state` (§2.1.3 and the
/// transitions of §4.2.4). `restored` is the state an fmi2SetFMUstate
/// brings back (the state in which the FMU state was taken). An
/// out-of-range status leaves the host not knowing.
pub fn next_state(func: Func, state: State, status: i32, restored: Option<State>) -> State {
    if state == State::Unknown && !matches!(func, Func::Reset) {
        return State::Unknown;
    }
    match status {
        status::FATAL => State::Fatal,
        status::ERROR if state == State::Fatal => State::Fatal,
        status::ERROR if state == State::StartEnd => State::StartEnd,
        status::ERROR => State::Error,
        status::DISCARD if func == Func::DoStep => State::StepFailed,
        status::PENDING if func == Func::DoStep => State::StepInProgress,
        status::DISCARD | status::PENDING => state,
        status::OK | status::WARNING => match func {
            Func::EnterInitializationMode => State::InitializationMode,
            Func::ExitInitializationMode | Func::DoStep => State::StepComplete,
            Func::Terminate => State::Terminated,
            Func::Reset => State::Instantiated,
            Func::CancelStep => State::StepCanceled,
            Func::SetFMUstate => restored.unwrap_or(State::Unknown),
            Func::FreeInstance => State::StartEnd,
            _ => state,
        },
        _ => State::Unknown,
    }
}

/// Why a call of `func` answered `status` in `state` breaks the state
/// machine, if it does: the table forbids the function there, a capability
/// flag it needs (`missing_capability`) is false, or the table's footnotes
/// forbid setting the variables `unsettable` there. None when the call was
/// refused, or the state is unknown.
pub fn forbidden_ok(
    func: Func,
    state: State,
    status: i32,
    missing_capability: Option<&str>,
    unsettable: Option<&str>,
) -> Option<String> {
    if !accepted(status) {
        return None;
    }
    match permitted(func, state)? {
        false => Some(format!("{func:?} is not allowed in {state:?}")),
        true => match (missing_capability, unsettable) {
            (Some(flag), _) => Some(format!("{func:?} needs {flag} = true")),
            (None, Some(vars)) if func == Func::Set => Some(format!("{vars} may not be set in {state:?}")),
            _ => None,
        },
    }
}

/// The host's view of one instance through a sequence of calls and the
/// statuses they returned: the state it is in and every call the state
/// machine forbids that was answered OK (the table's own tests: the runner
/// keeps this view per instance slot, with the call's context).
#[cfg(test)]
#[derive(Debug, Clone)]
pub struct Host {
    /// The current state.
    pub state: State,
    /// The forbidden calls answered OK: (call number, why).
    pub violations: Vec<(usize, String)>,
    calls: usize,
}

#[cfg(test)]
impl Default for Host {
    fn default() -> Self {
        Host {
            state: State::StartEnd,
            violations: Vec::new(),
            calls: 0,
        }
    }
}

#[cfg(test)]
impl Host {
    /// Observe `func` returning `status` (for fmi2Instantiate: 0 for an
    /// instance, 3 for NULL). After a violation the state is unknown.
    pub fn observe(&mut self, func: Func, status: i32, restored: Option<State>) {
        let n = self.calls;
        self.calls += 1;
        if func == Func::Instantiate {
            self.state = if status == status::OK {
                State::Instantiated
            } else {
                State::StartEnd
            };
            return;
        }
        if let Some(why) = forbidden_ok(func, self.state, status, None, None) {
            self.violations.push((n, why));
            self.state = State::Unknown;
            return;
        }
        self.state = next_state(func, self.state, status, restored);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_has_ten_columns_and_each_function_one_row() {
        for (f, row) in TABLE {
            assert_eq!(row.len(), 10, "{f:?}");
            assert_eq!(TABLE.iter().filter(|(g, _)| g == f).count(), 1, "{f:?}");
        }
    }

    #[test]
    fn do_step_only_between_steps() {
        for s in [
            State::StartEnd,
            State::Instantiated,
            State::InitializationMode,
            State::StepFailed,
            State::Terminated,
            State::Error,
            State::Fatal,
        ] {
            assert_eq!(permitted(Func::DoStep, s), Some(false), "{s:?}");
        }
        assert_eq!(permitted(Func::DoStep, State::StepComplete), Some(true));
        assert_eq!(permitted(Func::DoStep, State::Unknown), None);
    }

    /// A hand-written sequence, as an FMU that answers fmi2OK to everything
    /// would answer it: each forbidden call is caught, the allowed ones not.
    #[test]
    fn a_yes_man_fmu_is_caught() {
        let mut host = Host::default();
        let ok = status::OK;
        host.observe(Func::DoStep, ok, None); // 0: no instance yet
        host.observe(Func::Instantiate, ok, None); // 1
        host.observe(Func::DoStep, ok, None); // 2: before initialization
        host.observe(Func::Reset, ok, None); // 3: back to Instantiated
        host.observe(Func::Get, ok, None); // 4: no get in Instantiated
        host.observe(Func::Reset, ok, None); // 5
        host.observe(Func::SetupExperiment, ok, None); // 6
        host.observe(Func::EnterInitializationMode, ok, None); // 7
        host.observe(Func::SetupExperiment, ok, None); // 8: too late
        host.observe(Func::Reset, ok, None); // 9
        host.observe(Func::EnterInitializationMode, ok, None); // 10
        host.observe(Func::ExitInitializationMode, ok, None); // 11
        host.observe(Func::DoStep, ok, None); // 12: fine
        host.observe(Func::DoStep, status::ERROR, None); // 13: refused: Error
        host.observe(Func::DoStep, ok, None); // 14: not after an error
        host.observe(Func::Reset, ok, None); // 15
        host.observe(Func::Terminate, ok, None); // 16: not in Instantiated
        host.observe(Func::Reset, ok, None); // 17
        host.observe(Func::ModelExchange, ok, None); // 18: never
        let calls: Vec<usize> = host.violations.iter().map(|v| v.0).collect();
        assert_eq!(calls, [0, 2, 4, 8, 14, 16, 18], "{:?}", host.violations);
        // the same sequence answered fmi2Error where forbidden: clean
        let mut host = Host::default();
        host.observe(Func::Instantiate, ok, None);
        host.observe(Func::DoStep, status::ERROR, None);
        assert_eq!(host.state, State::Error);
        host.observe(Func::Get, ok, None);
        host.observe(Func::SetFMUstate, ok, Some(State::StepComplete));
        host.observe(Func::DoStep, ok, None);
        assert!(host.violations.is_empty(), "{:?}", host.violations);
        assert_eq!(
            forbidden_ok(Func::Set, State::StepComplete, ok, None, Some("mass")),
            Some("mass may not be set in StepComplete".into())
        );
        assert!(forbidden_ok(
            Func::SerializeFMUstate,
            State::Instantiated,
            ok,
            Some("canSerializeFMUstate"),
            None
        )
        .is_some());
    }

    #[test]
    fn errors_and_recovery() {
        let s = next_state(Func::Set, State::StepComplete, status::ERROR, None);
        assert_eq!(s, State::Error);
        assert_eq!(permitted(Func::DoStep, s), Some(false));
        assert_eq!(permitted(Func::Reset, s), Some(true));
        assert_eq!(next_state(Func::Reset, s, status::OK, None), State::Instantiated);
        assert_eq!(
            next_state(Func::SetFMUstate, s, status::OK, Some(State::StepComplete)),
            State::StepComplete
        );
        assert_eq!(next_state(Func::Reset, State::Fatal, status::ERROR, None), State::Fatal);
        assert_eq!(
            next_state(Func::DoStep, State::StepComplete, status::DISCARD, None),
            State::StepFailed
        );
    }
}
