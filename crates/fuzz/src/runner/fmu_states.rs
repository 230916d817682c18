//! The FMU-state calls: fmi2GetFMUstate, fmi2SetFMUstate,
//! fmi2FreeFMUstate, fmi2SerializedFMUstateSize with
//! fmi2SerializeFMUstate, the damage done to a serialized state (no FMI
//! call), fmi2DeSerializeFMUstate.
//!
//! The host keeps, for each state, the instance that took it, the state the
//! instance was in and the time: an fmi2SetFMUstate accepted brings those
//! back. A serialized state remembers whether it is still as the FMU wrote
//! it: deserializing a damaged, truncated, random or empty one must be
//! refused.

use std::ffi::c_void;

use super::{Buffer, FmuState, Runner};
use crate::generation::rng::Rng;
use crate::generation::{Call, Mutation, Slot, Source};
use crate::oracle::judge::Expect;
use crate::oracle::state_machine::{accepted, Func, State};

/// The largest serialized state the host allocates a buffer for \[bytes\]
/// (64 MiB: a larger size answered is not followed).
const MAX_SERIALIZED: usize = 1 << 26;

impl Runner<'_, '_> {
    /// Free every state the instance in `slot` took.
    pub(super) fn free_states_of(&mut self, slot: Slot) {
        for k in 0..self.states.len() {
            if self.states[k].as_ref().is_some_and(|s| s.owner == slot) {
                self.free_state(slot, k as u8);
            }
        }
    }

    /// fmi2FreeFMUstate of state slot `k` through the instance in `slot`
    /// (a NULL state when the slot is empty). Whatever the answer the host
    /// forgets the state: a refused free leaves it the FMU's business,
    /// rather than risk a double free.
    pub(super) fn free_state(&mut self, slot: Slot, k: u8) {
        let c = self.component(slot);
        let mut ptr = self.states[k as usize].as_ref().map_or(std::ptr::null_mut(), |s| s.ptr);
        // SAFETY: c is a live instance or NULL; ptr a live state or NULL.
        let status = unsafe { (self.extra.free_fmu_state)(c, &mut ptr) };
        self.judge(
            slot,
            Func::FreeFMUstate,
            status,
            &|| format!("fmi2FreeFMUstate(#{k})"),
            Expect::default(),
        );
        self.states[k as usize] = None;
    }

    /// fmi2GetFMUstate into state slot `state`: the state there is passed
    /// to be overwritten if this instance took it (the standard: a state
    /// previously returned, unmodified since), else freed first.
    pub(super) fn get_fmu_state(&mut self, call: &Call, slot: Slot, state: u8, null: bool) {
        let k = state as usize;
        if self.states[k].as_ref().is_some_and(|s| s.owner != slot) {
            let owner = self.states[k].as_ref().map_or(0, |s| s.owner);
            self.free_state(owner, state);
        }
        let mut ptr = self.states[k].as_ref().map_or(std::ptr::null_mut(), |s| s.ptr);
        let arg: *mut *mut c_void = if null { std::ptr::null_mut() } else { &mut ptr };
        let host_state = self.state_of(slot);
        let time = self.time_of(slot);
        // SAFETY: a live instance or NULL; arg NULL or valid.
        let status = unsafe { (self.extra.get_fmu_state)(self.component(slot), arg) };
        let bad = null.then(|| "FMUstate* is NULL".to_string());
        self.judge(
            slot,
            Func::GetFMUstate,
            status,
            &|| format!("{call:?}"),
            Expect {
                bad_input: bad,
                ..Expect::default()
            },
        );
        if accepted(status) && !null && !ptr.is_null() {
            self.states[k] = Some(FmuState {
                ptr,
                owner: slot,
                taken_in: host_state,
                time,
            });
        }
    }

    /// fmi2SetFMUstate of state slot `state` (NULL unless this instance
    /// took it: bad input).
    pub(super) fn set_fmu_state(&mut self, call: &Call, slot: Slot, state: u8) {
        let s = self.states[state as usize].as_ref().filter(|s| s.owner == slot);
        let ptr = s.map_or(std::ptr::null_mut(), |s| s.ptr);
        let restored = s.map(|s| (s.taken_in, s.time));
        // SAFETY: a live instance or NULL; a live state or NULL.
        let status = unsafe { (self.extra.set_fmu_state)(self.component(slot), ptr) };
        let bad = ptr.is_null().then(|| "FMUstate is NULL".to_string());
        self.judge(
            slot,
            Func::SetFMUstate,
            status,
            &|| format!("{call:?}"),
            Expect {
                bad_input: bad,
                restored,
                ..Expect::default()
            },
        );
    }

    /// fmi2SerializedFMUstateSize of state slot `state`, then
    /// fmi2SerializeFMUstate into a buffer of that size + `delta` bytes
    /// (clamped at 0): a buffer too short is bad input.
    pub(super) fn serialize(&mut self, call: &Call, slot: Slot, state: u8, buffer: u8, delta: i32) {
        let s = self.states[state as usize].as_ref().filter(|s| s.owner == slot);
        let ptr = s.map_or(std::ptr::null_mut(), |s| s.ptr);
        let taken = s.map(|s| (s.taken_in, s.time));
        let c = self.component(slot);
        let mut size = 0usize;
        // SAFETY: a live instance or NULL; a live state or NULL.
        let status = unsafe { (self.extra.state_size)(c, ptr, &mut size) };
        let bad = ptr.is_null().then(|| "FMUstate is NULL".to_string());
        self.judge(
            slot,
            Func::SerializedFMUstateSize,
            status,
            &|| format!("fmi2SerializedFMUstateSize(#{state})"),
            Expect {
                bad_input: bad.clone(),
                ..Expect::default()
            },
        );
        if !accepted(status) || size > MAX_SERIALIZED {
            return;
        }
        let len = (size as i64 + delta as i64).max(0) as usize;
        let mut bytes = vec![0u8; len];
        // SAFETY: `len` writable bytes.
        let status = unsafe { (self.extra.serialize)(c, ptr, bytes.as_mut_ptr(), len) };
        let bad = bad.or_else(|| (len < size).then(|| format!("size {len} < the {size} bytes needed")));
        self.judge(
            slot,
            Func::SerializeFMUstate,
            status,
            &|| format!("{call:?} (size {len} of {size})"),
            Expect {
                bad_input: bad,
                ..Expect::default()
            },
        );
        if accepted(status) {
            bytes.truncate(size);
            let (taken_in, time) = taken.unwrap_or((State::Unknown, 0.0));
            self.buffers[buffer as usize] = Some(Buffer {
                bytes,
                taken_in,
                time,
                pristine: len >= size,
            });
        }
    }

    /// Damage buffer `buffer` (no FMI call; traced).
    pub(super) fn mutate(&mut self, call: &Call, buffer: u8, mutation: Mutation) {
        let Some(b) = self.buffers[buffer as usize].as_mut() else {
            return;
        };
        let before = b.bytes.clone();
        let n = b.bytes.len() as u64;
        match mutation {
            Mutation::BitFlip { pos, bit } if n > 0 => b.bytes[(pos % n) as usize] ^= 1 << bit,
            Mutation::Truncate { keep } if n > 0 => b.bytes.truncate((keep % n) as usize),
            Mutation::NanWord { pos } if n > 0 => {
                let p = (pos % n) as usize;
                let nan = f64::NAN.to_bits().to_le_bytes();
                for (i, byte) in nan.iter().enumerate() {
                    if let Some(slot) = b.bytes.get_mut(p + i) {
                        *slot = *byte;
                    }
                }
            }
            Mutation::Append { n } => b.bytes.extend(std::iter::repeat_n(0xA5, n as usize)),
            _ => {}
        }
        if b.bytes != before {
            b.pristine = false;
        }
        if let Some(t) = self.trace.as_mut() {
            t(&format!("  {call:?} (no FMI call)"));
        }
    }

    /// fmi2DeSerializeFMUstate of `source` into state slot `state` (a state
    /// there is freed first): anything but a pristine buffer is bad input.
    pub(super) fn deserialize(&mut self, call: &Call, slot: Slot, source: Source, state: u8) {
        let k = state as usize;
        if self.states[k].is_some() {
            let owner = self.states[k].as_ref().map_or(0, |s| s.owner);
            self.free_state(owner, state);
        }
        let (bytes, null, pristine, taken): (Vec<u8>, bool, bool, (State, f64)) = match source {
            Source::Buffer(b) => match self.buffers[b as usize].as_ref() {
                Some(b) => (b.bytes.clone(), false, b.pristine, (b.taken_in, b.time)),
                None => (Vec::new(), false, false, (State::Unknown, 0.0)),
            },
            Source::Random { len, seed } => {
                let mut r = Rng::for_case(seed, len as u64);
                let bytes = (0..len).map(|_| r.next_u64() as u8).collect();
                (bytes, false, false, (State::Unknown, 0.0))
            }
            Source::Null(n) => (vec![0; n as usize], true, false, (State::Unknown, 0.0)),
        };
        let mut ptr: *mut c_void = std::ptr::null_mut();
        let data = if null { std::ptr::null() } else { bytes.as_ptr() };
        // SAFETY: `bytes.len()` readable bytes (or NULL, to be refused).
        let status = unsafe { (self.extra.deserialize)(self.component(slot), data, bytes.len(), &mut ptr) };
        let bad = (!pristine).then(|| match source {
            Source::Buffer(_) if bytes.is_empty() => "an empty buffer".to_string(),
            Source::Buffer(_) => "a damaged serialized state".to_string(),
            Source::Random { .. } => "random bytes".to_string(),
            Source::Null(_) => "a NULL buffer".to_string(),
        });
        self.judge(
            slot,
            Func::DeSerializeFMUstate,
            status,
            &|| format!("{call:?} ({} bytes)", bytes.len()),
            Expect {
                bad_input: bad,
                ..Expect::default()
            },
        );
        if accepted(status) && !ptr.is_null() {
            self.states[k] = Some(FmuState {
                ptr,
                owner: slot,
                taken_in: if pristine { taken.0 } else { State::Unknown },
                time: taken.1,
            });
        }
    }
}
