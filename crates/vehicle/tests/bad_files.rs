//! A vehicle file with a fault is refused naming the file, the field, the
//! line and the column, and saying what is wrong; nothing is resolved.

use std::path::{Path, PathBuf};

use vehicle::Vehicle;

/// A small valid vehicle: a 1.2 kg quadrotor on 10x4.5 in propellers
/// known by diameter and pitch only (uncalibrated).
const GOOD: &str = r#"name = "Small"
[frame]
arm_length = "0.225 m"
mass = "1.2 kg"
inertia = ["0.012 kg m2", "0.012 kg m2", "0.022 kg m2"]
drag_areas = ["0.02 m2", "0.02 m2", "0.04 m2"]
[motor]
time_constant = "0.02 s"
max_speed = "1100 rad/s"
rotor_inertia = "2e-5 kg m2"
[propeller]
blades = 2
diameter = "10 in"
[propeller.geometry]
pitch = "4.5 in"
"#;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/vehicles")
}

fn parse(text: &str) -> Result<Vehicle, vehicle::VehicleError> {
    Vehicle::parse(text, &dir().join("test.toml"))
}

/// The fault of `text`, as printed: `…/test.toml:LINE:COL: FIELD: message`.
fn fault(text: &str) -> String {
    let e = parse(text).expect_err("the file has a fault");
    let s = e.to_string();
    assert!(s.contains("test.toml:"), "the message names the file: {s}");
    assert!(e.position.is_some(), "the message has a line and column: {s}");
    s
}

#[test]
fn the_good_file_resolves_uncalibrated() {
    let v = parse(GOOD).unwrap_or_else(|e| panic!("{e}"));
    assert!(matches!(v.calibration, vehicle::CalibrationOutcome::Uncalibrated));
    assert!((v.rotor.geometry.radius - 0.127).abs() < 1e-12);
    assert!(v.hover.thrust_to_weight > 1.3, "{:?}", v.hover);
    // the envelope scales with the motor limit and the tip speed
    assert_eq!(v.envelope.omega.last().copied(), Some(1100.0));
}

#[test]
fn an_unknown_or_misspelt_key_is_an_error_at_its_line() {
    let s = fault(&GOOD.replace("mass = ", "masss = "));
    assert!(
        s.contains("test.toml:4:1") && s.contains("unknown field `masss`"),
        "{s}"
    );
    let s = fault(&format!("{GOOD}colour = \"red\"\n"));
    assert!(s.contains("unknown field `colour`"), "{s}");
}

#[test]
fn a_number_without_its_unit_or_with_a_wrong_one_is_refused() {
    let s = fault(&GOOD.replace("mass = \"1.2 kg\"", "mass = 1.2"));
    assert!(s.contains("test.toml:4:8: frame.mass: '1.2' has no unit"), "{s}");
    let s = fault(&GOOD.replace("\"1100 rad/s\"", "\"1100 m/s\""));
    assert!(s.contains("motor.max_speed: 'm/s' is not a unit of rotor speed"), "{s}");
    let s = fault(&GOOD.replace("\"0.02 s\"", "\"-0.02 s\""));
    assert!(s.contains("motor.time_constant: must not be negative"), "{s}");
}

#[test]
fn a_missing_field_is_named() {
    let s = fault(&GOOD.replace("max_speed = \"1100 rad/s\"\n", ""));
    assert!(s.contains("missing field `max_speed`"), "{s}");
    let s = fault(&GOOD.replace("pitch = \"4.5 in\"\n", ""));
    assert!(s.contains("propeller.geometry: give one of uiuc"), "{s}");
}

#[test]
fn a_geometry_file_that_does_not_parse_is_named_with_its_line() {
    let tmp = tempdir();
    std::fs::write(
        tmp.join("geom.txt"),
        "r/R c/R beta\n0.15 0.1 30\n0.5 x 20\n1.0 0.05 10\n",
    )
    .unwrap();
    let text = GOOD.replace(
        "pitch = \"4.5 in\"",
        &format!("uiuc = \"{}\"", tmp.join("geom.txt").display()),
    );
    let s = fault(&text);
    assert!(
        s.contains("propeller.geometry.uiuc") && s.contains("geom.txt, line 3"),
        "{s}"
    );
    let text = GOOD.replace("pitch = \"4.5 in\"", "uiuc = \"no_such_file.txt\"");
    let s = fault(&text);
    assert!(s.contains("cannot read") && s.contains("no_such_file.txt"), "{s}");
}

#[test]
fn calibration_data_of_another_diameter_are_refused() {
    let text = format!(
        "{GOOD}[calibration]\nname = \"APC 11x4.7SF\"\nuiuc_static = \"../../data/uiuc_apcsf_11x4.7/apcsf_11x4.7_static.txt\"\ndiameter = \"11 in\"\n"
    );
    let s = fault(&text);
    assert!(
        s.contains("calibration.diameter: the data are of a 11.00 in propeller, the vehicle's is 10.00 in"),
        "{s}"
    );
}

#[test]
fn a_vehicle_that_cannot_fly_is_refused_with_the_figures() {
    let s = fault(&GOOD.replace("\"1.2 kg\"", "\"8 kg\""));
    assert!(
        s.contains("motor.max_speed: the vehicle cannot fly") && s.contains("times its weight of 78.45 N"),
        "{s}"
    );
}

#[test]
fn mass_and_inertia_from_components() {
    // four 0.1 kg motors at the rotor positions and a 0.8 kg box at the centre
    let a = 0.225 / 2f64.sqrt();
    let mut text = GOOD
        .replace("mass = \"1.2 kg\"\n", "")
        .replace("inertia = [\"0.012 kg m2\", \"0.012 kg m2\", \"0.022 kg m2\"]\n", "");
    text.push_str("[[frame.component]]\nname = \"body\"\nmass = \"0.8 kg\"\nposition = [\"0 m\", \"0 m\", \"0 m\"]\nsize = [\"0.15 m\", \"0.10 m\", \"0.06 m\"]\n");
    for (x, y) in [(a, a), (-a, a), (-a, -a), (a, -a)] {
        text.push_str(&format!(
            "[[frame.component]]\nname = \"motor\"\nmass = \"0.1 kg\"\nposition = [\"{x} m\", \"{y} m\", \"0 m\"]\n"
        ));
    }
    // the frame section is before the others: move the components there
    let v = parse(&text).unwrap_or_else(|e| panic!("{e}"));
    assert!(v.airframe.from_components);
    assert!((v.airframe.mass - 1.2).abs() < 1e-12);
    // Ixx = 0.8 (0.10² + 0.06²)/12 + 4 · 0.1 · a²  (point masses at y = ±a)
    let ixx = 0.8 * (0.01 + 0.0036) / 12.0 + 0.4 * a * a;
    let izz = 0.8 * (0.0225 + 0.01) / 12.0 + 0.4 * 0.225 * 0.225;
    assert!(
        (v.airframe.inertia[0] - ixx).abs() < 1e-12 && (v.airframe.inertia[2] - izz).abs() < 1e-12,
        "{:?}",
        v.airframe.inertia
    );
    // a lopsided set has products of inertia the plant cannot take
    let lop = text.replace(
        "position = [\"0 m\", \"0 m\", \"0 m\"]",
        "position = [\"0.1 m\", \"0.1 m\", \"0 m\"]",
    );
    let s = fault(&lop);
    assert!(s.contains("products of inertia"), "{s}");
}

/// "+", rotor planes above the centre of mass and mirrored spins resolve
/// (the plant and the autopilot fly them, docs/ARCHITECTURE.md §1.3, §4.3);
/// a negative height, an unknown layout and spins that do not alternate are
/// refused at their field.
#[test]
fn the_plus_layout_a_rotor_height_and_mirrored_spins_resolve() {
    let plus = GOOD.replace(
        "arm_length",
        "layout = \"+\"\nrotor_height = \"2 cm\"\nspin = [\"ccw\", \"cw\", \"ccw\", \"cw\"]\narm_length",
    );
    let v = parse(&plus).unwrap_or_else(|e| panic!("{e}"));
    let a = &v.airframe;
    assert_eq!(
        (a.layout, a.spin),
        (vehicle::Layout::Plus, vehicle::SpinPattern::Mirrored)
    );
    assert_eq!((a.layout.code(), a.spin.mirrored()), (2, true));
    assert!((a.rotor_height - 0.02).abs() < 1e-15, "{}", a.rotor_height);
    let d = parse(GOOD).unwrap();
    assert_eq!((d.airframe.layout.code(), d.airframe.spin.mirrored()), (1, false));
    assert_eq!(d.airframe.rotor_height, 0.0);
    let s = fault(&GOOD.replace("arm_length", "rotor_height = \"-0.02 m\"\narm_length"));
    assert!(s.contains("frame.rotor_height") && s.contains("negative"), "{s}");
    let s = fault(&GOOD.replace("arm_length", "layout = \"h\"\narm_length"));
    assert!(s.contains("frame.layout: 'h' is not a layout"), "{s}");
    let s = fault(&GOOD.replace("arm_length", "spin = [\"cw\", \"cw\", \"ccw\", \"ccw\"]\narm_length"));
    assert!(s.contains("frame.spin: the spins of rotors 1-4 must alternate"), "{s}");
}

fn tempdir() -> &'static Path {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let d = std::env::temp_dir().join(format!("vehicle-tests-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    })
}

/// The `[powertrain]` section: its values in SI, a misspelt key or a wrong
/// unit refused at its line.
#[test]
fn the_powertrain_section_resolves_and_its_faults_are_named() {
    let section = r#"[powertrain]
kv = "775 rpm/V"
resistance = "100 mOhm"
no_load_current = "0.31 A"
cells_series = 4
cell_capacity = "5000 mAh"
cell_cutoff = "3.3 V"
initial_soc = 0.8
"#;
    let v = parse(&format!("{GOOD}{section}")).unwrap_or_else(|e| panic!("{e}"));
    let p = v.powertrain.expect("the section");
    assert!((p.kt - 60.0 / (2.0 * std::f64::consts::PI * 775.0)).abs() < 1e-15);
    assert!((p.resistance - 0.1).abs() < 1e-15);
    assert_eq!((p.cells_series, p.cells_parallel), (4, None));
    assert!((p.cell_capacity - 18000.0).abs() < 1e-9);
    assert_eq!((p.cell_cutoff, p.initial_soc, p.cell_r0), (Some(3.3), Some(0.8), None));
    assert!(parse(GOOD).unwrap().powertrain.is_none(), "off without the section");
    let s = fault(&format!("{GOOD}{}", section.replace("kv = ", "kvv = ")));
    assert!(s.contains("test.toml:17:1") && s.contains("unknown field `kvv`"), "{s}");
    let s = fault(&format!("{GOOD}{}", section.replace("\"0.31 A\"", "\"0.31 V\"")));
    assert!(
        s.contains("test.toml:19:") && s.contains("powertrain.no_load_current") && s.contains("not a unit of current"),
        "{s}"
    );
    let s = fault(&format!("{GOOD}{}", section.replace("0.8", "1.2")));
    assert!(
        s.contains("powertrain.initial_soc: must be a number from 0 to 1"),
        "{s}"
    );
}
