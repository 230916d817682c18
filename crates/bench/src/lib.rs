//! `fmu-bench` (run by `cargo xtask bench [--quick] [--repeats N]`, which
//! packages the FMUs first): the speed figures in one
//! table from one run (README "Speed").
//!
//! Every communication-step figure is what a master pays per 1 ms step
//! through a *packaged* FMU (`target/fmu/*.fmu`, extracted as an importer
//! does): the inputs set in one fmi2SetReal call, fmi2DoStep, ~10 outputs
//! read in one fmi2GetReal call. They are timed by a small C host
//! (`bench_host.c`), compiled with gcc against fmpy's official FMI 2.0
//! headers and run as a child process per measurement. The rows are
//! measured round-robin (repeat 1 of every row, then repeat 2, …), so a
//! noisy moment of the shared machine spreads over all rows instead of
//! spoiling one; each figure is the median of its repeats, with the
//! minimum and maximum beside it.
//!
//! Baselines timed in the same run: always our own trivial step
//! (Manoeuvre.fmu, a schedule player: no input, ten outputs) and the floor
//! of one fmi2GetReal call; the Reference-FMUs VanDerPol model when
//! `REFERENCE_FMUS` names a checkout of github.com/modelica/Reference-FMUs
//! (built here from its sources; none of its code is in this repository),
//! else "not measured"; and RotorPy's `Multirotor.step` of 1 ms
//! (`bench_rotorpy.py`) when `ROTORPY_PYTHON` names a Python interpreter
//! with rotorpy installed, else "not measured".
//!
//! The models' steps: the plant's (with each rotor model, every effect
//! on, the powertrain on), the autopilot's, QuadrotorLinear.fmu's (the
//! plant's inputs and outputs) and Wind.fmu's (Dryden turbulence on: the
//! altitude in, ten outputs), each with its target; the autopilot's, the
//! linear plant's and the wind's also against VanDerPol's step (at most
//! 1.5×, 2× and 2× its time in the same run).
//! `--instructions` prints each step's callgrind count beside the figure
//! committed in [`INSTRUCTIONS`] and its target; the test
//! `tests/instruction_counts.rs` holds the packaged FMUs to those figures.
//!
//! `BENCH_OTHER_PLANT_FMU` may name another build's Quadrotor.fmu (say
//! main's, which reads the JSON map): its fmi2Instantiate is timed beside
//! ours by the same host.
//!
//! In-process figures (in this crate's own build, not the FMU's release
//! build: comparisons within the rows, not absolute costs): reading the plant's load map in either form
//! ([`quadrotor_plant::RotorAero::read`], the bulk of
//! fmi2Instantiate), the map's generation (on all cores and on one), and
//! the 40 s evaluation flight through our master ([`cosim::Simulation`]).
//!
//! `--quick` (a smoke run: tiny counts, the generation on a 3 × 3 × 4
//! grid, a 1 s flight) checks that every row gets a finite figure; its
//! numbers mean nothing.

#![warn(missing_docs)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// The repository's root.
fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Options of `cargo xtask bench`.
#[derive(clap::Args, Debug, Clone)]
pub struct BenchArgs {
    /// Tiny counts: checks that every row is measured (the figures mean nothing).
    #[arg(long)]
    pub quick: bool,
    /// Repeats of every row (the median is reported).
    #[arg(long, default_value_t = 5)]
    pub repeats: usize,
    /// Also count the instructions of each communication-step row under
    /// valgrind's callgrind (exact, whatever else the machine runs).
    #[arg(long)]
    pub instructions: bool,
}

/// The row of the Manoeuvre.fmu baseline step.
pub const MANOEUVRE_STEP: &str = "baseline: Manoeuvre.fmu step (no input, 10 outputs)";
/// The row of the plant's load-map step.
pub const PLANT_STEP: &str = "plant step, load-map rotors (7 in, 10 out)";
/// The row of the autopilot's step.
pub const AUTOPILOT_STEP: &str = "autopilot step (16 in, 10 out)";
/// The row of the linear plant's step.
pub const LINEAR_STEP: &str = "QuadrotorLinear step (7 in, 10 out)";
/// The row of the wind's step, Dryden turbulence on.
pub const WIND_STEP: &str = "Wind step, Dryden turbulence on (1 in, 10 out)";

/// One communication-step row's instruction count per step (valgrind
/// callgrind, the same on any machine whatever its load): the figure
/// committed with the code, which `cargo xtask bench --instructions`
/// prints beside its count and the test `instruction_counts` holds the
/// packaged FMUs to (within [`INSTRUCTION_TOLERANCE`]), and the target.
/// The figures and how they were measured: docs/RESULTS.md §10.
#[derive(Debug, Clone, Copy)]
pub struct InstructionFigure {
    /// The row's label.
    pub label: &'static str,
    /// Instructions per step, as committed.
    pub committed: f64,
    /// The target, if the row has one.
    pub target: Option<f64>,
}

/// The committed instruction counts (docs/RESULTS.md §10: `cargo xtask
/// bench --quick --instructions`, 2026-12-20).
pub const INSTRUCTIONS: [InstructionFigure; 5] = [
    InstructionFigure {
        label: MANOEUVRE_STEP,
        committed: 961.0,
        target: None,
    },
    InstructionFigure {
        label: PLANT_STEP,
        committed: 22_182.0,
        target: None,
    },
    InstructionFigure {
        label: AUTOPILOT_STEP,
        committed: 2_271.0,
        target: Some(1_000.0),
    },
    InstructionFigure {
        label: LINEAR_STEP,
        committed: 4_226.0,
        target: Some(1_500.0),
    },
    InstructionFigure {
        label: WIND_STEP,
        committed: 3_339.0,
        target: Some(1_000.0),
    },
];

/// How far a measured count may lie from its committed figure (relative)
/// before the test `instruction_counts` fails: a change of the code that
/// moves a step by more than this updates the figure (and RESULTS §10).
pub const INSTRUCTION_TOLERANCE: f64 = 0.10;

/// Time targets relative to the Reference-FMUs VanDerPol step timed in the
/// same run (only with `REFERENCE_FMUS`): (row, at most this many times
/// VanDerPol's median).
const VDP_TARGETS: [(&str, f64); 3] = [(AUTOPILOT_STEP, 1.5), (LINEAR_STEP, 2.0), (WIND_STEP, 2.0)];

/// The instruction count per step of every row of [`INSTRUCTIONS`],
/// through the packaged FMUs of `target/fmu`, with `(short, long)` steps
/// (see `HostRow::instructions`): (row, measured). Needs gcc, the FMI 2.0
/// headers (as the bench) and valgrind.
pub fn instruction_counts((short, long): (usize, usize)) -> Result<Vec<(InstructionFigure, f64)>, String> {
    let dir = repo_root().join("target/bench");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let host = build_host(&dir)?;
    let host_rows = host_rows(true)?;
    let rows = &host_rows.rows;
    INSTRUCTIONS
        .iter()
        .map(|f| {
            let row = rows
                .iter()
                .find(|r| r.label == f.label)
                .ok_or_else(|| format!("no bench row {}", f.label))?;
            Ok((*f, row.instructions(&host, (short, long))?))
        })
        .collect()
}

/// One measured figure: its repeats \[ns\].
#[derive(Debug, Default, Clone)]
struct Figure {
    samples: Vec<f64>,
}

impl Figure {
    fn sorted(&self) -> Vec<f64> {
        let mut s = self.samples.clone();
        s.sort_by(f64::total_cmp);
        s
    }
    /// Median (the mean of the middle two for an even count).
    fn median(&self) -> Option<f64> {
        let s = self.sorted();
        let n = s.len();
        (n > 0).then(|| {
            if n % 2 == 1 {
                s[n / 2]
            } else {
                0.5 * (s[n / 2 - 1] + s[n / 2])
            }
        })
    }
    fn min(&self) -> Option<f64> {
        self.sorted().first().copied()
    }
    fn max(&self) -> Option<f64> {
        self.sorted().last().copied()
    }
}

/// What one C-host measurement runs.
struct HostRow {
    label: &'static str,
    so: PathBuf,
    uri: String,
    guid: String,
    mode: &'static str,
    count: usize,
    args: Vec<String>,
    target_ns: Option<f64>,
    figure: Figure,
}

impl HostRow {
    fn run(&mut self, host: &Path) -> Result<(), String> {
        let out = Command::new(host)
            .arg(&self.so)
            .arg(&self.uri)
            .arg(&self.guid)
            .arg(self.mode)
            .arg(self.count.to_string())
            .args(&self.args)
            .output()
            .map_err(|e| format!("{}: {e}", host.display()))?;
        let text = String::from_utf8_lossy(&out.stdout);
        let ns = text
            .lines()
            .find_map(|l| l.strip_prefix("ns_per_op "))
            .and_then(|v| v.trim().parse::<f64>().ok())
            .filter(|v| v.is_finite() && out.status.success())
            .ok_or_else(|| {
                format!(
                    "{}: the C host failed ({}): {}{}",
                    self.label,
                    out.status,
                    text,
                    String::from_utf8_lossy(&out.stderr)
                )
            })?;
        self.figure.samples.push(ns);
        Ok(())
    }

    /// Instructions per operation, counted by callgrind: the difference of
    /// the totals of a run of `long` and of `short` operations, divided by
    /// the operations between them (start-up and instantiation cancel; a
    /// `step` row warms up with a tenth of its count, so 1.1 (`long` −
    /// `short`) steps lie between them). The bench counts 12,000 against 2,000, the test
    /// `instruction_counts` 2,500 against 500: the per-step figure is the
    /// same to a fraction of an instruction.
    fn instructions(&self, host: &Path, (short, long): (usize, usize)) -> Result<f64, String> {
        let total = |count: usize| -> Result<f64, String> {
            let out = Command::new("valgrind")
                .args(["--tool=callgrind", "--callgrind-out-file=/dev/null"])
                .arg(host)
                .arg(&self.so)
                .arg(&self.uri)
                .arg(&self.guid)
                .arg(self.mode)
                .arg(count.to_string())
                .args(&self.args)
                .output()
                .map_err(|e| format!("valgrind (for --instructions): {e}"))?;
            let err = String::from_utf8_lossy(&out.stderr);
            err.lines()
                .find_map(|l| l.split("Collected :").nth(1))
                .and_then(|v| v.trim().parse::<f64>().ok())
                .filter(|_| out.status.success())
                .ok_or_else(|| format!("{}: callgrind failed ({}): {err}", self.label, out.status))
        };
        // `step` warms up with a tenth of its count, `get1` does not
        let warm_up = if self.mode == "step" { 1.1 } else { 1.0 };
        let between = warm_up * (long - short) as f64;
        Ok((total(long)? - total(short)?) / between)
    }
}

/// A packaged FMU, extracted, with its value references by name.
struct Packaged {
    archive: cosim::FmuArchive,
}

impl Packaged {
    fn open(name: &str) -> Result<Packaged, String> {
        Packaged::open_path(&repo_root().join("target/fmu").join(name))
    }
    fn open_path(path: &Path) -> Result<Packaged, String> {
        let archive = cosim::FmuArchive::open(path).map_err(|e| e.to_string())?;
        Ok(Packaged { archive })
    }
    fn vrs(&self, names: &[&str]) -> Result<String, String> {
        names
            .iter()
            .map(|n| {
                self.archive
                    .model
                    .variable(n)
                    .map(|v| v.vr.to_string())
                    .ok_or_else(|| format!("{}: no variable {n}", self.archive.model.model_name))
            })
            .collect::<Result<Vec<_>, _>>()
            .map(|v| v.join(","))
    }
    fn vr(&self, name: &str) -> Result<String, String> {
        self.vrs(&[name])
    }
    fn row(
        &self,
        label: &'static str,
        mode: &'static str,
        count: usize,
        args: Vec<String>,
        target_ns: Option<f64>,
    ) -> HostRow {
        HostRow {
            label,
            so: self.archive.binary_path(),
            uri: self.archive.resource_uri(),
            guid: self.archive.model.guid.clone(),
            mode,
            count,
            args,
            target_ns,
            figure: Figure::default(),
        }
    }
}

/// fmpy's official FMI 2.0 headers: `FMI2_HEADERS`, else the fmpy of
/// `target/venv` (which `cargo xtask test` creates).
fn fmi2_headers() -> Result<PathBuf, String> {
    if let Some(dir) = std::env::var_os("FMI2_HEADERS") {
        return Ok(PathBuf::from(dir));
    }
    let lib = repo_root().join("target/venv/lib");
    let found = std::fs::read_dir(&lib).ok().and_then(|d| {
        d.filter_map(|e| e.ok())
            .map(|e| e.path().join("site-packages/fmpy/c-code"))
            .find(|p| p.join("fmi2Functions.h").is_file())
    });
    found.ok_or_else(|| {
        format!(
            "no FMI 2.0 headers: set FMI2_HEADERS to a directory with fmi2Functions.h, or create {} with fmpy (python3 -m venv target/venv && target/venv/bin/pip install -r fmu-tests/requirements.txt)",
            repo_root().join("target/venv").display()
        )
    })
}

fn gcc(args: &[&str], what: &str) -> Result<(), String> {
    let out = Command::new("gcc")
        .args(args)
        .output()
        .map_err(|e| format!("{what}: cannot run gcc: {e}"))?;
    if out.status.success() {
        Ok(())
    } else {
        Err(format!("{what}: gcc failed:\n{}", String::from_utf8_lossy(&out.stderr)))
    }
}

/// Build the C host into `target/bench/`.
fn build_host(dir: &Path) -> Result<PathBuf, String> {
    let headers = fmi2_headers()?;
    let exe = dir.join("bench_host");
    let source = repo_root().join("crates/bench/src/bench_host.c");
    gcc(
        &[
            "-std=c11",
            "-O2",
            "-Wall",
            "-Wextra",
            "-Werror",
            &format!("-I{}", headers.display()),
            "-o",
            exe.to_str().ok_or("non-UTF-8 target path")?,
            source.to_str().ok_or("non-UTF-8 source path")?,
            "-ldl",
        ],
        "the bench's C host",
    )?;
    Ok(exe)
}

/// The Reference-FMUs VanDerPol model built from the checkout `root` (its
/// own sources and build definitions: FMI 2.0, unprefixed symbols) as
/// (shared library, GUID).
fn build_vanderpol(root: &Path, dir: &Path) -> Result<(PathBuf, String), String> {
    let so = dir.join("VanDerPol.so");
    let p = |rel: &str| root.join(rel).display().to_string();
    gcc(
        &[
            "-shared",
            "-fPIC",
            "-O2",
            "-DFMI_VERSION=2",
            "-DDISABLE_PREFIX",
            &format!("-I{}", p("include")),
            &format!("-I{}", p("VanDerPol")),
            &p("VanDerPol/model.c"),
            &p("src/fmi2Functions.c"),
            &p("src/cosimulation.c"),
            "-o",
            so.to_str().ok_or("non-UTF-8 target path")?,
            "-lm",
        ],
        "Reference-FMUs VanDerPol",
    )?;
    let config = std::fs::read_to_string(root.join("VanDerPol/config.h")).map_err(|e| e.to_string())?;
    let guid = config
        .lines()
        .find_map(|l| l.trim().strip_prefix("#define INSTANTIATION_TOKEN"))
        .map(|g| g.trim().trim_matches('"').to_owned())
        .ok_or("VanDerPol/config.h: no INSTANTIATION_TOKEN")?;
    Ok((so, guid))
}

/// Time `f` `repeats` times \[ns per call of f\].
fn time_in_process(repeats: usize, mut f: impl FnMut() -> Result<(), String>) -> Result<Figure, String> {
    let mut fig = Figure::default();
    for _ in 0..repeats {
        let t = Instant::now();
        f()?;
        fig.samples.push(t.elapsed().as_secs_f64() * 1e9);
    }
    Ok(fig)
}

/// A figure in a readable unit.
fn human(ns: f64) -> String {
    if ns < 1e4 {
        format!("{ns:.0} ns")
    } else if ns < 1e6 {
        format!("{:.1} µs", ns / 1e3)
    } else if ns < 1e9 {
        format!("{:.1} ms", ns / 1e6)
    } else {
        format!("{:.2} s", ns / 1e9)
    }
}

/// The C host's rows, in the order of the table; `surfaces` and
/// `powertrain` are the indices of the rows compared with the load-map step.
struct HostRows {
    rows: Vec<HostRow>,
    surfaces: usize,
    powertrain: usize,
    /// The extracted archives the rows' binaries lie in (removed on drop).
    _fmus: Vec<Packaged>,
}

/// Every row the C host measures through the packaged FMUs of
/// `target/fmu` (`quick`: tiny counts).
fn host_rows(quick: bool) -> Result<HostRows, String> {
    let plant = Packaged::open("Quadrotor.fmu")?;
    let autopilot = Packaged::open("Autopilot.fmu")?;
    let manoeuvre = Packaged::open("Manoeuvre.fmu")?;

    let steps = if quick { 2_000 } else { 200_000 };
    let slow_steps = if quick { 20 } else { 300 };
    let instances = if quick { 3 } else { 30 };
    let linear = Packaged::open("QuadrotorLinear.fmu")?;
    let wind = Packaged::open("Wind.fmu")?;
    let inputs: Vec<&str> = conventions::wiring::ROTOR_COMMANDS
        .into_iter()
        .chain(conventions::wiring::WIND)
        .collect();
    let plant_in = plant.vrs(&inputs)?;
    let plant_out = plant.vrs(&conventions::wiring::MEASUREMENTS)?;
    let rotor_model = plant.vr("rotor_model")?;
    let plant_step = |model: i32| {
        vec![
            "-i".to_owned(),
            format!("{rotor_model}={model}"),
            "-s".to_owned(),
            plant_in.clone(),
            "-g".to_owned(),
            plant_out.clone(),
        ]
    };
    let ap_in = autopilot.vrs(&[
        "v_n",
        "v_e",
        "v_d",
        "p",
        "q",
        "r",
        "phi",
        "theta",
        "psi",
        "altitude",
        "u_ref",
        "v_ref",
        "climb_rate_ref",
        "psi_ref",
        "phi_ref",
        "theta_ref",
    ])?;
    let ap_out = autopilot.vrs(&[
        "omega_cmd_1",
        "omega_cmd_2",
        "omega_cmd_3",
        "omega_cmd_4",
        "phi_demand",
        "theta_demand",
        "altitude_hold",
        "u_phi",
        "u_theta",
        "u_psi",
    ])?;
    let man_out = manoeuvre.vrs(&[
        "u_ref",
        "v_ref",
        "climb_rate_ref",
        "psi_ref",
        "phi_ref",
        "theta_ref",
        "omega_cmd_1",
        "omega_cmd_2",
        "wind_n",
        "wind_e",
    ])?;
    let linear_in = linear.vrs(&inputs)?;
    let linear_out = linear.vrs(&conventions::wiring::MEASUREMENTS)?;
    let wind_out = wind.vrs(&[
        "wind_n",
        "wind_e",
        "wind_d",
        "mean_wind_speed",
        "gust_speed",
        "turbulence_u",
        "turbulence_v",
        "turbulence_w",
        "sigma_u",
        "sigma_w",
    ])?;
    let g = |v: &str| vec!["-g".to_owned(), v.to_owned()];
    let mut rows = vec![
        manoeuvre.row(MANOEUVRE_STEP, "step", steps, g(&man_out), None),
        plant.row(
            "baseline: one fmi2GetReal (1 value) of Quadrotor.fmu",
            "get1",
            steps,
            g(&plant_out),
            None,
        ),
        plant.row(PLANT_STEP, "step", steps, plant_step(2), Some(500.0)),
        plant.row(
            "plant step, quadratic rotors",
            "step",
            steps,
            plant_step(1),
            Some(250.0),
        ),
        plant.row(
            "plant step, direct blade-element rotors",
            "step",
            slow_steps,
            plant_step(3),
            None,
        ),
        autopilot.row(
            AUTOPILOT_STEP,
            "step",
            steps,
            vec!["-s".to_owned(), ap_in, "-g".to_owned(), ap_out],
            Some(150.0),
        ),
        linear.row(
            LINEAR_STEP,
            "step",
            steps,
            vec!["-s".to_owned(), linear_in, "-g".to_owned(), linear_out],
            None,
        ),
        wind.row(
            WIND_STEP,
            "step",
            steps,
            vec![
                "-b".to_owned(),
                format!("{}=1", wind.vr("turbulence")?),
                "-s".to_owned(),
                wind.vr("altitude")?,
                "-g".to_owned(),
                wind_out,
            ],
            None,
        ),
        plant.row(
            "plant fmi2Instantiate + fmi2FreeInstance",
            "instantiate",
            instances,
            vec![],
            Some(5e6),
        ),
    ];
    // The load-map step with every effect on, against row 2: the
    // multirotor ground effect (surface_effects = 2, docs/ARCHITECTURE.md §2.6)
    // and the landing gear (ground_contact, §2.7; at the default 50 m its feet
    // are in the air, so what it costs is their distance checks).
    let mut surfaces_step = plant_step(2);
    surfaces_step.extend([
        "-i".to_owned(),
        format!("{}=2", plant.vr("surface_effects")?),
        "-b".to_owned(),
        format!("{}=1", plant.vr("ground_contact")?),
    ]);
    rows.push(plant.row(
        "plant step, load-map rotors, every effect on (surfaces 2, gear)",
        "step",
        steps,
        surfaces_step,
        None,
    ));
    let surfaces = rows.len() - 1;
    // The load-map step with the powertrain on (docs/ARCHITECTURE.md §2.8),
    // against row 2: the motors' torque balance, the speed controllers, the
    // bus and the battery in every evaluation (target: at most +15 %).
    let mut powertrain_step = plant_step(2);
    powertrain_step.extend(["-b".to_owned(), format!("{}=1", plant.vr("powertrain")?)]);
    rows.push(plant.row(
        "plant step, load-map rotors, powertrain on",
        "step",
        steps,
        powertrain_step,
        None,
    ));
    let powertrain = rows.len() - 1;
    Ok(HostRows {
        rows,
        surfaces,
        powertrain,
        _fmus: vec![plant, autopilot, manoeuvre, linear, wind],
    })
}

/// `cargo xtask bench`.
pub fn bench(args: BenchArgs) -> Result<(), String> {
    let quick = args.quick;
    let repeats = if quick { 2 } else { args.repeats.max(1) };
    let dir = repo_root().join("target/bench");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let host = build_host(&dir)?;
    let HostRows {
        mut rows,
        surfaces: surfaces_row,
        powertrain: powertrain_row,
        _fmus,
    } = host_rows(quick)?;
    let plant = Packaged::open("Quadrotor.fmu")?;
    let steps = if quick { 2_000 } else { 200_000 };
    let instances = if quick { 3 } else { 30 };
    // Another build's plant (e.g. main's, which parses the JSON map), timed by
    // the same host in the same run: the before of an instantiation change.
    let other_plant = match std::env::var_os("BENCH_OTHER_PLANT_FMU") {
        Some(p) => Some(Packaged::open_path(Path::new(&p))?),
        None => None,
    };
    if let Some(other) = &other_plant {
        rows.push(other.row(
            "other plant (BENCH_OTHER_PLANT_FMU) fmi2Instantiate + Free",
            "instantiate",
            instances,
            vec![],
            Some(5e6),
        ));
    }
    let reference = std::env::var_os("REFERENCE_FMUS").map(PathBuf::from);
    let vdp = match &reference {
        Some(root) => {
            let (so, guid) = build_vanderpol(root, &dir)?;
            let uri = format!("file://{}", dir.display());
            rows.push(HostRow {
                label: "Reference-FMUs VanDerPol step (2 out)",
                so,
                uri,
                guid,
                mode: "step",
                count: steps,
                args: vec!["-g".to_owned(), "1,3".to_owned()],
                target_ns: None,
                figure: Figure::default(),
            });
            Some(rows.len() - 1)
        }
        None => None,
    };
    for r in 0..repeats {
        eprintln!("xtask: bench: C host, repeat {}/{repeats}", r + 1);
        for row in rows.iter_mut() {
            row.run(&host)?;
        }
    }

    // RotorPy's plant step, right after, when an interpreter with rotorpy is named.
    let rotorpy = match std::env::var_os("ROTORPY_PYTHON") {
        Some(python) => {
            eprintln!("xtask: bench: RotorPy");
            let out = Command::new(&python)
                .arg(repo_root().join("crates/bench/src/bench_rotorpy.py"))
                .arg(if quick { "20" } else { "300" })
                .arg(repeats.to_string())
                // one thread, like our plant
                .env("OMP_NUM_THREADS", "1")
                .env("OPENBLAS_NUM_THREADS", "1")
                .output()
                .map_err(|e| format!("ROTORPY_PYTHON {}: {e}", Path::new(&python).display()))?;
            let text = String::from_utf8_lossy(&out.stdout);
            let samples = text
                .lines()
                .find_map(|l| l.strip_prefix("samples "))
                .map(|l| {
                    l.split_whitespace()
                        .filter_map(|x| x.parse::<f64>().ok())
                        .collect::<Vec<_>>()
                })
                .filter(|s| out.status.success() && !s.is_empty())
                .ok_or_else(|| {
                    format!(
                        "RotorPy timing failed ({}): {text}{}",
                        out.status,
                        String::from_utf8_lossy(&out.stderr)
                    )
                })?;
            Some(Figure { samples })
        }
        None => None,
    };

    // In-process figures.
    eprintln!("xtask: bench: in-process figures");
    let resources = plant.archive.dir().join("resources");
    let read = |file: &str| {
        let resources = resources.clone();
        let file = file.to_owned();
        move || {
            quadrotor_plant::RotorAero::read(&resources, &file)
                .map(|_| ())
                .map_err(|e| e.to_string())
        }
    };
    let read_bin = time_in_process(repeats * 3, read(rotor_aero::DEFAULT_LOADMAP_BINARY))?;
    let read_json = time_in_process(repeats * 3, read(rotor_aero::DEFAULT_LOADMAP_FILE))?;
    let generation_repeats = 1;
    let (gen_all, gen_one, gen_label) = if quick {
        let axes = rotor_aero::loadmap::Axes {
            omega: vec![0.0, 600.0, 1200.0],
            v_inplane: vec![0.0, 10.0, 30.0],
            v_axial: vec![-15.0, -5.0, 5.0, 20.0],
        };
        let rotor = rotor_aero::paper_15x4();
        let gen = |threads: usize| {
            let (rotor, axes) = (&rotor, &axes);
            move || rotor_aero::loadmap::generate_with_threads(rotor, axes, 1.225, threads, &|_, _| {}).map(|_| ())
        };
        (
            time_in_process(generation_repeats, gen(2))?,
            time_in_process(generation_repeats, gen(1))?,
            "3 x 3 x 4 nodes (quick)",
        )
    } else {
        let rotor = rotor_aero::paper_15x4();
        let axes = rotor_aero::loadmap::Axes::default_envelope();
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        let gen = |threads: usize| {
            let (rotor, axes) = (&rotor, &axes);
            move || {
                rotor_aero::loadmap::generate_with_threads(
                    rotor,
                    axes,
                    rotor_aero::REFERENCE_DENSITY,
                    threads,
                    &|_, _| {},
                )
                .map(|_| ())
            }
        };
        (
            time_in_process(generation_repeats, gen(threads))?,
            time_in_process(generation_repeats, gen(1))?,
            "36 519 nodes",
        )
    };
    let mut scenario =
        cosim::Scenario::load(repo_root().join("examples/scenarios/evaluation.toml")).map_err(|e| e.to_string())?;
    if quick {
        scenario.duration = 1.0;
    }
    let fmu_dir = repo_root().join("target/fmu");
    let mut flight = Figure::default();
    for _ in 0..if quick { 1 } else { repeats.min(3) } {
        // loading (extracting the archives) is not timed: initialization
        // and the 40 000 steps with their recording are
        let sim = cosim::Simulation::new(&scenario, &fmu_dir).map_err(|e| e.to_string())?;
        let t = Instant::now();
        sim.run(|_, _| {}).map_err(|e| e.to_string())?;
        flight.samples.push(t.elapsed().as_secs_f64() * 1e9);
    }

    // The table.
    let base = rows[0].figure.median();
    let vdp_median = vdp.and_then(|i| rows[i].figure.median());
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!();
    println!(
        "cargo xtask bench{}: {repeats} repeats per row (round-robin), median [min … max]; {threads} cores; ratios within this run",
        if quick { " --quick (smoke run: the figures mean nothing)" } else { "" }
    );
    println!(
        "{:<60} {:>10} {:>23} {:>9} {:>8} {:>9} {:>9}",
        "figure", "median", "[min … max]", "target", "÷target", "÷own", "÷VdP"
    );
    let line = |label: &str, f: &Figure, target: Option<f64>| {
        let (Some(m), Some(lo), Some(hi)) = (f.median(), f.min(), f.max()) else {
            println!("{label:<60} {:>10}", "not measured");
            return;
        };
        let ratio = |b: Option<f64>| b.map_or("n/m".to_owned(), |b| format!("{:.1}", m / b));
        let vdp_ratio = match (vdp_median, VDP_TARGETS.iter().find(|t| t.0 == label)) {
            (Some(b), Some(&(_, t))) => format!("{:.1}{}", m / b, if m / b > t { " MISSED" } else { "" }),
            _ => ratio(vdp_median),
        };
        println!(
            "{label:<60} {:>10} {:>23} {:>9} {:>8} {:>9} {:>9}",
            human(m),
            format!("[{} … {}]", human(lo), human(hi)),
            target.map_or("-".to_owned(), human),
            target.map_or("-".to_owned(), |t| format!(
                "{:.2}{}",
                m / t,
                if m > t { " MISSED" } else { "" }
            )),
            ratio(base),
            vdp_ratio,
        );
    };
    for row in &rows {
        line(row.label, &row.figure, row.target_ns);
    }
    if vdp.is_none() {
        println!(
            "{:<60} {:>10}  (set REFERENCE_FMUS to a checkout of modelica/Reference-FMUs)",
            "Reference-FMUs VanDerPol step", "not measured"
        );
    }
    match &rotorpy {
        Some(f) => {
            line("RotorPy Multirotor.step 1 ms, aero (Python)", f, None);
            println!(
                "{:<60} {:>9.0}x our load-map plant step",
                "",
                f.median().unwrap_or(f64::NAN) / rows[2].figure.median().unwrap_or(f64::NAN)
            );
        }
        None => println!(
            "{:<60} {:>10}  (set ROTORPY_PYTHON to a Python with rotorpy installed)",
            "RotorPy Multirotor.step 1 ms", "not measured"
        ),
    }
    line(
        "map read + validated, binary (in-process, debug build)",
        &read_bin,
        None,
    );
    line("map read + validated, JSON (in-process, debug build)", &read_json, None);
    let gen_all_label = format!("load-map generation, {threads} threads, {gen_label}");
    line(&gen_all_label, &gen_all, if quick { None } else { Some(5e9) });
    line(&format!("load-map generation, 1 thread, {gen_label}"), &gen_one, None);
    line(
        if quick {
            "evaluation flight through our master (1 s, quick)"
        } else {
            "40 s evaluation flight through our master"
        },
        &flight,
        if quick { None } else { Some(40e6) },
    );
    let med = |i: usize| rows[i].figure.median().unwrap_or(f64::NAN);
    println!(
        "direct blade-element / load-map step: {:.0}x; load map in real time: x{:.0}; JSON / binary map read: {:.1}x; generation speed-up on {threads} threads: {:.2}x",
        med(4) / med(2),
        1e6 / med(2),
        read_json.median().unwrap_or(f64::NAN) / read_bin.median().unwrap_or(f64::NAN),
        gen_one.median().unwrap_or(f64::NAN) / gen_all.median().unwrap_or(f64::NAN),
    );
    println!(
        "every effect on / off (load-map step): {:+.1} % (target: at most +20 %)",
        (med(surfaces_row) / med(2) - 1.0) * 100.0
    );
    println!(
        "powertrain on / off (load-map step): {:+.1} % (target: at most +15 %)",
        (med(powertrain_row) / med(2) - 1.0) * 100.0
    );
    if args.instructions {
        eprintln!("xtask: bench: instruction counts (callgrind)");
        println!();
        println!("instructions per operation (valgrind callgrind; independent of the machine's load):");
        println!(
            "{:<60} {:>10} {:>10} {:>9} {:>8}",
            "figure", "count", "committed", "target", "÷target"
        );
        let mut counts = std::collections::BTreeMap::new();
        for (k, row) in rows
            .iter()
            .enumerate()
            .filter(|(_, r)| r.mode != "instantiate" && r.count >= 1000)
        {
            let count = row.instructions(&host, (2_000, 12_000))?;
            counts.insert(k, count);
            let figure = INSTRUCTIONS.iter().find(|f| f.label == row.label);
            let committed = figure.map_or("-".to_owned(), |f| format!("{:.0}", f.committed));
            let target = figure.and_then(|f| f.target);
            println!(
                "{:<60} {count:>10.0} {committed:>10} {:>9} {:>8}",
                row.label,
                target.map_or("-".to_owned(), |t| format!("{t:.0}")),
                target.map_or("-".to_owned(), |t| format!(
                    "{:.2}{}",
                    count / t,
                    if count > t { " MISSED" } else { "" }
                )),
            );
        }
        // the powertrain's cost in instructions (the issue's measure: the
        // time ratio above moves with the machine's load)
        if let (Some(on), Some(off)) = (counts.get(&powertrain_row), counts.get(&2)) {
            let ratio = (on / off - 1.0) * 100.0;
            println!(
                "powertrain on / off (load-map step, instructions): {ratio:+.1} % (target: at most +15 %{})",
                if ratio > 15.0 { ": MISSED" } else { "" }
            );
        }
    }
    // the smoke check: every row got a finite figure
    let all = rows
        .iter()
        .map(|r| &r.figure)
        .chain([&read_bin, &read_json, &gen_all, &gen_one, &flight]);
    for f in all {
        if !f.median().is_some_and(f64::is_finite) {
            return Err("a figure was not measured".to_owned());
        }
    }
    Ok(())
}
