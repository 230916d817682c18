//! An in-process co-simulation of two FMU models — a plant and its
//! controller — through their [`FmuModel`] implementations: the same code
//! the FMUs run, without the C ABI and without the archives.
//!
//! The two models meet only through their variable tables, as they do in
//! any importer: at construction every Real output of one model whose name
//! is a Real input of the other becomes a connection, read by the output's
//! getter and written by the input's setter (which validates it). Nothing
//! here reads a model's fields; the operator inputs and the figures are set
//! and read by variable name ([`ClosedLoop::set_controller`],
//! [`ClosedLoop::plant_output`]).
//!
//! The pair is stepped as a Gauss–Seidel master does: at each communication
//! point t the plant's outputs are passed to the controller, the controller
//! steps (its commands computed from the measurements at t), its outputs are
//! passed to the plant, and the plant steps over [t, t + h]. Time is
//! t = k·h from the step index, never accumulated. This is exactly what the
//! master of `cosim` ([`cosim::System`]) does with `algorithm = "gauss-seidel"` and
//! the controller listed first; `fmu-tests/` checks that the packaged FMUs
//! give the same figures.
//!
//! [`run_manoeuvre`] flies the evaluation manoeuvre of docs/ARCHITECTURE.md
//! §6 with the quadrotor and its autopilot.

use fmi_export::logging::MemoryLog;
use fmi_export::variables::{Access, Causality, Setter};
use fmi_export::FmuModel;
use quadrotor_autopilot::Autopilot;
use quadrotor_plant::Quadrotor;

use conventions::wrap_angle;
use cosim::ise_trapezoid;

/// The getter of `M`'s Real variable `name`.
pub(crate) fn real_getter<M: FmuModel>(name: &str) -> Result<fn(&M) -> f64, String> {
    match M::interface().table.by_name(name).map(|v| &v.access) {
        Some(Access::Real { get, .. }) => Ok(*get),
        Some(_) => Err(format!("{}: '{name}' is not a Real variable", M::MODEL_IDENTIFIER)),
        None => Err(format!("{}: no variable named '{name}'", M::MODEL_IDENTIFIER)),
    }
}

/// The setter of `M`'s settable Real variable `name`.
pub(crate) fn real_setter<M: FmuModel>(name: &str) -> Result<Setter<M, f64>, String> {
    match M::interface().table.by_name(name).map(|v| &v.access) {
        Some(Access::Real { set: Some(set), .. }) => Ok(*set),
        Some(Access::Real { set: None, .. }) => Err(format!("{}: '{name}' cannot be set", M::MODEL_IDENTIFIER)),
        Some(_) => Err(format!("{}: '{name}' is not a Real variable", M::MODEL_IDENTIFIER)),
        None => Err(format!("{}: no variable named '{name}'", M::MODEL_IDENTIFIER)),
    }
}

/// Read `M`'s Real variable `name` (through its table).
pub fn get_real<M: FmuModel>(model: &M, name: &str) -> Result<f64, String> {
    Ok(real_getter::<M>(name)?(model))
}

/// Set `M`'s Real variable `name` (through its table, with its validation).
pub fn set_real<M: FmuModel>(model: &mut M, name: &str, value: f64) -> Result<(), String> {
    real_setter::<M>(name)?(model, value).map_err(|e| format!("{}: {name} = {value}: {e}", M::MODEL_IDENTIFIER))
}

/// One connection: an output of `A` to the input of `B` of the same name.
struct Link<A, B> {
    name: &'static str,
    get: fn(&A) -> f64,
    set: Setter<B, f64>,
}

/// Every Real output of `A` whose name is a Real input of `B`.
fn links<A: FmuModel, B: FmuModel>() -> Vec<Link<A, B>> {
    let inputs = &B::interface().table;
    A::interface()
        .table
        .all()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .filter_map(|out| {
            let Access::Real { get, .. } = out.access else {
                return None;
            };
            let input = inputs.by_name(out.name).filter(|i| i.causality == Causality::Input)?;
            let Access::Real { set: Some(set), .. } = input.access else {
                return None;
            };
            Some(Link {
                name: out.name,
                get,
                set,
            })
        })
        .collect()
}

fn pass<A: FmuModel, B: FmuModel>(
    links: &[Link<A, B>],
    from: &A,
    to: &mut B,
    offset: impl Fn(&str) -> f64,
) -> Result<(), String> {
    for l in links {
        let x = (l.get)(from) + offset(l.name);
        (l.set)(to, x).map_err(|e| {
            format!(
                "connection {}.{} -> {}.{}: {e}",
                A::MODEL_IDENTIFIER,
                l.name,
                B::MODEL_IDENTIFIER,
                l.name
            )
        })?;
    }
    Ok(())
}

/// A plant and its controller, connected by variable name.
pub struct ClosedLoop<P: FmuModel, C: FmuModel> {
    plant: P,
    controller: C,
    /// Communication step \[s\].
    h: f64,
    /// Steps taken.
    steps: u64,
    /// Added to the controller's output of each named connection on its way
    /// to the plant ([`ClosedLoop::set_command_offsets`]).
    command_offset: Vec<(String, f64)>,
    to_controller: Vec<Link<P, C>>,
    to_plant: Vec<Link<C, P>>,
    log: MemoryLog,
}

impl<P: FmuModel, C: FmuModel> ClosedLoop<P, C> {
    /// Initialize both models (their parameters already set) and pass the
    /// plant's initial outputs to the controller before it initializes.
    pub fn new(mut plant: P, mut controller: C, h: f64) -> Result<Self, String> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(format!("communication step h = {h} s must be positive"));
        }
        let mut log = MemoryLog::default();
        let to_controller = links::<P, C>();
        let to_plant = links::<C, P>();
        if to_controller.is_empty() || to_plant.is_empty() {
            return Err(format!(
                "{} and {} share no output/input names in one direction: nothing to close the loop with",
                P::MODEL_IDENTIFIER,
                C::MODEL_IDENTIFIER
            ));
        }
        plant.exit_initialization(0.0, &mut log)?;
        pass(&to_controller, &plant, &mut controller, |_| 0.0)?;
        controller.exit_initialization(0.0, &mut log)?;
        Ok(ClosedLoop {
            plant,
            controller,
            h,
            steps: 0,
            command_offset: Vec::new(),
            to_controller,
            to_plant,
            log,
        })
    }

    /// Current time \[s\].
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.h
    }

    /// Communication steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Add `offset` to the controller's output of each named connection on
    /// its way to the plant, from the next step on (a disturbance, e.g.
    /// `("omega_cmd_1", 40.0)` rad/s; none by default).
    pub fn set_command_offsets(&mut self, offsets: Vec<(String, f64)>) {
        self.command_offset = offsets;
    }

    /// One communication step of the pair.
    pub fn step(&mut self) -> Result<(), String> {
        let t = self.time();
        pass(&self.to_controller, &self.plant, &mut self.controller, |_| 0.0)?;
        self.controller.do_step(t, self.h, &mut self.log)?;
        let offsets = &self.command_offset;
        let offset = |name: &str| offsets.iter().filter(|(n, _)| n == name).map(|(_, x)| x).sum::<f64>();
        pass(&self.to_plant, &self.controller, &mut self.plant, offset)?;
        self.plant.do_step(t, self.h, &mut self.log)?;
        self.steps += 1;
        Ok(())
    }

    /// A Real variable of the plant, by name.
    pub fn plant_output(&self, name: &str) -> Result<f64, String> {
        get_real(&self.plant, name)
    }

    /// A Real variable of the controller, by name.
    pub fn controller_output(&self, name: &str) -> Result<f64, String> {
        get_real(&self.controller, name)
    }

    /// Set a Real input (or tunable parameter) of the controller, by name:
    /// the operator's references.
    pub fn set_controller(&mut self, name: &str, value: f64) -> Result<(), String> {
        set_real(&mut self.controller, name, value)
    }

    /// Set a Real input of the plant that the loop does not connect, by
    /// name (a fault, e.g. `prop_off_1`); a connected input is overwritten
    /// by the controller at the next step.
    pub fn set_plant(&mut self, name: &str, value: f64) -> Result<(), String> {
        set_real(&mut self.plant, name, value)
    }
}

/// The quadrotor flown by its autopilot.
pub type QuadrotorLoop = ClosedLoop<Quadrotor, Autopilot>;

impl QuadrotorLoop {
    /// Altitude h \[m\] (the plant's `altitude`).
    pub fn altitude(&self) -> f64 {
        get_real(&self.plant, "altitude").expect("the plant has an altitude output")
    }

    /// Horizontal speed √(v_n² + v_e²) [m/s].
    pub fn horizontal_speed(&self) -> f64 {
        let v = |n| get_real(&self.plant, n).expect("the plant has NED velocity outputs");
        v("v_n").hypot(v("v_e"))
    }
}

/// The attitude references of the evaluation manoeuvre (docs/ARCHITECTURE.md
/// §6) \[rad\] at time t \[s\] (φ_ref = θ_ref): 0 until 2 s, a 1 s ramp to 45°,
/// held for 10 s, a 1 s ramp back to 0 (3–13 s hold, 13–14 s ramp down).
pub fn manoeuvre_reference(t: f64) -> f64 {
    let peak = std::f64::consts::FRAC_PI_4;
    if t <= 2.0 {
        0.0
    } else if t < 3.0 {
        peak * (t - 2.0)
    } else if t <= 13.0 {
        peak
    } else if t < 14.0 {
        peak * (14.0 - t)
    } else {
        0.0
    }
}

/// Duration of the evaluation manoeuvre \[s\].
pub const MANOEUVRE_DURATION: f64 = 40.0;

/// Figures of one run of the evaluation manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ManoeuvreResult {
    /// ISE_h = ∫(h − h_hold)² dt [m²·s] (trapezoid rule, [`ise_trapezoid`]).
    pub ise_altitude: f64,
    /// ISE_ψ = ∫ wrap(ψ − ψ_ref)² dt [rad²·s].
    pub ise_azimuth: f64,
    /// Largest |h − h_hold| \[m\].
    pub max_altitude_error: f64,
    /// Largest |ψ − ψ_ref| \[rad\].
    pub max_azimuth_error: f64,
    /// Peak horizontal speed [m/s].
    pub peak_speed: f64,
    /// Peak inclination γ \[rad\].
    pub peak_inclination: f64,
    /// Share of the steps with at least one rotor command at its limit.
    pub saturated_fraction: f64,
    /// Altitude and azimuth errors at the end \[m\], \[rad\].
    pub final_errors: (f64, f64),
}

/// Run the evaluation manoeuvre (docs/ARCHITECTURE.md §6) in-process with
/// `plant` (its rotor data loaded) and `autopilot` (its parameters set):
/// hover at 50 m, ψ = 0, attitude mode, communication step `h`; `enhanced`
/// turns both enhancement switches on (every gain shared with the basic
/// autopilot). Parameters are set by name through the variable tables.
pub fn run_manoeuvre(
    mut plant: Quadrotor,
    mut autopilot: Autopilot,
    enhanced: bool,
    h: f64,
) -> Result<ManoeuvreResult, String> {
    set_real(&mut plant, "z0", -50.0)?;
    set_by_name(&mut autopilot, "mode", Value::Integer(1))?;
    set_by_name(&mut autopilot, "enhanced_altitude", Value::Boolean(enhanced))?;
    set_by_name(&mut autopilot, "enhanced_azimuth", Value::Boolean(enhanced))?;
    let omega_min = get_real(&autopilot, "omega_min")?;
    let omega_max = get_real(&autopilot, "omega_max")?;
    let mut cl = ClosedLoop::new(plant, autopilot, h)?;
    let h_hold = cl.altitude();
    let psi_ref = 0.0;
    let n = (MANOEUVRE_DURATION / h).round() as u64;
    let sample = |cl: &QuadrotorLoop| -> Result<[f64; 4], String> {
        Ok([
            cl.altitude() - h_hold,
            wrap_angle(cl.plant_output("psi")? - psi_ref),
            cl.horizontal_speed(),
            cl.plant_output("inclination")?,
        ])
    };
    let mut t = vec![0.0];
    let first = sample(&cl)?;
    let (mut eh, mut epsi) = (vec![first[0]], vec![first[1]]);
    let (mut peak_speed, mut peak_inclination) = (first[2], first[3]);
    let mut saturated = 0u64;
    for _ in 0..n {
        let a = manoeuvre_reference(cl.time());
        cl.set_controller("phi_ref", a)?;
        cl.set_controller("theta_ref", a)?;
        cl.set_controller("psi_ref", psi_ref)?;
        cl.step()?;
        let mut clamped = false;
        for name in ["omega_cmd_1", "omega_cmd_2", "omega_cmd_3", "omega_cmd_4"] {
            let o = cl.controller_output(name)?;
            clamped |= o <= omega_min || o >= omega_max;
        }
        saturated += clamped as u64;
        let s = sample(&cl)?;
        t.push(cl.time());
        eh.push(s[0]);
        epsi.push(s[1]);
        peak_speed = peak_speed.max(s[2]);
        peak_inclination = peak_inclination.max(s[3]);
    }
    Ok(ManoeuvreResult {
        ise_altitude: ise_trapezoid(&t, &eh),
        ise_azimuth: ise_trapezoid(&t, &epsi),
        max_altitude_error: cosim::peak_abs(&eh),
        max_azimuth_error: cosim::peak_abs(&epsi),
        peak_speed,
        peak_inclination,
        saturated_fraction: saturated as f64 / n as f64,
        final_errors: (*eh.last().expect("samples"), *epsi.last().expect("samples")),
    })
}

/// A typed value for [`set_by_name`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// fmi2Real.
    Real(f64),
    /// fmi2Integer (and Enumeration).
    Integer(i32),
    /// fmi2Boolean.
    Boolean(bool),
}

/// Set any non-String variable of `M` by name through its table.
pub fn set_by_name<M: FmuModel>(model: &mut M, name: &str, value: Value) -> Result<(), String> {
    let v = M::interface()
        .table
        .by_name(name)
        .ok_or_else(|| format!("{}: no variable named '{name}'", M::MODEL_IDENTIFIER))?;
    let r = match (&v.access, value) {
        (Access::Real { set: Some(s), .. }, Value::Real(x)) => s(model, x),
        (Access::Integer { set: Some(s), .. }, Value::Integer(x)) => s(model, x),
        (Access::Enumeration { ty, set: Some(s), .. }, Value::Integer(x)) => match ty.item(x) {
            Some(_) => s(model, x),
            None => Err(format!("{x} is not an item of {} ({})", ty.name, ty.listing())),
        },
        (Access::Boolean { set: Some(s), .. }, Value::Boolean(x)) => s(model, x),
        _ => Err(format!("it is not a settable variable of type {value:?}")),
    };
    r.map_err(|e| format!("{}: {name}: {e}", M::MODEL_IDENTIFIER))
}

/// Set a non-String variable of `M` by name from a TOML value (a
/// command line's `--set`): a Real takes a float or an integer, an Integer
/// or Enumeration an integer, a Boolean `true`/`false`; anything else is
/// refused naming the variable and its type.
pub fn set_toml<M: FmuModel>(model: &mut M, name: &str, value: &toml::Value) -> Result<(), String> {
    let v = M::interface()
        .table
        .by_name(name)
        .ok_or_else(|| format!("{}: no variable named '{name}'", M::MODEL_IDENTIFIER))?;
    let typed = match (&v.access, value) {
        (Access::Real { .. }, toml::Value::Float(x)) => Value::Real(*x),
        (Access::Real { .. }, toml::Value::Integer(x)) => Value::Real(*x as f64),
        (Access::Integer { .. } | Access::Enumeration { .. }, toml::Value::Integer(x)) => {
            Value::Integer(i32::try_from(*x).map_err(|_| format!("{name}: {x} is not a 32-bit integer"))?)
        }
        (Access::Boolean { .. }, toml::Value::Boolean(b)) => Value::Boolean(*b),
        (a, x) => {
            return Err(format!(
                "{}: {name} is {} and cannot take a {}",
                M::MODEL_IDENTIFIER,
                match a {
                    Access::Real { .. } => "a Real",
                    Access::Integer { .. } => "an Integer",
                    Access::Enumeration { .. } => "an Enumeration",
                    Access::Boolean { .. } => "a Boolean",
                    _ => "a String",
                },
                x.type_str()
            ))
        }
    };
    set_by_name(model, name, typed)
}

/// The comparison table of the evaluation (basic vs enhanced) as text.
pub fn report(basic: &ManoeuvreResult, enhanced: &ManoeuvreResult) -> String {
    let deg = 180.0 / std::f64::consts::PI;
    let mut s = String::new();
    s.push_str("Evaluation manoeuvre (docs/ARCHITECTURE.md §6): hover at 50 m, psi = 0, attitude mode; phi_ref = theta_ref ramp to 45 deg over 1 s at t = 2 s, hold 10 s, ramp back over 1 s, run to 40 s; 1 ms steps\n\n");
    s.push_str(&format!(
        "{:<34} {:>14} {:>14} {:>12}\n",
        "", "basic", "enhanced", "basic/enh."
    ));
    let row = |name: &str, b: f64, e: f64, ratio: bool| {
        if ratio {
            format!("{name:<34} {b:>14.6e} {e:>14.6e} {:>12.2}\n", b / e)
        } else {
            format!("{name:<34} {b:>14.4} {e:>14.4} {:>12}\n", "")
        }
    };
    s.push_str(&row("ISE_h [m^2 s]", basic.ise_altitude, enhanced.ise_altitude, true));
    s.push_str(&row("ISE_psi [rad^2 s]", basic.ise_azimuth, enhanced.ise_azimuth, true));
    s.push_str(&row(
        "max |h - h_hold| [m]",
        basic.max_altitude_error,
        enhanced.max_altitude_error,
        false,
    ));
    s.push_str(&row(
        "max |psi - psi_ref| [deg]",
        basic.max_azimuth_error * deg,
        enhanced.max_azimuth_error * deg,
        false,
    ));
    s.push_str(&row(
        "peak horizontal speed [m/s]",
        basic.peak_speed,
        enhanced.peak_speed,
        false,
    ));
    s.push_str(&row(
        "peak inclination [deg]",
        basic.peak_inclination * deg,
        enhanced.peak_inclination * deg,
        false,
    ));
    s.push_str(&row(
        "steps with a rotor clamped [%]",
        basic.saturated_fraction * 100.0,
        enhanced.saturated_fraction * 100.0,
        false,
    ));
    s.push_str("\nPaper (Table 1): the ISEs are \"much lower\" with the enhanced autopilot.\n");
    s
}
