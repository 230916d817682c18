//! The example vehicles of `examples/vehicles/`, as `cargo xtask test`
//! builds them into `target/vehicles/<file stem>/` (`quadrotor-fmu vehicle
//! build`, every file with its tuned autopilot's FMU): the paper's vehicle
//! reproduces the default FMU's map byte for byte and the default autopilot;
//! every vehicle's map meets the accuracy targets and its tuned autopilot
//! the step specifications the paper's meets on the paper's vehicle; the
//! calibrated propellers predict their UIUC sweeps as stated. A vehicle
//! file with a fault writes nothing.

use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The report of the example vehicle built from `stem`.toml.
fn report(stem: &str) -> serde_json::Value {
    let dir = repo().join("target/vehicles").join(stem);
    let file = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| {
            panic!(
                "\n\n*** {}: {e}: `cargo xtask test` builds the example vehicles (or `quadrotor-fmu vehicle build examples/vehicles/{stem}.toml --out target/vehicles/{stem} --autopilot-fmu`) ***\n",
                dir.display()
            )
        })
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.to_string_lossy().ends_with("_report.json"))
        .unwrap_or_else(|| panic!("no report in {}", dir.display()));
    serde_json::from_str(&std::fs::read_to_string(file).unwrap()).unwrap()
}

const EXAMPLES: [&str; 5] = [
    "paper",
    "quad500_apc11x4.7sf",
    "micro_apc4.2x4",
    "heavy_apc16x8e",
    "stand10_pitch_only",
];

/// A member of an FMU archive.
fn member(fmu: &Path, name: &str) -> Vec<u8> {
    use std::io::Read;
    let mut z = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut bytes = Vec::new();
    z.by_name(name)
        .unwrap_or_else(|_| panic!("{name} not in {}", fmu.display()))
        .read_to_end(&mut bytes)
        .unwrap();
    bytes
}

#[test]
fn the_paper_vehicle_is_the_default_fmu_byte_for_byte_in_its_map() {
    let r = report("paper");
    assert_eq!(r["vehicle"], "PaperQuadrotor");
    let fmu = repo().join("target/vehicles/paper/PaperQuadrotor.fmu");
    let built = member(&fmu, "resources/loadmap_PaperQuadrotor.bin");
    let default = member(&repo().join("target/fmu/Quadrotor.fmu"), "resources/loadmap_15x4.bin");
    assert!(
        built == default,
        "the paper vehicle's map differs from the default FMU's"
    );
    // its tuned autopilot is the default autopilot: the tuning of a vehicle
    // equal to the paper's changes no gain (to the 4 digits gains keep)
    assert_eq!(r["autopilot"]["values"], serde_json::json!([]), "{}", r["autopilot"]);
    // the variant changes only the map's name and the quadratic model's
    // coefficients through the same hover point (to rounding)
    let variant = String::from_utf8(member(&fmu, "resources/variant.txt")).unwrap();
    let starts: Vec<&str> = variant.lines().filter(|l| l.starts_with("start ")).collect();
    assert_eq!(starts.len(), 3, "{variant}");
    assert!(starts
        .iter()
        .any(|l| l.starts_with("start loadmap_file = loadmap_PaperQuadrotor.bin")));
}

#[test]
fn every_example_map_meets_the_accuracy_targets() {
    for stem in EXAMPLES {
        let m = &report(stem)["load_map"];
        let f = |k: &str| m[k].as_f64().unwrap();
        println!(
            "{stem}: thrust rms {:.3} % max {:.3} %, torque rms {:.3} % max {:.3} % ({} points)",
            100.0 * f("thrust_rms"),
            100.0 * f("thrust_max"),
            100.0 * f("torque_rms"),
            100.0 * f("torque_max"),
            m["accuracy_points"]
        );
        // the default map's targets (docs/ARCHITECTURE.md §3.6): 1 % rms, 3 % max
        for k in ["thrust", "torque"] {
            assert!(
                f(&format!("{k}_rms")) <= 0.01 && f(&format!("{k}_max")) <= 0.03,
                "{stem}: {m}"
            );
        }
    }
}

/// The flights of `stem`'s report that met (or missed) their specification.
fn specifications(stem: &str) -> Vec<(String, bool, String)> {
    report(stem)["specifications"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            (
                s["flight"].as_str().unwrap().to_owned(),
                s["met"].as_bool().unwrap(),
                s["figures"].as_str().unwrap().to_owned(),
            )
        })
        .collect()
}

#[test]
fn every_tuned_autopilot_meets_the_step_specifications() {
    for stem in EXAMPLES {
        for (flight, met, figures) in specifications(stem) {
            println!("{stem}: {flight}: {figures} ({})", if met { "met" } else { "MISSED" });
            if stem == "micro_apc4.2x4" && flight == "rotor disturbance" {
                continue; // a strict expected failure of its own, below
            }
            assert!(met, "{stem}: {flight}: {figures}");
        }
    }
}

/// A strict expected failure: the micro vehicle's tuned autopilot does not
/// reject a rotor running 6.7 % of the hover speed fast (measured: the yaw
/// runs away, 79.5° and 16 m/s after 10 s). The tuning keeps the paper's
/// loop shapes (crossovers, margins), but the same share of the hover
/// speed gives the micro a yaw acceleration 14× the paper's (its hover
/// torque over its yaw inertia, 35 against 2.4 rad/s², times the share):
/// at the paper's yaw crossover the loop cannot hold that; a micro
/// vehicle's loops need the higher crossovers its fast motors allow
/// (docs/ARCHITECTURE.md §4.8).
#[test]
fn the_micro_vehicle_does_not_yet_reject_the_rotor_disturbance() {
    let (_, met, figures) = specifications("micro_apc4.2x4")
        .into_iter()
        .find(|s| s.0 == "rotor disturbance")
        .unwrap();
    assert!(
        !met,
        "the micro vehicle now rejects the disturbance ({figures}): make this an ordinary specification"
    );
}

/// Calibrated on static data only, the advance-ratio sweeps predicted for
/// J ≤ 0.4: the APC 11x4.7SF within 10 % rms in C_T (the target).
#[test]
fn the_11x4_7sf_sweeps_are_predicted_within_10_percent() {
    let rms = report("quad500_apc11x4.7sf")["calibration"]["sweeps_ct_rms_j_le_0_4"]
        .as_f64()
        .unwrap();
    println!("APC 11x4.7SF: C_T rms {:.2} % at J <= 0.4", 100.0 * rms);
    assert!(rms <= 0.10, "{rms}");
}

/// A strict expected failure: the APC 4.2x4's sweeps are predicted 14 % rms
/// off (target 10 %). Its blades run at Reynolds numbers near the bottom of
/// the XFOIL polars (30,000 at 0.75 R below 7,000 rpm), where the polars and
/// the lift and drag factors fitted at higher rpm are least reliable.
#[test]
fn the_4_2x4_sweeps_miss_the_10_percent_target() {
    let rms = report("micro_apc4.2x4")["calibration"]["sweeps_ct_rms_j_le_0_4"]
        .as_f64()
        .unwrap();
    println!("APC 4.2x4: C_T rms {:.2} % at J <= 0.4", 100.0 * rms);
    assert!(
        rms > 0.10,
        "the 4.2x4 now meets the target ({rms}): make this an ordinary test"
    );
}

#[test]
fn a_vehicle_file_with_a_fault_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("bad.toml");
    let good = std::fs::read_to_string(repo().join("examples/vehicles/stand10_pitch_only.toml")).unwrap();
    std::fs::write(&file, good.replace("mass = \"1.0 kg\"", "mass = \"1.0\"")).unwrap();
    let out = dir.path().join("out");
    let e = quadrotor_fmu::vehicle_build::build(&quadrotor_fmu::vehicle_build::BuildArgs {
        file: file.clone(),
        fmu_dir: repo().join("target/fmu"),
        out: Some(out.clone()),
        autopilot_fmu: false,
        quiet: true,
    })
    .unwrap_err();
    assert!(
        e.contains("bad.toml:") && e.contains("frame.mass: '1.0' has no unit"),
        "{e}"
    );
    assert!(!out.exists(), "nothing is written");
}
