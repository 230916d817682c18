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

/// The physical parameters of the vehicle.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct VehicleParams {
    /// Total mass \[kg\].
    pub mass: f64,
    /// Principal moments of inertia about body x, y, z [kg·m²].
    pub inertia: [f64; 3],
    /// Distance from the centre of mass to each rotor axis \[m\].
    pub arm_length: f64,
    /// Spin inertia of one rotor with its motor bell [kg·m²].
    pub rotor_inertia: f64,
    /// Motor lag time constant \[s\] (0 = ideal motor).
    pub motor_time_constant: f64,
    /// Upper limit of rotor speed [rad/s].
    pub omega_max: f64,
    /// Air density [kg/m³].
    pub rho: f64,
    /// Gravitational acceleration [m/s²] (along +z of NED).
    pub g: f64,
    /// Fuselage drag areas C_D·A along body x, y, z \[m²\].
    pub drag_area: [f64; 3],
    /// Quadratic thrust coefficient: T = k_T Ω² [N/(rad/s)²].
    pub k_thrust: f64,
    /// Quadratic torque coefficient: Q = k_Q Ω² [N·m/(rad/s)²].
    pub k_torque: f64,
}

impl Default for VehicleParams {
    fn default() -> Self {
        VehicleParams {
            mass: DEFAULT_MASS,
            inertia: [0.077, 0.077, 0.142],
            arm_length: 0.30,
            rotor_inertia: 3.5e-4,
            motor_time_constant: 0.03,
            omega_max: 1200.0,
            rho: SEA_LEVEL_DENSITY,
            g: STANDARD_GRAVITY,
            drag_area: [0.5, 0.5, 0.5],
            k_thrust: DEFAULT_MASS * STANDARD_GRAVITY / (4.0 * DESIGN_HOVER_OMEGA * DESIGN_HOVER_OMEGA),
            k_torque: DEFAULT_HOVER_TORQUE / (DESIGN_HOVER_OMEGA * DESIGN_HOVER_OMEGA),
        }
    }
}

impl VehicleParams {
    /// Check the parameters as a whole; the message names the parameter.
    pub fn validate(&self) -> Result<(), String> {
        let positive = [
            ("mass", self.mass),
            ("Ixx", self.inertia[0]),
            ("Iyy", self.inertia[1]),
            ("Izz", self.inertia[2]),
            ("arm_length", self.arm_length),
            ("omega_max", self.omega_max),
            ("rho", self.rho),
            ("k_thrust", self.k_thrust),
        ];
        for (name, v) in positive {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("parameter {name} = {v} must be positive and finite"));
            }
        }
        let non_negative = [
            ("rotor_inertia", self.rotor_inertia),
            ("motor_time_constant", self.motor_time_constant),
            ("g", self.g),
            ("drag_area_x", self.drag_area[0]),
            ("drag_area_y", self.drag_area[1]),
            ("drag_area_z", self.drag_area[2]),
            ("k_torque", self.k_torque),
        ];
        for (name, v) in non_negative {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(format!("parameter {name} = {v} must be non-negative and finite"));
            }
        }
        let [a, b, c] = self.inertia;
        let names = ["Ixx", "Iyy", "Izz"];
        for (i, (x, y, z)) in [(a, b, c), (b, c, a), (c, a, b)].into_iter().enumerate() {
            // A rigid body's principal moments obey the triangle inequality.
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

    /// Rotor speed at which the quadratic model hovers [rad/s].
    pub fn quadratic_hover_omega(&self) -> f64 {
        (self.mass * self.g / (4.0 * self.k_thrust)).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_hover_at_the_papers_design_point() {
        let p = VehicleParams::default();
        p.validate().unwrap();
        // One rounding of k_thrust: the hover speed is 600 rad/s to 1 ulp-ish.
        assert!((p.quadratic_hover_omega() - DESIGN_HOVER_OMEGA).abs() < 1e-9);
        let thrust = p.k_thrust * DESIGN_HOVER_OMEGA.powi(2);
        assert!((18.0..20.0).contains(&thrust), "~18.8 N per rotor, got {thrust}");
    }

    #[test]
    fn unphysical_inertia_is_refused() {
        let p = VehicleParams {
            inertia: [0.01, 0.01, 0.5],
            ..Default::default()
        };
        let e = p.validate().unwrap_err();
        assert!(e.contains("not physical"), "{e}");
        let p = VehicleParams {
            mass: -1.0,
            ..Default::default()
        };
        assert!(p.validate().unwrap_err().contains("mass"));
    }
}
