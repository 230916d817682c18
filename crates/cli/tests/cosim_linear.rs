//! Autopilot.fmu flown on QuadrotorLinear.fmu through the co-simulation
//! master, against the same flight on Quadrotor.fmu (docs/ARCHITECTURE.md
//! §12.8): in the small manoeuvres a linear model is made for the two
//! plants fly alike; in the 45°/45° evaluation manoeuvre they part, and the
//! test reports where.

mod cosim_support;

use std::path::PathBuf;

use cosim::{parting_table, partings, FmuArchive, Parting, Recording, Scenario, Simulation, FLIGHT_SIGNALS};
use cosim_support::{fmu_dir, repo};
use fmi_export::FmuModel;
use quadrotor_linear::QuadrotorLinear;

/// The packaged QuadrotorLinear.fmu, checked to be of this source tree.
fn linear_fmu() -> PathBuf {
    let path = fmu_dir().join("QuadrotorLinear.fmu");
    assert!(
        path.is_file(),
        "{} not found: run `cargo xtask package`",
        path.display()
    );
    let archive = FmuArchive::open(&path).expect("the packaged FMU opens");
    assert_eq!(
        archive.model.guid,
        QuadrotorLinear::interface().guid,
        "{} is stale: run `cargo xtask package`",
        path.display()
    );
    path
}

fn run(s: &Scenario) -> Recording {
    Simulation::new(s, &fmu_dir())
        .unwrap_or_else(|e| panic!("{}: {e}", s.name))
        .run(|_, _| {})
        .unwrap_or_else(|e| panic!("{}: {e}", s.name))
}

/// The scenario flown on both plants: (nonlinear, linear).
fn both(s: &Scenario) -> (Recording, Recording) {
    let model = FmuArchive::open(linear_fmu()).unwrap().model;
    let lin = s.with_fmu("plant", "QuadrotorLinear.fmu", &model).unwrap();
    (run(s), run(&lin))
}

fn col(r: &Recording, name: &str) -> Vec<f64> {
    r.column(name).unwrap_or_else(|| panic!("no column {name}"))
}

fn scenario(file: &str) -> Scenario {
    Scenario::load(repo().join("examples/scenarios").join(file)).unwrap()
}

fn report(what: &str, nl: &Recording, lin: &Recording) -> Vec<(&'static str, f64, Parting)> {
    let rows = partings(nl, lin, &FLIGHT_SIGNALS);
    eprintln!(
        "{what}: where QuadrotorLinear.fmu parts from Quadrotor.fmu under Autopilot.fmu\n{}",
        parting_table(&rows)
    );
    rows
}

fn find(rows: &[(&str, f64, Parting)], name: &str) -> Parting {
    rows.iter()
        .find(|r| r.0 == name)
        .unwrap_or_else(|| panic!("{name} not recorded"))
        .2
}

/// Velocity mode, a 2 m/s climb held for 9 s and then a held altitude: the
/// autopilot flies both plants alike, altitude and climb rate within 5 %
/// of the climb (measured: 0.2 % of the 20 m, 2.0 % of the 2 m/s). Why 5 %:
/// the linear heave damping is the thrust's slope in axial inflow at hover;
/// by momentum theory that slope, ∝ 1/2 + V/(4 √(V²/4 + v_h²)), is 19 %
/// steeper at a 2 m/s climb (v_h ≈ 5.3 m/s), about 10 % on average over the
/// climb: half of it is allowed.
#[test]
fn the_autopilot_climbs_and_holds_the_linear_plant_as_the_nonlinear_one() {
    let (nl, lin) = both(&scenario("climb_and_hold.toml"));
    let rows = report("climb and hold", &nl, &lin);
    let h = col(&nl, "plant.altitude");
    let climb = h.last().unwrap() - h[0];
    assert!(climb > 18.0, "the nonlinear plant climbed {climb} m");
    let alt = find(&rows, "plant.altitude");
    assert!(
        alt.largest < 0.05 * climb,
        "altitude parts by {} m of a {climb} m climb",
        alt.largest
    );
    let v_d = find(&rows, "plant.v_d");
    assert!(
        v_d.largest < 0.05 * 2.0,
        "climb rate parts by {} m/s of 2 m/s",
        v_d.largest
    );
    for angle in ["plant.phi", "plant.theta", "plant.psi"] {
        assert!(find(&rows, angle).first.is_none(), "{angle} parts");
    }
}

/// The evaluation manoeuvre (45° roll and pitch for 10 s, attitude mode):
/// the plants agree in the hover before it and part once the vehicle tilts.
/// The report says where; the test pins what physics says must happen: in
/// hover (t < 2 s) nothing parts, and the altitude parts during the tilt,
/// since the loss of lift of a tilted thrust vector, 1 − cos γ, is of
/// second order in the angles and absent from any linearization.
#[test]
fn in_the_45_degree_manoeuvre_the_plants_part_and_the_report_says_where() {
    let (nl, lin) = both(&scenario("evaluation.toml"));
    let rows = report("45°/45° evaluation manoeuvre, basic autopilot", &nl, &lin);
    for (name, _, p) in &rows {
        if let Some(t) = p.first {
            assert!(t >= 2.0, "{name} parts at {t} s, before the manoeuvre starts");
        }
    }
    let alt = find(&rows, "plant.altitude");
    let t = alt.first.expect("the altitudes part");
    assert!(
        (2.0..14.0).contains(&t),
        "the altitudes part at {t} s, not during the tilt"
    );
}
