//! The quadrotor plant of docs/ARCHITECTURE.md §2 (paper section 2, eqs. 1–4)
//! and its FMU model, Quadrotor.fmu.
//!
//! Each stage of the flight-dynamics pipeline has its own module; the crate
//! shows what other crates use, re-exported here:
//!
//! * `params` — the parameters ([`Parameters`]: the vehicle, the rotor
//!   loads' inputs, the gear, the initial conditions) with units, defaults
//!   and their sources.
//! * `frames` — NED/FRD conventions, quaternion ⇄ ZYX Euler angles.
//! * `geometry` — rotor positions and spin directions ("x" or "+", the
//!   rotors' height, the spin pattern).
//! * `inflow` — per-rotor inflow from body velocity, rates and wind (eq. 4).
//! * `rotor_models` — the rotor-model interface [`RotorModel`] and its
//!   quadratic, load-map and blade-element implementations.
//! * `rotor` — transfer of a rotor's loads to the body frame.
//! * `rotor_loads` — the four rotors' loads in the body frame (eq. 3), what
//!   they read ([`RotorLoadInputs`]) and the memo of the last evaluation.
//! * `airframe` — fuselage drag and gravity.
//! * `surfaces` — ground, table and ceiling near the rotors: their effect
//!   on each rotor's thrust (§2.6).
//! * `contact` — the landing gear's ground contact (§2.7).
//! * `motor` — first-order motor lag.
//! * `powertrain` — brushless motors, speed controllers, the battery and
//!   the rotor faults ([`PowertrainParams`], [`RotorFaults`]).
//! * `rigid_body` — the 6-DOF state and its derivative (eqs. 1–2).
//! * `dynamics` — the plant's state vector (rigid body and rotor speeds),
//!   inputs, force summation and derivative ẋ = f(p, x, u) (eqs. 1–4).
//! * `integrator` — fixed-step RK4 over a communication step.
//! * `aero_data` — the load map and blade-element model the map-based rotor
//!   models read.
//! * `quadrotor` — the FMU model [`Quadrotor`]: inputs, outputs,
//!   initialization, steps.
//! * [`interface`] — its FMI variable table: one row per parameter, input
//!   and output.
#![warn(missing_docs)]

mod aero_data;
mod airframe;
mod contact;
mod dynamics;
mod frames;
mod geometry;
mod inflow;
mod integrator;
pub mod interface;
mod motor;
mod params;
mod powertrain;
mod quadrotor;
mod rigid_body;
mod rotor;
mod rotor_loads;
mod rotor_models;
mod surfaces;

pub use aero_data::{RotorAero, LOADMAP_FILE};
pub use airframe::{fuselage_drag, gravity_body};
pub use contact::{ContactLoads, LandingGear};
pub use dynamics::{
    derivative, loads, rotor_inertia_moment, rotor_speeds, rotor_targets, Events, Excursion, Fault, Inputs, Loads,
    Plant, PlantDerivative, PlantState,
};
pub use frames::{cos_inclination, euler_from_quaternion, quaternion_from_euler, wrap_angle};
pub use geometry::{rotor_positions, Layout, RotorGeometry, Spin, SPIN};
pub use inflow::{rotor_inflow, RotorInflow};
pub use interface::PlantVariables;
pub use params::{
    InitialConditions, Parameters, VehicleParams, DEFAULT_ARM_LENGTH, DEFAULT_HOVER_TORQUE, DEFAULT_K_THRUST,
    DEFAULT_K_TORQUE, DEFAULT_MASS, DESIGN_HOVER_OMEGA, SEA_LEVEL_DENSITY, STANDARD_GRAVITY,
};
pub use powertrain::{
    cell_open_circuit_voltage, BatteryParams, Electrical, MotorParams, PowertrainDerivative, PowertrainParams,
    PowertrainState, RotorFaults, DEFAULT_MOTOR_KV, KDE2814XF_775_KV,
};
pub use quadrotor::{Outputs, Quadrotor, MAX_RATE, MAX_SPEED, MAX_SUBSTEPS};
pub use rigid_body::{RigidBodyDerivative, RigidBodyState};
pub use rotor::{RotorLoads, ToBody};
pub use rotor_loads::{rotor_loads_body, RotorLoadInputs, RotorTotals, Rotors};
pub use rotor_models::{QuadraticRotor, RotorModel, RotorModelKind, RotorSample};
pub use surfaces::{
    ceiling_effect, cheeseman_bennett, chord_fraction, multirotor_ground_effect, SurfaceClamp, SurfaceModel,
    Surroundings, DEFAULT_ROTOR_RADIUS, MAX_FACTOR, MIN_Z_OVER_R,
};
