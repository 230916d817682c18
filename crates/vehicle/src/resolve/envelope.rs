//! `[loadmap]`: the load map's axes.

use rotor_aero::loadmap::Axes;
use toml::Spanned;

use super::Motors;
use super::{Ctx, R};
use crate::file::{self};
use crate::units::Kind;

/// The paper's motor limit, the top of the default envelope's rotor-speed
/// axis \[rad/s\].
const PAPER_MAX_SPEED: f64 = 1200.0;
/// The paper's rotor radius (15 in diameter) \[m\].
const PAPER_RADIUS: f64 = 0.1905;

/// How a vehicle's default envelope scales the paper's: (rotor-speed
/// factor, inflow-speed factor), both dimensionless, for a motor limit
/// `max_speed` \[rad/s\] and rotor radius `radius` \[m\]: rotor speeds with
/// the motor limit, inflow speeds with the tip speed there. Ones for the
/// paper's vehicle.
pub fn envelope_scale(max_speed: f64, radius: f64) -> (f64, f64) {
    (
        max_speed / PAPER_MAX_SPEED,
        max_speed * radius / (PAPER_MAX_SPEED * PAPER_RADIUS),
    )
}

/// The load map's axes: given as segments, or derived from the vehicle
/// (docs/VEHICLE.md): the default envelope's node pattern with rotor speeds
/// scaled to the motor's limit and inflow speeds to the rotor's tip speed
/// at that limit (so the advance ratios covered are the default map's).
/// For the paper's vehicle (1200 rad/s, R = 0.1905 m) that is exactly the
/// default envelope.
pub(super) fn envelope(c: &Ctx, spec: Option<&Spanned<file::LoadMapSpec>>, m: &Motors, radius: f64) -> R<Axes> {
    let default = Axes::default_envelope();
    let (k_omega, k_speed) = envelope_scale(m.max_speed, radius);
    let scale = |v: &[f64], k: f64| -> Vec<f64> {
        if k == 1.0 {
            v.to_vec()
        } else {
            v.iter().map(|x| x * k).collect()
        }
    };
    let mut axes = Axes {
        omega: scale(&default.omega, k_omega),
        v_inplane: scale(&default.v_inplane, k_speed),
        v_axial: scale(&default.v_axial, k_speed),
    };
    if let Some(s) = spec {
        let sp = s.get_ref();
        for (name, given, kind, target) in [
            ("loadmap.omega", &sp.omega, Kind::AngularSpeed, &mut axes.omega),
            ("loadmap.v_inplane", &sp.v_inplane, Kind::Speed, &mut axes.v_inplane),
            ("loadmap.v_axial", &sp.v_axial, Kind::Speed, &mut axes.v_axial),
        ] {
            if let Some(segments) = given {
                let mut nodes = Vec::new();
                for (k, seg) in segments.get_ref().iter().enumerate() {
                    let g = seg.get_ref();
                    let field = format!("{name}[{k}]");
                    let (a, b) = (
                        c.q(&g.from, &format!("{field}.from"), kind)?,
                        c.q(&g.to, &format!("{field}.to"), kind)?,
                    );
                    if g.nodes < 2 || b <= a {
                        return c.err(seg.span(), &field, "a segment needs to > from and at least 2 nodes");
                    }
                    nodes.extend(Axes::uniform(a, b, g.nodes));
                }
                if nodes.windows(2).any(|w| w[1] <= w[0]) {
                    return c.err(
                        segments.span(),
                        name,
                        "the segments overlap: each must start after the previous one ends",
                    );
                }
                *target = nodes;
            }
        }
    }
    if axes.omega.last().copied().unwrap_or(0.0) < m.max_speed * (1.0 - 1e-12) {
        return c.err(
            spec.map_or(0..0, |s| s.span()),
            "loadmap.omega",
            format!(
                "the map ends at {:.1} rad/s, below motor.max_speed {:.1} rad/s",
                axes.omega.last().copied().unwrap_or(0.0),
                m.max_speed
            ),
        );
    }
    Ok(axes)
}
