//! The rules of the crate graph (docs/ARCHITECTURE.md §7), checked on what
//! Cargo resolves (`cargo metadata`): a forbidden edge fails
//! `cargo xtask check`, which `cargo xtask test` runs, and the test
//! `xtask/tests/crate_graph.rs`.
//!
//! Only the edges that end up in a built artifact count: normal and build
//! dependencies, transitively. Dev-dependencies (what a crate's own tests
//! use) are not part of any FMU or library a user links.

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

use crate::repo_root;

/// The crates that may link the co-simulation master's stack: the master,
/// the command line and the fuzzer (which load FMUs through it) and xtask.
///
/// The vehicle file's reader may link `toml` too: it is read by the command
/// line, never by an FMU.
const MASTER_CRATES: &[&str] = &[
    "cosim",
    "quadrotor-fmu",
    "quadrotor-vehicle",
    "fmi-fuzz",
    "fmu-bench",
    "xtask",
];
/// The master's stack: archives, XML, dynamic loading, scenario files.
const MASTER_STACK: &[&str] = &["zip", "quick-xml", "libloading", "toml", "tempfile"];

/// The crates that model something (the master and the fuzzer may reach
/// none of them).
const MODEL_CRATES: &[&str] = &[
    "rotor-aero",
    "quadrotor-plant",
    "quadrotor-autopilot",
    "quadrotor-linear",
    "quadrotor-manoeuvre",
    "quadrotor-wind",
];

/// Each workspace crate and the workspace crates it may depend on directly.
const ALLOWED: &[(&str, &[&str])] = &[
    ("flight-conventions", &[]),
    ("fmi-export", &[]),
    ("rotor-aero", &["flight-conventions"]),
    ("quadrotor-plant", &["flight-conventions", "fmi-export", "rotor-aero"]),
    ("quadrotor-autopilot", &["flight-conventions", "fmi-export"]),
    // derived from the plant (its trim and linearization), never the reverse
    (
        "quadrotor-linear",
        &["flight-conventions", "fmi-export", "rotor-aero", "quadrotor-plant"],
    ),
    // a signal source: knows the names it drives, not the models
    ("quadrotor-manoeuvre", &["flight-conventions", "fmi-export"]),
    // a signal source like the manoeuvre: knows the plant's input names only
    ("quadrotor-wind", &["fmi-export"]),
    // a vehicle file, read: the propeller model it describes, not the plant
    ("quadrotor-vehicle", &["flight-conventions", "rotor-aero"]),
    // the master knows no model: any FMI 2.0 Co-Simulation FMU
    ("cosim", &["flight-conventions", "fmi-export"]),
    // the user's command line: above the models and the master
    (
        "quadrotor-fmu",
        &[
            "flight-conventions",
            "fmi-export",
            "rotor-aero",
            "quadrotor-plant",
            "quadrotor-autopilot",
            "quadrotor-linear",
            "quadrotor-manoeuvre",
            "quadrotor-wind",
            "quadrotor-vehicle",
            "cosim",
        ],
    ),
    // fuzzes any FMU through its C API: loads it with the master, knows no
    // model (its state machine is its own, not the export layer's)
    ("fmi-fuzz", &["cosim", "fmi-export"]),
    // times the packaged FMUs through their C API, and in-process the map
    // and the master: a developer's tool above the models
    (
        "fmu-bench",
        &["cosim", "flight-conventions", "rotor-aero", "quadrotor-plant"],
    ),
    ("quadrotor-fmu-plant", &["fmi-export", "quadrotor-plant"]),
    ("quadrotor-fmu-linear", &["fmi-export", "quadrotor-linear"]),
    ("quadrotor-fmu-autopilot", &["fmi-export", "quadrotor-autopilot"]),
    ("quadrotor-fmu-manoeuvre", &["fmi-export", "quadrotor-manoeuvre"]),
    ("quadrotor-fmu-wind", &["fmi-export", "quadrotor-wind"]),
    (
        "xtask",
        &[
            "fmi-export",
            "rotor-aero",
            "quadrotor-plant",
            "quadrotor-autopilot",
            "quadrotor-linear",
            "quadrotor-manoeuvre",
            "quadrotor-wind",
            "cosim",
            "quadrotor-fmu",
            "fmi-fuzz",
            "fmu-bench",
        ],
    ),
];

/// The resolved graph: package name → names of its normal and build
/// dependencies (dev-dependencies left out), and the workspace members.
pub struct Graph {
    deps: BTreeMap<String, BTreeSet<String>>,
    members: BTreeSet<String>,
}

impl Graph {
    /// Ask Cargo for the workspace's resolved graph.
    pub fn load() -> Result<Graph, String> {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let out = Command::new(cargo)
            .current_dir(repo_root())
            .args(["metadata", "--format-version", "1", "--locked"])
            .output()
            .map_err(|e| format!("cargo metadata: could not start: {e}"))?;
        if !out.status.success() {
            return Err(format!("cargo metadata: {}", String::from_utf8_lossy(&out.stderr)));
        }
        let v: serde_json::Value =
            serde_json::from_slice(&out.stdout).map_err(|e| format!("cargo metadata output: {e}"))?;
        Graph::from_metadata(&v)
    }

    /// From `cargo metadata --format-version 1` output.
    pub fn from_metadata(v: &serde_json::Value) -> Result<Graph, String> {
        let bad = |what: &str| format!("cargo metadata output: {what}");
        let names: BTreeMap<&str, &str> = v["packages"]
            .as_array()
            .ok_or_else(|| bad("no packages"))?
            .iter()
            .filter_map(|p| Some((p["id"].as_str()?, p["name"].as_str()?)))
            .collect();
        let name = |id: &str| {
            names
                .get(id)
                .map(|n| n.to_string())
                .ok_or_else(|| bad("unknown package id"))
        };
        let members = v["workspace_members"]
            .as_array()
            .ok_or_else(|| bad("no workspace_members"))?
            .iter()
            .map(|id| name(id.as_str().unwrap_or_default()))
            .collect::<Result<_, _>>()?;
        let mut deps = BTreeMap::new();
        for node in v["resolve"]["nodes"]
            .as_array()
            .ok_or_else(|| bad("no resolve graph"))?
        {
            let from = name(node["id"].as_str().unwrap_or_default())?;
            let mut to = BTreeSet::new();
            for d in node["deps"].as_array().into_iter().flatten() {
                let linked = d["dep_kinds"]
                    .as_array()
                    .into_iter()
                    .flatten()
                    .any(|k| k["kind"].as_str() != Some("dev"));
                if linked {
                    to.insert(name(d["pkg"].as_str().unwrap_or_default())?);
                }
            }
            deps.insert(from, to);
        }
        Ok(Graph { deps, members })
    }

    /// Direct normal/build dependencies of `package`.
    pub fn direct(&self, package: &str) -> BTreeSet<String> {
        self.deps.get(package).cloned().unwrap_or_default()
    }

    /// Everything `package` links, transitively.
    pub fn closure(&self, package: &str) -> BTreeSet<String> {
        let mut seen = BTreeSet::new();
        let mut todo = vec![package.to_owned()];
        while let Some(p) = todo.pop() {
            for d in self.direct(&p) {
                if seen.insert(d.clone()) {
                    todo.push(d);
                }
            }
        }
        seen
    }

    /// Every violation of the rules, as sentences (empty: the graph is the
    /// architecture).
    pub fn violations(&self) -> Vec<String> {
        let mut v = Vec::new();
        let allowed: BTreeMap<&str, &[&str]> = ALLOWED.iter().copied().collect();
        for member in &self.members {
            let Some(ok) = allowed.get(member.as_str()) else {
                v.push(format!(
                    "workspace crate {member} has no place in the crate map (add it to xtask/src/crate_graph.rs and docs/ARCHITECTURE.md §7)"
                ));
                continue;
            };
            for d in self.direct(member) {
                if self.members.contains(&d) && !ok.contains(&d.as_str()) {
                    v.push(format!("{member} depends on {d}: not allowed by the crate map"));
                }
            }
            if !MASTER_CRATES.contains(&member.as_str()) {
                let linked = self.closure(member);
                for s in MASTER_STACK {
                    if linked.contains(*s) {
                        v.push(format!(
                            "{member} links {s}: only the co-simulation master (and xtask) may"
                        ));
                    }
                }
            }
        }
        // the master and the fuzzer load any FMU: no model crate anywhere
        // below them
        for (tool, what) in [("cosim", "the co-simulation master"), ("fmi-fuzz", "the fuzzer")] {
            let below = self.closure(tool);
            for m in MODEL_CRATES {
                if below.contains(*m) {
                    v.push(format!("{tool} reaches {m}: {what} knows no model"));
                }
            }
        }
        for (a, b) in [
            ("quadrotor-plant", "quadrotor-autopilot"),
            ("quadrotor-autopilot", "quadrotor-plant"),
            ("quadrotor-linear", "quadrotor-autopilot"),
            ("quadrotor-autopilot", "quadrotor-linear"),
        ] {
            if self.closure(a).contains(b) {
                v.push(format!(
                    "{a} reaches {b}: the models meet only through their FMI variables"
                ));
            }
        }
        v
    }
}

/// `cargo xtask check`: the crate graph obeys its rules.
pub fn check() -> Result<(), String> {
    let violations = Graph::load()?.violations();
    if violations.is_empty() {
        eprintln!("xtask: the crate graph obeys the crate map (docs/ARCHITECTURE.md §7)");
        Ok(())
    } else {
        Err(format!(
            "the crate graph breaks its rules:\n  {}",
            violations.join("\n  ")
        ))
    }
}
