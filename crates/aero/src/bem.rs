//! The blade-element rotor model of the paper's section 2 (docs/ARCHITECTURE.md §3): the
//! "comprehensive" model from which the load maps are computed.
//!
//! **Frame and azimuth.** Loads are computed for a rotor of the reference
//! spin (clockwise seen from above, rotation vector +z_body) in the frame
//! aligned with the in-plane inflow: x_w along the hub's in-plane motion
//! through the air, z_w down (see [`crate::loads::RotorLoads`]). The
//! blade azimuth ψ is measured in the direction of rotation from the
//! downwind position (blade pointing along −x_w), so the advancing blade is
//! at ψ = 90°.
//!
//! **Element velocities** at radius r and azimuth ψ:
//! U_T = Ω r + V_ip sin ψ (tangential), U_P = V_ax + v(r, ψ) (through the
//! disk, positive downwards), with the induced velocity
//! v(r, ψ) = v₀ (1 + k_x (r/R) cos ψ): a linear longitudinal distribution
//! for wake skew with Coleman's k_x = tan(χ/2), χ the wake skew angle,
//! tan χ = V_ip / |V_ax + v₀|. The radial component V_ip cos ψ is neglected
//! (no radial drag). Inflow angle φ = atan2(U_P, U_T), angle of attack
//! α = β + Δα₀ − φ (wrapped to (−π, π]; reversed flow uses the ±180° polar),
//! W² = U_T² + U_P², Re = ρ W c / μ.
//!
//! **Element loads** per unit span, with the section's calibration factors
//! k_L and k_D: dL = ½ρW²c·k_L C_L, dD = ½ρW²c·k_D C_D (the Prandtl
//! tip-loss factor F acts in each annulus's momentum balance, below, not on
//! the element loads);
//! normal (thrust) dT = dL cos φ − dD sin φ, tangential (resisting the
//! rotation) dF_t = dL sin φ + dD cos φ.
//!
//! **Integration.** Radial stations at the midpoints of panels with cosine
//! spacing towards the tip (edges r_k = r_h + (1 − r_h) sin(πk/2N)),
//! azimuth stations ψ_j = 2πj/N_ψ (one station when V_ip = 0, where the
//! rotor is axisymmetric), midpoint rule, times the blade count B and
//! averaged over azimuth:
//! T = ⟨Σ dT⟩, Q = ⟨Σ r dF_t⟩, H = ⟨Σ dF_t sin ψ⟩ (along −x_w),
//! Y = ⟨Σ dF_t cos ψ⟩ (along +y_w), M_r = ⟨Σ r dT sin ψ⟩ (about +x_w: the
//! advancing side lifts more, the disk rolls towards the retreating side),
//! M_p = −⟨Σ r dT cos ψ⟩ (about +y_w).
//!
//! **Tip loss.** F = (2/π) arccos(exp(−f)), f = B(1 − r/R)/(2 (r/R) sin φ̄),
//! with φ̄ = atan2(|V_ax + v₀|, Ω r) the station's azimuth-mean inflow angle.
//!
//! **Induced velocity.** v₀ solves T_BE(v₀) = T_mom(v₀), the blade-element
//! thrust against the momentum thrust of [`super::induced`] (Glauert with
//! the vortex-ring/windmill extension). The residual is solved by Newton's
//! method (the analytic derivative of both sides with respect to v₀, k_x
//! and F held at the iterate) inside a bracket that is kept for the whole
//! iteration: a Newton step that leaves the bracket, or a slope of the wrong
//! sign, is replaced by bisection. Convergence is |Δv₀| ≤ 10⁻⁹·max(1, |v₀|)
//! m/s; a solution that does not converge in [`MAX_ITERATIONS`] is an error,
//! never returned.

use super::geometry::PropellerGeometry;
use super::induced::momentum;
use super::polar::{wrap_pi, Airfoil};
use crate::loads::RotorLoads;

/// Dynamic viscosity of air [Pa·s] (ISA sea level), for the Reynolds number.
pub(crate) const AIR_VISCOSITY: f64 = 1.789e-5;
/// Iteration limit of the induced-velocity solution.
pub(crate) const MAX_ITERATIONS: usize = 100;

/// Calibration of the airfoil data per span-wise section (the paper's
/// "validation": lift and drag coefficients adjusted to measured thrust and
/// torque).
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    /// Lift scale factor k_L per section.
    pub lift_scale: Vec<f64>,
    /// Drag scale factor k_D per section.
    pub drag_scale: Vec<f64>,
    /// Zero-lift angle shift Δα₀ \[deg\] per section (added to β).
    pub alpha_shift_deg: Vec<f64>,
    /// What the factors were fitted to.
    pub fitted_to: String,
}

impl Calibration {
    /// No correction: all factors 1, no shift.
    pub fn identity(sections: usize) -> Calibration {
        Calibration {
            lift_scale: vec![1.0; sections],
            drag_scale: vec![1.0; sections],
            alpha_shift_deg: vec![0.0; sections],
            fitted_to: "uncalibrated".to_owned(),
        }
    }
}

/// Numbers of integration stations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Discretization {
    /// Radial stations (cosine-spaced towards the tip).
    pub radial: usize,
    /// Azimuth stations (used when V_ip > 0).
    pub azimuth: usize,
}

impl Discretization {
    /// Most radial stations a model (or a load-map file's metadata) may ask
    /// for: 50× the default, far finer than the polars' resolution.
    pub const MAX_RADIAL: usize = 1000;
    /// Most azimuth stations: a tenth of a degree.
    pub const MAX_AZIMUTH: usize = 3600;
}

impl Default for Discretization {
    /// 20 radial × 36 azimuth stations: the minimum; against a 4×
    /// finer integration in both directions thrust and torque agree within
    /// 1.5 % of their hover values (a test; 1.1 % for the hover torque, a
    /// bias the calibration, done with the same integration, absorbs).
    fn default() -> Self {
        Discretization {
            radial: 20,
            azimuth: 36,
        }
    }
}

/// The flight condition of one rotor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorCondition {
    /// Rotor speed Ω ≥ 0 [rad/s].
    pub omega: f64,
    /// In-plane inflow V_ip ≥ 0 [m/s].
    pub v_inplane: f64,
    /// Axial inflow V_ax [m/s], positive climbing.
    pub v_axial: f64,
    /// Air density ρ [kg/m³].
    pub rho: f64,
}

/// A converged blade-element solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorSolution {
    /// The six loads (reference spin, inflow-aligned frame).
    pub loads: RotorLoads,
    /// Mean induced velocity v₀ [m/s].
    pub induced_velocity: f64,
    /// Newton/bisection iterations used.
    pub iterations: usize,
}

#[derive(Debug, Clone, Copy)]
struct Station {
    r: f64,
    r_bar: f64,
    dr: f64,
    chord: f64,
    beta: f64,
    airfoil: usize,
    lift_scale: f64,
    drag_scale: f64,
    /// B(1 − r/R)/(2 r/R): the tip-loss exponent without 1/sin φ̄.
    tip_exponent: f64,
}

/// A propeller ready for blade-element solutions.
#[derive(Debug, Clone)]
pub struct BladeElementRotor {
    /// Geometry.
    pub geometry: PropellerGeometry,
    /// Airfoils referenced by the sections.
    pub airfoils: Vec<Airfoil>,
    /// Calibration per section.
    pub calibration: Calibration,
    /// Integration stations.
    pub discretization: Discretization,
    stations: Vec<Station>,
    azimuth: Vec<(f64, f64)>,
}

/// Sums over the elements for one v₀.
#[derive(Debug, Clone, Copy, Default)]
struct Sums {
    thrust: f64,
    dthrust: f64,
    torque: f64,
    h: f64,
    y: f64,
    roll: f64,
    pitch: f64,
}

/// The checks of [`BladeElementRotor::new`] that need no built airfoil:
/// the geometry, one calibration factor per section (positive, finite),
/// sections naming one of `n_airfoils` airfoils, and the discretization
/// within its bounds (sizes from a file are bounded before anything is
/// allocated from them). Cheap: a load-map reader runs them on every file
/// whose blade-element model it builds only on demand.
pub(crate) fn check_parts(
    geometry: &PropellerGeometry,
    n_airfoils: usize,
    calibration: &Calibration,
    discretization: Discretization,
) -> Result<(), String> {
    geometry.validate()?;
    let ns = geometry.sections.len();
    let name = &geometry.name;
    if calibration.lift_scale.len() != ns
        || calibration.drag_scale.len() != ns
        || calibration.alpha_shift_deg.len() != ns
    {
        return Err(format!(
            "propeller {name}: calibration has not one factor per section ({ns})"
        ));
    }
    let factors = calibration.lift_scale.iter().chain(&calibration.drag_scale);
    if factors.clone().any(|k| !(*k > 0.0 && k.is_finite()))
        || calibration.alpha_shift_deg.iter().any(|a| !a.is_finite())
    {
        return Err(format!(
            "propeller {name}: calibration factors must be positive and finite"
        ));
    }
    if let Some(s) = geometry.sections.iter().find(|s| s.airfoil >= n_airfoils) {
        return Err(format!(
            "propeller {name}: a section names airfoil {} of {}",
            s.airfoil, n_airfoils
        ));
    }
    if discretization.radial < 2 || discretization.azimuth < 4 {
        return Err("blade-element discretization needs at least 2 radial and 4 azimuth stations".to_owned());
    }
    // Sizes that come from a file are bounded before anything is
    // allocated from them (an allocation failure aborts the host).
    if discretization.radial > Discretization::MAX_RADIAL || discretization.azimuth > Discretization::MAX_AZIMUTH {
        return Err(format!(
            "blade-element discretization of {} radial × {} azimuth stations exceeds the limits {} × {}",
            discretization.radial,
            discretization.azimuth,
            Discretization::MAX_RADIAL,
            Discretization::MAX_AZIMUTH
        ));
    }
    Ok(())
}

impl BladeElementRotor {
    /// Build the model; checks that geometry, airfoils and calibration fit
    /// together.
    pub fn new(
        geometry: PropellerGeometry,
        airfoils: Vec<Airfoil>,
        calibration: Calibration,
        discretization: Discretization,
    ) -> Result<BladeElementRotor, String> {
        check_parts(&geometry, airfoils.len(), &calibration, discretization)?;
        let n = discretization.radial;
        let hub = geometry.r[0];
        let edge = |k: usize| hub + (1.0 - hub) * (std::f64::consts::FRAC_PI_2 * k as f64 / n as f64).sin();
        let stations = (0..n)
            .map(|k| {
                let (a, b) = (edge(k), edge(k + 1));
                let r_bar = 0.5 * (a + b);
                let (c, beta) = geometry.chord_and_beta(r_bar);
                let sec = geometry.section_at(r_bar);
                Station {
                    r: r_bar * geometry.radius,
                    r_bar,
                    dr: (b - a) * geometry.radius,
                    chord: c * geometry.radius,
                    beta: beta + calibration.alpha_shift_deg[sec].to_radians(),
                    airfoil: geometry.sections[sec].airfoil,
                    lift_scale: calibration.lift_scale[sec],
                    drag_scale: calibration.drag_scale[sec],
                    tip_exponent: geometry.blades as f64 * (1.0 - r_bar) / (2.0 * r_bar),
                }
            })
            .collect();
        let m = discretization.azimuth;
        let azimuth = (0..m)
            .map(|j| (2.0 * std::f64::consts::PI * j as f64 / m as f64).sin_cos())
            .collect();
        Ok(BladeElementRotor {
            geometry,
            airfoils,
            calibration,
            discretization,
            stations,
            azimuth,
        })
    }

    /// Element sums of one station (all blades, azimuth-averaged) for its
    /// induced velocity `v` [m/s], with the tip-loss factor F.
    fn station_sums(&self, st: &Station, c: &RotorCondition, v: f64, with_all: bool) -> (Sums, f64) {
        let y = c.v_axial + v;
        let axisymmetric = c.v_inplane == 0.0;
        let kx = if axisymmetric {
            0.0
        } else {
            c.v_inplane / (c.v_inplane.hypot(y) + y.abs())
        };
        let azimuth: &[(f64, f64)] = if axisymmetric { &[(0.0, 1.0)] } else { &self.azimuth };
        let weight = self.geometry.blades as f64 / azimuth.len() as f64;
        let ut0 = c.omega * st.r;
        let sin_phi_mean = y.abs().atan2(ut0).sin();
        let tip = if sin_phi_mean > 1e-12 {
            let f = st.tip_exponent / sin_phi_mean;
            std::f64::consts::FRAC_2_PI * (-f).exp().clamp(0.0, 1.0).acos()
        } else {
            1.0
        };
        let q = 0.5 * c.rho * st.chord * st.dr;
        let airfoil = &self.airfoils[st.airfoil];
        let re_factor = c.rho * st.chord / AIR_VISCOSITY;
        let mut s = Sums::default();
        for &(sin_psi, cos_psi) in azimuth {
            let ut = ut0 + c.v_inplane * sin_psi;
            let dv = 1.0 + kx * st.r_bar * cos_psi;
            let up = c.v_axial + v * dv;
            let w2 = ut * ut + up * up;
            if w2 == 0.0 {
                continue;
            }
            let w = w2.sqrt();
            let phi = up.atan2(ut);
            let alpha = wrap_pi(st.beta - phi);
            let co = airfoil.coefficients(alpha, re_factor * w);
            let cl = st.lift_scale * co.cl;
            let cd = st.drag_scale * co.cd;
            let g = cl * ut - cd * up;
            let dt = q * w * g;
            s.thrust += dt;
            let dcl = st.lift_scale * co.dcl;
            let dcd = st.drag_scale * co.dcd;
            s.dthrust += q / w * (up * g - dcl * ut * ut + dcd * ut * up - cd * w2) * dv;
            if with_all {
                let dft = q * w * (cl * up + cd * ut);
                s.torque += st.r * dft;
                if !axisymmetric {
                    s.h += dft * sin_psi;
                    s.y += dft * cos_psi;
                    s.roll += st.r * dt * sin_psi;
                    s.pitch -= st.r * dt * cos_psi;
                }
            }
        }
        s.thrust *= weight;
        s.dthrust *= weight;
        s.torque *= weight;
        s.h *= weight;
        s.y *= weight;
        s.roll *= weight;
        s.pitch *= weight;
        (s, tip)
    }

    /// The induced velocity of one annulus: blade-element thrust of the
    /// station = Glauert momentum thrust of its annulus,
    /// dT = 4πρ r dr · F · v·√(V_ip² + (V_ax + v)² + c v²).
    /// `guess` (e.g. the neighbouring map node's solution) only changes
    /// where the search starts, not the root it converges to.
    fn solve_station(&self, st: &Station, c: &RotorCondition, guess: Option<f64>) -> Result<(f64, usize), String> {
        let k = 4.0 * std::f64::consts::PI * c.rho * st.r * st.dr;
        let residual = |v: f64| {
            let (s, tip) = self.station_sums(st, c, v, false);
            let (m, dm, _) = momentum(v, c.v_axial, c.v_inplane);
            (s.thrust - k * tip * m, s.dthrust - k * tip * dm)
        };
        let start = guess.filter(|g| g.is_finite()).unwrap_or(0.0);
        let (r_start, dr_start) = residual(start);
        let mut iterations = 1;
        if r_start == 0.0 {
            return Ok((start, iterations));
        }
        // R decreases with v where the blades are not stalled: the root lies
        // on the side of increasing v when R > 0. Expand from `start` in that
        // direction until the sign changes.
        let sign = r_start.signum();
        let mut lo = start;
        let mut step = if guess.is_some() {
            0.05 * start.abs().max(0.2)
        } else {
            (r_start.abs() / k).sqrt().max(1e-3)
        };
        let mut hi;
        loop {
            hi = lo + sign * step;
            let (r, _) = residual(hi);
            iterations += 1;
            if r * sign <= 0.0 {
                break;
            }
            lo = hi;
            step *= 2.0;
            if iterations > 60 {
                return Err(format!("no bracket for the induced velocity at r/R = {:.3}", st.r_bar));
            }
        }
        // Safeguarded Newton (rtsafe): bisect when the Newton step leaves
        // the bracket or does not shrink faster than bisection would.
        let first = start - r_start / dr_start;
        let mut v = if lo == start && dr_start < 0.0 && (first - lo) * (first - hi) < 0.0 {
            first
        } else {
            0.5 * (lo + hi)
        };
        let mut last_step = (hi - lo).abs();
        while iterations < MAX_ITERATIONS {
            let (r, dr) = residual(v);
            iterations += 1;
            if r == 0.0 {
                return Ok((v, iterations));
            }
            if r * sign > 0.0 {
                lo = v;
            } else {
                hi = v;
            }
            let newton = v - r / dr;
            let fast = (newton - v).abs() < 0.5 * last_step;
            let next = if dr < 0.0 && fast && (newton - lo) * (newton - hi) < 0.0 {
                newton
            } else {
                0.5 * (lo + hi)
            };
            let step = (next - v).abs();
            last_step = step;
            v = next;
            let scale = v.abs().max(1.0);
            if step <= 1e-9 * scale || (hi - lo).abs() <= 1e-12 * scale {
                return Ok((v, iterations));
            }
        }
        Err(format!(
            "the induced velocity at r/R = {:.3} did not converge in {MAX_ITERATIONS} iterations",
            st.r_bar
        ))
    }

    /// Solve for the induced velocity of every annulus and the six loads.
    pub fn solve(&self, c: &RotorCondition) -> Result<RotorSolution, String> {
        self.solve_from(c, &mut Vec::new())
    }

    /// [`Self::solve`], starting each annulus' search from `guess[i]` when
    /// `guess` holds one value per station, and leaving the converged
    /// induced velocities in it (for the next, neighbouring condition). The
    /// result agrees with a cold start to the convergence tolerance
    /// (10⁻⁹ relative in v).
    pub fn solve_from(&self, c: &RotorCondition, guess: &mut Vec<f64>) -> Result<RotorSolution, String> {
        let bad = |what: &str| {
            format!(
                "blade-element solution for {}: {what} (Ω = {} rad/s, V_ip = {} m/s, V_ax = {} m/s, ρ = {} kg/m³)",
                self.geometry.name, c.omega, c.v_inplane, c.v_axial, c.rho
            )
        };
        if !(c.omega.is_finite() && c.v_inplane.is_finite() && c.v_axial.is_finite() && c.rho.is_finite()) {
            return Err(bad("non-finite condition"));
        }
        if c.omega < 0.0 || c.v_inplane < 0.0 || c.rho <= 0.0 {
            return Err(bad("Ω and V_ip must be non-negative and ρ positive"));
        }
        let mut total = Sums::default();
        let mut iterations = 0;
        let mut flow = 0.0;
        let mut area = 0.0;
        let warm = guess.len() == self.stations.len();
        if !warm {
            guess.clear();
            guess.resize(self.stations.len(), f64::NAN);
        }
        for (i, st) in self.stations.iter().enumerate() {
            let g = if warm { Some(guess[i]) } else { None };
            let (v, n) = self.solve_station(st, c, g).map_err(|e| bad(&e))?;
            guess[i] = v;
            iterations += n;
            let (s, _) = self.station_sums(st, c, v, true);
            total.thrust += s.thrust;
            total.torque += s.torque;
            total.h += s.h;
            total.y += s.y;
            total.roll += s.roll;
            total.pitch += s.pitch;
            flow += v * st.r * st.dr;
            area += st.r * st.dr;
        }
        let loads = RotorLoads {
            thrust: total.thrust,
            h_force: total.h,
            side_force: total.y,
            torque: total.torque,
            roll_moment: total.roll,
            pitch_moment: total.pitch,
        };
        let v0 = flow / area;
        let all = [
            loads.thrust,
            loads.h_force,
            loads.side_force,
            loads.torque,
            loads.roll_moment,
            loads.pitch_moment,
        ];
        if all.iter().any(|x| !x.is_finite()) || !v0.is_finite() {
            return Err(bad("non-finite loads"));
        }
        Ok(RotorSolution {
            loads,
            induced_velocity: v0,
            iterations,
        })
    }
}
