//! Scenario files (TOML) and running them.
//!
//! A scenario says which FMUs to instantiate, what to set in their
//! initialization mode, how to connect them, which operator inputs follow
//! which time series, how long to fly with which communication step, and
//! what to record. Everything is SI (angles in rad, as on the FMI
//! interface). Example (the files in `examples/scenarios/` are complete):
//!
//! ```toml
//! name = "hover"
//! description = "Quadrotor alone, hover at 50 m"
//! duration = 10.0        # [s]
//! step = 0.001           # communication step [s]
//! # start_time = 0.0     # [s], default 0
//! # algorithm = "jacobi" # or "gauss-seidel" in the [[fmu]] order (system.rs)
//!
//! [[fmu]]
//! instance = "plant"
//! file = "Quadrotor.fmu" # relative: to the FMU directory the runner is given
//! [fmu.start]            # set in initialization mode: parameters, initial
//! z0 = -50.0             # states, constant inputs (TOML integers are fine
//! rotor_model = 1        # for Reals; Integers and Booleans must match)
//!
//! [connections]
//! by_name = [["plant", "autopilot"]]              # every output → equally named input
//! explicit = [{ from = "a.omega_1", to = "b.omega_cmd_3" }]
//!
//! [[input]]                                       # operator input series
//! variable = "autopilot.phi_ref"
//! points = [[0.0, 0.0], [2.0, 0.0], [3.0, 0.785398163397448]]
//!
//! [output]
//! variables = ["plant.altitude", "plant.psi"]
//! csv_interval = 0.01    # [s] between CSV rows (every point is kept in memory)
//! ```
//!
//! **Input series.** `points` are (t \[s\], value) pairs with t non-decreasing.
//! A Real input is interpolated linearly between points; an Integer or
//! Boolean one holds the value of the last point at or before t. Before the
//! first point the first value holds, after the last the last. Two points
//! at the same t make a jump: at that instant the later one counts. Each
//! input is set to its value at t0 in initialization mode, and before every
//! step to its value at the step's start t_k.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde::Deserialize;

use super::error::{Error, Result};
use super::fmu_archive::{ModelDescription, ScalarVariable, VarType};
use super::recorder::{Recorder, Recording};
use super::slave::{Fmu, InstantiateOptions, Slave, Value};
use super::system::{Algorithm, Endpoint, System};

/// One FMU instance of a scenario.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct FmuEntry {
    /// The instance name (no dots).
    pub instance: String,
    /// The `.fmu` file: absolute, or relative to the runner's FMU directory.
    pub file: PathBuf,
    /// Values set in initialization mode, by variable name.
    #[serde(default)]
    pub start: BTreeMap<String, toml::Value>,
}

/// An explicit connection.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ConnectionEntry {
    /// `instance.output`.
    pub from: String,
    /// `instance.input`.
    pub to: String,
}

/// The `[connections]` table.
#[derive(Debug, Clone, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Connections {
    /// Pairs [from, to] of instances: every output of `from` to the equally
    /// named input of `to`.
    #[serde(default)]
    pub by_name: Vec<[String; 2]>,
    /// Single connections.
    #[serde(default)]
    pub explicit: Vec<ConnectionEntry>,
}

/// An operator input series.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct InputSeries {
    /// `instance.input`.
    pub variable: String,
    /// (t \[s\], value) points.
    pub points: Vec<[f64; 2]>,
}

/// The `[output]` table.
#[derive(Debug, Clone, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct OutputEntry {
    /// `instance.variable` names to record at every communication point.
    pub variables: Vec<String>,
    /// Time between CSV rows \[s\] (default: every point).
    pub csv_interval: Option<f64>,
}

/// A scenario file.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Short name (file names of the results).
    pub name: String,
    /// What the scenario flies.
    #[serde(default)]
    pub description: String,
    /// Start time \[s\].
    #[serde(default)]
    pub start_time: f64,
    /// Duration \[s\]: a whole number of steps.
    pub duration: f64,
    /// Communication step \[s\].
    pub step: f64,
    /// Stepping scheme (default Jacobi; Gauss-Seidel goes in `fmu` order).
    #[serde(default)]
    pub algorithm: Algorithm,
    /// The instances.
    #[serde(rename = "fmu")]
    pub fmus: Vec<FmuEntry>,
    /// Connections.
    #[serde(default)]
    pub connections: Connections,
    /// Operator input series.
    #[serde(default, rename = "input")]
    pub inputs: Vec<InputSeries>,
    /// What to record.
    #[serde(default)]
    pub output: OutputEntry,
    /// Where the scenario was read from (for messages; not in the file).
    #[serde(skip)]
    pub source: PathBuf,
}

impl Scenario {
    /// Read and check a scenario file.
    pub fn load(path: impl AsRef<Path>) -> Result<Scenario> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::scenario(path, format!("cannot read: {e}")))?;
        Self::parse(&text, path)
    }

    /// Parse scenario text; `origin` names it in messages.
    pub fn parse(text: &str, origin: &Path) -> Result<Scenario> {
        let mut s: Scenario = toml::from_str(text).map_err(|e| Error::scenario(origin, e.to_string()))?;
        s.source = origin.to_path_buf();
        s.check()?;
        Ok(s)
    }

    /// The number of communication steps.
    pub fn steps(&self) -> Result<u64> {
        let n = (self.duration / self.step).round();
        if n.is_nan() || n < 1.0 || (n * self.step - self.duration).abs() > 1e-9 * self.duration.max(1.0) {
            return Err(Error::scenario(
                &self.source,
                format!(
                    "duration {} s is not a whole number of {} s steps",
                    self.duration, self.step
                ),
            ));
        }
        Ok(n as u64)
    }

    fn check(&self) -> Result<()> {
        let fault = |f: String| Error::scenario(&self.source, f);
        if !(self.step > 0.0 && self.step.is_finite()) {
            return Err(fault(format!(
                "step = {}: must be a positive number of seconds",
                self.step
            )));
        }
        if !(self.duration > 0.0 && self.duration.is_finite() && self.start_time.is_finite()) {
            return Err(fault(format!(
                "duration = {}: must be a positive number of seconds",
                self.duration
            )));
        }
        self.steps()?;
        if self.fmus.is_empty() {
            return Err(fault("no [[fmu]]".into()));
        }
        let endpoint = |text: &str, key: &str| {
            Endpoint::parse(text).ok_or_else(|| fault(format!("{key} = \"{text}\": expected \"instance.variable\"")))
        };
        for c in &self.connections.explicit {
            endpoint(&c.from, "connections.explicit.from")?;
            endpoint(&c.to, "connections.explicit.to")?;
        }
        for i in &self.inputs {
            endpoint(&i.variable, "input.variable")?;
            if let Some(why) = conventions::series::check(&i.points) {
                return Err(fault(format!("input {}: {why}", i.variable)));
            }
        }
        for v in &self.output.variables {
            endpoint(v, "output.variables")?;
        }
        if let Some(dt) = self.output.csv_interval {
            if dt.is_nan() || dt < self.step {
                return Err(fault(format!(
                    "output.csv_interval = {dt}: must be at least the step {}",
                    self.step
                )));
            }
        }
        Ok(())
    }

    /// The entry of instance `instance`.
    pub fn fmu_mut(&mut self, instance: &str) -> Option<&mut FmuEntry> {
        self.fmus.iter_mut().find(|f| f.instance == instance)
    }

    /// Override (or add) a start value of an instance.
    pub fn set_start(&mut self, instance: &str, variable: &str, value: impl Into<toml::Value>) -> Result<()> {
        let source = self.source.clone();
        let entry = self
            .fmu_mut(instance)
            .ok_or_else(|| Error::scenario(&source, format!("no instance '{instance}'")))?;
        entry.start.insert(variable.to_string(), value.into());
        Ok(())
    }

    /// The same scenario with instance `instance` played by the FMU `file`
    /// whose description is `model` — a plant for another plant, say
    /// QuadrotorLinear.fmu for Quadrotor.fmu. A start value of a variable
    /// the new FMU does not have is dropped when it is 0 (the default of
    /// every initial condition, which a model that starts in a trim
    /// replaces) and refused otherwise, naming it: no setting is lost
    /// silently.
    pub fn with_fmu(&self, instance: &str, file: impl Into<PathBuf>, model: &ModelDescription) -> Result<Scenario> {
        let mut s = self.clone();
        let source = s.source.clone();
        let entry = s
            .fmu_mut(instance)
            .ok_or_else(|| Error::scenario(&source, format!("no instance '{instance}'")))?;
        entry.file = file.into();
        let mut refused = Vec::new();
        entry.start.retain(|name, value| {
            if model.variable(name).is_some() {
                return true;
            }
            let zero = value.as_float().or_else(|| value.as_integer().map(|i| i as f64)) == Some(0.0);
            if !zero {
                refused.push(format!("{name} = {value:?}"));
            }
            false
        });
        if !refused.is_empty() {
            return Err(Error::scenario(
                &source,
                format!(
                    "{instance}: {} has no variable for the start value(s) {}",
                    model.model_name,
                    refused.join(", ")
                ),
            ));
        }
        Ok(s)
    }

    /// The series of `instance.variable`, mutably.
    pub fn input_mut(&mut self, variable: &str) -> Option<&mut InputSeries> {
        self.inputs.iter_mut().find(|i| i.variable == variable)
    }
}

/// A TOML value as the FMI value of variable `v`.
fn to_value(v: &ScalarVariable, x: &toml::Value, what: &str, origin: &Path) -> Result<Value> {
    let bad = || {
        Error::scenario(
            origin,
            format!("{what}: {x:?} is not a value of the {} variable", v.kind.label()),
        )
    };
    Ok(match (v.kind.access(), x) {
        (VarType::Real, toml::Value::Float(f)) => Value::Real(*f),
        (VarType::Real, toml::Value::Integer(i)) => Value::Real(*i as f64),
        (VarType::Integer, toml::Value::Integer(i)) => Value::Integer(i32::try_from(*i).map_err(|_| bad())?),
        (VarType::Boolean, toml::Value::Boolean(b)) => Value::Boolean(*b),
        (VarType::String, toml::Value::String(s)) => Value::String(s.clone()),
        _ => return Err(bad()),
    })
}

/// Loaded FMUs by file (as [`fmu_file`] resolves it).
pub type LoadedFmus = HashMap<PathBuf, Arc<Fmu>>;

/// The `.fmu` file of `entry`: its `file`, relative to `fmu_dir` unless
/// absolute.
pub fn fmu_file(entry: &FmuEntry, fmu_dir: &Path) -> PathBuf {
    if entry.file.is_absolute() {
        entry.file.clone()
    } else {
        fmu_dir.join(&entry.file)
    }
}

/// Load (extract and `dlopen`) every FMU file of `scenario` once.
pub fn load_fmus(scenario: &Scenario, fmu_dir: &Path) -> Result<LoadedFmus> {
    let mut loaded = LoadedFmus::new();
    for entry in &scenario.fmus {
        let file = fmu_file(entry, fmu_dir);
        if let std::collections::hash_map::Entry::Vacant(slot) = loaded.entry(file) {
            let fmu = Fmu::load(slot.key())?;
            slot.insert(fmu);
        }
    }
    Ok(loaded)
}

/// A resolved operator input.
#[derive(Debug, Clone)]
struct Driver {
    slave: usize,
    vr: u32,
    kind: VarType,
    points: Vec<[f64; 2]>,
}

impl Driver {
    /// The series at `t` (see the module docs): the one function of
    /// `conventions::series`, which Manoeuvre.fmu evaluates its schedules
    /// with.
    fn at(&self, t: f64) -> f64 {
        conventions::series::evaluate(&self.points, t, self.kind == VarType::Real)
    }
}

/// A scenario made ready to run: FMUs loaded, instances created, connected.
#[derive(Debug)]
pub struct Simulation {
    scenario: Scenario,
    system: System,
    drivers: Vec<Driver>,
    recorder: Recorder,
    start_values: HashMap<String, Vec<(String, Value)>>,
}

impl Simulation {
    /// Load the scenario's FMUs (relative files from `fmu_dir`), instantiate,
    /// connect, resolve inputs and outputs. Two instances of the same file
    /// share one extracted archive and library.
    pub fn new(scenario: &Scenario, fmu_dir: &Path) -> Result<Simulation> {
        Self::with_fmus(scenario, fmu_dir, &LoadedFmus::new())
    }

    /// [`Simulation::new`] with FMUs already loaded ([`load_fmus`]): an
    /// instance of a file in `loaded` is made from its library (no
    /// extraction, no `dlopen`); any other file is loaded here. Many
    /// simulations, in many threads, share one loaded `.so` this way
    /// (`crate::sweep`).
    pub fn with_fmus(scenario: &Scenario, fmu_dir: &Path, loaded: &LoadedFmus) -> Result<Simulation> {
        let origin = scenario.source.clone();
        let mut loaded = loaded.clone();
        let mut system = System::new(scenario.start_time, scenario.step)?;
        system.set_algorithm(scenario.algorithm);
        let mut start_values = HashMap::new();
        for entry in &scenario.fmus {
            let file = fmu_file(entry, fmu_dir);
            let fmu = match loaded.get(&file) {
                Some(f) => f.clone(),
                None => {
                    let f = Fmu::load(&file)?;
                    loaded.insert(file.clone(), f.clone());
                    f
                }
            };
            let slave = Slave::instantiate(
                &fmu,
                &entry.instance,
                InstantiateOptions {
                    warnings: true,
                    ..InstantiateOptions::default()
                },
            )?;
            let mut values = Vec::new();
            for (name, x) in &entry.start {
                let v = slave
                    .variable(name)
                    .map_err(|e| Error::scenario(&origin, e.to_string()))?;
                values.push((
                    name.clone(),
                    to_value(v, x, &format!("{}.{name}", entry.instance), &origin)?,
                ));
            }
            start_values.insert(entry.instance.clone(), values);
            system.add(slave)?;
        }
        let in_scenario = |e: Error| Error::scenario(&origin, e.to_string());
        for [from, to] in &scenario.connections.by_name {
            let made = system.connect_by_name(from, to).map_err(in_scenario)?;
            if made.is_empty() {
                return Err(Error::scenario(
                    &origin,
                    format!(
                        "connections.by_name [{from}, {to}]: no output of {from} has an equally named input in {to}"
                    ),
                ));
            }
        }
        for c in &scenario.connections.explicit {
            let from = Endpoint::parse(&c.from).expect("checked on load");
            let to = Endpoint::parse(&c.to).expect("checked on load");
            system.connect(&from, &to).map_err(in_scenario)?;
        }
        let mut drivers = Vec::new();
        for series in &scenario.inputs {
            let at = Endpoint::parse(&series.variable).expect("checked on load");
            let (slave, vr, kind) = system.claim_input(&at).map_err(in_scenario)?;
            if kind == VarType::String {
                return Err(Error::scenario(
                    &origin,
                    format!("input {at}: a String cannot follow a series"),
                ));
            }
            let driver = Driver {
                slave,
                vr,
                kind,
                points: series.points.clone(),
            };
            // the value at t0, set in initialization mode after the start values
            let name = system.slaves()[slave].name().to_string();
            let v0 = driver.at(scenario.start_time);
            let value = match kind {
                VarType::Real => Value::Real(v0),
                VarType::Boolean => Value::Boolean(v0 != 0.0),
                _ => Value::Integer(integer(v0, &at, &origin)?),
            };
            start_values
                .entry(name)
                .or_insert_with(Vec::new)
                .push((at.variable.clone(), value));
            drivers.push(driver);
        }
        let columns: Vec<Endpoint> = scenario
            .output
            .variables
            .iter()
            .map(|v| Endpoint::parse(v).expect("checked on load"))
            .collect();
        let recorder = Recorder::new(&system, &columns).map_err(in_scenario)?;
        Ok(Simulation {
            scenario: scenario.clone(),
            system,
            drivers,
            recorder,
            start_values,
        })
    }

    /// The system (e.g. to inspect the connections).
    pub fn system(&self) -> &System {
        &self.system
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The system's consistent initial point: initialize as [`Simulation::run`]
    /// does (start values, the series at t0, the connected values passed
    /// during initialization mode), then the value every connection carries
    /// into its input at t0, and terminate. What a tool that exchanges no
    /// values during initialization needs as the inputs' start values.
    pub fn initial_inputs(mut self) -> Result<Vec<(Endpoint, Value)>> {
        let n = self.scenario.steps()?;
        let stop = self.system.time_at(n);
        self.system.initialize(Some(stop), &self.start_values)?;
        let mut out = Vec::new();
        for c in self.system.connections() {
            let v = self.system.slave(&c.from.instance)?.get(&c.from.variable)?;
            out.push((c.to.clone(), v));
        }
        self.system.terminate()?;
        Ok(out)
    }

    fn drive(&mut self, t: f64) -> Result<()> {
        for d in &self.drivers {
            let x = d.at(t);
            let slave = self.system.slave_at_mut(d.slave);
            match d.kind {
                VarType::Real => slave.set_reals(&[d.vr], &[x])?,
                VarType::Boolean => slave.set_booleans(&[d.vr], &[x != 0.0])?,
                _ => slave.set_integers(&[d.vr], &[x as i32])?,
            }
        }
        Ok(())
    }

    /// Initialize the slaves (start values, series at t0) and hand the
    /// system over, for a caller that steps it itself (operator inputs and
    /// recording are then the caller's).
    pub fn into_initialized_system(mut self) -> Result<System> {
        let n = self.scenario.steps()?;
        let stop = self.system.time_at(n);
        self.system.initialize(Some(stop), &self.start_values)?;
        Ok(self.system)
    }

    /// Initialize, record t0, then for every step: operator inputs at t_k,
    /// [`System::step`], record. `progress(k, n)` is called after every
    /// step. Terminates the slaves at the end.
    pub fn run(mut self, mut progress: impl FnMut(u64, u64)) -> Result<Recording> {
        let n = self.scenario.steps()?;
        let stop = self.system.time_at(n);
        self.system.initialize(Some(stop), &self.start_values)?;
        self.recorder.sample(&self.system)?;
        for k in 0..n {
            self.drive(self.system.time_at(k))?;
            self.system.step()?;
            self.recorder.sample(&self.system)?;
            progress(k + 1, n);
        }
        self.system.terminate()?;
        Ok(self.recorder.finish())
    }

    /// Rows between CSV lines for the scenario's `csv_interval`.
    pub fn csv_every(scenario: &Scenario) -> usize {
        scenario
            .output
            .csv_interval
            .map_or(1, |dt| (dt / scenario.step).round().max(1.0) as usize)
    }
}

fn integer(x: f64, at: &Endpoint, origin: &Path) -> Result<i32> {
    if x.fract() != 0.0 || x.abs() > i32::MAX as f64 {
        return Err(Error::scenario(
            origin,
            format!("input {at}: {x} is not an Integer value"),
        ));
    }
    Ok(x as i32)
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str = r#"
        name = "s"
        duration = 1.0
        step = 0.001
        [[fmu]]
        instance = "plant"
        file = "Quadrotor.fmu"
    "#;

    #[test]
    fn scenario_files_are_checked_with_messages_naming_the_file() {
        let s = Scenario::parse(MINIMAL, Path::new("s.toml")).unwrap();
        assert_eq!(s.steps().unwrap(), 1000);
        let e = Scenario::parse(&MINIMAL.replace("1.0", "1.0005"), Path::new("s.toml")).unwrap_err();
        assert!(
            e.to_string().contains("s.toml") && e.to_string().contains("whole number"),
            "{e}"
        );
        let e = Scenario::parse(&format!("{MINIMAL}\nspeed = 3"), Path::new("s.toml")).unwrap_err();
        assert!(e.to_string().contains("speed"), "an unknown key is named: {e}");
        let bad = format!("{MINIMAL}\n[[input]]\nvariable = \"phi_ref\"\npoints = [[0.0, 1.0]]");
        let e = Scenario::parse(&bad, Path::new("s.toml")).unwrap_err();
        assert!(e.to_string().contains("instance.variable"), "{e}");
        let bad = format!("{MINIMAL}\n[[input]]\nvariable = \"a.b\"\npoints = [[1.0, 1.0], [0.5, 0.0]]");
        let e = Scenario::parse(&bad, Path::new("s.toml")).unwrap_err();
        assert!(e.to_string().contains("decrease"), "{e}");
    }
}
