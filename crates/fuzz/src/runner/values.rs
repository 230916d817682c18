//! fmi2Get* and fmi2Set* of every type, judged by the value oracles
//! ([`crate::oracle::values`]) before the call's own judgement.

use std::ffi::{c_char, c_int, CStr, CString};

use cosim::VarType;

use super::{c_text, ptr_of, Runner};
use crate::generation::{Call, NullArg, Slot, Values};
use crate::oracle::judge::Expect;
use crate::oracle::state_machine::{accepted, Func, State};
use crate::oracle::values;
use crate::oracle::Category;

impl Runner<'_, '_> {
    /// A value reference the model does not have, answered OK.
    fn invalid_vr_ok(&mut self, call: &Call, status: i32, state: State, kind: VarType, vrs: &[u32]) {
        let invalid = values::invalid_vrs(self.target, kind, vrs);
        if accepted(status) && !invalid.is_empty() {
            self.find(
                Category::InvalidVrOk,
                format!(
                    "{call:?} answered {status} in {state:?}: the model has no {} vr {invalid:?}",
                    kind.name()
                ),
            );
        }
    }

    /// `fmi2Get<kind>` of `vrs`; answered OK, what came back is judged too
    /// (non-finite Reals, Booleans neither 0 nor 1, NULL strings; each
    /// string returned is read to its end).
    pub(super) fn get(&mut self, call: &Call, slot: Slot, kind: VarType, vrs: &[u32], null: NullArg) {
        let f = self.lib.functions;
        let c = self.component(slot);
        let n = vrs.len();
        let vr_ptr = if null == NullArg::Vr {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let mut reals = vec![0.0f64; n];
        let mut ints = vec![0 as c_int; n];
        let mut strs: Vec<*const c_char> = vec![std::ptr::null(); n];
        let nul = null == NullArg::Value;
        // SAFETY: n entries behind every array (or NULL, to be refused).
        let status = unsafe {
            match kind {
                VarType::Real => (f.get_real)(
                    c,
                    vr_ptr,
                    n,
                    if nul { std::ptr::null_mut() } else { reals.as_mut_ptr() },
                ),
                VarType::Boolean => {
                    (f.get_boolean)(c, vr_ptr, n, if nul { std::ptr::null_mut() } else { ints.as_mut_ptr() })
                }
                VarType::String => {
                    (f.get_string)(c, vr_ptr, n, if nul { std::ptr::null_mut() } else { strs.as_mut_ptr() })
                }
                _ => (f.get_integer)(c, vr_ptr, n, if nul { std::ptr::null_mut() } else { ints.as_mut_ptr() }),
            }
        };
        let state = self.state_of(slot);
        let ok = accepted(status);
        self.invalid_vr_ok(call, status, state, kind, vrs);
        let mut bad = values::get_arguments(n, null).filter(|_| ok);
        if ok && null == NullArg::No {
            match kind {
                VarType::Real => {
                    let odd = values::non_finite(vrs, &reals);
                    if !odd.is_empty() {
                        self.find(
                            Category::NonFiniteOk,
                            format!("{call:?} answered {status} in {state:?} with {}", odd.join(", ")),
                        );
                    }
                }
                VarType::Boolean => bad = values::bad_boolean(&ints),
                VarType::String => {
                    for p in strs.iter().filter(|p| !p.is_null()) {
                        // SAFETY: the FMU returned a string valid until
                        // its next call; reading it is the check.
                        let _ = unsafe { CStr::from_ptr(*p) }.to_bytes().len();
                    }
                    let is_null: Vec<bool> = strs.iter().map(|p| p.is_null()).collect();
                    bad = values::null_string(vrs, &is_null);
                }
                _ => {}
            }
        }
        self.judge(
            slot,
            Func::Get,
            status,
            &|| format!("{call:?}"),
            Expect {
                bad_input: bad,
                ..Expect::default()
            },
        );
    }

    /// `fmi2Set<kind>` of `vrs`: bad input (NULL arrays and strings,
    /// non-finite Reals), variables the table's footnotes forbid setting
    /// now, inputs set in Instantiated (counted apart).
    pub(super) fn set(&mut self, call: &Call, slot: Slot, vrs: &[u32], values: &Values, null: NullArg) {
        let f = self.lib.functions;
        let c = self.component(slot);
        let n = vrs.len();
        let vr_ptr = if null == NullArg::Vr {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let nul = null == NullArg::Value;
        let kind;
        // SAFETY: n entries behind every array (or NULL, to be refused).
        let status = unsafe {
            match values {
                Values::Real(v) => {
                    kind = VarType::Real;
                    (f.set_real)(c, vr_ptr, n, if nul { std::ptr::null() } else { v.as_ptr() })
                }
                Values::Integer(v) => {
                    kind = VarType::Integer;
                    (f.set_integer)(c, vr_ptr, n, if nul { std::ptr::null() } else { v.as_ptr() })
                }
                Values::Boolean(v) => {
                    kind = VarType::Boolean;
                    (f.set_boolean)(c, vr_ptr, n, if nul { std::ptr::null() } else { v.as_ptr() })
                }
                Values::String(v) => {
                    kind = VarType::String;
                    let texts: Vec<Option<CString>> = v.iter().map(|t| c_text(t, &self.resources)).collect();
                    let ptrs: Vec<*const c_char> = texts.iter().map(ptr_of).collect();
                    (f.set_string)(c, vr_ptr, n, if nul { std::ptr::null() } else { ptrs.as_ptr() })
                }
            }
        };
        let state = self.state_of(slot);
        self.invalid_vr_ok(call, status, state, kind, vrs);
        let settable = values::settable_now(self.target, kind, vrs, state);
        if let (Some(inputs), true) = (&settable.early_inputs, accepted(status)) {
            self.find(
                Category::InputBeforeInit,
                format!(
                    "{call:?} answered {status} in Instantiated: input {inputs} (FMI 2.0.4 footnote 1: only initial exact/approx)"
                ),
            );
        }
        self.judge(
            slot,
            Func::Set,
            status,
            &|| format!("{call:?}"),
            Expect {
                forbidden_vars: settable.forbidden,
                bad_input: values::set_arguments(n, null, values),
                ..Expect::default()
            },
        );
    }
}
