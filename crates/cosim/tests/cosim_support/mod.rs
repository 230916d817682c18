//! The packaged Quadrotor.fmu for the co-simulation master's tests.
//!
//! The FMU is `$QUADROTOR_FMU`, by default `target/fmu/Quadrotor.fmu` as
//! written by `cargo xtask package` (`cargo xtask test` packages before it
//! runs the Rust tests). A missing FMU, or one whose GUID is not this
//! source tree's (a stale package), FAILS the test with what to run: it
//! never turns into a skip.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The packaged FMU `<model>.fmu` (`$<env>`, by default
/// `target/fmu/<model>.fmu`), checked to be of this source tree: its GUID
/// is the committed `modelDescription/<model>.xml`'s, which
/// `cargo xtask codegen --check` keeps current. The master's tests need no
/// model crate for that.
fn packaged(model: &str, env: &str) -> PathBuf {
    let path = std::env::var_os(env)
        .map(PathBuf::from)
        .unwrap_or_else(|| repo().join(format!("target/fmu/{model}.fmu")));
    assert!(
        path.is_file(),
        "\n\n*** {} not found: run `cargo xtask package` (cargo xtask test does) or set {env} ***\n",
        path.display()
    );
    let committed = repo().join(format!("modelDescription/{model}.xml"));
    let xml = std::fs::read_to_string(&committed).expect("the committed modelDescription reads");
    let expected = cosim::ModelDescription::parse(&xml, &committed).expect("the committed modelDescription parses");
    let archive = cosim::FmuArchive::open(&path).expect("the packaged FMU opens");
    assert_eq!(
        archive.model.guid,
        expected.guid,
        "\n\n*** {} is stale (its GUID is not this source tree's): run `cargo xtask package` ***\n",
        path.display()
    );
    path
}

/// The packaged Quadrotor.fmu, checked to be of this source tree.
pub fn quadrotor_fmu() -> PathBuf {
    packaged("Quadrotor", "QUADROTOR_FMU")
}

/// The packaged Autopilot.fmu, checked to be of this source tree.
pub fn autopilot_fmu() -> PathBuf {
    packaged("Autopilot", "AUTOPILOT_FMU")
}

/// The packaged Wind.fmu, checked to be of this source tree.
pub fn wind_fmu() -> PathBuf {
    packaged("Wind", "WIND_FMU")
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
