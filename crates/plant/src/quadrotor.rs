//! The quadrotor as an FMU model: parameters, inputs, the state of the rigid
//! body and the motors, the force summation, and the outputs.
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

use std::cell::{Cell, RefCell};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use nalgebra::Vector3;

use super::airframe::{fuselage_drag, gravity_body};
use super::frames::{cos_inclination, euler_from_quaternion, quaternion_from_euler};
use super::geometry::{rotor_positions, SPIN};
use super::inflow::rotor_inflow;
use super::integrator::{rk4_step, substeps};
use super::motor::{clamp_command, MotorTrajectory};
use super::params::{VehicleParams, DESIGN_HOVER_OMEGA};
use super::rigid_body::{derivative, RigidBodyDerivative, RigidBodyState};
use super::rotor::{quadratic_loads, RotorLoads, ToBody};
use fmi_export::fmu_state::{StateReader, StateWriter};
use fmi_export::logging::ModelLog;
use fmi_export::FmuModel;
use rotor_aero::bem::{BladeElementRotor, RotorCondition};
use rotor_aero::loadmap::{LoadMap, LoadMapFile};

/// Largest air-relative speed the model accepts [m/s]: the aerodynamics are
/// incompressible, so the envelope ends well below Mach 1.
pub const MAX_SPEED: f64 = 250.0;
/// Largest body rate the model accepts [rad/s] (≈ 30 rev/s: far past any
/// manoeuvre; beyond it the state is taken as diverged).
pub const MAX_RATE: f64 = 200.0;

/// Which rotor model computes the loads (`rotor_model`, docs/ARCHITECTURE.md §2).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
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
    pub fn needs_map(self) -> bool {
        self != RotorModelKind::Quadratic
    }
}

/// The aerodynamic data of the map-based rotor models: the validated load
/// map and the blade-element model it was computed from (rebuilt from the
/// map file's own metadata, so `rotor_model` 2 and 3 are the same model).
#[derive(Debug)]
pub struct RotorAero {
    /// The map.
    pub map: LoadMap,
    /// The blade-element model of the map.
    pub bem: BladeElementRotor,
    /// The file name (relative to the resources) it was read from.
    pub file: String,
}

impl RotorAero {
    /// From a parsed map file; `file` names it.
    pub fn from_file(data: LoadMapFile, file: &str) -> Result<RotorAero, String> {
        let bem = data.rotor().map_err(|e| format!("load map {file}: {e}"))?;
        Ok(RotorAero {
            map: LoadMap::from_file(data, file)?,
            bem,
            file: file.to_owned(),
        })
    }

    /// The default map (`rotor_aero::DEFAULT_LOADMAP_FILE`) generated
    /// in-process from the blade-element model (about 9 s; deterministic:
    /// the same bits as the map `cargo xtask package` ships). For tests and
    /// tools that work without an FMU's resources.
    pub fn generate_default() -> Result<RotorAero, String> {
        RotorAero::from_file(
            rotor_aero::default_loadmap(&|_, _| {})?,
            rotor_aero::DEFAULT_LOADMAP_FILE,
        )
    }

    /// Read `file` from the resources directory `resources`.
    pub fn read(resources: &Path, file: &str) -> Result<RotorAero, String> {
        let path = resources.join(file);
        let (_, data) = LoadMap::read(&path)?;
        RotorAero::from_file(data, &path.display().to_string()).map(|mut a| {
            a.file = file.to_owned();
            a
        })
    }
}

/// Where a rotor first left the load map's envelope: rotor, Ω, V_ip, V_ax.
type Excursion = Option<(usize, f64, f64, f64)>;

/// Initial conditions (parameters `x0 … r0`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InitialConditions {
    /// Position NED [m].
    pub position: [f64; 3],
    /// Velocity in body axes [m/s].
    pub velocity: [f64; 3],
    /// Roll, pitch, yaw [rad].
    pub euler: [f64; 3],
    /// Body rates [rad/s].
    pub rates: [f64; 3],
}

/// What the plant reports, computed at the end of each step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    /// Roll φ, pitch θ, yaw ψ [rad], ψ in (−π, π].
    pub euler: [f64; 3],
    /// Velocity in NED [m/s].
    pub velocity_ned: [f64; 3],
    /// Thrust of each rotor [N].
    pub thrust: [f64; 4],
    /// Shaft torque of each rotor [N·m].
    pub torque: [f64; 4],
    /// Specific force (what an accelerometer reads) in body axes [m/s²].
    pub specific_force: [f64; 3],
    /// Inclination γ of the body z axis from the vertical [rad].
    pub inclination: f64,
}

/// Total loads on the vehicle at one instant.
#[derive(Debug, Clone, Copy)]
pub struct Loads {
    /// Total force in body axes, gravity included [N].
    pub force: Vector3<f64>,
    /// Total moment about the centre of mass in body axes [N·m].
    pub moment: Vector3<f64>,
    /// Gravity alone, body axes [N].
    pub weight: Vector3<f64>,
    /// Rotors and fuselage without gravity, body axes [N] (what an
    /// accelerometer senses, times the mass).
    pub aerodynamic: Vector3<f64>,
    /// Thrust per rotor [N].
    pub thrust: [f64; 4],
    /// Shaft torque per rotor [N·m].
    pub torque: [f64; 4],
}

/// The quadrotor plant.
#[derive(Debug, Clone)]
pub struct Quadrotor {
    /// Physical parameters.
    pub params: VehicleParams,
    /// Rotor model in use.
    pub rotor_model: RotorModelKind,
    /// Use all six rotor loads (true) or the paper's four (false).
    pub six_component_loads: bool,
    /// Load-map file name, relative to the FMU's resources.
    pub loadmap_file: String,
    /// Largest internal integration step [s].
    pub max_step: f64,
    /// Initial conditions.
    pub initial: InitialConditions,
    /// Commanded rotor speeds [rad/s].
    pub omega_cmd: [f64; 4],
    /// Wind velocity in NED (where the air moves to) [m/s].
    pub wind_ned: [f64; 3],
    /// Rigid-body state.
    pub body: RigidBodyState,
    /// Rotor speeds [rad/s].
    pub omega: [f64; 4],
    /// Outputs of the last step.
    pub out: Outputs,
    resources: Option<PathBuf>,
    aero: Option<Arc<RotorAero>>,
    /// First excursion outside the map's envelope since the last check.
    excursion: Cell<Excursion>,
    /// Has the envelope warning been logged (once per instance)?
    envelope_warned: bool,
    /// A blade-element solution that failed during the step.
    aero_fault: RefCell<Option<String>>,
}

impl Default for Quadrotor {
    fn default() -> Self {
        Quadrotor {
            params: VehicleParams::default(),
            rotor_model: RotorModelKind::LoadMap,
            six_component_loads: false,
            loadmap_file: "loadmap_15x4.json".to_owned(),
            max_step: 1e-3,
            initial: InitialConditions::default(),
            omega_cmd: [DESIGN_HOVER_OMEGA; 4],
            wind_ned: [0.0; 3],
            body: RigidBodyState::at_rest(),
            omega: [0.0; 4],
            out: Outputs::default(),
            resources: None,
            aero: None,
            excursion: Cell::new(None),
            envelope_warned: false,
            aero_fault: RefCell::new(None),
        }
    }
}

impl Quadrotor {
    /// Force summation (paper eqs. 1 and 3): rotors, fuselage drag, gravity,
    /// rotor gyroscopic moment −ω × h_r and spin-up reaction −J_r Σ Ω̇_i n_i.
    pub fn loads(&self, s: &RigidBodyState, omega: &[f64; 4], omega_dot: &[f64; 4]) -> Loads {
        let p = &self.params;
        let q = s.unit_attitude();
        let wind_b = q.inverse_transform_vector(&Vector3::from(self.wind_ned));
        let positions = rotor_positions(p.arm_length);
        let mut force = Vector3::zeros();
        let mut moment = Vector3::zeros();
        let mut thrust = [0.0; 4];
        let mut torque = [0.0; 4];
        let mut spin_momentum = 0.0; // Σ s_i Ω_i [rad/s]
        let mut spin_accel = 0.0; // Σ s_i Ω̇_i [rad/s²]
        for i in 0..4 {
            let inflow = rotor_inflow(&s.velocity, &s.rates, &positions[i], &wind_b);
            let rotor = match (self.rotor_model, &self.aero) {
                (RotorModelKind::Quadratic, _) => quadratic_loads(omega[i], p.k_thrust, p.k_torque),
                (RotorModelKind::LoadMap, Some(a)) => {
                    let (l, clamped) =
                        a.map
                            .lookup_with(omega[i], inflow.in_plane, inflow.axial, p.rho, self.six_component_loads);
                    if clamped && self.excursion.get().is_none() {
                        self.excursion.set(Some((i, omega[i], inflow.in_plane, inflow.axial)));
                    }
                    l
                }
                (RotorModelKind::BladeElement, Some(a)) => {
                    let c = RotorCondition {
                        omega: omega[i].max(0.0),
                        v_inplane: inflow.in_plane,
                        v_axial: inflow.axial,
                        rho: p.rho,
                    };
                    match a.bem.solve(&c) {
                        Ok(s) => s.loads,
                        Err(e) => {
                            self.aero_fault.borrow_mut().get_or_insert(e);
                            RotorLoads::default()
                        }
                    }
                }
                (_, None) => {
                    self.aero_fault
                        .borrow_mut()
                        .get_or_insert_with(|| "no load map is loaded".to_owned());
                    RotorLoads::default()
                }
            };
            let (f, m) = rotor.to_body(&inflow, SPIN[i], self.six_component_loads);
            force += f;
            moment += m + positions[i].cross(&f);
            thrust[i] = rotor.thrust;
            torque[i] = rotor.torque;
            spin_momentum += SPIN[i].sign() * omega[i];
            spin_accel += SPIN[i].sign() * omega_dot[i];
        }
        let h_r = Vector3::new(0.0, 0.0, p.rotor_inertia * spin_momentum);
        moment -= s.rates.cross(&h_r);
        moment.z -= p.rotor_inertia * spin_accel;
        let v_air = s.velocity - wind_b;
        force += fuselage_drag(&v_air, p.rho, &p.drag_area);
        let weight = gravity_body(&q, p.mass, p.g);
        let aerodynamic = force;
        force += weight;
        Loads {
            force,
            moment,
            weight,
            aerodynamic,
            thrust,
            torque,
        }
    }

    /// State derivative for given rotor speeds and accelerations.
    pub fn derivative(&self, s: &RigidBodyState, omega: &[f64; 4], omega_dot: &[f64; 4]) -> RigidBodyDerivative {
        let l = self.loads(s, omega, omega_dot);
        derivative(s, &l.force, &l.moment, self.params.mass, &self.params.inertia)
    }

    fn targets(&self) -> [f64; 4] {
        self.omega_cmd.map(|c| clamp_command(c, self.params.omega_max))
    }

    /// Integrate the state over `h` [s] without committing it.
    pub fn integrate(&self, h: f64) -> (RigidBodyState, [f64; 4]) {
        let n = substeps(h, self.max_step);
        let dt = h / n as f64;
        let target = self.targets();
        let mut body = self.body;
        let mut omega = self.omega;
        for _ in 0..n {
            let motor = MotorTrajectory::new(omega, target, self.params.motor_time_constant);
            let decay_half = motor.decay(0.5 * dt);
            let decay_full = motor.decay(dt);
            body = rk4_step(&body, dt, |s, t| {
                let decay = if t == 0.0 {
                    1.0
                } else if t < dt {
                    decay_half
                } else {
                    decay_full
                };
                let (om, om_dot) = motor.at(decay);
                self.derivative(s, &om, &om_dot)
            });
            omega = motor.at(decay_full).0;
        }
        (body, omega)
    }

    /// Recompute the outputs from the state and the held inputs.
    pub fn update_outputs(&mut self) {
        let q = self.body.unit_attitude();
        let omega_dot = if self.params.motor_time_constant > 0.0 {
            let t = self.targets();
            std::array::from_fn(|i| (t[i] - self.omega[i]) / self.params.motor_time_constant)
        } else {
            [0.0; 4]
        };
        let l = self.loads(&self.body, &self.omega, &omega_dot);
        let (phi, theta, psi) = euler_from_quaternion(&q);
        let v_ned = q.transform_vector(&self.body.velocity);
        let sf = l.aerodynamic / self.params.mass;
        self.out = Outputs {
            euler: [phi, theta, psi],
            velocity_ned: [v_ned.x, v_ned.y, v_ned.z],
            thrust: l.thrust,
            torque: l.torque,
            specific_force: [sf.x, sf.y, sf.z],
            inclination: cos_inclination(&q).clamp(-1.0, 1.0).acos(),
        };
    }

    /// Is the state inside the model's envelope? The message says what left it.
    fn check_envelope(&self, body: &RigidBodyState, omega: &[f64; 4], t: f64) -> Result<(), String> {
        if !body.is_finite() || omega.iter().any(|o| !o.is_finite()) {
            return Err(format!(
                "the state became non-finite at t = {t} s (diverged); the step was not taken"
            ));
        }
        let speed = body.velocity.norm();
        if speed > MAX_SPEED {
            return Err(format!(
                "at t = {t} s the speed {speed:.1} m/s exceeds the model's envelope ({MAX_SPEED} m/s); the step was not taken"
            ));
        }
        let rate = body.rates.norm();
        if rate > MAX_RATE {
            return Err(format!(
                "at t = {t} s the body rate {rate:.1} rad/s exceeds the model's envelope ({MAX_RATE} rad/s); the step was not taken"
            ));
        }
        Ok(())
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
    pub fn initialize(&mut self) -> Result<(), String> {
        self.params.validate()?;
        self.ensure_aero()?;
        if !(self.max_step > 0.0 && self.max_step.is_finite()) {
            return Err(format!("parameter max_step = {} must be positive", self.max_step));
        }
        let ic = &self.initial;
        let q = quaternion_from_euler(ic.euler[0], ic.euler[1], ic.euler[2]);
        self.body = RigidBodyState {
            position: Vector3::from(ic.position),
            velocity: Vector3::from(ic.velocity),
            attitude: *q.quaternion(),
            rates: Vector3::from(ic.rates),
        };
        self.omega = self.targets();
        let t0 = 0.0;
        self.check_envelope(&self.body.clone(), &self.omega.clone(), t0)
            .map_err(|e| format!("initial state: {e}"))?;
        self.update_outputs();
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

    fn exit_initialization(&mut self, _log: &mut dyn ModelLog) -> Result<(), String> {
        self.initialize()?;
        self.excursion.set(None);
        Ok(())
    }

    fn do_step(&mut self, time: f64, h: f64, log: &mut dyn ModelLog) -> Result<(), String> {
        let (body, omega) = self.integrate(h);
        if let Some(e) = self.aero_fault.borrow_mut().take() {
            return Err(format!("at t = {time} s: {e}; the step was not taken"));
        }
        self.check_envelope(&body, &omega, time + h)?;
        if let Some((i, o, vip, vax)) = self.excursion.take() {
            if !self.envelope_warned {
                self.envelope_warned = true;
                let [(o0, o1), (p0, p1), (a0, a1)] = self.aero.as_ref().map_or([(0.0, 0.0); 3], |a| a.map.envelope());
                log.warning(&format!(
                    "at t = {time} s rotor {} left the load map's envelope (Ω = {o:.1} rad/s in [{o0}, {o1}], V_ip = {vip:.2} m/s in [{p0}, {p1}], V_ax = {vax:.2} m/s in [{a0}, {a1}]); its loads are clamped to the envelope's edge (this warning is given once per instance)",
                    i + 1
                ));
            }
        }
        self.body = body;
        self.omega = omega;
        self.update_outputs();
        Ok(())
    }

    fn write_state(&self, w: &mut StateWriter) {
        let p = &self.params;
        w.f64(p.mass);
        w.f64s(&p.inertia);
        w.f64(p.arm_length);
        w.f64(p.rotor_inertia);
        w.f64(p.motor_time_constant);
        w.f64(p.omega_max);
        w.f64(p.rho);
        w.f64(p.g);
        w.f64s(&p.drag_area);
        w.f64(p.k_thrust);
        w.f64(p.k_torque);
        w.i32(self.rotor_model as i32);
        w.bool(self.six_component_loads);
        w.str(&self.loadmap_file);
        w.f64(self.max_step);
        let ic = &self.initial;
        for a in [&ic.position, &ic.velocity, &ic.euler, &ic.rates] {
            w.f64s(a);
        }
        w.f64s(&self.omega_cmd);
        w.f64s(&self.wind_ned);
        let b = &self.body;
        w.f64s(b.position.as_slice());
        w.f64s(b.velocity.as_slice());
        w.f64s(b.attitude.coords.as_slice());
        w.f64s(b.rates.as_slice());
        w.f64s(&self.omega);
        let o = &self.out;
        w.f64s(&o.euler);
        w.f64s(&o.velocity_ned);
        w.f64s(&o.thrust);
        w.f64s(&o.torque);
        w.f64s(&o.specific_force);
        w.f64(o.inclination);
    }

    fn read_state(&mut self, r: &mut StateReader) -> Result<(), String> {
        let p = &mut self.params;
        p.mass = r.f64()?;
        r.f64s_into(&mut p.inertia)?;
        p.arm_length = r.f64()?;
        p.rotor_inertia = r.f64()?;
        p.motor_time_constant = r.f64()?;
        p.omega_max = r.f64()?;
        p.rho = r.f64()?;
        p.g = r.f64()?;
        r.f64s_into(&mut p.drag_area)?;
        p.k_thrust = r.f64()?;
        p.k_torque = r.f64()?;
        self.rotor_model = RotorModelKind::from_code(r.i32()?)?;
        self.six_component_loads = r.bool()?;
        self.loadmap_file = r.string()?;
        self.ensure_aero()?;
        self.max_step = r.f64()?;
        let ic = &mut self.initial;
        for a in [&mut ic.position, &mut ic.velocity, &mut ic.euler, &mut ic.rates] {
            r.f64s_into(a)?;
        }
        r.f64s_into(&mut self.omega_cmd)?;
        r.f64s_into(&mut self.wind_ned)?;
        let b = &mut self.body;
        r.f64s_into(b.position.as_mut_slice())?;
        r.f64s_into(b.velocity.as_mut_slice())?;
        r.f64s_into(b.attitude.coords.as_mut_slice())?;
        r.f64s_into(b.rates.as_mut_slice())?;
        r.f64s_into(&mut self.omega)?;
        let o = &mut self.out;
        r.f64s_into(&mut o.euler)?;
        r.f64s_into(&mut o.velocity_ned)?;
        r.f64s_into(&mut o.thrust)?;
        r.f64s_into(&mut o.torque)?;
        r.f64s_into(&mut o.specific_force)?;
        o.inclination = r.f64()?;
        Ok(())
    }
}
