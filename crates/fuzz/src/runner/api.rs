//! The functions of the FMI 2.0 API beyond the master's table
//! ([`cosim::library::Functions`]): FMU states, serialization, derivatives,
//! asynchronous steps, status queries and the Model Exchange functions a
//! Co-Simulation slave must refuse. Their types are the master's
//! ([`cosim::library`]): one set for the workspace's importers.

use cosim::library::{
    FmiLibrary, FnCompletedIntegratorStep, FnDeSerialize, FnDirectionalDerivative, FnGetArray, FnGetFmuState,
    FnGetOutputDerivatives, FnNewDiscreteStates, FnSerialize, FnSetContinuousStates, FnSetFmuState,
    FnSetInputDerivatives, FnSetTime, FnSimple, FnStateSize, FnStatus,
};

/// The functions of the FMI 2.0 API beyond the master's table.
#[derive(Clone, Copy)]
pub(super) struct Extra {
    pub(super) get_fmu_state: FnGetFmuState,
    pub(super) set_fmu_state: FnSetFmuState,
    pub(super) free_fmu_state: FnGetFmuState,
    pub(super) state_size: FnStateSize,
    pub(super) serialize: FnSerialize,
    pub(super) deserialize: FnDeSerialize,
    pub(super) directional_derivative: FnDirectionalDerivative,
    pub(super) set_input_derivatives: FnSetInputDerivatives,
    pub(super) get_output_derivatives: FnGetOutputDerivatives,
    pub(super) cancel_step: FnSimple,
    pub(super) status: [FnStatus; 5],
    pub(super) set_time: FnSetTime,
    pub(super) enter_event_mode: FnSimple,
    pub(super) new_discrete_states: FnNewDiscreteStates,
    pub(super) enter_continuous_time_mode: FnSimple,
    pub(super) completed_integrator_step: FnCompletedIntegratorStep,
    pub(super) set_continuous_states: FnSetContinuousStates,
    pub(super) get_derivatives: FnGetArray,
    pub(super) get_event_indicators: FnGetArray,
    pub(super) get_continuous_states: FnGetArray,
    pub(super) get_nominals: FnGetArray,
}

impl Extra {
    pub(super) fn resolve(lib: &FmiLibrary) -> Result<Extra, String> {
        macro_rules! sym {
            ($name:literal) => {
                // SAFETY: the type is the one fmi2FunctionTypes.h declares
                // for the symbol (statuses as c_int, enums as c_int, the
                // event-info struct as an opaque pointer).
                unsafe { lib.symbol($name) }.ok_or_else(|| format!("the library does not export {}", $name))?
            };
        }
        Ok(Extra {
            get_fmu_state: sym!("fmi2GetFMUstate"),
            set_fmu_state: sym!("fmi2SetFMUstate"),
            free_fmu_state: sym!("fmi2FreeFMUstate"),
            state_size: sym!("fmi2SerializedFMUstateSize"),
            serialize: sym!("fmi2SerializeFMUstate"),
            deserialize: sym!("fmi2DeSerializeFMUstate"),
            directional_derivative: sym!("fmi2GetDirectionalDerivative"),
            set_input_derivatives: sym!("fmi2SetRealInputDerivatives"),
            get_output_derivatives: sym!("fmi2GetRealOutputDerivatives"),
            cancel_step: sym!("fmi2CancelStep"),
            status: [
                sym!("fmi2GetStatus"),
                sym!("fmi2GetRealStatus"),
                sym!("fmi2GetIntegerStatus"),
                sym!("fmi2GetBooleanStatus"),
                sym!("fmi2GetStringStatus"),
            ],
            set_time: sym!("fmi2SetTime"),
            enter_event_mode: sym!("fmi2EnterEventMode"),
            new_discrete_states: sym!("fmi2NewDiscreteStates"),
            enter_continuous_time_mode: sym!("fmi2EnterContinuousTimeMode"),
            completed_integrator_step: sym!("fmi2CompletedIntegratorStep"),
            set_continuous_states: sym!("fmi2SetContinuousStates"),
            get_derivatives: sym!("fmi2GetDerivatives"),
            get_event_indicators: sym!("fmi2GetEventIndicators"),
            get_continuous_states: sym!("fmi2GetContinuousStates"),
            get_nominals: sym!("fmi2GetNominalsOfContinuousStates"),
        })
    }
}
