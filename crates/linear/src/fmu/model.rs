//! The linear plant as an FMU model (docs/ARCHITECTURE.md §12.8).
//!
//! **Initialization.** At fmi2ExitInitializationMode the plant's parameters
//! are checked and its map loaded as Quadrotor.fmu does, then the plant is
//! trimmed ([`crate::trim()`]) for the flight condition of the parameters
//! `trim_speed` (over the ground), `trim_climb_rate` and `trim_track`, in the
//! wind the inputs `wind_n/e/d` hold at that moment, at the position
//! `x0, y0, z0`, and linearized there ([`crate::linearize()`]). A condition
//! that cannot be trimmed makes the call fail with the trim's reason. The
//! vehicle starts in that trim: its velocity, attitude, rates and rotor
//! speeds are the trim's (so Quadrotor.fmu's `u0 … r0` do not exist here).
//!
//! **Step.** The state is the deviation Δx from the trim (16 numbers; 12 for
//! ideal motors; 22 with the powertrain, `crate::Coordinates`). Its rate is
//! Δẋ = f₀ + A Δx + B Δu, where f₀, the state's rate in trim, is the
//! ground velocity in the position rows, the discharge ṡ₀ = −i/Q in the
//! state of charge's row (with the powertrain) and zero elsewhere (a trim
//! of level flight or climb moves). With the inputs held
//! over the step, as the plant holds them, the step is exact
//! ([`Discrete`], f₀ as one more input held at 1); Δu = u − u_trim, the
//! rotor commands first clamped to [0, `omega_max`] like the plant's. The outputs
//! y = y_trim + C Δx + D Δu are absolute, under Quadrotor.fmu's names; ψ is
//! wrapped to (−π, π] and the inclination follows from φ and θ by its
//! definition ([`super::outputs`]).
//!
//! **Envelope.** The plant's envelope holds (|v| ≤ `MAX_SPEED`,
//! |ω| ≤ `MAX_RATE`, a finite state): a step that leaves it is refused and
//! nothing is committed. Far from the trim the linear model is an
//! extrapolation: once per instance a warning says so when an Euler angle
//! departs from its trim value by more than [`FAR_ANGLE`] or a rotor speed by
//! more than [`FAR_ROTOR`] of its trim speed.

use std::path::Path;
use std::sync::Arc;

use fmi_export::logging::ModelLog;
use fmi_export::variables::{Access, Causality};
use fmi_export::FmuModel;
use quadrotor_plant::{rotor_targets, PlantVariables, Quadrotor, MAX_RATE, MAX_SPEED};
use serde::{Deserialize, Serialize};

use super::discrete::{Columns, Discrete};
use super::outputs::{store_inclination, Sink};
use crate::{linearize, trim, FlightCondition, LinearModel};

/// Departure of an Euler angle from its trim value beyond which the model
/// warns \[rad\] (20°): there the small-angle error of the linearization,
/// (x − sin x)/sin x ≈ x²/6, reaches 2 %.
pub const FAR_ANGLE: f64 = 0.35;
/// Departure of a rotor speed from its trim speed, as a fraction of it,
/// beyond which the model warns: thrust ∝ Ω² makes the linearization's
/// error ΔΩ/(2Ω) = 5 % there.
pub const FAR_ROTOR: f64 = 0.1;

/// Largest departure of a state output's row of C from the unit vector (and
/// of its row of D from zero) that is taken as the identity it is: the
/// central difference of x ↦ x rounds by about ε|x|/h ≈ 1e-8 at the step
/// sizes of [`crate::linearize()`]; anything larger is a real dependence.
pub const IDENTITY_ROW: f64 = 1e-6;

/// How many step lengths' Φ, Γ an instance keeps. A host's communication
/// steps are its own arithmetic: fmpy's t_(n+1) − t_n takes 15 distinct
/// values a few ulps apart over 40 s at 1 ms (6 of them 95 % of the steps),
/// and a cache of one recomputed the exponential at nearly every step
/// (2000 steps through fmpy took 7 to 13 times as long as on the clean
/// grid; with 8, as long). Each entry is exact for its h: the cache changes
/// no bit.
pub const ZOH_CACHE: usize = 8;

/// The linear model of one trim, with what a step reads.
///
/// The outputs fall in three kinds: those that are states (position,
/// velocity, angles, rates, rotor speeds: y = y_trim + Δx_k exactly, their
/// rows of C the unit vectors up to the finite difference's rounding), the
/// two the table derives (altitude = −z, the inclination from φ and θ), and
/// the rest (NED velocity, rotor loads, specific force), y = y_trim +
/// C Δx + D Δu.
#[derive(Debug)]
pub struct Linearization {
    /// Trim, matrices, names, units (what `quadrotor-fmu linearize` writes).
    pub model: LinearModel,
    /// [B f₀]: B and the state's rate at the trim f₀ = f(x_trim, u_trim),
    /// the drift of the position at the trim's ground velocity and, with the
    /// powertrain, the discharge of the state of charge (every other
    /// rate is zero in trim), as one more input held at 1.
    b_drift: nalgebra::DMatrix<f64>,
    /// The outputs that are states: (field, state index, y_trim).
    direct: Vec<(Sink, usize, f64)>,
    /// The other outputs: their fields, y_trim, and their rows of C and D.
    dense: Vec<Sink>,
    y_trim: Vec<f64>,
    c: Columns,
    d: Columns,
}

impl Linearization {
    fn new(model: LinearModel) -> Result<Linearization, String> {
        let mut direct = Vec::new();
        let mut rows = Vec::new();
        for (k, signal) in model.outputs.iter().enumerate() {
            let sink = Sink::of(&signal.name)?;
            if matches!(sink, Sink::Altitude | Sink::Inclination) {
                continue;
            }
            match model.state_index(&signal.name) {
                Some(j) => {
                    let off = (0..model.c.ncols())
                        .map(|i| (model.c[(k, i)] - if i == j { 1.0 } else { 0.0 }).abs())
                        .chain(model.d.row(k).iter().map(|v| v.abs()))
                        .fold(0.0, f64::max);
                    if off > IDENTITY_ROW {
                        return Err(format!(
                            "the linearization of output {} departs from its state by {off:e} (more than {IDENTITY_ROW:e})",
                            signal.name
                        ));
                    }
                    direct.push((sink, j, signal.trim));
                }
                None => rows.push((k, sink)),
            }
        }
        let dense_rows: Vec<usize> = rows.iter().map(|r| r.0).collect();
        let mut b_drift = model.b.clone().insert_column(model.b.ncols(), 0.0);
        let v = model.trim.condition.velocity_ned();
        for k in 0..3 {
            b_drift[(k, 7)] = v[k];
        }
        // the powertrain's state of charge discharges at the trim
        if let Some(s) = model.state_index("soc") {
            b_drift[(s, 7)] = model.f0[s];
        }
        Ok(Linearization {
            b_drift,
            direct,
            c: Columns::of(&model.c, &dense_rows),
            d: Columns::of(&model.d, &dense_rows),
            y_trim: rows.iter().map(|&(k, _)| model.outputs[k].trim).collect(),
            dense: rows.into_iter().map(|(_, s)| s).collect(),
            model,
        })
    }

    /// Number of states.
    pub fn n(&self) -> usize {
        self.model.states.len()
    }

    /// The outputs computed from C and D (the others are states or derived).
    pub fn dense_outputs(&self) -> usize {
        self.dense.len()
    }
}

/// QuadrotorLinear.fmu: the paper's simplified linear model of the plant.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct QuadrotorLinear {
    /// Parameters and inputs, under the plant's names, and the outputs after
    /// each step (the plant's variable table reads and writes them here; its
    /// state's attitude quaternion is not maintained).
    plant: Quadrotor,
    /// `trim_speed`: horizontal speed over the ground of the trim \[m/s\].
    pub(crate) trim_speed: f64,
    /// `trim_climb_rate`: climb rate of the trim \[m/s\], positive up.
    pub(crate) trim_climb_rate: f64,
    /// `trim_track`: track over the ground and heading of the trim \[rad\].
    pub(crate) trim_track: f64,
    /// The wind the trim was computed in (the inputs at initialization) [m/s].
    trim_wind: [f64; 3],
    /// Deviation of the state from the trim (empty before initialization).
    dx: Vec<f64>,
    /// Has the far-from-trim warning been given (once per instance)?
    far_warned: bool,
    /// The trim and matrices, rebuilt from the parameters on restore.
    #[serde(skip)]
    linear: Option<Arc<Linearization>>,
    /// Φ, Γ of the last [`ZOH_CACHE`] step lengths, the latest first.
    #[serde(skip)]
    zoh: Vec<Arc<Discrete>>,
    /// Scratch for the next state (no allocation per step).
    #[serde(skip)]
    next: Vec<f64>,
    /// Scratch for the outputs.
    #[serde(skip)]
    y: Vec<f64>,
}

impl Default for QuadrotorLinear {
    fn default() -> Self {
        QuadrotorLinear {
            plant: Quadrotor::default(),
            trim_speed: 0.0,
            trim_climb_rate: 0.0,
            trim_track: 0.0,
            trim_wind: [0.0; 3],
            dx: Vec::new(),
            far_warned: false,
            linear: None,
            zoh: Vec::new(),
            next: Vec::new(),
            y: Vec::new(),
        }
    }
}

impl PlantVariables for QuadrotorLinear {
    fn plant(&self) -> &Quadrotor {
        &self.plant
    }
    fn plant_mut(&mut self) -> &mut Quadrotor {
        &mut self.plant
    }
}

impl QuadrotorLinear {
    /// A model around `plant` (its parameters, rotor model and loaded map),
    /// for tests and tools that work without an FMU's resources.
    pub fn with_plant(plant: Quadrotor) -> QuadrotorLinear {
        QuadrotorLinear {
            plant,
            ..Default::default()
        }
    }

    /// The plant that holds the parameters, inputs and outputs under the
    /// plant's names.
    pub fn plant(&self) -> &Quadrotor {
        &self.plant
    }

    /// The plant, to change its parameters and inputs (the parameters take
    /// effect at [`QuadrotorLinear::initialize`], the inputs at the next
    /// step).
    pub fn plant_mut(&mut self) -> &mut Quadrotor {
        &mut self.plant
    }

    /// Set the flight condition's parameters `trim_speed` (over the ground)
    /// \[m/s\], `trim_climb_rate` \[m/s\] and `trim_track` \[rad\]; they
    /// take effect at [`QuadrotorLinear::initialize`].
    pub fn set_trim(&mut self, ground_speed: f64, climb_rate: f64, track: f64) {
        self.trim_speed = ground_speed;
        self.trim_climb_rate = climb_rate;
        self.trim_track = track;
    }

    /// The flight condition of the parameters, in the trim's wind.
    pub fn condition(&self) -> FlightCondition {
        FlightCondition {
            ground_speed: self.trim_speed,
            climb_rate: self.trim_climb_rate,
            track: self.trim_track,
            wind_ned: self.trim_wind,
        }
    }

    /// The linear model in use (after initialization).
    pub fn linearization(&self) -> Option<&Linearization> {
        self.linear.as_deref()
    }

    /// The deviation of the state from the trim (after initialization).
    pub fn deviation(&self) -> &[f64] {
        &self.dx
    }

    /// Trim and linearize the plant for [`Self::condition`].
    fn build(&mut self) -> Result<(), String> {
        let cond = self.condition();
        let t = trim(&self.plant, &cond).map_err(|e| format!("the linear model's trim: {e}"))?;
        let model = linearize(&self.plant, &t)?;
        self.linear = Some(Arc::new(Linearization::new(model)?));
        self.zoh.clear();
        Ok(())
    }

    /// The input deviation Δu: commands clamped like the plant's, less the
    /// trim's inputs; and 1, the input of the drift column f₀.
    fn input_deviation(&self, lin: &Linearization) -> [f64; 8] {
        let p = &self.plant;
        let c = rotor_targets(&p.parameters().vehicle, p.inputs());
        let w = p.inputs().wind_ned;
        let u = [c[0], c[1], c[2], c[3], w[0], w[1], w[2]];
        let u0 = &lin.model.trim.u;
        std::array::from_fn(|k| if k < 7 { u[k] - u0[k] } else { 1.0 })
    }

    /// The outputs into the plant's fields: a state output is y_trim + Δx_k;
    /// the others y = y_trim + C Δx + D Δu (into `y`, summed column by
    /// column); the inclination from φ and θ.
    fn store_outputs(plant: &mut Quadrotor, lin: &Linearization, dx: &[f64], du: &[f64; 8], y: &mut Vec<f64>) {
        let (mut x, mut out) = (*plant.state(), *plant.last_outputs());
        for &(sink, k, trim) in &lin.direct {
            sink.store(&mut x, &mut out, trim + dx[k]);
        }
        y.clear();
        y.extend_from_slice(&lin.y_trim);
        lin.c.accumulate(y, dx);
        lin.d.accumulate(y, &du[..7]);
        for (sink, &value) in lin.dense.iter().zip(y.iter()) {
            sink.store(&mut x, &mut out, value);
        }
        store_inclination(&mut out);
        plant.commit(x, out);
    }

    /// The absolute state x_trim + Δx inside the plant's envelope, or why not.
    fn check_envelope(lin: &Linearization, dx: &[f64], t: f64) -> Result<(), String> {
        if dx.iter().any(|v| !v.is_finite()) {
            return Err(format!(
                "the linear model's state became non-finite at t = {t} s (diverged); the step was not taken"
            ));
        }
        let x = |k: usize| lin.model.states[k].trim + dx[k];
        let speed = (x(3).powi(2) + x(4).powi(2) + x(5).powi(2)).sqrt();
        if speed > MAX_SPEED {
            return Err(format!(
                "at t = {t} s the speed {speed:.1} m/s exceeds the model's envelope ({MAX_SPEED} m/s); the step was not taken"
            ));
        }
        let rate = (x(9).powi(2) + x(10).powi(2) + x(11).powi(2)).sqrt();
        if rate > MAX_RATE {
            return Err(format!(
                "at t = {t} s the body rate {rate:.1} rad/s exceeds the model's envelope ({MAX_RATE} rad/s); the step was not taken"
            ));
        }
        Ok(())
    }

    /// What departs from the trim beyond [`FAR_ANGLE`] or [`FAR_ROTOR`], if
    /// anything, as a phrase.
    fn far_from_trim(lin: &Linearization, dx: &[f64]) -> Option<String> {
        let states = lin.model.states.iter().zip(dx);
        for (s, d) in states.clone().skip(6).take(3) {
            if d.abs() > FAR_ANGLE {
                return Some(format!(
                    "{} is {d:.2} rad from its trim value {:.4} rad (more than {FAR_ANGLE} rad)",
                    s.name, s.trim
                ));
            }
        }
        for (s, d) in states.skip(12).take(4) {
            if d.abs() > FAR_ROTOR * s.trim {
                return Some(format!(
                    "{} is {d:.1} rad/s from its trim speed {:.1} rad/s (more than {:.0} %)",
                    s.name,
                    s.trim,
                    FAR_ROTOR * 100.0
                ));
            }
        }
        None
    }

    /// Build the model for the parameters and start in the trim.
    pub fn initialize(&mut self) -> Result<(), String> {
        self.plant.initialize()?;
        self.trim_wind = self.plant.inputs().wind_ned;
        self.build()?;
        let lin = Arc::clone(self.linear.as_ref().expect("built"));
        self.dx = vec![0.0; lin.n()];
        self.next = vec![0.0; lin.n()];
        let du = self.input_deviation(&lin);
        Self::store_outputs(&mut self.plant, &lin, &self.dx, &du, &mut self.y);
        Ok(())
    }
}

impl FmuModel for QuadrotorLinear {
    const MODEL_IDENTIFIER: &'static str = "QuadrotorLinear";
    const DESCRIPTION: &'static str = "The paper's simplified linear quadrotor (Bibik et al., WUT): Quadrotor.fmu's plant trimmed at initialization for the flight condition of trim_speed, trim_climb_rate and trim_track on its load map, linearized there and stepped exactly; Quadrotor.fmu's variable names and units, absolute outputs";
    const LICENSE: &'static str = "MIT License (documentation/LICENSE.txt). The embedded load map records third-party data, with their sources in its metadata: airfoil polars (for the default map qprop.c's, Copyright (c) 2025 Andrea Pavan, MIT License) and propeller geometry and calibration derived from the UIUC Propeller Database (no licence stated; cite UIUC); see data/PROVENANCE.md of the repository";

    fn interface() -> &'static fmi_export::Interface<Self> {
        super::interface::interface()
    }

    /// As Quadrotor.fmu: the plant with its defaults, nothing read yet.
    fn instantiate(resources: Option<&Path>, log: &mut dyn ModelLog) -> Result<Self, String> {
        Ok(QuadrotorLinear::with_plant(Quadrotor::instantiate(resources, log)?))
    }

    /// As Quadrotor.fmu: with a resource location the load map is read and
    /// validated here (a missing or corrupt map: NULL, with the file and
    /// the fault).
    fn load_resources(&mut self, log: &mut dyn ModelLog) -> Result<(), String> {
        self.plant_mut().load_resources(log)
    }

    /// Every input and parameter within the ranges of the table, then
    /// [`QuadrotorLinear::initialize`] (trim and linearization).
    fn exit_initialization(&mut self, _start_time: f64, _log: &mut dyn ModelLog) -> Result<(), String> {
        Self::interface().table.check_values(self)?;
        self.initialize()
    }

    /// One exact step with the inputs held; nothing is committed unless the
    /// new state is inside the envelope.
    fn do_step(&mut self, time: f64, h: f64, log: &mut dyn ModelLog) -> Result<(), String> {
        let Some(lin) = self.linear.clone() else {
            return Err("the linear model was not built (fmi2ExitInitializationMode did not succeed)".into());
        };
        let zoh = match self.zoh.iter().position(|z| z.h == h) {
            Some(i) => {
                // the latest first: a host's few step lengths stay in front
                self.zoh[..=i].rotate_right(1);
                Arc::clone(&self.zoh[0])
            }
            None => {
                let z = Arc::new(
                    Discrete::new(&lin.model.a, &lin.b_drift, h).map_err(|e| format!("at t = {time} s: {e}"))?,
                );
                self.zoh.truncate(ZOH_CACHE - 1);
                self.zoh.insert(0, Arc::clone(&z));
                z
            }
        };
        let du = self.input_deviation(&lin);
        if self.next.len() != self.dx.len() {
            self.next = vec![0.0; self.dx.len()];
        }
        zoh.step(&self.dx, &du, &mut self.next);
        Self::check_envelope(&lin, &self.next, time + h)?;
        if !self.far_warned {
            if let Some(what) = Self::far_from_trim(&lin, &self.next) {
                self.far_warned = true;
                log.warning(&format!(
                    "at t = {} s {what}: the linear model is far from its trim ({}) and its outputs are an extrapolation (this warning is given once per instance)",
                    time + h,
                    lin.model.trim.condition
                ));
            }
        }
        std::mem::swap(&mut self.dx, &mut self.next);
        Self::store_outputs(&mut self.plant, &lin, &self.dx, &du, &mut self.y);
        Ok(())
    }

    /// Parameters, inputs, outputs, the trim's wind, the deviation state and
    /// the warning latch; the trim and matrices are rebuilt from them on
    /// restore (the same bits: the trim and the linearization are
    /// deterministic).
    type State = QuadrotorLinear;

    fn save_state(&self) -> QuadrotorLinear {
        QuadrotorLinear {
            linear: None,
            zoh: Vec::new(),
            next: Vec::new(),
            y: Vec::new(),
            ..self.clone()
        }
    }

    fn restore_state(&mut self, saved: QuadrotorLinear) -> Result<(), String> {
        <Quadrotor as FmuModel>::restore_state(&mut self.plant, saved.plant)?;
        self.trim_speed = saved.trim_speed;
        self.trim_climb_rate = saved.trim_climb_rate;
        self.trim_track = saved.trim_track;
        self.trim_wind = saved.trim_wind;
        self.far_warned = saved.far_warned;
        self.linear = None;
        self.zoh.clear();
        self.dx = Vec::new();
        if !saved.dx.is_empty() {
            if saved.trim_wind.iter().any(|w| !w.is_finite()) {
                return Err("the saved trim wind is not finite".into());
            }
            self.build()?;
            let n = self.linear.as_ref().expect("built").n();
            if saved.dx.len() != n || saved.dx.iter().any(|v| !v.is_finite()) {
                return Err(format!(
                    "the saved deviation state has {} values, not {n} finite ones (the states of the linear model)",
                    saved.dx.len()
                ));
            }
            self.dx = saved.dx;
            self.next = vec![0.0; n];
        }
        Ok(())
    }
}

/// The Real outputs of `m` read through its variable table, in the table's
/// order (for tests and tools that compare with Quadrotor.fmu).
pub fn table_outputs<M: FmuModel>(m: &M) -> Vec<(&'static str, f64)> {
    M::interface()
        .table
        .all()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .filter_map(|v| match v.access {
            Access::Real { get, .. } => Some((v.name, get(m))),
            _ => None,
        })
        .collect()
}
