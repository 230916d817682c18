//! The aerodynamic data of the map-based rotor models (`rotor_model` 2
//! and 3, docs/ARCHITECTURE.md §3.7, §5.6): the load map a plant reads from
//! the file `loadmap_file` names, validated once, and the blade-element
//! model rebuilt from its records on first use.

use std::path::Path;
use std::sync::OnceLock;

use fmi_export::parameter_file::{FileParameter, Reach};
use rotor_aero::loadmap::{LoadMap, LoadMapFile, RotorRecord};
use rotor_aero::BladeElementRotor;

/// The aerodynamic data of the map-based rotor models: the validated load
/// map and the blade-element model it was computed from (rebuilt from the
/// map file's own metadata, so `rotor_model` 2 and 3 are the same model).
///
/// The blade-element model is built on first use ([`RotorAero::bem`]):
/// rebuilding it (parsing and extending the polars) costs twice as much as
/// reading and validating the map itself, and a plant flying the map never
/// needs it, so fmi2Instantiate does not pay for it. The model's records
/// get their cheap checks when the file is read ([`RotorRecord::validate`]:
/// geometry, calibration, sections, discretization bounds, polar column
/// lengths); the polars themselves are parsed when a plant selects
/// `rotor_model` = 3, at fmi2ExitInitializationMode
/// ([`crate::Quadrotor::initialize`]), where a fault in them is reported.
#[derive(Debug)]
pub struct RotorAero {
    /// The map.
    pub map: LoadMap,
    /// The file's records of the blade-element model.
    record: RotorRecord,
    /// The blade-element model, once built (or why it cannot be).
    bem: OnceLock<Result<BladeElementRotor, String>>,
    /// The file name (relative to the resources) it was read from.
    pub file: String,
}

impl RotorAero {
    /// From a parsed map file; `file` names it. The file is validated and
    /// the lookup table built once ([`LoadMap::from_file`] borrows the file,
    /// so its load arrays are not cloned); the blade-element model's
    /// records are kept for [`RotorAero::bem`] (docs/ARCHITECTURE.md §3.7).
    pub fn from_file(data: &LoadMapFile, file: &str) -> Result<RotorAero, String> {
        let map = LoadMap::from_file(data, file)?;
        let record = data.rotor_record();
        record.validate().map_err(|e| format!("load map {file}: {e}"))?;
        Ok(RotorAero {
            map,
            record,
            bem: OnceLock::new(),
            file: file.to_owned(),
        })
    }

    /// The blade-element model of the map (`rotor_model` = 3), built from
    /// the file's records on the first call; `Err` names the file and the
    /// fault in its records.
    pub fn bem(&self) -> Result<&BladeElementRotor, String> {
        self.bem
            .get_or_init(|| {
                self.record
                    .rotor()
                    .map_err(|e| format!("load map {}: {e}", self.map.source))
            })
            .as_ref()
            .map_err(Clone::clone)
    }

    /// The default map (`rotor_aero::DEFAULT_LOADMAP_FILE`) generated
    /// in-process from the blade-element model (about 9 s; deterministic:
    /// the same bits as the map `cargo xtask package` ships). For tests and
    /// tools that work without an FMU's resources.
    pub fn generate_default() -> Result<RotorAero, String> {
        RotorAero::from_file(
            &rotor_aero::default_loadmap(&|_, _| {})?,
            rotor_aero::DEFAULT_LOADMAP_FILE,
        )
    }

    /// The default map from the cache directory `dir`
    /// ([`rotor_aero::default_loadmap_cached`]): read when current, else
    /// generated (as [`RotorAero::generate_default`]) and cached.
    pub fn default_cached(dir: &Path) -> Result<RotorAero, String> {
        RotorAero::from_file(
            &rotor_aero::default_loadmap_cached(dir)?,
            rotor_aero::DEFAULT_LOADMAP_FILE,
        )
    }

    /// Read `file` from the resources directory `resources` by the policy
    /// of [`LOADMAP_FILE`] (inside the resources, a regular file, bounded):
    /// the file is read and parsed once, validated once and the map built
    /// once (docs/ARCHITECTURE.md §3.7); messages name the parameter and
    /// the file, never the file's contents.
    pub fn read(resources: &Path, file: &str) -> Result<RotorAero, String> {
        let mut reader = LOADMAP_FILE.open(file, Some(resources))?;
        let named = LOADMAP_FILE.named(file);
        // the file's read errors carry their own words (the bound, the size)
        let data = LoadMapFile::from_reader(&mut reader, &named, &|e| format!("{named}: {e}"))?;
        RotorAero::from_file(&data, &named).map(|mut a| {
            a.file = file.to_owned();
            a
        })
    }
}

/// The file `loadmap_file` names (docs/ARCHITECTURE.md §5.6): a load map
/// inside the FMU's resources, at most
/// [`rotor_aero::loadmap::LoadMapFile::MAX_FILE_BYTES`].
pub const LOADMAP_FILE: FileParameter = FileParameter {
    parameter: "loadmap_file",
    what: "load map",
    reach: Reach::Resources,
    max_bytes: LoadMapFile::MAX_FILE_BYTES,
};

/// Is `file` a valid `loadmap_file`: a non-empty path inside the FMU's
/// resources (relative, without `..`)? Checked by the setter and on the
/// restore of a serialized FMU state.
pub(crate) fn check_loadmap_file(file: &str) -> Result<(), String> {
    LOADMAP_FILE.check_value(file)
}
