//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4 §4.2.4) as an explicit
//! table: which function may be called in which state, and where a call leads.
//!
//! `StepInProgress` and `StepCanceled` exist for completeness: this export layer
//! steps synchronously, so an instance never rests in them.

/// The states of a Co-Simulation slave after instantiation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MachineState {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Ready for fmi2DoStep.
    StepComplete,
    /// An asynchronous step is running (never entered here).
    StepInProgress,
    /// fmi2DoStep returned fmi2Discard.
    StepFailed,
    /// fmi2CancelStep was called (never entered here).
    StepCanceled,
    /// After fmi2Terminate.
    Terminated,
    /// A function returned fmi2Error.
    Error,
    /// A function returned fmi2Fatal.
    Fatal,
}

impl MachineState {
    /// Every state, for exhaustive tests.
    pub const ALL: [MachineState; 9] = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::StepInProgress,
        MachineState::StepFailed,
        MachineState::StepCanceled,
        MachineState::Terminated,
        MachineState::Error,
        MachineState::Fatal,
    ];

    const fn bit(self) -> u16 {
        1 << (self as u16)
    }

    /// A stable tag for serialized FMU states.
    pub(crate) fn to_tag(self) -> u8 {
        self as u8
    }

    /// Inverse of [`MachineState::to_tag`].
    pub(crate) fn from_tag(tag: u8) -> Option<Self> {
        Self::ALL.get(tag as usize).copied()
    }
}

/// The FMI functions that act on an instance (Co-Simulation plus the Model
/// Exchange ones we export only to refuse them).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetValues,
    SetValues,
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
    GetStatus,
    ModelExchangeOnly,
}

impl Function {
    /// Every function, for exhaustive tests.
    pub const ALL: [Function; 22] = [
        Function::SetDebugLogging,
        Function::FreeInstance,
        Function::SetupExperiment,
        Function::EnterInitializationMode,
        Function::ExitInitializationMode,
        Function::Terminate,
        Function::Reset,
        Function::GetValues,
        Function::SetValues,
        Function::GetFMUstate,
        Function::SetFMUstate,
        Function::FreeFMUstate,
        Function::SerializedFMUstateSize,
        Function::SerializeFMUstate,
        Function::DeSerializeFMUstate,
        Function::GetDirectionalDerivative,
        Function::SetRealInputDerivatives,
        Function::GetRealOutputDerivatives,
        Function::DoStep,
        Function::CancelStep,
        Function::GetStatus,
        Function::ModelExchangeOnly,
    ];

    /// The set of states in which the function may be called (the standard's
    /// table; fmi2Get*/fmi2Set* of individual variables are further restricted
    /// by causality and variability in the variable table).
    const fn allowed_mask(self) -> u16 {
        use MachineState as S;
        let free = S::Instantiated.bit()
            | S::InitializationMode.bit()
            | S::StepComplete.bit()
            | S::StepFailed.bit()
            | S::StepCanceled.bit()
            | S::Terminated.bit()
            | S::Error.bit();
        let get = S::InitializationMode.bit()
            | S::StepComplete.bit()
            | S::StepFailed.bit()
            | S::StepCanceled.bit()
            | S::Terminated.bit()
            | S::Error.bit();
        match self {
            Function::SetDebugLogging => free | S::StepInProgress.bit(),
            // FreeInstance is also honoured in Fatal: it is the only way to
            // release the memory, and the instance is not used afterwards.
            Function::FreeInstance => free | S::Fatal.bit(),
            Function::SetupExperiment | Function::EnterInitializationMode => S::Instantiated.bit(),
            Function::ExitInitializationMode => S::InitializationMode.bit(),
            Function::Terminate => S::StepComplete.bit() | S::StepFailed.bit(),
            Function::Reset => free,
            Function::GetValues => get,
            Function::SetValues => S::Instantiated.bit() | S::InitializationMode.bit() | S::StepComplete.bit(),
            Function::GetFMUstate
            | Function::SetFMUstate
            | Function::FreeFMUstate
            | Function::SerializedFMUstateSize
            | Function::SerializeFMUstate
            | Function::DeSerializeFMUstate => free,
            Function::GetDirectionalDerivative => get,
            Function::SetRealInputDerivatives => {
                S::Instantiated.bit() | S::InitializationMode.bit() | S::StepComplete.bit()
            }
            Function::GetRealOutputDerivatives => {
                S::StepComplete.bit()
                    | S::StepFailed.bit()
                    | S::StepCanceled.bit()
                    | S::Terminated.bit()
                    | S::Error.bit()
            }
            Function::DoStep => S::StepComplete.bit(),
            Function::CancelStep => S::StepInProgress.bit(),
            Function::GetStatus => {
                S::StepComplete.bit() | S::StepInProgress.bit() | S::StepFailed.bit() | S::Terminated.bit()
            }
            // Model Exchange functions are never legal on a Co-Simulation slave.
            Function::ModelExchangeOnly => 0,
        }
    }

    /// May this function be called in `state`?
    pub fn allowed_in(self, state: MachineState) -> bool {
        self.allowed_mask() & state.bit() != 0
    }

    /// The state after a *successful* call made in `state` (None: unchanged).
    pub(crate) fn next_state(self, _state: MachineState) -> Option<MachineState> {
        match self {
            Function::EnterInitializationMode => Some(MachineState::InitializationMode),
            Function::ExitInitializationMode => Some(MachineState::StepComplete),
            Function::Terminate => Some(MachineState::Terminated),
            Function::Reset => Some(MachineState::Instantiated),
            _ => None,
        }
    }
}

/// The state an instance moves to when a call returns `status` (FMI 2.0.4
/// §2.1.3: after fmi2Error the instance needs fmi2Reset, fmi2SetFMUstate or
/// fmi2FreeInstance; after fmi2Fatal only fmi2FreeInstance; fmi2Discard from
/// fmi2DoStep leaves the slave in StepFailed).
pub(crate) fn state_after_status(
    current: MachineState,
    function: Function,
    status: crate::fmi2::types::fmi2Status,
) -> MachineState {
    use crate::fmi2::types::fmi2Status as St;
    match status {
        St::fmi2Fatal => MachineState::Fatal,
        // An error never lifts a Fatal instance.
        St::fmi2Error if current == MachineState::Fatal => MachineState::Fatal,
        St::fmi2Error => MachineState::Error,
        St::fmi2Discard if function == Function::DoStep => MachineState::StepFailed,
        _ => current,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::types::fmi2Status;

    /// The standard's table, written out a second time in its own layout
    /// (rows = functions, columns = states in the order of `MachineState::ALL`:
    /// inst, init, stepComplete, stepInProgress, stepFailed, stepCanceled,
    /// terminated, error, fatal), so that a slip in the bit masks shows up.
    #[test]
    fn table_matches_the_standard_layout() {
        #[rustfmt::skip]
        let rows: [(Function, [u8; 9]); 22] = [
            (Function::SetDebugLogging,          [1, 1, 1, 1, 1, 1, 1, 1, 0]),
            (Function::FreeInstance,             [1, 1, 1, 0, 1, 1, 1, 1, 1]),
            (Function::SetupExperiment,          [1, 0, 0, 0, 0, 0, 0, 0, 0]),
            (Function::EnterInitializationMode,  [1, 0, 0, 0, 0, 0, 0, 0, 0]),
            (Function::ExitInitializationMode,   [0, 1, 0, 0, 0, 0, 0, 0, 0]),
            (Function::Terminate,                [0, 0, 1, 0, 1, 0, 0, 0, 0]),
            (Function::Reset,                    [1, 1, 1, 0, 1, 1, 1, 1, 0]),
            (Function::GetValues,                [0, 1, 1, 0, 1, 1, 1, 1, 0]),
            (Function::SetValues,                [1, 1, 1, 0, 0, 0, 0, 0, 0]),
            (Function::GetFMUstate,              [1, 1, 1, 0, 1, 1, 1, 1, 0]),
            (Function::SetFMUstate,              [1, 1, 1, 0, 1, 1, 1, 1, 0]),
            (Function::FreeFMUstate,             [1, 1, 1, 0, 1, 1, 1, 1, 0]),
            (Function::SerializedFMUstateSize,   [1, 1, 1, 0, 1, 1, 1, 1, 0]),
            (Function::SerializeFMUstate,        [1, 1, 1, 0, 1, 1, 1, 1, 0]),
            (Function::DeSerializeFMUstate,      [1, 1, 1, 0, 1, 1, 1, 1, 0]),
            (Function::GetDirectionalDerivative, [0, 1, 1, 0, 1, 1, 1, 1, 0]),
            (Function::SetRealInputDerivatives,  [1, 1, 1, 0, 0, 0, 0, 0, 0]),
            (Function::GetRealOutputDerivatives, [0, 0, 1, 0, 1, 1, 1, 1, 0]),
            (Function::DoStep,                   [0, 0, 1, 0, 0, 0, 0, 0, 0]),
            (Function::CancelStep,               [0, 0, 0, 1, 0, 0, 0, 0, 0]),
            (Function::GetStatus,                [0, 0, 1, 1, 1, 0, 1, 0, 0]),
            (Function::ModelExchangeOnly,        [0, 0, 0, 0, 0, 0, 0, 0, 0]),
        ];
        assert_eq!(rows.len(), Function::ALL.len());
        for (function, row) in rows {
            for (state, allowed) in MachineState::ALL.iter().zip(row) {
                assert_eq!(function.allowed_in(*state), allowed == 1, "{function:?} in {state:?}");
            }
        }
    }

    #[test]
    fn errors_move_to_error_and_fatal_is_final() {
        for state in MachineState::ALL {
            for function in Function::ALL {
                let after_error = state_after_status(state, function, fmi2Status::fmi2Error);
                let expected = if state == MachineState::Fatal {
                    MachineState::Fatal
                } else {
                    MachineState::Error
                };
                assert_eq!(after_error, expected);
                assert_eq!(
                    state_after_status(state, function, fmi2Status::fmi2Fatal),
                    MachineState::Fatal
                );
                assert_eq!(state_after_status(state, function, fmi2Status::fmi2OK), state);
            }
        }
        assert_eq!(
            state_after_status(MachineState::StepComplete, Function::DoStep, fmi2Status::fmi2Discard),
            MachineState::StepFailed
        );
    }

    #[test]
    fn reset_is_allowed_everywhere_but_fatal_and_in_progress() {
        for state in MachineState::ALL {
            let expected = !matches!(state, MachineState::Fatal | MachineState::StepInProgress);
            assert_eq!(Function::Reset.allowed_in(state), expected, "{state:?}");
        }
    }

    #[test]
    fn tags_round_trip() {
        for state in MachineState::ALL {
            assert_eq!(MachineState::from_tag(state.to_tag()), Some(state));
        }
        assert_eq!(MachineState::from_tag(200), None);
    }
}
