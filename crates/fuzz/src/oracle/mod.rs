//! The oracles: what the fuzzer calls a finding, and how a call is judged.
//!
//! * [`state_machine`] — the fuzzer's own model of the FMI 2.0
//!   Co-Simulation state machine, written from the standard and kept
//!   independent of the export layer's table on purpose: it judges the FMU,
//!   so it must not share the FMU's mistakes.
//! * [`judge`] — per call: a status that is no `fmi2Status`, a call the
//!   state machine forbids (or a capability flag it needs is false) answered
//!   OK, bad input accepted.
//! * [`values`] — what a get returned (non-finite Reals, Booleans that are
//!   neither `fmi2True` nor `fmi2False`, NULL strings), what a set was given
//!   (NULL arrays and strings, non-finite Reals) and which of its variables
//!   the table's footnotes forbid setting now, value references the model
//!   does not have.
//!
//! The oracles that need a process or the parent — a child that dies or
//! hangs, the resident-size backstop — are the campaign's
//! ([`crate::campaign`]); a log message quoting the planted marker and a
//! case's resident growth are counted per case by the runner
//! ([`crate::runner`], [`crate::files`]).

pub mod judge;
pub mod state_machine;
pub mod values;

use std::fmt;

/// The kinds of finding, in the order of the summary.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Category {
    /// The child process died (signal, abort, unexpected exit).
    Abort,
    /// The child process exceeded its wall-clock budget.
    Hang,
    /// fmi2GetReal returned a non-finite value with fmi2OK.
    NonFiniteOk,
    /// A call the state machine forbids in the current state answered OK.
    ForbiddenOk,
    /// A value reference the model does not have answered OK.
    InvalidVrOk,
    /// Bad input accepted (wrong GUID, damaged state, NULL array, …).
    BadInputOk,
    /// An input set in Instantiated answered OK: footnote 1 of the FMI
    /// 2.0.4 table allows only initial exact/approx there, and inputs have
    /// no initial (FMI 3.0 allows it; fmusim does it, fmi-standard #1629).
    /// A forbidden call like the others, counted apart so that a run can
    /// tolerate it (`--tolerate input-before-init`).
    InputBeforeInit,
    /// A log message quoted the marker planted in the environment and in
    /// the hostile files.
    Leak,
    /// A case grew the resident size past [`MEMORY_BOUND_KIB`] (or the
    /// parent saw the child's resident size pass its backstop).
    Memory,
}

/// The most a case may grow the process's resident size \[KiB\]: far
/// more than two instances of our largest FMU need (the plant's map, 4 MB
/// each), far less than a read of `/dev/zero` until the allocator fails.
pub const MEMORY_BOUND_KIB: u64 = 256 * 1024;

impl Category {
    /// Every category.
    pub const ALL: [Category; 9] = [
        Category::Abort,
        Category::Hang,
        Category::NonFiniteOk,
        Category::ForbiddenOk,
        Category::InvalidVrOk,
        Category::BadInputOk,
        Category::InputBeforeInit,
        Category::Leak,
        Category::Memory,
    ];

    /// The tag in the child's report lines and on the command line.
    pub fn tag(self) -> &'static str {
        match self {
            Category::Abort => "abort",
            Category::Hang => "hang",
            Category::NonFiniteOk => "non-finite-ok",
            Category::ForbiddenOk => "forbidden-ok",
            Category::InvalidVrOk => "invalid-vr-ok",
            Category::BadInputOk => "bad-input-ok",
            Category::InputBeforeInit => "input-before-init",
            Category::Leak => "marker-leak",
            Category::Memory => "memory",
        }
    }

    /// Inverse of [`Category::tag`].
    pub fn from_tag(tag: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.tag() == tag)
    }
}

impl fmt::Display for Category {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.tag())
    }
}

/// One finding of a case.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    /// What was found.
    pub category: Category,
    /// The number of the call in the case (from 0).
    pub call: usize,
    /// The call and what came back.
    pub text: String,
}

/// What one case did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CaseReport {
    /// FMI functions called (cleanup included).
    pub calls: u64,
    /// What the oracles found.
    pub findings: Vec<Finding>,
}
