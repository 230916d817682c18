//! The generator's own tests: determinism, bounds, coverage of the API,
//! and its output pinned.

use std::path::Path;

use cosim::{ModelDescription, VarType};

use super::*;
use crate::oracle::state_machine::{next_state, permitted, settable, Func, State};

/// A small model with a variable of each API type and causality.
pub(crate) fn target() -> Target {
    let md = ModelDescription::parse(
        r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
             <CoSimulation modelIdentifier="M" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
             <ModelVariables>
               <ScalarVariable name="u" valueReference="1" causality="input"><Real start="600"/></ScalarVariable>
               <ScalarVariable name="y" valueReference="100" causality="output" initial="calculated"><Real/></ScalarVariable>
               <ScalarVariable name="m" valueReference="200" causality="parameter" variability="fixed" initial="exact"><Real start="1.5"/></ScalarVariable>
               <ScalarVariable name="k" valueReference="201" causality="parameter" variability="tunable"><Integer start="2"/></ScalarVariable>
               <ScalarVariable name="b" valueReference="202" causality="parameter" variability="fixed"><Boolean start="false"/></ScalarVariable>
               <ScalarVariable name="f" valueReference="203" causality="parameter" variability="fixed"><String start="map.json"/></ScalarVariable>
             </ModelVariables></fmiModelDescription>"#,
        Path::new("m.xml"),
    )
    .unwrap();
    Target::new(md)
}

/// FNV-1a over the `Debug` text of cases `0..n` of `seed`: (calls, hash).
fn digest(t: &Target, seed: u64, n: u64) -> (usize, u64) {
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    let mut calls = 0;
    for i in 0..n {
        let c = generate(t, seed, i);
        calls += c.len();
        for b in format!("{c:?}").bytes() {
            h ^= b as u64;
            h = h.wrapping_mul(0x100_0000_01b3);
        }
    }
    (calls, h)
}

/// The generator's output is part of every reproducer printed so far: the
/// first 2,000 cases of three seeds, as the generator gave them when it
/// lived in `cosim::fuzz` (measured there, with the same model), must not
/// move. A deliberate change of the generator changes these figures, and
/// says so in its commit: earlier reproducers then no longer replay.
#[test]
fn generation_is_pinned() {
    let t = target();
    for (seed, calls, hash) in [
        (0x15F0_22ED_C0DE_0015u64, 199_793, 0xf40d_3c4a_bf87_55e1u64),
        (1, 199_147, 0x97cd_ed3b_ec7e_1cfe),
        (0x15f0_0001_0000_0001, 200_768, 0x6606_b64c_1e55_bae8),
    ] {
        assert_eq!(digest(&t, seed, 2000), (calls, hash), "seed {seed:#x}");
    }
}

#[test]
fn generation_is_deterministic_and_bounded() {
    let t = target();
    for index in 0..200 {
        let a = generate(&t, 42, index);
        // compared as text: the hostile values include NaN, which is
        // not equal to itself
        let again = generate(&t, 42, index);
        assert_eq!(format!("{a:?}"), format!("{again:?}"), "case {index}");
        assert!((1..=MAX_CALLS as usize).contains(&a.len()));
    }
    assert_ne!(
        format!("{:?}", generate(&t, 42, 0)),
        format!("{:?}", generate(&t, 43, 0))
    );
    // every kind of call shows up over a few cases
    let all: Vec<Call> = (0..300).flat_map(|i| generate(&t, 7, i)).collect();
    let has = |p: &dyn Fn(&Call) -> bool| all.iter().any(p);
    assert!(has(&|c| matches!(
        c,
        Call::Instantiate {
            guid: Guid::Wrong(_),
            ..
        }
    )));
    assert!(has(&|c| matches!(c, Call::DoStep { h, .. } if h.is_nan())));
    assert!(has(&|c| matches!(c, Call::Mutate { .. })));
    assert!(has(&|c| matches!(c, Call::DeSerialize { .. })));
    assert!(has(&|c| matches!(
        c,
        Call::Set {
            values: Values::String(_),
            ..
        }
    )));
    assert!(has(&|c| matches!(c, Call::ModelExchange { .. })));
    // the hostile files, by relative and by absolute name
    assert!(has(&|c| matches!(
        c,
        Call::Set { values: Values::String(v), .. } if v.iter().any(|t| matches!(t, Text::Resource(_)))
    )));
    assert!(has(&|c| matches!(
        c,
        Call::Set { values: Values::String(v), .. } if v.contains(&Text::Bytes(b"/dev/zero".to_vec()))
    )));
}

/// The state machine and the table's footnotes on the model above: what a
/// host may call and set, state by state.
#[test]
fn the_oracle_flags_forbidden_calls_answered_ok() {
    let t = target();
    let mut state = State::Instantiated;
    // doStep in Instantiated
    assert_eq!(permitted(Func::DoStep, state), Some(false));
    // setting an output, and a fixed parameter after initialization
    let y = t.find(VarType::Real, 100).unwrap();
    let m = t.find(VarType::Real, 200).unwrap();
    let u = t.find(VarType::Real, 1).unwrap();
    assert!(settable(m, state));
    assert!(!settable(y, state));
    assert!(!settable(u, state), "an input has initial none: not in Instantiated");
    state = next_state(Func::EnterInitializationMode, state, 0, None);
    assert!(settable(u, state) && settable(m, state));
    state = next_state(Func::ExitInitializationMode, state, 0, None);
    assert_eq!(state, State::StepComplete);
    assert!(!settable(m, state), "fixed parameter after initialization");
    assert!(settable(t.find(VarType::Integer, 201).unwrap(), state), "tunable");
    assert_eq!(permitted(Func::DoStep, state), Some(true));
    // an error, then doStep: forbidden until reset
    state = next_state(Func::Set, state, 3, None);
    assert_eq!(permitted(Func::DoStep, state), Some(false));
    assert_eq!(permitted(Func::Get, state), Some(true));
}

/// The value oracles on the same model: which variables a set may touch in
/// which state, and inputs before initialization counted apart.
#[test]
fn sets_are_judged_against_the_footnotes() {
    use crate::oracle::values::{settable_now, Settable};
    let t = target();
    // the output y and the fixed parameter m, after initialization
    let s = settable_now(&t, VarType::Real, &[100, 200, 1], State::StepComplete);
    assert_eq!(s.forbidden.as_deref(), Some("y, m"));
    assert_eq!(s.early_inputs, None);
    // only the input u, in Instantiated: counted apart, not forbidden
    let s = settable_now(&t, VarType::Real, &[1], State::Instantiated);
    assert_eq!(
        s,
        Settable {
            forbidden: None,
            early_inputs: Some("u".into())
        }
    );
    // an unknown reference is the invalid-vr oracle's, not the footnotes'
    let s = settable_now(&t, VarType::Real, &[999], State::StepComplete);
    assert_eq!(s, Settable::default());
    assert_eq!(
        crate::oracle::values::invalid_vrs(&t, VarType::Real, &[1, 999, 201]),
        [999, 201]
    );
}
