//! Surfaces near the rotors and their effect on each rotor's thrust
//! (docs/ARCHITECTURE.md §2.6): a ground plane, an optional raised
//! rectangle on it (a table), and an optional ceiling.
//!
//! **Geometry.** Heights are *altitudes* h = −z_NED \[m\] (the plant's
//! `altitude` output). Rotor i's hub is at p_i = p + R_b→n r_i (NED); its
//! distance to a horizontal surface at altitude h_s is the perpendicular
//! distance |h_i − h_s| (the image-rotor models below are written for the
//! distance between the disk and the plane; a tilted disk is taken at its
//! hub's distance). Each rotor sees its own distances, so a tilted vehicle
//! or one half over the table's edge feels the effect rotor by rotor.
//!
//! **Table.** The rectangle `table_x_min … table_x_max` (north) ×
//! `table_y_min … table_y_max` (east) at altitude `table_altitude` replaces
//! the ground under the part of the disk above it. The fraction f of the
//! disk area over the rectangle is the product of the two one-dimensional
//! chord fractions (exact when the disk crosses one edge, an approximation
//! at a corner), and the rotor's ground factor is the area-weighted
//! f·k(z_table) + (1 − f)·k(z_ground). This blend is our assumption
//! (Sanchez-Cuevas et al. 2017 measured partial ground effect but give no
//! formula for a partly covered disk); it keeps the thrust continuous as a
//! rotor crosses the edge.
//!
//! **Models** (`surface_effects`):
//! * 0 — off (default): the rotor loads are those of the rotor model,
//!   bit for bit; nothing here is evaluated.
//! * 1 — Cheeseman & Bennett (1955), one rotor over ground, from the
//!   method of images at equal power: k_G = 1 / (1 − (R/(4z))²).
//! * 2 — Sanchez-Cuevas, Heredia & Ollero (2017), multirotor ground
//!   effect: the images of the neighbouring rotors (distance d, two of them,
//!   and the diagonal one at √2·d) and of the body (distance b, fitted
//!   coefficient K_b) are added:
//!   k_G = 1 / (1 − (R/(4z))² − R² z/(d² + 4z²)^{3/2}
//!   − (R²/2) z/(2d² + 4z²)^{3/2} − 2 R² z K_b/(b² + 4z²)^{3/2}).
//!
//! In both, the ceiling (if `ceiling_present`) multiplies the factor by
//! the ceiling effect of Sanchez-Cuevas, Heredia & Ollero (ICUAS 2017),
//! k_C = 1 / (1 − (1/K₁)(R/(z_c + K₂))²), z_c the hub's distance below the
//! ceiling.
//!
//! **Validity and clamping.** Cheeseman–Bennett is singular at z/R = 0.25
//! and was compared with measurements down to z/R ≈ 0.5; the multirotor
//! form was fitted to measurements in the same range. A distance below
//! [`MIN_Z_OVER_R`]·R (ground or ceiling) is clamped to that edge and
//! reported (an event, warned once per instance like the load map's
//! envelope), never extrapolated. Above the surfaces' reach the factors
//! tend to 1 smoothly; they are evaluated at every distance.
//!
//! **Torque.** Cheeseman–Bennett's ratio is one at equal induced power:
//! the rotor model's torque at the same Ω (so the same shaft power) is
//! kept, only the thrust is multiplied. The H-force, side force and
//! moments are kept as well.

use nalgebra::{UnitQuaternion, Vector3};

/// Smallest distance to a surface, in rotor radii, at which the models are
/// used; below it the distance is clamped (and reported).
pub const MIN_Z_OVER_R: f64 = 0.5;

/// The largest thrust factor a surface model may give (10: five times the
/// default multirotor model's 2.5 at 0.5 R; a model beyond it has left its
/// physics, see [`Surroundings::check_factors`]).
pub const MAX_FACTOR: f64 = 10.0;

/// The distances of the multirotor model for rotor hubs at `rotors` (body
/// axes \[m\], "x" or "+": in both adjacent rotors are √2·l apart, the
/// diagonal ones 2l): d = |r_1 − r_2| between adjacent rotors and
/// b = |(r_1)_xy|, the rotor–body distance in the rotor plane (the arm;
/// the hubs' common height does not enter) \[m\].
fn spacing(rotors: &[Vector3<f64>; 4]) -> (f64, f64) {
    ((rotors[0] - rotors[1]).norm(), rotors[0].xy().norm())
}

/// Which surface-effect model multiplies the rotor thrust.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum SurfaceModel {
    /// 0: no surface effect (the default).
    Off = 0,
    /// 1: Cheeseman–Bennett single-rotor ground effect.
    CheesemanBennett = 1,
    /// 2: Sanchez-Cuevas et al. (2017) multirotor ground effect.
    Multirotor = 2,
}

impl SurfaceModel {
    /// From the Integer parameter, or why not.
    pub fn from_code(code: i32) -> Result<Self, String> {
        match code {
            0 => Ok(SurfaceModel::Off),
            1 => Ok(SurfaceModel::CheesemanBennett),
            2 => Ok(SurfaceModel::Multirotor),
            _ => Err(format!(
                "surface_effects = {code} is not a model (0 off, 1 Cheeseman-Bennett, 2 multirotor)"
            )),
        }
    }
}

/// The surfaces around the vehicle and the constants of their models.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Surroundings {
    /// The model (0 off).
    pub model: SurfaceModel,
    /// Rotor radius R \[m\] (0.1905 m: the paper's 15″ propeller).
    pub rotor_radius: f64,
    /// Altitude of the ground plane \[m\].
    pub ground_altitude: f64,
    /// Altitude of the table's top \[m\].
    pub table_altitude: f64,
    /// The table's extent north, [min, max] \[m\] (empty when min ≥ max).
    pub table_x: [f64; 2],
    /// The table's extent east, [min, max] \[m\] (empty when min ≥ max).
    pub table_y: [f64; 2],
    /// Is there a ceiling?
    pub ceiling_present: bool,
    /// Altitude of the ceiling \[m\].
    pub ceiling_altitude: f64,
    /// Body coefficient K_b of the multirotor model (model 2) \[-\].
    pub body_coefficient: f64,
    /// K₁ of the ceiling model \[-\].
    pub ceiling_k1: f64,
    /// K₂ of the ceiling model \[m\].
    pub ceiling_k2: f64,
}

/// Rotor radius of the paper's 15×4″ propeller \[m\].
pub const DEFAULT_ROTOR_RADIUS: f64 = 0.1905;

impl Default for Surroundings {
    fn default() -> Self {
        Surroundings {
            model: SurfaceModel::Off,
            rotor_radius: DEFAULT_ROTOR_RADIUS,
            ground_altitude: 0.0,
            table_altitude: 0.0,
            table_x: [0.0, 0.0],
            table_y: [0.0, 0.0],
            ceiling_present: false,
            ceiling_altitude: 100.0,
            body_coefficient: 2.0,
            ceiling_k1: 6.924,
            ceiling_k2: 0.03782,
        }
    }
}

/// A rotor closer to a surface than the models' validity range: its
/// distance was clamped to [`MIN_Z_OVER_R`]·R.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceClamp {
    /// Rotor index, 0-based.
    pub rotor: usize,
    /// Its distance to the surface \[m\] (negative: beyond it).
    pub distance: f64,
    /// The distance used \[m\].
    pub limit: f64,
    /// The ceiling (true) or the ground or table (false).
    pub ceiling: bool,
}

/// Cheeseman–Bennett (1955): T_IGE/T_OGE = 1/(1 − (R/(4z))²) for a rotor
/// of radius `r` at height `z` above the ground \[m\] (z ≥ R/2 expected).
pub fn cheeseman_bennett(r: f64, z: f64) -> f64 {
    let a = r / (4.0 * z);
    1.0 / (1.0 - a * a)
}

/// Sanchez-Cuevas, Heredia & Ollero (2017): T_IGE/T_OGE of one rotor of a
/// multirotor whose rotors (radius `r`) are all at height `z` \[m\], with
/// adjacent rotors `d` apart (the diagonal one √2·d), its body at a
/// horizontal distance `b` from the rotor and body coefficient `k_b`.
pub fn multirotor_ground_effect(r: f64, z: f64, d: f64, b: f64, k_b: f64) -> f64 {
    // x^{3/2} as x·√x: a square root, not a `powf`, on the hot path.
    let pow_3_2 = |x: f64| x * x.sqrt();
    let r2 = r * r;
    let z4 = 4.0 * z * z;
    let a = r / (4.0 * z);
    let neighbours = r2 * z / pow_3_2(d * d + z4);
    let diagonal = 0.5 * r2 * z / pow_3_2(2.0 * d * d + z4);
    let body = 2.0 * r2 * z * k_b / pow_3_2(b * b + z4);
    1.0 / (1.0 - a * a - neighbours - diagonal - body)
}

/// Sanchez-Cuevas, Heredia & Ollero (ICUAS 2017) ceiling effect:
/// T_ICE/T_OCE = 1/(1 − (1/K₁)(R/(z + K₂))²) for a rotor of radius `r` at
/// distance `z` below the ceiling \[m\].
pub fn ceiling_effect(r: f64, z: f64, k1: f64, k2: f64) -> f64 {
    let a = r / (z + k2);
    1.0 / (1.0 - a * a / k1)
}

/// Fraction of a disk of radius `r` centred at `c` lying between `lo` and
/// `hi` along one axis (the chord-area fraction of a circle; 0 when the
/// interval is empty).
pub fn chord_fraction(c: f64, r: f64, lo: f64, hi: f64) -> f64 {
    if hi <= lo {
        return 0.0;
    }
    // Area fraction of the unit disk with coordinate ≤ u.
    let below = |u: f64| {
        let u = u.clamp(-1.0, 1.0);
        0.5 + (u * (1.0 - u * u).sqrt() + u.asin()) / std::f64::consts::PI
    };
    (below((hi - c) / r) - below((lo - c) / r)).max(0.0)
}

impl Surroundings {
    /// Is any surface effect on?
    #[inline]
    pub fn active(&self) -> bool {
        self.model != SurfaceModel::Off
    }

    /// Check what the ranges of the single parameters cannot (the ranges
    /// are the variable table's rows): a ceiling, when its effect is on,
    /// above the ground. The message names the parameters.
    pub fn validate(&self) -> Result<(), String> {
        if self.active() && self.ceiling_present && self.ceiling_altitude <= self.ground_altitude {
            return Err(format!(
                "parameter ceiling_altitude = {} m must be above ground_altitude = {} m",
                self.ceiling_altitude, self.ground_altitude
            ));
        }
        Ok(())
    }

    /// Do the models hold for this vehicle (rotor hubs at `rotors`, body
    /// axes \[m\])? Each factor is 1/(1 − Σ terms): with a large body
    /// coefficient (`ground_effect_kb`) or a small `ceiling_k1` the terms
    /// reach 1 inside the validity range and the factor would jump to
    /// infinity and turn negative. Checked at every distance the model is
    /// used at (z from 0.5 R, where it is clamped, outwards; the ceiling
    /// factor is largest at 0.5 R): a factor outside [1, [`MAX_FACTOR`]] is
    /// refused, naming the parameters. Nothing to check when the model is off.
    pub fn check_factors(&self, rotors: &[Vector3<f64>; 4]) -> Result<(), String> {
        if !self.active() {
            return Ok(());
        }
        let r = self.rotor_radius;
        let (d, b) = spacing(rotors);
        // z = 0.5 R · 1.05^k up to 0.5 R · 1.05^300 ≈ 10⁶ R: every term of
        // the ground models is smooth in z and vanishes far away
        for k in 0..300 {
            let z = MIN_Z_OVER_R * r * 1.05f64.powi(k);
            let (g, _, _) = self.ground_factor(z, d, b);
            if !(1.0..=MAX_FACTOR).contains(&g) {
                return Err(format!(
                    "surface_effects = {}: the ground-effect factor at {:.3} m ({:.2} R) above a surface would be {g:.3e}, outside [1, {MAX_FACTOR}]: the model does not hold for rotor_radius = {r} m, rotors {d:.3} m apart and ground_effect_kb = {} (its denominator reaches zero)",
                    self.model as i32,
                    z,
                    z / r,
                    self.body_coefficient
                ));
            }
        }
        if self.ceiling_present {
            let c = ceiling_effect(r, MIN_Z_OVER_R * r, self.ceiling_k1, self.ceiling_k2);
            if !(1.0..=MAX_FACTOR).contains(&c) {
                return Err(format!(
                    "the ceiling-effect factor at 0.5 R below the ceiling would be {c:.3e}, outside [1, {MAX_FACTOR}]: the model does not hold for ceiling_k1 = {}, ceiling_k2 = {} m and rotor_radius = {r} m (its denominator reaches zero)",
                    self.ceiling_k1, self.ceiling_k2
                ));
            }
        }
        Ok(())
    }

    /// The ground factor of one distance `z` above a surface (clamped to
    /// the validity edge; the flag says it was).
    fn ground_factor(&self, z: f64, d: f64, b: f64) -> (f64, f64, bool) {
        let r = self.rotor_radius;
        let limit = MIN_Z_OVER_R * r;
        let (zc, clamped) = if z < limit { (limit, true) } else { (z, false) };
        let k = match self.model {
            SurfaceModel::Off => 1.0,
            SurfaceModel::CheesemanBennett => cheeseman_bennett(r, zc),
            SurfaceModel::Multirotor => multirotor_ground_effect(r, zc, d, b, self.body_coefficient),
        };
        (k, zc, clamped)
    }

    /// Thrust factor of each rotor for the vehicle at NED position
    /// `position` \[m\] with attitude `q` (body → NED) and rotor hubs at
    /// `rotors` (body) \[m\], and the first clamp, if any. All ones when the
    /// model is off.
    pub fn thrust_factors(
        &self,
        position: &Vector3<f64>,
        q: &UnitQuaternion<f64>,
        rotors: &[Vector3<f64>; 4],
    ) -> ([f64; 4], Option<SurfaceClamp>) {
        let mut k = [1.0; 4];
        if !self.active() {
            return (k, None);
        }
        let r = self.rotor_radius;
        let (d, b) = spacing(rotors);
        let table = self.table_x[1] > self.table_x[0] && self.table_y[1] > self.table_y[0];
        let mut clamp = None;
        for i in 0..4 {
            let hub = position + q.transform_vector(&rotors[i]);
            let h = -hub.z;
            let mut note = |distance: f64, limit: f64, ceiling: bool| {
                if clamp.is_none() {
                    clamp = Some(SurfaceClamp {
                        rotor: i,
                        distance,
                        limit,
                        ceiling,
                    });
                }
            };
            let z_ground = h - self.ground_altitude;
            let (kg, lim, c) = self.ground_factor(z_ground, d, b);
            if c {
                note(z_ground, lim, false);
            }
            let mut factor = kg;
            if table {
                let f = chord_fraction(hub.x, r, self.table_x[0], self.table_x[1])
                    * chord_fraction(hub.y, r, self.table_y[0], self.table_y[1]);
                if f > 0.0 {
                    let z_table = h - self.table_altitude;
                    let (kt, lim, c) = self.ground_factor(z_table, d, b);
                    if c {
                        note(z_table, lim, false);
                    }
                    factor = f * kt + (1.0 - f) * kg;
                }
            }
            if self.ceiling_present {
                let z_c = self.ceiling_altitude - h;
                let limit = MIN_Z_OVER_R * r;
                let zc = if z_c < limit {
                    note(z_c, limit, true);
                    limit
                } else {
                    z_c
                };
                factor *= ceiling_effect(r, zc, self.ceiling_k1, self.ceiling_k2);
            }
            k[i] = factor;
        }
        (k, clamp)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A body coefficient or ceiling constant that drives a model's
    /// denominator through zero is refused, naming the parameter; the
    /// defaults hold.
    #[test]
    fn a_model_whose_denominator_reaches_zero_is_refused() {
        let rotors = crate::geometry::rotor_positions(0.3);
        for model in [SurfaceModel::CheesemanBennett, SurfaceModel::Multirotor] {
            let s = Surroundings {
                model,
                ceiling_present: true,
                ..Default::default()
            };
            s.check_factors(&rotors).unwrap();
            let e = Surroundings { ceiling_k1: 1.0, ..s }
                .check_factors(&rotors)
                .unwrap_err();
            assert!(e.contains("ceiling_k1 = 1"), "{e}");
        }
        let s = Surroundings {
            model: SurfaceModel::Multirotor,
            body_coefficient: 100.0,
            ..Default::default()
        };
        let e = s.check_factors(&rotors).unwrap_err();
        assert!(e.contains("ground_effect_kb = 100"), "{e}");
        // off: nothing is checked
        let off = Surroundings {
            body_coefficient: 100.0,
            ceiling_k1: 1.0,
            ceiling_present: true,
            ..Default::default()
        };
        off.check_factors(&rotors).unwrap();
    }

    #[test]
    fn chord_fraction_is_a_disk_area_fraction() {
        // Half the disk beyond an edge through its centre; all and none.
        assert!((chord_fraction(0.0, 1.0, 0.0, 10.0) - 0.5).abs() < 1e-15);
        assert_eq!(chord_fraction(0.0, 1.0, -2.0, 2.0), 1.0);
        assert_eq!(chord_fraction(5.0, 1.0, -2.0, 2.0), 0.0);
        // A segment of height 1 − u: area (acos u − u√(1−u²))/π.
        let u: f64 = 0.3;
        let seg = (u.acos() - u * (1.0 - u * u).sqrt()) / std::f64::consts::PI;
        assert!((chord_fraction(0.0, 1.0, u, 10.0) - seg).abs() < 1e-14);
    }

    #[test]
    fn the_models_tend_to_one_far_away_and_grow_near_the_surface() {
        let r = DEFAULT_ROTOR_RADIUS;
        assert!((cheeseman_bennett(r, 1e4) - 1.0).abs() < 1e-9);
        assert!(cheeseman_bennett(r, r) > cheeseman_bennett(r, 2.0 * r));
        let m = |z| multirotor_ground_effect(r, z, 0.42, 0.3, 2.0);
        // The neighbours and the body add to the single rotor's image.
        assert!(m(r) > cheeseman_bennett(r, r));
        assert!((m(1e4) - 1.0).abs() < 1e-9);
        assert!(ceiling_effect(r, r, 6.924, 0.03782) > 1.0);
        assert!((ceiling_effect(r, 1e3, 6.924, 0.03782) - 1.0).abs() < 1e-8);
    }
}
