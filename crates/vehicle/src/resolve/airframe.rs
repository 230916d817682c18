//! `[frame]`, `[motor]` and `[landing_gear]`: the airframe, in SI units.

use toml::Spanned;

use super::{Airframe, Gear, Layout, Motors, SpinPattern};
use super::{Ctx, R};
use crate::file::{self};
use crate::units::Kind;

pub(super) fn airframe(c: &Ctx, f: &Spanned<file::Frame>) -> R<Airframe> {
    let fr = f.get_ref();
    let layout = match fr.layout.as_ref().map(|l| (l.get_ref().as_str(), l.span())) {
        None | Some(("x", _)) => Layout::X,
        Some(("+", _)) => Layout::Plus,
        Some((other, span)) => {
            return c.err(
                span,
                "frame.layout",
                format!("'{other}' is not a layout: \"x\" or \"+\""),
            )
        }
    };
    let Some(arm) = &fr.arm_length else {
        return c.err(
            f.span(),
            "frame.arm_length",
            "missing: the distance from the centre of mass to each rotor axis",
        );
    };
    let arm_length = c.positive(arm, "frame.arm_length", Kind::Length)?;
    // the hubs at z = −h in body FRD: h ≥ 0 (the plant's range)
    let rotor_height = fr
        .rotor_height
        .as_ref()
        .map(|q| c.non_negative(q, "frame.rotor_height", Kind::Length))
        .transpose()?
        .unwrap_or(0.0);
    let spin = match &fr.spin {
        None => SpinPattern::Paper,
        Some(s) => {
            let words: Vec<&str> = s.get_ref().iter().map(|w| w.get_ref().as_str()).collect();
            match words.as_slice() {
                ["cw", "ccw", "cw", "ccw"] => SpinPattern::Paper,
                ["ccw", "cw", "ccw", "cw"] => SpinPattern::Mirrored,
                _ => {
                    return c.err(
                        s.span(),
                        "frame.spin",
                        "the spins of rotors 1-4 must alternate: [\"cw\", \"ccw\", \"cw\", \"ccw\"] (the paper's) or [\"ccw\", \"cw\", \"ccw\", \"cw\"]",
                    )
                }
            }
        }
    };
    let (mass, inertia, from_components) = mass_properties(c, f)?;
    let drag_area = {
        let d = c.three(&fr.drag_areas, "frame.drag_areas", Kind::Area, false)?;
        if let Some(i) = d.iter().position(|x| *x < 0.0) {
            return c.err(
                fr.drag_areas.get_ref()[i].span(),
                &format!("frame.drag_areas[{i}]"),
                "must not be negative",
            );
        }
        d
    };
    Ok(Airframe {
        layout,
        arm_length,
        rotor_height,
        spin,
        mass,
        inertia,
        from_components,
        drag_area,
    })
}

/// Mass and principal inertia: given, or from the components (point masses
/// and uniform boxes about their common centre of mass; the products of
/// inertia are checked to be negligible, as the plant takes principal axes
/// along the body axes).
fn mass_properties(c: &Ctx, f: &Spanned<file::Frame>) -> R<(f64, [f64; 3], bool)> {
    let fr = f.get_ref();
    match (&fr.mass, &fr.inertia, fr.component.is_empty()) {
        (Some(m), Some(i), true) => {
            let mass = c.positive(m, "frame.mass", Kind::Mass)?;
            let inertia = c.three(i, "frame.inertia", Kind::Inertia, true)?;
            let [a, b, cc] = inertia;
            if a + b < cc || b + cc < a || a + cc < b {
                return c.err(i.span(), "frame.inertia", format!(
                    "({a}, {b}, {cc}) kg·m² violate the triangle inequality (Ixx + Iyy >= Izz, ...): no rigid body has them"
                ));
            }
            Ok((mass, inertia, false))
        }
        (None, None, false) => {
            let mut parts = Vec::new();
            for (k, comp) in fr.component.iter().enumerate() {
                let p = comp.get_ref();
                let at = |s: &str| format!("frame.component[{k}].{s}");
                let m = c.positive(&p.mass, &at("mass"), Kind::Mass)?;
                let pos = c.three(&p.position, &at("position"), Kind::Length, false)?;
                let size = p
                    .size
                    .as_ref()
                    .map(|s| c.three(s, &at("size"), Kind::Length, true))
                    .transpose()?;
                parts.push((m, pos, size));
            }
            let mass: f64 = parts.iter().map(|p| p.0).sum();
            let mut cg = [0.0; 3];
            for (m, pos, _) in &parts {
                for i in 0..3 {
                    cg[i] += m * pos[i] / mass;
                }
            }
            let mut j = [[0.0f64; 3]; 3];
            for (m, pos, size) in &parts {
                let d = [pos[0] - cg[0], pos[1] - cg[1], pos[2] - cg[2]];
                let d2 = d.iter().map(|x| x * x).sum::<f64>();
                for a in 0..3 {
                    for b in 0..3 {
                        j[a][b] += m * (if a == b { d2 } else { 0.0 } - d[a] * d[b]);
                    }
                }
                if let Some(s) = size {
                    // a uniform box about its own centre
                    j[0][0] += m * (s[1] * s[1] + s[2] * s[2]) / 12.0;
                    j[1][1] += m * (s[0] * s[0] + s[2] * s[2]) / 12.0;
                    j[2][2] += m * (s[0] * s[0] + s[1] * s[1]) / 12.0;
                }
            }
            let diag = [j[0][0], j[1][1], j[2][2]];
            let largest = diag.iter().copied().fold(0.0f64, f64::max);
            let off = j[0][1].abs().max(j[0][2].abs()).max(j[1][2].abs());
            if off > 0.01 * largest {
                return c.err(f.span(), "frame.component", format!(
                    "the components' products of inertia (up to {off:.3e} kg·m², {:.1} % of the largest moment) are not negligible: the plant takes the body axes as principal axes; place the components symmetrically or give frame.inertia",
                    100.0 * off / largest
                ));
            }
            if diag.iter().any(|x| *x <= 0.0) {
                return c.err(
                    f.span(),
                    "frame.component",
                    "the components give a zero moment of inertia: give them sizes or spread them out",
                );
            }
            Ok((mass, diag, true))
        }
        (_, _, false) => c.err(
            f.span(),
            "frame.component",
            "give either mass and inertia, or components to compute them from, not both",
        ),
        (None, _, true) => c.err(
            f.span(),
            "frame.mass",
            "missing (give mass and inertia, or [[frame.component]])",
        ),
        (Some(_), None, true) => c.err(
            f.span(),
            "frame.inertia",
            "missing (three principal moments, or [[frame.component]])",
        ),
    }
}

pub(super) fn motors(c: &Ctx, m: &Spanned<file::Motor>) -> R<Motors> {
    let mo = m.get_ref();
    Ok(Motors {
        time_constant: c.non_negative(&mo.time_constant, "motor.time_constant", Kind::Time)?,
        max_speed: c.positive(&mo.max_speed, "motor.max_speed", Kind::AngularSpeed)?,
        rotor_inertia: c.positive(&mo.rotor_inertia, "motor.rotor_inertia", Kind::Inertia)?,
    })
}

pub(super) fn gear(c: &Ctx, g: &Spanned<file::LandingGear>) -> R<Gear> {
    let gg = g.get_ref();
    let friction_coefficient = match &gg.friction_coefficient {
        Some(f) if !(*f.get_ref() >= 0.0 && f.get_ref().is_finite()) => {
            return c.err(f.span(), "landing_gear.friction_coefficient", "must be a number >= 0")
        }
        f => f.as_ref().map(|f| *f.get_ref()),
    };
    Ok(Gear {
        radius: c.positive(&gg.radius, "landing_gear.radius", Kind::Length)?,
        depth: c.positive(&gg.depth, "landing_gear.depth", Kind::Length)?,
        stiffness: gg
            .stiffness
            .as_ref()
            .map(|q| c.positive(q, "landing_gear.stiffness", Kind::Stiffness))
            .transpose()?,
        damping: gg
            .damping
            .as_ref()
            .map(|q| c.non_negative(q, "landing_gear.damping", Kind::Damping))
            .transpose()?,
        friction_coefficient,
    })
}
