//! `cargo xtask fuzz`: the call-sequence fuzzer of `crates/fuzz`
//! (`fmi-fuzz`) over the FMUs we ship, as a thin call into that crate: the
//! same flags, findings, reproducers and summary as the `fmi-fuzz` binary,
//! our FMUs named by model (`--fmu Quadrotor`) in `target/fmu/`. The
//! children are `fmi-fuzz` processes: the binary is built first (a no-op
//! when it is current).
//!
//! `--reference` fuzzes the Reference-FMUs too (the `.fmu` files in the
//! directory `$REFERENCE_FMUS`, built for FMI 2.0 from
//! modelica/Reference-FMUs), the time split evenly over all, and prints
//! the benchmark table; their findings are reported, not failed.

use std::path::{Path, PathBuf};

use fmi_fuzz::{fmus_in, RunArgs, Subject};
use xtask::repo_root;

/// The FMUs we ship.
const FMUS: [&str; 5] = ["Quadrotor", "QuadrotorLinear", "Autopilot", "Manoeuvre", "Wind"];

/// The environment variable naming the directory of the Reference-FMUs.
const REFERENCE_FMUS: &str = "REFERENCE_FMUS";

/// `cargo xtask fuzz`.
#[derive(clap::Args, Debug, Clone)]
pub struct FuzzArgs {
    /// Only this FMU: one of ours by model (Quadrotor, QuadrotorLinear,
    /// Autopilot, Manoeuvre or Wind), or the path of any .fmu.
    #[arg(long)]
    pub fmu: Option<String>,
    /// Directory of the packaged FMUs.
    #[arg(long)]
    pub fmu_dir: Option<PathBuf>,
    /// Fuzz the Reference-FMUs in $REFERENCE_FMUS too and print the
    /// benchmark table (cases, calls, calls per second, findings per
    /// category per FMU); their findings are reported, not failed.
    #[arg(long)]
    pub reference: bool,
    #[command(flatten)]
    pub run: RunArgs,
}

impl FuzzArgs {
    /// The arguments of `cargo xtask test`'s run.
    pub fn for_test(seconds: u64) -> FuzzArgs {
        FuzzArgs {
            fmu: None,
            fmu_dir: None,
            reference: false,
            run: RunArgs::for_test(seconds),
        }
    }
}

/// One of our FMUs, replayed by `cargo xtask fuzz --fmu NAME`.
fn ours(args: &FuzzArgs, name: &str) -> Result<Subject, String> {
    let dir = args.fmu_dir.clone().unwrap_or_else(|| repo_root().join("target/fmu"));
    let path = dir.join(format!("{name}.fmu"));
    if !path.is_file() {
        return Err(format!(
            "{}: no such FMU (run `cargo xtask package` first)",
            path.display()
        ));
    }
    let dir_flag = match &args.fmu_dir {
        Some(d) => format!(" --fmu-dir {}", d.display()),
        None => String::new(),
    };
    Ok(Subject {
        name: name.to_owned(),
        path,
        reproduce: format!("cargo xtask fuzz --fmu {name}{dir_flag}"),
        gate: true,
    })
}

/// Any other FMU, replayed by `cargo xtask fuzz --fmu PATH`.
fn other(path: &Path, gate: bool) -> Subject {
    Subject {
        reproduce: format!("cargo xtask fuzz --fmu {}", path.display()),
        gate,
        ..Subject::from_path(path)
    }
}

/// What the arguments name.
fn subjects(args: &FuzzArgs) -> Result<Vec<Subject>, String> {
    let mut subjects = match &args.fmu {
        Some(n) => match FMUS.iter().find(|f| f.eq_ignore_ascii_case(n)) {
            Some(name) => vec![ours(args, name)?],
            None if n.ends_with(".fmu") => vec![other(Path::new(n), true)],
            None => return Err(format!("--fmu {n}: not one of {FMUS:?} nor a .fmu file")),
        },
        None => FMUS.iter().map(|n| ours(args, n)).collect::<Result<_, _>>()?,
    };
    if args.reference {
        let dir = std::env::var_os(REFERENCE_FMUS).ok_or_else(|| {
            format!("--reference: set ${REFERENCE_FMUS} to a directory of the Reference-FMUs' .fmu files (FMI 2.0)")
        })?;
        subjects.extend(fmus_in(Path::new(&dir))?.iter().map(|p| other(p, false)));
    }
    Ok(subjects)
}

/// Build the `fmi-fuzz` binary (with xtask's features, so that nothing but
/// the binary is compiled anew) and return its path.
fn fmi_fuzz_binary() -> Result<PathBuf, String> {
    let mut build = crate::cargo();
    build.args([
        "build",
        "--quiet",
        "--package",
        "xtask",
        "--package",
        "fmi-fuzz",
        "--bin",
        "fmi-fuzz",
        "--message-format",
        "json-render-diagnostics",
    ]);
    let out = build
        .output()
        .map_err(|e| format!("fuzz: cargo build of fmi-fuzz: could not start: {e}"))?;
    if !out.status.success() {
        return Err(format!("fuzz: cargo build of fmi-fuzz failed with {}", out.status));
    }
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| serde_json::from_str::<serde_json::Value>(l).ok())
        .filter(|m| m["reason"] == "compiler-artifact" && m["target"]["name"] == "fmi-fuzz")
        .find_map(|m| m["executable"].as_str().map(PathBuf::from))
        .ok_or_else(|| "fuzz: cargo build named no fmi-fuzz executable".to_string())
}

/// `cargo xtask fuzz`: fuzz the FMUs for `seconds` (split evenly), print the
/// findings with their reproducers and the summary; an error if anything
/// was found. `--case I` replays one case, every call traced.
pub fn fuzz(args: FuzzArgs) -> Result<(), String> {
    let subjects = subjects(&args)?;
    let campaign = args.run.campaign(fmi_fuzz_binary()?);
    if let Some(index) = args.run.case {
        return fmi_fuzz::replay(&campaign, &subjects[0], args.run.first, index);
    }
    let names: Vec<&str> = subjects.iter().map(|s| s.name.as_str()).collect();
    eprintln!(
        "xtask: fuzz: {} for {} s each, seed {:#x}",
        names.join(", "),
        args.run.seconds / subjects.len() as u64,
        campaign.seed
    );
    campaign.run(&subjects, args.reference)?.result()
}
