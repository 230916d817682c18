//! `fmi-fuzz`: fuzz the C API of FMI 2.0 Co-Simulation FMUs (the library's
//! documentation says what and how). The hidden `child` mode runs a batch
//! of cases for the parent: the campaign starts this binary again.

use std::path::PathBuf;
use std::process::ExitCode;

use fmi_fuzz::{fmus_in, replay, serve_child, this_program, ChildArgs, RunArgs, Subject};

/// Call-sequence fuzzing of FMI 2.0 Co-Simulation FMUs' C API: cases of up
/// to 200 calls from (seed, index), judged against the standard's state
/// machine, in child processes (aborts, hangs and memory are findings).
#[derive(clap::Parser)]
#[command(name = "fmi-fuzz", version, about, long_about = None, args_conflicts_with_subcommands = true)]
struct Cli {
    #[command(subcommand)]
    mode: Option<Mode>,
    /// An FMI 2.0 Co-Simulation FMU (.fmu), or a directory of them
    /// (repeatable); the time is split evenly between them.
    #[arg(long, value_name = "PATH")]
    fmu: Vec<PathBuf>,
    /// Print the benchmark table too: cases, calls, calls per second and
    /// the findings per category of each FMU.
    #[arg(long)]
    report: bool,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(clap::Subcommand)]
enum Mode {
    /// One batch of cases (started by the parent).
    #[command(hide = true)]
    Child(ChildArgs),
}

fn run(cli: Cli) -> Result<(), String> {
    if let Some(Mode::Child(args)) = cli.mode {
        return serve_child(&args);
    }
    if cli.fmu.is_empty() {
        return Err("name the FMUs to fuzz: --fmu PATH (a .fmu or a directory of them)".into());
    }
    let mut subjects = Vec::new();
    for path in &cli.fmu {
        if path.is_dir() {
            subjects.extend(fmus_in(path)?.iter().map(|p| Subject::from_path(p)));
        } else {
            subjects.push(Subject::from_path(path));
        }
    }
    let campaign = cli.run.campaign(this_program()?);
    if let Some(index) = cli.run.case {
        let [subject] = subjects.as_slice() else {
            return Err(format!("--case replays a case of one FMU; {} given", subjects.len()));
        };
        return replay(&campaign, subject, cli.run.first, index);
    }
    let names: Vec<&str> = subjects.iter().map(|s| s.name.as_str()).collect();
    eprintln!(
        "fmi-fuzz: {} for {} s each, seed {:#x}",
        names.join(", "),
        cli.run.seconds / subjects.len() as u64,
        campaign.seed
    );
    campaign.run(&subjects, cli.report)?.result()
}

fn main() -> ExitCode {
    match run(<Cli as clap::Parser>::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmi-fuzz: error: {e}");
            ExitCode::FAILURE
        }
    }
}
