//! Generation of `modelDescription.xml` from a model's variable table.
//!
//! Deterministic (no timestamp), so the committed copy under
//! `modelDescription/` can be compared byte for byte; the GUID is a
//! name-based (v5) UUID of the document's content with the GUID left empty, so
//! any change of the interface changes the GUID and nothing else does.

use std::fmt::Write as _;

use crate::logging::Category;
use crate::model::FmuModel;
use crate::variables::{Access, BaseType, Causality, Initial, Variability, VariableTable};

/// A `<Unit>` with its SI base-unit exponents and display units.
#[derive(Debug, Clone)]
pub struct UnitDefinition {
    /// Unit name as used by variables (`m/s2`, `N.m`, ...).
    pub name: &'static str,
    /// Exponents of kg, m, s, A, K, mol, cd, rad (in that order).
    pub exponents: [i8; 8],
    /// Display units: (name, factor) with display = factor · value.
    pub display_units: &'static [(&'static str, f64)],
}

const BASE_UNIT_NAMES: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, Copy)]
pub struct DefaultExperiment {
    /// Start time \[s\].
    pub start_time: f64,
    /// Stop time \[s\].
    pub stop_time: f64,
    /// Relative tolerance (informative for a fixed-step slave).
    pub tolerance: f64,
    /// Communication step \[s\].
    pub step_size: f64,
}

/// Escape text for an XML attribute.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// Format a Real so that it parses back to the same bits (xs:double).
pub fn real(v: f64) -> String {
    format!("{v:?}")
}

fn causality(c: Causality) -> &'static str {
    c.name()
}

fn variability(v: Variability) -> &'static str {
    v.name()
}

fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// The start value of a variable as XML attribute text, read from `defaults`.
pub(crate) fn start_text<M>(access: &Access<M>, defaults: &M) -> String {
    match access {
        Access::Real { get, .. } => real(get(defaults)),
        Access::Integer { get, .. } | Access::Enumeration { get, .. } => get(defaults).to_string(),
        Access::Boolean { get, .. } => if get(defaults) { "true" } else { "false" }.to_owned(),
        Access::String { get, .. } => escape(get(defaults)),
    }
}

/// What a modelDescription calls its model: the `modelIdentifier` (also
/// the shared library's name) and the one-line description. A model's own
/// are its [`FmuModel`] constants ([`Identity::of`]); a model variant
/// (`crate::variant`) has its own.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Identity<'a> {
    /// `modelIdentifier` and `modelName`.
    pub model_identifier: &'a str,
    /// `description`.
    pub description: &'a str,
}

impl Identity<'static> {
    /// The model's own identity.
    pub fn of<M: FmuModel>() -> Identity<'static> {
        Identity {
            model_identifier: M::MODEL_IDENTIFIER,
            description: M::DESCRIPTION,
        }
    }
}

/// Generate `(guid, modelDescription.xml)`.
pub fn generate<M: FmuModel>(
    table: &VariableTable<M>,
    units: &[UnitDefinition],
    experiment: &DefaultExperiment,
    defaults: &M,
) -> (String, String) {
    generate_as(Identity::of::<M>(), table, units, experiment, defaults)
}

/// Generate `(guid, modelDescription.xml)` under `identity`: the GUID is a
/// name-based UUID of the whole description, so a description that differs
/// in anything (a start value, the identifier) has another GUID.
pub fn generate_as<M: FmuModel>(
    identity: Identity,
    table: &VariableTable<M>,
    units: &[UnitDefinition],
    experiment: &DefaultExperiment,
    defaults: &M,
) -> (String, String) {
    let body = document::<M>(identity, table, units, experiment, defaults, "@GUID@");
    let guid = format!(
        "{{{}}}",
        uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_OID, body.as_bytes()).hyphenated()
    );
    (guid.clone(), body.replace("@GUID@", &guid))
}

fn document<M: FmuModel>(
    identity: Identity,
    table: &VariableTable<M>,
    units: &[UnitDefinition],
    experiment: &DefaultExperiment,
    defaults: &M,
    guid: &str,
) -> String {
    let mut x = String::new();
    let id = identity.model_identifier;
    // `write!` into a String cannot fail.
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{id}" guid="{guid}" description="{}" author="quadrotor-fmu developers" version="{}" copyright="{}" license="{}" generationTool="quadrotor-fmu {}" variableNamingConvention="flat">"#,
        escape(identity.description),
        env!("CARGO_PKG_VERSION"),
        escape(M::COPYRIGHT),
        escape(M::LICENSE),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{id}" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>"#
    );
    let _ = writeln!(x, "  <UnitDefinitions>");
    for u in units {
        let _ = writeln!(x, r#"    <Unit name="{}">"#, escape(u.name));
        let mut base = String::new();
        for (name, e) in BASE_UNIT_NAMES.iter().zip(u.exponents) {
            if e != 0 {
                let _ = write!(base, r#" {name}="{e}""#);
            }
        }
        let _ = writeln!(x, "      <BaseUnit{base}/>");
        for (name, factor) in u.display_units {
            let _ = writeln!(
                x,
                r#"      <DisplayUnit name="{}" factor="{}"/>"#,
                escape(name),
                real(*factor)
            );
        }
        let _ = writeln!(x, "    </Unit>");
    }
    let _ = writeln!(x, "  </UnitDefinitions>");
    // FMI 2.0.4 §2.2.3: after UnitDefinitions, before LogCategories.
    let types = table.enumeration_types();
    if !types.is_empty() {
        let _ = writeln!(x, "  <TypeDefinitions>");
        for ty in types {
            let _ = writeln!(
                x,
                r#"    <SimpleType name="{}" description="{}">"#,
                escape(ty.name),
                escape(ty.description)
            );
            let _ = writeln!(x, "      <Enumeration>");
            for item in ty.items {
                let _ = writeln!(
                    x,
                    r#"        <Item name="{}" value="{}" description="{}"/>"#,
                    escape(item.name),
                    item.value,
                    escape(item.description)
                );
            }
            let _ = writeln!(x, "      </Enumeration>");
            let _ = writeln!(x, "    </SimpleType>");
        }
        let _ = writeln!(x, "  </TypeDefinitions>");
    }
    let _ = writeln!(x, "  <LogCategories>");
    for c in Category::ALL {
        let _ = writeln!(
            x,
            r#"    <Category name="{}" description="{}"/>"#,
            c.name(),
            escape(c.description())
        );
    }
    let _ = writeln!(x, "  </LogCategories>");
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="{}" stopTime="{}" tolerance="{}" stepSize="{}"/>"#,
        real(experiment.start_time),
        real(experiment.stop_time),
        real(experiment.tolerance),
        real(experiment.step_size)
    );
    let _ = writeln!(x, "  <ModelVariables>");
    for (i, v) in table.all().iter().enumerate() {
        let _ = writeln!(x, "    <!-- index {} -->", i + 1);
        let mut attrs = format!(
            r#"name="{}" valueReference="{}" causality="{}" variability="{}""#,
            escape(v.name),
            v.vr,
            causality(v.causality),
            variability(v.variability)
        );
        if let (Some(init), true) = (v.effective_initial(), v.causality != Causality::Input) {
            let _ = write!(attrs, r#" initial="{}""#, initial(init));
        }
        let _ = writeln!(
            x,
            r#"    <ScalarVariable {attrs} description="{}">"#,
            escape(v.description)
        );
        let mut t = String::new();
        if let Some(ty) = v.access.enumeration() {
            let _ = write!(t, r#" declaredType="{}""#, escape(ty.name));
        }
        if v.base_type() == BaseType::Real {
            if let Some(u) = v.unit {
                let _ = write!(t, r#" unit="{}""#, escape(u));
            }
            if let Some(d) = v.display_unit {
                let _ = write!(t, r#" displayUnit="{}""#, escape(d));
            }
        }
        if let Some(min) = v.min {
            let _ = write!(t, r#" min="{}""#, fmt_bound(v.base_type(), min));
        }
        if let Some(max) = v.max {
            let _ = write!(t, r#" max="{}""#, fmt_bound(v.base_type(), max));
        }
        if v.has_start() {
            let _ = write!(t, r#" start="{}""#, start_text(&v.access, defaults));
        }
        let _ = writeln!(x, "      <{}{t}/>", v.base_type().name());
        let _ = writeln!(x, "    </ScalarVariable>");
    }
    let _ = writeln!(x, "  </ModelVariables>");
    let _ = writeln!(x, "  <ModelStructure>");
    let _ = writeln!(x, "    <Outputs>");
    for (i, v) in table.all().iter().enumerate() {
        if v.causality == Causality::Output {
            // No direct feedthrough: outputs are functions of the state and of
            // the inputs held over the last step (see the model docs).
            let _ = writeln!(x, r#"      <Unknown index="{}" dependencies=""/>"#, i + 1);
        }
    }
    let _ = writeln!(x, "    </Outputs>");
    let _ = writeln!(x, "    <InitialUnknowns>");
    for (i, v) in table.all().iter().enumerate() {
        if v.causality == Causality::Output
            && matches!(v.effective_initial(), Some(Initial::Calculated | Initial::Approx))
        {
            let mut deps: Vec<usize> = table
                .initial_dependencies(v)
                .iter()
                .map(|n| table.index_of(n).expect("resolved from the table"))
                .collect();
            deps.sort_unstable();
            deps.dedup();
            let list: Vec<String> = deps.iter().map(|d| d.to_string()).collect();
            let _ = writeln!(
                x,
                r#"      <Unknown index="{}" dependencies="{}"/>"#,
                i + 1,
                list.join(" ")
            );
        }
    }
    let _ = writeln!(x, "    </InitialUnknowns>");
    let _ = writeln!(x, "  </ModelStructure>");
    let _ = writeln!(x, "</fmiModelDescription>");
    x
}

fn fmt_bound(t: BaseType, v: f64) -> String {
    match t {
        BaseType::Integer | BaseType::Enumeration => format!("{}", v as i64),
        _ => real(v),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_round_trip_through_text() {
        for v in [600.0, 3.8818e-5, 0.1 + 0.2, -1e300, 5e-324] {
            assert_eq!(real(v).parse::<f64>().unwrap().to_bits(), v.to_bits());
        }
    }

    #[test]
    fn escaping() {
        assert_eq!(escape(r#"a<b & "c">'"#), "a&lt;b &amp; &quot;c&quot;&gt;&apos;");
    }
}
