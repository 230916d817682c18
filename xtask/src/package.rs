//! Building the `.fmu` archives and the committed generated files.

use std::io::Write;
use std::path::{Path, PathBuf};

use quadrotor_fmu::autopilot::{self, Autopilot};
use quadrotor_fmu::export::{documentation, FmuModel};
use quadrotor_fmu::plant::{self, Quadrotor};

use crate::{cargo, repo_root, run};

/// One FMU the project ships.
struct FmuSpec {
    /// modelIdentifier (= shared-library name).
    id: &'static str,
    /// Cargo package of its cdylib.
    crate_name: &'static str,
    /// modelDescription.xml.
    model_description: String,
    /// documentation/index.html.
    documentation: String,
    /// Files for resources/: (name in the archive, bytes).
    resources: Vec<(String, Vec<u8>)>,
}

fn specs() -> Vec<FmuSpec> {
    let q = Quadrotor::default();
    let a = Autopilot::default();
    vec![
        FmuSpec {
            id: Quadrotor::MODEL_IDENTIFIER,
            crate_name: "quadrotor-fmu-plant",
            model_description: Quadrotor::interface().model_description.clone(),
            documentation: documentation::html::<Quadrotor>(plant::interface::DOCUMENTATION_HTML, &q),
            resources: vec![(
                "README.txt".into(),
                b"Resources of Quadrotor.fmu. The load maps of rotor_model = 2 are stored here.\n".to_vec(),
            )],
        },
        FmuSpec {
            id: Autopilot::MODEL_IDENTIFIER,
            crate_name: "quadrotor-fmu-autopilot",
            model_description: Autopilot::interface().model_description.clone(),
            documentation: documentation::html::<Autopilot>(autopilot::interface::DOCUMENTATION_HTML, &a),
            resources: vec![(
                "README.txt".into(),
                b"Resources of Autopilot.fmu (none are needed: the controller has no data files).\n".to_vec(),
            )],
        },
    ]
}

/// The committed copies of generated files and their current content.
fn generated_files() -> Vec<(PathBuf, String)> {
    let root = repo_root();
    let mut files: Vec<(PathBuf, String)> = specs()
        .into_iter()
        .map(|s| {
            (
                root.join("modelDescription").join(format!("{}.xml", s.id)),
                s.model_description,
            )
        })
        .collect();
    let header = std::fs::read_dir(root.join("target"))
        .ok()
        .and_then(|_| find_generated_header(&root));
    if let Some(h) = header {
        files.push((root.join("include/quadrotor_fmu_fmi2.h"), h));
    }
    files
}

/// The header cbindgen wrote in the last build of the library.
fn find_generated_header(root: &Path) -> Option<String> {
    let mut newest: Option<(std::time::SystemTime, PathBuf)> = None;
    for profile in ["debug", "release"] {
        let Ok(dirs) = std::fs::read_dir(root.join("target").join(profile).join("build")) else {
            continue;
        };
        for d in dirs.flatten() {
            let p = d.path().join("out/quadrotor_fmu_fmi2.h");
            if let Ok(m) = p.metadata().and_then(|m| m.modified()) {
                if newest.as_ref().is_none_or(|(t, _)| m > *t) {
                    newest = Some((m, p));
                }
            }
        }
    }
    newest.and_then(|(_, p)| std::fs::read_to_string(p).ok())
}

/// `cargo xtask codegen [--check]`.
pub fn codegen(check: bool) -> Result<(), String> {
    let mut build = cargo();
    build.args(["build", "--package", "quadrotor-fmu"]);
    run(build, "cargo build (cbindgen header)")?;
    let mut stale = Vec::new();
    for (path, content) in generated_files() {
        let current = std::fs::read_to_string(&path).unwrap_or_default();
        if current != content {
            if check {
                stale.push(path.display().to_string());
            } else {
                std::fs::create_dir_all(path.parent().expect("has a parent")).map_err(|e| e.to_string())?;
                std::fs::write(&path, content).map_err(|e| format!("{}: {e}", path.display()))?;
                eprintln!("xtask: wrote {}", path.display());
            }
        }
    }
    if stale.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "generated files are stale (run `cargo xtask codegen`): {}",
            stale.join(", ")
        ))
    }
}

/// `cargo xtask package`: release-build every FMU and write the archives.
pub fn package() -> Result<Vec<PathBuf>, String> {
    let root = repo_root();
    let specs = specs();
    let mut build = cargo();
    build.args(["build", "--release"]);
    for s in &specs {
        build.args(["--package", s.crate_name]);
    }
    run(build, "cargo build --release (FMU binaries)")?;
    let out_dir = root.join("target/fmu");
    std::fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let mut written = Vec::new();
    for s in specs {
        let so = root.join("target/release").join(format!("lib{}.so", s.id));
        let binary = std::fs::read(&so).map_err(|e| format!("{}: {e}", so.display()))?;
        let path = out_dir.join(format!("{}.fmu", s.id));
        write_fmu(&path, &s, &binary)?;
        eprintln!("xtask: wrote {}", path.display());
        written.push(path);
    }
    Ok(written)
}

fn write_fmu(path: &Path, s: &FmuSpec, binary: &[u8]) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    // A fixed timestamp keeps the archive reproducible.
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let err = |e: zip::result::ZipError| format!("{}: {e}", path.display());
    let add = |name: &str, bytes: &[u8], zip: &mut zip::ZipWriter<std::fs::File>| -> Result<(), String> {
        zip.start_file(name, options).map_err(err)?;
        zip.write_all(bytes).map_err(|e| e.to_string())
    };
    add("modelDescription.xml", s.model_description.as_bytes(), &mut zip)?;
    zip.add_directory("binaries/", options).map_err(err)?;
    zip.add_directory("binaries/linux64/", options).map_err(err)?;
    add(&format!("binaries/linux64/{}.so", s.id), binary, &mut zip)?;
    zip.add_directory("resources/", options).map_err(err)?;
    for (name, bytes) in &s.resources {
        add(&format!("resources/{name}"), bytes, &mut zip)?;
    }
    zip.add_directory("documentation/", options).map_err(err)?;
    add("documentation/index.html", s.documentation.as_bytes(), &mut zip)?;
    zip.finish().map_err(err)?;
    Ok(())
}
