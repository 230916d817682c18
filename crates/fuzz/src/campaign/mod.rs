//! The campaign: the parent process. It fuzzes a list of FMUs for a time
//! budget split evenly between them, each in a series of child processes
//! (the `fmi-fuzz` binary again, in its hidden `child` mode: [`child`]), so
//! that an abort or a hang is a finding, not the end of the run.
//!
//! The parent hands a child a range of case indices and a time slice (at
//! most 5 s); a child that dies (signal, abort, unexpected exit), exceeds
//! its slice plus the hang timeout in CPU time, or passes the resident-size
//! backstop (1 GiB) is killed and its case isolated: rerun alone in a fresh
//! child, and if it then passes, the batch is bisected to the shortest run
//! of cases that still fails. Every finding prints the command that replays
//! it ([`Subject::reproduce`] `--seed S --case I`), and the run ends with
//! one summary line and, asked for, the benchmark table ([`report`]).

mod child;
pub(crate) mod report;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::oracle::Category;
pub(crate) use child::{serve, Child, Ending};
use child::{spawn, Batch, MEMORY_BACKSTOP_KIB};
pub use report::Totals;

/// How a campaign runs (the flags: [`crate::cli::RunArgs::campaign`]).
#[derive(Debug, Clone)]
pub struct Campaign {
    /// The `fmi-fuzz` executable the children run ([`this_program`] in the
    /// binary).
    pub child: PathBuf,
    /// Total wall-clock time \[s\], split evenly over the FMUs.
    pub seconds: u64,
    /// The run's seed: a case is (seed, index).
    pub seed: u64,
    /// The first case index.
    pub first: u64,
    /// CPU time a child may use beyond its slice before it counts as hung.
    pub hang_timeout: Duration,
    /// Categories counted but neither printed nor failed.
    pub tolerate: Vec<Category>,
    /// The slice of a child that reruns a failing batch to isolate its case.
    pub isolation_budget: Duration,
}

/// One FMU to fuzz.
#[derive(Debug, Clone)]
pub struct Subject {
    /// Its name as printed (the model's, or the file's stem).
    pub name: String,
    /// The `.fmu` archive.
    pub path: PathBuf,
    /// The command that replays one of its cases, before
    /// ` --seed S --case I`: `fmi-fuzz --fmu PATH`, or
    /// `cargo xtask fuzz --fmu NAME`.
    pub reproduce: String,
    /// Its findings fail the run (our FMUs, or any FMU named on the
    /// command line); false: counted in the benchmark table only (the
    /// Reference-FMUs beside ours).
    pub gate: bool,
}

impl Subject {
    /// An FMU named by its path, replayed by the `fmi-fuzz` binary.
    pub fn from_path(path: &Path) -> Subject {
        Subject {
            name: path
                .file_stem()
                .map_or_else(|| path.display().to_string(), |s| s.to_string_lossy().into_owned()),
            path: path.to_path_buf(),
            reproduce: format!("fmi-fuzz --fmu {}", path.display()),
            gate: true,
        }
    }
}

/// The `.fmu` files of a directory, by name.
pub fn fmus_in(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("fuzz: {}: {e}", dir.display()))?;
    let mut fmus: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "fmu") && p.is_file())
        .collect();
    fmus.sort();
    if fmus.is_empty() {
        return Err(format!("fuzz: {}: no .fmu files", dir.display()));
    }
    Ok(fmus)
}

/// The running executable, to start children from (the `fmi-fuzz`
/// binary).
pub fn this_program() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("fuzz: no path to this binary: {e}"))?;
    // A rebuild while this process runs (`cargo xtask test` builds and
    // tests the workspace around it) leaves the running image named
    // "<path> (deleted)" on Linux; the binary now at that path is built
    // from the same sources: the children run it.
    Ok(match exe.to_str().and_then(|p| p.strip_suffix(" (deleted)")) {
        Some(path) => PathBuf::from(path),
        None => exe,
    })
}

/// What a campaign found, per FMU in the order given.
#[derive(Debug)]
pub struct Outcome {
    /// The totals of each FMU.
    pub totals: Vec<Totals>,
    /// The time each FMU was given.
    pub budget: Duration,
}

impl Outcome {
    /// The findings that fail the run: not tolerated, of an FMU whose
    /// findings count ([`Subject::gate`]).
    pub fn failing(&self) -> u64 {
        self.totals.iter().filter(|t| t.gate).map(Totals::failing).sum()
    }

    /// An error naming the count when anything fails the run.
    pub fn result(&self) -> Result<(), String> {
        match self.failing() {
            0 => Ok(()),
            n => Err(format!("fuzz: {n} findings (reproducers above)")),
        }
    }
}

impl Campaign {
    /// Fuzz `subjects` for [`Campaign::seconds`] in all, printing each
    /// finding with its reproducer as it comes, then the summary line of the
    /// FMUs whose findings count and, with `benchmark`, the table of all.
    pub fn run(&self, subjects: &[Subject], benchmark: bool) -> Result<Outcome, String> {
        if subjects.is_empty() {
            return Err("fuzz: no FMU to fuzz".into());
        }
        let budget = Duration::from_secs(self.seconds) / subjects.len() as u32;
        let mut totals = Vec::new();
        for s in subjects {
            if !s.path.is_file() {
                return Err(format!("fuzz: {}: no such FMU", s.path.display()));
            }
            totals.push(self.fuzz_one(s, budget)?);
        }
        let gates: Vec<&Totals> = totals.iter().filter(|t| t.gate).collect();
        if !gates.is_empty() {
            println!("{}", report::summary(&gates, self.seed, &self.tolerate));
        }
        if benchmark {
            print!("{}", report::table(&totals, self.seed, budget));
        }
        Ok(Outcome { totals, budget })
    }

    /// Fuzz one FMU for `budget`, child after child.
    fn fuzz_one(&self, subject: &Subject, budget: Duration) -> Result<Totals, String> {
        let start = Instant::now();
        let mut totals = Totals::new(&subject.name, subject.gate, &subject.reproduce, &self.tolerate);
        let mut next = self.first;
        // A batch is a child with a slice of the budget (several fresh
        // processes per FMU), at most 5 s.
        while start.elapsed() < budget {
            let left = budget.saturating_sub(start.elapsed());
            let slice = left.min(Duration::from_secs(5));
            let child = spawn(&Batch {
                program: &self.child,
                fmu: &subject.path,
                seed: self.seed,
                first: next,
                count: u64::MAX - next,
                budget: slice,
                hang: self.hang_timeout,
                trace: false,
            })?;
            let r = &child.report;
            for &(_, calls) in &r.finished {
                totals.cases += 1;
                totals.calls += calls;
            }
            for (index, category, call, text) in &r.findings {
                totals.record(self.seed, *index, *category, &format!("call #{call}: {text}"));
            }
            let last = r.finished.last().map(|f| f.0);
            let (category, how) = match &child.ending {
                Ending::Done => {
                    next = last.map_or(next, |l| l + 1);
                    continue;
                }
                Ending::Hung => (
                    Category::Hang,
                    format!("no end after {} s of CPU time", (slice + self.hang_timeout).as_secs()),
                ),
                Ending::Died(how) => (Category::Abort, how.clone()),
                Ending::Swollen(kib) => (
                    Category::Memory,
                    format!(
                        "was killed at a resident size of {} MiB, past the {} MiB backstop",
                        kib / 1024,
                        MEMORY_BACKSTOP_KIB / 1024
                    ),
                ),
            };
            let suspect = r.unfinished.unwrap_or(last.map_or(next, |l| l + 1));
            let isolated = self.isolate(&subject.path, next, suspect)?;
            let stderr = r.stderr.lines().rev().take(3).collect::<Vec<_>>().join(" | ");
            totals.record(
                self.seed,
                suspect,
                category,
                &format!("the child {how} ({isolated}); its stderr: {stderr}"),
            );
            totals.cases += 1;
            next = suspect + 1;
        }
        totals.elapsed = start.elapsed();
        Ok(totals)
    }

    /// Isolate the case that killed or hung a child running `first..`:
    /// `suspect` is the case it was in. Returns the description of the
    /// reproducer.
    fn isolate(&self, fmu: &Path, first: u64, suspect: u64) -> Result<String, String> {
        let fails = |from: u64| -> Result<bool, String> {
            let c = spawn(&Batch {
                program: &self.child,
                fmu,
                seed: self.seed,
                first: from,
                count: suspect - from + 1,
                budget: self.isolation_budget,
                hang: self.hang_timeout,
                trace: false,
            })?;
            Ok(!matches!(c.ending, Ending::Done))
        };
        if fails(suspect)? {
            return Ok(format!("case {suspect} alone"));
        }
        if !fails(first)? {
            return Ok(format!(
                "cases {first}..={suspect} in one process failed once, not again (flaky)"
            ));
        }
        // the largest `from` in first..suspect for which from..=suspect fails
        let (mut good, mut bad) = (suspect, first); // good: passes, bad: fails
        while good - bad > 1 {
            let mid = bad + (good - bad) / 2;
            if fails(mid)? {
                bad = mid;
            } else {
                good = mid;
            }
        }
        Ok(format!(
            "cases {bad}..={suspect} in one process (case {suspect} alone passes): reproduce with --first {bad} --case {suspect}"
        ))
    }

    /// Run cases `first..=index` of `fmu` in one child, the last traced.
    pub(crate) fn traced(&self, fmu: &Path, first: u64, index: u64) -> Result<Child, String> {
        spawn(&Batch {
            program: &self.child,
            fmu,
            seed: self.seed,
            first,
            count: index - first + 1,
            budget: Duration::from_secs(60),
            hang: self.hang_timeout,
            trace: true,
        })
    }
}
