//! What a campaign counts per FMU, how it prints a finding (with the
//! command that replays it), the one-line summary, and the benchmark table.

use std::collections::BTreeMap;
use std::time::Duration;

use crate::oracle::Category;

/// How many findings of one category per FMU are printed in full.
const SHOWN: u64 = 5;

/// The totals of one FMU.
#[derive(Debug, Default)]
pub struct Totals {
    /// The FMU's name as printed.
    pub name: String,
    /// Its findings fail the run (ours) or are only reported (a benchmark).
    pub gate: bool,
    /// Cases run.
    pub cases: u64,
    /// FMI calls made (cleanup included).
    pub calls: u64,
    /// Wall-clock time spent on the FMU (isolation included).
    pub elapsed: Duration,
    /// Findings per category.
    pub counts: BTreeMap<Category, u64>,
    /// Printed findings (the first few per category).
    shown: BTreeMap<Category, u64>,
    /// Categories counted but neither printed nor failed.
    tolerated: Vec<Category>,
    /// The command that replays a case, before ` --seed S --case I`.
    reproduce: String,
}

impl Totals {
    pub(crate) fn new(name: &str, gate: bool, reproduce: &str, tolerated: &[Category]) -> Totals {
        Totals {
            name: name.to_owned(),
            gate,
            tolerated: tolerated.to_vec(),
            reproduce: reproduce.to_owned(),
            ..Totals::default()
        }
    }

    /// Count a finding of case `index`; print the first few of each
    /// category with the command that replays the case.
    pub(crate) fn record(&mut self, seed: u64, index: u64, category: Category, text: &str) {
        *self.counts.entry(category).or_default() += 1;
        if self.tolerated.contains(&category) {
            return;
        }
        let shown = self.shown.entry(category).or_default();
        *shown += 1;
        let fmu = &self.name;
        if *shown <= SHOWN {
            println!(
                "fuzz: FINDING {fmu} {category}: case {index}: {text}\n      reproduce: {} --seed {seed:#x} --case {index}",
                self.reproduce
            );
        } else if *shown == SHOWN + 1 {
            println!("fuzz: (further {category} findings of {fmu} counted, not shown)");
        }
    }

    /// Findings of category `c`.
    pub fn count(&self, c: Category) -> u64 {
        self.counts.get(&c).copied().unwrap_or(0)
    }

    /// Findings that are not tolerated.
    pub fn failing(&self) -> u64 {
        Category::ALL
            .iter()
            .filter(|c| !self.tolerated.contains(c))
            .map(|&c| self.count(c))
            .sum()
    }
}

/// The one-line summary of `all` (the FMUs whose findings fail the run).
pub(crate) fn summary(all: &[&Totals], seed: u64, tolerated: &[Category]) -> String {
    let per_fmu: Vec<String> = all
        .iter()
        .map(|t| format!("{} {} cases / {} calls", t.name, t.cases, t.calls))
        .collect();
    let sum = |c: Category| all.iter().map(|t| t.count(c)).sum::<u64>();
    format!(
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
        if tolerated.contains(&Category::InputBeforeInit) { " (tolerated)" } else { "" },
        seed,
    )
}

/// The benchmark table: per FMU the cases, calls, calls per second and the
/// findings per category (columns by tag), a `*` after an FMU whose
/// findings do not fail the run.
pub(crate) fn table(all: &[Totals], seed: u64, budget: Duration) -> String {
    let mut head = vec![
        "FMU".to_string(),
        "cases".into(),
        "calls".into(),
        "calls/s".into(),
        "s".into(),
    ];
    head.extend(Category::ALL.iter().map(|c| c.tag().to_string()));
    let mut rows = vec![head];
    for t in all {
        let secs = t.elapsed.as_secs_f64();
        let rate = if secs > 0.0 { t.calls as f64 / secs } else { 0.0 };
        let mut row = vec![
            format!("{}{}", t.name, if t.gate { "" } else { " *" }),
            t.cases.to_string(),
            t.calls.to_string(),
            format!("{rate:.0}"),
            format!("{secs:.1}"),
        ];
        row.extend(Category::ALL.iter().map(|&c| t.count(c).to_string()));
        rows.push(row);
    }
    let widths: Vec<usize> = (0..rows[0].len())
        .map(|i| rows.iter().map(|r| r[i].len()).max().unwrap_or(0))
        .collect();
    let mut out = format!(
        "fuzz: benchmark (seed {seed:#x}, {:.0} s per FMU; * = findings reported, not failed)\n",
        budget.as_secs_f64()
    );
    for (k, row) in rows.iter().enumerate() {
        let cells: Vec<String> = row
            .iter()
            .zip(&widths)
            .enumerate()
            .map(|(i, (c, w))| {
                if i == 0 {
                    format!(" {c:<w$} ")
                } else {
                    format!(" {c:>w$} ")
                }
            })
            .collect();
        out.push_str(&format!("|{}|\n", cells.join("|")));
        if k == 0 {
            // Markdown: the first column left-aligned, the counts right
            let rule: Vec<String> = widths
                .iter()
                .enumerate()
                .map(|(i, w)| {
                    if i == 0 {
                        "-".repeat(w + 2)
                    } else {
                        format!("{}:", "-".repeat(w + 1))
                    }
                })
                .collect();
            out.push_str(&format!("|{}|\n", rule.join("|")));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_summary_and_the_table_say_what_was_counted() {
        let mut a = Totals::new(
            "Wind",
            true,
            "cargo xtask fuzz --fmu Wind",
            &[Category::InputBeforeInit],
        );
        a.cases = 10;
        a.calls = 1000;
        a.elapsed = Duration::from_secs(2);
        a.record(1, 3, Category::InputBeforeInit, "tolerated");
        let mut b = Totals::new("Stair", false, "fmi-fuzz --fmu Stair.fmu", &[]);
        b.cases = 4;
        b.calls = 40;
        b.elapsed = Duration::from_secs(4);
        for i in 0..7 {
            b.record(1, i, Category::ForbiddenOk, "x");
        }
        assert_eq!(a.failing(), 0, "a tolerated category does not fail");
        assert_eq!(b.failing(), 7);
        let s = summary(&[&a], 1, &[Category::InputBeforeInit]);
        assert!(s.starts_with("fuzz: Wind 10 cases / 1000 calls: 0 aborts,"), "{s}");
        assert!(
            s.contains("1 inputs set before initialization answered OK (tolerated) (seed 0x1)"),
            "{s}"
        );
        let t = table(&[a, b], 1, Duration::from_secs(2));
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines.len(), 5, "{t}");
        assert!(lines[1].contains("forbidden-ok") && lines[1].contains("calls/s"), "{t}");
        assert!(lines[2].starts_with("|---------|") && lines[2].ends_with("-:|"), "{t}");
        assert_eq!(lines[2].len(), lines[1].len(), "{t}");
        // 1000 calls in 2 s; 40 calls in 4 s; 7 forbidden calls answered OK
        let cells = |l: &str| {
            l.split('|')
                .map(str::trim)
                .filter(|c| !c.is_empty())
                .map(String::from)
                .collect::<Vec<_>>()
        };
        let wind = cells(lines[3]);
        assert_eq!(wind[..5], ["Wind", "10", "1000", "500", "2.0"]);
        let stair = cells(lines[4]);
        assert_eq!(stair[..5], ["Stair *", "4", "40", "10", "4.0"]);
        let col = Category::ALL.iter().position(|&c| c == Category::ForbiddenOk).unwrap() + 5;
        assert_eq!(stair[col], "7");
    }
}
