//! `cargo xtask fuzz`: the call-sequence fuzzer of `cosim::fuzz` over every
//! FMU we ship, its cases run in child processes (this binary again, with
//! the hidden subcommand `fuzz-child`) so that an abort or a hang is a
//! finding, not the end of the run.
//!
//! The parent hands a child a range of case indices and a time budget; the
//! child extracts the FMU once, runs case after case (each with a freshly
//! `dlopen`ed library) and reports one line per case start, finding and
//! end. A child that dies (signal, abort, unexpected exit) or exceeds its
//! budget plus the hang timeout is killed and its case isolated: rerun alone
//! in a fresh child, and if it then passes, the batch is bisected to the
//! shortest run of cases that still fails. Every finding prints its
//! reproducer, `cargo xtask fuzz --fmu NAME --seed S --case I` (which
//! replays the case with every call and status traced).

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use cosim::fuzz::{Category, Harness};
use xtask::repo_root;

/// The seed of `cargo xtask test`'s run (any other: `--seed`).
pub const DEFAULT_SEED: u64 = 0x15F0_22ED_C0DE_0015;

/// The FMUs we ship.
const FMUS: [&str; 5] = ["Quadrotor", "QuadrotorLinear", "Autopilot", "Manoeuvre", "Wind"];

fn parse_seed(s: &str) -> Result<u64, String> {
    let t = s.trim();
    match t.strip_prefix("0x").or_else(|| t.strip_prefix("0X")) {
        Some(hex) => u64::from_str_radix(&hex.replace('_', ""), 16),
        None => t.replace('_', "").parse(),
    }
    .map_err(|e| format!("seed '{s}': {e}"))
}

/// `cargo xtask fuzz`.
#[derive(clap::Args, Debug, Clone)]
pub struct FuzzArgs {
    /// Total wall-clock time, split evenly over the FMUs.
    #[arg(long, default_value_t = 60)]
    pub seconds: u64,
    /// Only this FMU (Quadrotor, QuadrotorLinear, Autopilot, Manoeuvre or Wind).
    #[arg(long)]
    pub fmu: Option<String>,
    /// The run's seed (decimal or 0x-hex); a case is (seed, index).
    #[arg(long, value_parser = parse_seed, default_value = "0x15F022EDC0DE0015")]
    pub seed: u64,
    /// Replay this one case, tracing every call and status.
    #[arg(long)]
    pub case: Option<u64>,
    /// The first case index.
    #[arg(long, default_value_t = 0)]
    pub first: u64,
    /// Seconds a child may run beyond its budget before it counts as hung.
    #[arg(long, default_value_t = 20)]
    pub hang_timeout: u64,
    /// Directory of the packaged FMUs.
    #[arg(long)]
    pub fmu_dir: Option<PathBuf>,
    /// Count these finding categories (tags as printed) but do not fail on
    /// them. `input-before-init` is always tolerated unless
    /// `--strict-inputs` is given.
    #[arg(long, value_parser = parse_category)]
    pub tolerate: Vec<Category>,
    /// Fail on inputs accepted in the Instantiated state too (FMI 2.0.4's
    /// footnote read strictly; the export layer follows FMI 3.0 and every
    /// importer we test, which set inputs' start values before
    /// initialization).
    #[arg(long)]
    pub strict_inputs: bool,
}

fn parse_category(s: &str) -> Result<Category, String> {
    Category::from_tag(s).ok_or_else(|| {
        let tags: Vec<&str> = Category::ALL.iter().map(|c| c.tag()).collect();
        format!("'{s}': not one of {}", tags.join(", "))
    })
}

impl FuzzArgs {
    /// The arguments of `cargo xtask test`'s run.
    pub fn for_test(seconds: u64) -> FuzzArgs {
        FuzzArgs {
            seconds,
            fmu: None,
            seed: DEFAULT_SEED,
            case: None,
            first: 0,
            hang_timeout: 20,
            fmu_dir: None,
            tolerate: Vec::new(),
            strict_inputs: false,
        }
    }
}

/// The hidden subcommand the parent starts.
#[derive(clap::Args, Debug)]
pub struct ChildArgs {
    /// The .fmu archive.
    #[arg(long)]
    fmu: PathBuf,
    #[arg(long, value_parser = parse_seed)]
    seed: u64,
    /// First case index.
    #[arg(long)]
    first: u64,
    /// Number of cases.
    #[arg(long)]
    count: u64,
    /// Stop starting cases after this many milliseconds.
    #[arg(long, default_value_t = u64::MAX)]
    budget_ms: u64,
    /// Print every call and its status (of the last case of the range).
    #[arg(long)]
    trace: bool,
}

/// The child: run the cases, one report line each (flushed, so that the
/// parent knows how far a child that dies got).
pub fn child(args: ChildArgs) -> Result<(), String> {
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
    line(&format!("done {}", cosim::fuzz::messages_logged()));
    Ok(())
}

/// How a child ended.
#[derive(Debug)]
enum Ending {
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
struct ChildReport {
    /// (index, calls) of each finished case.
    finished: Vec<(u64, u64)>,
    /// The case started but not finished, if any.
    unfinished: Option<u64>,
    /// Findings: (index, category, call, text).
    findings: Vec<(u64, Category, usize, String)>,
    /// The other lines (traces).
    trace: Vec<String>,
    /// The last lines of its stderr.
    stderr: String,
}

struct Child {
    report: ChildReport,
    ending: Ending,
}

fn spawn_child(
    fmu: &Path,
    seed: u64,
    first: u64,
    count: u64,
    budget: Duration,
    hang: Duration,
    trace: bool,
) -> Result<Child, String> {
    let exe = std::env::current_exe().map_err(|e| format!("fuzz: no path to this binary: {e}"))?;
    // `cargo xtask test` runs `cargo test` of the workspace first, which may
    // rebuild target/debug/xtask while this process runs (dependency
    // features unify differently across the workspace); Linux then names
    // the running image "<path> (deleted)". The binary now at that path is
    // built from the same sources: the children run it.
    let exe = match exe.to_str().and_then(|p| p.strip_suffix(" (deleted)")) {
        Some(path) => std::path::PathBuf::from(path),
        None => exe,
    };
    let mut cmd = Command::new(exe);
    cmd.args(["fuzz-child", "--fmu"])
        .arg(fmu)
        .args([
            "--seed",
            &seed.to_string(),
            "--first",
            &first.to_string(),
            "--count",
            &count.to_string(),
            "--budget-ms",
            &budget.as_millis().to_string(),
        ])
        // the marker the hostile files hold is in the child's environment
        // too, so that /proc/self/environ carries it (cosim::fuzz::files)
        .env(cosim::fuzz::files::MARKER_ENV, format!("QFMU-FUZZ-{seed:016x}"))
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    if trace {
        cmd.arg("--trace");
    }
    let mut child = cmd.spawn().map_err(|e| format!("fuzz: cannot start a child: {e}"))?;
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
    let limit = budget + hang;
    let started = Instant::now();
    let backstop = started + limit * 4;
    let pid = child.id();
    let mut report = ChildReport::default();
    let mut done = false;
    let mut hung = false;
    let mut swollen: Option<u64> = None;
    let take = |line: String, report: &mut ChildReport, done: &mut bool| {
        let mut words = line.splitn(5, ' ');
        match words.next() {
            Some("start") => report.unfinished = words.next().and_then(|w| w.parse().ok()),
            Some("end") => {
                let i = words.next().and_then(|w| w.parse().ok());
                let c = words.next().and_then(|w| w.parse().ok());
                if let (Some(i), Some(c)) = (i, c) {
                    report.finished.push((i, c));
                    report.unfinished = None;
                }
            }
            Some("finding") => {
                let i = words.next().and_then(|w| w.parse().ok());
                let cat = words.next().and_then(Category::from_tag);
                let call = words.next().and_then(|w| w.parse().ok());
                if let (Some(i), Some(cat), Some(call)) = (i, cat, call) {
                    report
                        .findings
                        .push((i, cat, call, words.next().unwrap_or("").to_string()));
                }
            }
            Some("done") => *done = true,
            _ => report.trace.push(line),
        }
    };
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
            Ok(line) => take(line, &mut report, &mut done),
            Err(mpsc::RecvTimeoutError::Timeout) => {}
            Err(mpsc::RecvTimeoutError::Disconnected) => break,
        }
    }
    let status = child.wait().map_err(|e| format!("fuzz: waiting for a child: {e}"))?;
    let _ = reader.join();
    while let Ok(line) = rx.try_recv() {
        take(line, &mut report, &mut done);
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

/// The resident size past which the parent kills a child \[KiB\]: four
/// times the bound a case may grow it by (`cosim::fuzz::MEMORY_BOUND_KIB`).
const MEMORY_BACKSTOP_KIB: u64 = 4 * cosim::fuzz::MEMORY_BOUND_KIB;

/// The resident size of process `pid` \[KiB\] (`/proc/<pid>/status`).
fn resident_kib(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|r| r.trim().trim_end_matches("kB").trim().parse().ok())
}

/// CPU time (user + system, all threads) of process `pid` so far, from
/// `/proc/<pid>/stat` (fields 14 and 15, in clock ticks of `getconf
/// CLK_TCK`); None where there is no such file.
fn cpu_time(pid: u32) -> Option<Duration> {
    static TICKS: std::sync::OnceLock<u64> = std::sync::OnceLock::new();
    let ticks = *TICKS.get_or_init(|| {
        Command::new("getconf")
            .arg("CLK_TCK")
            .output()
            .ok()
            .and_then(|o| String::from_utf8_lossy(&o.stdout).trim().parse().ok())
            .filter(|&t: &u64| t > 0)
            .unwrap_or(100)
    });
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // the command name (field 2) is in parentheses and may hold spaces
    let rest = stat.rsplit_once(')')?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let used: u64 = f.get(11)?.parse::<u64>().ok()? + f.get(12)?.parse::<u64>().ok()?;
    Some(Duration::from_millis(used * 1000 / ticks))
}

fn signal_name(s: i32) -> &'static str {
    match s {
        4 => " (SIGILL)",
        6 => " (SIGABRT)",
        7 => " (SIGBUS)",
        8 => " (SIGFPE)",
        9 => " (SIGKILL)",
        11 => " (SIGSEGV)",
        _ => "",
    }
}

/// The totals of one FMU.
#[derive(Debug, Default)]
struct Totals {
    cases: u64,
    calls: u64,
    counts: BTreeMap<Category, u64>,
    /// Printed findings (the first few per category).
    shown: BTreeMap<Category, u64>,
    /// Categories counted but neither printed nor failed.
    tolerated: Vec<Category>,
}

impl Totals {
    fn record(&mut self, fmu: &str, seed: u64, index: u64, category: Category, text: &str) {
        *self.counts.entry(category).or_default() += 1;
        if self.tolerated.contains(&category) {
            return;
        }
        let shown = self.shown.entry(category).or_default();
        *shown += 1;
        if *shown <= 5 {
            println!(
                "fuzz: FINDING {fmu} {category}: case {index}: {text}\n      reproduce: cargo xtask fuzz --fmu {fmu} --seed {seed:#x} --case {index}"
            );
        } else if *shown == 6 {
            println!("fuzz: (further {category} findings of {fmu} counted, not shown)");
        }
    }

    fn count(&self, c: Category) -> u64 {
        self.counts.get(&c).copied().unwrap_or(0)
    }
}

/// Isolate the case that killed or hung a child running `first..`:
/// `suspect` is the case it was in. Returns the description of the
/// reproducer.
fn isolate(fmu: &Path, seed: u64, first: u64, suspect: u64, hang: Duration) -> Result<String, String> {
    let fails = |from: u64| -> Result<bool, String> {
        let c = spawn_child(
            fmu,
            seed,
            from,
            suspect - from + 1,
            Duration::from_secs(10),
            hang,
            false,
        )?;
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

fn fuzz_one(fmu: &str, path: &Path, args: &FuzzArgs, budget: Duration) -> Result<Totals, String> {
    let hang = Duration::from_secs(args.hang_timeout);
    let start = Instant::now();
    let mut totals = Totals {
        tolerated: args.tolerate.clone(),
        ..Totals::default()
    };
    let mut next = args.first;
    // A batch is a child with a slice of the budget (several fresh
    // processes per FMU), at most 5 s.
    while start.elapsed() < budget {
        let left = budget.saturating_sub(start.elapsed());
        let slice = left.min(Duration::from_secs(5));
        let child = spawn_child(path, args.seed, next, u64::MAX - next, slice, hang, false)?;
        let r = &child.report;
        for &(_, calls) in &r.finished {
            totals.cases += 1;
            totals.calls += calls;
        }
        for (index, category, call, text) in &r.findings {
            totals.record(fmu, args.seed, *index, *category, &format!("call #{call}: {text}"));
        }
        let last = r.finished.last().map(|f| f.0);
        match child.ending {
            Ending::Done => {
                next = last.map_or(next, |l| l + 1);
            }
            Ending::Died(_) | Ending::Hung | Ending::Swollen(_) => {
                let suspect = r.unfinished.unwrap_or(last.map_or(next, |l| l + 1));
                let (category, how) = match &child.ending {
                    Ending::Hung => (
                        Category::Hang,
                        format!("no end after {} s of CPU time", (slice + hang).as_secs()),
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
                    Ending::Done => unreachable!(),
                };
                let isolated = isolate(path, args.seed, next, suspect, hang)?;
                let stderr = r.stderr.lines().rev().take(3).collect::<Vec<_>>().join(" | ");
                totals.record(
                    fmu,
                    args.seed,
                    suspect,
                    category,
                    &format!("the child {how} ({isolated}); its stderr: {stderr}"),
                );
                totals.cases += 1;
                next = suspect + 1;
            }
        }
    }
    Ok(totals)
}

fn fmu_path(args: &FuzzArgs, name: &str) -> Result<PathBuf, String> {
    let dir = args.fmu_dir.clone().unwrap_or_else(|| repo_root().join("target/fmu"));
    let path = dir.join(format!("{name}.fmu"));
    if path.is_file() {
        Ok(path)
    } else {
        Err(format!(
            "{}: no such FMU (run `cargo xtask package` first)",
            path.display()
        ))
    }
}

/// `cargo xtask fuzz`: fuzz the FMUs for `seconds` (split evenly), print the
/// findings with their reproducers and the summary; an error if anything
/// was found.
pub fn fuzz(mut args: FuzzArgs) -> Result<(), String> {
    if !args.strict_inputs && !args.tolerate.contains(&Category::InputBeforeInit) {
        // the export layer lets inputs be set before initialization (FMI
        // 3.0's reading, not FMI 2.0.4's strict one): reported, not failed
        args.tolerate.push(Category::InputBeforeInit);
    }
    let names: Vec<&str> = match &args.fmu {
        Some(n) => vec![FMUS
            .iter()
            .copied()
            .find(|f| f.eq_ignore_ascii_case(n))
            .ok_or_else(|| format!("--fmu {n}: not one of {FMUS:?}"))?],
        None => FMUS.to_vec(),
    };
    if let Some(index) = args.case {
        return replay(&args, names[0], index);
    }
    let budget = Duration::from_secs(args.seconds) / names.len() as u32;
    eprintln!(
        "xtask: fuzz: {} for {} s each, seed {:#x}",
        names.join(", "),
        budget.as_secs(),
        args.seed
    );
    let mut all = Vec::new();
    for name in &names {
        let path = fmu_path(&args, name)?;
        let t = fuzz_one(name, &path, &args, budget)?;
        all.push((*name, t));
    }
    let per_fmu: Vec<String> = all
        .iter()
        .map(|(n, t)| format!("{n} {} cases / {} calls", t.cases, t.calls))
        .collect();
    let sum = |c: Category| all.iter().map(|(_, t)| t.count(c)).sum::<u64>();
    let summary = format!(
        "fuzz: {}: {} aborts, {} hangs, {} non-finite with fmi2OK, {} forbidden calls answered OK, {} invalid value references answered OK, {} bad inputs accepted, {} log messages quoting the planted marker, {} cases past the memory bound, {} inputs set before initialization answered OK{} (seed {:#x})",
        per_fmu.join(", "),
        sum(Category::Abort),
        sum(Category::Hang),
        sum(Category::NonFiniteOk),
        sum(Category::ForbiddenOk),
        sum(Category::InvalidVrOk),
        sum(Category::BadInputOk),
        sum(Category::Leak),
        sum(Category::Memory),
        sum(Category::InputBeforeInit),
        if args.tolerate.contains(&Category::InputBeforeInit) { " (tolerated)" } else { "" },
        args.seed,
    );
    println!("{summary}");
    let findings: u64 = Category::ALL
        .iter()
        .filter(|c| !args.tolerate.contains(c))
        .map(|&c| sum(c))
        .sum();
    if findings > 0 {
        Err(format!("fuzz: {findings} findings (reproducers above)"))
    } else {
        Ok(())
    }
}

/// `--case I`: replay one case in a child, tracing every call.
fn replay(args: &FuzzArgs, name: &str, index: u64) -> Result<(), String> {
    let path = fmu_path(args, name)?;
    // with --first F: the cases F..=I in one process, the last one traced
    let first = args.first.min(index);
    let c = spawn_child(
        &path,
        args.seed,
        first,
        index - first + 1,
        Duration::from_secs(60),
        Duration::from_secs(args.hang_timeout),
        true,
    )?;
    println!("fuzz: {name} seed {:#x} case {index}:", args.seed);
    for line in &c.report.trace {
        println!("{line}");
    }
    for (_, category, call, text) in &c.report.findings {
        println!("FINDING {category} at call #{call}: {text}");
    }
    match c.ending {
        Ending::Done if c.report.findings.is_empty() => {
            println!("fuzz: case {index}: no finding");
            Ok(())
        }
        Ending::Done => Err(format!("case {index}: {} findings", c.report.findings.len())),
        Ending::Died(how) => Err(format!("case {index}: the child {how}; stderr:\n{}", c.report.stderr)),
        Ending::Hung => Err(format!("case {index}: the child hung (killed)")),
        Ending::Swollen(kib) => Err(format!(
            "case {index}: the child was killed at a resident size of {} MiB",
            kib / 1024
        )),
    }
}
