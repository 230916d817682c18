//! The plant's rotor data from the default load map, generated once per
//! test process.
#![allow(dead_code)]

use std::sync::{Arc, OnceLock};

use quadrotor_plant::quadrotor::RotorAero;

/// The default load map's rotor data (rotor_model = 2 and 3).
pub fn default_aero() -> Arc<RotorAero> {
    static AERO: OnceLock<Arc<RotorAero>> = OnceLock::new();
    AERO.get_or_init(|| Arc::new(RotorAero::generate_default().expect("the default map generates")))
        .clone()
}
