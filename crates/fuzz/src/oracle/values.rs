//! The oracles on the values of fmi2Get* and fmi2Set*: value references,
//! what came back, what went in, and which variables may be set now.

use cosim::{Causality, ScalarVariable, VarType};

use super::state_machine::{settable, State};
use crate::generation::{NullArg, Target, Text, Values};

/// The value references in `vrs` the model has no variable of `kind`'s API
/// for.
pub fn invalid_vrs(target: &Target, kind: VarType, vrs: &[u32]) -> Vec<u32> {
    vrs.iter()
        .copied()
        .filter(|&v| target.find(kind, v).is_none())
        .collect()
}

/// Bad input to a get of `n` references whatever the state: a NULL array.
pub fn get_arguments(n: usize, null: NullArg) -> Option<String> {
    (n > 0 && null != NullArg::No).then(|| format!("a NULL {null:?} array with nvr = {n}"))
}

/// The non-finite Reals an fmi2GetReal handed out, as `vr = value`.
pub fn non_finite(vrs: &[u32], reals: &[f64]) -> Vec<String> {
    vrs.iter()
        .zip(reals)
        .filter(|(_, x)| !x.is_finite())
        .map(|(vr, x)| format!("vr {vr} = {x}"))
        .collect()
}

/// A Boolean an fmi2GetBoolean handed out that is neither fmi2True nor
/// fmi2False.
pub fn bad_boolean(values: &[i32]) -> Option<String> {
    values
        .iter()
        .find(|&&b| b != 0 && b != 1)
        .map(|v| format!("an fmi2Boolean {v} (neither fmi2True nor fmi2False)"))
}

/// A NULL among the strings an fmi2GetString handed out (the last one
/// named).
pub fn null_string(vrs: &[u32], is_null: &[bool]) -> Option<String> {
    vrs.iter()
        .zip(is_null)
        .rfind(|(_, &null)| null)
        .map(|(vr, _)| format!("a NULL string for vr {vr}"))
}

/// Bad input to a set of `n` references whatever the state: a NULL array, a
/// NULL string, a non-finite Real.
pub fn set_arguments(n: usize, null: NullArg, values: &Values) -> Option<String> {
    if n > 0 && null != NullArg::No {
        return Some(format!("a NULL {null:?} array with nvr = {n}"));
    }
    match values {
        Values::String(v) if v.iter().take(n).any(|t| *t == Text::Null) => Some("a NULL string".into()),
        Values::Real(v) if v.iter().any(|x| !x.is_finite()) => Some("a non-finite value".into()),
        _ => None,
    }
}

/// What the table's footnotes say of a set of `vrs` in `state`.
#[derive(Debug, Default, PartialEq)]
pub struct Settable {
    /// The variables that may not be set now (comma-separated names), for
    /// [`super::judge::Expect::forbidden_vars`].
    pub forbidden: Option<String>,
    /// The call sets only inputs, in Instantiated: FMI 2.0.4's footnote
    /// forbids it, FMI 3.0 and the importers do it
    /// ([`super::Category::InputBeforeInit`], counted apart); their names.
    pub early_inputs: Option<String>,
}

/// Which of `vrs` (of `kind`'s API) may not be set in `state`.
pub fn settable_now(target: &Target, kind: VarType, vrs: &[u32], state: State) -> Settable {
    let not_settable: Vec<&ScalarVariable> = vrs
        .iter()
        .filter_map(|&v| target.find(kind, v))
        .filter(|v| !settable(v, state))
        .collect();
    let names = |vars: &[&ScalarVariable]| vars.iter().map(|v| v.name.as_str()).collect::<Vec<_>>().join(", ");
    let early_inputs = state == State::Instantiated
        && !not_settable.is_empty()
        && not_settable.iter().all(|v| v.causality == Causality::Input);
    Settable {
        forbidden: (!not_settable.is_empty() && !early_inputs).then(|| names(&not_settable)),
        early_inputs: early_inputs.then(|| names(&not_settable)),
    }
}
