//! A child process and the lines it speaks: the child side ([`serve`], the
//! hidden `fmi-fuzz child` mode) and the parent's ([`spawn`]).
//!
//! The child extracts the FMU once, runs case after case (each with a
//! freshly `dlopen`ed library) and writes one flushed line per event, so
//! that the parent knows how far a child that dies got:
//!
//! ```text
//! start <index>
//! finding <index> <tag> <call> <text>
//! end <index> <calls>
//! done <messages logged>
//! ```
//!
//! Any other line is a trace line (`--trace`). The parent kills a child
//! that has used more CPU time than its budget plus the hang timeout, or
//! whose resident size passes the memory backstop.

use std::io::{BufRead, BufReader, Write};
use std::path::Path;
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use crate::cli::ChildArgs;
use crate::files::MARKER_ENV;
use crate::oracle::{Category, MEMORY_BOUND_KIB};
use crate::process::{cpu_time, resident_kib, signal_name};
use crate::runner::logger::messages_logged;
use crate::runner::Harness;

/// The resident size past which the parent kills a child \[KiB\]: four
/// times the bound a case may grow it by ([`MEMORY_BOUND_KIB`]).
pub(crate) const MEMORY_BACKSTOP_KIB: u64 = 4 * MEMORY_BOUND_KIB;

/// The child mode: run the cases, one report line each (flushed, so that
/// the parent knows how far a child that dies got).
pub fn serve(args: &ChildArgs) -> Result<(), String> {
    let harness = Harness::open(&args.fmu)?;
    let start = Instant::now();
    let out = std::io::stdout();
    let line = |text: &str| {
        let mut o = out.lock();
        let _ = writeln!(o, "{text}");
        let _ = o.flush();
    };
    for index in args.first..args.first.saturating_add(args.count) {
        if start.elapsed().as_millis() as u64 >= args.budget_ms {
            break;
        }
        line(&format!("start {index}"));
        let last = index == args.first.saturating_add(args.count) - 1;
        let report = if args.trace && last {
            let mut print = |t: &str| line(t);
            harness.run(args.seed, index, Some(&mut print))?
        } else {
            harness.run(args.seed, index, None)?
        };
        for f in &report.findings {
            let text = f.text.replace(['\n', '\r'], " ");
            line(&format!("finding {index} {} {} {text}", f.category.tag(), f.call));
        }
        line(&format!("end {index} {}", report.calls));
    }
    line(&format!("done {}", messages_logged()));
    Ok(())
}

/// How a child ended.
#[derive(Debug)]
pub(crate) enum Ending {
    /// Ran its cases (or its budget) and said so.
    Done,
    /// Died: the description (signal, exit code).
    Died(String),
    /// Killed after the timeout.
    Hung,
    /// Killed at this resident size \[KiB\], past the memory backstop.
    Swollen(u64),
}

/// What a child reported.
#[derive(Debug, Default)]
pub(crate) struct ChildReport {
    /// (index, calls) of each finished case.
    pub(crate) finished: Vec<(u64, u64)>,
    /// The case started but not finished, if any.
    pub(crate) unfinished: Option<u64>,
    /// Findings: (index, category, call, text).
    pub(crate) findings: Vec<(u64, Category, usize, String)>,
    /// The other lines (traces).
    pub(crate) trace: Vec<String>,
    /// The last lines of its stderr.
    pub(crate) stderr: String,
}

impl ChildReport {
    /// Take one line of the child's stdout; true for its last (`done`).
    fn take(&mut self, line: String) -> bool {
        let mut words = line.splitn(5, ' ');
        match words.next() {
            Some("start") => self.unfinished = words.next().and_then(|w| w.parse().ok()),
            Some("end") => {
                let i = words.next().and_then(|w| w.parse().ok());
                let c = words.next().and_then(|w| w.parse().ok());
                if let (Some(i), Some(c)) = (i, c) {
                    self.finished.push((i, c));
                    self.unfinished = None;
                }
            }
            Some("finding") => {
                let i = words.next().and_then(|w| w.parse().ok());
                let cat = words.next().and_then(Category::from_tag);
                let call = words.next().and_then(|w| w.parse().ok());
                if let (Some(i), Some(cat), Some(call)) = (i, cat, call) {
                    self.findings
                        .push((i, cat, call, words.next().unwrap_or("").to_string()));
                }
            }
            Some("done") => return true,
            _ => self.trace.push(line),
        }
        false
    }
}

/// A child that has ended.
pub(crate) struct Child {
    pub(crate) report: ChildReport,
    pub(crate) ending: Ending,
}

/// What a child is to do.
pub(crate) struct Batch<'a> {
    /// The `fmi-fuzz` executable.
    pub(crate) program: &'a Path,
    /// The `.fmu`.
    pub(crate) fmu: &'a Path,
    pub(crate) seed: u64,
    pub(crate) first: u64,
    pub(crate) count: u64,
    /// How long it may start cases.
    pub(crate) budget: Duration,
    /// How much longer it may compute before it counts as hung.
    pub(crate) hang: Duration,
    /// Trace the last case.
    pub(crate) trace: bool,
}

/// Run one child to its end.
///
/// The child's temporary files (its extraction of the FMU, the hostile
/// files planted in it) go to a scratch directory of the parent's, its
/// `TMPDIR`, which the parent removes once the child has ended, however it
/// ended: a child that aborts, crashes or is killed as hung cannot clean
/// up after itself.
pub(crate) fn spawn(batch: &Batch) -> Result<Child, String> {
    let scratch = tempfile::Builder::new()
        .prefix("fmi-fuzz-child-")
        .tempdir()
        .map_err(|e| format!("fuzz: cannot create a child's scratch directory: {e}"))?;
    let mut cmd = Command::new(batch.program);
    cmd.env("TMPDIR", scratch.path());
    cmd.args(["child", "--fmu"])
        .arg(batch.fmu)
        .args([
            "--seed",
            &batch.seed.to_string(),
            "--first",
            &batch.first.to_string(),
            "--count",
            &batch.count.to_string(),
            "--budget-ms",
            &batch.budget.as_millis().to_string(),
        ])
        // the marker the hostile files hold is in the child's environment
        // too, so that /proc/self/environ carries it (crate::files)
        .env(MARKER_ENV, format!("QFMU-FUZZ-{:016x}", batch.seed))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    if batch.trace {
        cmd.arg("--trace");
    }
    let mut child = cmd
        .spawn()
        .map_err(|e| format!("fuzz: cannot start a child ({}): {e}", batch.program.display()))?;
    let stdout = child.stdout.take().expect("piped");
    let stderr = child.stderr.take().expect("piped");
    let (tx, rx) = mpsc::channel::<String>();
    let reader = std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if tx.send(line).is_err() {
                break;
            }
        }
    });
    let err_reader = std::thread::spawn(move || {
        let mut tail: Vec<String> = Vec::new();
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            tail.push(line);
            if tail.len() > 20 {
                tail.remove(0);
            }
        }
        tail.join("\n")
    });
    // A child hangs when it has used more CPU time than its budget plus the
    // hang timeout (a loop that never ends); the wall clock is only a
    // backstop, four times as long, for a child that blocks without
    // computing. Counting CPU time keeps a loaded machine (other builds,
    // a niced run) from turning a slow case into a "hang".
    let limit = batch.budget + batch.hang;
    let started = Instant::now();
    let backstop = started + limit * 4;
    let pid = child.id();
    let mut report = ChildReport::default();
    let mut done = false;
    let mut hung = false;
    let mut swollen: Option<u64> = None;
    loop {
        let now = Instant::now();
        let cpu = cpu_time(pid).unwrap_or_else(|| now - started);
        if now >= backstop || (now - started >= limit && cpu >= limit) {
            hung = true;
            let _ = child.kill();
            break;
        }
        // the backstop of the memory oracle: a read that never ends would
        // take the machine's memory before the case could report its peak
        if let Some(kib) = resident_kib(pid).filter(|&k| k > MEMORY_BACKSTOP_KIB) {
            swollen = Some(kib);
            let _ = child.kill();
            break;
        }
        match rx.recv_timeout(Duration::from_millis(200)) {
            Ok(line) => done |= report.take(line),
            Err(mpsc::RecvTimeoutError::Timeout) => {}
            Err(mpsc::RecvTimeoutError::Disconnected) => break,
        }
    }
    let status = child.wait().map_err(|e| format!("fuzz: waiting for a child: {e}"))?;
    let _ = reader.join();
    while let Ok(line) = rx.try_recv() {
        done |= report.take(line);
    }
    report.stderr = err_reader.join().unwrap_or_default();
    let ending = if let Some(kib) = swollen {
        Ending::Swollen(kib)
    } else if hung {
        Ending::Hung
    } else if status.success() && done {
        Ending::Done
    } else {
        #[cfg(unix)]
        let signal = std::os::unix::process::ExitStatusExt::signal(&status);
        #[cfg(not(unix))]
        let signal: Option<i32> = None;
        Ending::Died(match signal {
            Some(s) => format!("killed by signal {s}{}", signal_name(s)),
            None => format!("exited with {status}"),
        })
    };
    Ok(Child { report, ending })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lines_are_read_back() {
        let mut r = ChildReport::default();
        for line in [
            "start 7",
            "  fmi2DoStep -> fmi2OK",
            "finding 7 forbidden-ok 3 DoStep { slot: 0 } answered 0: DoStep is not allowed in Instantiated",
            "end 7 12",
            "start 8",
            "finding 8 no-such-tag 1 ignored",
        ] {
            assert!(!r.take(line.to_string()));
        }
        assert!(r.take("done 40".to_string()));
        assert_eq!(r.finished, [(7, 12)]);
        assert_eq!(r.unfinished, Some(8), "the child died in case 8");
        assert_eq!(r.findings.len(), 1);
        assert_eq!(r.findings[0].1, Category::ForbiddenOk);
        assert_eq!(r.findings[0].2, 3);
        assert!(r.findings[0].3.ends_with("not allowed in Instantiated"));
        assert_eq!(r.trace, ["  fmi2DoStep -> fmi2OK"]);
    }
}
