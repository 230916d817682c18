//! The scenario files shipped in `examples/scenarios/` parse, name only
//! variables of the FMI contract (docs/ARCHITECTURE.md §5) with the right causality, and the
//! evaluation manoeuvre is the one of docs/ARCHITECTURE.md §6.

mod cosim_support;

use std::collections::BTreeSet;
use std::f64::consts::FRAC_PI_4;

use cosim::{Causality, Endpoint, FmuArchive, Scenario};
use cosim_support::{quadrotor_fmu, repo, wind_fmu};

/// Autopilot.fmu's interface as docs/ARCHITECTURE.md §5 fixes it, written out
/// here apart from its variable table (the contract, not the code's copy of
/// it); `Simulation::new` checks the scenario files against the packaged
/// modelDescription in the tests that fly them.
const AUTOPILOT_INPUTS: [&str; 17] = [
    "v_n",
    "v_e",
    "v_d",
    "p",
    "q",
    "r",
    "phi",
    "theta",
    "psi",
    "altitude",
    "mode",
    "u_ref",
    "v_ref",
    "climb_rate_ref",
    "psi_ref",
    "phi_ref",
    "theta_ref",
];
const AUTOPILOT_OUTPUTS: [&str; 13] = [
    "omega_cmd_1",
    "omega_cmd_2",
    "omega_cmd_3",
    "omega_cmd_4",
    "phi_demand",
    "theta_demand",
    "altitude_hold",
    "u_phi",
    "u_theta",
    "u_psi",
    "u_w",
    "delta_omega_gamma",
    "delta_omega_velocity",
];
const AUTOPILOT_SWITCHES: [&str; 2] = ["enhanced_altitude", "enhanced_azimuth"];

fn scenarios() -> Vec<Scenario> {
    let mut files: Vec<_> = std::fs::read_dir(repo().join("examples/scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    files.push(repo().join("fmu-tests/scenarios/two_plants.toml"));
    files
        .iter()
        .map(|f| Scenario::load(f).unwrap_or_else(|e| panic!("{e}")))
        .collect()
}

#[test]
fn shipped_scenarios_name_only_contract_variables() {
    let plant = FmuArchive::open(quadrotor_fmu()).unwrap().model;
    let wind = FmuArchive::open(wind_fmu()).unwrap().model;
    let all = scenarios();
    let names: BTreeSet<&str> = all.iter().map(|s| s.name.as_str()).collect();
    for wanted in [
        "evaluation",
        "hover",
        "velocity_flight",
        "climb_and_hold",
        "plant_rotor_step",
        "hover_turbulence",
    ] {
        assert!(names.contains(wanted), "examples/scenarios has no {wanted}.toml");
    }
    for s in &all {
        let file = s
            .fmus
            .iter()
            .map(|f| (f.instance.as_str(), f.file.to_string_lossy().into_owned()));
        let kind_of = |instance: &str| {
            file.clone()
                .find(|(i, _)| *i == instance)
                .map(|(_, f)| f)
                .unwrap_or_else(|| panic!("{}: no instance {instance}", s.name))
        };
        // (variable, what it is used as)
        let check = |at: &Endpoint, used_as: &str| {
            let file = kind_of(&at.instance);
            let ok = if file == "Quadrotor.fmu" || file == "Wind.fmu" {
                let model = if file == "Wind.fmu" { &wind } else { &plant };
                model.variable(&at.variable).is_some_and(|v| match used_as {
                    "series" => v.causality == Causality::Input,
                    "start" => matches!(v.causality, Causality::Input | Causality::Parameter),
                    _ => true,
                })
            } else {
                assert_eq!(file, "Autopilot.fmu", "{}: unknown FMU file", s.name);
                let v = at.variable.as_str();
                match used_as {
                    "series" => AUTOPILOT_INPUTS.contains(&v),
                    "start" => AUTOPILOT_INPUTS.contains(&v) || AUTOPILOT_SWITCHES.contains(&v),
                    _ => AUTOPILOT_INPUTS.contains(&v) || AUTOPILOT_OUTPUTS.contains(&v),
                }
            };
            assert!(ok, "{}: {at} cannot be used as {used_as}", s.name);
        };
        for f in &s.fmus {
            for k in f.start.keys() {
                check(
                    &Endpoint {
                        instance: f.instance.clone(),
                        variable: k.clone(),
                    },
                    "start",
                );
            }
        }
        for i in &s.inputs {
            check(&Endpoint::parse(&i.variable).unwrap(), "series");
        }
        for v in &s.output.variables {
            check(&Endpoint::parse(v).unwrap(), "record");
        }
    }
}

#[test]
fn the_evaluation_file_is_the_manoeuvre_of_spec_6() {
    let s = Scenario::load(repo().join("examples/scenarios/evaluation.toml")).unwrap();
    assert_eq!((s.duration, s.step, s.start_time), (40.0, 0.001, 0.0));
    let plant = s.fmus.iter().find(|f| f.instance == "plant").unwrap();
    assert_eq!(plant.start["z0"].as_float(), Some(-50.0), "start at 50 m");
    assert_eq!(plant.start["rotor_model"].as_integer(), Some(2), "load-map rotors");
    let ap = s.fmus.iter().find(|f| f.instance == "autopilot").unwrap();
    assert_eq!(ap.start["mode"].as_integer(), Some(1), "attitude mode");
    assert_eq!(ap.start["psi_ref"].as_float(), Some(0.0));
    assert_eq!(ap.start["climb_rate_ref"].as_float(), Some(0.0), "altitude held");
    for switch in AUTOPILOT_SWITCHES {
        assert_eq!(
            ap.start[switch].as_bool(),
            Some(false),
            "the file is the basic autopilot"
        );
    }
    let ramp = [[0.0, 0.0], [2.0, 0.0], [3.0, FRAC_PI_4], [13.0, FRAC_PI_4], [14.0, 0.0]];
    for name in ["autopilot.phi_ref", "autopilot.theta_ref"] {
        let series = s.inputs.iter().find(|i| i.variable == name).unwrap();
        assert_eq!(
            series.points, ramp,
            "{name}: 0 until 2 s, 45° from 3 s to 13 s, 0 from 14 s"
        );
    }
    assert_eq!(
        s.connections.by_name,
        [
            ["plant".to_string(), "autopilot".to_string()],
            ["autopilot".into(), "plant".into()]
        ]
    );
    for needed in [
        "plant.v_n",
        "plant.v_e",
        "plant.inclination",
        "plant.altitude",
        "plant.psi",
        "autopilot.psi_ref",
    ] {
        assert!(
            s.output.variables.iter().any(|v| v == needed),
            "the demo's metrics need {needed}"
        );
    }
}
