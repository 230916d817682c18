//! Every packaged FMU tells a user's lawyer what it is under: the
//! modelDescription's `copyright` and `license` attributes, the licence text
//! in `documentation/LICENSE.txt`, and, where the FMU carries third-party
//! data (the load map's airfoil polars and UIUC-derived propeller data), the
//! terms of those data.

use std::io::Read;
use std::path::PathBuf;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn member(fmu: &std::path::Path, name: &str) -> String {
    let file = std::fs::File::open(fmu).unwrap_or_else(|e| panic!("{}: {e} (run cargo xtask package)", fmu.display()));
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut text = String::new();
    zip.by_name(name)
        .unwrap_or_else(|e| panic!("{}: no {name}: {e}", fmu.display()))
        .read_to_string(&mut text)
        .unwrap();
    text
}

#[test]
fn every_packaged_fmu_carries_its_licence_and_its_datas_terms() {
    let licence = std::fs::read_to_string(repo().join("LICENSE")).unwrap();
    assert!(licence.starts_with("MIT License"));
    for id in ["Quadrotor", "QuadrotorLinear", "Autopilot", "Manoeuvre", "Wind"] {
        let fmu = repo().join(format!("target/fmu/{id}.fmu"));
        assert_eq!(member(&fmu, "documentation/LICENSE.txt"), licence, "{id}");
        let md = member(&fmu, "modelDescription.xml");
        let root = &md[md.find("<fmiModelDescription").unwrap()..];
        let root = &root[..root.find('>').unwrap()];
        assert!(
            root.contains(r#"copyright="Copyright (c) 2026 the quadrotor-fmu developers""#),
            "{id}: {root}"
        );
        assert!(
            root.contains(r#"license="MIT License (documentation/LICENSE.txt)"#),
            "{id}: {root}"
        );
        let carries_a_map = matches!(id, "Quadrotor" | "QuadrotorLinear");
        assert_eq!(
            root.contains("qprop.c") && root.contains("UIUC"),
            carries_a_map,
            "{id}: {root}"
        );
    }
}
