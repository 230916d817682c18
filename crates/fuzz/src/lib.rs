//! # fmi-fuzz
//!
//! A call-sequence fuzzer over the C API of any FMI 2.0 Co-Simulation FMU:
//! it unzips the `.fmu`, reads its `modelDescription.xml` and `dlopen`s
//! its binary through the co-simulation master's loader ([`cosim`]: the
//! archive, the model description, the library and its `fmi2*` function
//! types, the variadic C logger) and knows no model.
//!
//! ```text
//! fmi-fuzz --fmu target/fmu/Quadrotor.fmu --seconds 600
//! fmi-fuzz --fmu target/fmu/Quadrotor.fmu --seed S --case I     # replay one case, traced
//! fmi-fuzz --fmu $REFERENCE_FMUS --seconds 60 --report          # a directory: every .fmu in it
//! cargo xtask fuzz [--fmu Quadrotor] [--seconds N] [--seed S] [--case I] [--reference]
//! ```
//!
//! **A case** is a sequence of 1…[`MAX_CALLS`] FMI calls drawn from the
//! whole API — instantiate (right or wrong GUID, valid or garbage resource
//! URI), set up, enter and exit initialization, set and get of every type
//! on valid and invalid value references with values from hostile pools,
//! fmi2DoStep with any step size, FMU states got, set, freed, serialized,
//! damaged and deserialized, reset, terminate, free, the optional and the
//! Model Exchange functions, NULL arguments, and hostile files (devices,
//! FIFOs, links, a sparse 1 TiB file, marker files) for every String. It
//! is generated from `(seed, index)` and the model description alone
//! ([`generate`]), before anything runs, so a case is reproducible from
//! the three.
//!
//! **The oracles**, per call: a status that is no `fmi2Status`; a call the
//! FMI 2.0 state machine forbids in the current state (or whose capability
//! flag is false) answered OK — the fuzzer's own table, written from the
//! standard and kept independent of the export layer's on purpose, since
//! it judges the FMU; a variable set where the table's footnotes forbid
//! it; a value reference the model does not have answered OK; fmi2GetReal
//! handing out a non-finite value with fmi2OK; bad input accepted (a wrong
//! GUID, a damaged or truncated serialized state, a too-small buffer, a
//! NULL array, a non-finite step); a log message quoting the marker planted
//! in the child's environment and in the hostile files; a case that grows
//! the resident size by more than [`MEMORY_BOUND_KIB`]. Per process: a
//! child that dies (signal, abort), overruns its CPU budget (a hang) or
//! passes the resident-size backstop. Each finding is a [`Category`].
//!
//! **The campaign** ([`Campaign::run`]) runs the cases in child processes
//! (this binary, hidden `child` mode), isolates the case that killed a
//! child (alone, else the shortest run of cases before it that still
//! fails, by bisection), prints every finding with the command that
//! replays it (`fmi-fuzz --fmu PATH --seed S --case I`, or
//! `cargo xtask fuzz --fmu NAME --seed S --case I`), one summary line, and
//! with `--report` a benchmark table: per FMU the cases, calls, calls per
//! second and the findings per category. A replay ([`replay`]) runs the
//! case in a child with every call and status traced.
//!
//! **Where it runs.** `cargo xtask test` fuzzes the project's five FMUs for
//! 60 s (any finding fails it). `cargo xtask fuzz --reference` fuzzes
//! the Reference-FMUs (modelica/Reference-FMUs, built for FMI 2.0: their
//! `.fmu` files in the directory `$REFERENCE_FMUS`) beside ours and prints
//! the benchmark table; their findings are reported, not failed, and the
//! test command never needs them.
//!
//! The modules: `generation` (the calls, the hostile pools, the generator
//! and its pseudo-random source), `oracle` (the state machine, the judging
//! of a call and of values), `runner` (one case against a `dlopen`ed
//! library, one function per kind of call), `files` (the hostile files and
//! the marker), `process` (what `/proc` tells of a process), `campaign`
//! (the parent: children, budgets, hangs, memory, isolation, summary,
//! benchmark table), `replay`, `cli` (the flags the binary and
//! `cargo xtask fuzz` share). Design: docs/ARCHITECTURE.md §5.5.

#![warn(missing_docs)]

mod campaign;
mod cli;
mod files;
mod generation;
mod oracle;
mod process;
mod replay;
mod runner;

pub use campaign::{fmus_in, this_program, Campaign, Outcome, Subject, Totals};
pub use cli::{parse_category, parse_seed, ChildArgs, RunArgs, DEFAULT_SEED};
pub use files::MARKER_ENV;
pub use generation::{
    generate, Call, Callbacks, Guid, ModelExchange, Mutation, NullArg, Optional, Slot, Source, StepTime, Target, Text,
    Uri, Values, MAX_CALLS,
};
pub use oracle::state_machine::{next_state, permitted, Func, State};
pub use oracle::{CaseReport, Category, Finding, MEMORY_BOUND_KIB};
pub use replay::replay;
pub use runner::{run_case, Harness};

/// The hidden child mode: run a batch of cases and report them, one line
/// each, on stdout (the campaign's protocol).
pub fn serve_child(args: &ChildArgs) -> Result<(), String> {
    campaign::serve(args)
}
