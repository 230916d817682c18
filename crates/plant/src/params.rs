//! Vehicle parameters of the plant, with units and the reasoning behind the
//! defaults.
//!
//! The paper flies a quadrotor with 15×4″ propellers whose design hover point
//! is Ω_H ≈ 600 rad/s (section 2). Its mass and inertia are not published, so
//! the defaults describe a vehicle of that class, built up from parts:
//!
//! * **Mass 7.711171 kg**: the mass the default 15×4″ load map lifts at
//!   exactly 600 rad/s, 4·T(600 rad/s)/g with T = 18.905 N per rotor at
//!   ρ = 1.225 kg/m³ (the blade-element model of `aero`, derived 15×4″ with
//!   the APC 11×3.8SF calibration; a test recomputes it from the model).
//!   Built up from parts: a 4.38 kg central body, four 0.25 kg motor and
//!   propeller sets, four 0.08 kg arms and a 1.99 kg battery and payload at
//!   the centre.
//! * **Inertia** (principal, body axes): central body as a
//!   0.22 × 0.22 × 0.12 m box (Ixx = 0.023, Izz = 0.035 kg·m²), the motor
//!   sets at the rotor positions (0.045 / 0.090), the arms from 0.05 to
//!   0.30 m (0.006 / 0.012), the battery as a 0.15 × 0.10 × 0.06 m box
//!   (0.003 / 0.005): Ixx = Iyy = 0.077 kg·m², Izz = 0.142 kg·m².
//! * **Arm length 0.30 m** (centre to rotor axis): adjacent rotors are then
//!   0.42 m apart, clear of two 0.381 m disks.
//! * **Rotor inertia 3.5·10⁻⁴ kg·m²**: a 25 g, 0.381 m carbon blade pair
//!   (m L²/12 ≈ 3.0·10⁻⁴) plus the motor bell.
//! * **Motor time constant 0.03 s**: typical of 4–5 kg-class brushless
//!   drives with 15″ propellers.
//! * **Quadratic rotor coefficients** (rotor_model = 1, paper eq. 11): the
//!   map's hover point, k_T = m g / (4 · 600²) = 5.251·10⁻⁵ N·s² and
//!   k_Q = Q(600 rad/s)/600² = 9.640·10⁻⁷ N·m·s² (0.3470 N·m), so both
//!   models agree exactly in hover and differ everywhere else (the paper's
//!   point, Figs. 2 and 3).
//! * **omega_max 1200 rad/s** (the top of the load map): the 60° inclination
//!   manoeuvre needs twice the hover thrust. With the quadratic model that
//!   is Ω ≈ 850 rad/s; with the map it is ≈ 1100 rad/s at the manoeuvre's
//!   19 m/s, because the tilted disks then see ≈ 16 m/s of axial inflow
//!   (thrust at 1000 rad/s falls from about 53 N in hover to about 27 N): the
//!   paper's case for the comprehensive rotor model.
//! * **Drag areas** C_D·A = 0.5 m² on every axis: the vehicle's projected
//!   area with its four rotor disks (4 × 0.114 m²) as porous plates, C_D ≈ 1,
//!   whose drag the rotor loads (H-force only) do not carry. The paper gives
//!   no drag figure, but one result constrains it: its docs/ARCHITECTURE.md §6 manoeuvre
//!   (60° inclination for 10 s) reaches 19 m/s. With 0.5 m² this plant
//!   reaches 19.9 m/s; with a bare-fuselage 0.05 m² it would reach 53 m/s.

use crate::contact::LandingGear;
use crate::interface::{Kind, PARAMETERS};
use crate::powertrain::PowertrainParams;
use crate::rotor_loads::RotorLoadInputs;

/// Standard gravity [m/s²].
pub const STANDARD_GRAVITY: f64 = 9.80665;
/// ISA sea-level air density [kg/m³].
pub const SEA_LEVEL_DENSITY: f64 = 1.225;
/// The paper's design hover speed [rad/s].
pub const DESIGN_HOVER_OMEGA: f64 = 600.0;
/// Default mass \[kg\]: 4·T_map(600 rad/s)/g (see the module documentation).
pub const DEFAULT_MASS: f64 = 7.711171;
/// Shaft torque of the default map at 600 rad/s in hover [N·m].
pub const DEFAULT_HOVER_TORQUE: f64 = 0.3470439;
/// Default quadratic thrust coefficient [N/(rad/s)²]: the map's hover
/// point, m g / (4 · 600²).
pub const DEFAULT_K_THRUST: f64 = DEFAULT_MASS * STANDARD_GRAVITY / (4.0 * DESIGN_HOVER_OMEGA * DESIGN_HOVER_OMEGA);
/// Default quadratic torque coefficient [N·m/(rad/s)²]: Q(600 rad/s)/600².
pub const DEFAULT_K_TORQUE: f64 = DEFAULT_HOVER_TORQUE / (DESIGN_HOVER_OMEGA * DESIGN_HOVER_OMEGA);
/// Default arm length \[m\] (centre to rotor axis).
pub const DEFAULT_ARM_LENGTH: f64 = 0.30;

/// The rigid body and its motors: what the rigid-body equations, the motor
/// lag and the fuselage read. What the rotor loads read (the arm, the air
/// density, the quadratic coefficients, the rotor model, the surfaces) is
/// [`RotorLoadInputs`]; every parameter is one row of the variable table
/// (`interface::PARAMETERS`), which holds its range.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct VehicleParams {
    /// Total mass \[kg\].
    pub mass: f64,
    /// Principal moments of inertia about body x, y, z [kg·m²].
    pub inertia: [f64; 3],
    /// Spin inertia of one rotor with its motor bell [kg·m²].
    pub rotor_inertia: f64,
    /// Motor lag time constant \[s\] (0 = ideal motor).
    pub motor_time_constant: f64,
    /// Upper limit of rotor speed [rad/s].
    pub omega_max: f64,
    /// Gravitational acceleration [m/s²] (along +z of NED).
    pub g: f64,
    /// Fuselage drag areas C_D·A along body x, y, z \[m²\].
    pub drag_area: [f64; 3],
}

impl Default for VehicleParams {
    fn default() -> Self {
        VehicleParams {
            mass: DEFAULT_MASS,
            inertia: [0.077, 0.077, 0.142],
            rotor_inertia: 3.5e-4,
            motor_time_constant: 0.03,
            omega_max: 1200.0,
            g: STANDARD_GRAVITY,
            drag_area: [0.5, 0.5, 0.5],
        }
    }
}

impl VehicleParams {
    /// Check what the ranges of the single parameters cannot: a rigid
    /// body's principal moments obey the triangle inequality. The message
    /// names the parameters.
    pub fn validate(&self) -> Result<(), String> {
        let [a, b, c] = self.inertia;
        let names = ["Ixx", "Iyy", "Izz"];
        for (i, (x, y, z)) in [(a, b, c), (b, c, a), (c, a, b)].into_iter().enumerate() {
            if x + y < z * (1.0 - 1e-12) {
                return Err(format!(
                    "inertia Ixx = {a}, Iyy = {b}, Izz = {c} kg·m² is not physical: {} + {} < {}",
                    names[i],
                    names[(i + 1) % 3],
                    names[(i + 2) % 3]
                ));
            }
        }
        Ok(())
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

/// Every parameter of the plant, grouped by what reads it: the rigid body
/// and motors, the rotor loads (everything they read, the memo's key), the
/// landing gear, the load-map file, the internal step and the initial
/// conditions. Each field is one row of the variable table
/// (`interface::PARAMETERS`: name, value reference, unit, range,
/// description, what it affects); the defaults here are the start values.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Parameters {
    /// Mass, inertia, motors, gravity, fuselage drag.
    pub vehicle: VehicleParams,
    /// Everything a rotor-load evaluation reads besides its arguments.
    pub rotors: RotorLoadInputs,
    /// The landing gear's ground contact (docs/ARCHITECTURE.md §2.7).
    pub gear: LandingGear,
    /// The motors, speed controllers and battery (docs/ARCHITECTURE.md §2.8).
    pub powertrain: PowertrainParams,
    /// Load-map file name, relative to the FMU's resources.
    pub loadmap_file: String,
    /// Largest internal integration step \[s\].
    pub max_step: f64,
    /// Initial conditions.
    pub initial: InitialConditions,
}

impl Default for Parameters {
    fn default() -> Self {
        Parameters {
            vehicle: VehicleParams::default(),
            rotors: RotorLoadInputs::default(),
            gear: LandingGear::default(),
            powertrain: PowertrainParams::default(),
            loadmap_file: rotor_aero::DEFAULT_LOADMAP_BINARY.to_owned(),
            max_step: 1e-3,
            initial: InitialConditions::default(),
        }
    }
}

impl Parameters {
    /// Check the parameters as a whole: each Real one finite and within the
    /// range of its row ([`crate::interface::PARAMETERS`], the one
    /// declaration of the ranges), then what involves several: the inertia's
    /// triangle inequality, the ceiling above the ground, the surface
    /// models' factors for this vehicle. The message names the parameter.
    pub fn validate(&self) -> Result<(), String> {
        for p in PARAMETERS {
            if let Kind::Real { unit, range, get, .. } = p.kind {
                let x = get(self);
                if !x.is_finite() {
                    return Err(format!("parameter {} = {x} must be finite", p.name));
                }
                if let Some((min, max)) = range {
                    if !(min..=max).contains(&x) {
                        return Err(format!(
                            "parameter {} = {x} {unit} is outside its range [{min}, {max}] {unit}",
                            p.name
                        ));
                    }
                }
            }
        }
        self.vehicle.validate()?;
        self.powertrain
            .validate(self.vehicle.motor_time_constant, self.vehicle.rotor_inertia)?;
        self.powertrain.battery.check_counts()?;
        let s = &self.rotors.surroundings;
        s.validate()?;
        s.check_factors(&self.rotors.geometry().positions)
    }

    /// Rotor speed at which the quadratic model hovers [rad/s].
    pub fn quadratic_hover_omega(&self) -> f64 {
        (self.vehicle.mass * self.vehicle.g / (4.0 * self.rotors.k_thrust)).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_hover_at_the_papers_design_point() {
        let p = Parameters::default();
        p.validate().unwrap();
        // One rounding of k_thrust: the hover speed is 600 rad/s to 1 ulp-ish.
        assert!((p.quadratic_hover_omega() - DESIGN_HOVER_OMEGA).abs() < 1e-9);
        let thrust = p.rotors.k_thrust * DESIGN_HOVER_OMEGA.powi(2);
        assert!((18.0..20.0).contains(&thrust), "~18.8 N per rotor, got {thrust}");
    }

    #[test]
    fn unphysical_inertia_and_a_value_outside_its_row_are_refused() {
        let mut p = Parameters::default();
        p.vehicle.inertia = [0.01, 0.01, 0.5];
        let e = p.validate().unwrap_err();
        assert!(e.contains("not physical"), "{e}");
        let mut p = Parameters::default();
        p.vehicle.mass = -1.0;
        let e = p.validate().unwrap_err();
        assert!(e.contains("mass = -1 kg is outside its range [0.001, 10000] kg"), "{e}");
        let mut p = Parameters::default();
        p.gear.slip_speed = f64::NAN;
        assert!(p
            .validate()
            .unwrap_err()
            .contains("friction_slip_speed = NaN must be finite"));
    }
}
