//! The master's error paths: every fault names the file, the instance, the
//! function or the variable, and what is wrong.

mod cosim_support;

use std::path::Path;

use cosim::{Endpoint, Error, Fmu, FmuArchive, InstantiateOptions, Scenario, Simulation, Slave, System, Value};
use cosim_support::{fmu_dir, quadrotor_fmu, rewrite_fmu};

fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

#[test]
fn a_file_that_is_not_a_zip() {
    let d = tmp();
    let path = d.path().join("Broken.fmu");
    std::fs::write(&path, b"this is not a zip archive").unwrap();
    let e = FmuArchive::open(&path).unwrap_err();
    assert!(matches!(e, Error::Archive { .. }), "{e:?}");
    let text = e.to_string();
    assert!(
        text.contains("Broken.fmu") && text.contains("not a zip archive"),
        "{text}"
    );
    let e = FmuArchive::open(d.path().join("Missing.fmu")).unwrap_err().to_string();
    assert!(e.contains("Missing.fmu") && e.contains("cannot open"), "{e}");
}

#[test]
fn an_archive_without_model_description() {
    let d = tmp();
    let path = d.path().join("NoMd.fmu");
    rewrite_fmu(&quadrotor_fmu(), &path, |name, b| {
        (name != "modelDescription.xml").then_some(b)
    });
    let e = FmuArchive::open(&path).unwrap_err();
    assert!(matches!(e, Error::ModelDescription { .. }), "{e:?}");
    assert!(
        e.to_string().contains("NoMd.fmu") && e.to_string().contains("no modelDescription.xml"),
        "{e}"
    );
}

#[test]
fn an_archive_without_a_binary_for_this_platform() {
    let d = tmp();
    let path = d.path().join("NoBin.fmu");
    rewrite_fmu(&quadrotor_fmu(), &path, |name, b| {
        (!name.starts_with("binaries/")).then_some(b)
    });
    let e = Fmu::load(&path).unwrap_err();
    assert!(matches!(e, Error::Library { .. }), "{e:?}");
    let text = e.to_string();
    assert!(
        text.contains("binaries/linux64/Quadrotor.so") && text.contains("no binary for this platform"),
        "{text}"
    );
}

#[test]
fn a_member_escaping_the_extraction_directory_is_refused() {
    use std::io::Write;
    let d = tmp();
    let path = d.path().join("Evil.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    z.start_file("../outside.txt", zip::write::SimpleFileOptions::default())
        .unwrap();
    z.write_all(b"x").unwrap();
    z.finish().unwrap();
    let e = FmuArchive::open(&path).unwrap_err().to_string();
    assert!(e.contains("../outside.txt") && e.contains("outside"), "{e}");
}

#[test]
fn a_wrong_guid_is_refused_by_the_fmu_and_reported() {
    let d = tmp();
    let path = d.path().join("WrongGuid.fmu");
    rewrite_fmu(&quadrotor_fmu(), &path, |name, b| {
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(b).unwrap();
            let at = xml.find("guid=\"").unwrap() + 6;
            let end = at + xml[at..].find('"').unwrap();
            Some(format!("{}{{00000000-0000-0000-0000-000000000000}}{}", &xml[..at], &xml[end..]).into_bytes())
        } else {
            Some(b)
        }
    });
    let fmu = Fmu::load(&path).unwrap();
    let e = Slave::instantiate(&fmu, "wrong-guid", InstantiateOptions::default()).unwrap_err();
    match &e {
        Error::Fmi {
            instance,
            function,
            messages,
            ..
        } => {
            assert_eq!((instance.as_str(), *function), ("wrong-guid", "fmi2Instantiate"));
            // the FMU's own log line, through the variadic logger
            assert!(messages.iter().any(|m| m.contains("does not match")), "{messages:?}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_fmu_error_names_the_function_the_instance_and_the_fmu_message() {
    let fmu = Fmu::load(quadrotor_fmu()).unwrap();
    let mut s = Slave::instantiate(&fmu, "quad-7", InstantiateOptions::default()).unwrap();
    s.initialize(0.0, None, &[]).unwrap();
    let e = s.do_step(5.0, 0.001).unwrap_err().to_string();
    assert!(
        e.contains("fmi2DoStep") && e.contains("'quad-7'") && e.contains("fmi2Error"),
        "{e}"
    );
    assert!(
        e.contains("differs from the FMU's time"),
        "the FMU's message is carried: {e}"
    );
    let e = Slave::instantiate(&fmu, "quad-8", InstantiateOptions::default())
        .unwrap()
        .set("wind_n", &Value::Real(f64::NAN))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("fmi2SetReal") && e.contains("wind_n"),
        "value references become names: {e}"
    );
    // the master's own type check, before any FMU call
    let mut s = Slave::instantiate(&fmu, "quad-9", InstantiateOptions::default()).unwrap();
    let e = s.set("rotor_model", &Value::Real(1.0)).unwrap_err().to_string();
    assert!(e.contains("quad-9.rotor_model") && e.contains("is Integer"), "{e}");
}

fn scenario(extra: &str) -> String {
    format!(
        r#"
        name = "s"
        duration = 0.01
        step = 0.001
        [[fmu]]
        instance = "plant"
        file = "Quadrotor.fmu"
        {extra}
        "#
    )
}

fn resolve(text: &str) -> Error {
    let s = Scenario::parse(text, Path::new("bad.toml")).unwrap();
    Simulation::new(&s, &fmu_dir()).unwrap_err()
}

#[test]
fn unknown_variable_names_in_a_scenario() {
    let e = resolve(&scenario("[fmu.start]\nz_0 = -50.0")).to_string();
    assert!(
        e.contains("bad.toml") && e.contains("'plant' has no variable named 'z_0'"),
        "{e}"
    );
    let e = resolve(&scenario(
        "[[input]]\nvariable = \"plant.omega_cmd_5\"\npoints = [[0.0, 1.0]]",
    ))
    .to_string();
    assert!(e.contains("omega_cmd_5"), "{e}");
    let e = resolve(&scenario("[output]\nvariables = [\"plant.altitud\"]")).to_string();
    assert!(e.contains("altitud"), "{e}");
    let e = resolve(&scenario(
        "[[input]]\nvariable = \"autopilot.phi_ref\"\npoints = [[0.0, 1.0]]",
    ))
    .to_string();
    assert!(e.contains("autopilot") && e.contains("no instance"), "{e}");
    let e = resolve(&scenario("[fmu.start]\nrotor_model = 1.5")).to_string();
    assert!(e.contains("plant.rotor_model") && e.contains("Integer"), "{e}");
    let e = resolve(&scenario(
        "[[input]]\nvariable = \"plant.altitude\"\npoints = [[0.0, 1.0]]",
    ))
    .to_string();
    assert!(e.contains("plant.altitude") && e.contains("not an input"), "{e}");
}

/// A connection between variables of different types. The plant's inputs
/// and outputs are all Real, so the second instance is an archive whose
/// modelDescription declares `wind_n` an Integer (the binary is the real one:
/// the master refuses the connection before any value is exchanged).
#[test]
fn a_connection_between_mismatched_types() {
    let d = tmp();
    let path = d.path().join("IntegerWind.fmu");
    rewrite_fmu(&quadrotor_fmu(), &path, |name, b| {
        if name != "modelDescription.xml" {
            return Some(b);
        }
        let xml = String::from_utf8(b).unwrap();
        let at = xml.find("name=\"wind_n\"").unwrap();
        let real = at + xml[at..].find("<Real").unwrap();
        let close = real + xml[real..].find("/>").unwrap();
        Some(format!("{}<Integer start=\"0\"{}", &xml[..real], &xml[close..]).into_bytes())
    });
    let plant = Fmu::load(quadrotor_fmu()).unwrap();
    let odd = Fmu::load(&path).unwrap();
    let mut sys = System::new(0.0, 0.001).unwrap();
    sys.add(Slave::instantiate(&plant, "a", InstantiateOptions::default()).unwrap())
        .unwrap();
    sys.add(Slave::instantiate(&odd, "b", InstantiateOptions::default()).unwrap())
        .unwrap();
    let e = sys
        .connect(
            &Endpoint::parse("a.altitude").unwrap(),
            &Endpoint::parse("b.wind_n").unwrap(),
        )
        .unwrap_err();
    let text = e.to_string();
    assert!(
        text.contains("a.altitude -> b.wind_n") && text.contains("is Real but b.wind_n is Integer"),
        "{text}"
    );
    assert!(sys.connections().is_empty());
}
