//! What a model provides to the export layer.

use std::path::Path;
use std::sync::OnceLock;

use crate::fmi2::model_description::{self, DefaultExperiment, UnitDefinition};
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
    /// The `copyright` attribute of modelDescription.xml.
    const COPYRIGHT: &'static str = "Copyright (c) 2026 the quadrotor-fmu developers";
    /// The `license` attribute of modelDescription.xml: the code's licence,
    /// and the terms of any third-party data the FMU carries (a model that
    /// embeds some says so here).
    const LICENSE: &'static str = "MIT License (documentation/LICENSE.txt)";

    /// The model's interface, built once (see [`Interface::build`]).
    fn interface() -> &'static Interface<Self>;

    /// The model as fmi2Instantiate creates it: defaults, resources loaded and
    /// validated. `resources` is the unpacked `resources/` directory.
    fn instantiate(resources: Option<&Path>, log: &mut dyn ModelLog) -> Result<Self, String>;

    /// After fmi2Instantiate has applied the start values of a model
    /// variant (`crate::variant`; none for the model itself): load what the
    /// parameters name from the resources, so that a missing or corrupt file
    /// makes fmi2Instantiate fail. The default loads nothing.
    fn load_resources(&mut self, _log: &mut dyn ModelLog) -> Result<(), String> {
        Ok(())
    }

    /// fmi2ExitInitializationMode: check the parameters as a whole and set the
    /// initial state from them. `start_time` is fmi2SetupExperiment's
    /// startTime (0 if the importer never called it): the time of the
    /// initial outputs, for a model whose outputs depend on time.
    fn exit_initialization(&mut self, start_time: f64, log: &mut dyn ModelLog) -> Result<(), String>;

    /// Advance from `time` by `h` > 0 seconds: any positive `h` a host's
    /// time grid gives, down to a rounding remainder of 1e-13 s (a step of
    /// 0 never reaches the model: the export layer answers it). On `Err`
    /// the model must be left exactly as it was before the call (the models
    /// integrate into temporaries and commit only on success); the export
    /// layer then moves the instance to the Error state, from which Reset or
    /// SetFMUstate recovers it.
    fn do_step(&mut self, time: f64, h: f64, log: &mut dyn ModelLog) -> Result<(), String>;

    /// The model's part of an FMU state: everything that defines its future
    /// (parameters, inputs, states, latched warnings), as a serde value. It
    /// is encoded by [`crate::fmu_state`] (postcard, versioned, with the GUID
    /// and a checksum); a field added to it is saved and restored with no
    /// further code. Most models use `Self` with `#[serde(skip)]` on what an
    /// instance owns apart from its state (resources, loaded data).
    type State: serde::Serialize + serde::de::DeserializeOwned;

    /// The state to save (fmi2SerializeFMUstate).
    fn save_state(&self) -> Self::State;

    /// Take over `saved` (decoded from a serialized FMU state) into `self`,
    /// a fresh instance of the same FMU with its resources. The bytes came
    /// from outside: check what the setters would check (a resource path, a
    /// code) and load what the state refers to; `Err` says what is wrong, and
    /// the export layer then discards `self`.
    fn restore_state(&mut self, saved: Self::State) -> Result<(), String>;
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
        // The description declares the units its variables use, in the
        // model's order: a model may pass a shared list (the linear model
        // passes the plant's). A unit a variable uses that the list lacks is
        // a programming error, caught by every test of the model.
        for v in table.all() {
            if let Some(u) = v.unit {
                assert!(
                    units.iter().any(|d| d.name == u),
                    "variable {} has the unit {u}, which the model's unit list lacks",
                    v.name
                );
            }
        }
        let units: Vec<UnitDefinition> = units
            .into_iter()
            .filter(|d| table.all().iter().any(|v| v.unit == Some(d.name)))
            .collect();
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
