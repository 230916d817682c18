//! Manoeuvre.fmu's model (docs/ARCHITECTURE.md §13): a schedule read at
//! initialization, its signals' values at the current communication point.

use std::path::{Path, PathBuf};

use fmi_export::parameter_file::{FileParameter, Reach};

use fmi_export::logging::ModelLog;
use fmi_export::FmuModel;
use serde::{Deserialize, Serialize};

use crate::schedule::Schedule;
use crate::signals::SIGNALS;

/// The schedule file in the FMU's resources that `schedule_file` names by
/// default: `cargo xtask package` writes the evaluation manoeuvre there.
pub const DEFAULT_SCHEDULE_FILE: &str = "schedule.csv";

/// The model: where the schedule comes from, the schedule, the time of the
/// last communication point and the outputs there.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Manoeuvre {
    /// The schedule file: relative to the FMU's resources directory, or an
    /// absolute path.
    pub(crate) schedule_file: String,
    /// The unpacked resources directory (what fmi2Instantiate was given).
    #[serde(skip)]
    resources: Option<PathBuf>,
    /// The schedule read at initialization.
    pub(crate) schedule: Schedule,
    /// The communication point the outputs are for \[s\].
    pub(crate) time: f64,
    /// The outputs at `time`, in [`SIGNALS`] order.
    pub(crate) values: [f64; SIGNALS.len()],
}

impl Default for Manoeuvre {
    fn default() -> Self {
        Manoeuvre {
            schedule_file: DEFAULT_SCHEDULE_FILE.to_owned(),
            resources: None,
            schedule: Schedule::empty(),
            time: 0.0,
            values: SIGNALS.map(|s| s.unscheduled),
        }
    }
}

/// The file `schedule_file` names (docs/ARCHITECTURE.md §5.6): a schedule
/// inside the FMU's resources or at an absolute path (users keep their
/// schedules beside their models), a regular file of at most 8 MiB (about
/// 300,000 points).
pub(crate) const SCHEDULE_FILE: FileParameter = FileParameter {
    parameter: "schedule_file",
    what: "schedule",
    reach: Reach::ResourcesOrAbsolute,
    max_bytes: 8 << 20,
};

/// Is `file` a valid `schedule_file`: a non-empty path, absolute, or
/// relative inside the resources (without `..`)?
pub(crate) fn check_schedule_file(file: &str) -> Result<(), String> {
    SCHEDULE_FILE.check_value(file)
}

impl Manoeuvre {
    /// The parameter `schedule_file`.
    pub fn schedule_file(&self) -> &str {
        &self.schedule_file
    }

    /// Set the parameter `schedule_file` (before initialization, which
    /// reads it), or why it is not one: an empty path, or a relative one
    /// that leaves the resources (`..`).
    pub fn set_schedule_file(&mut self, file: &str) -> Result<(), String> {
        check_schedule_file(file)?;
        self.schedule_file = file.to_owned();
        Ok(())
    }

    /// The schedule read at initialization (empty before).
    pub fn schedule(&self) -> &Schedule {
        &self.schedule
    }

    /// The communication point the outputs are for \[s\].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The outputs at [`Manoeuvre::time`], in the order of
    /// [`SIGNALS`](crate::signals::SIGNALS) (the Integer `mode` as a whole
    /// number).
    pub fn outputs(&self) -> &[f64; SIGNALS.len()] {
        &self.values
    }

    /// Read and parse the schedule file, by the policy of
    /// [`SCHEDULE_FILE`]; messages name the parameter, the file and the
    /// line, and quote nothing of a file before its header matched.
    fn read_schedule(&self) -> Result<Schedule, String> {
        let file = SCHEDULE_FILE.open(&self.schedule_file, self.resources.as_deref())?;
        let origin = SCHEDULE_FILE.named(&self.schedule_file);
        // the file's read errors carry their own words (the bound, the size)
        Schedule::read(std::io::BufReader::new(file), &origin, &|e| format!("{origin}: {e}"))
    }

    /// Set the time and the outputs there.
    fn evaluate_at(&mut self, t: f64) {
        self.time = t;
        for (i, v) in self.values.iter_mut().enumerate() {
            *v = self.schedule.value(i, t);
        }
    }
}

impl FmuModel for Manoeuvre {
    const MODEL_IDENTIFIER: &'static str = "Manoeuvre";
    const DESCRIPTION: &'static str = "Manoeuvre schedule: piecewise-linear references and inputs from a CSV schedule, named after the inputs of Autopilot.fmu and Quadrotor.fmu they drive";

    fn interface() -> &'static fmi_export::Interface<Self> {
        crate::interface::interface()
    }

    fn instantiate(resources: Option<&Path>, _log: &mut dyn ModelLog) -> Result<Self, String> {
        Ok(Manoeuvre {
            resources: resources.map(Path::to_path_buf),
            ..Default::default()
        })
    }

    /// Read the schedule (a fault names the file, the line and what is
    /// wrong, and the call fails) and set the outputs at the start time.
    fn exit_initialization(&mut self, start_time: f64, log: &mut dyn ModelLog) -> Result<(), String> {
        let schedule = self.read_schedule()?;
        let names: Vec<&str> = schedule.scheduled().collect();
        log.event(&format!(
            "schedule {}: {} points on {}",
            self.schedule_file,
            schedule.points.iter().map(Vec::len).sum::<usize>(),
            if names.is_empty() {
                "no signal".to_owned()
            } else {
                names.join(", ")
            }
        ));
        self.schedule = schedule;
        self.evaluate_at(start_time);
        Ok(())
    }

    /// The outputs at the end of the step, `time + h`.
    fn do_step(&mut self, time: f64, h: f64, _log: &mut dyn ModelLog) -> Result<(), String> {
        self.evaluate_at(time + h);
        Ok(())
    }

    /// The whole model but the resources directory: the schedule travels
    /// with the state, so a restored instance needs no file.
    type State = Manoeuvre;

    fn save_state(&self) -> Manoeuvre {
        self.clone()
    }

    fn restore_state(&mut self, saved: Manoeuvre) -> Result<(), String> {
        // a state buffer is input from outside, like fmi2SetString
        check_schedule_file(&saved.schedule_file).map_err(|e| format!("schedule_file {e}"))?;
        saved.schedule.check()?;
        if !saved.time.is_finite() {
            return Err(format!("the saved time {} is not finite", saved.time));
        }
        let resources = self.resources.take();
        *self = Manoeuvre { resources, ..saved };
        // the outputs follow from the schedule: recomputed, not trusted
        let t = self.time;
        self.evaluate_at(t);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::signals::{index, MODE};
    use fmi_export::logging::MemoryLog;

    fn with_file(text: &str) -> (tempfile::TempDir, Manoeuvre) {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join(DEFAULT_SCHEDULE_FILE), text).unwrap();
        let m = Manoeuvre::instantiate(Some(dir.path()), &mut MemoryLog::default()).unwrap();
        (dir, m)
    }

    #[test]
    fn outputs_follow_the_schedule_at_each_communication_point() {
        let (_d, mut m) = with_file("signal,time,value\nmode,0,1\nphi_ref,2,0\nphi_ref,3,1\nmode,2.5,0\n");
        let mut log = MemoryLog::default();
        m.exit_initialization(1.0, &mut log).unwrap();
        let phi = index("phi_ref").unwrap();
        assert_eq!(m.time(), 1.0);
        assert_eq!(m.outputs()[phi], 0.0);
        assert_eq!(m.outputs()[MODE], 1.0);
        assert_eq!(m.schedule().scheduled().collect::<Vec<_>>(), ["phi_ref", "mode"]);
        m.do_step(1.0, 1.5, &mut log).unwrap();
        assert_eq!((m.time(), m.outputs()[phi], m.outputs()[MODE]), (2.5, 0.5, 0.0));
        assert_eq!(
            m.outputs()[index("omega_cmd_1").unwrap()],
            600.0,
            "unscheduled: the plant's start"
        );
        m.do_step(2.5, f64::MAX, &mut log).unwrap();
        assert_eq!(m.values[phi], 1.0, "an absurd step lands after the last point");
    }

    #[test]
    fn a_faulty_or_missing_file_fails_initialization_naming_it() {
        let (_d, mut m) = with_file("signal,time,value\nphi_ref,1,0\nphi_ref,0,0\n");
        let e = m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap_err();
        assert!(
            e.contains("schedule_file 'schedule.csv' line 3") && e.contains("must not decrease"),
            "{e}"
        );
        m.set_schedule_file("missing.csv").unwrap();
        assert_eq!(m.schedule_file(), "missing.csv");
        assert!(m.set_schedule_file("../x.csv").is_err());
        assert_eq!(m.schedule_file(), "missing.csv", "a refused name changes nothing");
        let e = m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap_err();
        assert!(e.contains("cannot be read") && e.contains("missing.csv"), "{e}");
        let mut bare = Manoeuvre::default();
        let e = bare.exit_initialization(0.0, &mut MemoryLog::default()).unwrap_err();
        assert!(e.contains("no resource location"), "{e}");
        assert!(check_schedule_file("../x.csv").is_err());
        assert!(check_schedule_file("").is_err());
        assert!(check_schedule_file("/tmp/x.csv").is_ok());
        assert!(check_schedule_file("sub/x.csv").is_ok());
    }

    #[test]
    fn an_absolute_schedule_file_needs_no_resources() {
        let (d, _) = with_file("signal,time,value\nwind_e,0,3\n");
        let mut m = Manoeuvre {
            schedule_file: d.path().join(DEFAULT_SCHEDULE_FILE).display().to_string(),
            ..Default::default()
        };
        m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap();
        assert_eq!(m.values[index("wind_e").unwrap()], 3.0);
    }

    #[test]
    fn a_restored_state_recomputes_its_outputs_and_refuses_a_bad_schedule() {
        let (_d, mut m) = with_file("signal,time,value\ntheta_ref,0,0\ntheta_ref,1,1\n");
        m.exit_initialization(0.0, &mut MemoryLog::default()).unwrap();
        m.do_step(0.0, 0.25, &mut MemoryLog::default()).unwrap();
        let mut saved = m.save_state();
        saved.values = [f64::NAN; SIGNALS.len()]; // not trusted
        let mut fresh = Manoeuvre::default();
        fresh.restore_state(saved.clone()).unwrap();
        assert_eq!(fresh.values, m.values);
        saved.schedule.points[0] = vec![[1.0, 0.0], [0.0, 0.0]];
        assert!(fresh.restore_state(saved.clone()).unwrap_err().contains("u_ref"));
        saved.schedule = Schedule::empty();
        saved.time = f64::INFINITY;
        assert!(fresh.restore_state(saved).unwrap_err().contains("not finite"));
    }
}
