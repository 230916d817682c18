//! The communication steps' instruction counts stay within
//! `INSTRUCTION_TOLERANCE` (10 %) of the figures committed in
//! `fmu_bench::INSTRUCTIONS` (docs/RESULTS.md §10): callgrind counts
//! instructions exactly, whatever the machine's load, so a change that
//! makes a step slower (or faster: then the figure is updated) cannot pass
//! unnoticed. Speed itself is measured by `cargo xtask bench`, not here.
//!
//! Counts the packaged FMUs of `target/fmu` (`cargo xtask test` packages
//! them before the Rust tests) with 500 and 2,500 steps under callgrind.
//! Without valgrind, the packaged FMUs or the FMI 2.0 headers the C host is
//! compiled against, the test says why and checks nothing.

use std::path::Path;
use std::process::Command;

#[test]
fn the_step_instruction_counts_stay_near_the_committed_figures() {
    let valgrind = Command::new("valgrind").arg("--version").output();
    if !valgrind.is_ok_and(|o| o.status.success()) {
        eprintln!("skipped: valgrind is not installed (the instruction counts need callgrind)");
        return;
    }
    let fmus = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu");
    let missing: Vec<&str> = ["Quadrotor", "QuadrotorLinear", "Autopilot", "Manoeuvre", "Wind"]
        .into_iter()
        .filter(|m| !fmus.join(format!("{m}.fmu")).is_file())
        .collect();
    if !missing.is_empty() {
        eprintln!(
            "skipped: {} not packaged in {} (cargo xtask package)",
            missing.join(", "),
            fmus.display()
        );
        return;
    }
    let counts = match fmu_bench::instruction_counts((500, 2_500)) {
        Ok(c) => c,
        Err(e) if e.contains("no FMI 2.0 headers") => {
            eprintln!("skipped: {e}");
            return;
        }
        Err(e) => panic!("{e}"),
    };
    let mut off = Vec::new();
    for (figure, count) in counts {
        let change = count / figure.committed - 1.0;
        eprintln!(
            "{:<60} {count:>8.0} instructions, committed {:>8.0} ({:+.1} %)",
            figure.label,
            figure.committed,
            100.0 * change
        );
        if change.abs() > fmu_bench::INSTRUCTION_TOLERANCE {
            off.push(format!(
                "{}: {count:.0} instructions per step, committed {:.0} ({:+.1} %)",
                figure.label,
                figure.committed,
                100.0 * change
            ));
        }
    }
    assert!(
        off.is_empty(),
        "beyond {} % of the committed figure (fmu_bench::INSTRUCTIONS; update it and docs/RESULTS.md §10 if the change is meant):\n{}",
        100.0 * fmu_bench::INSTRUCTION_TOLERANCE,
        off.join("\n")
    );
}
