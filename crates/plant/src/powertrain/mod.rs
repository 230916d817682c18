//! The powertrain (docs/ARCHITECTURE.md §2.8): per rotor a brushless motor
//! ([`MotorParams`], module `motor`) behind a speed controller (a PI on
//! speed whose duty cycle is limited to [0, 1], module `speed_controller`),
//! all four on one LiPo pack ([`BatteryParams`], module `battery`); and
//! the rotor faults ([`RotorFaults`]) that act with or without it.
//!
//! With `powertrain` on, each rotor speed Ω_i is a state driven by the
//! torque balance J Ω̇ = Q_m − Q_aero (M.4) instead of the first-order lag;
//! the controllers' integrals, the state of charge, the battery's RC
//! voltage and the energy drawn are states too ([`PowertrainState`]),
//! integrated by the plant's RK4 with the rigid body. Off (the default),
//! the plant is the lag model bit for bit: these states are carried with a
//! zero derivative and nothing here is evaluated.
//!
//! **The bus.** The controllers are averaged, lossless inverters with
//! synchronous rectification: controller k puts V_m,k = d_k V on its motor
//! and draws d_k i_k from the bus, so the pack current is
//! i = Σ V_m,k i_k / V (P.1) and the terminal voltage V = E − v₁ − R₀ i
//! (B.3). A motor whose command exceeds V is saturated (V_m,k = V). With S
//! the saturated motors and P_u the power of the others, V solves
//! (1 + |S| R₀/R) V² − (E − v₁ + (R₀/R) Σ_S K_t f_k Ω_k) V + R₀ P_u = 0
//! (P.2, the larger root; where no root exists the pack cannot deliver the
//! power and V is taken at its maximum-power point, the double root). S is
//! found by iteration from V = E − v₁ (at most 8 passes, deterministic).
//!
//! **Cut-off** (P.3). The controllers give no more than keeps the terminal
//! voltage at the pack's cut-off voltage V_c: where the V of P.2 would
//! fall below V_c, the bus is held at V_c, the pack current at
//! i_max = (E − v₁ − V_c)/R₀, and every motor's voltage u_k =
//! clamp(V_cmd,k, 0, V_c) is scaled by one factor κ ∈ [0, 1] with
//! Σ κu_k (κu_k − f_k K_t Ω_k)/R = V_c i_max (a quadratic in κ). Once
//! E − v₁ ≤ V_c the pack gives nothing: the controllers are off. The first
//! time the voltage reaches V_c is latched and warned about.

mod battery;
mod motor;
mod speed_controller;

pub use battery::{cell_open_circuit_voltage, BatteryParams};
pub use motor::MotorParams;

use battery::Source;

/// Kv of the default motor, the T-Motor AT4130 KV300 (a 15–20 inch,
/// 6–12S multirotor motor, rated 75 A: the class of the 7.7 kg vehicle's
/// 15 inch rotors at the paper's 1200 rad/s limit) \[rpm/V\]: its
/// designation and datasheet (docs/ARCHITECTURE.md §2.8.5).
pub const DEFAULT_MOTOR_KV: f64 = 300.0;

/// Kv of the KDE Direct KDE2814XF-775, the motor of the MIT static bench
/// (`data/static_bench_14x4.8_carbon_mitgfx/`) \[rpm/V\].
pub const KDE2814XF_775_KV: f64 = 775.0;

impl MotorParams {
    /// The KDE Direct KDE2814XF-775 from its datasheet (docs/ARCHITECTURE.md
    /// §2.8.5): K_v 775 rpm/V, 69 mΩ, 0.5 A no-load (at 10 V). The MIT
    /// bench's motor, which the bench check of the current uses.
    pub fn kde2814xf_775() -> MotorParams {
        MotorParams {
            kt: 60.0 / (2.0 * std::f64::consts::PI * KDE2814XF_775_KV),
            resistance: 0.069,
            no_load_current: 0.5,
        }
    }
}

/// The faults of each rotor (inputs; docs/ARCHITECTURE.md §2.8.4), acting
/// from the next step on, with or without the powertrain.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RotorFaults {
    /// Torque-constant factor f_i ∈ [0, 1] (1: healthy; a demagnetised or
    /// partly open winding). With the powertrain it scales K_t and the
    /// back-EMF (M.1, M.2); with the lag model the speed limit becomes
    /// √f_i · `omega_max` (the torque available at the limit scales with
    /// f_i, the aerodynamic torque with Ω²).
    pub kt_factor: [f64; 4],
    /// Motor stopped (≥ 0.5): its controller gives no voltage (the
    /// powertrain: no current, the rotor spins down under its loads; the
    /// lag model: the speed lags to 0).
    pub motor_stop: [f64; 4],
    /// Propeller off (≥ 0.5): the rotor makes no thrust, torque or other
    /// load; its motor spins free.
    pub prop_off: [f64; 4],
}

impl Default for RotorFaults {
    fn default() -> Self {
        RotorFaults {
            kt_factor: [1.0; 4],
            motor_stop: [0.0; 4],
            prop_off: [0.0; 4],
        }
    }
}

impl RotorFaults {
    /// Is rotor `i`'s propeller on?
    pub fn propeller_on(&self, i: usize) -> bool {
        self.prop_off[i] < 0.5
    }

    /// Is rotor `i`'s motor stopped?
    pub fn stopped(&self, i: usize) -> bool {
        self.motor_stop[i] >= 0.5
    }

    /// Are all four propellers on (the plant's loads are then those of
    /// a healthy vehicle, bit for bit)?
    pub fn all_propellers_on(&self) -> bool {
        (0..4).all(|i| self.propeller_on(i))
    }

    /// Are all four motors running at full strength (no stop, every
    /// torque-constant factor at least 1: the lag's targets are the clamped
    /// commands)?
    #[inline]
    pub fn motors_healthy(&self) -> bool {
        self.motor_stop.iter().all(|&s| s < 0.5) && self.kt_factor.iter().all(|&f| f >= 1.0)
    }
}

/// The powertrain's parameters (docs/ARCHITECTURE.md §2.8.5: each one a
/// row of the variable table; the defaults and their sources there and in
/// data/PROVENANCE.md).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PowertrainParams {
    /// Model the motors, controllers and battery (true), or the lag of
    /// `motor_time_constant` (false, the default).
    pub enabled: bool,
    /// The motor of every rotor.
    pub motor: MotorParams,
    /// The pack.
    pub battery: BatteryParams,
}

impl Default for PowertrainParams {
    /// The T-Motor AT4130 KV300 and a 12S1P pack of 6000 mAh cells (two
    /// 6S 6000 mAh packs in series); docs/ARCHITECTURE.md §2.8.5 gives each
    /// value's source.
    fn default() -> Self {
        PowertrainParams {
            enabled: false,
            motor: MotorParams {
                kt: 60.0 / (2.0 * std::f64::consts::PI * DEFAULT_MOTOR_KV),
                resistance: 0.032,
                no_load_current: 1.8,
            },
            battery: BatteryParams {
                series: 12,
                parallel: 1,
                cell_capacity: 6.0 * 3600.0,
                cell_r0: 0.00217,
                cell_r1: 0.00136,
                cell_c1: 24200.0,
                cell_cutoff: 3.0,
                initial_soc: 1.0,
            },
        }
    }
}

/// The powertrain's states (all 0, and unused, with it off).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct PowertrainState {
    /// Each speed controller's integral ξ_i \[V\] (C.3).
    pub integral: [f64; 4],
    /// The pack's state of charge s ∈ [0, 1] (B.1).
    pub soc: f64,
    /// The pack's RC voltage v₁ \[V\] (B.2).
    pub v_rc: f64,
    /// Energy drawn at the pack's terminals since initialization,
    /// ∫ V i dt \[J\].
    pub energy: f64,
    /// Has the terminal voltage reached the cut-off voltage (latched at
    /// the end of the step where it first does; the warning's latch)?
    pub cut_off: bool,
}

/// Time derivative of [`PowertrainState`] (the latch has none).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PowertrainDerivative {
    /// ξ̇_i \[V/s\].
    pub integral: [f64; 4],
    /// ṡ \[1/s\].
    pub soc: f64,
    /// v̇₁ \[V/s\].
    pub v_rc: f64,
    /// V i \[W\].
    pub energy: f64,
}

impl PowertrainState {
    /// `self + d·h` (an RK4 stage; the latch is carried).
    #[inline]
    pub fn advanced(&self, d: &PowertrainDerivative, h: f64) -> Self {
        PowertrainState {
            integral: std::array::from_fn(|i| self.integral[i] + d.integral[i] * h),
            soc: self.soc + d.soc * h,
            v_rc: self.v_rc + d.v_rc * h,
            energy: self.energy + d.energy * h,
            cut_off: self.cut_off,
        }
    }

    /// Are all components finite?
    pub fn is_finite(&self) -> bool {
        self.integral.iter().all(|x| x.is_finite())
            && self.soc.is_finite()
            && self.v_rc.is_finite()
            && self.energy.is_finite()
    }
}

impl PowertrainDerivative {
    /// (k1 + 2 k2 + 2 k3 + k4) / 6.
    #[inline]
    pub fn rk4_combination(k: [&PowertrainDerivative; 4]) -> Self {
        let c = |a: f64, b: f64, c: f64, d: f64| (a + (b + c) * 2.0 + d) / 6.0;
        let [k0, k1, k2, k3] = k;
        PowertrainDerivative {
            integral: std::array::from_fn(|i| c(k0.integral[i], k1.integral[i], k2.integral[i], k3.integral[i])),
            soc: c(k0.soc, k1.soc, k2.soc, k3.soc),
            v_rc: c(k0.v_rc, k1.v_rc, k2.v_rc, k3.v_rc),
            energy: c(k0.energy, k1.energy, k2.energy, k3.energy),
        }
    }
}

/// The electrical operating point at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Electrical {
    /// Voltage on each motor V_m,i = d_i V \[V\].
    pub motor_voltage: [f64; 4],
    /// Each motor's current i_i \[A\] (M.1; 0 when stopped or cut off).
    pub motor_current: [f64; 4],
    /// Each motor's electrical power V_m,i i_i \[W\] (M.3).
    pub motor_power: [f64; 4],
    /// Each motor's shaft torque Q_m,i \[N·m\] (M.2).
    pub motor_torque: [f64; 4],
    /// Is its controller's output clamped at the bus voltage?
    pub saturated: [bool; 4],
    /// The pack's terminal voltage V \[V\] (B.3).
    pub bus_voltage: f64,
    /// The pack's discharge current i \[A\] (P.1).
    pub battery_current: f64,
}

/// Everything the powertrain's rates read besides the parameters.
pub(crate) struct Operating<'a> {
    /// The states.
    pub(crate) state: &'a PowertrainState,
    /// Rotor speeds Ω_i \[rad/s\].
    pub(crate) omega: &'a [f64; 4],
    /// Clamped speed commands \[rad/s\].
    pub(crate) target: &'a [f64; 4],
    /// The rotor models' shaft torques Q_aero,i \[N·m\].
    pub(crate) load: &'a [f64; 4],
    /// The faults.
    pub(crate) faults: &'a RotorFaults,
}

impl PowertrainParams {
    /// The rotor accelerations Ω̇_i \[rad/s²\] (M.4), the states' rates and
    /// the electrical operating point, for spin inertia `inertia`
    /// \[kg·m²\] and the controllers' time constant `tau` \[s\] (inlined
    /// into the plant's derivative, which drops the electrical outputs).
    #[inline(always)]
    pub(crate) fn rates(
        &self,
        inertia: f64,
        tau: f64,
        x: &Operating<'_>,
    ) -> ([f64; 4], PowertrainDerivative, Electrical) {
        let m = &self.motor;
        let s = x.state;
        let mut error = [0.0; 4];
        let mut command = [0.0; 4];
        let mut ki = [0.0; 4];
        let mut emf = [0.0; 4];
        let mut on = [false; 4];
        for i in 0..4 {
            let (kp, k_i) = speed_controller::gains(m, inertia, tau, x.load[i], x.omega[i]);
            error[i] = x.target[i] - x.omega[i];
            command[i] = speed_controller::voltage_command(kp, error[i], s.integral[i]);
            ki[i] = k_i;
            emf[i] = x.faults.kt_factor[i] * m.kt * x.omega[i];
            on[i] = !x.faults.stopped(i);
        }
        let source = self.battery.source(s.soc, s.v_rc);
        let bus = solve_bus(source, self.battery.cutoff_voltage(), m.resistance, &command, &emf, &on);
        let mut e = Electrical {
            bus_voltage: bus.voltage,
            saturated: std::array::from_fn(|i| on[i] && bus.motor[i] < command[i]),
            ..Default::default()
        };
        let mut d = PowertrainDerivative::default();
        let mut omega_dot = [0.0; 4];
        let mut power = 0.0;
        for i in 0..4 {
            let f = x.faults.kt_factor[i];
            if bus.on[i] {
                let v = bus.motor[i];
                let current = m.current(v, x.omega[i], f);
                e.motor_voltage[i] = v;
                e.motor_current[i] = current;
                e.motor_power[i] = v * current;
                power += e.motor_power[i];
                d.integral[i] = speed_controller::integral_rate(ki[i], error[i], command[i], v);
            }
            e.motor_torque[i] = m.torque(e.motor_current[i], x.omega[i], f);
            let accel = (e.motor_torque[i] - x.load[i]) / inertia;
            omega_dot[i] = if x.omega[i] <= 0.0 && accel < 0.0 { 0.0 } else { accel };
        }
        // nothing drawn (every controller off) is no current, whatever the
        // voltage of an exhausted pack
        e.battery_current = if power == 0.0 { 0.0 } else { power / bus.voltage };
        let (soc_dot, v_rc_dot) = self.battery.rates(e.battery_current, s.v_rc);
        d.soc = soc_dot;
        d.v_rc = v_rc_dot;
        d.energy = bus.voltage * e.battery_current;
        (omega_dot, d, e)
    }

    /// The states at initialization: each controller's integral at the
    /// voltage that holds the initial speed `omega` \[rad/s\] against the
    /// rotor model's shaft torque `load` \[N·m\] (so the vehicle starts in
    /// trim, as with the lag), the pack at `initial_soc`, v₁ = 0, nothing
    /// drawn. The linear model's trim sets its controller integrals here
    /// too.
    pub fn initial_state(&self, omega: &[f64; 4], load: &[f64; 4]) -> PowertrainState {
        PowertrainState {
            integral: std::array::from_fn(|i| self.motor.steady_voltage(omega[i], load[i])),
            soc: self.battery.initial_soc,
            ..Default::default()
        }
    }

    /// Check what the ranges of the rows cannot: with the powertrain on,
    /// the controllers need a time constant and the torque balance a spin
    /// inertia. The message names the parameters.
    pub fn validate(&self, motor_time_constant: f64, rotor_inertia: f64) -> Result<(), String> {
        if !self.enabled {
            return Ok(());
        }
        if motor_time_constant <= 0.0 {
            return Err(format!(
                "powertrain = true needs motor_time_constant > 0 (the speed controllers' closed-loop time constant), not {motor_time_constant} s"
            ));
        }
        if rotor_inertia <= 0.0 {
            return Err(format!(
                "powertrain = true needs rotor_inertia > 0 (the torque balance J dOmega/dt = Q_m - Q_aero), not {rotor_inertia} kg.m2"
            ));
        }
        Ok(())
    }
}

/// The bus at one instant: its voltage, each motor's voltage, which
/// controllers give any.
struct Bus {
    voltage: f64,
    motor: [f64; 4],
    on: [bool; 4],
}

/// The terminal voltage V (P.2) for the source `source`, winding
/// resistance `r` \[Ω\], voltage commands `command` \[V\], back-EMFs `emf`
/// \[V\] and the controllers that are on; and which are saturated.
fn terminal_voltage(source: Source, r: f64, command: &[f64; 4], emf: &[f64; 4], on: &[bool; 4]) -> f64 {
    let Source { emf: e_src, r0 } = source;
    let saturated_at = |v: f64| -> [bool; 4] { std::array::from_fn(|k| on[k] && command[k] >= v) };
    let mut v = e_src;
    let mut set = saturated_at(v);
    for _ in 0..8 {
        let (mut n, mut sum_emf, mut p_u) = (0.0, 0.0, 0.0);
        for k in 0..4 {
            if set[k] {
                n += 1.0;
                sum_emf += emf[k];
            } else if on[k] {
                let vm = command[k].max(0.0);
                p_u += vm * (vm - emf[k]) / r;
            }
        }
        let a = 1.0 + n * r0 / r;
        let b = e_src + r0 / r * sum_emf;
        let disc = b * b - 4.0 * a * r0 * p_u;
        v = if disc >= 0.0 {
            (b + disc.sqrt()) / (2.0 * a)
        } else {
            b / (2.0 * a)
        };
        let next = saturated_at(v);
        if next == set {
            break;
        }
        set = next;
    }
    v
}

/// The bus (P.2, P.3): the terminal voltage of [`terminal_voltage`] and
/// the motors' voltages clamp(V_cmd, 0, V); where that voltage would be
/// below the cut-off `cutoff` \[V\], the bus held there and the motors'
/// voltages scaled to the power the pack then gives; nothing once the
/// source itself is at or below the cut-off.
fn solve_bus(source: Source, cutoff: f64, r: f64, command: &[f64; 4], emf: &[f64; 4], on: &[bool; 4]) -> Bus {
    let v = terminal_voltage(source, r, command, emf, on);
    if v >= cutoff {
        return Bus {
            voltage: v,
            motor: std::array::from_fn(|k| if on[k] { command[k].clamp(0.0, v) } else { 0.0 }),
            on: *on,
        };
    }
    let Source { emf: e_src, r0 } = source;
    if e_src <= cutoff || r0 <= 0.0 {
        return Bus {
            voltage: e_src.min(cutoff),
            motor: [0.0; 4],
            on: [false; 4],
        };
    }
    // P.3: the power at V_c and the current i_max = (E − v₁ − V_c)/R₀
    let p_max = cutoff * (e_src - cutoff) / r0;
    let u: [f64; 4] = std::array::from_fn(|k| if on[k] { command[k].clamp(0.0, cutoff) } else { 0.0 });
    let (mut a, mut b) = (0.0, 0.0);
    for k in 0..4 {
        a += u[k] * u[k] / r;
        b += u[k] * emf[k] / r;
    }
    let kappa = if a > 0.0 {
        ((b + (b * b + 4.0 * a * p_max).sqrt()) / (2.0 * a)).clamp(0.0, 1.0)
    } else {
        0.0
    };
    Bus {
        voltage: cutoff,
        motor: u.map(|x| kappa * x),
        on: *on,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bus_voltage_satisfies_the_circuit() {
        let source = Source { emf: 24.0, r0: 0.04 };
        let r = 0.1;
        let emf = [8.0, 8.0, 8.0, 8.0];
        // Unsaturated: V i = Σ V_m (V_m − e)/R and V = E − R₀ i.
        let command = [10.0, 10.5, 9.5, 10.0];
        let v = terminal_voltage(source, r, &command, &emf, &[true; 4]);
        assert!(command.iter().all(|&c| c < v));
        let p: f64 = (0..4).map(|k| command[k] * (command[k] - emf[k]) / r).sum();
        let i = p / v;
        assert!((v - (24.0 - 0.04 * i)).abs() < 1e-12, "{v} vs {}", 24.0 - 0.04 * i);
        // One saturated motor: V_m = V for it.
        let command = [30.0, 10.0, 10.0, 10.0];
        let v = terminal_voltage(source, r, &command, &emf, &[true; 4]);
        assert!(command[0] > v && command[1..].iter().all(|&c| c < v));
        let p = v * (v - 8.0) / r + 3.0 * 10.0 * 2.0 / r;
        assert!((v - (24.0 - 0.04 * p / v)).abs() < 1e-12);
        // A motor that is off draws nothing.
        let v = terminal_voltage(source, r, &[30.0; 4], &emf, &[false; 4]);
        assert_eq!(v, 24.0);
    }

    #[test]
    fn at_the_cut_off_the_bus_is_held_and_the_power_is_what_the_pack_gives() {
        let source = Source { emf: 24.0, r0: 0.04 };
        let (r, cutoff) = (0.1, 21.0);
        let emf = [10.0; 4];
        // All four commanding 30 V would pull the bus far below 21 V.
        let bus = solve_bus(source, cutoff, r, &[30.0; 4], &emf, &[true; 4]);
        assert_eq!(bus.voltage, cutoff);
        let p: f64 = bus.motor.iter().map(|&v| v * (v - 10.0) / r).sum();
        let p_max = cutoff * (24.0 - cutoff) / 0.04;
        assert!((p - p_max).abs() < 1e-9 * p_max, "{p} W vs {p_max} W");
        assert!(bus.motor.iter().all(|&v| v > 10.0 && v < cutoff));
        // Above the cut-off nothing changes; an empty pack gives nothing.
        let bus = solve_bus(source, 10.0, r, &[12.0; 4], &emf, &[true; 4]);
        assert_eq!(bus.motor, [12.0; 4]);
        let bus = solve_bus(Source { emf: 20.0, r0: 0.04 }, cutoff, r, &[12.0; 4], &emf, &[true; 4]);
        assert_eq!((bus.on, bus.motor), ([false; 4], [0.0; 4]));
    }
}
