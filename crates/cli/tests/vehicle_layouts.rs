//! A vehicle file with the "+" layout, rotor planes above the centre of
//! mass and mirrored spins, through the library path of `quadrotor-fmu
//! vehicle build` ([`quadrotor_fmu::vehicle_build::plant_of`],
//! [`quadrotor_fmu::autopilot_tuning::tune`],
//! [`quadrotor_fmu::vehicle_report::report`]): the geometry reaches the
//! plant's start values and the tuned autopilot's parameter set, and the
//! tuned pair meets every step specification the paper's pair meets (the
//! rotor disturbance with the velocity loops' larger integral error scale
//! for "+", tests/layouts_closed_loop.rs).
//!
//! The vehicle is the paper's (examples/vehicles/paper.toml) with its frame
//! changed: its propeller is the paper's, whose generated map is the
//! default map byte for byte (tests/vehicles.rs), so the default map (the
//! cache of target/loadmap) stands in for the generation here, which the
//! dev profile would take minutes over. The map is one rotor's loads and
//! holds no geometry.

use std::path::PathBuf;

use fmi_export::variables::Access;
use fmi_export::variant::Variant;
use fmi_export::FmuModel;
use quadrotor_fmu::autopilot_tuning::tune;
use quadrotor_fmu::closed_loop::Value;
use quadrotor_fmu::vehicle_build::plant_of;
use quadrotor_fmu::vehicle_report::report;
use quadrotor_plant::Quadrotor;
use vehicle::Vehicle;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The value of the Real, Integer or Boolean variable `name` of `m`.
fn get_by_name<M: FmuModel>(m: &M, name: &str) -> Option<Value> {
    match &M::interface().table.by_name(name)?.access {
        Access::Real { get, .. } => Some(Value::Real(get(m))),
        Access::Integer { get, .. } => Some(Value::Integer(get(m))),
        Access::Boolean { get, .. } => Some(Value::Boolean(get(m))),
        _ => None,
    }
}

/// Rotor planes 5 cm above the centre of mass.
const HEIGHT: f64 = 0.05;

/// The paper's vehicle file with a "+" frame, rotor planes `HEIGHT` above
/// the centre of mass and mirrored spins.
fn plus_vehicle() -> Vehicle {
    let dir = repo().join("examples/vehicles");
    let text = std::fs::read_to_string(dir.join("paper.toml")).unwrap();
    let frame =
        "layout = \"x\"                          # rotor 1 front-right, 2 rear-right, 3 rear-left, 4 front-left\n";
    assert!(text.contains(frame), "paper.toml's frame changed");
    let text = text
        .replace(
            frame,
            "layout = \"+\"\nrotor_height = \"5 cm\"\nspin = [\"ccw\", \"cw\", \"ccw\", \"cw\"]\n",
        )
        .replace("name = \"PaperQuadrotor\"", "name = \"PlusQuadrotor\"");
    Vehicle::parse(&text, &dir.join("plus.toml")).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_plus_vehicle_with_rotor_height_and_mirrored_spins_builds_and_its_tuned_pair_flies_the_specifications() {
    let v = plus_vehicle();
    let map_file = rotor_aero::default_loadmap_cached(&repo().join("target/loadmap")).unwrap();
    let vp = plant_of(v, map_file).unwrap();

    // the plant: the geometry as start values of the built FMU's variant
    assert_eq!(get_by_name(&vp.plant, "layout").unwrap(), Value::Integer(2));
    assert_eq!(get_by_name(&vp.plant, "rotor_height").unwrap(), Value::Real(HEIGHT));
    assert_eq!(get_by_name(&vp.plant, "spin_mirrored").unwrap(), Value::Boolean(true));
    let variant = Variant::of("PlusQuadrotor", "test", &vp.plant, &Quadrotor::default()).to_text();
    for line in [
        "start layout = 2",
        "start rotor_height = 0.05",
        "start spin_mirrored = true",
    ] {
        assert!(variant.lines().any(|l| l.starts_with(line)), "{line}:\n{variant}");
    }

    // the tuning: the paper's gains (the same vehicle otherwise: the "+"
    // mixer keeps the moment per unit command), the mixer for "+" and the
    // mirrored spins, in every form it is written in
    let t = tune(&vp).unwrap();
    assert_eq!(t.values, Vec::<(String, f64)>::new(), "{:?}", t.values);
    assert_eq!((t.layout, t.spin_mirrored), (2, true));
    let a = t.autopilot().unwrap();
    assert_eq!(get_by_name(&a, "layout").unwrap(), Value::Integer(2));
    assert_eq!(get_by_name(&a, "spin_mirrored").unwrap(), Value::Boolean(true));
    let ssv = t.ssv("PlusQuadrotor");
    assert!(
        ssv.contains("<ssv:Parameter name=\"layout\"><ssv:Integer value=\"2\"/></ssv:Parameter>")
            && ssv.contains("<ssv:Parameter name=\"spin_mirrored\"><ssv:Boolean value=\"true\"/></ssv:Parameter>"),
        "{ssv}"
    );
    for toml in [
        t.start_table(),
        t.hover_scenario("PlusQuadrotor", false),
        t.evaluation_scenario("PlusQuadrotor", false, 0.5),
    ] {
        assert!(
            toml.contains("\nlayout = 2\n") && toml.contains("\nspin_mirrored = true\n"),
            "{toml}"
        );
        toml.parse::<toml::Table>().unwrap();
    }

    // the report: the linear model of the "+" vehicle, and every flight
    let r = report(&vp, &t, 0.0).unwrap();
    let json: serde_json::Value = serde_json::from_str(&r.json).unwrap();
    assert_eq!(
        (&json["layout"], &json["rotor_height"], &json["spin_mirrored"]),
        (
            &serde_json::json!(2),
            &serde_json::json!(HEIGHT),
            &serde_json::json!(true)
        )
    );
    assert_eq!(
        json["autopilot"]["mixer"],
        serde_json::json!({"layout": 2, "spin_mirrored": true})
    );
    for o in &r.specifications {
        println!("{}: {} ({})", o.name, o.figures, if o.met { "met" } else { "MISSED" });
    }
    // every specification, the rotor disturbance on rotor 1 (on the x axis
    // of "+") with the velocity loops' larger integral error scale for "+"
    // (tests/layouts_closed_loop.rs)
    for o in &r.specifications {
        assert!(o.met, "{}: {}", o.name, o.figures);
    }
    assert_eq!(r.specifications.len(), 6);
}
