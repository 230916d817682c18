//! The brushless DC motor (docs/ARCHITECTURE.md §2.8.1): the averaged DC
//! model of a permanent-magnet motor behind its speed controller's
//! inverter, per rotor.
//!
//! With the torque constant K_t \[N·m/A\] (= the back-EMF constant
//! K_e \[V·s/rad\] in SI units; K_t = 60/(2π K_v) for K_v in rpm/V), the
//! winding resistance R \[Ω\], the no-load current I₀ \[A\], a torque-
//! constant factor f ∈ [0, 1] (a fault: 1 healthy) and the voltage the
//! controller applies V_m \[V\]:
//!
//! * current i = (V_m − f K_t Ω)/R (M.1; the winding's inductance is left
//!   out: its time constant L/R is far below the internal step);
//! * shaft torque Q_m = f K_t i − K_t I₀ σ(Ω) (M.2), the no-load loss
//!   K_t I₀ regularised below 1 rad/s, σ(Ω) = clamp(Ω/(1 rad/s), −1, 1),
//!   so that a stopped rotor stays at rest;
//! * electrical power P = V_m i (M.3), mechanical power Q_m Ω;
//! * torque balance J Ω̇ = Q_m − Q_aero (M.4), J the rotor-and-motor spin
//!   inertia `rotor_inertia` and Q_aero the active rotor model's shaft
//!   torque. Ω does not go below 0 (a brushless rotor is not driven
//!   backwards here).
//!
//! In steady state Ω̇ = 0 and σ = 1: i = Q_aero/(f K_t) + I₀/f, the
//! analytic check of `tests/powertrain.rs`.

/// A brushless motor's constants (docs/ARCHITECTURE.md §2.8.1; defaults
/// and sources in docs/ARCHITECTURE.md §2.8.5).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MotorParams {
    /// Torque constant K_t = back-EMF constant K_e \[N·m/A = V·s/rad\].
    pub kt: f64,
    /// Winding resistance R, phase to phase, with the controller's \[Ω\].
    pub resistance: f64,
    /// No-load current I₀ \[A\].
    pub no_load_current: f64,
}

/// σ(Ω): the sign of the no-load loss, regularised below 1 rad/s.
fn loss_sign(omega: f64) -> f64 {
    omega.clamp(-1.0, 1.0)
}

impl MotorParams {
    /// The current i = (V_m − f K_t Ω)/R \[A\] (M.1).
    pub fn current(&self, voltage: f64, omega: f64, factor: f64) -> f64 {
        (voltage - factor * self.kt * omega) / self.resistance
    }

    /// The shaft torque Q_m = f K_t i − K_t I₀ σ(Ω) \[N·m\] (M.2).
    pub fn torque(&self, current: f64, omega: f64, factor: f64) -> f64 {
        factor * self.kt * current - self.kt * self.no_load_current * loss_sign(omega)
    }

    /// The voltage that holds speed `omega` \[rad/s\] against the shaft
    /// load `load` \[N·m\] in steady state, healthy motor: K_t Ω + R i with
    /// i = load/K_t + I₀ σ(Ω) (M.1, M.2 at Ω̇ = 0, f = 1) \[V\].
    pub fn steady_voltage(&self, omega: f64, load: f64) -> f64 {
        self.kt * omega + self.resistance * (load / self.kt + self.no_load_current * loss_sign(omega))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steady_state_meets_the_load() {
        let m = MotorParams {
            kt: 0.0123,
            resistance: 0.1,
            no_load_current: 0.3,
        };
        let (omega, load) = (600.0, 0.35);
        let v = m.steady_voltage(omega, load);
        let i = m.current(v, omega, 1.0);
        assert!((i - (load / m.kt + 0.3)).abs() < 1e-12);
        assert!((m.torque(i, omega, 1.0) - load).abs() < 1e-14);
        // At rest without voltage: no current, no torque.
        assert_eq!(m.current(0.0, 0.0, 1.0), 0.0);
        assert_eq!(m.torque(0.0, 0.0, 1.0), 0.0);
    }
}
