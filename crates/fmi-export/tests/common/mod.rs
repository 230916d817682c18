//! What the export layer's tests share: the minimal master of [`host`]
//! and the frame of a toy model's interface.
#![allow(dead_code)]

mod host;

use std::path::PathBuf;
use std::sync::OnceLock;

use fmi_export::FmuModel;
pub use host::*;

/// An empty resources directory (one per test process): the toy models
/// read nothing, but the export layer converts and checks the location.
pub fn resources_dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("toy-resources-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir
    })
}

/// The resources directory as the file URI an importer passes.
pub fn resources_uri() -> String {
    format!("file://{}", resources_dir().display())
}

/// The interface of a small test model (no resources, metres only, a
/// one-second default experiment): `variables` and the model's defaults.
pub fn test_interface<M: FmuModel>(
    variables: Vec<fmi_export::variables::Variable<M>>,
    defaults: &M,
) -> fmi_export::Interface<M> {
    fmi_export::Interface::build(
        fmi_export::variables::VariableTable::new(variables),
        fmi_export::units::named(&["m"]),
        fmi_export::fmi2::model_description::DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            tolerance: 1e-6,
            step_size: 0.1,
        },
        defaults,
    )
}
