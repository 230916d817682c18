//! What the linear model's tests share.

use std::sync::{Arc, OnceLock};

use quadrotor_plant::quadrotor::{Quadrotor, RotorAero};

/// The plant with the default load map (generated once per test process).
pub fn map_plant() -> Quadrotor {
    static AERO: OnceLock<Arc<RotorAero>> = OnceLock::new();
    let aero = AERO
        .get_or_init(|| Arc::new(RotorAero::generate_default().expect("the default map generates")))
        .clone();
    Quadrotor::with_aero(aero)
}
