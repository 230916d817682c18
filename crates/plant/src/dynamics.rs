//! The plant as an ordinary differential equation ẋ = f(p, x, u)
//! (docs/ARCHITECTURE.md §2.1, §2.4, §8 step 6): its state vector, inputs,
//! parameters, and the derivative built from the force summation of paper
//! eqs. 1–4.
//!
//! **State** ([`PlantState`], 17 numbers and the powertrain's 7): the rigid
//! body (NED position \[m\], body-axis velocity [m/s], body→NED attitude
//! quaternion, body rates [rad/s]), the four rotor speeds Ω_i [rad/s] and
//! the powertrain's states ([`PowertrainState`]: the speed controllers'
//! integrals, the state of charge, the battery's RC voltage, the energy
//! drawn; carried with a zero derivative when `powertrain` is off).
//!
//! **Motor states.** For τ = `motor_time_constant` > 0 each rotor speed is a
//! state with the first-order lag Ω̇_i = (clamp(cmd_i) − Ω_i)/τ, integrated
//! with the rigid body (one derivative for a Co-Simulation RK4 and a Model
//! Exchange solver alike). For τ = 0 (ideal motor) the speed is algebraic,
//! Ω_i = clamp(cmd_i): the derivative reads the commands, reports Ω̇_i = 0,
//! and the rotor-speed entries of the state are not integrated (the
//! integrator sets them to the clamped commands, see
//! [`PlantState::with_ideal_motors`]). The clamp is to [0, `omega_max`]
//! (√f_i · `omega_max` for a torque-constant factor f_i < 1, 0 for a
//! stopped motor: [`RotorFaults`]).
//!
//! **Powertrain** (`powertrain` on, docs/ARCHITECTURE.md §2.8): the rotor
//! speeds are driven by the torque balance J Ω̇_i = Q_m,i − Q_aero,i of the
//! motors behind their speed controllers and the battery
//! ([`crate::powertrain`]), evaluated after the rotor loads, whose shaft
//! torques Q_aero,i it needs.
//!
//! **Result.** [`derivative`] is a pure function. What makes the loads
//! impossible to compute (a failed blade-element solution, a map-based model
//! without its map) is an `Err` ([`Fault`]); what is only worth a warning
//! (a rotor outside the load map's envelope, its loads clamped to the edge)
//! comes back by value in [`Events`].

use std::fmt;

use nalgebra::{Quaternion, Vector3};

use super::airframe::{fuselage_drag, gravity_body};
use super::contact::{ContactLoads, LandingGear};
use super::motor::{clamp_command, lag_rates};
use super::params::VehicleParams;
use super::powertrain::{Electrical, Operating, PowertrainDerivative, PowertrainParams, PowertrainState, RotorFaults};
use super::rigid_body::{self, RigidBodyDerivative, RigidBodyState};
use super::rotor_loads::{rotor_loads_body, RotorMemo, RotorTotals, Rotors};
use super::surfaces::SurfaceClamp;

/// The integrated state: rigid body and rotor speeds.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PlantState {
    /// Rigid-body state (position, velocity, attitude, rates).
    pub body: RigidBodyState,
    /// Rotor speeds Ω_1…Ω_4 [rad/s] (algebraic for an ideal motor, τ = 0).
    pub omega: [f64; 4],
    /// The powertrain's states (unused with `powertrain` off).
    pub power: PowertrainState,
}

/// Time derivative of [`PlantState`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantDerivative {
    /// Of the rigid body (eqs. 1–2).
    pub body: RigidBodyDerivative,
    /// Ω̇_1…Ω̇_4 [rad/s²] (0 for an ideal motor).
    pub omega: [f64; 4],
    /// Of the powertrain's states (0 with it off).
    pub power: PowertrainDerivative,
}

/// The inputs, held over a communication step.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Inputs {
    /// Commanded rotor speeds [rad/s] (clamped to [0, `omega_max`] here).
    pub omega_cmd: [f64; 4],
    /// Wind velocity in NED (where the air moves to) [m/s].
    pub wind_ned: [f64; 3],
    /// The rotors' faults (none by default).
    pub faults: RotorFaults,
}

/// The parameters of the derivative: the vehicle, its rotors (the
/// rotor-load inputs with the rotor model made from them) and its landing
/// gear.
#[derive(Clone, Copy)]
pub struct Plant<'a> {
    /// Mass, inertia, motors, gravity, fuselage drag.
    pub vehicle: &'a VehicleParams,
    /// What the rotor loads read (docs/ARCHITECTURE.md §2.2–2.3, §2.6): the
    /// air density and the surfaces are read from here by the fuselage drag
    /// and the gear as well.
    pub rotors: Rotors<'a>,
    /// The landing gear's ground contact (§2.7; off by default).
    pub gear: &'a LandingGear,
    /// The motors, speed controllers and battery (§2.8; off by default).
    pub powertrain: &'a PowertrainParams,
    /// The last rotor-load evaluation, reused when called again with the
    /// same arguments; `None` computes every time.
    pub(crate) memo: Option<&'a RotorMemo>,
}

/// A rotor outside the load map's envelope: its loads were clamped to the
/// envelope's edge.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Excursion {
    /// Rotor index, 0-based (rotor 1 is 0).
    pub rotor: usize,
    /// Its speed Ω [rad/s].
    pub omega: f64,
    /// Its in-plane inflow V_ip [m/s].
    pub v_inplane: f64,
    /// Its axial inflow V_ax [m/s].
    pub v_axial: f64,
}

/// What an evaluation noticed without failing.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Events {
    /// The first envelope excursion, if any.
    pub excursion: Option<Excursion>,
    /// The first rotor closer to a surface than the surface models'
    /// validity range (its distance clamped, docs/ARCHITECTURE.md §2.6).
    pub surface_clamp: Option<SurfaceClamp>,
}

impl Events {
    /// Fold in the events of a later evaluation (the first excursion stays).
    pub(crate) fn merge(&mut self, later: Events) {
        if self.excursion.is_none() {
            self.excursion = later.excursion;
        }
        if self.surface_clamp.is_none() {
            self.surface_clamp = later.surface_clamp;
        }
    }
}

/// Why the derivative could not be computed.
#[derive(Debug, Clone, PartialEq)]
pub enum Fault {
    /// A rotor model returned an error for rotor `rotor` (0-based).
    Rotor {
        /// Rotor index, 0-based.
        rotor: usize,
        /// The model's message.
        message: String,
    },
    /// The rotor model needs a load map and none is loaded.
    NoLoadMap,
    /// The blade-element model cannot be built from the load map's records
    /// (the message names the file and the fault).
    BladeElement(String),
}

impl fmt::Display for Fault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Fault::Rotor { rotor, message } => write!(f, "rotor {}: {message}", rotor + 1),
            Fault::NoLoadMap => f.write_str("no load map is loaded"),
            Fault::BladeElement(message) => write!(f, "the blade-element model cannot be built: {message}"),
        }
    }
}

impl std::error::Error for Fault {}

/// Total loads on the vehicle at one instant (eq. 1's right-hand side).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loads {
    /// Total force in body axes, gravity included \[N\].
    pub force: Vector3<f64>,
    /// Total moment about the centre of mass in body axes [N·m].
    pub moment: Vector3<f64>,
    /// Gravity alone, body axes \[N\].
    pub weight: Vector3<f64>,
    /// Rotors and fuselage without gravity, body axes \[N\] (what an
    /// accelerometer senses, times the mass).
    pub aerodynamic: Vector3<f64>,
    /// Thrust per rotor \[N\].
    pub thrust: [f64; 4],
    /// Shaft torque per rotor [N·m].
    pub torque: [f64; 4],
    /// The landing gear's contact loads (zero when it is off or in the air).
    pub contact: ContactLoads,
}

impl PlantState {
    /// `self + d·h` (an RK4 stage).
    #[inline]
    pub fn advanced(&self, d: &PlantDerivative, h: f64) -> Self {
        PlantState {
            body: self.body.advanced(&d.body, h),
            omega: std::array::from_fn(|i| self.omega[i] + d.omega[i] * h),
            power: self.power.advanced(&d.power, h),
        }
    }

    /// Are all components finite?
    pub fn is_finite(&self) -> bool {
        self.body.is_finite() && self.omega.iter().all(|o| o.is_finite()) && self.power.is_finite()
    }

    /// The same state with a unit attitude quaternion (after an RK4 step).
    pub fn normalized(mut self) -> Self {
        let n = self.body.attitude.norm();
        self.body.attitude = Quaternion::from(self.body.attitude.coords / n);
        self
    }

    /// The same state with the algebraic rotor speeds of an ideal motor
    /// (τ = 0: Ω_i = clamp(cmd_i), with the faults); unchanged for τ > 0.
    pub fn with_ideal_motors(mut self, params: &VehicleParams, u: &Inputs) -> Self {
        if params.motor_time_constant == 0.0 {
            self.omega = lag_targets(params, u);
        }
        self
    }
}

impl PlantDerivative {
    /// Weighted sum of the four RK4 slopes: (k1 + 2 k2 + 2 k3 + k4) / 6.
    pub fn rk4_combination(k: &[PlantDerivative; 4]) -> Self {
        PlantDerivative {
            body: RigidBodyDerivative::rk4_combination(&k.map(|d| d.body)),
            omega: std::array::from_fn(|i| {
                (k[0].omega[i] + (k[1].omega[i] + k[2].omega[i]) * 2.0 + k[3].omega[i]) / 6.0
            }),
            power: PowertrainDerivative::rk4_combination(k.each_ref().map(|d| &d.power)),
        }
    }
}

/// The clamped commands clamp(cmd_i) ∈ [0, `omega_max`] [rad/s].
pub fn rotor_targets(params: &VehicleParams, u: &Inputs) -> [f64; 4] {
    u.omega_cmd.map(|c| clamp_command(c, params.omega_max))
}

/// The lag model's targets: [`rotor_targets`] with the faults, 0 for a
/// stopped motor and at most √f_i · `omega_max` for a torque-constant
/// factor f_i < 1 ([`RotorFaults`]; without faults exactly the clamped
/// commands).
#[inline]
fn lag_targets(params: &VehicleParams, u: &Inputs) -> [f64; 4] {
    let f = &u.faults;
    if f.motors_healthy() {
        return rotor_targets(params, u);
    }
    std::array::from_fn(|i| {
        if f.stopped(i) {
            0.0
        } else if f.kt_factor[i] < 1.0 {
            clamp_command(u.omega_cmd[i], params.omega_max * f.kt_factor[i].max(0.0).sqrt())
        } else {
            clamp_command(u.omega_cmd[i], params.omega_max)
        }
    })
}

/// The rotor speeds Ω [rad/s] the loads see and their rates Ω̇ [rad/s²] of
/// the lag model (`powertrain` off): the state and the motor lag for
/// τ > 0, the clamped commands and 0 for an ideal motor (τ = 0); with the
/// faults of the inputs.
pub fn rotor_speeds(params: &VehicleParams, x: &PlantState, u: &Inputs) -> ([f64; 4], [f64; 4]) {
    let target = lag_targets(params, u);
    let tau = params.motor_time_constant;
    if tau == 0.0 {
        (target, [0.0; 4])
    } else {
        (x.omega, lag_rates(&x.omega, &target, tau))
    }
}

/// One evaluation of the plant at a state: the loads, the rotor
/// accelerations, the powertrain's rates and electrical operating point
/// (`None` with it off) and the events.
pub(crate) struct Evaluation {
    pub(crate) loads: Loads,
    pub(crate) omega_dot: [f64; 4],
    pub(crate) power: Option<(PowertrainDerivative, Electrical)>,
    pub(crate) events: Events,
}

/// Evaluate the plant at `x` with inputs `u`: with the lag model, the
/// rotor speeds and rates of [`rotor_speeds`] and the force summation
/// ([`loads`]); with the powertrain, the rotor loads at the state's speeds,
/// then the powertrain's torque balance with their shaft torques, then the
/// rest of the force summation with the accelerations it gives.
pub(crate) fn evaluate(p: &Plant<'_>, x: &PlantState, u: &Inputs) -> Result<Evaluation, Fault> {
    if !p.powertrain.enabled {
        let (omega, omega_dot) = rotor_speeds(p.vehicle, x, u);
        let (loads, events) = loads(p, &x.body, &omega, &omega_dot, u)?;
        return Ok(Evaluation {
            loads,
            omega_dot,
            power: None,
            events,
        });
    }
    powered(p, x, u)
}

/// [`evaluate`] with the powertrain on (inlined: [`derivative`] drops its
/// electrical outputs, which the compiler then need not store).
#[inline(always)]
fn powered(p: &Plant<'_>, x: &PlantState, u: &Inputs) -> Result<Evaluation, Fault> {
    let v = p.vehicle;
    let omega = x.omega;
    let target = rotor_targets(v, u);
    let s = &x.body;
    let q = s.unit_attitude();
    let wind_b = q.inverse_transform_vector(&Vector3::from(u.wind_ned));
    let (rotors, events) = rotor_totals(p, s, &omega, &wind_b, &u.faults)?;
    let operating = Operating {
        state: &x.power,
        omega: &omega,
        target: &target,
        load: &rotors.torque,
        faults: &u.faults,
    };
    let (omega_dot, d, e) = p.powertrain.rates(v.rotor_inertia, v.motor_time_constant, &operating);
    let loads = assemble(p, s, &q, &wind_b, rotors, &omega, &omega_dot);
    Ok(Evaluation {
        loads,
        omega_dot,
        power: Some((d, e)),
        events,
    })
}

/// ẋ = f(p, x, u): the derivative of the plant's state for parameters `p`,
/// state `x` and inputs `u` (eqs. 1–4 and the motor lag, or the
/// powertrain), with the events of the evaluation; `Err` when the rotor
/// model fails.
pub fn derivative(p: &Plant<'_>, x: &PlantState, u: &Inputs) -> Result<(PlantDerivative, Events), Fault> {
    let vehicle = p.vehicle;
    if p.powertrain.enabled {
        let e = powered(p, x, u)?;
        let l = &e.loads;
        let body = rigid_body::derivative(&x.body, &l.force, &l.moment, vehicle.mass, &vehicle.inertia);
        let power = e.power.map(|(d, _)| d).unwrap_or_default();
        let d = PlantDerivative {
            body,
            omega: e.omega_dot,
            power,
        };
        return Ok((d, e.events));
    }
    let (omega, omega_dot) = rotor_speeds(vehicle, x, u);
    let (l, events) = loads(p, &x.body, &omega, &omega_dot, u)?;
    let body = rigid_body::derivative(&x.body, &l.force, &l.moment, vehicle.mass, &vehicle.inertia);
    let d = PlantDerivative {
        body,
        omega: omega_dot,
        power: PowertrainDerivative::default(),
    };
    Ok((d, events))
}

/// The rotors' loads in the body frame ([`rotor_loads_body`], from the memo
/// when there is one), with the propellers of `faults`.
#[inline(always)]
fn rotor_totals(
    p: &Plant<'_>,
    s: &RigidBodyState,
    omega: &[f64; 4],
    wind_b: &Vector3<f64>,
    faults: &RotorFaults,
) -> Result<(RotorTotals, Events), Fault> {
    let present: [bool; 4] = std::array::from_fn(|i| faults.propeller_on(i));
    match p.memo {
        Some(memo) => memo.rotor_loads_body(&p.rotors, s, omega, wind_b, &present),
        None => rotor_loads_body(&p.rotors, s, omega, wind_b, &present),
    }
}

/// The force summation (eqs. 1 and 3) for the rigid-body state `s`, rotor
/// speeds `omega` [rad/s], their rates `omega_dot` [rad/s²] and the inputs
/// `u` (the wind [m/s] and the faults), in four steps: the rotor loads in
/// the body frame ([`rotor_loads_body`], eqs. 3–4; none from a rotor whose
/// propeller is off), their gyroscopic and spin-up reaction moments
/// ([`rotor_inertia_moment`], eq. 1), the fuselage drag on the
/// air-relative velocity v_b − Rᵀ·w ([`fuselage_drag`], eq. 1 f_AK) and the
/// weight ([`gravity_body`], eq. 1 f_GK); with the landing gear on, its
/// ground contact ([`LandingGear::loads`], §2.7).
pub fn loads(
    p: &Plant<'_>,
    s: &RigidBodyState,
    omega: &[f64; 4],
    omega_dot: &[f64; 4],
    u: &Inputs,
) -> Result<(Loads, Events), Fault> {
    let q = s.unit_attitude();
    let wind_b = q.inverse_transform_vector(&Vector3::from(u.wind_ned));
    let (rotors, events) = rotor_totals(p, s, omega, &wind_b, &u.faults)?;
    Ok((assemble(p, s, &q, &wind_b, rotors, omega, omega_dot), events))
}

/// The force summation after the rotor loads `rotors` (see [`loads`]).
#[inline(always)]
fn assemble(
    p: &Plant<'_>,
    s: &RigidBodyState,
    q: &nalgebra::UnitQuaternion<f64>,
    wind_b: &Vector3<f64>,
    rotors: RotorTotals,
    omega: &[f64; 4],
    omega_dot: &[f64; 4],
) -> Loads {
    let vehicle = p.vehicle;
    let moment = rotors.moment
        + rotor_inertia_moment(
            &s.rates,
            omega,
            omega_dot,
            vehicle.rotor_inertia,
            &p.rotors.geometry.spin_signs(),
        );
    let rho = p.rotors.inputs.rho;
    let aerodynamic = rotors.force + fuselage_drag(&(s.velocity - wind_b), rho, &vehicle.drag_area);
    let weight = gravity_body(q, vehicle.mass, vehicle.g);
    let mut l = Loads {
        force: aerodynamic + weight,
        moment,
        weight,
        aerodynamic,
        thrust: rotors.thrust,
        torque: rotors.torque,
        contact: ContactLoads::default(),
    };
    if p.gear.enabled {
        l.contact = p.gear.loads(&p.rotors.inputs.surroundings, s, q);
        l.force += l.contact.force;
        l.moment += l.contact.moment;
    }
    l
}

/// Moment of the rotors' spin inertia on the body [N·m] (part of eq. 1's
/// inertial load, docs/ARCHITECTURE.md §2.1): the gyroscopic moment −ω_b × h_r
/// of the spin momentum h_r = J_r (Σ s_i Ω_i) z_body, and the reaction of
/// their spin-up −J_r (Σ s_i Ω̇_i) z_body, for body rates `rates` [rad/s],
/// rotor speeds `omega` [rad/s], their rates `omega_dot` [rad/s²], the
/// spin inertia `j_r` of one rotor [kg·m²] and the rotors' spin signs
/// `spin` (s_i = +1 clockwise seen from above,
/// [`crate::RotorLoadInputs::geometry`]).
pub fn rotor_inertia_moment(
    rates: &Vector3<f64>,
    omega: &[f64; 4],
    omega_dot: &[f64; 4],
    j_r: f64,
    spin: &[f64; 4],
) -> Vector3<f64> {
    let mut spin_momentum = 0.0; // Σ s_i Ω_i [rad/s]
    let mut spin_accel = 0.0; // Σ s_i Ω̇_i [rad/s²]
    for i in 0..4 {
        spin_momentum += spin[i] * omega[i];
        spin_accel += spin[i] * omega_dot[i];
    }
    let h_r = Vector3::new(0.0, 0.0, j_r * spin_momentum);
    let mut m = -rates.cross(&h_r);
    m.z -= j_r * spin_accel;
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::inflow::RotorInflow;
    use crate::integrator::rk4_step;
    use crate::rotor_loads::RotorLoadInputs;
    use crate::rotor_models::{QuadraticRotor, RotorModel, RotorSample};

    /// A rotor model wrapping another with its thrust scaled by `factor`:
    /// the shape of a correction such as ground effect, one new type.
    struct ScaledThrust<M> {
        inner: M,
        factor: f64,
    }

    impl<M: RotorModel> RotorModel for ScaledThrust<M> {
        fn loads(&self, omega: f64, inflow: &RotorInflow, rho: f64, six: bool) -> Result<RotorSample, String> {
            let mut s = self.inner.loads(omega, inflow, rho, six)?;
            s.loads.thrust *= self.factor;
            Ok(s)
        }
    }

    /// A quadratic rotor with an envelope: speeds above `limit` are clamped
    /// to it and reported, as a load map does.
    struct Limited {
        inner: QuadraticRotor,
        limit: f64,
    }

    impl RotorModel for Limited {
        fn loads(&self, omega: f64, inflow: &RotorInflow, rho: f64, six: bool) -> Result<RotorSample, String> {
            let s = self.inner.loads(omega.min(self.limit), inflow, rho, six)?;
            Ok(RotorSample {
                clamped: omega > self.limit,
                ..s
            })
        }
    }

    /// The gyroscopic moment −ω_b × h_r and the spin-up reaction follow
    /// the spin signs: mirrored spins (every s_i negated) give the moment's
    /// negative, exactly (each term is a product with s_i = ±1).
    #[test]
    fn mirrored_spins_negate_the_rotor_inertia_moment() {
        let rates = Vector3::new(0.3, -0.2, 0.1);
        let (omega, omega_dot) = ([610.0, 590.0, 605.0, 580.0], [10.0, -5.0, 3.0, 0.0]);
        let paper = crate::geometry::RotorGeometry::of(crate::geometry::Layout::X, 0.3, 0.0, false);
        let mirrored = crate::geometry::RotorGeometry::of(crate::geometry::Layout::X, 0.3, 0.0, true);
        let a = rotor_inertia_moment(&rates, &omega, &omega_dot, 3.5e-4, &paper.spin_signs());
        let b = rotor_inertia_moment(&rates, &omega, &omega_dot, 3.5e-4, &mirrored.spin_signs());
        assert_eq!(a, -b);
        // h_r = J_r (Σ s_i Ω_i) z_body, with Σ s_i Ω_i = 610 − 590 + 605 − 580 = 45 rad/s
        let h = 3.5e-4 * 45.0;
        assert!((a.x - (-rates.y * h)).abs() < 1e-15 && (a.y - rates.x * h).abs() < 1e-15);
    }

    fn hover(omega: f64) -> (PlantState, Inputs) {
        let x = PlantState {
            body: RigidBodyState::at_rest(),
            omega: [omega; 4],
            power: PowertrainState::default(),
        };
        let u = Inputs {
            omega_cmd: [omega; 4],
            wind_ned: [0.0; 3],
            faults: RotorFaults::default(),
        };
        (x, u)
    }

    /// The default rotor-load inputs (four loads, no surface model) and no
    /// landing gear.
    static ROTORS: std::sync::LazyLock<RotorLoadInputs> = std::sync::LazyLock::new(RotorLoadInputs::default);
    static NO_GEAR: std::sync::LazyLock<LandingGear> = std::sync::LazyLock::new(LandingGear::default);
    static NO_POWERTRAIN: std::sync::LazyLock<PowertrainParams> = std::sync::LazyLock::new(PowertrainParams::default);

    fn plant<'a>(vehicle: &'a VehicleParams, model: &'a dyn RotorModel) -> Plant<'a> {
        Plant {
            vehicle,
            rotors: Rotors::new(&ROTORS, model),
            gear: &NO_GEAR,
            powertrain: &NO_POWERTRAIN,
            memo: None,
        }
    }

    fn quadratic() -> QuadraticRotor {
        QuadraticRotor::of(&ROTORS)
    }

    #[test]
    fn a_custom_rotor_model_drives_the_derivative() {
        let params = VehicleParams::default();
        let quadratic = quadratic();
        let doubled = ScaledThrust {
            inner: quadratic,
            factor: 2.0,
        };
        let (x, u) = hover(600.0);
        let (d1, _) = derivative(&plant(&params, &quadratic), &x, &u).unwrap();
        let (d2, _) = derivative(&plant(&params, &doubled), &x, &u).unwrap();
        // The quadratic defaults hover at 600 rad/s (k_T = m g / (4·600²)):
        // w' = 0 to rounding; twice the thrust accelerates up at g.
        assert!(d1.body.velocity.z.abs() < 1e-12, "{}", d1.body.velocity.z);
        assert!((d2.body.velocity.z + params.g).abs() < 1e-12, "{}", d2.body.velocity.z);
        // The torques are untouched and balance (two rotors each way).
        assert!(d2.body.rates.norm() < 1e-12);
        assert_eq!(d2.omega, [0.0; 4], "the motors are at their commands");
    }

    #[test]
    fn a_blade_element_failure_is_an_err_of_the_derivative() {
        let params = VehicleParams::default();
        let bem = rotor_aero::paper_15x4();
        let (mut x, u) = hover(600.0);
        // A diverged RK4 stage: the blade-element model refuses it.
        x.body.velocity.x = f64::NAN;
        let p = plant(&params, &bem);
        match derivative(&p, &x, &u) {
            Err(Fault::Rotor { rotor: 0, message }) => assert!(message.contains("non-finite"), "{message}"),
            other => panic!("expected the blade-element failure of rotor 1, got {other:?}"),
        }
        // Nothing is remembered: the next evaluation at a good state works.
        x.body.velocity.x = 0.0;
        let (d, events) = derivative(&p, &x, &u).unwrap();
        assert!(d.body.velocity.z.is_finite());
        assert_eq!(events, Events::default());
        let e = Fault::Rotor {
            rotor: 2,
            message: "why".into(),
        };
        assert_eq!(e.to_string(), "rotor 3: why");
    }

    #[test]
    fn an_envelope_excursion_is_returned_by_value() {
        let params = VehicleParams::default();
        let limited = Limited {
            inner: quadratic(),
            limit: 750.0,
        };
        let p = plant(&params, &limited);
        let (mut x, mut u) = hover(600.0);
        x.body.velocity = Vector3::new(3.0, 0.0, -2.0); // forward, climbing
        x.omega = [600.0, 700.0, 800.0, 900.0];
        u.omega_cmd = x.omega;
        let (_, events) = derivative(&p, &x, &u).unwrap();
        // The first rotor outside (rotor 3, index 2) with its inflow.
        let expected = Excursion {
            rotor: 2,
            omega: 800.0,
            v_inplane: 3.0,
            v_axial: 2.0,
        };
        assert_eq!(events.excursion, Some(expected));
        // Pure: the same call gives the same answer, inside gives none.
        assert_eq!(derivative(&p, &x, &u).unwrap().1.excursion, Some(expected));
        x.omega = [700.0; 4];
        assert_eq!(derivative(&p, &x, &u).unwrap().1, Events::default());
        // Merging keeps the first.
        let mut first = Events::default();
        first.merge(Events {
            excursion: Some(expected),
            ..Default::default()
        });
        first.merge(Events {
            excursion: Some(Excursion { rotor: 0, ..expected }),
            ..Default::default()
        });
        assert_eq!(first.excursion, Some(expected));
    }

    #[test]
    fn the_motor_states_follow_exp_minus_t_over_tau_to_rk4_accuracy() {
        let params = VehicleParams::default();
        let tau = params.motor_time_constant;
        let quadratic = quadratic();
        let p = plant(&params, &quadratic);
        let (mut x, mut u) = hover(600.0);
        u.omega_cmd = [700.0, 500.0, 700.0, 2000.0]; // the last beyond omega_max
        let target = [700.0, 500.0, 700.0, params.omega_max];
        let h = 1e-3;
        let z = h / tau;
        // RK4 advances a deviation δ of the linear lag by R(z) = Σ_{k≤4}
        // (−z)^k/k! instead of e^{−z}; R(z) e^{z} = 1 + z⁵/120 + O(z⁶), so
        // after n steps δ_n = δ_0 e^{−n z} (1 + n z⁵/120 + …). With z = 1/30
        // the relative error grows by 3.4·10⁻¹⁰ per step; the bound allows
        // 1.5 times that (the O(z⁶) and cross terms are ≪ 0.5) plus rounding.
        let mut worst = 0.0f64;
        for n in 1..=300 {
            x = rk4_step(&x, h, |s| derivative(&p, s, &u).map(|(d, _)| d)).unwrap();
            let t = n as f64 * h;
            for (i, (&o, &tg)) in x.omega.iter().zip(&target).enumerate() {
                let d0 = 600.0 - tg;
                let exact = tg + d0 * (-t / tau).exp();
                let predicted = d0.abs() * (-t / tau).exp() * n as f64 * z.powi(5) / 120.0;
                let bound = 1.5 * predicted + 1e-12 * tg;
                let err = (o - exact).abs();
                assert!(err <= bound, "t = {t}, rotor {}: {o} vs {exact} (bound {bound})", i + 1);
                if predicted > 1e-9 {
                    // Well above rounding (1e-13 of 1200 rad/s).
                    worst = worst.max(err / predicted);
                }
            }
        }
        // The bound is not loose: the error is the z⁵/120 term.
        assert!((0.8..1.5).contains(&worst), "worst error / predicted {worst}");
        // After 10 τ the speeds are at the clamped commands to 5·10⁻⁵ of the step.
        for (o, tg) in x.omega.iter().zip(target) {
            assert!((o - tg).abs() < 5e-5 * (600.0 - tg).abs());
        }
    }

    #[test]
    fn an_ideal_motor_is_algebraic() {
        let params = VehicleParams {
            motor_time_constant: 0.0,
            ..Default::default()
        };
        let quadratic = quadratic();
        let p = plant(&params, &quadratic);
        let (mut x, mut u) = hover(600.0);
        x.omega = [0.0; 4]; // ignored: Ω = clamp(cmd)
        u.omega_cmd = [650.0, 650.0, 650.0, 5000.0];
        let (d, _) = derivative(&p, &x, &u).unwrap();
        assert_eq!(d.omega, [0.0; 4], "not integrated");
        let (omega, _) = rotor_speeds(&params, &x, &u);
        assert_eq!(omega, [650.0, 650.0, 650.0, params.omega_max]);
        assert!(d.body.velocity.z < 0.0, "the commanded speeds lift it");
        assert_eq!(x.with_ideal_motors(&params, &u).omega, omega);
    }

    #[test]
    fn spin_up_reaction_uses_the_motor_rates_of_the_derivative() {
        let params = VehicleParams::default();
        let quadratic = quadratic();
        let p = plant(&params, &quadratic);
        let (x, mut u) = hover(600.0);
        let (d0, _) = derivative(&p, &x, &u).unwrap();
        // Rotor 1 (clockwise) commanded 30 rad/s up: Ω̇_1 = 30/τ = 1000 rad/s²,
        // reaction −J_r Ω̇_1 about z_body (the aerodynamic torques are at 600).
        u.omega_cmd[0] = 630.0;
        let (d1, _) = derivative(&p, &x, &u).unwrap();
        assert!((d1.omega[0] - 30.0 / params.motor_time_constant).abs() < 1e-9);
        let expected = -params.rotor_inertia * d1.omega[0] / params.inertia[2];
        assert!((d1.body.rates.z - d0.body.rates.z - expected).abs() < 1e-12);
    }
}
