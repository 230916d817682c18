//! Several slaves, connections output → input, fixed-step Jacobi stepping.
//!
//! # Connection semantics
//! A connection takes the value of one instance's *output* to another (or
//! the same) instance's *input* of the same base type (Real → Real, Integer
//! → Integer, Boolean → Boolean; Enumeration counts as Integer). An input
//! takes at most one connection. [`System::connect_by_name`] connects every
//! output of one instance to the equally named input of another — the way
//! the plant's outputs meet the autopilot's inputs (docs/ARCHITECTURE.md §5) — skipping
//! names the other side lacks, and refusing a pair whose types differ.
//!
//! # Call order (what the cross-importer comparison depends on)
//! [`System::initialize`]: for every slave in the order added,
//! `fmi2SetupExperiment(t0, stop)`, `fmi2EnterInitializationMode`, its start
//! values; then N transfers through the connections (N = the number of
//! slaves: enough for a value to travel along any chain of connections, the
//! scheme libcosim uses), still in initialization mode, so that, e.g., the
//! autopilot initializes on the plant's real initial state and not on its
//! inputs' start values; then for every slave `fmi2ExitInitializationMode`.
//!
//! [`System::step`], from t_k to t_{k+1} = t0 + (k+1)·h (the time is computed
//! from the step index, never accumulated):
//! 1. (the caller has set its external inputs — the scenario's operator
//!    inputs — to their values at t_k);
//! 2. every connected output is read, slave by slave in the order added
//!    (one `fmi2GetReal` per slave for the Reals), at t_k;
//! 3. every connected input is written, slave by slave (one `fmi2SetReal`
//!    per slave);
//! 4. `fmi2DoStep(t_k, h)` on every slave, in the order added.
//!
//! This is the Jacobi (parallel) scheme ([`Algorithm::Jacobi`], the
//! default, and what fmpy-style loops, libcosim and Ecos do): within a step
//! no slave sees another's output of the same step, so what crosses a
//! connection is always the value at the start of the step, one
//! communication step behind the receiver's own state at the end of it. The
//! order of the slaves does not change the result.
//!
//! [`Algorithm::GaussSeidel`] instead goes slave by slave in the order
//! added: write that slave's connected inputs from the outputs as they are
//! now, then `fmi2DoStep(t_k, h)` on it, then the next slave. A slave later
//! in the order so sees the outputs of earlier ones at t_{k+1}: with the
//! autopilot before the plant, the plant flies this step on the commands the
//! autopilot computed from the measurements at t_k, as an in-process loop
//! that calls the controller and then the plant does
//! (`quadrotor_fmu::closed_loop::ClosedLoop`).
//!
//! Both schemes move the Reals batched: one fmi2GetReal per source slave
//! and one fmi2SetReal per target slave and step (the export layer's
//! per-call cost, not per value), Booleans and Integers one by one.

use std::collections::{HashMap, HashSet};

use super::error::{Error, Result};
use super::fmu_archive::{Causality, VarType};
use super::slave::{Slave, Value};

/// One end of a connection: instance and variable names.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Endpoint {
    /// The instance name.
    pub instance: String,
    /// The variable name.
    pub variable: String,
}

impl Endpoint {
    /// `instance.variable` → Endpoint (split at the first dot: instance
    /// names have none, variable names may).
    pub fn parse(text: &str) -> Option<Endpoint> {
        let (instance, variable) = text.split_once('.')?;
        (!instance.is_empty() && !variable.is_empty()).then(|| Endpoint {
            instance: instance.to_string(),
            variable: variable.to_string(),
        })
    }
}

impl std::fmt::Display for Endpoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.instance, self.variable)
    }
}

/// How a communication step orders the transfers and the doSteps (module
/// docs).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Algorithm {
    /// All outputs at t_k to all inputs, then every doStep.
    #[default]
    Jacobi,
    /// Slave by slave in order: its inputs from the current outputs, its doStep.
    GaussSeidel,
}

/// A resolved connection.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    /// Source: an output.
    pub from: Endpoint,
    /// Destination: an input.
    pub to: Endpoint,
    /// The common base type (as accessed: Enumeration → Integer).
    pub kind: VarType,
    from_slave: usize,
    from_vr: u32,
    to_slave: usize,
    to_vr: u32,
}

/// The Reals of one step's transfer, batched per slave.
#[derive(Debug, Default, Clone)]
struct RealTransfer {
    /// (slave, value references read) in slave order.
    reads: Vec<(usize, Vec<u32>)>,
    /// (slave, value references written, index into the read buffer).
    writes: Vec<(usize, Vec<u32>, Vec<usize>)>,
    buffer: Vec<f64>,
    scratch: Vec<f64>,
}

/// Slaves, their connections and the communication grid.
#[derive(Debug)]
pub struct System {
    slaves: Vec<Slave>,
    index: HashMap<String, usize>,
    connections: Vec<Connection>,
    driven: HashSet<(usize, u32, VarType)>,
    transfer: Option<RealTransfer>,
    /// Gauss-Seidel: the Real transfer into each slave, batched per source
    /// slave (built at the first step, dropped when a connection is added).
    transfer_into: Option<Vec<RealTransfer>>,
    algorithm: Algorithm,
    start_time: f64,
    step_size: f64,
    steps_done: u64,
}

impl System {
    /// An empty system stepping by `step_size` \[s\] from `start_time`.
    pub fn new(start_time: f64, step_size: f64) -> Result<System> {
        if !(step_size > 0.0 && step_size.is_finite() && start_time.is_finite()) {
            return Err(Error::variable(
                "system",
                format!("step size {step_size} s from {start_time} s: the step must be finite and positive"),
            ));
        }
        Ok(System {
            slaves: Vec::new(),
            index: HashMap::new(),
            connections: Vec::new(),
            driven: HashSet::new(),
            transfer: None,
            transfer_into: None,
            algorithm: Algorithm::Jacobi,
            start_time,
            step_size,
            steps_done: 0,
        })
    }

    /// Add an instance; its name must be unique and contain no dot.
    pub fn add(&mut self, slave: Slave) -> Result<usize> {
        let name = slave.name().to_string();
        if name.contains('.') || name.is_empty() {
            return Err(Error::variable(
                name,
                "an instance name must be non-empty and contain no '.'",
            ));
        }
        if self.index.contains_key(&name) {
            return Err(Error::variable(name, "two instances of that name"));
        }
        self.index.insert(name, self.slaves.len());
        self.slaves.push(slave);
        Ok(self.slaves.len() - 1)
    }

    /// The slave called `name`.
    pub fn slave(&self, name: &str) -> Result<&Slave> {
        self.slave_index(name).map(|i| &self.slaves[i])
    }

    /// The slave called `name`, mutably (e.g. to set an operator input).
    pub fn slave_mut(&mut self, name: &str) -> Result<&mut Slave> {
        let i = self.slave_index(name)?;
        Ok(&mut self.slaves[i])
    }

    /// The slaves in the order added.
    pub fn slaves(&self) -> &[Slave] {
        &self.slaves
    }

    /// The slave at `index`, mutably.
    pub fn slave_at_mut(&mut self, index: usize) -> &mut Slave {
        &mut self.slaves[index]
    }

    /// The position of the slave called `name`.
    pub fn slave_index(&self, name: &str) -> Result<usize> {
        self.index.get(name).copied().ok_or_else(|| Error::UnknownVariable {
            instance: "system".into(),
            name: format!("{name} (no instance of that name)"),
        })
    }

    /// The connections, in the order made.
    pub fn connections(&self) -> &[Connection] {
        &self.connections
    }

    /// Mark an input as driven from outside (an operator input series), so
    /// that a connection to it is refused, and vice versa.
    pub fn claim_input(&mut self, at: &Endpoint) -> Result<(usize, u32, VarType)> {
        let s = self.slave_index(&at.instance)?;
        let v = self.slaves[s].variable(&at.variable)?;
        if v.causality != Causality::Input {
            return Err(Error::variable(at.to_string(), "is not an input"));
        }
        let key = (s, v.vr, v.kind.access());
        if !self.driven.insert(key) {
            return Err(Error::variable(
                at.to_string(),
                "is driven twice (two connections, or a connection and a series)",
            ));
        }
        Ok(key)
    }

    /// Connect `from` (an output) to `to` (an input of the same type).
    pub fn connect(&mut self, from: &Endpoint, to: &Endpoint) -> Result<()> {
        let what = format!("connection {from} -> {to}");
        let fs = self.slave_index(&from.instance)?;
        let ts = self.slave_index(&to.instance)?;
        let fv = self.slaves[fs].variable(&from.variable)?.clone();
        let tv = self.slaves[ts].variable(&to.variable)?.clone();
        if fv.causality != Causality::Output {
            return Err(Error::variable(what, format!("{from} is not an output")));
        }
        if tv.causality != Causality::Input {
            return Err(Error::variable(what, format!("{to} is not an input")));
        }
        if fv.kind.access() != tv.kind.access() {
            return Err(Error::variable(
                what,
                format!("{from} is {} but {to} is {}", fv.kind.name(), tv.kind.name()),
            ));
        }
        if fv.kind.access() == VarType::String {
            return Err(Error::variable(what, "String connections are not supported"));
        }
        self.claim_input(to)
            .map_err(|e| Error::variable(what.clone(), e.to_string()))?;
        self.connections.push(Connection {
            from: from.clone(),
            to: to.clone(),
            kind: fv.kind.access(),
            from_slave: fs,
            from_vr: fv.vr,
            to_slave: ts,
            to_vr: tv.vr,
        });
        self.transfer = None;
        self.transfer_into = None;
        Ok(())
    }

    /// Connect every output of `from` to the equally named input of `to`.
    /// Returns the connections made, in `from`'s modelDescription order.
    pub fn connect_by_name(&mut self, from: &str, to: &str) -> Result<Vec<Connection>> {
        let fs = self.slave_index(from)?;
        let ts = self.slave_index(to)?;
        let outputs: Vec<String> = self.slaves[fs]
            .fmu()
            .model()
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| v.name.clone())
            .collect();
        let first = self.connections.len();
        for name in outputs {
            let matches = self.slaves[ts]
                .fmu()
                .model()
                .variable(&name)
                .is_some_and(|v| v.causality == Causality::Input);
            if matches {
                self.connect(
                    &Endpoint {
                        instance: from.into(),
                        variable: name.clone(),
                    },
                    &Endpoint {
                        instance: to.into(),
                        variable: name,
                    },
                )?;
            }
        }
        Ok(self.connections[first..].to_vec())
    }

    /// Initialize every slave (see the module docs for the order) with its
    /// start values; `stop_time` goes to fmi2SetupExperiment.
    pub fn initialize(
        &mut self,
        stop_time: Option<f64>,
        start_values: &HashMap<String, Vec<(String, Value)>>,
    ) -> Result<()> {
        for name in start_values.keys() {
            self.slave_index(name)?;
        }
        for slave in &mut self.slaves {
            slave.setup_experiment(self.start_time, stop_time, None)?;
            slave.enter_initialization_mode()?;
            if let Some(values) = start_values.get(slave.name()) {
                for (name, value) in values {
                    slave.set(name, value)?;
                }
            }
        }
        for _ in 0..self.slaves.len() {
            self.transfer()?;
        }
        for slave in &mut self.slaves {
            slave.exit_initialization_mode()?;
        }
        self.steps_done = 0;
        Ok(())
    }

    /// Choose the stepping scheme (module docs); Jacobi by default.
    pub fn set_algorithm(&mut self, algorithm: Algorithm) {
        self.algorithm = algorithm;
    }

    /// The stepping scheme.
    pub fn algorithm(&self) -> Algorithm {
        self.algorithm
    }

    /// The communication step \[s\].
    pub fn step_size(&self) -> f64 {
        self.step_size
    }

    /// The number of steps done since initialization.
    pub fn steps_done(&self) -> u64 {
        self.steps_done
    }

    /// The current communication point t0 + k·h.
    pub fn time(&self) -> f64 {
        self.time_at(self.steps_done)
    }

    /// The communication point of step index `k`.
    pub fn time_at(&self, k: u64) -> f64 {
        self.start_time + k as f64 * self.step_size
    }

    fn build_transfer(&self) -> RealTransfer {
        self.build_transfer_into(None)
    }

    /// The batched Real transfer into slave `to` (every slave when `None`):
    /// one fmi2GetReal per source slave, one fmi2SetReal per target.
    fn build_transfer_into(&self, to: Option<usize>) -> RealTransfer {
        let mut t = RealTransfer::default();
        let reals: Vec<&Connection> = self
            .connections
            .iter()
            .filter(|c| c.kind == VarType::Real && to.is_none_or(|s| c.to_slave == s))
            .collect();
        let mut position = HashMap::new();
        for s in 0..self.slaves.len() {
            let vrs: Vec<u32> = reals.iter().filter(|c| c.from_slave == s).map(|c| c.from_vr).collect();
            let mut unique = Vec::new();
            for vr in vrs {
                if let std::collections::hash_map::Entry::Vacant(e) = position.entry((s, vr)) {
                    e.insert(t.buffer.len() + unique.len());
                    unique.push(vr);
                }
            }
            if !unique.is_empty() {
                t.buffer.extend(std::iter::repeat_n(0.0, unique.len()));
                t.reads.push((s, unique));
            }
        }
        for s in 0..self.slaves.len() {
            let mine: Vec<&&Connection> = reals.iter().filter(|c| c.to_slave == s).collect();
            if !mine.is_empty() {
                t.writes.push((
                    s,
                    mine.iter().map(|c| c.to_vr).collect(),
                    mine.iter().map(|c| position[&(c.from_slave, c.from_vr)]).collect(),
                ));
            }
        }
        t
    }

    /// Move every connected output to its input (steps 2 and 3 of the call
    /// order). Public for masters that want to transfer without stepping.
    pub fn transfer(&mut self) -> Result<()> {
        let mut t = match self.transfer.take() {
            Some(t) => t,
            None => self.build_transfer(),
        };
        let result = (|| {
            self.move_reals(&mut t)?;
            for c in self.connections.iter().filter(|c| c.kind == VarType::Integer) {
                let mut x = [0];
                self.slaves[c.from_slave].get_integers(&[c.from_vr], &mut x)?;
                self.slaves[c.to_slave].set_integers(&[c.to_vr], &x)?;
            }
            for c in self.connections.iter().filter(|c| c.kind == VarType::Boolean) {
                let mut x = [false];
                self.slaves[c.from_slave].get_booleans(&[c.from_vr], &mut x)?;
                self.slaves[c.to_slave].set_booleans(&[c.to_vr], &x)?;
            }
            Ok(())
        })();
        self.transfer = Some(t);
        result
    }

    /// The Reals of a batched transfer: read every source slave's outputs in
    /// one call each, then write every target's inputs in one call each.
    fn move_reals(&mut self, t: &mut RealTransfer) -> Result<()> {
        let mut offset = 0;
        for (s, vrs) in &t.reads {
            self.slaves[*s].get_reals(vrs, &mut t.buffer[offset..offset + vrs.len()])?;
            offset += vrs.len();
        }
        for (s, vrs, idx) in &t.writes {
            t.scratch.clear();
            t.scratch.extend(idx.iter().map(|&i| t.buffer[i]));
            self.slaves[*s].set_reals(vrs, &t.scratch)?;
        }
        Ok(())
    }

    /// Write the connected inputs of slave `s` from the current outputs:
    /// the Reals batched (one fmi2GetReal per source slave, one
    /// fmi2SetReal), then the Booleans and Integers one by one.
    fn transfer_into(&mut self, s: usize) -> Result<()> {
        let mut plans = match self.transfer_into.take() {
            Some(p) => p,
            None => (0..self.slaves.len())
                .map(|t| self.build_transfer_into(Some(t)))
                .collect(),
        };
        let result = self.move_reals(&mut plans[s]);
        self.transfer_into = Some(plans);
        result?;
        for i in 0..self.connections.len() {
            let c = &self.connections[i];
            if c.to_slave != s {
                continue;
            }
            let (from, from_vr, to_vr) = (c.from_slave, c.from_vr, c.to_vr);
            match c.kind {
                VarType::Real => {}
                VarType::Boolean => {
                    let mut x = [false];
                    self.slaves[from].get_booleans(&[from_vr], &mut x)?;
                    self.slaves[s].set_booleans(&[to_vr], &x)?;
                }
                _ => {
                    let mut x = [0];
                    self.slaves[from].get_integers(&[from_vr], &mut x)?;
                    self.slaves[s].set_integers(&[to_vr], &x)?;
                }
            }
        }
        Ok(())
    }

    /// One communication step from t_k to t_{k+1}, by the system's
    /// [`Algorithm`].
    pub fn step(&mut self) -> Result<()> {
        let t = self.time();
        let h = self.step_size;
        match self.algorithm {
            Algorithm::Jacobi => {
                self.transfer()?;
                for slave in &mut self.slaves {
                    slave.do_step(t, h)?;
                }
            }
            Algorithm::GaussSeidel => {
                for s in 0..self.slaves.len() {
                    self.transfer_into(s)?;
                    self.slaves[s].do_step(t, h)?;
                }
            }
        }
        self.steps_done += 1;
        Ok(())
    }

    /// `fmi2Terminate` on every slave still stepping (the first error wins;
    /// every slave is still asked).
    pub fn terminate(&mut self) -> Result<()> {
        let mut first = Ok(());
        for slave in &mut self.slaves {
            if slave.phase() == super::slave::Phase::Stepping {
                let r = slave.terminate();
                if first.is_ok() {
                    first = r;
                }
            }
        }
        first
    }
}
