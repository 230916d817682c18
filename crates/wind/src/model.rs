//! Wind.fmu's model (docs/ARCHITECTURE.md §14): the parameters of the four
//! components, the altitude input, the turbulence on its fixed internal
//! grid and the outputs at the last communication point.
//!
//! **Time.** The wind is sampled on the grid t_k = t_0 + k·`internal_step`
//! (t_0 the start time). After fmi2DoStep(t, h) the model has taken
//! k(t + h) internal steps ([`Wind::grid_steps`]): the whole internal steps
//! that fall in [t_0, t + h], the remainder t + h − t_k carried to the next
//! step. So any positive step is taken, whatever rounding the host's time
//! grid has (a last step of 1e-13 s, steps that sum 0.01 ten times), and
//! **the outputs at a communication point T depend on T alone, not on how
//! the host chopped [t_0, T]** (for the same altitude over each internal
//! step): the same bits at the same T whether the host steps 1 ms,
//! 0.9999999 ms plus remainders, or 10 ms. The altitude input is held over
//! the step (the value set before it); the outputs change only when a grid
//! point is crossed, to the wind at t_k for that altitude, and do not
//! change until the next one (a sample and hold at `internal_step`; no
//! direct feedthrough).

use std::path::Path;

use fmi_export::logging::ModelLog;
use fmi_export::FmuModel;
use serde::{Deserialize, Serialize};

use crate::dryden::{Scales, Turbulence};
use crate::{dryden, gust, shear, steady};

/// The most internal steps one fmi2DoStep takes (about a second of CPU): a
/// longer step is refused rather than hanging the importer.
pub(crate) const MAX_SUBSTEPS: f64 = 1e7;

/// How far before a grid point \[internal steps\] a communication point
/// still counts as on it: k(T) = ⌊(T − t_0)/`internal_step` + `GRID_SLACK`⌋.
/// A host that sums its steps (t += h) drifts from the exact n·h by its
/// rounding: 1.1e-10 internal steps after 2000 steps of 1 ms, 1.7e-5 after
/// 10⁶ (measured), so that a point meant to be a grid point may lie a hair
/// before it; 10⁻³ covers 10⁶ such steps 60-fold. What it costs: a point
/// up to a thousandth of an internal step (1 µs at 1 ms) early samples the
/// grid point, far below the turbulence's time scales (L/V ≥ 10 ms within
/// the parameters' bounds: L_w = 10 ft at V = 300 m/s).
pub const GRID_SLACK: f64 = 1e-3;

/// One knot \[m/s\].
pub(crate) const KNOT: f64 = 1852.0 / 3600.0;
/// W20 of light turbulence, 15 kt \[m/s\] (MIL-F-8785C §3.7.3.4: 30 kt
/// moderate, 45 kt severe).
pub(crate) const LIGHT_W20: f64 = 15.0 * KNOT;
/// The bound of each output wind component \[m/s\]: Quadrotor.fmu's range
/// of its wind inputs. The components' parameter bounds keep the sum below
/// it but for a turbulence excursion of more than 15 σ; such a sum is
/// clamped, with a warning.
pub(crate) const WIND_RANGE: f64 = 250.0;

/// The highest mean wind the shear profile may reach \[m/s\] (as
/// `wind_speed`'s bound).
pub(crate) const MAX_MEAN_SPEED: f64 = 100.0;

/// The outputs at one communication point.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    /// The wind velocity (NED) \[m/s\]: the sum of the components.
    pub wind: [f64; 3],
    /// The mean wind speed at the altitude (steady wind with shear) \[m/s\].
    pub mean_speed: f64,
    /// The discrete gust's speed \[m/s\].
    pub gust_speed: f64,
    /// The turbulence (u along the mean wind, v across it to the right,
    /// w down) \[m/s\].
    pub turbulence: [f64; 3],
    /// The turbulence scales at the altitude.
    pub sigma_u: f64,
    /// σ_w \[m/s\].
    pub sigma_w: f64,
    /// L_u = L_v \[m\].
    pub length_u: f64,
    /// L_w \[m\].
    pub length_w: f64,
}

/// The parameters of the four components (documented in the variable
/// table, the crate's `interface` module; every one `fixed`: set before
/// initialization).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[allow(missing_docs)] // the fields are the table's variables, described there
pub struct WindParameters {
    // ----- steady wind and shear -----
    pub steady_wind: bool,
    pub wind_speed: f64,
    pub wind_direction: f64,
    pub reference_height: f64,
    pub wind_shear: bool,
    pub roughness_length: f64,
    // ----- discrete gust -----
    pub gust: bool,
    pub gust_amplitude: f64,
    pub gust_length: f64,
    pub gust_start: f64,
    pub gust_direction: f64,
    pub gust_elevation: f64,
    // ----- turbulence -----
    pub turbulence: bool,
    pub turbulence_w20: f64,
    pub airspeed: f64,
    pub seed: i32,
    pub internal_step: f64,
}

impl Default for WindParameters {
    fn default() -> Self {
        WindParameters {
            // light conditions (MIL-F-8785C: W20 = 15 kt) with their mean
            // wind: 7.7 m/s at 20 ft from the north, 11 m/s at 50 m
            steady_wind: true,
            wind_speed: LIGHT_W20,
            wind_direction: 0.0,
            reference_height: 20.0 * dryden::FT,
            wind_shear: true,
            roughness_length: 0.15 * dryden::FT,
            gust: false,
            gust_amplitude: 3.0,
            gust_length: 20.0,
            gust_start: 1.0,
            gust_direction: 0.0,
            gust_elevation: 0.0,
            turbulence: true,
            turbulence_w20: LIGHT_W20,
            airspeed: 10.0,
            seed: 1,
            internal_step: 1e-3,
        }
    }
}

/// The model: the parameters, the input, the state and the outputs. The
/// state is the model's own: a host reaches it through the variable table
/// (fmi2Set/Get) and the FMU state; Rust code through the accessors below.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Wind {
    /// The parameters (first in the saved FMU state, as they were declared
    /// before the input).
    pub(crate) parameters: WindParameters,
    /// The input `altitude` \[m\].
    pub(crate) altitude: f64,
    /// The start time t_0 of the internal grid \[s\].
    pub(crate) start_time: f64,
    /// Internal steps taken since t_0: k(T) of the last communication point
    /// T. The remainder T − t_k is not stored: the next step counts from the
    /// time the host passes ([`Wind::substeps`]), and a saved FMU state
    /// holds T beside k.
    pub(crate) steps: u64,
    /// The noise generator and the filter states.
    pub(crate) turb: Turbulence,
    /// The altitude the outputs were evaluated at \[m\].
    pub(crate) evaluated_altitude: f64,
    /// Latched: the altitude left the turbulence model's range once
    /// (warned once per run).
    pub(crate) warned_altitude: bool,
    /// The outputs at the last communication point (recomputed on restore,
    /// not trusted).
    pub(crate) out: Outputs,
}

impl Default for Wind {
    fn default() -> Self {
        Wind::new(WindParameters::default())
    }
}

/// The generator seed of the Integer parameter `seed`.
fn seed_bits(seed: i32) -> u64 {
    u64::from(seed as u32)
}

impl WindParameters {
    /// The parameters as a whole (what no single setter can check): the
    /// roughness length below the log law's lowest height, the sheared wind
    /// within `MAX_MEAN_SPEED` (100 m/s) at 1000 ft, a positive internal step.
    pub fn check(&self) -> Result<(), String> {
        if self.roughness_length >= shear::H_MIN {
            return Err(format!(
                "roughness_length = {} m must be below the log law's lowest height 3 ft = {} m",
                self.roughness_length,
                shear::H_MIN
            ));
        }
        let top = shear::log_law(
            self.wind_speed,
            self.reference_height,
            self.roughness_length,
            shear::H_MAX,
        );
        if self.steady_wind && self.wind_shear && top > MAX_MEAN_SPEED {
            return Err(format!(
                "the sheared wind reaches {top} m/s at 1000 ft, more than {MAX_MEAN_SPEED} m/s: \
                 wind_speed = {} m/s at reference_height = {} m over roughness_length = {} m",
                self.wind_speed, self.reference_height, self.roughness_length
            ));
        }
        if !(self.internal_step > 0.0 && self.internal_step.is_finite()) {
            return Err(format!("internal_step = {} s must be positive", self.internal_step));
        }
        Ok(())
    }
}

impl Wind {
    /// A model of `parameters`, before initialization: the altitude input
    /// 50 m, the outputs zero until fmi2ExitInitializationMode (or
    /// [`FmuModel::exit_initialization`]) seeds the turbulence and
    /// evaluates them.
    pub fn new(parameters: WindParameters) -> Wind {
        let turb = Turbulence::new(seed_bits(parameters.seed));
        Wind {
            parameters,
            altitude: 50.0,
            start_time: 0.0,
            steps: 0,
            turb,
            evaluated_altitude: 50.0,
            warned_altitude: false,
            out: Outputs::default(),
        }
    }

    /// The parameters.
    pub fn parameters(&self) -> &WindParameters {
        &self.parameters
    }

    /// The parameters, to change before initialization (they are `fixed`:
    /// what a host could not change through fmi2Set afterwards, Rust code
    /// should not either).
    pub fn parameters_mut(&mut self) -> &mut WindParameters {
        &mut self.parameters
    }

    /// The input `altitude` \[m\].
    pub fn altitude(&self) -> f64 {
        self.altitude
    }

    /// Set the input `altitude` \[m\]: held over the next step.
    pub fn set_altitude(&mut self, altitude: f64) {
        self.altitude = altitude;
    }

    /// The outputs at the last communication point.
    pub fn outputs(&self) -> &Outputs {
        &self.out
    }

    /// k(T): the internal steps taken from t_0 to the last communication
    /// point T.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// k(T): the internal steps from t_0 to the communication point `t`
    /// \[s\], ⌊(t − t_0)/`internal_step` + [`GRID_SLACK`]⌋ (0 before t_0).
    /// A function of `t` alone: this is what makes the outputs at `t`
    /// independent of the host's steps before it.
    fn grid_steps(&self, t: f64) -> f64 {
        ((t - self.start_time) / self.parameters.internal_step + GRID_SLACK)
            .floor()
            .max(0.0)
    }

    /// The internal steps fmi2DoStep(`time`, `h`) takes: those from the last
    /// grid point reached to k(`time` + `h`), none when the step ends before
    /// the next grid point (its remainder is carried), or why the step is
    /// refused (more than [`MAX_SUBSTEPS`]: it would hang the host).
    fn substeps(&self, time: f64, h: f64) -> Result<u64, String> {
        let target = self.grid_steps(time + h);
        // a host time a hair behind ours (the export layer allows 1e-9
        // relative) never steps the grid back
        let n = (target - self.steps as f64).max(0.0);
        if n > MAX_SUBSTEPS {
            return Err(format!(
                "communicationStepSize = {h} s from t = {time} s is {n:e} internal steps of internal_step = {} s, more than the {MAX_SUBSTEPS:e} one step may take",
                self.parameters.internal_step
            ));
        }
        Ok(n as u64)
    }

    /// The turbulence scales at altitude `h`.
    fn scales(&self, h: f64) -> Scales {
        Scales::at(h, self.parameters.turbulence_w20)
    }

    /// The outputs at time `t` and altitude `h` from the current state.
    fn evaluate(&self, t: f64, h: f64) -> Outputs {
        let p = &self.parameters;
        let mean_speed = match (p.steady_wind, p.wind_shear) {
            (false, _) => 0.0,
            (true, false) => p.wind_speed,
            (true, true) => shear::log_law(p.wind_speed, p.reference_height, p.roughness_length, h),
        };
        let mut wind = steady::velocity(mean_speed, p.wind_direction);
        let gust_speed = if p.gust {
            gust::one_minus_cosine(p.gust_amplitude, p.gust_length, p.gust_start, p.airspeed, t)
        } else {
            0.0
        };
        let gd = gust::direction(p.gust_direction, p.gust_elevation);
        for (w, d) in wind.iter_mut().zip(gd) {
            *w += gust_speed * d;
        }
        let s = self.scales(h);
        let turbulence = if p.turbulence { self.turb.velocity(&s) } else { [0.0; 3] };
        // u along the mean wind's direction, v 90° to its right, w down
        let [xn, xe] = steady::to_direction(p.wind_direction);
        wind[0] += turbulence[0] * xn - turbulence[1] * xe;
        wind[1] += turbulence[0] * xe + turbulence[1] * xn;
        wind[2] += turbulence[2];
        for w in &mut wind {
            *w = w.clamp(-WIND_RANGE, WIND_RANGE);
        }
        Outputs {
            wind,
            mean_speed,
            gust_speed,
            turbulence,
            sigma_u: if p.turbulence { s.sigma_u } else { 0.0 },
            sigma_w: if p.turbulence { s.sigma_w } else { 0.0 },
            length_u: s.l_u,
            length_w: s.l_w,
        }
    }

    /// The time of internal grid point `k`.
    fn grid_time(&self, k: u64) -> f64 {
        self.start_time + k as f64 * self.parameters.internal_step
    }

    fn warn_altitude(&mut self, h: f64, log: &mut dyn ModelLog) {
        if !self.parameters.turbulence || self.warned_altitude || (dryden::H_MIN..=dryden::H_MAX).contains(&h) {
            return;
        }
        self.warned_altitude = true;
        log.warning(&format!(
            "altitude {h} m is outside the low-altitude Dryden model's [{}, {}] m (10 to 1000 ft): \
             the scales and intensities of the nearer bound are used (warned once per run)",
            dryden::H_MIN,
            dryden::H_MAX
        ));
    }
}

impl FmuModel for Wind {
    const MODEL_IDENTIFIER: &'static str = "Wind";
    const DESCRIPTION: &'static str = "Wind: steady wind with log-law shear, a 1-cosine gust and seeded Dryden turbulence (MIL-F-8785C low altitude), named after Quadrotor.fmu's wind inputs";

    fn interface() -> &'static fmi_export::Interface<Self> {
        crate::interface::interface()
    }

    fn instantiate(_resources: Option<&Path>, _log: &mut dyn ModelLog) -> Result<Self, String> {
        Ok(Wind::default())
    }

    /// Check the parameters, seed the generator, draw the filter states
    /// from their stationary distribution and set the outputs at t_0.
    fn exit_initialization(&mut self, start_time: f64, log: &mut dyn ModelLog) -> Result<(), String> {
        Self::interface().table.check_values(self)?;
        self.parameters.check()?;
        self.start_time = start_time;
        self.steps = 0;
        self.turb = Turbulence::new(seed_bits(self.parameters.seed));
        self.warned_altitude = false;
        let h = self.altitude;
        self.warn_altitude(h, log);
        self.evaluated_altitude = h;
        self.out = self.evaluate(start_time, h);
        let p = &self.parameters;
        log.event(&format!(
            "wind: steady {} ({} m/s from {} rad, shear {}), gust {}, turbulence {} (W20 {} m/s, V {} m/s, seed {}, internal step {} s)",
            p.steady_wind,
            p.wind_speed,
            p.wind_direction,
            p.wind_shear,
            p.gust,
            p.turbulence,
            p.turbulence_w20,
            p.airspeed,
            p.seed,
            p.internal_step
        ));
        Ok(())
    }

    fn do_step(&mut self, time: f64, h: f64, log: &mut dyn ModelLog) -> Result<(), String> {
        let n = self.substeps(time, h)?;
        if n == 0 {
            // no grid point in (t_k, time + h]: the remainder grows, the
            // outputs hold
            return Ok(());
        }
        let alt = self.altitude;
        let steps = self
            .steps
            .checked_add(n)
            .ok_or("the internal step counter would overflow")?;
        if self.parameters.turbulence {
            let s = self.scales(alt);
            for _ in 0..n {
                self.turb
                    .step(self.parameters.internal_step, self.parameters.airspeed, &s);
            }
        }
        self.steps = steps;
        self.warn_altitude(alt, log);
        self.evaluated_altitude = alt;
        // the grid time t_k, not time + h: the same point whatever the steps
        self.out = self.evaluate(self.grid_time(steps), alt);
        if self.out.wind.iter().any(|w| w.abs() >= WIND_RANGE) {
            log.warning(&format!(
                "t = {} s: the wind {:?} m/s is clamped to the plant's range ±{WIND_RANGE} m/s",
                self.grid_time(steps),
                self.out.wind
            ));
        }
        Ok(())
    }

    /// The whole model.
    type State = Wind;

    fn save_state(&self) -> Wind {
        self.clone()
    }

    fn restore_state(&mut self, saved: Wind) -> Result<(), String> {
        // a state buffer is input from outside, like fmi2SetReal
        Self::interface().table.check_values(&saved)?;
        saved.parameters.check()?;
        saved.turb.check()?;
        if !(saved.start_time.is_finite() && saved.evaluated_altitude.is_finite()) {
            return Err(format!(
                "the saved start time {} s or altitude {} m is not finite",
                saved.start_time, saved.evaluated_altitude
            ));
        }
        *self = saved;
        // the outputs follow from the state: recomputed, not trusted
        self.out = self.evaluate(self.grid_time(self.steps), self.evaluated_altitude);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi_export::logging::MemoryLog;

    /// The default model, initialized and 20 ms into its run.
    fn running() -> Wind {
        let mut m = Wind::default();
        let mut log = MemoryLog::default();
        m.exit_initialization(0.0, &mut log).unwrap();
        for k in 0..20 {
            m.do_step(k as f64 * 1e-3, 1e-3, &mut log).unwrap();
        }
        m
    }

    #[test]
    fn a_restored_state_recomputes_its_outputs_and_a_corrupt_one_is_refused() {
        let m = running();
        // the outputs are recomputed from the state, not trusted
        let mut saved = m.save_state();
        saved.out.wind = [0.0; 3];
        let mut restored = Wind::default();
        restored.restore_state(saved).unwrap();
        assert_eq!(restored, m);
        // a corrupt state is refused, naming what is wrong
        let mut bad = m.clone();
        bad.turb.noise.s = [0; 4];
        let e = Wind::default().restore_state(bad).unwrap_err();
        assert!(e.contains("all zero"), "{e}");
        let mut bad = m.clone();
        bad.turb.w.a[1] = f64::NAN;
        let e = Wind::default().restore_state(bad).unwrap_err();
        assert!(e.contains("not finite"), "{e}");
        let mut bad = m;
        bad.start_time = f64::INFINITY;
        let e = Wind::default().restore_state(bad).unwrap_err();
        assert!(e.contains("start time") && e.contains("not finite"), "{e}");
    }
}
