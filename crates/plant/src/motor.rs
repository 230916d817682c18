//! First-order motor lag, solved exactly (docs/ARCHITECTURE.md §2).
//!
//! τ Ω̇ = Ω_cmd − Ω with Ω_cmd clamped to [0, omega_max] and held over a
//! sub-step: Ω(s) = Ω_cmd + (Ω₀ − Ω_cmd) e^{−s/τ}, Ω̇(s) = (Ω_cmd − Ω(s))/τ.
//! The exact solution is stable for any τ and step (an explicit integrator
//! would not be for τ below the step), and the RK4 stages of the rigid body
//! read Ω and Ω̇ at their own times. τ = 0 is an ideal motor: Ω = Ω_cmd.

/// Clamp a rotor-speed command to [0, omega_max] [rad/s].
pub fn clamp_command(cmd: f64, omega_max: f64) -> f64 {
    cmd.clamp(0.0, omega_max)
}

/// The rotor speeds over one sub-step, from their values at its start.
#[derive(Debug, Clone, Copy)]
pub struct MotorTrajectory {
    start: [f64; 4],
    target: [f64; 4],
    tau: f64,
}

impl MotorTrajectory {
    /// Speeds `start` [rad/s] moving towards the clamped commands `target`
    /// [rad/s] with time constant `tau` [s].
    pub fn new(start: [f64; 4], target: [f64; 4], tau: f64) -> Self {
        MotorTrajectory { start, target, tau }
    }

    /// Ω and Ω̇ [rad/s, rad/s²] at time `s` [s] into the sub-step, given
    /// `decay` = e^{−s/τ} (computed once per stage time for all rotors).
    pub fn at(&self, decay: f64) -> ([f64; 4], [f64; 4]) {
        if self.tau == 0.0 {
            return (self.target, [0.0; 4]);
        }
        let mut omega = [0.0; 4];
        let mut rate = [0.0; 4];
        for i in 0..4 {
            omega[i] = self.target[i] + (self.start[i] - self.target[i]) * decay;
            rate[i] = (self.target[i] - omega[i]) / self.tau;
        }
        (omega, rate)
    }

    /// e^{−s/τ} (unused, 0, for an ideal motor).
    pub fn decay(&self, s: f64) -> f64 {
        if self.tau == 0.0 {
            0.0
        } else {
            (-s / self.tau).exp()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reaches_63_percent_after_one_time_constant() {
        let m = MotorTrajectory::new([0.0; 4], [100.0; 4], 0.05);
        let (o, r) = m.at(m.decay(0.05));
        // 1 − e^{−1} = 0.632..., exact up to rounding.
        assert!((o[0] - 100.0 * (1.0 - (-1.0f64).exp())).abs() < 1e-12);
        assert!((r[0] - (100.0 - o[0]) / 0.05).abs() < 1e-9);
    }

    #[test]
    fn ideal_motor_follows_the_command() {
        let m = MotorTrajectory::new([0.0; 4], [300.0; 4], 0.0);
        let (o, r) = m.at(m.decay(0.001));
        assert_eq!(o, [300.0; 4]);
        assert_eq!(r, [0.0; 4]);
        assert_eq!(clamp_command(-5.0, 10.0), 0.0);
        assert_eq!(clamp_command(50.0, 10.0), 10.0);
    }
}
