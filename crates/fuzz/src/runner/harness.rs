//! An FMU ready to be fuzzed: extracted once, its hostile files planted,
//! each case run against its binary `dlopen`ed afresh.

use std::path::Path;

use cosim::library::FmiLibrary;
use cosim::FmuArchive;

use super::run_case;
use crate::files;
use crate::generation::{generate, Target};
use crate::oracle::{CaseReport, Category, Finding, MEMORY_BOUND_KIB};
use crate::process;

/// An FMU ready to be fuzzed: extracted (with its resources, where the
/// hostile files are planted) once; each case `dlopen`s
/// its binary afresh.
pub struct Harness {
    archive: FmuArchive,
    target: Target,
    _files: files::HostileFiles,
}

impl Harness {
    /// Extract the `.fmu` at `path` into a temporary directory and plant
    /// the hostile files with the run's marker (from [`crate::MARKER_ENV`],
    /// else a fixed one).
    pub fn open(path: &Path) -> Result<Harness, String> {
        let archive = FmuArchive::open(path).map_err(|e| e.to_string())?;
        let target = Target::new(archive.model.clone());
        let resources = archive.dir().join("resources");
        std::fs::create_dir_all(&resources).map_err(|e| format!("fuzz: {}: {e}", resources.display()))?;
        let files = files::plant(&resources, &archive.dir().join("outside"), files::marker())
            .map_err(|e| format!("fuzz: cannot plant the hostile files in {}: {e}", resources.display()))?;
        Ok(Harness {
            archive,
            target,
            _files: files,
        })
    }

    /// The model under test.
    pub fn target(&self) -> &Target {
        &self.target
    }

    /// Generate and run case `index` of the run seeded `seed`; `trace`
    /// receives each call and its status as it returns. A case that grows
    /// the resident size by more than [`MEMORY_BOUND_KIB`] is a finding.
    pub fn run<'t>(
        &self,
        seed: u64,
        index: u64,
        trace: Option<&'t mut (dyn FnMut(&str) + 't)>,
    ) -> Result<CaseReport, String> {
        let calls = generate(&self.target, seed, index);
        let lib = FmiLibrary::load(&self.archive.binary_path()).map_err(|e| e.to_string())?;
        let watch = process::reset_high_water_mark();
        let before = process::own_resident_kib();
        let mut report = run_case(
            &lib,
            &self.target,
            &self.archive.resource_uri(),
            &self.archive.dir().join("resources"),
            &calls,
            trace,
        )?;
        if let (true, Some((rss, _)), Some((_, hwm))) = (watch, before, process::own_resident_kib()) {
            let growth = hwm.saturating_sub(rss);
            if growth > MEMORY_BOUND_KIB {
                report.findings.push(Finding {
                    category: Category::Memory,
                    call: report.calls as usize,
                    text: format!(
                        "the case grew the resident size by {} MiB (bound {} MiB)",
                        growth / 1024,
                        MEMORY_BOUND_KIB / 1024
                    ),
                });
            }
        }
        Ok(report)
    }
}
