//! Control Signal Formation (paper eqs. 5–7) and the saturation of the rotor
//! commands.
//!
//! * Cyclic signal (eq. 7, "x" and the paper's spins; [`Rows`] for "+"
//!   and the mirrored spins): Ω_C = u_Φ·[−0.33 −0.33 0.33 0.33]ᵀ +
//!   u_Θ·[0.33 −0.33 −0.33 0.33]ᵀ + u_Ψ·[−0.34 0.34 −0.34 0.34]ᵀ, rotors
//!   numbered as in docs/ARCHITECTURE.md §1.3 (1 front-right CW, 2 rear-right CCW, 3 rear-left
//!   CW, 4 front-left CCW): +u_Φ speeds up the left rotors 3, 4 (roll
//!   right), +u_Θ the front rotors 1, 4 (nose up), +u_Ψ the
//!   counter-clockwise rotors 2, 4 (whose drag torque yaws the body nose
//!   right).
//! * Collective (eq. 8): Ω_O = u_O·[1 1 1 1]ᵀ with u_O = u_W (+ k_γ ΔΩ when
//!   the enhanced flight level is on).
//! * Weighting (eq. 6): Ω_D = w_Ω Ω_O + (1 − w_Ω) Ω_C.
//! * Trim (eq. 5): Ω = Ω_H·[1 1 1 1]ᵀ + Ω_D.
//! * Saturation, attitude first: when a command leaves
//!   [`omega_min`, `omega_max`] the collective part gives way first — all
//!   four commands are shifted by the smallest common amount that brings
//!   them inside (so the differential that makes the roll, pitch and yaw
//!   moments is kept), and only when the spread between the rotors is wider
//!   than the range is the spread centred in it; then every command is
//!   clamped. Without this a collective at the limit (the flight-level law
//!   asking for more lift than the rotors have, e.g. after a large altitude
//!   loss) would clamp all four rotors alike and leave no attitude control:
//!   the saturation-induced loss of control that the evaluation manoeuvre
//!   provokes.
//!
//! **Anti-windup.** An integral whose increment would move a saturated
//! rotor's unclamped command further beyond its limit is not advanced
//! (conditional integration), and an integral that would raise (lower) the
//! collective while the collective is being shifted down (up) is not
//! advanced either. [`Mixer::allows`] answers that from the sensitivity
//! ∂Ω_i/∂(integral) of each rotor to the integral: w_Ω for the collective's
//! integral, (1 − w_Ω)·(eq. 7 column) for the cyclic ones.

/// Eq. 7, roll column ("x").
pub(crate) const ROLL: [f64; 4] = [-0.33, -0.33, 0.33, 0.33];
/// Eq. 7, pitch column ("x").
pub(crate) const PITCH: [f64; 4] = [0.33, -0.33, -0.33, 0.33];
/// Eq. 7, yaw column (the paper's spins).
pub(crate) const YAW: [f64; 4] = [-0.34, 0.34, -0.34, 0.34];

/// The weight of a "+" mixer's roll and pitch rows, 0.33·√2: the moment
/// per unit u_Φ (u_Θ) of the "x" mixer, four rotors at l/√2 from the roll
/// (pitch) axis with 0.33 each, is 4 · 0.33 · (l/√2) · dT/dΩ = 0.33 · 2√2 ·
/// l · dT/dΩ; the "+" mixer's two rotors at l give 2 · w · l · dT/dΩ. Equal
/// for w = 0.33·√2 ≈ 0.4667, so that the tuned gains keep their loop
/// shapes (docs/ARCHITECTURE.md §4.3).
pub(crate) const PLUS_WEIGHT: f64 = 0.33 * std::f64::consts::SQRT_2;

/// The arrangement of the rotors the mixer is for (`layout`; numbering of
/// docs/ARCHITECTURE.md §1.3).
pub use conventions::Layout;

/// The columns of eq. 7 for one vehicle: Ω_C = u_Φ·roll + u_Θ·pitch +
/// u_Ψ·yaw [rad/s].
///
/// ```text
/// "x":  roll  = [−0.33, −0.33, +0.33, +0.33]   pitch = [+0.33, −0.33, −0.33, +0.33]
/// "+":  roll  = [0, −w, 0, +w]                   pitch = [+w, 0, −w, 0]       w = 0.33·√2
/// yaw = [−0.34, +0.34, −0.34, +0.34] (the paper's spins), its negative (mirrored)
/// ```
///
/// +u_Φ speeds up the left rotors (roll right), +u_Θ the front ones (nose
/// up), +u_Ψ the counter-clockwise ones (nose right) in every case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rows {
    /// Roll column.
    pub roll: [f64; 4],
    /// Pitch column.
    pub pitch: [f64; 4],
    /// Yaw column.
    pub yaw: [f64; 4],
}

impl Rows {
    /// The columns for `layout` and the spin pattern (`spin_mirrored`:
    /// rotor 1 counter-clockwise seen from above).
    pub(crate) fn of(layout: Layout, spin_mirrored: bool) -> Rows {
        let w = PLUS_WEIGHT;
        let (roll, pitch) = match layout {
            Layout::X => (ROLL, PITCH),
            Layout::Plus => ([0.0, -w, 0.0, w], [w, 0.0, -w, 0.0]),
        };
        let yaw = if spin_mirrored { YAW.map(|c| -c) } else { YAW };
        Rows { roll, pitch, yaw }
    }

    /// Ω_C of eq. 7 [rad/s].
    pub(crate) fn cyclic(&self, u_phi: f64, u_theta: f64, u_psi: f64) -> [f64; 4] {
        std::array::from_fn(|i| u_phi * self.roll[i] + u_theta * self.pitch[i] + u_psi * self.yaw[i])
    }
}

/// How a rotor's command was limited.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) enum Saturation {
    /// Within [omega_min, omega_max].
    #[default]
    None,
    /// Clamped to omega_min.
    Low,
    /// Clamped to omega_max.
    High,
}

/// The result of Control Signal Formation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Mixer {
    /// Ω_C (eq. 7) [rad/s].
    pub cyclic: [f64; 4],
    /// Ω before the clamp [rad/s].
    pub unclamped: [f64; 4],
    /// Ω after the clamp: the rotor commands [rad/s].
    pub command: [f64; 4],
    /// Which rotors were clamped, and to which side.
    pub saturation: [Saturation; 4],
    /// The common shift applied before the clamp [rad/s] (negative: the
    /// collective gave way at the upper limit).
    pub collective_shift: f64,
}

impl Mixer {
    /// Eqs. 5–8 and the clamp with the columns `rows`. `collective` is
    /// u_O [rad/s].
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn form(
        rows: &Rows,
        omega_hover: f64,
        w_omega: f64,
        collective: f64,
        u_phi: f64,
        u_theta: f64,
        u_psi: f64,
        omega_min: f64,
        omega_max: f64,
    ) -> Mixer {
        let cyclic = rows.cyclic(u_phi, u_theta, u_psi);
        let unclamped: [f64; 4] =
            std::array::from_fn(|i| omega_hover + w_omega * collective + (1.0 - w_omega) * cyclic[i]);
        let (lo_i, hi_i) = unclamped
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
        // shifts that bring the lowest up to omega_min / the highest down to omega_max
        let (lo, hi) = (omega_min - lo_i, omega_max - hi_i);
        let collective_shift = if lo <= hi {
            0.0f64.clamp(lo, hi)
        } else {
            0.5 * (lo + hi)
        };
        let mut saturation = [Saturation::None; 4];
        let command = std::array::from_fn(|i| {
            let x = unclamped[i] + collective_shift;
            if x > omega_max {
                saturation[i] = Saturation::High;
                omega_max
            } else if x < omega_min {
                saturation[i] = Saturation::Low;
                omega_min
            } else {
                x
            }
        });
        Mixer {
            cyclic,
            unclamped,
            command,
            saturation,
            collective_shift,
        }
    }

    /// Does the saturation constrain any integral: is a rotor clamped or
    /// the collective shifted? When not, [`Mixer::allows`] is `true` for
    /// every sensitivity and increment (each rotor's test passes unclamped,
    /// the shift's with no shift).
    pub(crate) fn constrains(&self) -> bool {
        self.collective_shift != 0.0 || self.saturation.iter().any(|&s| s != Saturation::None)
    }

    /// May an integral whose increment changes rotor i by
    /// `sensitivity[i]·increment` take it? No if that deepens any
    /// saturation.
    pub(crate) fn allows(&self, sensitivity: &[f64; 4], increment: f64) -> bool {
        let rotors = (0..4).all(|i| {
            let d = sensitivity[i] * increment;
            match self.saturation[i] {
                Saturation::None => true,
                Saturation::High => d <= 0.0,
                Saturation::Low => d >= 0.0,
            }
        });
        let collective = sensitivity.iter().sum::<f64>() * increment;
        let shift =
            !((self.collective_shift < 0.0 && collective > 0.0) || (self.collective_shift > 0.0 && collective < 0.0));
        rotors && shift
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const X: Rows = Rows {
        roll: ROLL,
        pitch: PITCH,
        yaw: YAW,
    };

    fn cyclic(u_phi: f64, u_theta: f64, u_psi: f64) -> [f64; 4] {
        X.cyclic(u_phi, u_theta, u_psi)
    }

    /// A mixer that does not constrain allows every increment, and one
    /// that does is asked (the shortcut of the autopilot's anti-windup):
    /// over commands inside, at and beyond the limits, with sensitivities
    /// and increments of either sign.
    #[test]
    fn an_unconstrained_mixer_allows_every_increment() {
        let (mut free, mut constrained) = (0, 0);
        for collective in [-900.0, -300.0, -1e-9, 0.0, 50.0, 380.0, 2000.0] {
            for u in [-500.0, -20.0, 0.0, 7.0, 800.0] {
                let m = Mixer::form(&X, 600.0, 0.4, collective, u, -0.5 * u, 0.25 * u, 100.0, 1000.0);
                if m.constrains() {
                    constrained += 1;
                    continue;
                }
                free += 1;
                for sens in [[0.4; 4], ROLL, PITCH.map(|x| -3.0 * x), YAW] {
                    for inc in [-1e3, -1e-6, 0.0, 1e-6, 1e3] {
                        assert!(m.allows(&sens, inc), "{collective} {u}: {m:?}");
                    }
                }
            }
        }
        assert!(free > 3 && constrained > 3, "{free} free, {constrained} constrained");
    }

    /// Signs per rotor (docs/ARCHITECTURE.md §1): +roll speeds up 3 and 4, +pitch 1 and 4,
    /// +yaw 2 and 4; the weights are 0.33/0.33/0.34.
    #[test]
    fn eq7_signs_per_rotor() {
        let c = cyclic(1.0, 0.0, 0.0);
        assert_eq!(c, [-0.33, -0.33, 0.33, 0.33]);
        let c = cyclic(0.0, 1.0, 0.0);
        assert_eq!(c, [0.33, -0.33, -0.33, 0.33]);
        let c = cyclic(0.0, 0.0, 1.0);
        assert_eq!(c, [-0.34, 0.34, -0.34, 0.34]);
        // each column sums to zero: the cyclic signal changes no collective
        for col in [ROLL, PITCH, YAW] {
            assert!(col.iter().sum::<f64>().abs() < 1e-15);
        }
    }

    /// Eqs. 5 and 6 with the weighting, and the plant's physics: +u_Φ gives
    /// a positive roll moment, +u_Θ positive pitch, +u_Ψ positive yaw for
    /// the rotor positions and spins of docs/ARCHITECTURE.md §1.
    #[test]
    fn eqs_5_6_and_the_moments_they_make() {
        let m = Mixer::form(&X, 600.0, 0.4, 10.0, 0.0, 0.0, 0.0, 100.0, 1000.0);
        assert_eq!(m.command, [604.0; 4], "Ω_H + w Ω_O");
        let m = Mixer::form(&X, 600.0, 0.4, 0.0, 100.0, 0.0, 0.0, 100.0, 1000.0);
        assert!((m.command[2] - (600.0 + 0.6 * 33.0)).abs() < 1e-12);
        // rotor positions (x forward, y right) and spin signs (+1 CW seen from above)
        let pos = [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)];
        let cw = [1.0, -1.0, 1.0, -1.0];
        let moments = |cmd: [f64; 4]| {
            let t: Vec<f64> = cmd.iter().map(|o| o * o).collect(); // T ∝ Ω², thrust along −z
            let mx: f64 = (0..4).map(|i| -pos[i].1 * t[i]).sum(); // M = r × (0,0,−T)
            let my: f64 = (0..4).map(|i| pos[i].0 * t[i]).sum();
            let mz: f64 = (0..4).map(|i| -cw[i] * t[i]).sum(); // CW rotor: nose-left reaction
            (mx, my, mz)
        };
        let (mx, my, mz) = moments(Mixer::form(&X, 600.0, 0.5, 0.0, 50.0, 0.0, 0.0, 0.0, 1e4).command);
        assert!(mx > 0.0 && my.abs() < 1e-6 && mz.abs() < 1e-6, "{mx} {my} {mz}");
        let (mx, my, mz) = moments(Mixer::form(&X, 600.0, 0.5, 0.0, 0.0, 50.0, 0.0, 0.0, 1e4).command);
        assert!(my > 0.0 && mx.abs() < 1e-6 && mz.abs() < 1e-6);
        let (mx, my, mz) = moments(Mixer::form(&X, 600.0, 0.5, 0.0, 0.0, 0.0, 50.0, 0.0, 1e4).command);
        assert!(mz > 0.0 && mx.abs() < 1e-6 && my.abs() < 1e-6);
    }

    /// The columns of each case: "x" with the paper's spins is eq. 7
    /// itself; "+" uses rotors 2/4 for roll and 1/3 for pitch with
    /// w = 0.33·√2; mirrored spins negate the yaw column only.
    #[test]
    fn rows_of_each_layout_and_spin_pattern() {
        assert_eq!(Rows::of(Layout::X, false), X);
        let w = 0.33 * 2f64.sqrt();
        let plus = Rows::of(Layout::Plus, false);
        assert_eq!(plus.roll, [0.0, -w, 0.0, w]);
        assert_eq!(plus.pitch, [w, 0.0, -w, 0.0]);
        assert_eq!(plus.yaw, YAW);
        for layout in [Layout::X, Layout::Plus] {
            let m = Rows::of(layout, true);
            assert_eq!(m.yaw, [0.34, -0.34, 0.34, -0.34]);
            assert_eq!(
                (m.roll, m.pitch),
                (Rows::of(layout, false).roll, Rows::of(layout, false).pitch)
            );
        }
        assert_eq!(Layout::from_code(2), Ok(Layout::Plus));
        assert!(Layout::from_code(0).unwrap_err().contains("layout = 0"));
    }

    /// The moments each case makes about the centre of mass, from r × F
    /// with T linear in δΩ near hover (dT/dΩ = 1 here) and the reaction
    /// −s_i Q_i: the roll (pitch) moment per unit u_Φ (u_Θ) of "+" equals
    /// that of "x" (to rounding, 1e-12 of 1), neither couples into the
    /// other axes, and with mirrored spins +u_Ψ still yaws positively.
    #[test]
    fn plus_and_mirrored_rows_make_the_moments_of_the_x_rows() {
        let l = 0.3;
        let a = l * std::f64::consts::FRAC_1_SQRT_2;
        let x_pos = [(a, a), (-a, a), (-a, -a), (a, -a)];
        let plus_pos = [(l, 0.0), (0.0, l), (-l, 0.0), (0.0, -l)];
        let moments = |pos: &[(f64, f64); 4], spin: [f64; 4], d: [f64; 4]| {
            let mx: f64 = (0..4).map(|i| -pos[i].1 * d[i]).sum();
            let my: f64 = (0..4).map(|i| pos[i].0 * d[i]).sum();
            let mz: f64 = (0..4).map(|i| -spin[i] * d[i]).sum();
            (mx, my, mz)
        };
        let paper = [1.0, -1.0, 1.0, -1.0];
        let plus = Rows::of(Layout::Plus, false);
        let (xr, _, _) = moments(&x_pos, paper, X.cyclic(1.0, 0.0, 0.0));
        let (pr, py, pz) = moments(&plus_pos, paper, plus.cyclic(1.0, 0.0, 0.0));
        assert!(
            (pr - xr).abs() < 1e-12 && py.abs() < 1e-15 && pz.abs() < 1e-15,
            "{pr} vs {xr}"
        );
        let (_, xp, _) = moments(&x_pos, paper, X.cyclic(0.0, 1.0, 0.0));
        let (px, pp, pz) = moments(&plus_pos, paper, plus.cyclic(0.0, 1.0, 0.0));
        assert!(
            (pp - xp).abs() < 1e-12 && px.abs() < 1e-15 && pz.abs() < 1e-15,
            "{pp} vs {xp}"
        );
        let mirrored = paper.map(|s: f64| -s);
        for layout in [Layout::X, Layout::Plus] {
            let pos = if layout == Layout::X { &x_pos } else { &plus_pos };
            let (_, _, a) = moments(pos, paper, Rows::of(layout, false).cyclic(0.0, 0.0, 1.0));
            let (_, _, b) = moments(pos, mirrored, Rows::of(layout, true).cyclic(0.0, 0.0, 1.0));
            assert!(a > 0.0 && (a - b).abs() < 1e-15, "{layout:?}: {a} vs {b}");
        }
    }

    #[test]
    fn saturation_and_anti_windup_decisions() {
        // collective too high, yaw differential: shifted down, differential kept
        let m = Mixer::form(&X, 600.0, 0.5, 900.0, 0.0, 0.0, 100.0, 100.0, 1000.0);
        assert_eq!(m.unclamped[1], 600.0 + 450.0 + 17.0);
        assert_eq!(m.command[1], 1000.0);
        assert_eq!(m.command[0], 1000.0 - 34.0, "the yaw differential survives");
        assert_eq!(m.collective_shift, -67.0);
        assert_eq!(m.saturation, [Saturation::None; 4]);
        let collective = [0.5; 4];
        assert!(
            !m.allows(&collective, 1.0),
            "more collective while it gives way: refused"
        );
        assert!(m.allows(&collective, -1.0));
        let yaw: [f64; 4] = std::array::from_fn(|i| 0.5 * YAW[i]);
        assert!(
            m.allows(&yaw, 1.0) && m.allows(&yaw, -1.0),
            "the differential still fits"
        );
        // a spread wider than the range: centred, then clamped on both sides
        let m = Mixer::form(&X, 600.0, 0.5, 0.0, 0.0, 0.0, 6000.0, 100.0, 1000.0);
        assert_eq!(m.command, [100.0, 1000.0, 100.0, 1000.0]);
        assert_eq!(m.saturation[1], Saturation::High);
        assert_eq!(m.saturation[0], Saturation::Low);
        assert!(!m.allows(&yaw, 1.0) && m.allows(&yaw, -1.0));
        // everything too low: shifted up to omega_min
        let m = Mixer::form(&X, 600.0, 0.5, -1200.0, 0.0, 0.0, 0.0, 100.0, 1000.0);
        assert_eq!(m.command, [100.0; 4]);
        assert!(!m.allows(&collective, -1.0) && m.allows(&collective, 1.0));
        // inside the range: untouched
        let m = Mixer::form(&X, 600.0, 0.5, 10.0, 20.0, -30.0, 40.0, 100.0, 1000.0);
        assert_eq!(m.collective_shift, 0.0);
        assert_eq!(m.command, m.unclamped);
        assert_eq!(m.saturation, [Saturation::None; 4]);
    }
}
