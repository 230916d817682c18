//! The margins table of the module documentation, recomputed from the
//! default gains and the default plant: a change of either that breaks
//! the bandwidth separation or the margins fails here.
use nalgebra::Complex;
use quadrotor_autopilot::AutopilotParams;
use quadrotor_plant::Parameters;

type C = Complex<f64>;

/// Sample-and-hold of the 1 ms co-simulation: one step of transport
/// delay plus half a step for the zero-order hold [s].
const DELAY: f64 = 1.5e-3;

struct Margins {
    crossover: f64,
    phase_margin_deg: f64,
    gain_margin_db: f64,
}

/// Crossover, phase margin and gain margin of L(jω) by a log-spaced scan
/// from 0.01 to 1000 rad/s with the phase unwrapped from its
/// low-frequency value in (−2π, 0] (every loop has integrators). The
/// gain margin is that of the first downward crossing of −180° (the
/// factor by which the gain may grow).
fn margins(l: impl Fn(C) -> C) -> Margins {
    let n = 40_000;
    let w = |i: usize| 0.01 * 1e5f64.powf(i as f64 / n as f64);
    let (mut crossover, mut pm, mut gm) = (f64::NAN, f64::NAN, f64::INFINITY);
    let first = l(C::new(0.0, w(0))).arg();
    let mut offset = if first > 0.0 { -2.0 * std::f64::consts::PI } else { 0.0 };
    let mut last_phase = first + offset;
    let mut prev: Option<(f64, f64)> = None;
    for i in 0..=n {
        let v = l(C::new(0.0, w(i)));
        let mut ph = v.arg() + offset;
        while ph - last_phase > std::f64::consts::PI {
            offset -= 2.0 * std::f64::consts::PI;
            ph -= 2.0 * std::f64::consts::PI;
        }
        while ph - last_phase < -std::f64::consts::PI {
            offset += 2.0 * std::f64::consts::PI;
            ph += 2.0 * std::f64::consts::PI;
        }
        let mag = v.norm();
        if let Some((pmag, pph)) = prev {
            if pmag >= 1.0 && mag < 1.0 && crossover.is_nan() {
                crossover = w(i);
                pm = 180.0 + ph.to_degrees();
            }
            if pph > -std::f64::consts::PI && ph <= -std::f64::consts::PI && gm.is_infinite() {
                gm = -20.0 * mag.log10();
            }
        }
        prev = Some((mag, ph));
        last_phase = ph;
    }
    Margins {
        crossover,
        phase_margin_deg: pm,
        gain_margin_db: gm,
    }
}

/// The linearised plant around hover (see the module documentation).
struct Linear {
    b_phi: f64,
    b_psi: f64,
    b_psi_reaction: f64,
    b_w: f64,
    g: f64,
    tau_m: f64,
}

fn linear(p: &AutopilotParams) -> Linear {
    let plant = Parameters::default();
    let (v, r) = (&plant.vehicle, &plant.rotors);
    let oh = p.omega_hover;
    let dt = 2.0 * r.k_thrust * oh;
    let dq = 2.0 * r.k_torque * oh;
    let cyc = 1.0 - p.w_omega;
    Linear {
        b_phi: 4.0 * 0.33 * cyc * dt * r.arm_length / 2f64.sqrt() / v.inertia[0],
        b_psi: 4.0 * 0.34 * cyc * dq / v.inertia[2],
        b_psi_reaction: 4.0 * 0.34 * cyc * v.rotor_inertia / v.inertia[2],
        b_w: 4.0 * p.w_omega * dt / v.mass,
        g: v.g,
        tau_m: v.motor_time_constant,
    }
}

#[test]
fn default_loops_have_margins_and_bandwidth_separation() {
    let p = AutopilotParams::default();
    let k = linear(&p);
    let delay = |s: C| (-s * DELAY).exp();
    let motor = |s: C| C::new(1.0, 0.0) / (s * k.tau_m + 1.0);
    let (ra, rd) = (p.roll.kp, p.roll.kd);
    let att = margins(|s| k.b_phi * (s * rd + ra) / (s * s) * motor(s) * delay(s));
    let y = p.yaw;
    let yaw =
        margins(|s| (s * k.b_psi_reaction + k.b_psi) * (s * y.kd + y.kp + y.ki / s) / (s * s) * motor(s) * delay(s));
    let w = p.vertical_speed;
    let td = p.derivative_time_constant;
    let d = |s: C| s / (s * td + 1.0);
    let pw = |s: C| k.b_w / s * motor(s) * delay(s);
    let inner = |s: C| pw(s) * ((w.kp + w.ki / s) + d(s) * w.kd);
    let vert = margins(inner);
    let alt = margins(|s| p.kp_h * pw(s) * (w.kp + w.ki / s) / (inner(s) + 1.0) / s);
    let t_att = |s: C| k.b_phi * ra / (s * s / (motor(s) * delay(s)) + (s * rd + ra) * k.b_phi);
    let u = p.velocity_u;
    let vel = margins(|s| k.g * t_att(s) / s * (u.kp + u.ki / s + d(s) * u.kd));
    for (name, m) in [
        ("roll/pitch", &att),
        ("yaw", &yaw),
        ("vertical speed", &vert),
        ("altitude", &alt),
        ("velocity", &vel),
    ] {
        println!(
            "{name:<15} crossover {:6.2} rad/s  phase margin {:5.1} deg  gain margin {:5.1} dB",
            m.crossover, m.phase_margin_deg, m.gain_margin_db
        );
    }
    // classical robustness: ≥ 45° of phase margin, ≥ 10 dB of gain margin
    for m in [&att, &yaw, &vert, &alt, &vel] {
        assert!(m.phase_margin_deg >= 45.0 && m.gain_margin_db >= 10.0);
    }
    // bandwidth separation: each loop at least 3× slower than the one inside it
    assert!(1.0 / k.tau_m >= 3.0 * att.crossover, "motors vs attitude");
    assert!(att.crossover >= 3.0 * vel.crossover, "attitude vs velocity");
    assert!(vert.crossover >= 3.0 * alt.crossover, "vertical speed vs altitude");
    assert!(1.0 / k.tau_m >= 3.0 * vert.crossover, "motors vs vertical speed");
}
