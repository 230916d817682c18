//! `--vehicle`: `cosim`, `sweep`, `demo` and `linearize` fly a vehicle built
//! by `vehicle build` (docs/VEHICLE.md) in place of the default plant.
//!
//! The argument is a vehicle file (`.toml`: built into
//! `target/vehicles/<name>/` first when its FMU is missing or older than the
//! file), a vehicle's FMU (`<name>.fmu`) or the directory a build wrote. In a
//! scenario, every instance of `Quadrotor.fmu` becomes the vehicle's FMU;
//! every instance of `Autopilot.fmu` becomes `<name>Autopilot.fmu` when the
//! build wrote one, and otherwise takes the tuned values of
//! `<name>_autopilot.toml` as start values. Start values the scenario gives
//! itself win over the tuned ones (a scenario that switches an enhancement
//! on keeps it), and `--set` wins over both.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use cosim::Scenario;

/// A built vehicle: its FMU and what the build wrote beside it.
#[derive(Debug, Clone)]
pub(crate) struct BuiltVehicle {
    /// Its model identifier.
    pub(crate) name: String,
    /// `<name>.fmu`.
    pub(crate) plant: PathBuf,
    /// `<name>Autopilot.fmu`, when the build wrote it.
    pub(crate) autopilot: Option<PathBuf>,
    /// The tuned autopilot's values (`<name>_autopilot.toml`).
    pub(crate) tuned: BTreeMap<String, toml::Value>,
}

/// The vehicle named by `arg` (file, FMU or build directory); a vehicle
/// file is built with the FMUs of `fmu_dir` when its FMU is missing or
/// older than the file.
pub(crate) fn locate(arg: &Path, fmu_dir: &Path) -> Result<BuiltVehicle, String> {
    let shown = arg.display();
    let (dir, name) = if arg.extension().is_some_and(|e| e == "toml") {
        let text = std::fs::read_to_string(arg).map_err(|e| format!("--vehicle {shown}: {e}"))?;
        let table: toml::Table =
            toml::from_str(&text).map_err(|e| format!("--vehicle {shown}: not a vehicle file: {e}"))?;
        let name = table
            .get("name")
            .and_then(toml::Value::as_str)
            .ok_or_else(|| format!("--vehicle {shown}: the vehicle file has no name"))?
            .to_owned();
        let dir = PathBuf::from("target/vehicles").join(&name);
        let fmu = dir.join(format!("{name}.fmu"));
        let stale = match (std::fs::metadata(&fmu), std::fs::metadata(arg)) {
            (Ok(f), Ok(v)) => match (f.modified(), v.modified()) {
                (Ok(f), Ok(v)) => f < v,
                _ => true,
            },
            _ => true,
        };
        if stale {
            eprintln!("quadrotor-fmu: building {shown} into {}", dir.display());
            crate::vehicle_build::build(&crate::vehicle_build::BuildArgs {
                file: arg.to_path_buf(),
                fmu_dir: fmu_dir.to_path_buf(),
                out: Some(dir.clone()),
                autopilot_fmu: true,
                quiet: true,
            })?;
        }
        (dir, name)
    } else if arg.extension().is_some_and(|e| e == "fmu") {
        let name = arg
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .ok_or_else(|| format!("--vehicle {shown}: no file name"))?;
        (arg.parent().map_or_else(|| PathBuf::from("."), Path::to_path_buf), name)
    } else if arg.is_dir() {
        let name = std::fs::read_dir(arg)
            .map_err(|e| format!("--vehicle {shown}: {e}"))?
            .filter_map(|e| e.ok())
            .filter_map(|e| {
                e.file_name()
                    .to_string_lossy()
                    .strip_suffix("_autopilot.toml")
                    .map(str::to_owned)
            })
            .next()
            .ok_or_else(|| {
                format!("--vehicle {shown}: not a directory `vehicle build` wrote (no NAME_autopilot.toml)")
            })?;
        (arg.to_path_buf(), name)
    } else {
        return Err(format!(
            "--vehicle {shown}: give a vehicle file (.toml), a vehicle's FMU (.fmu) or the directory `vehicle build` wrote"
        ));
    };
    let plant = dir.join(format!("{name}.fmu"));
    if !plant.is_file() {
        return Err(format!("--vehicle {shown}: {} does not exist", plant.display()));
    }
    let autopilot = Some(dir.join(format!("{name}Autopilot.fmu"))).filter(|p| p.is_file());
    let tuned_file = dir.join(format!("{name}_autopilot.toml"));
    let tuned = match std::fs::read_to_string(&tuned_file) {
        Ok(text) => {
            let t: toml::Table = toml::from_str(&text).map_err(|e| format!("{}: {e}", tuned_file.display()))?;
            t.get("fmu")
                .and_then(|f| f.get("start"))
                .and_then(toml::Value::as_table)
                .map(|s| s.clone().into_iter().collect())
                .ok_or_else(|| format!("{}: no [fmu.start] table", tuned_file.display()))?
        }
        Err(_) if autopilot.is_some() => BTreeMap::new(),
        Err(e) => return Err(format!("--vehicle {shown}: {}: {e}", tuned_file.display())),
    };
    Ok(BuiltVehicle {
        name,
        plant: crate::absolute(&plant),
        autopilot: autopilot.map(|p| crate::absolute(&p)),
        tuned,
    })
}

fn is_file_named(file: &Path, name: &str) -> bool {
    file.file_name().is_some_and(|n| n == name)
}

/// Fly `scenario` with the vehicle `v` (module docs): its FMU for every
/// Quadrotor.fmu, its autopilot for every Autopilot.fmu.
pub(crate) fn apply(scenario: &mut Scenario, v: &BuiltVehicle) -> Result<(), String> {
    let mut planted = false;
    for entry in &mut scenario.fmus {
        if is_file_named(&entry.file, "Quadrotor.fmu") {
            entry.file = v.plant.clone();
            planted = true;
        } else if is_file_named(&entry.file, "Autopilot.fmu") {
            match &v.autopilot {
                Some(a) => entry.file = a.clone(),
                None => {
                    for (k, x) in &v.tuned {
                        entry.start.entry(k.clone()).or_insert_with(|| x.clone());
                    }
                }
            }
        }
    }
    if planted {
        Ok(())
    } else {
        Err(format!(
            "--vehicle {}: scenario '{}' has no instance of Quadrotor.fmu to fly the vehicle in",
            v.name, scenario.name
        ))
    }
}

/// The plant of the vehicle `v` as its FMU instantiates it: the archive's
/// variant start values applied through the variable table and the load map
/// its resources hold (for `linearize`, which works on the model in-process).
pub(crate) fn plant(v: &BuiltVehicle) -> Result<quadrotor_plant::Quadrotor, String> {
    let archive = cosim::FmuArchive::open(&v.plant).map_err(|e| e.to_string())?;
    let resources = archive.dir().join("resources");
    let variant = fmi_export::variant::Variant::read(&resources)?.ok_or_else(|| {
        format!(
            "{}: not a vehicle's FMU (no model variant in its resources)",
            v.plant.display()
        )
    })?;
    let mut q = quadrotor_plant::Quadrotor::default();
    variant.apply(&mut q)?;
    let file = q.parameters().loadmap_file.clone();
    let aero = quadrotor_plant::RotorAero::read(&resources, &file)?;
    let mut plant = quadrotor_plant::Quadrotor::with_aero(std::sync::Arc::new(aero));
    variant.apply(&mut plant)?;
    Ok(plant)
}
