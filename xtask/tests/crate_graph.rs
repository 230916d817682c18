//! The crate graph is the architecture (docs/ARCHITECTURE.md §7): the rules
//! hold on the resolved graph, and a forbidden edge is caught.

use xtask::crate_graph::Graph;

#[test]
fn the_workspace_obeys_the_crate_map() {
    let g = Graph::load().unwrap();
    let v = g.violations();
    assert!(v.is_empty(), "{v:#?}");
    // the FMU crates link their model, the export layer and numerics only
    for (fmu, model, other) in [
        ("quadrotor-fmu-plant", "quadrotor-plant", "quadrotor-autopilot"),
        ("quadrotor-fmu-autopilot", "quadrotor-autopilot", "quadrotor-plant"),
        ("quadrotor-fmu-linear", "quadrotor-linear", "quadrotor-autopilot"),
    ] {
        let linked = g.closure(fmu);
        assert!(
            linked.contains(model) && linked.contains("fmi-export"),
            "{fmu}: {linked:?}"
        );
        assert!(
            !linked.contains(other) && !linked.contains("cosim"),
            "{fmu}: {linked:?}"
        );
        for stack in ["zip", "quick-xml", "libloading", "toml", "tempfile", "serde_json"] {
            if fmu == "quadrotor-fmu-autopilot" || stack != "serde_json" {
                assert!(!linked.contains(stack), "{fmu} links {stack}");
            }
        }
    }
}

/// The check is not vacuous: an edge from a model to the master's stack, or
/// from one model to the other, is reported.
#[test]
fn a_forbidden_edge_is_reported() {
    let mut v: serde_json::Value = serde_json::from_str(
        &String::from_utf8(
            std::process::Command::new(env!("CARGO"))
                .current_dir(xtask::repo_root())
                .args(["metadata", "--format-version", "1", "--locked"])
                .output()
                .unwrap()
                .stdout,
        )
        .unwrap(),
    )
    .unwrap();
    let id = |name: &str, v: &serde_json::Value| {
        v["packages"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["name"] == name)
            .map(|p| p["id"].clone())
            .unwrap()
    };
    let (plant, autopilot, zip) = (id("quadrotor-plant", &v), id("quadrotor-autopilot", &v), id("zip", &v));
    let fuzz = id("fmi-fuzz", &v);
    for node in v["resolve"]["nodes"].as_array_mut().unwrap() {
        let targets = if node["id"] == autopilot {
            vec![&plant, &zip]
        } else if node["id"] == fuzz {
            // the fuzzer knows no model
            vec![&plant]
        } else {
            continue;
        };
        for target in targets {
            node["deps"].as_array_mut().unwrap().push(serde_json::json!({
                "name": "injected", "pkg": target, "dep_kinds": [{"kind": null, "target": null}]
            }));
        }
    }
    let violations = Graph::from_metadata(&v).unwrap().violations();
    let text = violations.join("\n");
    assert!(
        text.contains("quadrotor-autopilot depends on quadrotor-plant"),
        "{text}"
    );
    assert!(text.contains("quadrotor-autopilot links zip"), "{text}");
    assert!(text.contains("quadrotor-autopilot reaches quadrotor-plant"), "{text}");
    assert!(text.contains("quadrotor-fmu-autopilot links zip"), "{text}");
    assert!(text.contains("fmi-fuzz depends on quadrotor-plant"), "{text}");
}

/// The master knows no model: an edge from `cosim` to a model crate, even
/// one that the direct rules would not see (through another crate), is
/// reported; and on the real graph nothing below `cosim` models anything.
#[test]
fn the_master_reaching_a_model_is_reported() {
    let g = Graph::load().unwrap();
    let below = g.closure("cosim");
    for model in [
        "rotor-aero",
        "quadrotor-plant",
        "quadrotor-autopilot",
        "quadrotor-linear",
    ] {
        assert!(!below.contains(model), "cosim links {model}: {below:?}");
    }
    let mut v: serde_json::Value = serde_json::from_str(
        &String::from_utf8(
            std::process::Command::new(env!("CARGO"))
                .current_dir(xtask::repo_root())
                .args(["metadata", "--format-version", "1", "--locked"])
                .output()
                .unwrap()
                .stdout,
        )
        .unwrap(),
    )
    .unwrap();
    let id = |name: &str, v: &serde_json::Value| {
        v["packages"]
            .as_array()
            .unwrap()
            .iter()
            .find(|p| p["name"] == name)
            .map(|p| p["id"].clone())
            .unwrap()
    };
    let (cosim, conventions, plant) = (id("cosim", &v), id("flight-conventions", &v), id("quadrotor-plant", &v));
    // flight-conventions (which cosim may use) made to depend on the plant
    for node in v["resolve"]["nodes"].as_array_mut().unwrap() {
        if node["id"] == conventions {
            node["deps"].as_array_mut().unwrap().push(serde_json::json!({
                "name": "injected", "pkg": plant, "dep_kinds": [{"kind": null, "target": null}]
            }));
        }
    }
    let _ = cosim;
    let text = Graph::from_metadata(&v).unwrap().violations().join("\n");
    assert!(
        text.contains("cosim reaches quadrotor-plant: the co-simulation master knows no model"),
        "{text}"
    );
}
