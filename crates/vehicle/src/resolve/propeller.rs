//! `[propeller]`: the blade geometry from a UIUC file, an APC PE0 file or
//! the generic planform (rescaled when the file is of another propeller),
//! the airfoils and the span-wise sections.

use rotor_aero::sources;
use rotor_aero::{Airfoil, PolarTable, PropellerGeometry};
use toml::Spanned;

use super::{Ctx, R};
use crate::file::{self};
use crate::units::Kind;

/// The built-in airfoils by name.
fn builtin_airfoil(name: &str) -> Option<Airfoil> {
    match name {
        "eppler_e63" => Some(rotor_aero::eppler_e63()),
        "clark_y" => Some(rotor_aero::clark_y()),
        _ => None,
    }
}

/// The geometry of `g` (for a propeller of diameter `diameter`), its name
/// and source.
pub(super) fn geometry(
    c: &Ctx,
    g: &Spanned<file::Geometry>,
    field: &str,
    diameter: f64,
    blades: u32,
    name: Option<&str>,
) -> R<PropellerGeometry> {
    let gg = g.get_ref();
    let given = [gg.uiuc.is_some(), gg.apc_pe0.is_some()].iter().filter(|x| **x).count();
    let pitch = gg
        .pitch
        .as_ref()
        .map(|q| c.positive(q, &format!("{field}.pitch"), Kind::Length))
        .transpose()?;
    let (stations, default_name, default_source, file_blades) = if let Some(f) = &gg.uiuc {
        let (shown, text) = c.read(f, &format!("{field}.uiuc"))?;
        let s = sources::uiuc_geometry(&shown, &text).or_else(|e| c.err(f.span(), &format!("{field}.uiuc"), e))?;
        (s, shown.clone(), format!("UIUC geometry file {shown}"), None)
    } else if let Some(f) = &gg.apc_pe0 {
        let (shown, text) = c.read(f, &format!("{field}.apc_pe0"))?;
        let b = sources::apc_pe0(&shown, &text).or_else(|e| c.err(f.span(), &format!("{field}.apc_pe0"), e))?;
        if (b.radius - 0.5 * diameter).abs() > 1e-3 * diameter {
            return c.err(
                f.span(),
                &format!("{field}.apc_pe0"),
                format!(
                    "the file is of a propeller of {:.3} in diameter, the vehicle's is {:.3} in",
                    2.0 * b.radius / 0.0254,
                    diameter / 0.0254
                ),
            );
        }
        (
            b.stations,
            shown.clone(),
            format!("APC PE0 file {shown}"),
            Some(b.blades),
        )
    } else {
        let Some(p) = pitch else {
            return c.err(
                g.span(),
                field,
                "give one of uiuc (a geometry file), apc_pe0 (an APC PE0 file) or pitch (a generic planform)",
            );
        };
        let s = sources::generic_planform(diameter, p);
        (
            s,
            format!("{:.3}x{:.3} generic", diameter / 0.0254, p / 0.0254),
            format!(
                "generic planform: the APC 11x4.7SF's measured c/R (UIUC Vol. 1), blade angles of a {:.3} in pitch helix",
                p / 0.0254
            ),
            None,
        )
    };
    if given > 1 {
        return c.err(g.span(), field, "give only one of uiuc and apc_pe0");
    }
    if let Some(fb) = file_blades {
        if fb != blades {
            return c.err(
                g.span(),
                field,
                format!("the PE0 file's propeller has {fb} blades, the vehicle's {blades}"),
            );
        }
    }
    let (r, chord, beta) = stations;
    let base = PropellerGeometry {
        name: gg.from_name.clone().unwrap_or_else(|| default_name.clone()),
        source: gg.source.clone().unwrap_or(default_source),
        radius: 0.5 * diameter,
        blades,
        sections: sources::apc_sections(r[0]),
        r,
        chord,
        beta_deg: beta,
    };
    let geometry = match (
        &gg.from_diameter,
        &gg.from_pitch,
        gg.uiuc.is_some() || gg.apc_pe0.is_some(),
    ) {
        (Some(fd), Some(fp), true) => {
            let from_d = c.positive(fd, &format!("{field}.from_diameter"), Kind::Length)?;
            let from_p = c.positive(fp, &format!("{field}.from_pitch"), Kind::Length)?;
            let Some(p) = pitch else {
                return c.err(
                    g.span(),
                    &format!("{field}.pitch"),
                    "missing: the pitch to rescale the file's blade angles to",
                );
            };
            let inch = |x: f64| x / 0.0254;
            let name = name
                .map(str::to_owned)
                .unwrap_or_else(|| format!("{}x{} (derived from {})", inch(diameter), inch(p), base.name));
            let source = format!(
                "derived: {} measured c/R kept, D = {} in, tan(beta) scaled by ({}/{})/({}/{}) for a {} in pitch",
                base.name,
                inch(diameter),
                inch(p),
                inch(diameter),
                inch(from_p),
                inch(from_d),
                inch(p)
            );
            base.rescaled(&name, &source, diameter, (p / diameter) / (from_p / from_d))
        }
        (None, None, _) => {
            if pitch.is_some() && given == 1 {
                return c.err(
                    g.span(),
                    &format!("{field}.pitch"),
                    "a pitch with a geometry file rescales it: give from_diameter and from_pitch too",
                );
            }
            PropellerGeometry {
                name: name.map(str::to_owned).unwrap_or(base.name.clone()),
                ..base
            }
        }
        _ => {
            return c.err(
                g.span(),
                field,
                "from_diameter and from_pitch go together, with a geometry file",
            )
        }
    };
    geometry.validate().or_else(|e| c.err(g.span(), field, e))?;
    Ok(geometry)
}

pub(super) fn propeller(c: &Ctx, p: &Spanned<file::Propeller>) -> R<(PropellerGeometry, Vec<Airfoil>)> {
    let pr = p.get_ref();
    let blades = *pr.blades.get_ref();
    if !(2..=8).contains(&blades) {
        return c.err(
            pr.blades.span(),
            "propeller.blades",
            format!("{blades} blades: 2 to 8 are modelled"),
        );
    }
    let diameter = c.positive(&pr.diameter, "propeller.diameter", Kind::Length)?;
    let mut geometry = geometry(
        c,
        &pr.geometry,
        "propeller.geometry",
        diameter,
        blades,
        pr.name.as_deref(),
    )?;
    let airfoils = match &pr.airfoils {
        None => vec![rotor_aero::eppler_e63(), rotor_aero::clark_y()],
        Some(list) => {
            let mut out = Vec::new();
            for (k, a) in list.get_ref().iter().enumerate() {
                let field = format!("propeller.airfoils[{k}]");
                out.push(match a.get_ref() {
                    file::AirfoilSpec::Builtin(n) => builtin_airfoil(n).map_or_else(
                        || c.err(a.span(), &field, format!("'{n}' is not a built-in airfoil (eppler_e63, clark_y); give {{ name, files }} for your own polars")),
                        Ok,
                    )?,
                    file::AirfoilSpec::Files(f) => {
                        let mut tables = Vec::new();
                        for name in &f.files {
                            let spanned = Spanned::new(a.span(), name.clone());
                            let (shown, text) = c.read(&spanned, &field)?;
                            tables.push(PolarTable::parse_xflr5(&shown, &text).or_else(|e| c.err(a.span(), &field, e))?);
                        }
                        Airfoil::new(&f.name, f.source.as_deref().unwrap_or("polar files of the vehicle"), tables)
                            .or_else(|e| c.err(a.span(), &field, e))?
                    }
                });
            }
            if out.is_empty() {
                return c.err(list.span(), "propeller.airfoils", "no airfoils");
            }
            out
        }
    };
    if let Some(sections) = &pr.sections {
        let edges: Vec<(f64, usize)> = sections
            .get_ref()
            .iter()
            .map(|s| (s.get_ref().to, s.get_ref().airfoil))
            .collect();
        for (k, (s, &(_, a))) in sections.get_ref().iter().zip(&edges).enumerate() {
            if a == 0 || a > airfoils.len() {
                return c.err(
                    s.span(),
                    &format!("propeller.sections[{k}].airfoil"),
                    format!("{a}: the airfoils are numbered 1 to {}", airfoils.len()),
                );
            }
        }
        geometry.sections = sources::sections_from(
            geometry.r[0],
            &edges.iter().map(|&(t, a)| (t, a - 1)).collect::<Vec<_>>(),
        );
        geometry
            .validate()
            .or_else(|e| c.err(sections.span(), "propeller.sections", e))?;
    } else if airfoils.len() != 2 {
        return c.err(
            p.span(),
            "propeller.sections",
            format!("{} airfoils: give the sections that use them", airfoils.len()),
        );
    }
    Ok((geometry, airfoils))
}
