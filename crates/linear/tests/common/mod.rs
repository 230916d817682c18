//! What the linear model's tests share.

use std::sync::{Arc, OnceLock};

use quadrotor_plant::{Quadrotor, RotorAero};

/// The plant with the default load map (once per test process, from the
/// cache in target/loadmap/ when current: `rotor_aero::default_loadmap_cached`).
pub fn map_plant() -> Quadrotor {
    static AERO: OnceLock<Arc<RotorAero>> = OnceLock::new();
    let aero = AERO
        .get_or_init(|| {
            Arc::new(
                RotorAero::default_cached(
                    &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/loadmap"),
                )
                .expect("the default map reads or generates"),
            )
        })
        .clone();
    Quadrotor::with_aero(aero)
}
