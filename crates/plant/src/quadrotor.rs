//! The quadrotor as an FMU model: parameters, inputs, the state of the rigid
//! body and the motors, the outputs, and the FMI calls. The physics (state
//! vector, force summation, derivative) are in [`crate::dynamics`], the
//! rotor models in [`crate::rotor_models`].
//!
//! **Outputs and feedthrough.** Outputs are computed at the end of every
//! communication step (and at initialization) from the state and the inputs
//! held over that step; setting an input changes no output until the next
//! step. The plant therefore has no direct feedthrough (ModelStructure
//! `dependencies=""`), so a loop plant → autopilot → plant never forms an
//! algebraic loop.
//!
//! **Initialization.** At fmi2ExitInitializationMode the rigid body starts
//! from the parameters `x0 … r0` (Euler angles converted to the quaternion)
//! and each rotor starts at its commanded speed, clamped to
//! [0, `omega_max`]: with the default inputs the vehicle starts in trim.

use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};

use nalgebra::Vector3;

use super::contact::LandingGear;
pub use super::dynamics::Loads;
use super::dynamics::{self, Events, Fault, Inputs, Plant, PlantDerivative, PlantState, RotorMemo};
use super::frames::{cos_inclination, euler_from_quaternion, quaternion_from_euler};
use super::integrator::{internal_step, rk4_step, substeps};
use super::params::{VehicleParams, DESIGN_HOVER_OMEGA};
use super::rigid_body::RigidBodyState;
use super::rotor_models::{QuadraticRotor, RotorModel};
use super::surfaces::Surroundings;
use fmi_export::logging::ModelLog;
use fmi_export::parameter_file::{FileParameter, Reach};
use fmi_export::FmuModel;
use rotor_aero::bem::BladeElementRotor;
use rotor_aero::loadmap::{LoadMap, LoadMapFile, RotorRecord};

/// Largest air-relative speed the model accepts [m/s]: the aerodynamics are
/// incompressible, so the envelope ends well below Mach 1.
pub const MAX_SPEED: f64 = 250.0;
/// Most RK4 sub-steps one fmi2DoStep takes (about a second of computing
/// with the load-map rotors): a larger communication step is refused with a
/// message, so that no call can hang the host (1 s steps at the default
/// 1 ms `max_step` take 1,000).
pub const MAX_SUBSTEPS: usize = 1_000_000;
/// Largest body rate the model accepts [rad/s] (≈ 30 rev/s: far past any
/// manoeuvre; beyond it the state is taken as diverged).
pub const MAX_RATE: f64 = 200.0;

/// Which rotor model computes the loads (`rotor_model`, docs/ARCHITECTURE.md §2.3).
/// Each code selects one [`RotorModel`] implementation in
/// [`Quadrotor::with_plant`]; a new model is a new type implementing the
/// trait and a new code here.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum RotorModelKind {
    /// 1: T = k_T Ω², Q = k_Q Ω² (paper eq. 11).
    Quadratic = 1,
    /// 2: trilinear interpolation in the embedded load map (default).
    LoadMap = 2,
    /// 3: the blade-element model solved at every evaluation (slow; the
    /// paper's "comprehensive" model, for validating the maps in the loop).
    BladeElement = 3,
}

impl RotorModelKind {
    /// From the Integer parameter, or why not.
    pub fn from_code(code: i32) -> Result<Self, String> {
        match code {
            1 => Ok(RotorModelKind::Quadratic),
            2 => Ok(RotorModelKind::LoadMap),
            3 => Ok(RotorModelKind::BladeElement),
            _ => Err(format!(
                "rotor_model = {code} is not a rotor model (1 quadratic, 2 load map, 3 blade element)"
            )),
        }
    }

    /// Does this model need the load-map file?
    pub(crate) fn needs_map(self) -> bool {
        self != RotorModelKind::Quadratic
    }
}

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
/// ([`Quadrotor::initialize`]), where a fault in them is reported.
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

/// Initial conditions (parameters `x0 … r0`).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct InitialConditions {
    /// Position NED \[m\].
    pub position: [f64; 3],
    /// Velocity in body axes [m/s].
    pub velocity: [f64; 3],
    /// Roll, pitch, yaw \[rad\].
    pub euler: [f64; 3],
    /// Body rates [rad/s].
    pub rates: [f64; 3],
}

/// What the plant reports, computed at the end of each step.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct Outputs {
    /// Roll φ, pitch θ, yaw ψ \[rad\], ψ in (−π, π].
    pub euler: [f64; 3],
    /// Velocity in NED [m/s].
    pub velocity_ned: [f64; 3],
    /// Thrust of each rotor \[N\].
    pub thrust: [f64; 4],
    /// Shaft torque of each rotor [N·m].
    pub torque: [f64; 4],
    /// Specific force (what an accelerometer reads) in body axes [m/s²].
    pub specific_force: [f64; 3],
    /// Inclination γ of the body z axis from the vertical \[rad\].
    pub inclination: f64,
    /// Total normal force of the ground on the landing gear \[N\]
    /// (docs/ARCHITECTURE.md §2.7; 0 in the air or with the gear off).
    #[serde(default)]
    pub contact_force: f64,
}

/// The quadrotor plant.
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
pub struct Quadrotor {
    /// Physical parameters.
    pub params: VehicleParams,
    /// Rotor model in use.
    pub rotor_model: RotorModelKind,
    /// Use all six rotor loads (true) or the paper's four (false).
    pub six_component_loads: bool,
    /// Load-map file name, relative to the FMU's resources.
    pub loadmap_file: String,
    /// Largest internal integration step \[s\].
    pub max_step: f64,
    /// Initial conditions.
    pub initial: InitialConditions,
    /// Ground, table and ceiling near the rotors (docs/ARCHITECTURE.md §2.6).
    #[serde(default)]
    pub surroundings: Surroundings,
    /// The landing gear's ground contact (docs/ARCHITECTURE.md §2.7).
    #[serde(default)]
    pub gear: LandingGear,
    /// Commanded rotor speeds [rad/s].
    pub omega_cmd: [f64; 4],
    /// Wind velocity in NED (where the air moves to) [m/s].
    pub wind_ned: [f64; 3],
    /// Rigid-body state.
    pub body: RigidBodyState,
    /// Rotor speeds [rad/s] (states for τ > 0, the clamped commands for an
    /// ideal motor; see [`crate::dynamics`]).
    pub omega: [f64; 4],
    /// Outputs of the last step.
    pub out: Outputs,
    /// The unpacked resources directory: the instance's, not its state's.
    #[serde(skip)]
    resources: Option<PathBuf>,
    /// The loaded map data: reloaded from `loadmap_file` on restore.
    #[serde(skip)]
    aero: Option<Arc<RotorAero>>,
    /// Has the envelope warning been logged (once per instance)? A latched
    /// warning: part of the FMU state.
    envelope_warned: bool,
    /// Has the surface-model clamp warning been logged (once per instance)?
    #[serde(default)]
    surface_warned: bool,
    /// The last rotor-load evaluation of `fmi2DoStep`, for the next step's
    /// first RK4 stage ([`RotorMemo`]): a cache, not state.
    #[serde(skip)]
    memo: RotorMemo,
    /// What the memoized evaluation was computed with; the memo is cleared
    /// when any of it differs at the next step.
    #[serde(skip)]
    memo_fingerprint: Option<MemoFingerprint>,
}

/// Everything besides its arguments that a rotor-load evaluation depends
/// on: the parameters, the surroundings, the load components and the rotor
/// model (the map's allocation: a map is immutable once read).
#[derive(Debug, Clone, PartialEq)]
struct MemoFingerprint {
    params: VehicleParams,
    surroundings: Surroundings,
    six_component_loads: bool,
    rotor_model: RotorModelKind,
    aero: Option<usize>,
}

impl MemoFingerprint {
    fn matches(&self, q: &Quadrotor) -> bool {
        self.params == q.params
            && self.surroundings == q.surroundings
            && self.six_component_loads == q.six_component_loads
            && self.rotor_model == q.rotor_model
            && self.aero == q.aero_address()
    }
}

impl Default for Quadrotor {
    fn default() -> Self {
        Quadrotor {
            params: VehicleParams::default(),
            rotor_model: RotorModelKind::LoadMap,
            six_component_loads: false,
            loadmap_file: rotor_aero::DEFAULT_LOADMAP_BINARY.to_owned(),
            max_step: 1e-3,
            initial: InitialConditions::default(),
            surroundings: Surroundings::default(),
            gear: LandingGear::default(),
            omega_cmd: [DESIGN_HOVER_OMEGA; 4],
            wind_ned: [0.0; 3],
            body: RigidBodyState::at_rest(),
            omega: [0.0; 4],
            out: Outputs::default(),
            resources: None,
            aero: None,
            envelope_warned: false,
            surface_warned: false,
            memo: RotorMemo::default(),
            memo_fingerprint: None,
        }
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

impl Quadrotor {
    /// The state vector of the derivative (rigid body and rotor speeds).
    pub fn state(&self) -> PlantState {
        PlantState {
            body: self.body,
            omega: self.omega,
        }
    }

    /// The inputs held over the step.
    pub fn inputs(&self) -> Inputs {
        Inputs {
            omega_cmd: self.omega_cmd,
            wind_ned: self.wind_ned,
        }
    }

    /// Run `f` with the derivative's parameters: the vehicle and the rotor
    /// model selected by `rotor_model` (docs/ARCHITECTURE.md §2.3).
    /// [`Fault::NoLoadMap`] when that model needs a map that is not loaded.
    pub fn with_plant<T>(&self, f: impl FnOnce(&Plant<'_>) -> Result<T, Fault>) -> Result<T, Fault> {
        self.with_plant_memo(None, f)
    }

    /// [`Quadrotor::with_plant`], with rotor loads memoized in `memo`.
    fn with_plant_memo<T>(
        &self,
        memo: Option<&RotorMemo>,
        f: impl FnOnce(&Plant<'_>) -> Result<T, Fault>,
    ) -> Result<T, Fault> {
        let quadratic;
        let rotor: &dyn RotorModel = match (self.rotor_model, self.aero.as_deref()) {
            (RotorModelKind::Quadratic, _) => {
                quadratic = QuadraticRotor::of(&self.params);
                &quadratic
            }
            (RotorModelKind::LoadMap, Some(a)) => &a.map,
            (RotorModelKind::BladeElement, Some(a)) => a.bem().map_err(Fault::BladeElement)?,
            (_, None) => return Err(Fault::NoLoadMap),
        };
        f(&Plant {
            params: &self.params,
            rotor,
            six_components: self.six_component_loads,
            surroundings: &self.surroundings,
            gear: &self.gear,
            memo,
        })
    }

    /// The address of the loaded map data, if any (for [`MemoFingerprint`]).
    fn aero_address(&self) -> Option<usize> {
        self.aero.as_ref().map(|a| Arc::as_ptr(a) as usize)
    }

    /// Keep the memo only if nothing it depends on besides its arguments
    /// changed since it was filled: public fields can be changed between
    /// steps by a Rust user, parameters in initialization mode.
    fn check_memo(&mut self) {
        if !self.memo_fingerprint.as_ref().is_some_and(|f| f.matches(self)) {
            self.memo.clear();
            self.memo_fingerprint = Some(MemoFingerprint {
                params: self.params.clone(),
                surroundings: self.surroundings.clone(),
                six_component_loads: self.six_component_loads,
                rotor_model: self.rotor_model,
                aero: self.aero_address(),
            });
        }
    }

    /// How many rotor-load evaluations `fmi2DoStep` took from its memo
    /// instead of computing them (for tests and benchmarks).
    pub fn rotor_memo_hits(&self) -> u64 {
        self.memo.hits()
    }

    /// Force summation (paper eqs. 1 and 3, [`dynamics::loads`]) at the
    /// rigid-body state `s` for given rotor speeds `omega` [rad/s] and their
    /// rates `omega_dot` [rad/s²], with the wind input.
    pub fn loads(&self, s: &RigidBodyState, omega: &[f64; 4], omega_dot: &[f64; 4]) -> Result<(Loads, Events), Fault> {
        self.with_plant(|p| dynamics::loads(p, s, omega, omega_dot, &self.wind_ned))
    }

    /// The derivative ([`dynamics::derivative`]) at `x` with the held inputs.
    pub fn derivative(&self, x: &PlantState) -> Result<(PlantDerivative, Events), Fault> {
        let u = self.inputs();
        self.with_plant(|p| dynamics::derivative(p, x, &u))
    }

    /// Integrate the state over `h` \[s\] without committing it: RK4 over
    /// equal sub-steps of at most [`internal_step`], the inputs held. Returns
    /// the state at the end and the events of every evaluation on the way
    /// (the first excursion).
    pub fn integrate(&self, h: f64) -> Result<(PlantState, Events), Fault> {
        self.integrate_memo(h, None)
    }

    /// [`Quadrotor::integrate`] with rotor loads memoized in `memo`.
    fn integrate_memo(&self, h: f64, memo: Option<&RotorMemo>) -> Result<(PlantState, Events), Fault> {
        let n = substeps(h, self.internal_step());
        let dt = h / n as f64;
        let u = self.inputs();
        self.with_plant_memo(memo, |p| {
            let mut events = Events::default();
            let mut x = self.state();
            for _ in 0..n {
                x = rk4_step(&x, dt, |s| {
                    let (d, e) = dynamics::derivative(p, s, &u)?;
                    events.merge(e);
                    Ok(d)
                })?;
            }
            Ok((x.with_ideal_motors(p.params, &u), events))
        })
    }

    /// The largest internal RK4 step \[s\]: [`internal_step`] of `max_step`
    /// and the motor lag, and with the landing gear on at most
    /// 1/[`LandingGear::rate_bound`] (docs/ARCHITECTURE.md §2.7).
    pub fn internal_step(&self) -> f64 {
        let step = internal_step(self.max_step, self.params.motor_time_constant);
        let p = &self.params;
        let i_min = p.inertia.iter().copied().fold(f64::INFINITY, f64::min);
        let rate = self.gear.rate_bound(p.mass, i_min, p.g);
        if rate > 0.0 {
            step.min(1.0 / rate)
        } else {
            step
        }
    }

    /// The outputs at the state `x` with the held inputs, and the events of
    /// their evaluation.
    pub fn outputs(&self, x: &PlantState) -> Result<(Outputs, Events), Fault> {
        self.outputs_memo(x, None)
    }

    /// [`Quadrotor::outputs`] with rotor loads memoized in `memo`.
    fn outputs_memo(&self, x: &PlantState, memo: Option<&RotorMemo>) -> Result<(Outputs, Events), Fault> {
        let u = self.inputs();
        let (omega, omega_dot) = dynamics::rotor_speeds(&self.params, x, &u);
        let (l, events) = self.with_plant_memo(memo, |p| {
            dynamics::loads(p, &x.body, &omega, &omega_dot, &self.wind_ned)
        })?;
        let q = x.body.unit_attitude();
        let (phi, theta, psi) = euler_from_quaternion(&q);
        let v_ned = q.transform_vector(&x.body.velocity);
        // An accelerometer senses every force but gravity: the contact too.
        let sensed = if self.gear.enabled {
            l.aerodynamic + l.contact.force
        } else {
            l.aerodynamic
        };
        let sf = sensed / self.params.mass;
        let out = Outputs {
            euler: [phi, theta, psi],
            velocity_ned: [v_ned.x, v_ned.y, v_ned.z],
            thrust: l.thrust,
            torque: l.torque,
            specific_force: [sf.x, sf.y, sf.z],
            inclination: cos_inclination(&q).clamp(-1.0, 1.0).acos(),
            contact_force: l.contact.normal,
        };
        Ok((out, events))
    }

    /// Is the state inside the model's envelope? The message says what left it.
    fn check_envelope(&self, x: &PlantState, t: f64) -> Result<(), String> {
        if !x.is_finite() {
            return Err(format!(
                "the state became non-finite at t = {t} s (diverged); the step was not taken"
            ));
        }
        let speed = x.body.velocity.norm();
        if speed > MAX_SPEED {
            return Err(format!(
                "at t = {t} s the speed {speed:.1} m/s exceeds the model's envelope ({MAX_SPEED} m/s); the step was not taken"
            ));
        }
        let rate = x.body.rates.norm();
        if rate > MAX_RATE {
            return Err(format!(
                "at t = {t} s the body rate {rate:.1} rad/s exceeds the model's envelope ({MAX_RATE} rad/s); the step was not taken"
            ));
        }
        Ok(())
    }

    /// Has the envelope warning been given (it is given once per instance)?
    pub fn envelope_warned(&self) -> bool {
        self.envelope_warned
    }

    /// A plant that uses the given map data (for tests and tools that
    /// work without an FMU's resources directory).
    pub fn with_aero(aero: Arc<RotorAero>) -> Quadrotor {
        Quadrotor {
            loadmap_file: aero.file.clone(),
            aero: Some(aero),
            ..Default::default()
        }
    }

    /// The map data in use, if loaded.
    pub fn aero(&self) -> Option<&RotorAero> {
        self.aero.as_deref()
    }

    /// Make sure the map named by `loadmap_file` is loaded when the rotor
    /// model needs it.
    fn ensure_aero(&mut self) -> Result<(), String> {
        if !self.rotor_model.needs_map() || self.aero.as_ref().is_some_and(|a| a.file == self.loadmap_file) {
            return Ok(());
        }
        let Some(dir) = self.resources.clone() else {
            return Err(format!(
                "rotor_model = {} needs the load map '{}' from the FMU's resources, but the importer gave no resource location",
                self.rotor_model as i32, self.loadmap_file
            ));
        };
        self.aero = Some(Arc::new(RotorAero::read(&dir, &self.loadmap_file)?));
        Ok(())
    }

    /// The directory of the FMU's resources, if the importer gave one.
    pub fn resources(&self) -> Option<&Path> {
        self.resources.as_deref()
    }

    /// Set the initial state from the parameters (fmi2ExitInitializationMode).
    /// An envelope excursion at the initial state is not warned about here
    /// (the first step that sees it warns).
    pub fn initialize(&mut self) -> Result<(), String> {
        self.params.validate()?;
        self.surroundings.validate()?;
        self.surroundings
            .check_factors(&super::geometry::rotor_positions(self.params.arm_length))?;
        self.gear.validate()?;
        self.ensure_aero()?;
        if self.rotor_model == RotorModelKind::BladeElement {
            if let Some(a) = &self.aero {
                a.bem()?;
            }
        }
        if !(self.max_step > 0.0 && self.max_step.is_finite()) {
            return Err(format!("parameter max_step = {} must be positive", self.max_step));
        }
        let ic = &self.initial;
        let q = quaternion_from_euler(ic.euler[0], ic.euler[1], ic.euler[2]);
        let body = RigidBodyState {
            position: Vector3::from(ic.position),
            velocity: Vector3::from(ic.velocity),
            attitude: *q.quaternion(),
            rates: Vector3::from(ic.rates),
        };
        let u = self.inputs();
        let x = PlantState {
            body,
            omega: dynamics::rotor_targets(&self.params, &u),
        };
        let t0 = 0.0;
        self.check_envelope(&x, t0).map_err(|e| format!("initial state: {e}"))?;
        let (out, _) = self.outputs(&x).map_err(|e| format!("initial state: {e}"))?;
        self.body = x.body;
        self.omega = x.omega;
        self.out = out;
        Ok(())
    }
}

impl FmuModel for Quadrotor {
    const MODEL_IDENTIFIER: &'static str = "Quadrotor";
    const DESCRIPTION: &'static str = "6-DOF nonlinear quadrotor (x configuration, 15x4 in propellers) after Bibik et al., WUT: per-rotor inflow from body rates and wind, first-order motors, RK4";

    fn interface() -> &'static fmi_export::Interface<Self> {
        super::interface::interface()
    }

    /// With a resource location the default load map is read and
    /// validated here, so a missing or corrupt map makes fmi2Instantiate
    /// fail (NULL) with a message that names the file and the fault.
    fn instantiate(resources: Option<&Path>, _log: &mut dyn ModelLog) -> Result<Self, String> {
        let mut m = Quadrotor {
            resources: resources.map(Path::to_path_buf),
            ..Default::default()
        };
        if let Some(dir) = resources {
            m.aero = Some(Arc::new(RotorAero::read(dir, &m.loadmap_file)?));
        }
        Ok(m)
    }

    /// Every input and parameter within the ranges of the table (the same
    /// check a restored FMU state gets), then [`Quadrotor::initialize`].
    fn exit_initialization(&mut self, _start_time: f64, _log: &mut dyn ModelLog) -> Result<(), String> {
        Self::interface().table.check_values(self)?;
        self.initialize()
    }

    /// Integrate into temporaries ([`Quadrotor::integrate`]), check the
    /// envelope, compute the outputs at the end, and commit only if all
    /// succeeded; a rotor leaving the load map's envelope is warned about
    /// once per instance.
    fn do_step(&mut self, time: f64, h: f64, log: &mut dyn ModelLog) -> Result<(), String> {
        let step = self.internal_step();
        let n = (h / step).ceil();
        if n > MAX_SUBSTEPS as f64 {
            return Err(format!(
                "a communication step of {h} s needs {n:e} RK4 sub-steps of at most {step:e} s (max_step = {} s, motor_time_constant = {} s), more than the {MAX_SUBSTEPS} one fmi2DoStep may take; use a shorter communication step or a larger max_step",
                self.max_step, self.params.motor_time_constant
            ));
        }
        let refused = |t: f64, e: Fault| format!("at t = {t} s: {e}; the step was not taken");
        // The first RK4 stage is evaluated where the last step's outputs
        // were: its rotor loads come from the memo when nothing changed.
        self.check_memo();
        let memo = Some(&self.memo);
        let (x, mut events) = self.integrate_memo(h, memo).map_err(|e| refused(time, e))?;
        self.check_envelope(&x, time + h)?;
        let (out, e) = self.outputs_memo(&x, memo).map_err(|e| refused(time + h, e))?;
        events.merge(e);
        if let Some(ex) = events.excursion {
            if !self.envelope_warned {
                self.envelope_warned = true;
                let [(o0, o1), (p0, p1), (a0, a1)] = self.aero.as_ref().map_or([(0.0, 0.0); 3], |a| a.map.envelope());
                log.warning(&format!(
                    "at t = {time} s rotor {} left the load map's envelope (Ω = {:.1} rad/s in [{o0}, {o1}], V_ip = {:.2} m/s in [{p0}, {p1}], V_ax = {:.2} m/s in [{a0}, {a1}]); its loads are clamped to the envelope's edge (this warning is given once per instance)",
                    ex.rotor + 1,
                    ex.omega,
                    ex.v_inplane,
                    ex.v_axial
                ));
            }
        }
        if let Some(c) = events.surface_clamp {
            if !self.surface_warned {
                self.surface_warned = true;
                log.warning(&format!(
                    "at t = {time} s rotor {} is {:.3} m from the {} (below the surface models' validity range z/R >= {}); the distance {:.3} m is used instead (this warning is given once per instance)",
                    c.rotor + 1,
                    c.distance,
                    if c.ceiling { "ceiling" } else { "ground" },
                    crate::surfaces::MIN_Z_OVER_R,
                    c.limit
                ));
            }
        }
        self.body = x.body;
        self.omega = x.omega;
        self.out = out;
        Ok(())
    }

    /// Parameters, inputs, the rigid-body and rotor states, the outputs and
    /// the envelope-warning latch: every field but the resources directory
    /// and the loaded map data (`#[serde(skip)]`), which the restoring
    /// instance has and reloads when `loadmap_file` names another map.
    type State = Quadrotor;

    fn save_state(&self) -> Quadrotor {
        self.clone()
    }

    fn restore_state(&mut self, saved: Quadrotor) -> Result<(), String> {
        // a state buffer is input from outside, like fmi2SetString
        check_loadmap_file(&saved.loadmap_file).map_err(|e| format!("loadmap_file {e}"))?;
        let resources = self.resources.take();
        let aero = self.aero.take();
        *self = Quadrotor {
            resources,
            aero,
            ..saved
        };
        self.ensure_aero()
    }
}
