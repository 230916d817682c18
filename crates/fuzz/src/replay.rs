//! A traced replay of one case (`--case I`): the case runs in a child, as
//! in the campaign (an abort or a hang of the replay is reported, not
//! suffered), with every call and its status printed.

use crate::campaign::{Campaign, Child, Ending, Subject};

/// Replay case `index` of `subject` alone; with `first` below `index`, the
/// cases `first..=index` in one process, the last one traced (the
/// reproducer of a failure that needs its predecessors). An error when the
/// cases have findings or the child did not end well.
pub fn replay(campaign: &Campaign, subject: &Subject, first: Option<u64>, index: u64) -> Result<(), String> {
    let first = first.unwrap_or(index).min(index);
    let Child { report, ending } = campaign.traced(&subject.path, first, index)?;
    println!("fuzz: {} seed {:#x} case {index}:", subject.name, campaign.seed);
    for line in &report.trace {
        println!("{line}");
    }
    for (case, category, call, text) in &report.findings {
        // an earlier case's (with --first) is named
        let of = if *case == index {
            String::new()
        } else {
            format!("case {case}, ")
        };
        println!("FINDING {category} at {of}call #{call}: {text}");
    }
    match ending {
        Ending::Done if report.findings.is_empty() => {
            println!("fuzz: case {index}: no finding");
            Ok(())
        }
        Ending::Done => Err(format!("case {index}: {} findings", report.findings.len())),
        Ending::Died(how) => Err(format!("case {index}: the child {how}; stderr:\n{}", report.stderr)),
        Ending::Hung => Err(format!("case {index}: the child hung (killed)")),
        Ending::Swollen(kib) => Err(format!(
            "case {index}: the child was killed at a resident size of {} MiB",
            kib / 1024
        )),
    }
}
