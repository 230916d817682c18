//! The example scenarios of `examples/scenarios/`, built into the binary:
//! a command that takes a scenario takes a file or one of these names, so
//! `quadrotor-fmu cosim hover` works from any directory.

use std::path::Path;

use cosim::Scenario;

/// (name, text) of every built-in scenario: the files of
/// `examples/scenarios/`, the one source of both.
pub(crate) const BUILTIN: [(&str, &str); 10] = [
    (
        "evaluation",
        include_str!("../../../examples/scenarios/evaluation.toml"),
    ),
    ("hover", include_str!("../../../examples/scenarios/hover.toml")),
    (
        "climb_and_hold",
        include_str!("../../../examples/scenarios/climb_and_hold.toml"),
    ),
    (
        "velocity_flight",
        include_str!("../../../examples/scenarios/velocity_flight.toml"),
    ),
    (
        "plant_rotor_step",
        include_str!("../../../examples/scenarios/plant_rotor_step.toml"),
    ),
    (
        "hover_near_ground",
        include_str!("../../../examples/scenarios/hover_near_ground.toml"),
    ),
    (
        "takeoff_from_ground",
        include_str!("../../../examples/scenarios/takeoff_from_ground.toml"),
    ),
    (
        "table_edge_pass",
        include_str!("../../../examples/scenarios/table_edge_pass.toml"),
    ),
    (
        "hover_turbulence",
        include_str!("../../../examples/scenarios/hover_turbulence.toml"),
    ),
    (
        "hover_to_cut_off",
        include_str!("../../../examples/scenarios/hover_to_cut_off.toml"),
    ),
];

/// The built-in scenario `name` (with or without `.toml`), parsed; its
/// source reads `examples/scenarios/<name>.toml` in messages.
pub(crate) fn builtin(name: &str) -> Option<Result<Scenario, String>> {
    let stem = name.strip_suffix(".toml").unwrap_or(name);
    BUILTIN.iter().find(|(n, _)| *n == stem).map(|(n, text)| {
        Scenario::parse(text, Path::new(&format!("examples/scenarios/{n}.toml"))).map_err(|e| e.to_string())
    })
}

/// The scenario `arg` names: a file when one exists at that path, else a
/// built-in scenario by name; the message lists the built-in names.
pub(crate) fn load(arg: &Path) -> Result<Scenario, String> {
    if arg.is_file() {
        return Scenario::load(arg).map_err(|e| e.to_string());
    }
    let by_name = arg.to_str().filter(|s| !s.contains(['/', '\\'])).and_then(builtin);
    by_name.unwrap_or_else(|| {
        Err(format!(
            "{}: no such scenario file, nor a built-in scenario (one of {})",
            arg.display(),
            BUILTIN.map(|(n, _)| n).join(", ")
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_parses_and_names_itself_as_its_file() {
        for (name, _) in BUILTIN {
            let s = builtin(name).unwrap().unwrap();
            assert_eq!(s.source, Path::new(&format!("examples/scenarios/{name}.toml")));
        }
        assert!(builtin("evaluation.toml").is_some());
        assert!(builtin("nonexistent").is_none());
        let e = load(Path::new("nonexistent")).unwrap_err();
        assert!(e.contains("hover, climb_and_hold"), "{e}");
    }

    #[test]
    fn the_builtin_list_is_the_examples_directory() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios");
        let mut files: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .filter_map(|e| e.ok()?.file_name().to_str()?.strip_suffix(".toml").map(str::to_owned))
            .collect();
        files.sort();
        let mut names: Vec<String> = BUILTIN.iter().map(|(n, _)| n.to_string()).collect();
        names.sort();
        assert_eq!(files, names, "every example scenario is built in, and no other");
    }
}
