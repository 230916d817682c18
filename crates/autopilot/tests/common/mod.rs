//! What the autopilot's tests share: the minimal FMI master of the export
//! layer's tests (`crates/fmi-export/tests/common/host.rs`, one source) and
//! the resources directory it passes (the autopilot reads none).
#![allow(dead_code)]

#[path = "../../../fmi-export/tests/common/host.rs"]
mod host;

use std::path::PathBuf;
use std::sync::OnceLock;

pub use host::*;

/// An empty resources directory (one per test process).
pub fn resources_dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("resources-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    })
}

/// The resources directory as the file URI an importer passes.
pub fn resources_uri() -> String {
    format!("file://{}", resources_dir().display())
}
