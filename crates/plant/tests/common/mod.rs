//! What the plant's tests share: the default load map and a resources
//! directory holding it, and the minimal FMI master of the export layer's
//! tests (`crates/fmi-export/tests/common/host.rs`, one source), which flies
//! the plant through the C-side functions.
#![allow(dead_code)]

#[path = "../../../fmi-export/tests/common/host.rs"]
mod host;

use std::path::PathBuf;
use std::sync::{Arc, OnceLock};

// not every test binary that includes this module flies the C API
#[allow(unused_imports)]
pub use host::*;

/// The default load map, once per test process: read from the cache
/// `cargo xtask package` keeps in target/loadmap/ when it is current, else
/// generated (`rotor_aero::default_loadmap_cached`; deterministic: the same
/// bits as the map `cargo xtask package` puts into the FMU).
pub fn default_map() -> &'static rotor_aero::loadmap::LoadMapFile {
    static MAP: OnceLock<rotor_aero::loadmap::LoadMapFile> = OnceLock::new();
    MAP.get_or_init(|| {
        rotor_aero::default_loadmap_cached(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/loadmap"),
        )
        .expect("the default map reads or generates")
    })
}

/// The plant's aerodynamic data from the default map.
pub fn default_aero() -> Arc<quadrotor_plant::RotorAero> {
    static AERO: OnceLock<Arc<quadrotor_plant::RotorAero>> = OnceLock::new();
    AERO.get_or_init(|| {
        Arc::new(
            quadrotor_plant::RotorAero::from_file(default_map(), rotor_aero::DEFAULT_LOADMAP_FILE)
                .expect("the default map is valid"),
        )
    })
    .clone()
}

/// A resources directory holding the default map in both forms, as the
/// packaged FMU does (one per test process).
pub fn resources_dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("resources-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(rotor_aero::DEFAULT_LOADMAP_FILE), default_map().to_json()).unwrap();
        std::fs::write(
            dir.join(rotor_aero::DEFAULT_LOADMAP_BINARY),
            rotor_aero::loadmap_binary::encode(default_map()).unwrap(),
        )
        .unwrap();
        dir
    })
}

/// The resources directory as the file URI an importer passes.
pub fn resources_uri() -> String {
    format!("file://{}", resources_dir().display())
}
