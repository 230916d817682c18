//! The generator: case `index` of the run seeded `seed` is a sequence of
//! 1…[`MAX_CALLS`] FMI calls drawn from the whole API — instantiate (right
//! or wrong GUID, valid or garbage resource URI), set up, enter and exit
//! initialization, set and get of every type on valid and invalid value
//! references with values from the hostile pools ([`pools`]), fmi2DoStep
//! with any step size, FMU states got, set, freed, serialized, damaged and
//! deserialized, reset, terminate, free, the optional and the Model
//! Exchange functions.
//!
//! A case is a pure function of `(seed, index)` and the model description
//! ([`Target`]): it is generated before anything runs (the FMU's answers do
//! not steer it), so every case is reproducible from the three alone. The
//! generator's output is pinned by a test (`generation_is_pinned`): a
//! change of it invalidates every reproducer printed before.

pub(crate) mod call;
pub(crate) mod pools;
pub(crate) mod rng;

use cosim::{ModelDescription, ScalarVariable, VarType};

pub use call::{
    Call, Callbacks, Guid, ModelExchange, Mutation, NullArg, Optional, Slot, Source, StepTime, Text, Uri, Values,
};
use pools::{boolean_value, hostile_real, integer_value, null_arg, real_value, slot, step_size, text, vrs};
use rng::Rng;

/// The largest number of calls in a case.
pub const MAX_CALLS: u64 = 200;

/// Instance slots a case juggles.
pub(crate) const INSTANCE_SLOTS: usize = 2;
/// FMU-state slots.
pub(crate) const STATE_SLOTS: u8 = 4;
/// Serialized-state buffer slots.
pub(crate) const BUFFER_SLOTS: u8 = 2;

/// The variables of the FMU under test, by API type.
#[derive(Debug, Clone)]
pub struct Target {
    /// The model description.
    pub model: ModelDescription,
}

impl Target {
    /// From a model description.
    pub fn new(model: ModelDescription) -> Target {
        Target { model }
    }

    /// The variables accessed through the API of `kind`.
    pub fn of(&self, kind: VarType) -> impl Iterator<Item = &ScalarVariable> {
        self.model
            .variables
            .iter()
            .filter(move |v| v.kind.access() == kind.access())
    }

    /// The variable of `kind`'s API with reference `vr`.
    pub fn find(&self, kind: VarType, vr: u32) -> Option<&ScalarVariable> {
        self.of(kind).find(|v| v.vr == vr)
    }

    /// Does `<CoSimulation>` set the capability `flag` (`true` or `1`)?
    pub fn capable(&self, flag: &str) -> bool {
        self.model
            .co_simulation
            .get(flag)
            .is_some_and(|v| v == "true" || v == "1")
    }
}

const KINDS: [VarType; 4] = [VarType::Real, VarType::Integer, VarType::Boolean, VarType::String];

/// The relative weights of the kinds of call after the start, in the order
/// of the `match` in [`generate`].
const WEIGHTS: [u32; 24] = [
    4, 2, 1, 3, 4, 4, 2, 3, 10, 3, 3, 2, 12, 3, 3, 2, 16, 3, 3, 2, 3, 2, 3, 2,
];

/// The call sequence of case `index` of the run seeded `seed`.
pub fn generate(t: &Target, seed: u64, index: u64) -> Vec<Call> {
    let mut r = Rng::for_case(seed, index);
    let n = r.range(1, MAX_CALLS) as usize;
    let mut calls = Vec::with_capacity(n);
    // Most cases start the standard way, so that the random part reaches
    // the deep states; the rest start anywhere.
    if r.chance(0.6) {
        calls.push(instantiate(&mut r, 0, true));
        let params = r.below(4);
        for _ in 0..params {
            let kind = *r.pick(&KINDS);
            calls.push(set(&mut r, t, 0, kind));
        }
        calls.push(setup(&mut r, 0, true));
        calls.push(Call::EnterInitializationMode { slot: 0 });
        calls.push(Call::ExitInitializationMode { slot: 0 });
    }
    while calls.len() < n {
        let s = slot(&mut r);
        let call = match r.weighted(&WEIGHTS) {
            0 => instantiate(&mut r, s, false),
            1 => Call::FreeInstance { slot: s },
            2 => debug_logging(&mut r, s),
            3 => {
                let sane = r.chance(0.5);
                setup(&mut r, s, sane)
            }
            4 => Call::EnterInitializationMode { slot: s },
            5 => Call::ExitInitializationMode { slot: s },
            6 => Call::Terminate { slot: s },
            7 => Call::Reset { slot: s },
            k @ 8..=11 => {
                let kind = KINDS[k - 8];
                Call::Get {
                    slot: s,
                    kind,
                    vrs: vrs(&mut r, t, kind),
                    null: null_arg(&mut r),
                }
            }
            k @ 12..=15 => set(&mut r, t, s, KINDS[k - 12]),
            16 => do_step(&mut r, s),
            17 => Call::GetFmuState {
                slot: s,
                state: state_slot(&mut r),
                null: r.chance(0.03),
            },
            18 => Call::SetFmuState {
                slot: s,
                state: state_slot(&mut r),
            },
            19 => Call::FreeFmuState {
                slot: s,
                state: state_slot(&mut r),
            },
            20 => serialize(&mut r, s),
            21 => mutate(&mut r),
            22 => deserialize(&mut r, s),
            _ => {
                if r.chance(0.5) {
                    optional(&mut r, t, s)
                } else {
                    model_exchange(&mut r, s)
                }
            }
        };
        calls.push(call);
    }
    calls.truncate(n);
    calls
}

fn state_slot(r: &mut Rng) -> u8 {
    r.below(STATE_SLOTS as u64) as u8
}

fn buffer_slot(r: &mut Rng) -> u8 {
    r.below(BUFFER_SLOTS as u64) as u8
}

fn instantiate(r: &mut Rng, slot: Slot, sane: bool) -> Call {
    let guid = if sane || r.chance(0.85) {
        Guid::Right
    } else if r.chance(0.8) {
        Guid::Wrong(
            r.pick(&[
                "",
                "{00000000-0000-0000-0000-000000000000}",
                "not-a-guid",
                "{3f2504e0-4f89-11d3-9a0c-0305e82c3301}",
            ])
            .to_string(),
        )
    } else {
        Guid::Null
    };
    let uri = if sane || r.chance(0.8) {
        Uri::Valid
    } else if r.chance(0.85) {
        Uri::Garbage(
            r.pick(&[
                "",
                "resources",
                "file:",
                "file://",
                "file:///nonexistent/dir",
                "file:///etc/passwd",
                "http://example.invalid/r",
                "file:///%zz%00",
                "file:////",
                "file://otherhost/tmp",
                "%",
            ])
            .to_string(),
        )
    } else {
        Uri::Null
    };
    let callbacks = if sane || r.chance(0.95) {
        Callbacks::Full
    } else if r.chance(0.5) {
        Callbacks::NoLogger
    } else {
        Callbacks::Null
    };
    Call::Instantiate {
        slot,
        name: if sane || r.chance(0.9) {
            Text::Bytes(format!("fuzz{slot}").into_bytes())
        } else {
            text(r, None)
        },
        fmu_type: if sane || r.chance(0.95) {
            1
        } else {
            *r.pick(&[0, 2, -1])
        },
        guid,
        uri,
        callbacks,
        visible: if r.chance(0.9) { 0 } else { *r.pick(&[1, 7]) },
        logging_on: if r.chance(0.7) { 0 } else { *r.pick(&[1, 2, -1]) },
    }
}

fn setup(r: &mut Rng, slot: Slot, sane: bool) -> Call {
    if sane {
        return Call::SetupExperiment {
            slot,
            tolerance: None,
            start: 0.0,
            stop: None,
        };
    }
    let time = |r: &mut Rng| {
        if r.chance(0.5) {
            r.unit() * 10.0
        } else {
            hostile_real(r)
        }
    };
    Call::SetupExperiment {
        slot,
        tolerance: if r.chance(0.5) { Some(time(r)) } else { None },
        start: if r.chance(0.6) { 0.0 } else { time(r) },
        stop: if r.chance(0.5) { Some(time(r)) } else { None },
    }
}

fn set(r: &mut Rng, t: &Target, slot: Slot, kind: VarType) -> Call {
    let vrs = vrs(r, t, kind);
    let values = match kind {
        VarType::Real => Values::Real(vrs.iter().map(|&v| real_value(r, t.find(kind, v))).collect()),
        VarType::Boolean => Values::Boolean(vrs.iter().map(|_| boolean_value(r)).collect()),
        VarType::String => Values::String(vrs.iter().map(|&v| text(r, t.find(kind, v))).collect()),
        _ => Values::Integer(vrs.iter().map(|&v| integer_value(r, t.find(kind, v))).collect()),
    };
    Call::Set {
        slot,
        vrs,
        values,
        null: null_arg(r),
    }
}

fn debug_logging(r: &mut Rng, slot: Slot) -> Call {
    Call::SetDebugLogging {
        slot,
        on: *r.pick(&[0, 1, 1, 2]),
        categories: (0..r.below(4))
            .map(|_| {
                if r.chance(0.7) {
                    Text::Bytes(
                        r.pick(&["logAll", "logEvents", "logStatusError", "nope", ""])
                            .as_bytes()
                            .to_vec(),
                    )
                } else {
                    text(r, None)
                }
            })
            .collect(),
        null_array: r.chance(0.1),
    }
}

fn do_step(r: &mut Rng, slot: Slot) -> Call {
    Call::DoStep {
        slot,
        time: if r.chance(0.85) {
            StepTime::Current
        } else {
            StepTime::Value(if r.chance(0.5) { r.unit() } else { hostile_real(r) })
        },
        h: step_size(r),
        no_prior: *r.pick(&[0, 1, 1, 2, -1]),
    }
}

fn serialize(r: &mut Rng, slot: Slot) -> Call {
    Call::Serialize {
        slot,
        state: state_slot(r),
        buffer: buffer_slot(r),
        delta: if r.chance(0.8) {
            0
        } else {
            *r.pick(&[-1, 1, 16, -8, i32::MIN])
        },
    }
}

fn mutate(r: &mut Rng) -> Call {
    Call::Mutate {
        buffer: buffer_slot(r),
        mutation: match r.below(4) {
            0 => Mutation::BitFlip {
                pos: r.next_u64(),
                bit: r.below(8) as u8,
            },
            1 => Mutation::Truncate { keep: r.next_u64() },
            2 => Mutation::NanWord { pos: r.next_u64() },
            _ => Mutation::Append {
                n: r.range(1, 64) as u16,
            },
        },
    }
}

fn deserialize(r: &mut Rng, slot: Slot) -> Call {
    Call::DeSerialize {
        slot,
        source: match r.below(10) {
            0 => Source::Random {
                len: r.below(2000) as u16,
                seed: r.next_u64(),
            },
            1 => Source::Null(r.below(64) as u16),
            _ => Source::Buffer(buffer_slot(r)),
        },
        state: state_slot(r),
    }
}

fn optional(r: &mut Rng, t: &Target, slot: Slot) -> Call {
    let orders = |r: &mut Rng, n: usize| (0..n).map(|_| *r.pick(&[0, 1, 2, -1])).collect();
    let call = match r.below(5) {
        0 => Optional::DirectionalDerivative(vrs(r, t, VarType::Real), vrs(r, t, VarType::Real)),
        1 => {
            let v = vrs(r, t, VarType::Real);
            let o = orders(r, v.len());
            Optional::SetRealInputDerivatives(v, o)
        }
        2 => {
            let v = vrs(r, t, VarType::Real);
            let o = orders(r, v.len());
            Optional::GetRealOutputDerivatives(v, o)
        }
        3 => Optional::CancelStep,
        _ => Optional::Status(r.below(5) as u8, *r.pick(&[0, 1, 2, 3, 4, -1, 99])),
    };
    Call::Optional { slot, call }
}

fn model_exchange(r: &mut Rng, slot: Slot) -> Call {
    let n = *r.pick(&[0u8, 1, 3, 13]);
    let call = match r.below(10) {
        0 => ModelExchange::SetTime(if r.chance(0.5) { r.unit() } else { hostile_real(r) }),
        1 => ModelExchange::EnterEventMode,
        2 => ModelExchange::NewDiscreteStates,
        3 => ModelExchange::EnterContinuousTimeMode,
        4 => ModelExchange::CompletedIntegratorStep,
        5 => ModelExchange::SetContinuousStates(n),
        6 => ModelExchange::GetDerivatives(n),
        7 => ModelExchange::GetEventIndicators(n),
        8 => ModelExchange::GetContinuousStates(n),
        _ => ModelExchange::GetNominals(n),
    };
    Call::ModelExchange { slot, call }
}

#[cfg(test)]
mod tests;
