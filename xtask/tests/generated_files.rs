//! The committed C header matches what the code generates, and the
//! interface carries every variable of docs/ARCHITECTURE.md §5 with its unit
//! (the committed modelDescription/*.xml: fmus/*/tests/model_description.rs).

use std::collections::BTreeSet;

use fmi_export::logging::MemoryLog;
use fmi_export::variables::{Access, BaseType, Causality};
use fmi_export::FmuModel;
use quadrotor_autopilot::Autopilot;
use quadrotor_plant::Quadrotor;

mod common;

fn repo(path: &str) -> String {
    std::fs::read_to_string(xtask::repo_root().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

// The five committed modelDescription/*.xml are checked by each FMU
// crate's own test (fmus/*/tests/model_description.rs), so that plain
// `cargo test` checks them.

#[test]
fn committed_c_header_is_current() {
    let generated = xtask::codegen::c_header().unwrap();
    assert!(
        repo("include/quadrotor_fmu_fmi2.h") == generated,
        "include/quadrotor_fmu_fmi2.h is stale: run `cargo xtask codegen`"
    );
}

#[test]
fn the_header_declares_all_44_functions() {
    let h = &xtask::codegen::c_header().unwrap();
    let n = h
        .lines()
        .filter(|l| !l.starts_with([' ', '*', '/', '#']) && !l.starts_with("typedef") && l.contains('('))
        .filter(|l| {
            l.split('(')
                .next()
                .and_then(|head| head.rsplit([' ', '*']).next())
                .is_some_and(|name| name.starts_with("fmi2"))
        })
        .count();
    assert_eq!(n, 44, "{h}");
}

/// The plant's rows (`quadrotor_plant::interface`, one per parameter,
/// input and output): (name, causality, unit). The table is built from
/// them; this is what it must carry.
fn plant_rows() -> Vec<(&'static str, Causality, Option<&'static str>)> {
    use quadrotor_plant::interface::{Flow, Kind, PARAMETERS, SIGNALS};
    let signals = SIGNALS.iter().map(|s| {
        let causality = match s.flow {
            Flow::Input(..) => Causality::Input,
            Flow::Output(_) => Causality::Output,
        };
        (s.name, causality, Some(s.unit))
    });
    let parameters = PARAMETERS.iter().map(|p| {
        let unit = match p.kind {
            Kind::Real { unit, .. } => Some(unit),
            _ => None,
        };
        (p.name, Causality::Parameter, unit)
    });
    signals.chain(parameters).collect()
}

/// The names docs/ARCHITECTURE.md §5.2 lists for Quadrotor: every
/// `identifier` in backticks on the bullets of its Quadrotor part, with
/// `a_1` … `a_4` standing for a_1, a_2, a_3, a_4.
fn spec_names() -> BTreeSet<String> {
    let doc = repo("docs/ARCHITECTURE.md");
    let section = &doc[doc.find("### 5.2 Variables").expect("§5.2")..];
    let quadrotor = &section[section.find("**Quadrotor**").expect("its Quadrotor part")..];
    let quadrotor = &quadrotor[..quadrotor.find("**Autopilot**").expect("followed by the Autopilot")];
    let bullets: String = quadrotor.split("\n* ").skip(1).collect::<Vec<_>>().join(" ");
    let is_name = |t: &str| !t.is_empty() && t.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    // odd segments are in backticks, even ones between them
    let segments: Vec<&str> = bullets.split('`').collect();
    let mut names = BTreeSet::new();
    for k in (1..segments.len()).step_by(2) {
        let t = segments[k];
        if !is_name(t) {
            continue;
        }
        names.insert(t.to_string());
        // `a_1` … `a_4`
        let (Some(stem), Some(between), Some(last)) = (t.strip_suffix("_1"), segments.get(k + 1), segments.get(k + 2))
        else {
            continue;
        };
        if between.trim() == "…" {
            let end: u32 = last
                .strip_prefix(&format!("{stem}_"))
                .and_then(|n| n.parse().ok())
                .expect(last);
            names.extend((2..end).map(|i| format!("{stem}_{i}")));
        }
    }
    names
}

/// Every row of the plant is a variable of the table with its causality and
/// unit, a description, and a line in the XML; the table has nothing else
/// (the count is exact); and docs/ARCHITECTURE.md §5.2 lists exactly these
/// names.
#[test]
fn every_row_is_a_variable_with_its_causality_and_unit_and_listed_in_section_5() {
    let iface = Quadrotor::interface();
    let xml = &iface.model_description;
    let rows = plant_rows();
    for (name, causality, unit) in &rows {
        let v = iface.table.by_name(name).unwrap_or_else(|| panic!("{name} missing"));
        assert_eq!(v.causality, *causality, "{name}");
        assert_eq!(v.unit, *unit, "{name}");
        assert!(!v.description.is_empty());
        assert!(xml.contains(&format!("name=\"{name}\"")), "{name} not in the XML");
    }
    assert_eq!(iface.table.all().len(), rows.len(), "no variable beyond the rows");
    let table: BTreeSet<String> = rows.iter().map(|r| r.0.to_string()).collect();
    let spec = spec_names();
    let missing: Vec<_> = table.difference(&spec).collect();
    let extra: Vec<_> = spec.difference(&table).collect();
    assert!(
        missing.is_empty() && extra.is_empty(),
        "docs/ARCHITECTURE.md §5.2 does not list {missing:?}; it lists {extra:?}, which Quadrotor.fmu does not have"
    );
    assert!(
        !xml.contains("name=\"time\""),
        "no independent time variable (docs/ARCHITECTURE.md §5)"
    );
    let kind = |n: &str| iface.table.by_name(n).unwrap().base_type();
    assert_eq!(kind("rotor_model"), BaseType::Integer);
    assert_eq!(kind("six_component_loads"), BaseType::Boolean);
    assert_eq!(kind("loadmap_file"), BaseType::String);
}

#[test]
fn guid_follows_the_content() {
    let iface = Quadrotor::interface();
    assert!(iface.model_description.contains(&format!("guid=\"{}\"", iface.guid)));
    // A different start value is a different interface: a different GUID.
    let mut other = Quadrotor::default();
    other.parameters_mut().vehicle.mass = 6.0;
    let (g2, _) = fmi_export::fmi2::model_description::generate::<Quadrotor>(
        &iface.table,
        &iface.units,
        &iface.default_experiment,
        &other,
    );
    assert_ne!(g2, iface.guid);
    let (g3, x3) = fmi_export::fmi2::model_description::generate::<Quadrotor>(
        &iface.table,
        &iface.units,
        &iface.default_experiment,
        &Quadrotor::default(),
    );
    assert_eq!(
        (g3, x3),
        (iface.guid.clone(), iface.model_description.clone()),
        "deterministic"
    );
}

/// Perturb each input and exact parameter from its start value; an output's
/// initial value may only change if the knob is among its declared
/// InitialUnknowns dependencies (an independent check of the table).
#[test]
fn declared_initial_dependencies_cover_what_really_changes() {
    let iface = Quadrotor::interface();
    let initial_outputs = |m: &Quadrotor| -> Vec<(&'static str, u64)> {
        let mut m = m.clone();
        m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap();
        iface
            .table
            .all()
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| match v.access {
                Access::Real { get, .. } => (v.name, get(&m).to_bits()),
                _ => unreachable!("all outputs are Real"),
            })
            .collect()
    };
    // with the powertrain off and on (its outputs move only when on)
    for powered in [false, true] {
        let mut base_model = Quadrotor::with_aero(common::default_aero());
        base_model.parameters_mut().powertrain.enabled = powered;
        // Off the trivial point, so that every dependency can show.
        let initial = &mut base_model.parameters_mut().initial;
        initial.rates = [0.3, -0.2, 0.1];
        initial.euler = [0.1, 0.2, 0.3];
        initial.velocity = [1.0, 2.0, 3.0];
        base_model.inputs_mut().wind_ned = [1.0, -2.0, 0.5];
        let base = initial_outputs(&base_model);
        for knob in iface
            .table
            .all()
            .iter()
            .filter(|v| matches!(v.causality, Causality::Input | Causality::Parameter))
        {
            let mut m = base_model.clone();
            match knob.access {
                Access::Real {
                    get, set: Some(set), ..
                } => {
                    // up, or down from the top of the row's range
                    let x = get(&m);
                    let up = x * 1.001 + 1e-4;
                    let y = if knob.max.is_some_and(|max| up > max) {
                        x * 0.999 - 1e-4
                    } else {
                        up
                    };
                    set(&mut m, y).unwrap()
                }
                Access::Boolean { get, set: Some(set) } => {
                    let x = !get(&m);
                    set(&mut m, x).unwrap()
                }
                Access::Integer { get, set: Some(set) }
                | Access::Enumeration {
                    get, set: Some(set), ..
                } => {
                    // rotor_model: the map (2) against the quadratic model (1).
                    let x = if get(&m) == 1 { 2 } else { 1 };
                    set(&mut m, x).unwrap()
                }
                // loadmap_file: another file would need another map in the
                // resources; it is declared wherever the map's loads reach.
                _ => continue,
            }
            for ((name, a), (_, b)) in base.iter().zip(initial_outputs(&m)) {
                if *a != b {
                    let out = iface.table.by_name(name).unwrap();
                    assert!(
                        iface.table.initial_dependencies(out).contains(&knob.name),
                        "{name} changes with {} but does not declare it (powertrain {powered})",
                        knob.name
                    );
                }
            }
        }
    }
}

/// docs/ARCHITECTURE.md §5, Autopilot: (name, causality, unit), plus the parameters beyond
/// the names docs/ARCHITECTURE.md §5 spells out (it asks for all loop gains `kp_…`, `ki_…`,
/// `kd_…` and the adaptive law's parameters).
const SPEC_AUTOPILOT: &[(&str, Causality, Option<&str>)] = {
    use Causality::*;
    &[
        ("v_n", Input, Some("m/s")),
        ("v_e", Input, Some("m/s")),
        ("v_d", Input, Some("m/s")),
        ("p", Input, Some("rad/s")),
        ("q", Input, Some("rad/s")),
        ("r", Input, Some("rad/s")),
        ("phi", Input, Some("rad")),
        ("theta", Input, Some("rad")),
        ("psi", Input, Some("rad")),
        ("altitude", Input, Some("m")),
        ("mode", Input, None),
        ("u_ref", Input, Some("m/s")),
        ("v_ref", Input, Some("m/s")),
        ("climb_rate_ref", Input, Some("m/s")),
        ("psi_ref", Input, Some("rad")),
        ("phi_ref", Input, Some("rad")),
        ("theta_ref", Input, Some("rad")),
        ("omega_cmd_1", Output, Some("rad/s")),
        ("omega_cmd_2", Output, Some("rad/s")),
        ("omega_cmd_3", Output, Some("rad/s")),
        ("omega_cmd_4", Output, Some("rad/s")),
        ("phi_demand", Output, Some("rad")),
        ("theta_demand", Output, Some("rad")),
        ("altitude_hold", Output, Some("m")),
        ("u_phi", Output, Some("rad/s")),
        ("u_theta", Output, Some("rad/s")),
        ("u_psi", Output, Some("rad/s")),
        ("u_w", Output, Some("rad/s")),
        ("delta_omega_gamma", Output, Some("rad/s")),
        ("delta_omega_velocity", Output, Some("rad/s")),
        ("omega_hover", Parameter, Some("rad/s")),
        ("w_omega", Parameter, Some("1")),
        ("omega_min", Parameter, Some("rad/s")),
        ("omega_max", Parameter, Some("rad/s")),
        ("max_tilt", Parameter, Some("rad")),
        ("enhanced_altitude", Parameter, None),
        ("k_gamma", Parameter, Some("1")),
        ("enhanced_azimuth", Parameter, None),
        ("k_wf", Parameter, Some("1/(rad.s)")),
        ("washout_time_constant", Parameter, Some("s")),
        ("enhanced_velocity", Parameter, None),
        ("thrust_model_radius", Parameter, Some("m")),
        ("thrust_model_c_ax", Parameter, Some("1")),
        ("thrust_model_c_ax2", Parameter, Some("1")),
        ("thrust_model_c_ip2", Parameter, Some("1")),
        ("thrust_model_c_axip2", Parameter, Some("1")),
        ("thrust_model_c_ip4", Parameter, Some("1")),
        ("layout", Parameter, None),
        ("spin_mirrored", Parameter, None),
    ]
};

#[test]
fn every_spec_autopilot_variable_is_there_with_its_causality_and_unit() {
    use fmi_export::variables::Variability;
    let iface = Autopilot::interface();
    let xml = &iface.model_description;
    for (name, causality, unit) in SPEC_AUTOPILOT {
        let v = iface.table.by_name(name).unwrap_or_else(|| panic!("{name} missing"));
        assert_eq!(v.causality, *causality, "{name}");
        assert_eq!(v.unit, *unit, "{name}");
        assert!(xml.contains(&format!("name=\"{name}\"")), "{name} not in the XML");
    }
    for v in iface.table.all() {
        assert!(!v.description.is_empty(), "{}", v.name);
        match v.causality {
            // gains and switches are tunable during a run (docs/ARCHITECTURE.md §5)
            Causality::Parameter => assert_eq!(v.variability, Variability::Tunable, "{}", v.name),
            // measured and operator Real inputs may vary continuously
            Causality::Input => {
                let expected = if v.base_type() == BaseType::Real {
                    Variability::Continuous
                } else {
                    Variability::Discrete
                };
                assert_eq!(v.variability, expected, "{}", v.name)
            }
            // a sampled controller: every output is piecewise constant
            // between communication points
            Causality::Output => assert_eq!(v.variability, Variability::Discrete, "{}", v.name),
            Causality::Local | Causality::CalculatedParameter | Causality::Independent => {
                panic!("{}: the autopilot declares no {:?}", v.name, v.causality)
            }
        }
        if v.base_type() == BaseType::Real {
            assert!(v.unit.is_some(), "{} has no unit", v.name);
        }
    }
    // every loop has its gains, named after the loop
    for lp in ["u", "v", "w", "psi"] {
        for k in ["kp", "ki", "kd"] {
            assert!(iface.table.by_name(&format!("{k}_{lp}")).is_some(), "{k}_{lp}");
        }
    }
    for lp in ["phi", "theta", "h"] {
        assert!(iface.table.by_name(&format!("kp_{lp}")).is_some(), "kp_{lp}");
    }
    assert!(
        !xml.contains("name=\"time\""),
        "no independent time variable (docs/ARCHITECTURE.md §5)"
    );
    let kind = |n: &str| iface.table.by_name(n).unwrap().base_type();
    assert_eq!(kind("mode"), BaseType::Integer);
    assert_eq!(kind("enhanced_altitude"), BaseType::Boolean);
    assert_eq!(kind("enhanced_azimuth"), BaseType::Boolean);
    // the autopilot's measured inputs are the plant's outputs of the same name and unit
    let plant = Quadrotor::interface();
    for v in iface.table.all().iter().filter(|v| v.causality == Causality::Input) {
        if let Some(p) = plant.table.by_name(v.name) {
            assert_eq!(p.causality, Causality::Output, "{}", v.name);
            assert_eq!(p.unit, v.unit, "{}", v.name);
        }
    }
    for i in 1..=4 {
        let name = format!("omega_cmd_{i}");
        assert_eq!(plant.table.by_name(&name).unwrap().causality, Causality::Input);
        assert_eq!(iface.table.by_name(&name).unwrap().causality, Causality::Output);
    }
}

/// The autopilot's outputs after initialization may only change with the
/// knobs they declare (perturb every input and parameter, as for the plant).
#[test]
fn autopilot_initial_dependencies_cover_what_really_changes() {
    let iface = Autopilot::interface();
    let initial_outputs = |m: &Autopilot| -> Vec<(&'static str, u64)> {
        let mut m = m.clone();
        m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap();
        iface
            .table
            .all()
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| match v.access {
                Access::Real { get, .. } => (v.name, get(&m).to_bits()),
                _ => unreachable!("all outputs are Real"),
            })
            .collect()
    };
    let mut base_model = Autopilot::default();
    // Off the trivial point: a tilted, moving, climbing vehicle with references set.
    base_model.measured_mut().v_ned = [1.0, -2.0, 0.5];
    base_model.measured_mut().rates = [0.1, -0.2, 0.3];
    base_model.measured_mut().euler = [0.1, 0.2, 0.3];
    base_model.measured_mut().altitude = 50.0;
    base_model.operator_mut().u_ref = 1.0;
    base_model.operator_mut().phi_ref = 0.2;
    base_model.params_mut().omega_hover = 610.0; // inside the limits, so every limit can show
    let base = initial_outputs(&base_model);
    for knob in iface
        .table
        .all()
        .iter()
        .filter(|v| matches!(v.causality, Causality::Input | Causality::Parameter))
    {
        let mut m = base_model.clone();
        let changed = match knob.access {
            Access::Real {
                get, set: Some(set), ..
            } => {
                let x = get(&m) * 0.999 - 1e-4;
                set(&mut m, x)
            }
            Access::Boolean { get, set: Some(set) } => {
                let x = !get(&m);
                set(&mut m, x)
            }
            Access::Integer { get, set: Some(set) }
            | Access::Enumeration {
                get, set: Some(set), ..
            } => {
                // a neighbouring code: down from the top of the range, else up
                let x = get(&m);
                let x = if knob.max == Some(f64::from(x)) { x - 1 } else { x + 1 };
                set(&mut m, x)
            }
            _ => continue,
        };
        changed.unwrap_or_else(|e| panic!("{}: {e}", knob.name));
        for ((name, a), (_, b)) in base.iter().zip(initial_outputs(&m)) {
            if *a != b {
                let out = iface.table.by_name(name).unwrap();
                assert!(
                    iface.table.initial_dependencies(out).contains(&knob.name),
                    "{name} changes with {} but does not declare it",
                    knob.name
                );
            }
        }
    }
    // and the declared ones are real: the rotor commands follow omega_hover
    let mut m = base_model.clone();
    m.params_mut().omega_hover = 620.0;
    assert_ne!(initial_outputs(&m)[0], base[0]);
}

/// No direct feedthrough (the discrete-time design): after a step, setting
/// any input changes no output until the next step; ModelStructure says so.
#[test]
fn autopilot_outputs_do_not_feed_through() {
    let iface = Autopilot::interface();
    assert!(iface.model_description.contains(r#"dependencies=""/>"#));
    let mut m = Autopilot::default();
    let mut log = MemoryLog::default();
    m.measured_mut().altitude = 50.0;
    m.exit_initialization(0.0, &mut log).unwrap();
    m.do_step(0.0, 1e-3, &mut log).unwrap();
    let outputs = |m: &Autopilot| -> Vec<u64> {
        iface
            .table
            .all()
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| match v.access {
                Access::Real { get, .. } => get(m).to_bits(),
                _ => unreachable!(),
            })
            .collect()
    };
    let before = outputs(&m);
    for v in iface.table.all().iter().filter(|v| v.causality == Causality::Input) {
        match v.access {
            Access::Real {
                get, set: Some(set), ..
            } => {
                let x = get(&m) + 0.3;
                set(&mut m, x).unwrap()
            }
            Access::Integer { get, set: Some(set) }
            | Access::Enumeration {
                get, set: Some(set), ..
            } => {
                let x = 1 - get(&m);
                set(&mut m, x).unwrap()
            }
            _ => unreachable!(),
        }
    }
    assert_eq!(outputs(&m), before, "inputs reach the outputs only through a step");
    m.do_step(1e-3, 1e-3, &mut log).unwrap();
    assert_ne!(outputs(&m), before, "and they do after it");
}

/// The text of the first `<tag …>` element of `xml` whose attributes contain
/// `needle` (up to its `>`).
fn element<'a>(xml: &'a str, needle: &str) -> &'a str {
    let at = xml.find(needle).unwrap_or_else(|| panic!("{needle} not in the XML"));
    let start = if needle.starts_with('<') {
        at
    } else {
        xml[..at].rfind('<').unwrap()
    };
    let end = at + xml[at..].find('>').unwrap();
    &xml[start..=end]
}

/// The autopilot's outputs change only in fmi2DoStep: discrete. The plant's
/// outputs are continuous; every non-Real input is discrete.
#[test]
fn variability_of_outputs_and_inputs() {
    use fmi_export::variables::Variability;
    let ap = Autopilot::interface();
    for v in ap.table.all().iter().filter(|v| v.causality == Causality::Output) {
        assert_eq!(v.variability, Variability::Discrete, "{}", v.name);
        assert!(
            element(&ap.model_description, &format!(r#"name="{}""#, v.name)).contains(r#"variability="discrete""#),
            "{}",
            v.name
        );
    }
    let plant = Quadrotor::interface();
    for v in plant.table.all().iter().filter(|v| v.causality == Causality::Output) {
        assert_eq!(v.variability, Variability::Continuous, "{}", v.name);
    }
    for v in ap
        .table
        .all()
        .iter()
        .filter(|v| v.causality == Causality::Input && v.base_type() != BaseType::Real)
    {
        assert_eq!(v.variability, Variability::Discrete, "{}", v.name);
    }
    for v in plant.table.all() {
        if v.base_type() != BaseType::Real && v.causality == Causality::Input {
            assert_eq!(v.variability, Variability::Discrete, "{}", v.name);
        }
    }
}

/// A Co-Simulation-only FMU carries no Model Exchange attribute
/// (numberOfEventIndicators is ignored for Co-Simulation, FMI 2.0.4 §2.2.1).
#[test]
fn no_model_exchange_attributes() {
    for xml in [
        &Quadrotor::interface().model_description,
        &Autopilot::interface().model_description,
    ] {
        for me in [
            "numberOfEventIndicators",
            "<ModelExchange",
            "<Derivatives",
            "completedIntegratorStepNotNeeded",
        ] {
            assert!(!xml.contains(me), "{me} in a Co-Simulation-only description");
        }
    }
}

/// The autopilot's parameters with a range the model enforces.
const AUTOPILOT_RANGES: &[(&str, Option<f64>, Option<f64>)] = &[
    // AutopilotParams::validate and the setters
    ("omega_hover", Some(0.0), None),
    ("w_omega", Some(0.0), Some(1.0)),
    ("omega_min", Some(0.0), None),
    ("omega_max", Some(0.0), None),
    ("max_tilt", Some(0.0), Some(std::f64::consts::FRAC_PI_2)),
    ("ki_velocity_error_scale", Some(0.0), None),
    ("derivative_time_constant", Some(0.0), None),
    ("max_climb_rate", Some(0.0), None),
    ("ki_psi_error_scale", Some(0.0), None),
    ("max_yaw_command", Some(0.0), None),
    ("k_gamma", Some(0.0), None),
    ("washout_time_constant", Some(0.0), None),
    ("thrust_model_radius", Some(0.0), None),
];

/// The ranges written to the XML (min/max) on the parameters where the
/// models enforce one: the plant's from its rows
/// (`quadrotor_plant::interface::PARAMETERS`), the autopilot's above.
fn ranges() -> Vec<(&'static str, &'static str, Option<f64>, Option<f64>)> {
    use quadrotor_plant::interface::{Kind, PARAMETERS};
    let plant = PARAMETERS.iter().filter_map(|p| match p.kind {
        Kind::Real {
            range: Some((min, max)),
            ..
        } => Some(("Quadrotor", p.name, Some(min), Some(max))),
        _ => None,
    });
    let autopilot = AUTOPILOT_RANGES.iter().map(|&(n, min, max)| ("Autopilot", n, min, max));
    plant.chain(autopilot).collect()
}

/// The plant's ranges docs/ARCHITECTURE.md §5.3 states (mass 1 g…10 t,
/// inertias 10⁻⁹…10⁴ kg·m², arm 1 mm…10 m, rotor height 0…10 m, ρ 10⁻³…10 kg/m³, k_thrust
/// 10⁻¹²…1, omega_max 1…10⁴ rad/s, max_step 1 µs…1 s, the initial
/// velocities ±250 m/s and rates ±200 rad/s), against the rows.
#[test]
fn the_plants_rows_carry_the_ranges_section_5_3_states() {
    let stated: &[(&str, f64, f64)] = &[
        ("mass", 1e-3, 1e4),
        ("Ixx", 1e-9, 1e4),
        ("Izz", 1e-9, 1e4),
        ("arm_length", 1e-3, 10.0),
        ("rotor_height", 0.0, 10.0),
        ("rho", 1e-3, 10.0),
        ("k_thrust", 1e-12, 1.0),
        ("omega_max", 1.0, 1e4),
        ("max_step", 1e-6, 1.0),
        ("u0", -250.0, 250.0),
        ("w0", -250.0, 250.0),
        ("p0", -200.0, 200.0),
        ("r0", -200.0, 200.0),
    ];
    let iface = Quadrotor::interface();
    for &(name, min, max) in stated {
        let v = iface.table.by_name(name).unwrap();
        assert_eq!((v.min, v.max), (Some(min), Some(max)), "{name}");
    }
    let wind = iface.table.by_name("wind_n").unwrap();
    assert_eq!((wind.min, wind.max), (Some(-250.0), Some(250.0)));
}

#[test]
fn ranged_parameters_carry_min_and_max_in_the_xml() {
    let mut gains = 0;
    for v in Autopilot::interface().table.all() {
        if v.name.len() > 3 && ["kp_", "ki_", "kd_"].contains(&&v.name[..3]) && !v.name.ends_with("_scale") {
            assert_eq!(v.min, Some(0.0), "gain {} is >= 0", v.name);
            gains += 1;
        }
    }
    assert_eq!(gains, 17);
    for (model, name, min, max) in ranges() {
        let (xml, table_min, table_max) = match model {
            "Quadrotor" => {
                let v = Quadrotor::interface().table.by_name(name).unwrap();
                (&Quadrotor::interface().model_description, v.min, v.max)
            }
            _ => {
                let v = Autopilot::interface().table.by_name(name).unwrap();
                (&Autopilot::interface().model_description, v.min, v.max)
            }
        };
        assert_eq!((table_min, table_max), (min, max), "{model}.{name}");
        let var = &xml[xml.find(&format!(r#"<ScalarVariable name="{name}""#)).unwrap()..];
        let real = element(var, "<Real");
        let attr = |a: &str, x: Option<f64>| match x {
            Some(x) => assert!(real.contains(&format!(r#"{a}="{x:?}""#)), "{model}.{name}: {real}"),
            None => assert!(!real.contains(&format!(" {a}=")), "{model}.{name}: {real}"),
        };
        attr("min", min);
        attr("max", max);
    }
}

/// The table's min/max say what the models enforce, no more and no less:
/// a value just outside a declared bound is refused by the model itself
/// (setter or exit-initialization validation, bypassing the export layer's
/// check of the bound), and a negative value of a parameter without a
/// declared minimum is accepted.
#[test]
fn table_ranges_are_what_the_models_enforce() {
    fn check<M: FmuModel>(base: &M, ranged: &mut Vec<&'static str>) {
        for v in M::interface()
            .table
            .all()
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
        {
            let Access::Real {
                get, set: Some(set), ..
            } = v.access
            else {
                continue;
            };
            let refused = |x: f64| {
                let mut m = base.clone();
                set(&mut m, x).is_err() || m.exit_initialization(0.0, &mut MemoryLog::default()).is_err()
            };
            let x0 = get(base);
            match v.min {
                Some(min) => {
                    let below = min - 1e-9 * min.abs().max(1.0);
                    assert!(refused(below), "{}: {below} is below min = {min} but accepted", v.name);
                    ranged.push(v.name);
                }
                None => assert!(
                    !refused(x0 - 0.1),
                    "{} = {} is refused: the table should declare its minimum",
                    v.name,
                    x0 - 0.1
                ),
            }
            match v.max {
                Some(max) => {
                    let above = max + 1e-9 * max.abs().max(1.0);
                    assert!(refused(above), "{}: {above} is above max = {max} but accepted", v.name);
                }
                None => assert!(
                    !refused(x0 * 1.01 + 1e-3),
                    "{} = {} is refused: the table should declare its maximum",
                    v.name,
                    x0 * 1.01 + 1e-3
                ),
            }
        }
    }
    let mut ranged = Vec::new();
    check(&Quadrotor::with_aero(common::default_aero()), &mut ranged);
    check(&Autopilot::default(), &mut ranged);
    let mut expected: Vec<&str> = ranges().iter().map(|r| r.1).collect();
    expected.extend(
        Autopilot::interface()
            .table
            .all()
            .iter()
            .filter(|v| {
                v.name.len() > 3 && ["kp_", "ki_", "kd_"].contains(&&v.name[..3]) && !v.name.ends_with("_scale")
            })
            .map(|v| v.name),
    );
    ranged.sort_unstable();
    expected.sort_unstable();
    assert_eq!(ranged, expected);
}

/// Wind.fmu's ranges likewise: every ranged Real parameter refuses a value
/// just outside its bounds by itself (setter or initialization).
#[test]
fn wind_table_ranges_are_what_the_model_enforces() {
    // without the shear: its profile may exceed 100 m/s aloft for legal
    // wind_speed, reference_height and roughness_length, which the model
    // refuses as a whole (wind_model.rs tests that)
    let mut base = wind::Wind::default();
    base.parameters_mut().wind_shear = false;
    for v in wind::Wind::interface()
        .table
        .all()
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        let Access::Real { set: Some(set), .. } = v.access else {
            continue;
        };
        let refused = |x: f64| {
            let mut m = base.clone();
            set(&mut m, x).is_err() || m.exit_initialization(0.0, &mut MemoryLog::default()).is_err()
        };
        let (min, max) = (v.min.expect(v.name), v.max.expect(v.name));
        assert!(
            refused(min - 1e-9 * min.abs().max(1.0)),
            "{}: below min accepted",
            v.name
        );
        assert!(
            refused(max + 1e-9 * max.abs().max(1.0)),
            "{}: above max accepted",
            v.name
        );
        assert!(!refused(min) && !refused(max), "{}: a bound itself is refused", v.name);
    }
}

/// The GUID is a name-based UUID of the description's content: any change
/// of the description (here a variable's type and its variability) changes it.
#[test]
fn guid_changes_with_the_description() {
    use fmi_export::variables::{EnumerationItem, EnumerationType, Initial, Variability, Variable, VariableTable};
    static TY: EnumerationType = EnumerationType {
        name: "T",
        description: "t",
        items: &[EnumerationItem {
            name: "one",
            value: 1,
            description: "1",
        }],
    };
    let table = |enumeration: bool, variability: Variability| {
        let access = if enumeration {
            Access::Enumeration {
                ty: &TY,
                get: |_: &Quadrotor| 1,
                set: None,
            }
        } else {
            Access::Integer {
                get: |_: &Quadrotor| 1,
                set: None,
            }
        };
        VariableTable::new(vec![Variable {
            name: "n",
            vr: 1,
            causality: Causality::Parameter,
            variability,
            initial: Some(Initial::Exact),
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: "n",
            access,
            initial_dependencies: fmi_export::variables::Dependencies::NONE,
        }])
    };
    let iface = Quadrotor::interface();
    let guid = |t: &VariableTable<Quadrotor>| {
        let (guid, xml) = fmi_export::fmi2::model_description::generate::<Quadrotor>(
            t,
            &iface.units,
            &iface.default_experiment,
            &Quadrotor::default(),
        );
        assert!(xml.contains(&format!("guid=\"{guid}\"")));
        guid
    };
    // the export layer's Enumeration: a SimpleType in TypeDefinitions
    // (after UnitDefinitions, before LogCategories), the variable declares it
    let (_, xml) = fmi_export::fmi2::model_description::generate::<Quadrotor>(
        &table(true, Variability::Fixed),
        &iface.units,
        &iface.default_experiment,
        &Quadrotor::default(),
    );
    let at = |tag: &str| xml.find(tag).unwrap_or_else(|| panic!("{tag} missing:\n{xml}"));
    assert!(at("</UnitDefinitions>") < at("<TypeDefinitions>") && at("</TypeDefinitions>") < at("<LogCategories>"));
    assert!(xml.contains(
        "    <SimpleType name=\"T\" description=\"t\">\n      <Enumeration>\n        <Item name=\"one\" value=\"1\" description=\"1\"/>\n      </Enumeration>\n    </SimpleType>\n"
    ));
    assert!(xml.contains(r#"<Enumeration declaredType="T" start="1"/>"#), "{xml}");
    let (_, plain) = fmi_export::fmi2::model_description::generate::<Quadrotor>(
        &table(false, Variability::Fixed),
        &iface.units,
        &iface.default_experiment,
        &Quadrotor::default(),
    );
    assert!(!plain.contains("TypeDefinitions"), "none without an Enumeration");
    let a = guid(&table(true, Variability::Fixed));
    assert_eq!(a, guid(&table(true, Variability::Fixed)), "deterministic");
    assert_ne!(a, guid(&table(false, Variability::Fixed)), "Integer vs Enumeration");
    assert_ne!(a, guid(&table(true, Variability::Tunable)), "fixed vs tunable");
}
