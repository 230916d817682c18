//! The command line shared by the `fmi-fuzz` binary and `cargo xtask fuzz`
//! (one set of flags), and the hidden child mode's.

use std::path::PathBuf;
use std::time::Duration;

use crate::campaign::Campaign;
use crate::oracle::Category;

/// The seed of `cargo xtask test`'s run (any other: `--seed`).
pub const DEFAULT_SEED: u64 = 0x15F0_22ED_C0DE_0015;
/// [`DEFAULT_SEED`] as `--seed` shows it (a test checks they agree).
const DEFAULT_SEED_TEXT: &str = "0x15F022EDC0DE0015";

/// A seed, decimal or `0x`-hex, with `_` separators allowed.
pub fn parse_seed(s: &str) -> Result<u64, String> {
    let t = s.trim();
    match t.strip_prefix("0x").or_else(|| t.strip_prefix("0X")) {
        Some(hex) => u64::from_str_radix(&hex.replace('_', ""), 16),
        None => t.replace('_', "").parse(),
    }
    .map_err(|e| format!("seed '{s}': {e}"))
}

/// A finding category by its tag ([`Category::tag`]).
pub fn parse_category(s: &str) -> Result<Category, String> {
    Category::from_tag(s).ok_or_else(|| {
        let tags: Vec<&str> = Category::ALL.iter().map(|c| c.tag()).collect();
        format!("'{s}': not one of {}", tags.join(", "))
    })
}

/// How long, from which case, and what counts: the flags of a run.
#[derive(clap::Args, Debug, Clone)]
pub struct RunArgs {
    /// Total wall-clock time in seconds, split evenly over the FMUs.
    #[arg(long, default_value_t = 60)]
    pub seconds: u64,
    /// The run's seed (decimal or 0x-hex); a case is (seed, index).
    #[arg(long, value_parser = parse_seed, default_value = DEFAULT_SEED_TEXT)]
    pub seed: u64,
    /// Replay this one case, tracing every call and status.
    #[arg(long)]
    pub case: Option<u64>,
    /// The first case index (default 0); with `--case I`, replay the
    /// cases from this one to I in one process, the last one traced.
    #[arg(long)]
    pub first: Option<u64>,
    /// Seconds a child may run beyond its budget before it counts as hung.
    #[arg(long, default_value_t = 20)]
    pub hang_timeout: u64,
    /// Count these finding categories (tags as printed) but do not fail on
    /// them. `input-before-init` is always tolerated unless
    /// `--strict-inputs` is given.
    #[arg(long, value_parser = parse_category)]
    pub tolerate: Vec<Category>,
    /// Fail on inputs accepted in the Instantiated state too (FMI 2.0.4's
    /// footnote read strictly; FMI 3.0 and the importers set inputs' start
    /// values before initialization).
    #[arg(long)]
    pub strict_inputs: bool,
}

impl RunArgs {
    /// The flags of `cargo xtask test`'s run: `seconds` in all, the default
    /// seed, from case 0.
    pub fn for_test(seconds: u64) -> RunArgs {
        RunArgs {
            seconds,
            seed: DEFAULT_SEED,
            case: None,
            first: None,
            hang_timeout: 20,
            tolerate: Vec::new(),
            strict_inputs: false,
        }
    }

    /// The campaign these flags describe, its children started from
    /// `child` (an `fmi-fuzz` executable).
    pub fn campaign(&self, child: PathBuf) -> Campaign {
        let mut tolerate = self.tolerate.clone();
        if !self.strict_inputs && !tolerate.contains(&Category::InputBeforeInit) {
            // FMI 3.0's reading, not FMI 2.0.4's strict one: reported, not failed
            tolerate.push(Category::InputBeforeInit);
        }
        Campaign {
            child,
            seconds: self.seconds,
            seed: self.seed,
            first: self.first.unwrap_or(0),
            hang_timeout: Duration::from_secs(self.hang_timeout),
            tolerate,
            isolation_budget: Duration::from_secs(10),
        }
    }
}

/// The hidden child mode (`fmi-fuzz child`), started by the campaign.
#[derive(clap::Args, Debug, Clone)]
pub struct ChildArgs {
    /// The .fmu archive.
    #[arg(long)]
    pub fmu: PathBuf,
    /// The run's seed.
    #[arg(long, value_parser = parse_seed)]
    pub seed: u64,
    /// First case index.
    #[arg(long)]
    pub first: u64,
    /// Number of cases.
    #[arg(long)]
    pub count: u64,
    /// Stop starting cases after this many milliseconds.
    #[arg(long, default_value_t = u64::MAX)]
    pub budget_ms: u64,
    /// Print every call and its status (of the last case of the range).
    #[arg(long)]
    pub trace: bool,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_and_tags_parse() {
        assert_eq!(parse_seed("0x15F0_22ED_C0DE_0015"), Ok(DEFAULT_SEED));
        assert_eq!(parse_seed(DEFAULT_SEED_TEXT), Ok(DEFAULT_SEED));
        assert_eq!(parse_seed(" 1_000 "), Ok(1000));
        assert!(parse_seed("0xZZ").unwrap_err().contains("0xZZ"));
        for c in Category::ALL {
            assert_eq!(parse_category(c.tag()), Ok(c));
        }
        assert!(parse_category("nope").unwrap_err().contains("marker-leak"));
        let c = RunArgs::for_test(60).campaign(PathBuf::from("fmi-fuzz"));
        assert_eq!(c.tolerate, [Category::InputBeforeInit]);
        let strict = RunArgs {
            strict_inputs: true,
            ..RunArgs::for_test(60)
        };
        assert!(strict.campaign(PathBuf::new()).tolerate.is_empty());
    }
}
