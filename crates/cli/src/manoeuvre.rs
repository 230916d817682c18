//! A scenario made self-contained (docs/ARCHITECTURE.md §13): its input
//! series become Manoeuvre.fmu instances wired to the inputs they drove.
//!
//! SSP 1.0 has no time series, so an SSP file can only carry a scenario's
//! operator inputs as an FMU. For each instance that a scenario drives with
//! series, [`self_contained`] adds one Manoeuvre.fmu component (`manoeuvre`,
//! or `manoeuvre_<instance>` when several instances are driven) whose
//! schedule holds those series, point for point, and connects each scheduled
//! signal to the input of the same name. The driven instance's start values
//! of inputs that are Manoeuvre signals (the autopilot's `mode`, say) move
//! into the schedule as a constant, so that nothing of the manoeuvre depends
//! on a tool applying start values to inputs. Manoeuvre.fmu evaluates a
//! schedule with the master's own series function (`conventions::series`),
//! so the system flies the same references at every communication point.

use cosim::{ConnectionEntry, Scenario};
use manoeuvre::signals::{index, Kind, SIGNALS};
use manoeuvre::Schedule;

/// The file name of the packaged Manoeuvre.fmu.
pub(crate) const MANOEUVRE_FMU: &str = "Manoeuvre.fmu";

/// One Manoeuvre.fmu instance of a self-contained scenario.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ManoeuvreInstance {
    /// Its instance (component) name.
    pub(crate) instance: String,
    /// The instance it drives.
    pub(crate) target: String,
    /// Its schedule.
    pub(crate) schedule: Schedule,
}

/// `scenario` with its input series moved into Manoeuvre.fmu instances, and
/// those instances' schedules (none when the scenario has no series: then
/// the scenario comes back unchanged).
pub(crate) fn self_contained(scenario: &Scenario) -> Result<(Scenario, Vec<ManoeuvreInstance>), String> {
    let mut s = scenario.clone();
    let mut targets: Vec<String> = Vec::new();
    for i in &scenario.inputs {
        let (target, _) = i
            .variable
            .split_once('.')
            .ok_or_else(|| format!("input {}: not instance.variable", i.variable))?;
        if !targets.iter().any(|t| t == target) {
            targets.push(target.to_owned());
        }
    }
    let mut made = Vec::new();
    for target in &targets {
        let instance = if targets.len() == 1 {
            "manoeuvre".to_owned()
        } else {
            format!("manoeuvre_{target}")
        };
        if s.fmus.iter().any(|f| f.instance == instance) {
            return Err(format!(
                "{}: an instance is already called '{instance}', the name of the Manoeuvre.fmu that would carry the series of '{target}'",
                scenario.source.display()
            ));
        }
        let mut schedule = Schedule::empty();
        for i in scenario
            .inputs
            .iter()
            .filter(|i| i.variable.split_once('.').map(|p| p.0) == Some(target))
        {
            let name = &i.variable[target.len() + 1..];
            let k = index(name).ok_or_else(|| {
                format!(
                    "input series {}: Manoeuvre.fmu has no signal '{name}' (it has {}), so an SSP file cannot carry this series",
                    i.variable,
                    SIGNALS.map(|s| s.name).join(", ")
                )
            })?;
            schedule.points[k] = i.points.clone();
        }
        let entry = s
            .fmus
            .iter_mut()
            .find(|f| f.instance == *target)
            .ok_or_else(|| format!("input series on '{target}', which is not an instance"))?;
        let folded: Vec<String> = entry
            .start
            .keys()
            .filter(|k| index(k).is_some_and(|i| schedule.points[i].is_empty()))
            .cloned()
            .collect();
        for k in folded {
            let v = entry.start.remove(&k).expect("a key just listed");
            let x = match v {
                toml::Value::Float(f) => f,
                toml::Value::Integer(i) => i as f64,
                other => {
                    return Err(format!(
                        "{target}.{k} = {other:?}: not a number, but a Manoeuvre signal"
                    ))
                }
            };
            schedule.points[index(&k).expect("a signal")] = vec![[scenario.start_time, x]];
        }
        schedule
            .check()
            .map_err(|e| format!("the schedule of '{target}' from {}: {e}", scenario.source.display()))?;
        for (sig, p) in SIGNALS.iter().zip(&schedule.points) {
            if sig.kind == Kind::Integer && p.iter().any(|q| q[1].fract() != 0.0) {
                return Err(format!("{target}.{}: a series value is not whole", sig.name));
            }
            if !p.is_empty() {
                s.connections.explicit.push(ConnectionEntry {
                    from: format!("{instance}.{}", sig.name),
                    to: format!("{target}.{}", sig.name),
                });
            }
        }
        s.fmus.push(cosim::FmuEntry {
            instance: instance.clone(),
            file: MANOEUVRE_FMU.into(),
            start: Default::default(),
        });
        made.push(ManoeuvreInstance {
            instance,
            target: target.clone(),
            schedule,
        });
    }
    s.inputs.clear();
    Ok((s, made))
}

/// The bytes of a copy of the packaged Manoeuvre.fmu at `packaged` whose
/// default schedule (`resources/schedule.csv`) is `schedule`, with
/// `comment` at its top. Every other entry is copied as it is (the
/// modelDescription and so the GUID are the package's).
pub(crate) fn fmu_with_schedule(
    packaged: &std::path::Path,
    schedule: &Schedule,
    comment: &str,
) -> Result<Vec<u8>, String> {
    use std::io::Write;
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", packaged.display());
    let file = std::fs::File::open(packaged).map_err(|e| err(&e))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| err(&e))?;
    let target = format!("resources/{}", manoeuvre::DEFAULT_SCHEDULE_FILE);
    let mut out = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let mut replaced = false;
    for k in 0..archive.len() {
        let entry = archive.by_index_raw(k).map_err(|e| err(&e))?;
        if entry.name() == target {
            replaced = true;
            continue;
        }
        out.raw_copy_file(entry).map_err(|e| err(&e))?;
    }
    if !replaced {
        return Err(format!("{}: no {target}: not our Manoeuvre.fmu", packaged.display()));
    }
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    out.start_file(target, options).map_err(|e| err(&e))?;
    out.write_all(schedule.to_csv(comment).as_bytes())
        .map_err(|e| err(&e))?;
    Ok(out.finish().map_err(|e| err(&e))?.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn load(name: &str) -> Scenario {
        Scenario::load(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../examples/scenarios")
                .join(name),
        )
        .unwrap()
    }

    #[test]
    fn the_evaluation_series_and_mode_move_into_one_manoeuvre() {
        let base = load("evaluation.toml");
        let (s, m) = self_contained(&base).unwrap();
        assert_eq!(m.len(), 1);
        assert_eq!(
            (m[0].instance.as_str(), m[0].target.as_str()),
            ("manoeuvre", "autopilot")
        );
        let sched = &m[0].schedule;
        let phi = index("phi_ref").unwrap();
        assert_eq!(sched.points[phi], base.inputs[0].points, "point for point");
        // the autopilot's start values of signals became constants
        assert_eq!(sched.points[index("mode").unwrap()], vec![[0.0, 1.0]]);
        assert_eq!(sched.points[index("u_ref").unwrap()], vec![[0.0, 0.0]]);
        let ap = s.fmus.iter().find(|f| f.instance == "autopilot").unwrap();
        assert!(!ap.start.contains_key("mode") && ap.start.contains_key("enhanced_altitude"));
        assert!(s.inputs.is_empty());
        let to: Vec<&str> = s.connections.explicit.iter().map(|c| c.to.as_str()).collect();
        assert!(
            to.contains(&"autopilot.phi_ref") && to.contains(&"autopilot.mode"),
            "{to:?}"
        );
        assert!(s
            .fmus
            .iter()
            .any(|f| f.instance == "manoeuvre" && f.file == Path::new(MANOEUVRE_FMU)));
        // and the values at every millisecond are the master's series'
        for k in 0..40_000 {
            let t = k as f64 * 1e-3;
            let master = conventions::series::evaluate(&base.inputs[1].points, t, true);
            assert_eq!(
                sched.value(index("theta_ref").unwrap(), t).to_bits(),
                master.to_bits(),
                "t = {t}"
            );
        }
    }

    #[test]
    fn a_series_on_something_that_is_no_signal_is_refused_by_name() {
        let mut s = load("plant_rotor_step.toml");
        assert!(self_contained(&s).is_ok());
        s.inputs[0].variable = "plant.k_thrust".into();
        let e = self_contained(&s).unwrap_err();
        assert!(
            e.contains("plant.k_thrust") && e.contains("no signal 'k_thrust'"),
            "{e}"
        );
    }

    #[test]
    fn a_scenario_without_series_is_unchanged() {
        let s = load("hover.toml");
        let (t, m) = self_contained(&s).unwrap();
        assert!(m.is_empty());
        assert_eq!(t, s);
    }
}
