//! The FMI variable table of Quadrotor.fmu (docs/ARCHITECTURE.md §5): the one source from
//! which fmi2Get*/fmi2Set*, modelDescription.xml and documentation/index.html
//! are generated.
//!
//! The table is data: one row per parameter ([`PARAMETERS`], the module
//! `parameters`) and one per input and output ([`SIGNALS`], the module
//! `signals`); [`variables`] joins them, with the accessors their rows
//! name, for the plant or any model that stands in for it.
//!
//! Value references: inputs 1–7 (8–19: the rotor faults), outputs 100–132
//! (133–144: the powertrain's), parameters 200–251 (232–251: the surfaces
//! and the landing gear, docs/ARCHITECTURE.md §2.6–2.7), 252–263 (the
//! powertrain, §2.8) and 264–266 (the rotor layout, height and spins, §1.3).

use std::sync::OnceLock;

use fmi_export::fmi2::model_description::{DefaultExperiment, UnitDefinition};
use fmi_export::variables::{Variable, VariableTable};
use fmi_export::Interface;

use crate::quadrotor::Quadrotor;

mod parameters;
mod signals;

pub use parameters::{parameter, Affects, Kind, Parameter, PARAMETERS};
pub use signals::{signal, Depends, Flow, Reach, Signal, SIGNALS, WIND_RANGE};

/// A model that presents the plant's variables under the plant's names:
/// Quadrotor.fmu's own model, or one that stands in for it (the linear model
/// of `quadrotor-linear`, which keeps its parameters, inputs and outputs in
/// an embedded [`Quadrotor`]). The table's getters and setters reach the
/// plant's fields through it, so both FMUs are generated from one table.
pub trait PlantVariables: Sized + 'static {
    /// The plant whose fields the variables read.
    fn plant(&self) -> &Quadrotor;
    /// The plant whose fields the variables write.
    fn plant_mut(&mut self) -> &mut Quadrotor;
}

impl PlantVariables for Quadrotor {
    fn plant(&self) -> &Quadrotor {
        self
    }
    fn plant_mut(&mut self) -> &mut Quadrotor {
        self
    }
}

/// Every variable of Quadrotor.fmu, for any model that presents the plant's
/// fields ([`PlantVariables`]): the signals, then the parameters.
pub fn variables<M: PlantVariables>() -> Vec<Variable<M>> {
    let mut v = signals::signal_variables::<M>();
    v.extend(parameters::parameter_variables::<M>());
    v
}

/// Does QuadrotorLinear.fmu have the plant's variable `name`
/// (docs/ARCHITECTURE.md §12.8)? A parameter if its row says so
/// ([`Affects::LINEAR`]), a signal unless it depends on the landing gear's
/// contact ([`Signal::in_linear_model`]); `false` for a name the plant does
/// not have.
pub fn in_linear_model(name: &str) -> bool {
    match (parameter(name), signal(name)) {
        (Some(p), _) => p.affects.contains(Affects::LINEAR),
        (None, Some(s)) => s.in_linear_model(),
        (None, None) => false,
    }
}

/// The units the table uses, with SI base-unit exponents
/// (kg, m, s, A, K, mol, cd, rad).
pub fn units() -> Vec<UnitDefinition> {
    fmi_export::units::named(&[
        "m",
        "m/s",
        "m/s2",
        "m2",
        "rad",
        "rad/s",
        "s",
        "kg",
        "kg.m2",
        "kg/m3",
        "N",
        "N.m",
        "N/m",
        "N.s/m",
        "1",
        "N.s2/rad2",
        "N.m.s2/rad2",
        "A",
        "A.s",
        "V",
        "Ohm",
        "F",
        "W",
        "J",
        "N.m/A",
    ])
}

/// The DefaultExperiment of the plant (and of the models that stand in for
/// it): 10 s at the 1 ms communication step of docs/ARCHITECTURE.md §6.
pub const DEFAULT_EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 10.0,
    tolerance: 1e-6,
    step_size: 1e-3,
};

/// The model's interface, built once per process (immutable afterwards).
pub fn interface() -> &'static Interface<Quadrotor> {
    static CELL: OnceLock<Interface<Quadrotor>> = OnceLock::new();
    Interface::cached(&CELL, || {
        Interface::build(
            VariableTable::new(variables::<Quadrotor>()),
            units(),
            DEFAULT_EXPERIMENT,
            &Quadrotor::default(),
        )
    })
}

/// The model's part of documentation/index.html: equations, frames, choices.
pub const DOCUMENTATION_HTML: &str = include_str!("quadrotor_doc.html");
