//! The fuzzer against FMUs that misbehave on purpose
//! (`tests/misbehaving/yes_man.c`, compiled here with the system's C
//! compiler and packed as `.fmu` archives): every oracle that the yes-man
//! provokes fires, an abort and a hang in the FMU are counted and isolated
//! to their case by the campaign's child processes (the `fmi-fuzz` binary),
//! and a replay traces the calls. The project's own five FMUs, which must
//! give no finding, are fuzzed by `cargo xtask test`.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use fmi_fuzz::{Campaign, Category, Harness, Subject};

const MODEL_DESCRIPTION: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="yes" guid="{6c3a6f8e-3b6e-4c9e-9a53-0d3f0c1b2a71}">
  <CoSimulation modelIdentifier="yes" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="1" causality="input"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="b" valueReference="3" causality="parameter" variability="fixed"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="file" valueReference="4" causality="parameter" variability="fixed"><String start="secret.txt"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2"/></Outputs></ModelStructure>
</fmiModelDescription>
"#;

/// Compile the yes-man with `define` (if any) and pack it as
/// `<dir>/<name>.fmu`, its path in `resources/origin.txt` (so that an
/// extraction of this very archive can be recognised).
fn fmu(dir: &Path, name: &str, define: Option<&str>) -> PathBuf {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/misbehaving/yes_man.c");
    let so = dir.join(format!("{name}.so"));
    let mut cc = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()));
    cc.args(["-shared", "-fPIC", "-O1", "-o"]).arg(&so).arg(&source);
    if let Some(d) = define {
        cc.arg(format!("-D{d}"));
    }
    let status = cc.status().expect("a C compiler (cc) to build the test FMU");
    assert!(status.success(), "cc {}: {status}", source.display());
    let path = dir.join(format!("{name}.fmu"));
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let options = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", options).unwrap();
    zip.write_all(MODEL_DESCRIPTION.as_bytes()).unwrap();
    zip.start_file("binaries/linux64/yes.so", options).unwrap();
    zip.write_all(&std::fs::read(&so).unwrap()).unwrap();
    zip.start_file("resources/origin.txt", options).unwrap();
    zip.write_all(path.to_string_lossy().as_bytes()).unwrap();
    zip.finish().unwrap();
    path
}

/// Extractions of the archive `fmu` left in the temporary directory
/// (`quadrotor-cosim-*` holding its `resources/origin.txt`).
fn extractions_left(fmu: &Path) -> Vec<PathBuf> {
    let origin = fmu.to_string_lossy().into_owned();
    std::fs::read_dir(std::env::temp_dir())
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with("quadrotor-cosim-"))
        })
        .filter(|p| std::fs::read_to_string(p.join("resources/origin.txt")).is_ok_and(|s| s == origin))
        .collect()
}

/// A short campaign whose children are this package's `fmi-fuzz` binary.
fn campaign(seconds: u64, hang: u64) -> Campaign {
    Campaign {
        child: PathBuf::from(env!("CARGO_BIN_EXE_fmi-fuzz")),
        seconds,
        seed: 1,
        first: 0,
        hang_timeout: Duration::from_secs(hang),
        tolerate: vec![Category::InputBeforeInit],
        isolation_budget: Duration::from_secs(2),
    }
}

#[test]
fn every_oracle_the_yes_man_provokes_fires() {
    let dir = tempfile::tempdir().unwrap();
    let subject = Subject::from_path(&fmu(dir.path(), "YesMan", None));
    let outcome = campaign(4, 20).run(std::slice::from_ref(&subject), true).unwrap();
    let t = &outcome.totals[0];
    assert!(t.cases > 0 && t.calls > t.cases, "{t:?}");
    for c in [
        Category::NonFiniteOk,
        Category::ForbiddenOk,
        Category::InvalidVrOk,
        Category::BadInputOk,
        Category::Leak,
    ] {
        assert!(t.count(c) > 0, "no {c} finding in {} cases: {t:?}", t.cases);
    }
    // it never dies: the oracles, not the process, find what it does wrong
    assert_eq!((t.count(Category::Abort), t.count(Category::Hang)), (0, 0), "{t:?}");
    assert!(outcome.result().unwrap_err().contains("findings"));
}

/// One case, in process, without the campaign: the findings name the call.
#[test]
fn a_case_of_the_yes_man_reports_its_calls() {
    let dir = tempfile::tempdir().unwrap();
    let harness = Harness::open(&fmu(dir.path(), "YesMan", None)).unwrap();
    let mut lines = Vec::new();
    let mut trace = |l: &str| lines.push(l.to_string());
    // find a case that starts the standard way and steps
    let report = (0..50)
        .map(|i| harness.run(1, i, None).unwrap())
        .find(|r| r.findings.iter().any(|f| f.category == Category::NonFiniteOk))
        .expect("a case with a get of a Real in 50");
    assert!(report.calls > 0);
    let f = report
        .findings
        .iter()
        .find(|f| f.category == Category::NonFiniteOk)
        .unwrap();
    assert!(f.text.contains("Get {") && f.text.contains("= NaN"), "{f:?}");
    harness.run(1, 0, Some(&mut trace)).unwrap();
    assert!(lines[0].starts_with("#0 "), "{lines:?}");
    assert!(lines.iter().any(|l| l.contains("-> fmi2OK")), "{lines:?}");
}

#[test]
fn an_abort_is_counted_and_isolated_to_its_case() {
    let dir = tempfile::tempdir().unwrap();
    let path = fmu(dir.path(), "Aborts", Some("ABORT_ON_BIG_STEP"));
    let subject = Subject::from_path(&path);
    let outcome = campaign(3, 20).run(std::slice::from_ref(&subject), false).unwrap();
    let t = &outcome.totals[0];
    assert!(t.count(Category::Abort) > 0, "{t:?}");
    assert_eq!(t.count(Category::Hang), 0, "{t:?}");
    // the aborted children's extractions went to their scratch
    // directories, which the parent removed
    let left = extractions_left(&path);
    assert!(
        left.is_empty(),
        "{} extractions left behind, such as {:?}",
        left.len(),
        &left[..left.len().min(3)]
    );
}

#[test]
fn a_hang_is_counted_on_cpu_time_and_killed() {
    let dir = tempfile::tempdir().unwrap();
    let subject = Subject::from_path(&fmu(dir.path(), "Hangs", Some("HANG_ON_BIG_STEP")));
    // a 1 s slice and 1 s more of CPU time: the child is killed after ~2 s
    let outcome = campaign(1, 1).run(std::slice::from_ref(&subject), false).unwrap();
    let t = &outcome.totals[0];
    assert!(t.count(Category::Hang) > 0, "{t:?}");
    assert_eq!(t.count(Category::Abort), 0, "{t:?}");
}

/// The binary's replay: every call and status traced, the findings listed,
/// a failing exit.
#[test]
fn the_binary_replays_a_case() {
    let dir = tempfile::tempdir().unwrap();
    let path = fmu(dir.path(), "YesMan", None);
    let out = Command::new(env!("CARGO_BIN_EXE_fmi-fuzz"))
        .arg("--fmu")
        .arg(&path)
        .args(["--seed", "1", "--case", "3"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stdout.starts_with("fuzz: YesMan seed 0x1 case 3:\n#0 "), "{stdout}");
    assert!(stdout.contains("FINDING "), "{stdout}");
    assert!(!out.status.success());
    assert!(stderr.contains("fmi-fuzz: error: case 3:"), "{stderr}");
    // and names what it needs
    let out = Command::new(env!("CARGO_BIN_EXE_fmi-fuzz")).output().unwrap();
    assert!(String::from_utf8_lossy(&out.stderr).contains("--fmu PATH"));
    assert!(!out.status.success());
}
