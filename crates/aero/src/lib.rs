//! Rotor aerodynamics (paper section 2, docs/ARCHITECTURE.md §3): airfoil polars, blade
//! geometry, the blade-element model with Glauert inflow, its calibration
//! against measured propeller data, and the load maps interpolated by the
//! plant in real time. The crate shows what other crates use, re-exported
//! here; the load map's two file formats are namespaces of their own.
//!
//! | module | holds |
//! |---|---|
//! | `polar` | airfoil tables, post-stall extension to ±180°, lookup in α and Re ([`Airfoil`], [`PolarTable`], [`Coefficients`]) |
//! | `geometry` | chord/twist stations, hub cut-out, the four airfoil sections ([`PropellerGeometry`], [`Section`]) |
//! | `induced` | the momentum side: Glauert with the vortex-ring/windmill extension |
//! | `bem` | the blade-element solution: six loads for (Ω, V_ip, V_ax, ρ) ([`BladeElementRotor`], [`RotorCondition`]) |
//! | `loads` | the six loads of one rotor in its frame ([`RotorLoads`]) |
//! | `measurements` | UIUC static and J-sweep data, the 14×4.8 bench test ([`MeasuredPropeller`]) |
//! | `propellers` | the built-in APC propellers, the derived 15×4″ ([`paper_15x4`]), their airfoils |
//! | [`sources`] | propeller data from files a user names: UIUC and APC PE0 geometry, a generic planform, UIUC and thrust-stand measurements |
//! | `calibration` | the fit of lift/drag factors on static data ([`CalibrationResult`]), sweep predictions ([`SweepComparison`]) |
//! | `oblique` | the model in oblique flow against Gill & D'Andrea's fits ([`compare_oblique`], [`ObliqueComparison`], [`Multinomial`]) |
//! | `validation` | the figures against measurements and momentum theory ([`validate_apc`], [`hover_figures`]), the printed [`report`] |
//! | [`loadmap`] | the map file format, its generator, validation and C1 (cubic Hermite) lookup |
//! | [`loadmap_binary`] | the map's compact binary form (what the FMUs read) |
#![warn(missing_docs)]
#![warn(unreachable_pub)]

mod bem;
mod calibration;
mod geometry;
mod induced;
pub mod loadmap;
pub mod loadmap_binary;
mod loads;
mod measurements;
mod oblique;
mod polar;
mod propellers;
pub mod sources;
mod validation;

pub use bem::{BladeElementRotor, Calibration, Discretization, RotorCondition, RotorSolution};
pub use calibration::{calibrate, predict_sweeps, CalibrationResult, SweepComparison};
pub use geometry::{PropellerGeometry, Section};
pub use loads::RotorLoads;
pub use measurements::{MeasuredPropeller, StaticPoint, Sweep, SweepPoint};
pub use oblique::{
    compare_apc_11x4_7sf, compare_oblique, gill_axial_fits, gill_oblique_fits, model_point, ratio_band, Multinomial,
    ObliqueComparison, ObliquePoint, ADVANCE_RATIO_MAX, C_FT0_TOLERANCE, DISK_ANGLES_DEG, LAMBDA_C_MAX,
    OBLIQUE_DENSITY, OBLIQUE_RPM, RATIO_MARGIN, RATIO_NAMES,
};
pub use polar::{Airfoil, Coefficients, PolarTable};
pub use propellers::{clark_y, eppler_e63, paper_15x4, zero_lift_shifts, CALIBRATION_MIN_RPM};
pub use validation::{hover_figures, report, validate_apc, PropellerValidation};

/// File name of the default load map's JSON form (the documented,
/// human-readable source) in Quadrotor.fmu's resources and the cache.
pub const DEFAULT_LOADMAP_FILE: &str = "loadmap_15x4.json";
/// File name of the default load map's binary form
/// ([`loadmap_binary`], derived from the JSON form by `cargo xtask
/// package`): the plant's default `loadmap_file`.
pub const DEFAULT_LOADMAP_BINARY: &str = "loadmap_15x4.bin";
/// Reference density of the default map [kg/m³] (ISA sea level).
pub const REFERENCE_DENSITY: f64 = 1.225;

/// Generate the default load map: the paper's 15×4″ rotor over the default
/// envelope at ρ_ref = 1.225 kg/m³. Deterministic (the same bits on every
/// run and any number of threads).
pub fn default_loadmap(progress: &(dyn Fn(usize, usize) + Sync)) -> Result<loadmap::LoadMapFile, String> {
    loadmap::generate(
        &propellers::paper_15x4(),
        &loadmap::Axes::default_envelope(),
        REFERENCE_DENSITY,
        progress,
    )
}

/// The default load map, read from the cache directory `dir` when the map
/// there was generated from the same inputs (`loadmap_15x4.json` beside a
/// `loadmap_15x4.fingerprint` equal to [`default_loadmap_fingerprint`]),
/// else generated and written there for the next caller. The layout is the
/// one `cargo xtask package` keeps in `target/loadmap/`, so that the tests of
/// one `cargo xtask test` read the map the packaging generated instead of
/// generating it again in every test binary (about 9 s each). A map read
/// back equals the generated one bit for bit (JSON with round-trip floats).
pub fn default_loadmap_cached(dir: &std::path::Path) -> Result<loadmap::LoadMapFile, String> {
    let path = dir.join(DEFAULT_LOADMAP_FILE);
    let key_path = path.with_extension("fingerprint");
    let key = default_loadmap_fingerprint();
    if std::fs::read_to_string(&key_path).ok().as_deref() == Some(key.as_str()) {
        if let Ok(map) = loadmap::LoadMapFile::read(&path) {
            return Ok(map);
        }
    }
    let map = default_loadmap(&|_, _| {})?;
    // best effort: a cache that cannot be written only costs time. The
    // fingerprint goes last, so a fingerprint always means a whole file.
    let _ = std::fs::remove_file(&key_path);
    if std::fs::create_dir_all(dir).is_ok() {
        let tmp = path.with_extension(format!("json.{}.tmp", std::process::id()));
        if std::fs::write(&tmp, map.to_json()).is_ok() && std::fs::rename(&tmp, &path).is_ok() {
            let _ = std::fs::write(&key_path, &key);
        }
        let _ = std::fs::remove_file(&tmp);
    }
    Ok(map)
}

/// A fingerprint of everything the default load map is computed from: the
/// source of the aerodynamics (every module of `src/aero/` and the rotor
/// load convention), the propeller, airfoil tables and calibration it
/// builds, the envelope and the reference density. Tools cache a generated
/// map under it (`cargo xtask package` regenerates only when it changes).
pub fn default_loadmap_fingerprint() -> String {
    let sources = [
        include_str!("bem.rs"),
        include_str!("calibration.rs"),
        include_str!("geometry.rs"),
        include_str!("induced.rs"),
        include_str!("loadmap/mod.rs"),
        include_str!("loadmap/generate.rs"),
        include_str!("loadmap/lookup.rs"),
        include_str!("loadmap_binary.rs"),
        include_str!("measurements.rs"),
        include_str!("oblique.rs"),
        include_str!("lib.rs"),
        include_str!("polar.rs"),
        include_str!("propellers.rs"),
        include_str!("sources.rs"),
        include_str!("validation.rs"),
        include_str!("loads.rs"),
    ];
    let rotor = propellers::paper_15x4();
    let inputs = format!(
        "{:?}|{:?}|{:?}|{:?}|{:?}|{REFERENCE_DENSITY:?}|{}",
        rotor.geometry,
        rotor.calibration,
        rotor.discretization,
        rotor.airfoils.iter().map(|a| (&a.name, &a.tables)).collect::<Vec<_>>(),
        loadmap::Axes::default_envelope(),
        env!("CARGO_PKG_VERSION")
    );
    // FNV-1a, 64 bit: a cache key, not a security property.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for part in sources.iter().chain(std::iter::once(&inputs.as_str())) {
        for b in part.bytes().chain(std::iter::once(0xff)) {
            h ^= b as u64;
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    format!("{h:016x}")
}
