//! The parts of the project automation that tests use as well as the
//! `cargo xtask` binary: the generated files (modelDescription.xml, the C
//! header) and the crate-graph rules.

pub mod codegen;
pub mod crate_graph;

use std::path::{Path, PathBuf};

/// The repository's root directory.
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the repository")
        .to_path_buf()
}
