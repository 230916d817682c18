//! Ground contact of the landing gear (docs/ARCHITECTURE.md §2.7): four
//! feet, each a point with a stiff spring–damper normal force and
//! regularized Coulomb friction against the ground plane or the table top
//! of [`crate::surfaces::Surroundings`].
//!
//! **Feet.** Foot j sits `gear_depth` below the centre of mass along
//! +z_body, at the horizontal distance `gear_radius` along rotor j's arm
//! direction (under the arms, the x configuration of
//! [`crate::geometry`]).
//!
//! **Normal force** (per foot, along −z_NED, i.e. up): with the
//! penetration δ = h_s − h_f \[m\] (surface altitude minus foot altitude)
//! and its rate δ̇ = ż_f (NED down velocity of the foot point),
//! N = max(0, k δ + c δ̇) when δ > 0, else 0: the ground pushes and never
//! pulls (Hunt–Crossley-free Kelvin–Voigt contact clipped at zero).
//!
//! **Friction** (per foot, horizontal): F_t = −μ N v_t / √(|v_t|² + v_ε²),
//! Coulomb friction regularized below the slip speed v_ε \[m/s\] so that
//! it is smooth for the RK4 integrator; a vehicle at rest without a
//! horizontal force does not creep.
//!
//! **Stiffness and step.** The defaults (k = 10⁴ N/m and c = 250 N·s/m per
//! foot) hold the 7.7 kg vehicle with a 1.9 mm static deflection; the
//! heave mode has ω_n = √(4k/m) = 72 rad/s and damping ratio
//! 4c/(2√(4k m)) = 0.90, so a landing does not bounce. RK4 is stable for
//! |λ h| < 2.78 on the real axis and 2.83 on the imaginary; the plant
//! limits its internal step to 1/[`LandingGear::rate_bound`] (the largest of
//! the heave, roll and pitch, damping and friction rates, with the arm
//! taken as the full gear radius), a margin of at least 2.7 on every mode:
//! with the defaults 1/519 s = 1.9 ms (the roll/pitch damping rate), so the
//! default 1 ms step is kept.

use nalgebra::{UnitQuaternion, Vector3};

use super::rigid_body::RigidBodyState;
use super::surfaces::Surroundings;

/// The landing gear's parameters (their ranges are the variable table's
/// rows: each is non-negative, the slip speed positive).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LandingGear {
    /// Is ground contact modelled? (false: the vehicle passes through the
    /// ground as before.)
    pub enabled: bool,
    /// Horizontal distance of each foot from the centre \[m\].
    pub radius: f64,
    /// Depth of the feet below the centre of mass along z_body \[m\].
    pub depth: f64,
    /// Normal stiffness per foot \[N/m\].
    pub stiffness: f64,
    /// Normal damping per foot \[N·s/m\].
    pub damping: f64,
    /// Coulomb friction coefficient μ \[-\].
    pub friction: f64,
    /// Slip speed v_ε of the regularization \[m/s\].
    pub slip_speed: f64,
}

impl Default for LandingGear {
    fn default() -> Self {
        LandingGear {
            enabled: false,
            radius: 0.2,
            depth: 0.15,
            stiffness: 1e4,
            damping: 250.0,
            friction: 0.5,
            slip_speed: 0.05,
        }
    }
}

/// The contact's loads at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactLoads {
    /// Total contact force, body axes \[N\].
    pub force: Vector3<f64>,
    /// Its moment about the centre of mass, body axes \[N·m\].
    pub moment: Vector3<f64>,
    /// Total normal force (sum over the feet) \[N\].
    pub normal: f64,
}

/// Unit direction of feet 1–4 in the body x–y plane (under rotors 1–4).
const FOOT_DIRECTION: [[f64; 2]; 4] = [[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]];

impl LandingGear {
    /// Foot positions in the body frame \[m\].
    pub fn feet(&self) -> [Vector3<f64>; 4] {
        let a = self.radius * std::f64::consts::FRAC_1_SQRT_2;
        FOOT_DIRECTION.map(|[x, y]| Vector3::new(a * x, a * y, self.depth))
    }

    /// The largest rate \[1/s\] of the contact's modes for mass `mass` \[kg\]
    /// and smallest principal inertia `i_min` \[kg·m²\] with gravity `g`:
    /// heave √(4k/m), roll/pitch √(4k a²/I), their damping rates 4c/m and
    /// 4c a²/I, and the friction's slope μ g/v_ε (1 + m a²/I), a = radius.
    /// 0 when the gear is off.
    pub fn rate_bound(&self, mass: f64, i_min: f64, g: f64) -> f64 {
        if !self.enabled {
            return 0.0;
        }
        let a2 = self.radius * self.radius;
        let k = 4.0 * self.stiffness;
        let c = 4.0 * self.damping;
        [
            (k / mass).sqrt(),
            (k * a2 / i_min).sqrt(),
            c / mass,
            c * a2 / i_min,
            self.friction * g / self.slip_speed * (1.0 + mass * a2 / i_min),
        ]
        .into_iter()
        .fold(0.0, f64::max)
    }

    /// The contact loads at the rigid-body state `s` (attitude `q`) against
    /// the surfaces `env` (ground plane and table top).
    pub fn loads(&self, env: &Surroundings, s: &RigidBodyState, q: &UnitQuaternion<f64>) -> ContactLoads {
        let mut out = ContactLoads::default();
        if !self.enabled {
            return out;
        }
        let table = env.table_x[1] > env.table_x[0] && env.table_y[1] > env.table_y[0];
        // No foot reaches farther from the centre of mass than |foot| =
        // √(radius² + depth²) whatever the attitude: above the highest
        // surface by more than that (and a rounding margin), no foot can
        // touch, and the loads are the zero ones the loop below would give.
        let highest = if table {
            env.ground_altitude.max(env.table_altitude)
        } else {
            env.ground_altitude
        };
        let reach = self.radius.hypot(self.depth) * (1.0 + 1e-12) + 1e-12;
        if highest + s.position.z + reach < 0.0 {
            return out;
        }
        let v_ned = q.transform_vector(&s.velocity);
        for foot in self.feet() {
            let p = s.position + q.transform_vector(&foot);
            let over_table = table
                && (env.table_x[0]..=env.table_x[1]).contains(&p.x)
                && (env.table_y[0]..=env.table_y[1]).contains(&p.y);
            let surface = if over_table {
                env.table_altitude
            } else {
                env.ground_altitude
            };
            let delta = surface + p.z; // h_s − h_f, h_f = −z_f
            if delta <= 0.0 {
                continue;
            }
            let v = v_ned + q.transform_vector(&s.rates.cross(&foot));
            let n = (self.stiffness * delta + self.damping * v.z).max(0.0);
            if n == 0.0 {
                continue;
            }
            let vt2 = v.x * v.x + v.y * v.y;
            let scale = -self.friction * n / (vt2 + self.slip_speed * self.slip_speed).sqrt();
            let f_ned = Vector3::new(scale * v.x, scale * v.y, -n);
            let f_body = q.inverse_transform_vector(&f_ned);
            out.force += f_body;
            out.moment += foot.cross(&f_body);
            out.normal += n;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The early exit above the surfaces gives what the feet would: tilted
    /// every way, just out of reach and just within it.
    #[test]
    fn out_of_reach_is_exactly_no_contact() {
        let gear = LandingGear {
            enabled: true,
            ..Default::default()
        };
        let env = Surroundings::default();
        let reach = gear.radius.hypot(gear.depth);
        for k in 0..64 {
            let (roll, pitch) = (0.1 * k as f64, 0.37 * k as f64);
            let q = UnitQuaternion::from_euler_angles(roll, pitch, 0.3);
            let mut s = RigidBodyState::at_rest();
            s.position.z = -(env.ground_altitude + reach + 1e-9);
            assert_eq!(gear.loads(&env, &s, &q).normal, 0.0, "attitude {k}");
            // the lowest foot's own depth below the centre of mass
            let lowest = gear
                .feet()
                .iter()
                .map(|f| q.transform_vector(f).z)
                .fold(f64::MIN, f64::max);
            s.position.z = -(env.ground_altitude + lowest - 1e-6);
            assert!(
                gear.loads(&env, &s, &q).normal > 0.0,
                "attitude {k}: the lowest foot touches"
            );
        }
    }

    #[test]
    fn the_ground_pushes_and_never_pulls() {
        let gear = LandingGear {
            enabled: true,
            ..Default::default()
        };
        let env = Surroundings::default();
        let mut s = RigidBodyState::at_rest();
        let q = UnitQuaternion::identity();
        // Feet 1 mm into the ground, at rest: 4 k δ up, no moment.
        s.position.z = -gear.depth + 1e-3;
        let l = gear.loads(&env, &s, &q);
        assert!((l.normal - 4.0 * gear.stiffness * 1e-3).abs() < 1e-9);
        assert!((l.force.z + l.normal).abs() < 1e-9 && l.moment.norm() < 1e-9);
        // Rising fast out of the ground: the damper would pull; clipped at 0.
        s.velocity.z = -1.0;
        assert_eq!(gear.loads(&env, &s, &q).normal, 0.0);
        // Above the ground: nothing.
        s.position.z = -gear.depth - 1e-3;
        s.velocity.z = 0.0;
        assert_eq!(gear.loads(&env, &s, &q), ContactLoads::default());
    }

    #[test]
    fn friction_opposes_sliding_and_saturates_at_mu_n() {
        let gear = LandingGear {
            enabled: true,
            ..Default::default()
        };
        let env = Surroundings::default();
        let mut s = RigidBodyState::at_rest();
        s.position.z = -gear.depth + 1e-3;
        s.velocity.x = 10.0; // sliding north, far above v_ε
        let l = gear.loads(&env, &s, &UnitQuaternion::identity());
        assert!(l.force.x < 0.0);
        let ratio = -l.force.x / l.normal;
        // |v|/√(v² + v_ε²) = 0.999988 at 10 m/s.
        assert!((ratio - gear.friction * 10.0 / (100.0f64 + 0.0025).sqrt()).abs() < 1e-12);
    }
}
