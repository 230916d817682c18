//! The wiring lists of `conventions::wiring` against the models' variable
//! tables: each name is an output of the model that drives it and an input
//! of the one that takes it, and the plant and the autopilot share no name
//! beyond them (so a by-name connection wires exactly these).

use std::collections::BTreeSet;

use conventions::wiring::{MEASUREMENTS, ROTOR_COMMANDS, WIND};
use fmi_export::variables::Causality;
use fmi_export::FmuModel;

fn names<M: FmuModel>(causality: Causality) -> BTreeSet<&'static str> {
    M::interface()
        .table
        .all()
        .iter()
        .filter(|v| v.causality == causality)
        .map(|v| v.name)
        .collect()
}

#[test]
fn the_wiring_lists_are_the_models_outputs_and_inputs() {
    use quadrotor_autopilot::Autopilot;
    use quadrotor_plant::Quadrotor;
    use wind::Wind;
    let (plant_out, plant_in) = (
        names::<Quadrotor>(Causality::Output),
        names::<Quadrotor>(Causality::Input),
    );
    let (ap_out, ap_in) = (
        names::<Autopilot>(Causality::Output),
        names::<Autopilot>(Causality::Input),
    );
    let wind_out = names::<Wind>(Causality::Output);
    for n in MEASUREMENTS {
        assert!(plant_out.contains(n) && ap_in.contains(n), "{n}");
    }
    for n in ROTOR_COMMANDS {
        assert!(ap_out.contains(n) && plant_in.contains(n), "{n}");
    }
    for n in WIND {
        assert!(wind_out.contains(n) && plant_in.contains(n), "{n}");
    }
    // a by-name connection of the pair wires exactly the lists
    let plant_to_ap: BTreeSet<_> = plant_out.intersection(&ap_in).copied().collect();
    let ap_to_plant: BTreeSet<_> = ap_out.intersection(&plant_in).copied().collect();
    assert_eq!(plant_to_ap, MEASUREMENTS.into_iter().collect());
    assert_eq!(ap_to_plant, ROTOR_COMMANDS.into_iter().collect());
}
