//! The plant's rotor data from the default load map, once per test process:
//! read from the cache `cargo xtask package` keeps in target/loadmap/ when
//! it is current, else generated (`rotor_aero::default_loadmap_cached`).
#![allow(dead_code)]

use std::sync::{Arc, OnceLock};

use quadrotor_plant::RotorAero;

/// The default load map's rotor data (rotor_model = 2 and 3).
pub fn default_aero() -> Arc<RotorAero> {
    static AERO: OnceLock<Arc<RotorAero>> = OnceLock::new();
    AERO.get_or_init(|| {
        Arc::new(
            RotorAero::default_cached(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/loadmap"))
                .expect("the default map reads or generates"),
        )
    })
    .clone()
}
