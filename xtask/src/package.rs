//! Building the `.fmu` archives and the committed generated files.

use std::path::PathBuf;

use quadrotor_fmu::fmu_package::{specs, write_fmu};

use crate::{cargo, run};
use xtask::repo_root;

/// `cargo xtask package`: release-build every FMU and write the archives.
pub fn package() -> Result<Vec<PathBuf>, String> {
    let root = repo_root();
    let (json, bin) = quadrotor_fmu::loadmap::loadmap_cached_both(&root.join("target/loadmap"))?;
    let specs = specs(Some((&json, &bin)))?;
    let mut build = cargo();
    build.args(["build", "--release"]);
    for s in &specs {
        build.args(["--package", s.crate_name]);
    }
    run(build, "cargo build --release (FMU binaries)")?;
    let out_dir = root.join("target/fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let mut written = Vec::new();
    for s in specs {
        let so = root.join("target/release").join(format!("lib{}.so", s.id));
        let binary = std::fs::read(&so).map_err(|e| format!("{}: {e}", so.display()))?;
        let path = out_dir.join(format!("{}.fmu", s.id));
        write_fmu(&path, &s, &binary)?;
        eprintln!("xtask: wrote {}", path.display());
        written.push(path);
    }
    Ok(written)
}
