//! The four rotors' loads in the body frame (paper eqs. 3–4,
//! docs/ARCHITECTURE.md §2.2, §8 steps 5.3–5.5 and 8): per rotor the inflow,
//! the rotor model's loads, the surfaces' thrust factor and the transfer to
//! the body, summed about the centre of mass; and the memo of the last
//! evaluation.
//!
//! **What an evaluation reads.** Besides its arguments (the rigid-body
//! state, the rotor speeds, the wind in body axes) an evaluation reads
//! [`RotorLoadInputs`] and the rotor model made from it and the load-map
//! data ([`RotorLoadInputs::with_model`]), nothing else: [`rotor_loads_body`]
//! receives [`Rotors`], which holds exactly these two. A parameter the rotor
//! loads need is therefore a field of [`RotorLoadInputs`], and the memo,
//! whose key is a copy of that struct and the map's address, cannot miss it.

use std::cell::Cell;

use nalgebra::Vector3;

use super::aero_data::RotorAero;
use super::dynamics::{Events, Excursion, Fault};
use super::geometry::{Layout, RotorGeometry};
use super::inflow::rotor_inflow;
use super::params::{DEFAULT_ARM_LENGTH, DEFAULT_K_THRUST, DEFAULT_K_TORQUE, SEA_LEVEL_DENSITY};
use super::rigid_body::RigidBodyState;
use super::rotor::ToBody;
use super::rotor_models::{QuadraticRotor, RotorModel, RotorModelKind};
use super::surfaces::Surroundings;

/// Everything a rotor-load evaluation reads besides its arguments, and the
/// key of the memo (`RotorMemo`): the rotor geometry (layout, arm,
/// height, spins), the air, the
/// quadratic model's coefficients, the rotor model, the load components and
/// the surfaces near the rotors. Defaults and their sources: `params.rs`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RotorLoadInputs {
    /// The arrangement of the rotors, "x" or "+" (docs/ARCHITECTURE.md §1.3).
    pub layout: Layout,
    /// Distance from the centre of mass to each rotor axis \[m\].
    pub arm_length: f64,
    /// Height of the rotor planes above the centre of mass \[m\] (≥ 0: the
    /// hubs at z = −h in body FRD).
    pub rotor_height: f64,
    /// The spins mirrored: rotor 1 counter-clockwise seen from above (true)
    /// or clockwise, the paper's (false).
    pub spin_mirrored: bool,
    /// Air density [kg/m³] (the fuselage drag reads it too).
    pub rho: f64,
    /// Quadratic thrust coefficient: T = k_T Ω² [N/(rad/s)²].
    pub k_thrust: f64,
    /// Quadratic torque coefficient: Q = k_Q Ω² [N·m/(rad/s)²].
    pub k_torque: f64,
    /// Rotor model in use.
    pub rotor_model: RotorModelKind,
    /// Use all six rotor loads (true) or the paper's four (false, §2.2).
    pub six_component_loads: bool,
    /// Ground, table and ceiling near the rotors (docs/ARCHITECTURE.md §2.6;
    /// the landing gear reads the ground and the table too).
    pub surroundings: Surroundings,
}

impl Default for RotorLoadInputs {
    fn default() -> Self {
        RotorLoadInputs {
            layout: Layout::X,
            arm_length: DEFAULT_ARM_LENGTH,
            rotor_height: 0.0,
            spin_mirrored: false,
            rho: SEA_LEVEL_DENSITY,
            k_thrust: DEFAULT_K_THRUST,
            k_torque: DEFAULT_K_TORQUE,
            rotor_model: RotorModelKind::LoadMap,
            six_component_loads: false,
            surroundings: Surroundings::default(),
        }
    }
}

/// What one rotor-load evaluation reads besides its arguments: the inputs,
/// the rotor geometry computed from them once ([`Rotors::new`]: per
/// [`RotorLoadInputs::with_model`], not per evaluation) and the rotor
/// model made from them (and the map).
#[derive(Clone, Copy)]
pub struct Rotors<'a> {
    /// The parameters of the rotor loads.
    pub inputs: &'a RotorLoadInputs,
    /// `inputs.geometry()`.
    pub geometry: RotorGeometry,
    /// The model of every rotor's loads (docs/ARCHITECTURE.md §2.3).
    pub model: &'a dyn RotorModel,
}

impl<'a> Rotors<'a> {
    /// The rotors of `inputs` with `model`, their geometry computed.
    pub fn new(inputs: &'a RotorLoadInputs, model: &'a dyn RotorModel) -> Rotors<'a> {
        Rotors {
            inputs,
            geometry: inputs.geometry(),
            model,
        }
    }
}

impl RotorLoadInputs {
    /// The rotors' hub positions and spins from `layout`, `arm_length`,
    /// `rotor_height` and `spin_mirrored` (docs/ARCHITECTURE.md §1.3).
    pub fn geometry(&self) -> RotorGeometry {
        RotorGeometry::of(self.layout, self.arm_length, self.rotor_height, self.spin_mirrored)
    }

    /// Run `f` with the rotor model `rotor_model` selects, made from these
    /// inputs and the load-map data `aero` alone (docs/ARCHITECTURE.md §2.3):
    /// [`QuadraticRotor`] from `k_thrust` and `k_torque`, the map, or the
    /// blade-element model of the map's records. [`Fault::NoLoadMap`] when
    /// the model needs a map and none is loaded.
    pub fn with_model<T>(
        &self,
        aero: Option<&RotorAero>,
        f: impl FnOnce(Rotors<'_>) -> Result<T, Fault>,
    ) -> Result<T, Fault> {
        let quadratic;
        let model: &dyn RotorModel = match (self.rotor_model, aero) {
            (RotorModelKind::Quadratic, _) => {
                quadratic = QuadraticRotor::of(self);
                &quadratic
            }
            (RotorModelKind::LoadMap, Some(a)) => &a.map,
            (RotorModelKind::BladeElement, Some(a)) => a.bem().map_err(Fault::BladeElement)?,
            (_, None) => return Err(Fault::NoLoadMap),
        };
        f(Rotors::new(self, model))
    }
}

/// The rotors' loads summed in the body frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorTotals {
    /// Σ F_i, body axes \[N\].
    pub force: Vector3<f64>,
    /// Σ (M_i + r_i × F_i) about the centre of mass, body axes [N·m].
    pub moment: Vector3<f64>,
    /// Thrust per rotor \[N\].
    pub thrust: [f64; 4],
    /// Shaft torque per rotor [N·m].
    pub torque: [f64; 4],
}

/// Rotor loads into the body frame and summed (eq. 3, f_AW = Σ f_AWi): per
/// rotor, the inflow of eq. 4 (v_b + ω_b × r_i − Rᵀ·w, with the wind
/// already in body axes `wind_b` [m/s]), the rotor model's loads, their
/// transfer to the body frame (docs/ARCHITECTURE.md §2.2), and the moment
/// of the hub force about the centre of mass r_i × F_i. With a surface
/// model on, each rotor's thrust is multiplied by its own ground and
/// ceiling factor after the rotor model's sample (§2.6,
/// [`Surroundings::thrust_factors`]); off, nothing is computed. A rotor
/// whose propeller is off (`present[i]` false, a fault) adds no load and
/// reports zero thrust and torque.
pub fn rotor_loads_body(
    r: &Rotors<'_>,
    s: &RigidBodyState,
    omega: &[f64; 4],
    wind_b: &Vector3<f64>,
    present: &[bool; 4],
) -> Result<(RotorTotals, Events), Fault> {
    let inputs = r.inputs;
    let geometry = &r.geometry;
    let positions = &geometry.positions;
    let mut totals = RotorTotals {
        force: Vector3::zeros(),
        moment: Vector3::zeros(),
        thrust: [0.0; 4],
        torque: [0.0; 4],
    };
    let mut events = Events::default();
    let surroundings = &inputs.surroundings;
    let surfaces = surroundings.active();
    let factors = if surfaces {
        let (k, clamp) = surroundings.thrust_factors(&s.position, &s.unit_attitude(), positions);
        events.surface_clamp = clamp;
        k
    } else {
        [1.0; 4]
    };
    let six = inputs.six_component_loads;
    for i in 0..4 {
        if !present[i] {
            continue;
        }
        let inflow = rotor_inflow(&s.velocity, &s.rates, &positions[i], wind_b);
        let mut sample = r
            .model
            .loads(omega[i], &inflow, inputs.rho, six)
            .map_err(|message| Fault::Rotor { rotor: i, message })?;
        if sample.clamped && events.excursion.is_none() {
            events.excursion = Some(Excursion {
                rotor: i,
                omega: omega[i],
                v_inplane: inflow.in_plane,
                v_axial: inflow.axial,
            });
        }
        if surfaces {
            sample.loads.thrust *= factors[i];
        }
        let (f, m) = sample.loads.to_body(&inflow, geometry.spins[i], six);
        totals.force += f;
        totals.moment += m + positions[i].cross(&f);
        totals.thrust[i] = sample.loads.thrust;
        totals.torque[i] = sample.loads.torque;
    }
    Ok((totals, events))
}

/// The arguments and result of the last [`rotor_loads_body`] evaluation,
/// for the first RK4 stage of a step: it is evaluated at the state the
/// previous step's outputs were (the committed state, the same rotor
/// speeds), so with the wind input unchanged it is the same evaluation,
/// and its result is returned without recomputing it. The arguments are
/// compared bit for bit, so a hit returns exactly the bits a recomputation
/// would: results stay bit-identical (docs/ARCHITECTURE.md §8, step 8).
///
/// What the evaluation reads besides its arguments is the key: a copy of
/// the [`RotorLoadInputs`] and the address of the map data it was filled
/// with ([`RotorMemo::keep_if`], called by the plant before each step; a map
/// is immutable once read). Since [`rotor_loads_body`] reads nothing else
/// ([`Rotors`]), no parameter can change its result without changing the
/// key.
#[derive(Debug, Clone, Default)]
pub(crate) struct RotorMemo {
    key: Option<(RotorLoadInputs, Option<usize>)>,
    entry: Cell<Option<RotorMemoEntry>>,
    hits: Cell<u64>,
}

/// One memoized evaluation: arguments and result.
#[derive(Debug, Clone, Copy)]
struct RotorMemoEntry {
    state: RigidBodyState,
    omega: [f64; 4],
    wind_b: Vector3<f64>,
    present: [bool; 4],
    totals: RotorTotals,
    events: Events,
}

/// Do `a` and `b` have the same bits (so that a function of them gives
/// the same bits, -0.0 and NaN payloads included)?
fn same_bits<const N: usize>(a: &[f64; N], b: &[f64; N]) -> bool {
    a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

impl RotorMemoEntry {
    fn matches(&self, s: &RigidBodyState, omega: &[f64; 4], wind_b: &Vector3<f64>, present: &[bool; 4]) -> bool {
        let m = &self.state;
        *present == self.present
            && same_bits(omega, &self.omega)
            && same_bits(&s.position.into(), &m.position.into())
            && same_bits(&s.velocity.into(), &m.velocity.into())
            && same_bits(&s.rates.into(), &m.rates.into())
            && same_bits(&s.attitude.coords.into(), &m.attitude.coords.into())
            && same_bits(&(*wind_b).into(), &self.wind_b.into())
    }
}

impl RotorMemo {
    /// Keep the memoized evaluation only if it was made with `inputs` and
    /// the map data at `aero` (its address); otherwise forget it and key
    /// the memo to them.
    pub(crate) fn keep_if(&mut self, inputs: &RotorLoadInputs, aero: Option<usize>) {
        let key = Some((*inputs, aero));
        if self.key != key {
            self.entry.set(None);
            self.key = key;
        }
    }

    /// [`rotor_loads_body`], from the memo when its arguments are the
    /// memoized ones; a new evaluation replaces the memoized one. `r` must
    /// hold the inputs of the last [`RotorMemo::keep_if`].
    pub(crate) fn rotor_loads_body(
        &self,
        r: &Rotors<'_>,
        s: &RigidBodyState,
        omega: &[f64; 4],
        wind_b: &Vector3<f64>,
        present: &[bool; 4],
    ) -> Result<(RotorTotals, Events), Fault> {
        debug_assert!(
            self.key.as_ref().is_some_and(|k| k.0 == *r.inputs),
            "a memo keyed to other inputs"
        );
        if let Some(e) = self.entry.get() {
            if e.matches(s, omega, wind_b, present) {
                self.hits.set(self.hits.get() + 1);
                return Ok((e.totals, e.events));
            }
        }
        let (totals, events) = rotor_loads_body(r, s, omega, wind_b, present)?;
        self.entry.set(Some(RotorMemoEntry {
            state: *s,
            omega: *omega,
            wind_b: *wind_b,
            present: *present,
            totals,
            events,
        }));
        Ok((totals, events))
    }

    /// How many evaluations were taken from the memo.
    pub(crate) fn hits(&self) -> u64 {
        self.hits.get()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::inflow::RotorInflow;
    use crate::rotor::RotorLoads;
    use crate::rotor_models::RotorSample;

    /// Thrust k_T Ω², torque k_Q Ω² and a constant H-force `h_force` \[N\]
    /// (the quadratic model has none): loads whose moments about the
    /// centre of mass follow from r × F by hand.
    struct WithHForce {
        h_force: f64,
    }

    const K_T: f64 = 5e-5;
    const K_Q: f64 = 1e-6;

    impl RotorModel for WithHForce {
        fn loads(&self, omega: f64, _: &RotorInflow, _: f64, _: bool) -> Result<RotorSample, String> {
            Ok(RotorSample {
                loads: RotorLoads {
                    thrust: K_T * omega * omega,
                    torque: K_Q * omega * omega,
                    h_force: self.h_force,
                    ..Default::default()
                },
                clamped: false,
            })
        }
    }

    fn totals(inputs: &RotorLoadInputs, h_force: f64, omega: [f64; 4], velocity: [f64; 3]) -> RotorTotals {
        let model = WithHForce { h_force };
        let mut s = RigidBodyState::at_rest();
        s.velocity = Vector3::from(velocity);
        let r = Rotors::new(inputs, &model);
        rotor_loads_body(&r, &s, &omega, &Vector3::zeros(), &[true; 4])
            .unwrap()
            .0
    }

    fn plus() -> RotorLoadInputs {
        RotorLoadInputs {
            layout: Layout::Plus,
            ..Default::default()
        }
    }

    /// 1e-12 N·m: the sums of four products of order 1 N·m round at 1e-16
    /// relative; the margin covers the differences of near-equal products.
    const MOMENT: f64 = 1e-12;

    /// "+" with equal rotor speeds: the thrusts' moments cancel pairwise
    /// (r_1 = −r_3, r_2 = −r_4) and so do the torques (two of each spin):
    /// a "+" vehicle trims at hover with equal speeds, thrust 4 k_T Ω².
    #[test]
    fn plus_hovers_with_equal_rotor_speeds() {
        let t = totals(&plus(), 0.0, [600.0; 4], [0.0; 3]);
        assert!(t.moment.norm() < MOMENT, "{}", t.moment);
        assert_eq!(t.force, Vector3::new(0.0, 0.0, -4.0 * K_T * 600.0 * 600.0));
    }

    /// "+": a thrust difference ΔT between rotors 4 (left, y = −l) and 2
    /// (right, y = +l) rolls the body with L = l·ΔT: r × F for F = −T z_body
    /// at r = (x, y, 0) is (−y T, x T, 0), so L = −l T_2 + l T_4. Rotors 1
    /// and 3 (on the x axis) add no rolling moment, and the pair 2/4 no
    /// pitching moment.
    #[test]
    fn plus_rolls_on_rotors_2_and_4_only_with_moment_l_delta_t() {
        let inputs = plus();
        let l = inputs.arm_length;
        let (w, dw) = (600.0, 30.0);
        let t = totals(&inputs, 0.0, [w, w - dw, w, w + dw], [0.0; 3]);
        let delta_t = K_T * ((w + dw).powi(2) - (w - dw).powi(2));
        assert!((t.moment.x - l * delta_t).abs() < MOMENT, "{}", t.moment);
        assert!(t.moment.y.abs() < MOMENT, "{}", t.moment);
        // rotors 1 and 3 alone: pitch l·(T_1 − T_3), no roll
        let t = totals(&inputs, 0.0, [w + dw, w, w - dw, w], [0.0; 3]);
        assert!((t.moment.y - l * delta_t).abs() < MOMENT, "{}", t.moment);
        assert!(t.moment.x.abs() < MOMENT, "{}", t.moment);
    }

    /// The reaction of rotor i's torque is −s_i Q_i z_body: speeding up the
    /// clockwise pair (1, 3) yaws the body negatively with the paper's
    /// spins and positively with the mirrored ones, by the same amount.
    #[test]
    fn mirrored_spins_reverse_the_yaw_moment_of_a_speed_difference() {
        for layout in [Layout::X, Layout::Plus] {
            let paper = RotorLoadInputs {
                layout,
                ..Default::default()
            };
            let mirrored = RotorLoadInputs {
                spin_mirrored: true,
                ..paper
            };
            let omega = [620.0, 580.0, 620.0, 580.0];
            let n = 2.0 * K_Q * (620.0f64.powi(2) - 580.0f64.powi(2));
            let a = totals(&paper, 0.0, omega, [0.0; 3]).moment.z;
            let b = totals(&mirrored, 0.0, omega, [0.0; 3]).moment.z;
            assert!((a + n).abs() < MOMENT, "{layout:?}: {a} vs {}", -n);
            assert!((b - n).abs() < MOMENT, "{layout:?}: {b} vs {n}");
        }
    }

    /// Hubs h above the centre of mass (r_i = (x_i, y_i, −h)) and an
    /// in-plane force F = (F_x, F_y, 0) on each: r × F = (h F_y, −h F_x,
    /// x F_y − y F_x), so the pitching moment is M = −h Σ F_x. Flying
    /// forward (u > 0) the H-force points aft, F_x = −H: M = +4 h H, nose
    /// up (a drag above the centre of mass). The thrusts add nothing at
    /// equal speeds, and h enters nowhere else.
    #[test]
    fn an_h_force_above_the_centre_of_mass_pitches_with_minus_h_sum() {
        let h_force = 0.8;
        let base = totals(&RotorLoadInputs::default(), h_force, [600.0; 4], [5.0, 0.0, 0.0]);
        for layout in [Layout::X, Layout::Plus] {
            let h = 0.07;
            let inputs = RotorLoadInputs {
                layout,
                rotor_height: h,
                ..Default::default()
            };
            let t = totals(&inputs, h_force, [600.0; 4], [5.0, 0.0, 0.0]);
            let sum_fx = t.force.x;
            assert!((sum_fx + 4.0 * h_force).abs() < 1e-15, "{}", t.force);
            assert!((t.moment.y - (-h * sum_fx)).abs() < MOMENT, "{layout:?}: {}", t.moment);
            assert!(t.moment.y > 0.0);
            assert!(t.moment.x.abs() < MOMENT && (t.moment.z - base.moment.z).abs() < MOMENT);
        }
        // and in the plane of the centre of mass none
        assert!(base.moment.y.abs() < MOMENT, "{}", base.moment);
    }

    /// The geometry is part of the memo's key: a changed layout, height or
    /// spin pattern is another key.
    #[test]
    fn the_geometry_is_in_the_memos_key() {
        let a = RotorLoadInputs::default();
        for b in [
            plus(),
            RotorLoadInputs { rotor_height: 0.1, ..a },
            RotorLoadInputs {
                spin_mirrored: true,
                ..a
            },
        ] {
            assert_ne!(a, b);
            assert_ne!(a.geometry(), b.geometry());
        }
    }
}
