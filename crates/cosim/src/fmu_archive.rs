//! An `.fmu` archive: extracted into a private directory, its
//! `modelDescription.xml` read into [`ModelDescription`].
//!
//! Extraction goes to a fresh directory under the system's temporary
//! directory (`$TMPDIR`, named `quadrotor-cosim-<random>`), removed again when
//! the [`FmuArchive`] is dropped; [`FmuArchive::open_in`] extracts into a
//! directory of the caller's instead (kept). Members whose names would land
//! outside the directory (absolute paths, `..`) are refused.

use std::collections::HashMap;
use std::io::Read;
use std::path::{Path, PathBuf};

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use super::error::{Error, Result};

/// The base type of a scalar variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    /// `<Real>`: `fmi2Real`.
    Real,
    /// `<Integer>`: `fmi2Integer`.
    Integer,
    /// `<Boolean>`: `fmi2Boolean`.
    Boolean,
    /// `<String>`: `fmi2String`.
    String,
    /// `<Enumeration>`: accessed as `fmi2Integer`.
    Enumeration,
}

impl VarType {
    /// The type as written in modelDescription.xml.
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Enumeration => "Enumeration",
        }
    }

    /// The type for messages: an Enumeration says that it takes Integers.
    pub fn label(self) -> &'static str {
        match self {
            VarType::Enumeration => "Enumeration (set and read as Integer)",
            t => t.name(),
        }
    }

    /// The FMI API the value goes through (Enumeration uses Integer's).
    pub fn access(self) -> VarType {
        if self == VarType::Enumeration {
            VarType::Integer
        } else {
            self
        }
    }
}

pub use fmi_export::variables::{Causality, Variability};

/// One `<ScalarVariable>`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    /// `name`.
    pub name: String,
    /// `valueReference` (unique per base type only).
    pub vr: u32,
    /// Base type.
    pub kind: VarType,
    /// `causality`.
    pub causality: Causality,
    /// `variability`.
    pub variability: Variability,
    /// `initial`, as written (None: the attribute is absent and the
    /// standard's default for the causality and variability applies).
    pub initial: Option<String>,
    /// `start`, as written.
    pub start: Option<String>,
    /// `unit` of a Real, if any.
    pub unit: Option<String>,
    /// `description`.
    pub description: Option<String>,
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DefaultExperiment {
    /// `startTime` \[s\].
    pub start_time: Option<f64>,
    /// `stopTime` \[s\].
    pub stop_time: Option<f64>,
    /// `tolerance`.
    pub tolerance: Option<f64>,
    /// `stepSize` \[s\].
    pub step_size: Option<f64>,
}

/// What the master needs from `modelDescription.xml`.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    /// `fmiVersion` (always "2.0" here: anything else is refused).
    pub fmi_version: String,
    /// `modelName`.
    pub model_name: String,
    /// `guid`, passed to `fmi2Instantiate`.
    pub guid: String,
    /// `<CoSimulation modelIdentifier>`: the shared library's name.
    pub model_identifier: String,
    /// `canHandleVariableCommunicationStepSize`.
    pub can_handle_variable_step: bool,
    /// `<DefaultExperiment>`, if present.
    pub default_experiment: Option<DefaultExperiment>,
    /// Every attribute of `<CoSimulation>` as written (the capability
    /// flags: `canGetAndSetFMUstate`, `providesDirectionalDerivative`, …).
    pub co_simulation: std::collections::BTreeMap<String, String>,
    /// The scalar variables in document order.
    pub variables: Vec<ScalarVariable>,
    /// The names of `<LogCategories>`, in document order.
    pub log_categories: Vec<String>,
    by_name: HashMap<String, usize>,
}

impl ModelDescription {
    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }

    /// The name of the variable with value reference `vr` of the API type
    /// `kind` (for the `#r12#` references of FMI log messages).
    pub fn name_of(&self, kind: VarType, vr: u32) -> Option<&str> {
        self.variables
            .iter()
            .find(|v| v.vr == vr && v.kind.access() == kind.access())
            .map(|v| v.name.as_str())
    }

    /// Parse modelDescription.xml text; `origin` names the file in errors.
    pub fn parse(xml: &str, origin: &Path) -> Result<Self> {
        parse_model_description(xml, origin)
    }
}

/// An extracted `.fmu`.
#[derive(Debug)]
pub struct FmuArchive {
    path: PathBuf,
    dir: PathBuf,
    // Removes the extraction directory on drop (None: the caller's directory).
    _temp: Option<tempfile::TempDir>,
    /// The parsed modelDescription.xml.
    pub model: ModelDescription,
}

impl FmuArchive {
    /// Extract `path` into a fresh temporary directory (removed on drop) and
    /// read its modelDescription.xml.
    pub fn open(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let temp = tempfile::Builder::new()
            .prefix("quadrotor-cosim-")
            .tempdir()
            .map_err(|e| Error::archive(path, format!("cannot create an extraction directory: {e}")))?;
        let dir = temp.path().to_path_buf();
        Self::extract(path, dir, Some(temp))
    }

    /// Extract `path` into `dir` (created if needed, kept afterwards).
    pub fn open_in(path: impl AsRef<Path>, dir: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let dir = dir.as_ref();
        std::fs::create_dir_all(dir).map_err(|e| Error::archive(path, format!("{}: {e}", dir.display())))?;
        Self::extract(path, dir.to_path_buf(), None)
    }

    fn extract(path: &Path, dir: PathBuf, temp: Option<tempfile::TempDir>) -> Result<Self> {
        let file = std::fs::File::open(path).map_err(|e| Error::archive(path, format!("cannot open: {e}")))?;
        let mut zip =
            zip::ZipArchive::new(file).map_err(|e| Error::archive(path, format!("not a zip archive: {e}")))?;
        let mut xml = None;
        for i in 0..zip.len() {
            let mut member = zip
                .by_index(i)
                .map_err(|e| Error::archive(path, format!("member {i}: {e}")))?;
            let raw_name = member.name().to_string();
            let Some(relative) = member.enclosed_name() else {
                return Err(Error::archive(
                    path,
                    format!("member '{raw_name}' would be extracted outside the FMU's directory"),
                ));
            };
            let target = dir.join(relative);
            if member.is_dir() {
                std::fs::create_dir_all(&target).map_err(|e| Error::archive(path, format!("{raw_name}: {e}")))?;
                continue;
            }
            if let Some(parent) = target.parent() {
                std::fs::create_dir_all(parent).map_err(|e| Error::archive(path, format!("{raw_name}: {e}")))?;
            }
            let mut bytes = Vec::with_capacity(member.size() as usize);
            member
                .read_to_end(&mut bytes)
                .map_err(|e| Error::archive(path, format!("{raw_name}: {e}")))?;
            std::fs::write(&target, &bytes).map_err(|e| Error::archive(path, format!("{}: {e}", target.display())))?;
            if raw_name == "modelDescription.xml" {
                xml = Some(bytes);
            }
        }
        let xml = xml.ok_or_else(|| Error::model_description(path, "the archive has no modelDescription.xml"))?;
        let xml = String::from_utf8(xml).map_err(|e| Error::model_description(path, format!("not UTF-8: {e}")))?;
        let model = ModelDescription::parse(&xml, path)?;
        Ok(FmuArchive {
            path: path.to_path_buf(),
            dir,
            _temp: temp,
            model,
        })
    }

    /// The `.fmu` file this was extracted from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The extraction directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// `binaries/<platform>/<modelIdentifier>.<ext>` of this machine.
    pub fn binary_path(&self) -> PathBuf {
        let (platform, ext) = platform();
        self.dir
            .join("binaries")
            .join(platform)
            .join(format!("{}.{ext}", self.model.model_identifier))
    }

    /// The `file://` URI of the `resources/` directory, percent-encoded
    /// (RFC 3986: every byte outside the unreserved set and `/`), as
    /// `fmi2Instantiate`'s `fmuResourceLocation` wants it.
    pub fn resource_uri(&self) -> String {
        file_uri(&self.dir.join("resources"))
    }
}

/// The FMI 2.0 platform folder and library extension of this build.
fn platform() -> (&'static str, &'static str) {
    if cfg!(target_os = "windows") {
        (
            if cfg!(target_pointer_width = "64") {
                "win64"
            } else {
                "win32"
            },
            "dll",
        )
    } else if cfg!(target_os = "macos") {
        (
            if cfg!(target_pointer_width = "64") {
                "darwin64"
            } else {
                "darwin32"
            },
            "dylib",
        )
    } else if cfg!(target_pointer_width = "64") {
        ("linux64", "so")
    } else {
        ("linux32", "so")
    }
}

/// `file:///…` for an absolute path, percent-encoded.
pub(crate) fn file_uri(path: &Path) -> String {
    let absolute = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let text = absolute.to_string_lossy();
    let mut uri = String::from("file://");
    if !text.starts_with('/') {
        uri.push('/'); // a Windows drive path: file:///C:/...
    }
    for &b in text.as_bytes() {
        match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' => uri.push(b as char),
            b'\\' => uri.push('/'),
            b':' if cfg!(windows) => uri.push(':'),
            _ => uri.push_str(&format!("%{b:02X}")),
        }
    }
    uri
}

// ------------------------------------------------------------------ parsing

fn attributes(e: &BytesStart<'_>, origin: &Path) -> Result<HashMap<String, String>> {
    let mut map = HashMap::new();
    for a in e.attributes() {
        let a = a.map_err(|err| Error::model_description(origin, format!("bad attribute: {err}")))?;
        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let value = a
            .unescape_value()
            .map_err(|err| Error::model_description(origin, format!("attribute {key}: {err}")))?
            .into_owned();
        map.insert(key, value);
    }
    Ok(map)
}

fn parse_f64(map: &HashMap<String, String>, key: &str, origin: &Path) -> Result<Option<f64>> {
    map.get(key)
        .map(|s| {
            s.trim()
                .parse::<f64>()
                .map_err(|_| Error::model_description(origin, format!("{key}=\"{s}\" is not a number")))
        })
        .transpose()
}

fn parse_model_description(xml: &str, origin: &Path) -> Result<ModelDescription> {
    let mut reader = Reader::from_str(xml);
    let mut root: Option<HashMap<String, String>> = None;
    let mut cs: Option<HashMap<String, String>> = None;
    let mut default_experiment = None;
    let mut variables: Vec<ScalarVariable> = Vec::new();
    let mut log_categories: Vec<String> = Vec::new();
    // attributes of the <ScalarVariable> being read, until its type element
    let mut open_variable: Option<HashMap<String, String>> = None;
    loop {
        let event = reader.read_event().map_err(|e| {
            Error::model_description(origin, format!("XML error at byte {}: {e}", reader.buffer_position()))
        })?;
        let (start, empty) = match &event {
            Event::Start(e) => (Some(e), false),
            Event::Empty(e) => (Some(e), true),
            Event::End(e) if e.name().as_ref() == b"ScalarVariable" => {
                if let Some(attrs) = open_variable.take() {
                    return Err(Error::model_description(
                        origin,
                        format!(
                            "ScalarVariable '{}' has no type element (Real, Integer, ...)",
                            attrs.get("name").map_or("?", String::as_str)
                        ),
                    ));
                }
                (None, false)
            }
            Event::Eof => break,
            _ => (None, false),
        };
        let Some(e) = start else { continue };
        match e.name().as_ref() {
            b"fmiModelDescription" => root = Some(attributes(e, origin)?),
            b"CoSimulation" => cs = Some(attributes(e, origin)?),
            b"Category" => {
                if let Some(name) = attributes(e, origin)?.remove("name") {
                    log_categories.push(name);
                }
            }
            b"DefaultExperiment" => {
                let a = attributes(e, origin)?;
                default_experiment = Some(DefaultExperiment {
                    start_time: parse_f64(&a, "startTime", origin)?,
                    stop_time: parse_f64(&a, "stopTime", origin)?,
                    tolerance: parse_f64(&a, "tolerance", origin)?,
                    step_size: parse_f64(&a, "stepSize", origin)?,
                });
            }
            b"ScalarVariable" => {
                if empty {
                    return Err(Error::model_description(origin, "a ScalarVariable has no type element"));
                }
                open_variable = Some(attributes(e, origin)?);
            }
            kind @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration") => {
                let Some(sv) = open_variable.take() else { continue };
                let kind = match kind {
                    b"Real" => VarType::Real,
                    b"Integer" => VarType::Integer,
                    b"Boolean" => VarType::Boolean,
                    b"String" => VarType::String,
                    _ => VarType::Enumeration,
                };
                let t = attributes(e, origin)?;
                variables.push(scalar_variable(sv, kind, t, origin)?);
            }
            _ => {}
        }
    }
    let root = root.ok_or_else(|| Error::model_description(origin, "no <fmiModelDescription> element"))?;
    let get = |map: &HashMap<String, String>, key: &str, element: &str| -> Result<String> {
        map.get(key)
            .cloned()
            .ok_or_else(|| Error::model_description(origin, format!("<{element}> has no {key} attribute")))
    };
    let fmi_version = get(&root, "fmiVersion", "fmiModelDescription")?;
    if fmi_version != "2.0" {
        return Err(Error::model_description(
            origin,
            format!("fmiVersion=\"{fmi_version}\": this master runs FMI 2.0 FMUs only"),
        ));
    }
    let cs =
        cs.ok_or_else(|| Error::model_description(origin, "no <CoSimulation> element: not a Co-Simulation FMU"))?;
    let mut by_name = HashMap::new();
    for (i, v) in variables.iter().enumerate() {
        if by_name.insert(v.name.clone(), i).is_some() {
            return Err(Error::model_description(
                origin,
                format!("variable '{}' is declared twice", v.name),
            ));
        }
    }
    Ok(ModelDescription {
        model_name: get(&root, "modelName", "fmiModelDescription")?,
        guid: get(&root, "guid", "fmiModelDescription")?,
        fmi_version,
        model_identifier: get(&cs, "modelIdentifier", "CoSimulation")?,
        can_handle_variable_step: cs
            .get("canHandleVariableCommunicationStepSize")
            .is_some_and(|v| v == "true" || v == "1"),
        default_experiment,
        co_simulation: cs.into_iter().collect(),
        variables,
        log_categories,
        by_name,
    })
}

fn scalar_variable(
    sv: HashMap<String, String>,
    kind: VarType,
    t: HashMap<String, String>,
    origin: &Path,
) -> Result<ScalarVariable> {
    let name = sv
        .get("name")
        .cloned()
        .ok_or_else(|| Error::model_description(origin, "a ScalarVariable has no name"))?;
    let fault = |what: String| Error::model_description(origin, format!("variable '{name}': {what}"));
    let vr = sv
        .get("valueReference")
        .ok_or_else(|| fault("no valueReference".into()))?
        .trim()
        .parse::<u32>()
        .map_err(|_| {
            fault(format!(
                "valueReference=\"{}\" is not an unsigned integer",
                sv["valueReference"]
            ))
        })?;
    let causality = sv.get("causality").map_or("local", String::as_str);
    let causality = Causality::parse(causality).ok_or_else(|| fault(format!("unknown causality \"{causality}\"")))?;
    let variability = sv.get("variability").map_or("continuous", String::as_str);
    let variability =
        Variability::parse(variability).ok_or_else(|| fault(format!("unknown variability \"{variability}\"")))?;
    Ok(ScalarVariable {
        vr,
        kind,
        causality,
        variability,
        initial: sv.get("initial").cloned(),
        start: t.get("start").cloned(),
        unit: t.get("unit").cloned(),
        description: sv.get("description").cloned(),
        name,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}">
  <CoSimulation modelIdentifier="M" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="2.5" stepSize="1e-3"/>
  <ModelVariables>
    <ScalarVariable name="a&amp;b" valueReference="3" causality="input"><Real start="1.5" unit="m"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="3" causality="parameter" variability="fixed"><Integer start="2"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;

    #[test]
    fn reads_identifiers_variables_and_the_default_experiment() {
        let md = ModelDescription::parse(XML, Path::new("m.xml")).unwrap();
        assert_eq!((md.guid.as_str(), md.model_identifier.as_str()), ("{g}", "M"));
        assert!(md.can_handle_variable_step);
        assert_eq!(md.default_experiment.unwrap().stop_time, Some(2.5));
        let a = md.variable("a&b").unwrap();
        assert_eq!((a.vr, a.kind, a.causality), (3, VarType::Real, Causality::Input));
        assert_eq!(
            (a.variability, a.start.as_deref()),
            (Variability::Continuous, Some("1.5"))
        );
        // value references are per base type
        assert_eq!(md.name_of(VarType::Integer, 3), Some("n"));
        assert_eq!(md.name_of(VarType::Real, 3), Some("a&b"));
    }

    #[test]
    fn reads_enumerations_as_integers_past_their_type_definitions() {
        let xml = XML
            .replace(
                "  <DefaultExperiment",
                r#"  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/></Unit></UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Mode"><Enumeration><Item name="a" value="1"/><Item name="b" value="2"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories><Category name="logAll"/></LogCategories>
  <DefaultExperiment"#,
            )
            .replace(
                "</ModelVariables>",
                r#"  <ScalarVariable name="mode" valueReference="4" causality="input" variability="discrete"><Enumeration declaredType="Mode" start="2"/></ScalarVariable>
  </ModelVariables>"#,
            );
        let md = ModelDescription::parse(&xml, Path::new("m.xml")).unwrap();
        assert_eq!(md.variables.len(), 3, "the SimpleType's Enumeration is no variable");
        let mode = md.variable("mode").unwrap();
        assert_eq!(
            (mode.vr, mode.kind, mode.kind.access(), mode.start.as_deref()),
            (4, VarType::Enumeration, VarType::Integer, Some("2"))
        );
        assert_eq!(mode.variability, Variability::Discrete);
        assert_eq!(md.name_of(VarType::Integer, 4), Some("mode"));
    }

    #[test]
    fn refuses_what_it_cannot_run_naming_the_file() {
        let e = ModelDescription::parse(&XML.replace("\"2.0\"", "\"3.0\""), Path::new("x.xml")).unwrap_err();
        assert!(
            e.to_string().contains("x.xml") && e.to_string().contains("FMI 2.0"),
            "{e}"
        );
        let no_cs = XML.replace(
            r#"<CoSimulation modelIdentifier="M" canHandleVariableCommunicationStepSize="true"/>"#,
            "",
        );
        let e = ModelDescription::parse(&no_cs, Path::new("x.xml")).unwrap_err();
        assert!(e.to_string().contains("not a Co-Simulation FMU"), "{e}");
        let bad_vr = XML.replace(
            "valueReference=\"3\" causality=\"input\"",
            "valueReference=\"-1\" causality=\"input\"",
        );
        let e = ModelDescription::parse(&bad_vr, Path::new("x.xml")).unwrap_err();
        assert!(
            e.to_string().contains("'a&b'") && e.to_string().contains("valueReference"),
            "{e}"
        );
        let e = ModelDescription::parse("<fmiModelDescription", Path::new("x.xml")).unwrap_err();
        assert!(matches!(e, Error::ModelDescription { .. }), "{e}");
    }

    #[test]
    fn resource_uris_are_percent_encoded() {
        let uri = file_uri(Path::new("/tmp/with space/ü"));
        assert_eq!(uri, "file:///tmp/with%20space/%C3%BC");
    }
}
