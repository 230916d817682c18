//! What a model provides to the export layer.

use std::path::Path;
use std::sync::OnceLock;

use crate::fmi2::model_description::{self, DefaultExperiment, UnitDefinition};
use crate::fmu_state::{StateReader, StateWriter};
use crate::logging::ModelLog;
use crate::variables::VariableTable;

/// A model that the export layer can serve as an FMI 2.0 Co-Simulation slave.
///
/// The model holds its parameters, inputs, states and outputs as plain fields;
/// the variable table reaches them through getters and setters. It owns no
/// pointers into the importer and no global state.
pub trait FmuModel: Clone + Send + Sized + 'static {
    /// `modelIdentifier` (also the shared-library name).
    const MODEL_IDENTIFIER: &'static str;
    /// One-line description for modelDescription.xml.
    const DESCRIPTION: &'static str;

    /// The model's interface, built once (see [`Interface::build`]).
    fn interface() -> &'static Interface<Self>;

    /// The model as fmi2Instantiate creates it: defaults, resources loaded and
    /// validated. `resources` is the unpacked `resources/` directory.
    fn instantiate(resources: Option<&Path>, log: &mut dyn ModelLog) -> Result<Self, String>;

    /// fmi2ExitInitializationMode: check the parameters as a whole and set the
    /// initial state from them.
    fn exit_initialization(&mut self, log: &mut dyn ModelLog) -> Result<(), String>;

    /// Advance from `time` by `h` > 0 seconds. On `Err` the model must be
    /// left exactly as it was before the call (the models integrate into
    /// temporaries and commit only on success); the export layer then moves
    /// the instance to the Error state, from which Reset or SetFMUstate
    /// recovers it.
    fn do_step(&mut self, time: f64, h: f64, log: &mut dyn ModelLog) -> Result<(), String>;

    /// Write everything that defines the model's future (parameters, inputs,
    /// states, latched warnings) as pointer-free bytes.
    fn write_state(&self, w: &mut StateWriter);

    /// Read what [`FmuModel::write_state`] wrote into `self` (a fresh
    /// instance of the same FMU).
    fn read_state(&mut self, r: &mut StateReader) -> Result<(), String>;
}

/// The static interface of a model: its variable table, units, default
/// experiment, the generated modelDescription.xml and the GUID derived from it.
pub struct Interface<M: 'static> {
    /// The variable table.
    pub table: VariableTable<M>,
    /// Units used by the table.
    pub units: Vec<UnitDefinition>,
    /// DefaultExperiment.
    pub default_experiment: DefaultExperiment,
    /// The GUID: a name-based UUID of the description's content.
    pub guid: String,
    /// modelDescription.xml as shipped.
    pub model_description: String,
}

impl<M: FmuModel> Interface<M> {
    /// Build the interface from the table and generate the description.
    pub fn build(
        table: VariableTable<M>,
        units: Vec<UnitDefinition>,
        default_experiment: DefaultExperiment,
        defaults: &M,
    ) -> Self {
        let (guid, model_description) = model_description::generate::<M>(&table, &units, &default_experiment, defaults);
        Interface {
            table,
            units,
            default_experiment,
            guid,
            model_description,
        }
    }

    /// Convenience for models: build once into `cell`.
    pub fn cached(cell: &'static OnceLock<Self>, build: impl FnOnce() -> Self) -> &'static Self {
        cell.get_or_init(build)
    }
}
