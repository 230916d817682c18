//! The FMI variable table of QuadrotorLinear.fmu (docs/ARCHITECTURE.md
//! §12.8), generated from Quadrotor.fmu's (`quadrotor_plant::interface`):
//! the same inputs, outputs and physical parameters with the same value
//! references, names, units and ranges, so that the linear plant drops into
//! any system in place of the nonlinear one. It differs in two ways:
//!
//! * what the plant's rows do not mark as kept by the linear model
//!   (`quadrotor_plant::interface::in_linear_model`) is left out: the
//!   initial conditions a trim replaces (`u0 … r0`, the Euler angles), the
//!   internal step `max_step` (a step is exact), and the surfaces and the
//!   landing gear with its `contact_force` (docs/ARCHITECTURE.md §2.6–2.7:
//!   the linearization is about a trim in free air); the initial position
//!   `x0, y0, z0` stays;
//! * the flight condition is added: `trim_speed`, `trim_climb_rate`,
//!   `trim_track` (value references 300–302).
//!
//! At initialization every output but the position is the trim's, which
//! depends on every parameter and input; the position outputs depend on
//! `x0, y0, z0` only, as in the plant.

use std::sync::OnceLock;

use fmi_export::variables::{row, Causality, Dependencies, Variability, Variable, VariableTable};
use fmi_export::Interface;
use quadrotor_plant::interface::in_linear_model;

use super::model::QuadrotorLinear;

type L = QuadrotorLinear;

/// The position outputs, whose dependencies stay the plant's.
const POSITION_OUTPUTS: &[&str] = &["x", "y", "z", "altitude"];

/// Every output but the position: the trim's value at initialization.
const TRIM_DEPENDENCIES: Dependencies = Dependencies::AllKnownsExcept(&["x0", "y0", "z0"]);

/// Largest `trim_speed` and |`trim_climb_rate`| \[m/s\]: the load map's
/// axial and in-plane range is narrower; the trim refuses what leaves it.
pub const MAX_TRIM_SPEED: f64 = 100.0;

fn condition(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    (min, max): (f64, f64),
    description: &'static str,
    get: fn(&L) -> f64,
    set: fn(&mut L, f64) -> Result<(), String>,
) -> Variable<L> {
    row::parameter(
        name,
        vr,
        Variability::Fixed,
        unit,
        (Some(min), Some(max)),
        description,
        get,
        set,
    )
}

fn variables() -> Vec<Variable<L>> {
    let mut v: Vec<Variable<L>> = quadrotor_plant::interface::variables::<L>()
        .into_iter()
        .filter(|v| in_linear_model(v.name))
        .map(|mut v| {
            if v.causality == Causality::Output && !POSITION_OUTPUTS.contains(&v.name) {
                v.initial_dependencies = TRIM_DEPENDENCIES;
            }
            v
        })
        .collect();
    v.push(condition(
        "trim_speed",
        300,
        "m/s",
        (0.0, MAX_TRIM_SPEED),
        "Horizontal speed over the ground of the trimmed flight the model is linearized about",
        |m| m.trim_speed,
        |m, x| {
            m.trim_speed = x;
            Ok(())
        },
    ));
    v.push(condition(
        "trim_climb_rate",
        301,
        "m/s",
        (-MAX_TRIM_SPEED, MAX_TRIM_SPEED),
        "Rate of climb of the trimmed flight (positive up)",
        |m| m.trim_climb_rate,
        |m, x| {
            m.trim_climb_rate = x;
            Ok(())
        },
    ));
    v.push(condition(
        "trim_track",
        302,
        "rad",
        (-2.0 * std::f64::consts::PI, 2.0 * std::f64::consts::PI),
        "Track over the ground of the trimmed flight, from north towards east; the nose points along it",
        |m| m.trim_track,
        |m, x| {
            m.trim_track = x;
            Ok(())
        },
    ));
    v
}

/// The model's interface, built once per process (immutable afterwards).
pub(crate) fn interface() -> &'static Interface<QuadrotorLinear> {
    static CELL: OnceLock<Interface<QuadrotorLinear>> = OnceLock::new();
    Interface::cached(&CELL, || {
        Interface::build(
            VariableTable::new(variables()),
            quadrotor_plant::interface::units(),
            quadrotor_plant::interface::DEFAULT_EXPERIMENT,
            &QuadrotorLinear::default(),
        )
    })
}

/// The model's part of documentation/index.html.
pub const DOCUMENTATION_HTML: &str = include_str!("quadrotor_linear_doc.html");
