//! Model variants: one binary serving another model identifier with other
//! start values (docs/ARCHITECTURE.md §5.7).
//!
//! A vehicle built from a vehicle file is the plant with its own
//! parameters and its own load map: the same code, so the same binary, but
//! another FMU — its own `modelIdentifier` (and shared-library name), its own
//! start values in the modelDescription, its own GUID. The FMU carries
//! `resources/variant.txt`:
//!
//! ```text
//! # quadrotor-fmu model variant
//! model_identifier = Small500
//! description = A 1.5 kg quadrotor on APC 11x4.7SF propellers
//! start mass = 1.52
//! start loadmap_file = loadmap_Small500.bin
//! ```
//!
//! At fmi2Instantiate the export layer reads it (by the policy of
//! [`crate::parameter_file`]), applies the start values through the variable
//! table's setters and checks the result against the table's ranges, exactly
//! as fmi2SetXXX before initialization would, and then computes the
//! modelDescription this variant has ([`Variant::model_description`]): the
//! GUID it derives from it is the one the importer must pass. The packager
//! calls the same function, so the archive's modelDescription and the
//! binary's expectation agree by construction; a file edited after
//! packaging gives another GUID and fmi2Instantiate refuses it, naming both.
//! fmi2Reset returns to the variant's values, an FMU state carries the
//! variant's GUID.

use std::fmt::Write as _;
use std::path::Path;

use crate::fmi2::model_description::{generate_as, real, Identity};
use crate::model::FmuModel;
use crate::parameter_file::{FileParameter, Reach};
use crate::variables::{Access, Causality, Variability};

/// The variant file in an FMU's resources.
pub const VARIANT_FILE: FileParameter = FileParameter {
    parameter: "the model variant",
    what: "model-variant file",
    reach: Reach::Resources,
    max_bytes: 1 << 20,
};

/// Its name in the resources.
pub const VARIANT_FILE_NAME: &str = "variant.txt";

/// The first line of a variant file.
const HEADER: &str = "# quadrotor-fmu model variant";

/// A model variant: an identity and start values of parameters and inputs.
#[derive(Debug, Clone, PartialEq)]
pub struct Variant {
    /// The `modelIdentifier`: letters, digits and `_`, not starting with a
    /// digit.
    pub model_identifier: String,
    /// The description.
    pub description: String,
    /// (parameter name, value as the modelDescription's `start` writes it).
    pub starts: Vec<(String, String)>,
}

impl Variant {
    /// A variant of `M` named `model_identifier` with `starts` taken from
    /// `model`'s current values: every parameter and input whose value
    /// differs from `M`'s defaults (as the modelDescription writes it).
    pub fn of<M: FmuModel>(model_identifier: &str, description: &str, model: &M, defaults: &M) -> Variant {
        let table = &M::interface().table;
        let starts = table
            .all()
            .iter()
            .filter(|v| settable(v.causality, v.variability))
            .filter_map(|v| {
                let now = value_text(&v.access, model);
                (now != value_text(&v.access, defaults)).then(|| (v.name.to_owned(), now))
            })
            .collect();
        Variant {
            model_identifier: model_identifier.to_owned(),
            description: description.to_owned(),
            starts,
        }
    }

    /// The file's text ([`Variant::parse`] reads it back).
    pub fn to_text(&self) -> String {
        let mut s = format!(
            "{HEADER}\nmodel_identifier = {}\ndescription = {}\n",
            self.model_identifier,
            self.description.replace('\n', " ")
        );
        for (name, value) in &self.starts {
            let _ = writeln!(s, "start {name} = {value}");
        }
        s
    }

    /// Parse a variant file; `origin` names it in messages.
    pub fn parse(text: &str, origin: &str) -> Result<Variant, String> {
        let mut lines = text.lines().enumerate();
        match lines.next() {
            Some((_, l)) if l.trim_end() == HEADER => {}
            _ => {
                return Err(format!(
                    "{origin}: line 1: expected '{HEADER}': not a model-variant file"
                ))
            }
        }
        let (mut id, mut description, mut starts) = (None, None, Vec::new());
        for (n, line) in lines {
            let at = |why: String| format!("{origin}: line {}: {why}", n + 1);
            let line = line.trim_end();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let Some((key, value)) = line.split_once(" = ") else {
                return Err(at("expected 'key = value'".into()));
            };
            match key {
                "model_identifier" => id = Some(value.to_owned()),
                "description" => description = Some(value.to_owned()),
                k => match k.strip_prefix("start ") {
                    Some(name) if !name.is_empty() => starts.push((name.to_owned(), value.to_owned())),
                    _ => return Err(at("expected model_identifier, description or 'start NAME'".into())),
                },
            }
        }
        let model_identifier = id.ok_or_else(|| format!("{origin}: no model_identifier"))?;
        let ok = model_identifier
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
            && model_identifier.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
        if !ok {
            return Err(format!(
                "{origin}: model_identifier '{}' is not an identifier",
                crate::parameter_file::excerpt(&model_identifier)
            ));
        }
        Ok(Variant {
            model_identifier,
            description: description.ok_or_else(|| format!("{origin}: no description"))?,
            starts,
        })
    }

    /// Apply the start values to `m` through the variable table's setters,
    /// then check every value against the table's ranges (what fmi2SetXXX
    /// before initialization does); the message names the parameter.
    pub fn apply<M: FmuModel>(&self, m: &mut M) -> Result<(), String> {
        let table = &M::interface().table;
        for (name, text) in &self.starts {
            let v = table
                .by_name(name)
                .ok_or_else(|| format!("the variant sets '{name}', which {} has not", M::MODEL_IDENTIFIER))?;
            if !settable(v.causality, v.variability) {
                return Err(format!(
                    "the variant sets '{name}', which is not a parameter or an input"
                ));
            }
            let bad = |what: &str| format!("the variant's {name} = '{text}' is not {what}");
            match &v.access {
                Access::Real { set: Some(set), .. } => {
                    let x: f64 = text.parse().map_err(|_| bad("a number"))?;
                    if !x.is_finite() {
                        return Err(bad("finite"));
                    }
                    set(m, x).map_err(|e| format!("the variant's {name}: {e}"))?;
                }
                Access::Integer { set: Some(set), .. } | Access::Enumeration { set: Some(set), .. } => {
                    let x: i32 = text.parse().map_err(|_| bad("an integer"))?;
                    set(m, x).map_err(|e| format!("the variant's {name}: {e}"))?;
                }
                Access::Boolean { set: Some(set), .. } => {
                    let x = match text.as_str() {
                        "true" => true,
                        "false" => false,
                        _ => return Err(bad("true or false")),
                    };
                    set(m, x).map_err(|e| format!("the variant's {name}: {e}"))?;
                }
                Access::String { set: Some(set), .. } => {
                    set(m, text).map_err(|e| format!("the variant's {name}: {e}"))?;
                }
                _ => return Err(format!("the variant sets '{name}', which cannot be set")),
            }
        }
        table.check_values(m).map_err(|e| format!("the variant: {e}"))
    }

    /// `(guid, modelDescription.xml)` of the variant: `M`'s table with the
    /// start values of `defaults` (to which [`Variant::apply`] was applied)
    /// under the variant's identity.
    pub fn model_description<M: FmuModel>(&self, defaults: &M) -> (String, String) {
        let iface = M::interface();
        generate_as(
            self.identity(),
            &iface.table,
            &iface.units,
            &iface.default_experiment,
            defaults,
        )
    }

    /// The identity the modelDescription gives the variant.
    pub fn identity(&self) -> Identity<'_> {
        Identity {
            model_identifier: &self.model_identifier,
            description: &self.description,
        }
    }

    /// The variant in `resources`, if the FMU carries one (`Ok(None)` when
    /// it has no variant file); read by the policy of
    /// [`crate::parameter_file`].
    pub fn read(resources: &Path) -> Result<Option<Variant>, String> {
        if std::fs::symlink_metadata(resources.join(VARIANT_FILE_NAME)).is_err() {
            return Ok(None);
        }
        let text = VARIANT_FILE.read_text(VARIANT_FILE_NAME, Some(resources))?;
        Variant::parse(&text, VARIANT_FILE_NAME).map(Some)
    }
}

/// What a variant may give a start value: parameters and inputs (both
/// have one in the modelDescription and may be set before initialization).
fn settable(causality: Causality, variability: Variability) -> bool {
    matches!(causality, Causality::Parameter | Causality::Input) && variability != Variability::Constant
}

/// A parameter's value as the modelDescription's `start` writes it.
fn value_text<M>(access: &Access<M>, m: &M) -> String {
    match access {
        Access::Real { get, .. } => real(get(m)),
        Access::Integer { get, .. } | Access::Enumeration { get, .. } => get(m).to_string(),
        Access::Boolean { get, .. } => if get(m) { "true" } else { "false" }.to_owned(),
        Access::String { get, .. } => get(m).to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_variant_file_round_trips_and_a_broken_one_is_named() {
        let v = Variant {
            model_identifier: "Small500".into(),
            description: "a small one".into(),
            starts: vec![("mass".into(), "1.52".into()), ("loadmap_file".into(), "m.bin".into())],
        };
        assert_eq!(Variant::parse(&v.to_text(), "v.txt").unwrap(), v);
        let e = Variant::parse("model_identifier = X\n", "v.txt").unwrap_err();
        assert!(e.contains("not a model-variant file"), "{e}");
        let e = Variant::parse(&format!("{HEADER}\nmodel_identifier = 9x\ndescription = d\n"), "v.txt").unwrap_err();
        assert!(e.contains("is not an identifier"), "{e}");
        let e = Variant::parse(&format!("{HEADER}\nmass: 3\n"), "v.txt").unwrap_err();
        assert!(e.contains("line 2: expected 'key = value'"), "{e}");
    }
}
