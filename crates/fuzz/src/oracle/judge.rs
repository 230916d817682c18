//! Judging one FMI call from its function, the state the host believes the
//! instance is in, and the status it returned.

use super::state_machine::{accepted, capability, forbidden_ok, Func, State};
use super::Category;

/// What the oracles should know of a call beyond its function and status.
#[derive(Debug, Default)]
pub struct Expect {
    /// Variables the table's footnotes forbid setting now.
    pub forbidden_vars: Option<String>,
    /// Why the call should have been refused whatever the state.
    pub bad_input: Option<String>,
    /// The state and time \[s\] an fmi2SetFMUstate restores.
    pub restored: Option<(State, f64)>,
}

/// The judgement of one call.
#[derive(Debug, Default)]
pub struct Verdict {
    /// The findings, in the order they are reported.
    pub findings: Vec<(Category, String)>,
    /// The FMU accepted what it should have refused: the host no longer
    /// knows its state ([`State::Unknown`]).
    pub lost: bool,
}

/// Judge a call of `func` in `state` that returned `status`. `what`
/// describes the call for the findings' texts; `capable` tells whether the
/// model description sets a `<CoSimulation>` capability flag. The findings,
/// in this order: a status that is no `fmi2Status`; a call the table forbids
/// in `state`, or one whose capability flag is false, or a set of variables
/// the table's footnotes forbid ([`Expect::forbidden_vars`]), answered OK;
/// bad input ([`Expect::bad_input`]) answered OK.
pub fn call(
    func: Func,
    state: State,
    status: i32,
    capable: &dyn Fn(&str) -> bool,
    expect: &Expect,
    what: &dyn Fn() -> String,
) -> Verdict {
    let mut verdict = Verdict::default();
    if !(0..=5).contains(&status) {
        verdict.findings.push((
            Category::BadInputOk,
            format!("{} in {state:?} returned {status}, which is no fmi2Status", what()),
        ));
    }
    let missing = capability(func).filter(|flag| !capable(flag));
    if let Some(why) = forbidden_ok(func, state, status, missing, expect.forbidden_vars.as_deref()) {
        verdict
            .findings
            .push((Category::ForbiddenOk, format!("{} answered {status}: {why}", what())));
        verdict.lost = true;
    }
    if accepted(status) {
        if let Some(why) = &expect.bad_input {
            verdict
                .findings
                .push((Category::BadInputOk, format!("{} answered {status}: {why}", what())));
            verdict.lost = true;
        }
    }
    verdict
}

/// Why an instance fmi2Instantiate returned should not exist: a wrong (or
/// NULL) GUID, or an `fmuType` other than fmi2CoSimulation (the fuzzer
/// drives Co-Simulation only). None for a right request.
pub fn instantiated(right_guid: bool, fmu_type: i32) -> Option<&'static str> {
    if !right_guid {
        Some("a wrong GUID")
    } else if fmu_type != 1 {
        Some("fmuType is not fmi2CoSimulation (the FMU has no Model Exchange)")
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::super::state_machine::status;
    use super::*;

    /// An FMU that answers fmi2OK to everything, judged call by call.
    #[test]
    fn a_yes_man_is_judged() {
        let all = |_: &str| true;
        let none = |_: &str| false;
        let what = || "the call".to_string();
        let ok = status::OK;
        // allowed, clean
        let v = call(Func::DoStep, State::StepComplete, ok, &all, &Expect::default(), &what);
        assert!(v.findings.is_empty() && !v.lost, "{v:?}");
        // forbidden in the state
        let v = call(Func::DoStep, State::Instantiated, ok, &all, &Expect::default(), &what);
        assert_eq!(v.findings.len(), 1);
        assert_eq!(v.findings[0].0, Category::ForbiddenOk);
        assert!(v.lost);
        // a capability the model description does not claim
        let v = call(
            Func::GetFMUstate,
            State::StepComplete,
            ok,
            &none,
            &Expect::default(),
            &what,
        );
        assert!(v.findings[0].1.contains("canGetAndSetFMUstate"), "{v:?}");
        // refused: nothing to say, whatever was asked
        let bad = Expect {
            bad_input: Some("a NULL array".into()),
            ..Expect::default()
        };
        let v = call(Func::Get, State::Instantiated, status::ERROR, &all, &bad, &what);
        assert!(v.findings.is_empty() && !v.lost, "{v:?}");
        // accepted bad input, and a status that is none: two findings, in order
        let v = call(Func::Get, State::StepComplete, 1, &all, &bad, &what);
        assert_eq!(v.findings.len(), 1);
        assert_eq!(v.findings[0].0, Category::BadInputOk);
        let v = call(Func::Get, State::StepComplete, 7, &all, &bad, &what);
        assert_eq!(v.findings.len(), 1, "7 is no status, and not an acceptance either");
        assert!(v.findings[0].1.contains("no fmi2Status"), "{v:?}");
        assert_eq!(instantiated(false, 1), Some("a wrong GUID"));
        assert!(instantiated(true, 0).is_some());
        assert_eq!(instantiated(true, 1), None);
    }
}
