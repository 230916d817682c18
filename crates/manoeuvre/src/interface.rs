//! The FMI variable table of Manoeuvre.fmu (docs/ARCHITECTURE.md §13): one
//! output per signal of [`SIGNALS`] (value references 1–14, named after the
//! inputs they drive) and the String parameter `schedule_file` (100).

use std::sync::OnceLock;

use fmi_export::fmi2::model_description::{DefaultExperiment, UnitDefinition};
use fmi_export::variables::{row, Access, Causality, Dependencies, Initial, Variability, Variable, VariableTable};
use fmi_export::Interface;

use crate::model::Manoeuvre;
use crate::signals::{Kind, MODE, SIGNALS};

type M = Manoeuvre;

/// Every output depends on the schedule at initialization.
const ON_SCHEDULE: Dependencies = Dependencies::On(&["schedule_file"]);

/// The getter of output `I` (a function per index: the table holds `fn`s).
fn value<const I: usize>(m: &M) -> f64 {
    m.values[I]
}

fn output<const I: usize>() -> Variable<M> {
    let s = &SIGNALS[I];
    let range = |x: f64| x.is_finite().then_some(x);
    match s.kind {
        Kind::Real => Variable {
            min: range(s.range.0),
            max: range(s.range.1),
            ..row::output(s.name, s.vr, s.unit, s.description, value::<I>, ON_SCHEDULE)
        },
        Kind::Integer => Variable {
            name: s.name,
            vr: s.vr,
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: None,
            unit: None,
            display_unit: None,
            min: range(s.range.0),
            max: range(s.range.1),
            description: s.description,
            access: Access::Integer {
                get: |m| m.values[MODE] as i32,
                set: None,
            },
            initial_dependencies: ON_SCHEDULE,
        },
    }
}

fn variables() -> Vec<Variable<M>> {
    vec![
        output::<0>(),
        output::<1>(),
        output::<2>(),
        output::<3>(),
        output::<4>(),
        output::<5>(),
        output::<6>(),
        output::<7>(),
        output::<8>(),
        output::<9>(),
        output::<10>(),
        output::<11>(),
        output::<12>(),
        output::<13>(),
        Variable {
            name: "schedule_file",
            vr: 100,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description: "Schedule CSV (signal,time,value; see the documentation): relative to the FMU's resources directory, or an absolute path",
            access: Access::String {
                get: |m| m.schedule_file.as_str(),
                set: Some(|m, x| m.set_schedule_file(x)),
            },
            initial_dependencies: Dependencies::NONE,
        },
    ]
}

/// The units of the outputs (SI base-unit exponents kg, m, s, A, K, mol,
/// cd, rad).
pub(crate) fn units() -> Vec<UnitDefinition> {
    fmi_export::units::named(&["m/s", "rad", "rad/s"])
}

/// The model's interface, built once per process (immutable afterwards).
pub(crate) fn interface() -> &'static Interface<Manoeuvre> {
    static CELL: OnceLock<Interface<Manoeuvre>> = OnceLock::new();
    Interface::cached(&CELL, || {
        Interface::build(
            VariableTable::new(variables()),
            units(),
            // the evaluation manoeuvre of the default schedule lasts 40 s
            DefaultExperiment {
                start_time: 0.0,
                stop_time: 40.0,
                tolerance: 1e-6,
                step_size: 1e-3,
            },
            &Manoeuvre::default(),
        )
    })
}

/// The model's part of documentation/index.html.
pub const DOCUMENTATION_HTML: &str = include_str!("manoeuvre_doc.html");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_has_every_signal_by_its_name_and_value_reference() {
        let t = &interface().table;
        for (i, s) in SIGNALS.iter().enumerate() {
            let v = t.by_name(s.name).unwrap_or_else(|| panic!("{}", s.name));
            assert_eq!(v.vr, s.vr);
            assert_eq!(v.causality, Causality::Output);
            let mut m = Manoeuvre::default();
            m.values[i] = 1.0;
            match &v.access {
                Access::Real { get, .. } => assert_eq!(get(&m), 1.0, "{}", s.name),
                Access::Integer { get, .. } => assert_eq!(get(&m), 1, "{}", s.name),
                _ => panic!("{}: not Real or Integer", s.name),
            }
        }
        assert!(t.by_name("schedule_file").is_some());
    }
}
