//! `quadrotor-fmu ssp [SCENARIO] [--fmu-dir DIR] [--out FILE.ssp] [--series-outside]`:
//! an SSP 1.0 archive of a scenario, for the tools that import systems as
//! SSP (OMSimulator, fmpy's `simulate_ssp`, libcosim, Ecos).
//!
//! The archive is built, not committed: it holds the packaged FMUs
//! (`resources/<file>.fmu`) and a `SystemStructure.ssd` generated from the
//! scenario file and the FMUs' model descriptions — one component per
//! `[[fmu]]`, the connections of `[connections]` resolved exactly as the
//! master resolves them (by name: every output of one instance to the
//! equally named input of the other), and one parameter set
//! `initialValues` per component with the `[fmu.start]` values.
//!
//! SSP 1.0 has no time series. So the scenario's input series (the
//! evaluation manoeuvre's φ/θ ramps) go into Manoeuvre.fmu instances
//! (docs/ARCHITECTURE.md §13, the crate's `manoeuvre` module): one copy of the
//! packaged Manoeuvre.fmu per driven instance, `resources/manoeuvre.fmu`,
//! whose default schedule is that instance's series, connected to the
//! inputs it drives. The archive is then the whole flight, and a tool runs
//! it unchanged. `--series-outside` leaves the series out for the tool to
//! drive (the initial values then hold the series' values at t0; see
//! examples/libcosim_cosim.py and examples/ecos_cosim.py). By default the
//! evaluation manoeuvre goes to `target/fmu/QuadrotorSystem.ssp`.
//!
//! The system carries OpenModelica's vendor annotation
//! (`ssc:Annotation type="org.openmodelica"` with
//! `oms:SimulationInformation/oms:FixedStepMaster` at the scenario's step):
//! without it OMSimulator cannot tell the system's type and refuses it
//! ("Unable to add System"). `ssd:DefaultExperiment` carries an (empty)
//! OpenModelica annotation too: without it OMSimulator falls back to a
//! pre-1.0 layout and warns "Wrong/deprecated content detected". With both,
//! OMSimulator 3.0 loads the archive without a warning (checked by
//! fmu-tests/test_ssp_omsimulator.py where OMSimulator is installed). The
//! SSP 1.0 schema admits any content in an `ssc:Annotation`, and the other
//! tools skip annotations they do not know.

use std::io::Write;
use std::path::{Path, PathBuf};

use conventions::series::evaluate;
use cosim::{Causality, Endpoint, FmuArchive, FmuEntry, Scenario, VarType};

use fmi_export::fmi2::model_description::escape as xml_escape;

/// The file name of instance `f`'s FMU in the archive's `resources/`: its
/// entry in `renamed` (instance, file name) if it has one, else the name of
/// its `[[fmu]]` file.
fn archive_name(f: &FmuEntry, renamed: &[(String, String)]) -> Result<String, String> {
    match renamed.iter().find(|(i, _)| *i == f.instance) {
        Some((_, name)) => Ok(name.clone()),
        None => Ok(f
            .file
            .file_name()
            .ok_or_else(|| format!("instance {}: its FMU file {} has no name", f.instance, f.file.display()))?
            .to_string_lossy()
            .into_owned()),
    }
}

/// The SystemStructure.ssd of `scenario` whose FMUs are in `fmu_dir`;
/// `renamed` gives the file in the archive's `resources/` of the instances
/// that do not use their `[[fmu]]` file's name (the Manoeuvre.fmu copies).
/// `initial_inputs` are start values of connected inputs (the system's
/// consistent initial point, [`cosim::Simulation::initial_inputs`]), written
/// with the `[fmu.start]` values.
pub(crate) fn system_structure(
    scenario: &Scenario,
    fmu_dir: &Path,
    renamed: &[(String, String)],
    initial_inputs: &[(Endpoint, toml::Value)],
) -> Result<String, String> {
    if scenario.algorithm != cosim::Algorithm::Jacobi {
        return Err(format!(
            "{}: algorithm = {:?}, but an SSP 1.0 file carries no stepping scheme (libcosim and Ecos step Jacobi)",
            scenario.source.display(),
            scenario.algorithm
        ));
    }
    let mut archives = Vec::new();
    for f in &scenario.fmus {
        let path = fmu_dir.join(&f.file);
        archives.push((f, FmuArchive::open(&path).map_err(|e| e.to_string())?));
    }
    let md = |instance: &str| {
        archives
            .iter()
            .find(|(f, _)| f.instance == instance)
            .map(|(_, a)| &a.model)
            .ok_or_else(|| format!("no instance '{instance}'"))
    };
    // connections, resolved like System::connect_by_name / connect
    let mut connections: Vec<(Endpoint, Endpoint)> = Vec::new();
    for [a, b] in &scenario.connections.by_name {
        let (ma, mb) = (md(a)?, md(b)?);
        for v in ma.variables.iter().filter(|v| v.causality == Causality::Output) {
            if mb.variable(&v.name).is_some_and(|w| w.causality == Causality::Input) {
                connections.push((
                    Endpoint {
                        instance: a.clone(),
                        variable: v.name.clone(),
                    },
                    Endpoint {
                        instance: b.clone(),
                        variable: v.name.clone(),
                    },
                ));
            }
        }
    }
    for c in &scenario.connections.explicit {
        let from = Endpoint::parse(&c.from).ok_or_else(|| format!("bad endpoint {}", c.from))?;
        let to = Endpoint::parse(&c.to).ok_or_else(|| format!("bad endpoint {}", c.to))?;
        connections.push((from, to));
    }
    for (k, (_, to)) in connections.iter().enumerate() {
        if let Some((other, _)) = connections[..k].iter().find(|(_, t)| t == to) {
            return Err(format!(
                "{}: the input {to} is connected twice (also from {other}); an SSP input has one source",
                scenario.source.display()
            ));
        }
    }
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<!-- Generated by `quadrotor-fmu ssp` from {} and the FMUs' modelDescription.xml; do not edit. -->\n",
        xml_escape(&shown_source(scenario))
    ));
    x.push_str(concat!(
        "<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"\n",
        "    xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"\n",
        "    xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"\n",
        "    xmlns:oms=\"https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd\"\n"
    ));
    x.push_str(&format!(
        "    version=\"1.0\" name=\"{}\">\n",
        xml_escape(&scenario.name)
    ));
    x.push_str(&format!(
        "  <ssd:System name=\"{}\" description=\"{}\">\n    <ssd:Elements>\n",
        xml_escape(&scenario.name),
        xml_escape(&scenario.description)
    ));
    for (f, a) in &archives {
        let file = archive_name(f, renamed)?;
        x.push_str(&format!(
            "      <ssd:Component name=\"{}\" source=\"resources/{}\" type=\"application/x-fmu-sharedlibrary\">\n        <ssd:Connectors>\n",
            xml_escape(&f.instance),
            xml_escape(&file)
        ));
        // start values: [fmu.start], then the series at t0
        let mut values: Vec<(String, toml::Value)> = f.start.iter().map(|(k, v)| (k.clone(), v.clone())).collect();
        for (at, v) in initial_inputs.iter().filter(|(at, _)| at.instance == f.instance) {
            values.retain(|(k, _)| *k != at.variable);
            values.push((at.variable.clone(), v.clone()));
        }
        for s in &scenario.inputs {
            let at = Endpoint::parse(&s.variable).ok_or("bad input endpoint")?;
            if at.instance == f.instance {
                let v = a
                    .model
                    .variable(&at.variable)
                    .ok_or_else(|| format!("no variable {at}"))?;
                let x0 = evaluate(&s.points, scenario.start_time, v.kind == VarType::Real);
                values.retain(|(k, _)| *k != at.variable);
                values.push((at.variable.clone(), toml::Value::Float(x0)));
            }
        }
        let mut connectors: Vec<&str> = Vec::new();
        for (from, to) in &connections {
            for e in [from, to] {
                if e.instance == f.instance && !connectors.contains(&e.variable.as_str()) {
                    connectors.push(&e.variable);
                }
            }
        }
        for (k, _) in &values {
            if !connectors.contains(&k.as_str()) {
                connectors.push(k);
            }
        }
        for name in &connectors {
            let v = a
                .model
                .variable(name)
                .ok_or_else(|| format!("{}: no variable '{name}'", f.instance))?;
            let kind = match v.causality {
                Causality::Input => "input",
                Causality::Output => "output",
                Causality::CalculatedParameter => "calculatedParameter",
                Causality::Parameter => "parameter",
                _ => "local",
            };
            // no `unit` attribute: in SSP 1.0 it names a unit of the SSD's
            // <ssd:Units>, which this file does not define (the FMU knows)
            let ty = match v.kind.access() {
                VarType::Real => "<ssc:Real/>".to_string(),
                VarType::Integer => "<ssc:Integer/>".into(),
                VarType::Boolean => "<ssc:Boolean/>".into(),
                _ => "<ssc:String/>".into(),
            };
            x.push_str(&format!(
                "          <ssd:Connector name=\"{}\" kind=\"{kind}\">{ty}</ssd:Connector>\n",
                xml_escape(name)
            ));
        }
        x.push_str("        </ssd:Connectors>\n");
        if !values.is_empty() {
            x.push_str(concat!(
                "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n",
                "              <ssv:ParameterSet version=\"1.0\" name=\"initialValues\">\n                <ssv:Parameters>\n"
            ));
            for (k, value) in &values {
                let v = a
                    .model
                    .variable(k)
                    .ok_or_else(|| format!("{}: no variable '{k}'", f.instance))?;
                let typed = match (v.kind.access(), value) {
                    (VarType::Real, toml::Value::Float(f)) => format!("<ssv:Real value=\"{f:?}\"/>"),
                    (VarType::Real, toml::Value::Integer(i)) => format!("<ssv:Real value=\"{:?}\"/>", *i as f64),
                    (VarType::Integer, toml::Value::Integer(i)) => format!("<ssv:Integer value=\"{i}\"/>"),
                    (VarType::Integer, toml::Value::Float(f)) => format!("<ssv:Integer value=\"{}\"/>", *f as i64),
                    (VarType::Boolean, toml::Value::Boolean(b)) => format!("<ssv:Boolean value=\"{b}\"/>"),
                    (VarType::String, toml::Value::String(s)) => format!("<ssv:String value=\"{}\"/>", xml_escape(s)),
                    (kind, value) => {
                        return Err(format!("{}.{k}: {value:?} is not a {} value", f.instance, kind.name()))
                    }
                };
                x.push_str(&format!(
                    "                  <ssv:Parameter name=\"{}\">{typed}</ssv:Parameter>\n",
                    xml_escape(k)
                ));
            }
            x.push_str(concat!(
                "                </ssv:Parameters>\n              </ssv:ParameterSet>\n",
                "            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n"
            ));
        }
        x.push_str("      </ssd:Component>\n");
    }
    x.push_str("    </ssd:Elements>\n");
    // SSP 1.0 wants at least one Connection inside a Connections element:
    // a system of one FMU has none
    if !connections.is_empty() {
        x.push_str("    <ssd:Connections>\n");
    }
    for (from, to) in &connections {
        x.push_str(&format!(
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>\n",
            xml_escape(&from.instance),
            xml_escape(&from.variable),
            xml_escape(&to.instance),
            xml_escape(&to.variable)
        ));
    }
    if !connections.is_empty() {
        x.push_str("    </ssd:Connections>\n");
    }
    x.push_str(&format!(
        concat!(
            "    <ssd:Annotations>\n",
            "      <ssc:Annotation type=\"org.openmodelica\">\n",
            "        <oms:Annotations>\n",
            "          <oms:SimulationInformation>\n",
            "            <oms:FixedStepMaster description=\"oms-ma\" stepSize=\"{:?}\"/>\n",
            "          </oms:SimulationInformation>\n",
            "        </oms:Annotations>\n",
            "      </ssc:Annotation>\n",
            "    </ssd:Annotations>\n",
            "  </ssd:System>\n"
        ),
        scenario.step
    ));
    // OMSimulator reads its own annotation inside DefaultExperiment too;
    // without one it warns "Wrong/deprecated content detected" (its
    // Model.cpp falls back to a pre-1.0 layout). An empty oms:Annotations
    // is enough, and SSP 1.0 allows Annotations there.
    x.push_str(&format!(
        concat!(
            "  <ssd:DefaultExperiment startTime=\"{:?}\" stopTime=\"{:?}\">\n",
            "    <ssd:Annotations>\n",
            "      <ssc:Annotation type=\"org.openmodelica\">\n",
            "        <oms:Annotations/>\n",
            "      </ssc:Annotation>\n",
            "    </ssd:Annotations>\n",
            "  </ssd:DefaultExperiment>\n",
            "</ssd:SystemStructureDescription>\n"
        ),
        scenario.start_time,
        scenario.start_time + scenario.duration
    ));
    Ok(x)
}

/// Write the `.ssp` archive of `scenario` to `out`: self-contained (its
/// input series played by Manoeuvre.fmu instances, see
/// [`crate::manoeuvre`]) unless `series_outside`, which leaves the series
/// to the tool that runs the archive, as SSP 1.0 alone must.
pub(crate) fn write_ssp(scenario: &Scenario, fmu_dir: &Path, out: &Path, series_outside: bool) -> Result<(), String> {
    let (system, made) = if series_outside {
        (scenario.clone(), Vec::new())
    } else {
        crate::manoeuvre::self_contained(scenario)?
    };
    let renamed: Vec<(String, String)> = made
        .iter()
        .map(|m| (m.instance.clone(), format!("{}.fmu", m.instance)))
        .collect();
    let initial = initial_inputs(&system, &made, fmu_dir)?;
    let ssd = system_structure(&system, fmu_dir, &renamed, &initial)?;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let file = std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", out.display());
    zip.start_file("SystemStructure.ssd", options).map_err(|e| err(&e))?;
    zip.write_all(ssd.as_bytes()).map_err(|e| err(&e))?;
    let mut added = Vec::new();
    let stored = options.compression_method(zip::CompressionMethod::Stored);
    for f in &system.fmus {
        let bytes = match made.iter().find(|m| m.instance == f.instance) {
            Some(m) => {
                let source = shown_source(scenario);
                crate::manoeuvre::fmu_with_schedule(
                    &fmu_dir.join(&f.file),
                    &m.schedule,
                    &format!(
                        "The input series of {} in scenario '{}' ({source}), written by `quadrotor-fmu ssp`.",
                        m.target, scenario.name
                    ),
                )?
            }
            None => std::fs::read(fmu_dir.join(&f.file)).map_err(|e| format!("{}: {e}", f.file.display()))?,
        };
        let name = archive_name(f, &renamed)?;
        if added.contains(&name) {
            continue;
        }
        zip.start_file(format!("resources/{name}"), stored)
            .map_err(|e| err(&e))?;
        zip.write_all(&bytes).map_err(|e| err(&e))?;
        added.push(name);
    }
    zip.finish().map_err(|e| err(&e))?;
    Ok(())
}

/// The values the connections carry into their inputs at t0, from our
/// master's initialization of `system` (the Manoeuvre.fmu instances reading
/// their schedules from temporary files): written as the inputs' start
/// values, so that a tool that exchanges no values during initialization
/// (fmpy's `simulate_ssp`) still initializes every FMU at the system's
/// consistent point — the autopilot latches the altitude it holds then.
/// The tools that do exchange them set the same values.
fn initial_inputs(
    system: &Scenario,
    made: &[crate::manoeuvre::ManoeuvreInstance],
    fmu_dir: &Path,
) -> Result<Vec<(Endpoint, toml::Value)>, String> {
    let dir = tempfile::tempdir().map_err(|e| format!("a temporary directory: {e}"))?;
    let mut s = system.clone();
    for m in made {
        let file = dir.path().join(format!("{}.csv", m.instance));
        std::fs::write(&file, m.schedule.to_csv("")).map_err(|e| format!("{}: {e}", file.display()))?;
        s.set_start(&m.instance, "schedule_file", file.display().to_string())
            .map_err(|e| e.to_string())?;
    }
    let sim = cosim::Simulation::new(&s, fmu_dir).map_err(|e| format!("initializing the system: {e}"))?;
    let values = sim
        .initial_inputs()
        .map_err(|e| format!("initializing the system: {e}"))?;
    Ok(values
        .into_iter()
        .map(|(at, v)| {
            let t = match v {
                cosim::Value::Real(x) => toml::Value::Float(x),
                cosim::Value::Integer(i) => toml::Value::Integer(i.into()),
                cosim::Value::Boolean(b) => toml::Value::Boolean(b),
                cosim::Value::String(s) => toml::Value::String(s),
            };
            (at, t)
        })
        .collect())
}

/// The scenario's source as the archive names it: relative to the working
/// directory when it is below it (a built-in scenario names its file in
/// `examples/scenarios/`).
fn shown_source(scenario: &Scenario) -> String {
    let cwd = std::env::current_dir().unwrap_or_default();
    scenario
        .source
        .strip_prefix(&cwd)
        .unwrap_or(&scenario.source)
        .display()
        .to_string()
}

/// The arguments of `quadrotor-fmu ssp`.
#[derive(clap::Args)]
pub struct SspArgs {
    /// The scenario: a TOML file or the name of a built-in one.
    #[arg(default_value = "evaluation")]
    scenario: PathBuf,
    /// Where the scenario's FMUs are.
    #[arg(long, default_value = crate::DEFAULT_FMU_DIR)]
    fmu_dir: PathBuf,
    /// The archive to write [default: FMU_DIR/QuadrotorSystem.ssp for the evaluation, FMU_DIR/NAME.ssp otherwise].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Leave the input series to the tool that runs the archive (no
    /// Manoeuvre.fmu): the system SSP 1.0 alone can describe.
    #[arg(long)]
    series_outside: bool,
}

/// `quadrotor-fmu ssp`.
pub fn ssp(args: SspArgs) -> Result<(), String> {
    let fmu_dir = args.fmu_dir;
    let out = args.out;
    let s = crate::scenarios::load(&args.scenario)?;
    let out = out.unwrap_or_else(|| {
        if s.name == "evaluation" {
            fmu_dir.join("QuadrotorSystem.ssp")
        } else {
            fmu_dir.join(format!("{}.ssp", s.name))
        }
    });
    write_ssp(&s, &fmu_dir, &out, args.series_outside)?;
    println!("wrote {}", out.display());
    Ok(())
}
