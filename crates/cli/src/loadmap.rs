//! `quadrotor-fmu loadmap`: generate the default load map
//! (docs/ARCHITECTURE.md §3) with a progress bar, cached in a directory;
//! `quadrotor-fmu rotor-report`: the rotor model against the measurements;
//! and the map a command uses when none is given: the one packaged in
//! Quadrotor.fmu.

use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use rotor_aero::loadmap::LoadMapFile;

/// The default cache directory of the generated map, relative to the
/// working directory (in a clone: where `cargo xtask package` keeps it).
pub const DEFAULT_CACHE_DIR: &str = "target/loadmap";

/// The load map packaged in `<fmu_dir>/Quadrotor.fmu` (its default
/// `loadmap_file`), parsed: the map the FMU flies.
pub(crate) fn packaged(fmu_dir: &Path) -> Result<LoadMapFile, String> {
    let fmu = crate::fmu_dir_with(fmu_dir, &["Quadrotor"])?.join("Quadrotor.fmu");
    let archive = cosim::FmuArchive::open(&fmu).map_err(|e| e.to_string())?;
    LoadMapFile::read(&archive.dir().join("resources").join(rotor_aero::DEFAULT_LOADMAP_BINARY))
}

/// The map of `--map FILE` when given, else the one packaged in
/// `<fmu_dir>/Quadrotor.fmu`.
pub(crate) fn given_or_packaged(map: Option<&Path>, fmu_dir: &Path) -> Result<LoadMapFile, String> {
    match map {
        Some(p) => LoadMapFile::read(p),
        None => packaged(fmu_dir),
    }
}

/// The default map in both forms: `<dir>/loadmap_15x4.json`
/// ([`loadmap_cached`]) and, derived from it, the binary form
/// `<dir>/loadmap_15x4.bin` (docs/ARCHITECTURE.md §3.5), written
/// afresh each time (a parse and a copy, well under a second); the paths
/// (JSON, binary).
pub fn loadmap_cached_both(dir: &Path) -> Result<(PathBuf, PathBuf), String> {
    let json = loadmap_cached(dir)?;
    let file = rotor_aero::loadmap::LoadMapFile::read(&json)?;
    let bytes = rotor_aero::loadmap_binary::encode(&file)?;
    let bin = json.with_file_name(rotor_aero::DEFAULT_LOADMAP_BINARY);
    let tmp = bin.with_extension(format!("bin.{}.tmp", std::process::id()));
    std::fs::write(&tmp, &bytes).map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, &bin).map_err(|e| format!("{}: {e}", bin.display()))?;
    Ok((json, bin))
}

/// `<dir>/loadmap_15x4.json`, regenerated when its inputs changed (the
/// fingerprint of [`rotor_aero::default_loadmap_fingerprint`] is kept
/// beside it), and its path.
pub fn loadmap_cached(dir: &Path) -> Result<PathBuf, String> {
    let path = dir.join(rotor_aero::DEFAULT_LOADMAP_FILE);
    let key_path = path.with_extension("fingerprint");
    let key = rotor_aero::default_loadmap_fingerprint();
    let cached = std::fs::read_to_string(&key_path).ok();
    if path.is_file() && cached.as_deref() == Some(key.as_str()) {
        eprintln!("load map: {} is current (fingerprint {key})", path.display());
        return Ok(path);
    }
    let _ = std::fs::remove_file(&key_path);
    let path = loadmap(dir)?;
    std::fs::write(&key_path, &key).map_err(|e| format!("{}: {e}", key_path.display()))?;
    Ok(path)
}

/// Generate `<dir>/loadmap_15x4.json` and return its path.
pub(crate) fn loadmap(dir: &Path) -> Result<PathBuf, String> {
    let bar = ProgressBar::new(0);
    bar.set_style(
        ProgressStyle::with_template("load map {bar:40} {pos}/{len} rotor speeds ({elapsed})")
            .map_err(|e| e.to_string())?,
    );
    let start = Instant::now();
    let map = rotor_aero::default_loadmap(&|done, total| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    })?;
    bar.finish_and_clear();
    let elapsed = start.elapsed();
    crate::create_dir(dir)?;
    let path = dir.join(rotor_aero::DEFAULT_LOADMAP_FILE);
    let json = map.to_json();
    std::fs::write(&path, &json).map_err(|e| format!("{}: {e}", path.display()))?;
    eprintln!(
        "load map: wrote {} ({} nodes, {:.1} MB) in {:.2} s",
        path.display(),
        map.axes.len(),
        json.len() as f64 / 1e6,
        elapsed.as_secs_f64()
    );
    Ok(path)
}

/// Print the validation report.
pub fn rotor_report() -> Result<(), String> {
    print!("{}", rotor_aero::report());
    Ok(())
}
