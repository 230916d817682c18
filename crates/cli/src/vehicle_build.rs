//! `quadrotor-fmu vehicle build FILE.toml`: a vehicle file
//! (docs/VEHICLE.md) made into its own FMU, an autopilot tuned for it and a
//! report.
//!
//! It writes into `--out` (default `target/vehicles/<name>/`):
//! * `<name>.fmu` — Quadrotor.fmu with this vehicle's load map embedded and
//!   its parameters as start values: a model variant (its own model
//!   identifier and GUID, the same binary and the same variable names, so
//!   every wiring, scenario and SSP keeps working; docs/ARCHITECTURE.md
//!   §5.7);
//! * `<name>_autopilot.ssv` and `<name>_autopilot.toml` — the autopilot
//!   tuned for the vehicle ([`crate::autopilot_tuning`]) as an SSP parameter
//!   set and as the `[fmu.start]` table of a scenario, and with
//!   `--autopilot-fmu` an `<name>Autopilot.fmu` with them as defaults;
//! * `<name>_hover.toml` — a scenario flying the pair: hover at 20 m, then
//!   2 m/s forward (with `--autopilot-fmu` on `<name>Autopilot.fmu`, so
//!   `quadrotor-fmu cosim <name>_hover.toml --fmu-dir <out>` flies it);
//! * `<name>_evaluation.toml` — the paper's evaluation manoeuvre within the
//!   vehicle's tilt limit, every enhancement on;
//! * `<name>_report.json` and `<name>_report.html` — the calibration, the
//!   hover, the map's accuracy, the linear model, the tuned autopilot's
//!   steps ([`crate::vehicle_report`]).
//!
//! Nothing is written when the file has a fault: the vehicle is resolved
//! (and refused with the file, field, line and column) before the map is
//! generated, and the files are written only at the end.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use fmi_export::fmi2::model_description::Identity;
use fmi_export::variant::{Variant, VARIANT_FILE_NAME};
use fmi_export::{documentation, FmuModel};
use quadrotor_plant::{Quadrotor, RotorAero};
use rotor_aero::loadmap::{LoadMap, LoadMapFile};
use vehicle::Vehicle;

use crate::closed_loop::{set_by_name, Value};
use crate::fmu_package::{write_fmu, FmuSpec};

/// `quadrotor-fmu vehicle`.
#[derive(clap::Subcommand, Debug)]
pub enum VehicleCommand {
    /// Build a vehicle file into its FMU, a tuned autopilot parameter set and a report.
    Build(BuildArgs),
}

/// `quadrotor-fmu vehicle build`.
#[derive(clap::Args, Debug, Clone)]
pub struct BuildArgs {
    /// The vehicle file (TOML; docs/VEHICLE.md, examples in examples/vehicles/).
    pub file: PathBuf,
    /// Where the packaged Quadrotor.fmu and Autopilot.fmu are (their binaries are reused).
    #[arg(long, default_value = crate::DEFAULT_FMU_DIR)]
    pub fmu_dir: PathBuf,
    /// Output directory [default: target/vehicles/NAME].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Also write NAMEAutopilot.fmu: Autopilot.fmu with the tuned gains as its defaults.
    #[arg(long)]
    pub autopilot_fmu: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// The reference density of a vehicle's load map [kg/m³] (ISA sea level,
/// as the default map's).
pub const REFERENCE_DENSITY: f64 = rotor_aero::REFERENCE_DENSITY;

/// A vehicle's plant: its map and the plant with its parameters.
pub struct VehiclePlant {
    /// The resolved vehicle.
    pub vehicle: Vehicle,
    /// The load map, as written into the FMU.
    pub map_file: LoadMapFile,
    /// Its lookup table.
    pub map: LoadMap,
    /// The plant with the vehicle's parameters (and its map loaded).
    pub plant: Quadrotor,
    /// The map's file name in the FMU's resources.
    pub map_name: String,
    /// The rotor speed at which four rotors of the map carry the weight at
    /// the reference density [rad/s]: the plant's hover, the rotor
    /// commands' start values ([`hover_command`]).
    pub omega_hover: f64,
}

/// The rotor speed at which four rotors of `map` carry `weight` \[N\] in
/// still air at the reference density: bisection on the map's static thrust
/// (which grows with Ω), to the last bit. Rounded to 0.01 rad/s when that
/// keeps the thrust within 1e-7 of the weight (the precision the paper's
/// vehicle's mass is written with: it hovers at 600 rad/s exactly).
pub fn hover_command(map: &LoadMap, weight: f64, omega_max: f64) -> f64 {
    let thrust = |w: f64| 4.0 * map.lookup(w, 0.0, 0.0, REFERENCE_DENSITY).0.thrust;
    let (mut lo, mut hi) = (0.0f64, omega_max);
    while hi - lo > 1e-12 * omega_max {
        let mid = 0.5 * (lo + hi);
        if thrust(mid) < weight {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let exact = 0.5 * (lo + hi);
    let rounded = (exact * 100.0).round() / 100.0;
    if (thrust(rounded) - weight).abs() <= 1e-7 * weight {
        rounded
    } else {
        exact
    }
}

/// Generate the vehicle's load map (`progress(done, total)` after each
/// row of constant rotor speed).
pub fn load_map(v: &Vehicle, progress: &(dyn Fn(usize, usize) + Sync)) -> Result<LoadMapFile, String> {
    rotor_aero::loadmap::generate(&v.rotor, &v.envelope, REFERENCE_DENSITY, progress)
}

/// The plant of `v` on the map `map_file`: the vehicle's values (among them
/// its rotor geometry: `layout`, `arm_length`, `rotor_height`,
/// `spin_mirrored`) set through the plant's variable table (its setters and
/// ranges), the quadratic
/// model's coefficients from the map's hover point (both rotor models then
/// agree exactly in hover, as the default plant's do).
pub fn plant_of(v: Vehicle, map_file: LoadMapFile) -> Result<VehiclePlant, String> {
    let map_name = format!("loadmap_{}.bin", v.name);
    let map = LoadMap::from_file(&map_file, &map_name)?;
    let aero = RotorAero::from_file(&map_file, &map_name)?;
    let mut plant = Quadrotor::with_aero(Arc::new(aero));
    let a = &v.airframe;
    let m = &v.motors;
    let omega_hover = hover_command(
        &map,
        v.airframe.mass * quadrotor_plant::STANDARD_GRAVITY,
        v.motors.max_speed,
    );
    let (hover, _) = map.lookup(omega_hover, 0.0, 0.0, REFERENCE_DENSITY);
    let w2 = omega_hover * omega_hover;
    let mut reals: Vec<(&str, f64)> = vec![
        ("mass", a.mass),
        ("Ixx", a.inertia[0]),
        ("Iyy", a.inertia[1]),
        ("Izz", a.inertia[2]),
        ("arm_length", a.arm_length),
        ("rotor_height", a.rotor_height),
        ("rotor_inertia", m.rotor_inertia),
        ("motor_time_constant", m.time_constant),
        ("omega_max", m.max_speed),
        ("drag_area_x", a.drag_area[0]),
        ("drag_area_y", a.drag_area[1]),
        ("drag_area_z", a.drag_area[2]),
        ("k_thrust", hover.thrust / w2),
        ("k_torque", hover.torque / w2),
        ("rotor_radius", v.rotor.geometry.radius),
    ];
    // the rotor commands start at the map's hover speed: the plant alone
    // hovers with its default inputs, as the default plant does at 600 rad/s
    for name in ["omega_cmd_1", "omega_cmd_2", "omega_cmd_3", "omega_cmd_4"] {
        reals.push((name, omega_hover));
    }
    if let Some(g) = &v.gear {
        reals.push(("gear_radius", g.radius));
        reals.push(("gear_depth", g.depth));
        if let Some(k) = g.stiffness {
            reals.push(("contact_stiffness", k));
        }
        if let Some(c) = g.damping {
            reals.push(("contact_damping", c));
        }
        if let Some(mu) = g.friction_coefficient {
            reals.push(("friction_coefficient", mu));
        }
    }
    // the rotor geometry (docs/ARCHITECTURE.md §1.3): layout and spins
    let mut others: Vec<(&str, Value)> = vec![
        ("layout", Value::Integer(a.layout.code())),
        ("spin_mirrored", Value::Boolean(a.spin.mirrored())),
    ];
    if let Some(p) = &v.powertrain {
        others.push(("powertrain", Value::Boolean(true)));
        reals.push(("motor_kt", p.kt));
        reals.push(("motor_resistance", p.resistance));
        reals.push(("motor_no_load_current", p.no_load_current));
        reals.push(("battery_cell_capacity", p.cell_capacity));
        let given = [
            ("battery_cell_r0", p.cell_r0),
            ("battery_cell_r1", p.cell_r1),
            ("battery_cell_c1", p.cell_c1),
            ("battery_cell_cutoff", p.cell_cutoff),
            ("battery_initial_soc", p.initial_soc),
        ];
        reals.extend(given.iter().filter_map(|&(n, x)| x.map(|x| (n, x))));
        let count = |n: u32| Value::Integer(i32::try_from(n).unwrap_or(i32::MAX));
        others.push(("battery_cells_series", count(p.cells_series)));
        if let Some(n) = p.cells_parallel {
            others.push(("battery_cells_parallel", count(n)));
        }
    }
    let values = reals.into_iter().map(|(n, x)| (n, Value::Real(x))).chain(others);
    for (name, x) in values {
        set_by_name(&mut plant, name, x).map_err(|e| format!("{}: {e}", v.file.display()))?;
    }
    set_string(&mut plant, "loadmap_file", &map_name)?;
    Quadrotor::interface()
        .table
        .check_values(&plant)
        .map_err(|e| format!("{}: the vehicle's plant: {e}", v.file.display()))?;
    Ok(VehiclePlant {
        vehicle: v,
        map_file,
        map,
        plant,
        map_name,
        omega_hover,
    })
}

/// Set a String variable through the table.
fn set_string<M: FmuModel>(m: &mut M, name: &str, value: &str) -> Result<(), String> {
    match M::interface().table.by_name(name).map(|v| &v.access) {
        Some(fmi_export::variables::Access::String { set: Some(set), .. }) => set(m, value),
        _ => Err(format!("{}: no settable String variable {name}", M::MODEL_IDENTIFIER)),
    }
}

/// The binary of `<fmu_dir>/<model>.fmu`, checked to be of this source tree
/// (its modelDescription's GUID is the model's): the variant's GUID is
/// computed by that binary's own code at fmi2Instantiate, so it must be the
/// code that computed it here.
pub fn packaged_binary<M: FmuModel>(fmu_dir: &Path) -> Result<Vec<u8>, String> {
    let path = crate::fmu_dir_with(fmu_dir, &[M::MODEL_IDENTIFIER])?.join(format!("{}.fmu", M::MODEL_IDENTIFIER));
    let archive = cosim::FmuArchive::open(&path).map_err(|e| e.to_string())?;
    if archive.model.guid != M::interface().guid {
        return Err(format!(
            "{} is not of this build (GUID {}, this build's {}): package the FMUs again (cargo xtask package)",
            path.display(),
            archive.model.guid,
            M::interface().guid
        ));
    }
    let so = archive.binary_path();
    std::fs::read(&so).map_err(|e| format!("{}: {e}", so.display()))
}

/// The archive of a model variant: the binary renamed to the variant's
/// identifier, the variant file and `resources` in the resources, the
/// description and documentation of the variant.
pub fn variant_spec<M: FmuModel>(
    variant: &Variant,
    model: &M,
    doc_html: &str,
    mut resources: Vec<(String, Vec<u8>)>,
) -> (FmuSpec, String) {
    let (guid, model_description) = variant.model_description(model);
    let identity = Identity {
        model_identifier: &variant.model_identifier,
        description: &variant.description,
    };
    let documentation = documentation::html_as(identity, &guid, doc_html, model);
    resources.insert(0, (VARIANT_FILE_NAME.to_owned(), variant.to_text().into_bytes()));
    (
        FmuSpec {
            id: variant.model_identifier.clone(),
            crate_name: "",
            model_description,
            documentation,
            resources,
        },
        guid,
    )
}

/// What `vehicle build` wrote.
#[derive(Debug, Clone)]
pub struct Built {
    /// The vehicle's FMU.
    pub fmu: PathBuf,
    /// Its GUID.
    pub guid: String,
    /// Every file written.
    pub files: Vec<PathBuf>,
}

/// `quadrotor-fmu vehicle build`.
pub fn build(args: &BuildArgs) -> Result<Built, String> {
    let v = Vehicle::load(&args.file).map_err(|e| e.to_string())?;
    let plant_binary = packaged_binary::<Quadrotor>(&args.fmu_dir)?;
    let autopilot_binary = if args.autopilot_fmu {
        Some(packaged_binary::<quadrotor_autopilot::Autopilot>(&args.fmu_dir)?)
    } else {
        None
    };
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("target/vehicles").join(&v.name));
    let started = std::time::Instant::now();
    let bar = (!args.quiet).then(|| {
        let b = indicatif::ProgressBar::new(0);
        if let Ok(style) =
            indicatif::ProgressStyle::with_template("load map {bar:40} {pos}/{len} rotor speeds ({elapsed})")
        {
            b.set_style(style);
        }
        b
    });
    let map_file = load_map(&v, &|done, total| {
        if let Some(b) = &bar {
            b.set_length(total as u64);
            b.set_position(done as u64);
        }
    })?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let map_seconds = started.elapsed().as_secs_f64();
    let vp = plant_of(v, map_file)?;
    let name = vp.vehicle.name.clone();
    let variant = Variant::of(&name, &vp.vehicle.description, &vp.plant, &Quadrotor::default());
    let map_bytes = rotor_aero::loadmap_binary::encode(&vp.map_file)?;
    let readme = format!(
        "Resources of {name}.fmu: {} is the vehicle's load map (rotor_model = 2, and the blade-element model of rotor_model = 3), generated from {} by `quadrotor-fmu vehicle build`; {VARIANT_FILE_NAME} gives the plant this vehicle's parameters as its start values.\n",
        vp.map_name,
        vp.vehicle.file.file_name().map_or_else(String::new, |f| f.to_string_lossy().into_owned()),
    );
    let (spec, guid) = variant_spec(
        &variant,
        &vp.plant,
        quadrotor_plant::interface::DOCUMENTATION_HTML,
        vec![
            ("README.txt".to_owned(), readme.into_bytes()),
            (vp.map_name.clone(), map_bytes),
        ],
    );
    let tuning = crate::autopilot_tuning::tune(&vp)?;
    let report = crate::vehicle_report::report(&vp, &tuning, map_seconds)?;
    // everything is computed: write
    crate::create_dir(&out)?;
    let mut files = Vec::new();
    let fmu = out.join(format!("{name}.fmu"));
    write_fmu(&fmu, &spec, &plant_binary)?;
    files.push(fmu.clone());
    for (file, text) in [
        (format!("{name}_autopilot.ssv"), tuning.ssv(&name)),
        (format!("{name}_autopilot.toml"), tuning.start_table()),
        (
            format!("{name}_hover.toml"),
            tuning.hover_scenario(&name, args.autopilot_fmu),
        ),
        (
            format!("{name}_evaluation.toml"),
            tuning.evaluation_scenario(&name, args.autopilot_fmu, tuning.max_tilt()?),
        ),
        (format!("{name}_report.json"), report.json.clone()),
        (format!("{name}_report.html"), report.html.clone()),
    ] {
        let p = out.join(file);
        std::fs::write(&p, text).map_err(|e| format!("{}: {e}", p.display()))?;
        files.push(p);
    }
    if let Some(binary) = autopilot_binary {
        let ap = tuning.autopilot()?;
        let ap_variant = Variant::of(
            &format!("{name}Autopilot"),
            &format!("The autopilot tuned for {name}: {}", vp.vehicle.description),
            &ap,
            &quadrotor_autopilot::Autopilot::default(),
        );
        let (ap_spec, _) = variant_spec(
            &ap_variant,
            &ap,
            quadrotor_autopilot::DOCUMENTATION_HTML,
            vec![(
                "README.txt".to_owned(),
                format!("Resources of {name}Autopilot.fmu: {VARIANT_FILE_NAME} gives the autopilot the gains tuned for {name} as its start values.\n").into_bytes(),
            )],
        );
        let p = out.join(format!("{name}Autopilot.fmu"));
        write_fmu(&p, &ap_spec, &binary)?;
        files.push(p);
    }
    Ok(Built { fmu, guid, files })
}

/// The command: build, and say what was written.
pub fn run(command: VehicleCommand) -> Result<(), String> {
    match command {
        VehicleCommand::Build(args) => {
            let started = std::time::Instant::now();
            let b = build(&args)?;
            for f in &b.files {
                println!("wrote {}", f.display());
            }
            println!(
                "{} (GUID {}) built in {:.1} s",
                b.fmu.display(),
                b.guid,
                started.elapsed().as_secs_f64()
            );
            Ok(())
        }
    }
}
