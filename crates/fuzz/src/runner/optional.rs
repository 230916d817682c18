//! The optional Co-Simulation functions (directional derivatives, input
//! and output derivatives, fmi2CancelStep, the status queries) and the
//! Model Exchange functions, which a Co-Simulation slave must refuse.

use std::ffi::c_int;

use super::Runner;
use crate::generation::{Call, ModelExchange, Optional, Slot};
use crate::oracle::judge::Expect;
use crate::oracle::state_machine::Func;

impl Runner<'_, '_> {
    /// An optional function: the state machine and the capability flags
    /// judge it.
    pub(super) fn optional(&mut self, call: &Call, slot: Slot, opt: &Optional) {
        let x = self.extra;
        let c = self.component(slot);
        let mut out = vec![0.0f64; 16];
        let func;
        // SAFETY: arrays hold the counts passed (at most 8 references).
        let status = unsafe {
            match opt {
                Optional::DirectionalDerivative(u, k) => {
                    func = Func::GetDirectionalDerivative;
                    let dv = vec![1.0f64; k.len()];
                    (x.directional_derivative)(
                        c,
                        u.as_ptr(),
                        u.len(),
                        k.as_ptr(),
                        k.len(),
                        dv.as_ptr(),
                        out.as_mut_ptr(),
                    )
                }
                Optional::SetRealInputDerivatives(v, o) => {
                    func = Func::SetRealInputDerivatives;
                    let values = vec![1.0f64; v.len()];
                    (x.set_input_derivatives)(c, v.as_ptr(), v.len(), o.as_ptr(), values.as_ptr())
                }
                Optional::GetRealOutputDerivatives(v, o) => {
                    func = Func::GetRealOutputDerivatives;
                    (x.get_output_derivatives)(c, v.as_ptr(), v.len(), o.as_ptr(), out.as_mut_ptr())
                }
                Optional::CancelStep => {
                    func = Func::CancelStep;
                    (x.cancel_step)(c)
                }
                Optional::Status(which, kind) => {
                    func = Func::GetStatus;
                    // big enough for any of fmi2Status, fmi2Real, fmi2Integer,
                    // fmi2Boolean, fmi2String
                    (x.status[*which as usize % 5])(c, *kind, out.as_mut_ptr().cast())
                }
            }
        };
        self.judge(slot, func, status, &|| format!("{call:?}"), Expect::default());
    }

    /// A Model Exchange function: forbidden in every Co-Simulation state.
    pub(super) fn model_exchange(&mut self, call: &Call, slot: Slot, me: ModelExchange) {
        let x = self.extra;
        let c = self.component(slot);
        let mut buf = vec![0.0f64; 16];
        let mut info = [0u64; 4];
        let (mut a, mut b) = (0 as c_int, 0 as c_int);
        // SAFETY: buffers are large enough for the counts passed (at most
        // 13 values; the event-info struct is 4 words at most).
        let status = unsafe {
            match me {
                ModelExchange::SetTime(t) => (x.set_time)(c, t),
                ModelExchange::EnterEventMode => (x.enter_event_mode)(c),
                ModelExchange::NewDiscreteStates => (x.new_discrete_states)(c, info.as_mut_ptr().cast()),
                ModelExchange::EnterContinuousTimeMode => (x.enter_continuous_time_mode)(c),
                ModelExchange::CompletedIntegratorStep => (x.completed_integrator_step)(c, 1, &mut a, &mut b),
                ModelExchange::SetContinuousStates(n) => (x.set_continuous_states)(c, buf.as_ptr(), n as usize),
                ModelExchange::GetDerivatives(n) => (x.get_derivatives)(c, buf.as_mut_ptr(), n as usize),
                ModelExchange::GetEventIndicators(n) => (x.get_event_indicators)(c, buf.as_mut_ptr(), n as usize),
                ModelExchange::GetContinuousStates(n) => (x.get_continuous_states)(c, buf.as_mut_ptr(), n as usize),
                ModelExchange::GetNominals(n) => (x.get_nominals)(c, buf.as_mut_ptr(), n as usize),
            }
        };
        buf.clear();
        self.judge(
            slot,
            Func::ModelExchange,
            status,
            &|| format!("{call:?}"),
            Expect::default(),
        );
    }
}
