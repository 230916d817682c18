//! `cargo xtask loadmap`: generate the default load map (docs/ARCHITECTURE.md §3) with a
//! progress bar, and `cargo xtask rotor-report`: the validation report.

use std::path::PathBuf;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

use crate::repo_root;

/// The default map in both forms: `target/loadmap/loadmap_15x4.json`
/// ([`loadmap_cached`]) and, derived from it, the binary form
/// `target/loadmap/loadmap_15x4.bin` (docs/ARCHITECTURE.md §3.5), written
/// afresh each time (a parse and a copy, well under a second); the paths
/// (JSON, binary).
pub fn loadmap_cached_both() -> Result<(PathBuf, PathBuf), String> {
    let json = loadmap_cached()?;
    let file = rotor_aero::loadmap::LoadMapFile::read(&json)?;
    let bytes = rotor_aero::loadmap_binary::encode(&file)?;
    let bin = json.with_file_name(rotor_aero::DEFAULT_LOADMAP_BINARY);
    let tmp = bin.with_extension(format!("bin.{}.tmp", std::process::id()));
    std::fs::write(&tmp, &bytes).map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, &bin).map_err(|e| format!("{}: {e}", bin.display()))?;
    Ok((json, bin))
}

/// `target/loadmap/loadmap_15x4.json`, regenerated when its inputs changed
/// (the fingerprint of [`rotor_aero::default_loadmap_fingerprint`]
/// is kept beside it), and its path.
pub fn loadmap_cached() -> Result<PathBuf, String> {
    let dir = repo_root().join("target/loadmap");
    let path = dir.join(rotor_aero::DEFAULT_LOADMAP_FILE);
    let key_path = path.with_extension("fingerprint");
    let key = rotor_aero::default_loadmap_fingerprint();
    let cached = std::fs::read_to_string(&key_path).ok();
    if path.is_file() && cached.as_deref() == Some(key.as_str()) {
        eprintln!("xtask: {} is current (fingerprint {key})", path.display());
        return Ok(path);
    }
    let _ = std::fs::remove_file(&key_path);
    let path = loadmap()?;
    std::fs::write(&key_path, &key).map_err(|e| format!("{}: {e}", key_path.display()))?;
    Ok(path)
}

/// Generate `target/loadmap/loadmap_15x4.json` and return its path.
pub fn loadmap() -> Result<PathBuf, String> {
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template("xtask: load map {bar:40} {pos}/{len} rotor speeds ({elapsed})")
            .map_err(|e| e.to_string())?,
    );
    let start = Instant::now();
    let map = rotor_aero::default_loadmap(&|done, total| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    })?;
    bar.finish_and_clear();
    let elapsed = start.elapsed();
    let dir = repo_root().join("target/loadmap");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join(rotor_aero::DEFAULT_LOADMAP_FILE);
    let json = map.to_json();
    std::fs::write(&path, &json).map_err(|e| format!("{}: {e}", path.display()))?;
    eprintln!(
        "xtask: wrote {} ({} nodes, {:.1} MB) in {:.2} s",
        path.display(),
        map.axes.len(),
        json.len() as f64 / 1e6,
        elapsed.as_secs_f64()
    );
    Ok(path)
}

/// Print the validation report.
pub fn rotor_report() -> Result<(), String> {
    print!("{}", rotor_aero::validation::report());
    Ok(())
}
