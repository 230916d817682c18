//! The exported `fmi2*` symbols of one FMU, produced by a macro.
//!
//! Each thin cdylib crate under `fmus/` invokes
//! [`export_fmi2_cosimulation!`](crate::export_fmi2_cosimulation) once with
//! its model type, so that every FMU exports exactly one set of symbols and
//! no library exports any. Each function only forwards to the generic
//! implementation in [`crate::fmi2::ffi`], which holds the panic boundary, the
//! NULL checks and the state machine.
//!
//! The 34 Co-Simulation and common functions of FMI 2.0 are exported, plus
//! the 10 Model Exchange functions (refused with fmi2Error and a log line),
//! because some importers resolve every symbol and crash on a missing one.
//!
//! `cargo xtask codegen` writes `include/quadrotor_fmu_fmi2.h` with cbindgen
//! from the functions between the `BEGIN`/`END` markers below (the macro's
//! body with `ExportedModel` standing for the model), so the C header and the
//! symbols come from this one text.

/// Export the FMI 2.0 Co-Simulation entry points for `$model` (a type that
/// implements [`FmuModel`](crate::FmuModel)). Invoke once, at the root of a
/// `cdylib` crate:
///
/// ```ignore
/// fmi_export::export_fmi2_cosimulation!(quadrotor_plant::Quadrotor);
/// ```
#[macro_export]
macro_rules! export_fmi2_cosimulation {
    ($model:ty) => {
        /// The exported `fmi2*` functions of this FMU.
        #[doc(hidden)]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub mod fmi2_entry_points {
            use std::os::raw::{c_char, c_int, c_void};
            use $crate::fmi2::ffi;
            use $crate::fmi2::types::*;

            type ExportedModel = $model;

            // BEGIN ENTRY POINTS
            /// Returns "default".
            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                ffi::TYPES_PLATFORM.as_ptr()
            }

            /// Returns "2.0".
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                ffi::VERSION.as_ptr()
            }

            /// Switches debug logging on or off for the given categories (all when nCategories is 0).
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                loggingOn: fmi2Boolean,
                nCategories: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                ffi::set_debug_logging::<ExportedModel>(c, loggingOn, nCategories, categories)
            }

            /// Creates an instance; NULL (with a log line) on any fault.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instanceName: fmi2String,
                fmuType: c_int,
                fmuGUID: fmi2String,
                fmuResourceLocation: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                loggingOn: fmi2Boolean,
            ) -> fmi2Component {
                ffi::instantiate::<ExportedModel>(
                    instanceName,
                    fmuType,
                    fmuGUID,
                    fmuResourceLocation,
                    functions,
                    visible,
                    loggingOn,
                )
            }

            /// Frees an instance.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                ffi::free_instance::<ExportedModel>(c)
            }

            /// Sets start and stop time.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                toleranceDefined: fmi2Boolean,
                tolerance: fmi2Real,
                startTime: fmi2Real,
                stopTimeDefined: fmi2Boolean,
                stopTime: fmi2Real,
            ) -> fmi2Status {
                ffi::setup_experiment::<ExportedModel>(
                    c,
                    toleranceDefined,
                    tolerance,
                    startTime,
                    stopTimeDefined,
                    stopTime,
                )
            }

            /// Enters initialization mode.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                ffi::enter_initialization_mode::<ExportedModel>(c)
            }

            /// Leaves initialization mode.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                ffi::exit_initialization_mode::<ExportedModel>(c)
            }

            /// Terminates the simulation run.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                ffi::terminate::<ExportedModel>(c)
            }

            /// Returns the instance to its just-instantiated values.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                ffi::reset::<ExportedModel>(c)
            }

            /// Reads Reals.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                ffi::get_real::<ExportedModel>(c, vr, nvr, value)
            }

            /// Reads Integers.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                ffi::get_integer::<ExportedModel>(c, vr, nvr, value)
            }

            /// Reads Booleans.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                ffi::get_boolean::<ExportedModel>(c, vr, nvr, value)
            }

            /// Reads Strings (valid until the next fmi2GetString on this instance).
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *mut fmi2String,
            ) -> fmi2Status {
                ffi::get_string::<ExportedModel>(c, vr, nvr, value)
            }

            /// Writes Reals (NaN and infinities refused).
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Real,
            ) -> fmi2Status {
                ffi::set_real::<ExportedModel>(c, vr, nvr, value)
            }

            /// Writes Integers.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Integer,
            ) -> fmi2Status {
                ffi::set_integer::<ExportedModel>(c, vr, nvr, value)
            }

            /// Writes Booleans.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2Boolean,
            ) -> fmi2Status {
                ffi::set_boolean::<ExportedModel>(c, vr, nvr, value)
            }

            /// Writes Strings.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                value: *const fmi2String,
            ) -> fmi2Status {
                ffi::set_string::<ExportedModel>(c, vr, nvr, value)
            }

            /// Saves the FMU state.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
                ffi::get_fmu_state::<ExportedModel>(c, FMUstate)
            }

            /// Restores a saved FMU state.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
                ffi::set_fmu_state::<ExportedModel>(c, FMUstate)
            }

            /// Frees a saved FMU state and sets the pointer to NULL.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
                ffi::free_fmu_state::<ExportedModel>(c, FMUstate)
            }

            /// Size in bytes of a serialized FMU state.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                ffi::serialized_fmu_state_size::<ExportedModel>(c, FMUstate, size)
            }

            /// Serializes an FMU state into bytes.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                FMUstate: fmi2FMUstate,
                serializedState: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                ffi::serialize_fmu_state::<ExportedModel>(c, FMUstate, serializedState, size)
            }

            /// Rebuilds an FMU state from bytes (checks format version and GUID).
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                serializedState: *const fmi2Byte,
                size: usize,
                FMUstate: *mut fmi2FMUstate,
            ) -> fmi2Status {
                ffi::deserialize_fmu_state::<ExportedModel>(c, serializedState, size, FMUstate)
            }

            /// Not provided (providesDirectionalDerivative = false): fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                vUnknown_ref: *const fmi2ValueReference,
                nUnknown: usize,
                vKnown_ref: *const fmi2ValueReference,
                nKnown: usize,
                dvKnown: *const fmi2Real,
                dvUnknown: *mut fmi2Real,
            ) -> fmi2Status {
                let _ = (vUnknown_ref, nUnknown, vKnown_ref, nKnown, dvKnown, dvUnknown);
                ffi::get_directional_derivative::<ExportedModel>(c)
            }

            /// Not provided (canInterpolateInputs = false): fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                order: *const fmi2Integer,
                value: *const fmi2Real,
            ) -> fmi2Status {
                let _ = (vr, nvr, order, value);
                ffi::set_real_input_derivatives::<ExportedModel>(c)
            }

            /// Not provided (maxOutputDerivativeOrder = 0): fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                order: *const fmi2Integer,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                let _ = (vr, nvr, order, value);
                ffi::get_real_output_derivatives::<ExportedModel>(c)
            }

            /// Advances the slave by one communication step.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                currentCommunicationPoint: fmi2Real,
                communicationStepSize: fmi2Real,
                noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
            ) -> fmi2Status {
                ffi::do_step::<ExportedModel>(
                    c,
                    currentCommunicationPoint,
                    communicationStepSize,
                    noSetFMUStatePriorToCurrentPoint,
                )
            }

            /// Not provided (no asynchronous steps): fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                ffi::cancel_step::<ExportedModel>(c)
            }

            /// fmi2Discard: no asynchronous step status exists.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: c_int, value: *mut fmi2Status) -> fmi2Status {
                ffi::get_status::<ExportedModel>(c, s, value)
            }

            /// fmi2LastSuccessfulTime; fmi2Discard for other kinds.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: c_int, value: *mut fmi2Real) -> fmi2Status {
                ffi::get_real_status::<ExportedModel>(c, s, value)
            }

            /// fmi2Discard: no integer status exists.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                s: c_int,
                value: *mut fmi2Integer,
            ) -> fmi2Status {
                ffi::get_integer_status::<ExportedModel>(c, s, value)
            }

            /// fmi2Terminated (always false); fmi2Discard for other kinds.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                s: c_int,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                ffi::get_boolean_status::<ExportedModel>(c, s, value)
            }

            /// fmi2Discard: no pending status exists.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                s: c_int,
                value: *mut fmi2String,
            ) -> fmi2Status {
                ffi::get_string_status::<ExportedModel>(c, s, value)
            }

            // ----- Model Exchange: refused (Co-Simulation only) ---------------------------

            /// Model Exchange only: fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                ffi::model_exchange_only::<ExportedModel>(c, "fmi2EnterEventMode")
            }

            /// Model Exchange only: fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, fmi2eventInfo: *mut c_void) -> fmi2Status {
                let _ = fmi2eventInfo;
                ffi::model_exchange_only::<ExportedModel>(c, "fmi2NewDiscreteStates")
            }

            /// Model Exchange only: fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                ffi::model_exchange_only::<ExportedModel>(c, "fmi2EnterContinuousTimeMode")
            }

            /// Model Exchange only: fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
                enterEventMode: *mut fmi2Boolean,
                terminateSimulation: *mut fmi2Boolean,
            ) -> fmi2Status {
                let _ = (
                    noSetFMUStatePriorToCurrentPoint,
                    enterEventMode,
                    terminateSimulation,
                );
                ffi::model_exchange_only::<ExportedModel>(c, "fmi2CompletedIntegratorStep")
            }

            /// Model Exchange only: fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                let _ = time;
                ffi::model_exchange_only::<ExportedModel>(c, "fmi2SetTime")
            }

            /// Model Exchange only: fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                x: *const fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                let _ = (x, nx);
                ffi::model_exchange_only::<ExportedModel>(c, "fmi2SetContinuousStates")
            }

            /// Model Exchange only: fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                derivatives: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                let _ = (derivatives, nx);
                ffi::model_exchange_only::<ExportedModel>(c, "fmi2GetDerivatives")
            }

            /// Model Exchange only: fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                eventIndicators: *mut fmi2Real,
                ni: usize,
            ) -> fmi2Status {
                let _ = (eventIndicators, ni);
                ffi::model_exchange_only::<ExportedModel>(c, "fmi2GetEventIndicators")
            }

            /// Model Exchange only: fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                let _ = (x, nx);
                ffi::model_exchange_only::<ExportedModel>(c, "fmi2GetContinuousStates")
            }

            /// Model Exchange only: fmi2Error.
            ///
            /// # Safety
            /// Arguments as the FMI 2.0 standard prescribes.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                x_nominal: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                let _ = (x_nominal, nx);
                ffi::model_exchange_only::<ExportedModel>(c, "fmi2GetNominalsOfContinuousStates")
            }
            // END ENTRY POINTS
        }
    };
}
