//! The fuzzer's log sink: the master's variadic C logger
//! ([`cosim::library::callbacks`]) formats each message and hands it here.
//! Every message is counted and read to its end (a bad pointer shows up
//! here, in the child, as an abort); one that quotes the planted marker is
//! kept for the leak oracle ([`crate::files`]).

use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::files;

/// Messages the FMUs logged (all cases of the process).
static MESSAGES: AtomicU64 = AtomicU64::new(0);

/// Messages logged so far in this process.
pub fn messages_logged() -> u64 {
    MESSAGES.load(Ordering::Relaxed)
}

/// The sink of every instance's [`cosim::library::LogEnvironment`].
pub(super) unsafe extern "C" fn count_sink(
    _context: *mut c_void,
    _instance: *const c_char,
    _status: c_int,
    _category: *const c_char,
    message: *const c_char,
) {
    // Touch the text (a bad pointer shows up here); keep only a message
    // that carries the planted marker.
    if !message.is_null() {
        files::note_message(CStr::from_ptr(message).to_bytes());
    }
    MESSAGES.fetch_add(1, Ordering::Relaxed);
}
