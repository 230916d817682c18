//! The packaged Quadrotor.fmu for the co-simulation master's tests.
//!
//! The FMU is `$QUADROTOR_FMU`, by default `target/fmu/Quadrotor.fmu` as
//! written by `cargo xtask package` (`cargo xtask test` packages before it
//! runs the Rust tests). A missing FMU, or one whose GUID is not this
//! source tree's (a stale package), FAILS the test with what to run: it
//! never turns into a skip.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use fmi_export::FmuModel;
use quadrotor_plant::Quadrotor;

pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The packaged Quadrotor.fmu, checked to be of this source tree.
pub fn quadrotor_fmu() -> PathBuf {
    let path = std::env::var_os("QUADROTOR_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo().join("target/fmu/Quadrotor.fmu"));
    assert!(
        path.is_file(),
        "\n\n*** {} not found: run `cargo xtask package` (cargo xtask test does) or set QUADROTOR_FMU ***\n",
        path.display()
    );
    let archive = cosim::FmuArchive::open(&path).expect("the packaged FMU opens");
    assert_eq!(
        archive.model.guid,
        Quadrotor::interface().guid,
        "\n\n*** {} is stale (its GUID is not this source tree's): run `cargo xtask package` ***\n",
        path.display()
    );
    path
}

/// The directory holding the packaged FMUs (scenario files name them
/// relative to it).
pub fn fmu_dir() -> PathBuf {
    quadrotor_fmu().parent().expect("a file has a parent").to_path_buf()
}

/// Rewrite the archive at `src` into `dst`, changing each member with `edit`
/// (None drops it).
pub fn rewrite_fmu(src: &Path, dst: &Path, mut edit: impl FnMut(&str, Vec<u8>) -> Option<Vec<u8>>) {
    use std::io::{Read, Write};
    let mut zin = zip::ZipArchive::new(std::fs::File::open(src).unwrap()).unwrap();
    let mut zout = zip::ZipWriter::new(std::fs::File::create(dst).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    for i in 0..zin.len() {
        let mut m = zin.by_index(i).unwrap();
        let name = m.name().to_string();
        if m.is_dir() {
            zout.add_directory(name, options).unwrap();
            continue;
        }
        let mut bytes = Vec::new();
        m.read_to_end(&mut bytes).unwrap();
        if let Some(bytes) = edit(&name, bytes) {
            zout.start_file(name, options).unwrap();
            zout.write_all(&bytes).unwrap();
        }
    }
    zout.finish().unwrap();
}

/// The packaged Autopilot.fmu, checked to be of this source tree.
pub fn autopilot_fmu() -> PathBuf {
    use quadrotor_autopilot::Autopilot;
    let path = std::env::var_os("AUTOPILOT_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo().join("target/fmu/Autopilot.fmu"));
    assert!(
        path.is_file(),
        "\n\n*** {} not found: run `cargo xtask package` (cargo xtask test does) or set AUTOPILOT_FMU ***\n",
        path.display()
    );
    let archive = cosim::FmuArchive::open(&path).expect("the packaged FMU opens");
    assert_eq!(
        archive.model.guid,
        Autopilot::interface().guid,
        "\n\n*** {} is stale (its GUID is not this source tree's): run `cargo xtask package` ***\n",
        path.display()
    );
    path
}

/// The packaged Wind.fmu, checked to be of this source tree.
pub fn wind_fmu() -> PathBuf {
    use wind::Wind;
    let path = std::env::var_os("WIND_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo().join("target/fmu/Wind.fmu"));
    assert!(
        path.is_file(),
        "\n\n*** {} not found: run `cargo xtask package` (cargo xtask test does) or set WIND_FMU ***\n",
        path.display()
    );
    let archive = cosim::FmuArchive::open(&path).expect("the packaged FMU opens");
    assert_eq!(
        archive.model.guid,
        Wind::interface().guid,
        "\n\n*** {} is stale (its GUID is not this source tree's): run `cargo xtask package` ***\n",
        path.display()
    );
    path
}
