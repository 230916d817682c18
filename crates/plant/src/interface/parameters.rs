//! The plant's parameters, one row each (docs/ARCHITECTURE.md §5.2–5.3,
//! §9.1): name, value reference, type with unit and range, what the
//! parameter affects, where it lives in [`Parameters`], description. The
//! start value is the field's default ([`Parameters::default`]).
//!
//! Everything else follows from the rows: the variables of the table (and
//! so modelDescription.xml, the documentation and the GUID), the range
//! checks of fmi2SetReal, of fmi2ExitInitializationMode and of a restored
//! FMU state, the range checks of [`Parameters::validate`], every output's
//! initial dependencies (`signals`: which knowns reach which output), and
//! what QuadrotorLinear.fmu keeps ([`in_linear_model`]). What the rotor
//! loads read is decided by where a row's field lives: in
//! [`crate::RotorLoadInputs`], the memo's key, or elsewhere.
//!
//! **Ranges** \[unit of the parameter\]: wide enough for any multirotor
//! from a 1 g micro vehicle to a 10 t machine, narrow enough that no
//! product of parameters the model forms overflows (k_thrust·omega_max² ≤
//! 10⁸ N, thrust/mass ≤ 10¹¹ m/s²) and that the cost of a step is bounded
//! (max_step ≥ 1 µs). Lower bounds of quantities that must be strictly
//! positive are small positive numbers, since FMI 2.0 has no exclusive
//! bounds. The initial velocities and rates carry the envelope per axis
//! (`MAX_SPEED`, `MAX_RATE`); positions and angles are unbounded.

use fmi_export::variables::{row, Access, Causality, Dependencies, Initial, Variability, Variable};

use super::PlantVariables;
use crate::aero_data::LOADMAP_FILE;
use crate::geometry::Layout;
use crate::params::Parameters;
use crate::powertrain::BatteryParams;
use crate::quadrotor::{MAX_RATE, MAX_SPEED};
use crate::rotor_models::RotorModelKind;
use crate::surfaces::SurfaceModel;

/// What a known (a parameter or an input) reaches: the outputs whose
/// initial value it shapes (ModelStructure/InitialUnknowns, §5.3), and
/// whether QuadrotorLinear.fmu has it. A set of flags; declaring an effect
/// a known in fact does not have is the safe error (an importer only
/// re-evaluates more often), missing one is not: a test perturbs every
/// known and checks the declarations (`xtask/tests/generated_files.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Affects(u8);

impl Affects {
    /// No output at initialization (what acts only over time: inertia,
    /// gravity, the motor lag, the internal step).
    pub const NONE: Affects = Affects(0);
    /// Each rotor's thrust (`thrust_i`).
    pub const THRUST: Affects = Affects(1);
    /// Each rotor's shaft torque (`torque_i`).
    pub const TORQUE: Affects = Affects(2);
    /// The specific force (`acc_x/y/z`): the rotors' and fuselage's forces
    /// and the contact, over the mass (gravity is not sensed).
    pub const FORCE: Affects = Affects(4);
    /// The landing gear's normal force (`contact_force`).
    pub const CONTACT: Affects = Affects(8);
    /// Kept by QuadrotorLinear.fmu (docs/ARCHITECTURE.md §12.8: a trim in
    /// free air replaces the initial motion, a step is exact, and there are
    /// no surfaces and no gear).
    pub const LINEAR: Affects = Affects(16);
    /// The powertrain's outputs (motor currents and powers, the battery's
    /// voltage, current, state of charge and energy; docs/ARCHITECTURE.md
    /// §2.8). What reaches a rotor's shaft torque reaches them too, without
    /// this flag.
    pub const POWER: Affects = Affects(32);
    /// Every rotor load: thrust, torque and the specific force.
    pub const ROTOR: Affects = Affects(1 | 2 | 4);

    /// The union of `flags`.
    pub const fn all(flags: &[Affects]) -> Affects {
        let mut bits = 0;
        let mut i = 0;
        while i < flags.len() {
            bits |= flags[i].0;
            i += 1;
        }
        Affects(bits)
    }

    /// Does this set hold every flag of `other`?
    pub const fn contains(self, other: Affects) -> bool {
        self.0 & other.0 == other.0
    }
}

/// A parameter's type in the table, with what the type needs.
#[derive(Debug, Clone, Copy)]
pub enum Kind {
    /// A Real: its unit, its range \[min, max\] (none for an initial
    /// position or attitude), shown in rpm (a rotor speed), and how to read
    /// it from [`Parameters`].
    Real {
        /// Unit (a name of the table's units).
        unit: &'static str,
        /// Range \[min, max\] in the unit.
        range: Option<(f64, f64)>,
        /// A rotor speed, shown in rpm by tools that honour display units.
        rpm: bool,
        /// The value in `p`.
        get: fn(&Parameters) -> f64,
    },
    /// An Integer code of one of the model's enumerations (`rotor_model`,
    /// `surface_effects`, `layout`), with its range.
    Code {
        /// Smallest and largest code.
        range: (i32, i32),
    },
    /// A Boolean switch.
    Switch,
    /// A String naming a file of the FMU's resources (`loadmap_file`).
    File,
}

/// One parameter of the plant, declared once.
#[derive(Debug, Clone, Copy)]
pub struct Parameter {
    /// Name (the contract of docs/ARCHITECTURE.md §5).
    pub name: &'static str,
    /// Value reference (parameters from 200).
    pub vr: u32,
    /// Type, unit, range.
    pub kind: Kind,
    /// What it reaches at initialization and whether the linear model has it.
    pub affects: Affects,
    /// Human description, with unit and frame where they help.
    pub description: &'static str,
}

impl Parameter {
    /// Its row of the variable table, with `access` to its field: fixed,
    /// `initial="exact"`, the start from the model's default.
    fn variable<M>(&self, access: Access<M>) -> Variable<M> {
        let (name, vr, fixed, description) = (self.name, self.vr, Variability::Fixed, self.description);
        match (self.kind, access) {
            (
                Kind::Real { unit, range, rpm, .. },
                Access::Real {
                    get, set: Some(set), ..
                },
            ) => {
                let v = row::parameter(name, vr, fixed, unit, bounds(range), description, get, set);
                if rpm {
                    row::rpm(v)
                } else {
                    v
                }
            }
            (Kind::Code { range: (min, max) }, Access::Integer { get, set: Some(set) }) => {
                let range = (Some(f64::from(min)), Some(f64::from(max)));
                row::integer_parameter(name, vr, fixed, range, description, get, set)
            }
            (Kind::Switch, Access::Boolean { get, set: Some(set) }) => {
                row::boolean_parameter(name, vr, fixed, description, get, set)
            }
            (Kind::File, access @ Access::String { .. }) => Variable {
                name,
                vr,
                causality: Causality::Parameter,
                variability: fixed,
                initial: Some(Initial::Exact),
                unit: None,
                display_unit: None,
                min: None,
                max: None,
                description,
                access,
                initial_dependencies: Dependencies::NONE,
            },
            // the rows and their accessors come from one line of
            // `parameters!`, which gives each kind its access
            _ => unreachable!("parameter {name}: its accessor does not fit its kind"),
        }
    }
}

/// The type of the battery's cell counts in the table (`code` rows).
pub(crate) struct CellCount;

impl CellCount {
    /// A count of cells from the Integer parameter, or why not.
    pub(crate) fn from_code(code: i32) -> Result<u32, String> {
        u32::try_from(code).ok().filter(|&n| n >= 1).ok_or_else(|| {
            format!("a battery needs at least one cell in series and one string in parallel, not {code}")
        })
    }
}

impl BatteryParams {
    /// Are the counts within their rows' ranges (a restored state and
    /// [`Parameters::validate`] check them; fmi2SetInteger does too)?
    pub(crate) fn check_counts(&self) -> Result<(), String> {
        for (name, n) in [
            ("battery_cells_series", self.series),
            ("battery_cells_parallel", self.parallel),
        ] {
            let (min, max) = match parameter(name).map(|p| p.kind) {
                Some(Kind::Code { range }) => range,
                _ => unreachable!("{name} is a code row"),
            };
            if !(min as u32..=max as u32).contains(&n) {
                return Err(format!("parameter {name} = {n} is outside its range [{min}, {max}]"));
            }
        }
        Ok(())
    }
}

fn bounds(range: Option<(f64, f64)>) -> (Option<f64>, Option<f64>) {
    match range {
        Some((min, max)) => (Some(min), Some(max)),
        None => (None, None),
    }
}

/// The row data of one line of [`parameters!`].
macro_rules! parameter {
    (@row $name:ident $vr:literal $kind:expr, $($a:ident)|+, $desc:literal) => {
        Parameter {
            name: stringify!($name),
            vr: $vr,
            kind: $kind,
            affects: Affects::all(&[$(Affects::$a),+]),
            description: $desc,
        }
    };
    (real $name:ident $vr:literal $unit:literal, [$min:expr, $max:expr], $($a:ident)|+, ($($f:tt)+), $desc:literal) => {
        parameter!(@row $name $vr Kind::Real { unit: $unit, range: Some(($min, $max)), rpm: false, get: |p: &Parameters| p.$($f)+ }, $($a)|+, $desc)
    };
    (real $name:ident $vr:literal $unit:literal, unbounded, $($a:ident)|+, ($($f:tt)+), $desc:literal) => {
        parameter!(@row $name $vr Kind::Real { unit: $unit, range: None, rpm: false, get: |p: &Parameters| p.$($f)+ }, $($a)|+, $desc)
    };
    (speed $name:ident $vr:literal $unit:literal, [$min:expr, $max:expr], $($a:ident)|+, ($($f:tt)+), $desc:literal) => {
        parameter!(@row $name $vr Kind::Real { unit: $unit, range: Some(($min, $max)), rpm: true, get: |p: &Parameters| p.$($f)+ }, $($a)|+, $desc)
    };
    (code $name:ident $vr:literal $ty:ty, [$min:literal, $max:literal], $($a:ident)|+, ($($f:tt)+), $desc:literal) => {
        parameter!(@row $name $vr Kind::Code { range: ($min, $max) }, $($a)|+, $desc)
    };
    (switch $name:ident $vr:literal $($a:ident)|+, ($($f:tt)+), $desc:literal) => {
        parameter!(@row $name $vr Kind::Switch, $($a)|+, $desc)
    };
    (file $name:ident $vr:literal $policy:expr, $($a:ident)|+, ($($f:tt)+), $desc:literal) => {
        parameter!(@row $name $vr Kind::File, $($a)|+, $desc)
    };
}

/// The accessor of one line of [`parameters!`] for a model `M` presenting
/// the plant ([`PlantVariables`]): the field, through
/// [`crate::Quadrotor::parameters`] and [`crate::Quadrotor::parameters_mut`].
macro_rules! access {
    (real $unit:literal, $range:tt, $($a:ident)|+, ($($f:tt)+), $desc:literal) => {
        Access::Real {
            get: |m: &M| m.plant().parameters().$($f)+,
            set: Some(|m: &mut M, x| {
                m.plant_mut().parameters_mut().$($f)+ = x;
                Ok(())
            }),
            place: None,
        }
    };
    (speed $($row:tt)*) => {
        access!(real $($row)*)
    };
    (code $ty:ty, $range:tt, $($a:ident)|+, ($($f:tt)+), $desc:literal) => {
        Access::Integer {
            get: |m: &M| m.plant().parameters().$($f)+ as i32,
            set: Some(|m: &mut M, x| {
                m.plant_mut().parameters_mut().$($f)+ = <$ty>::from_code(x)?;
                Ok(())
            }),
        }
    };
    (switch $($a:ident)|+, ($($f:tt)+), $desc:literal) => {
        Access::Boolean {
            get: |m: &M| m.plant().parameters().$($f)+,
            set: Some(|m: &mut M, x| {
                m.plant_mut().parameters_mut().$($f)+ = x;
                Ok(())
            }),
        }
    };
    (file $policy:expr, $($a:ident)|+, ($($f:tt)+), $desc:literal) => {
        Access::String {
            get: |m: &M| m.plant().parameters().$($f)+.as_str(),
            set: Some(|m: &mut M, x| {
                $policy.check_value(x)?;
                m.plant_mut().parameters_mut().$($f)+ = x.to_owned();
                Ok(())
            }),
        }
    };
}

/// The table: one line per parameter, `kind name vr { … }`, in the order of
/// modelDescription.xml. The kinds: `real` and `speed` (a Real; unit,
/// `[min, max]` or `unbounded`), `code` (an Integer of an enumeration type
/// with `from_code`; its range), `switch` (a Boolean), `file` (a String and
/// its file policy); then what it affects ([`Affects`]), its field in
/// [`Parameters`], its description.
macro_rules! parameters {
    ($($kind:ident $name:ident $vr:literal { $($row:tt)* })*) => {
        /// Every parameter of the plant, in the table's order (declared once,
        /// docs/ARCHITECTURE.md §9.1).
        pub const PARAMETERS: &[Parameter] = &[$(parameter!($kind $name $vr $($row)*)),*];

        /// The accessor of each row of [`PARAMETERS`], in its order.
        fn accessors<M: PlantVariables>() -> Vec<Access<M>> {
            vec![$(access!($kind $($row)*)),*]
        }
    };
}

parameters! {
    // The vehicle (params::VehicleParams; defaults and their sources in params.rs).
    real mass 200 { "kg", [1e-3, 1e4], FORCE | LINEAR, (vehicle.mass), "Vehicle mass" }
    real Ixx 201 { "kg.m2", [1e-9, 1e4], LINEAR, (vehicle.inertia[0]), "Principal moment of inertia about body x" }
    real Iyy 202 { "kg.m2", [1e-9, 1e4], LINEAR, (vehicle.inertia[1]), "Principal moment of inertia about body y" }
    real Izz 203 { "kg.m2", [1e-9, 1e4], LINEAR, (vehicle.inertia[2]), "Principal moment of inertia about body z" }
    real arm_length 204 {
        "m", [1e-3, 10.0], ROTOR | LINEAR, (rotors.arm_length),
        "Distance from the centre of mass to each rotor axis"
    }
    // The rotor geometry (geometry::RotorGeometry, computed from these and
    // arm_length; docs/ARCHITECTURE.md §1.3).
    code layout 264 {
        Layout, [1, 2], ROTOR | LINEAR, (rotors.layout),
        "Rotor layout: 1 x (the paper's: rotor 1 front-right, 2 rear-right, 3 rear-left, 4 front-left), 2 + (rotor 1 front, 2 right, 3 rear, 4 left), each rotor arm_length from the centre of mass"
    }
    real rotor_height 265 {
        "m", [0.0, 10.0], ROTOR | LINEAR, (rotors.rotor_height),
        "Height of the rotor planes above the centre of mass (the hubs at z = -rotor_height in body axes)"
    }
    switch spin_mirrored 266 {
        ROTOR | LINEAR, (rotors.spin_mirrored),
        "Spin pattern: false the paper's (rotors 1 and 3 clockwise seen from above, 2 and 4 counter-clockwise), true mirrored (rotor 1 counter-clockwise)"
    }
    real rotor_inertia 205 {
        "kg.m2", [0.0, 1.0], LINEAR | POWER, (vehicle.rotor_inertia),
        "Spin inertia of one rotor with its motor bell"
    }
    real motor_time_constant 206 {
        "s", [0.0, 10.0], LINEAR | POWER, (vehicle.motor_time_constant),
        "First-order motor lag time constant (0 = ideal motor)"
    }
    speed omega_max 207 { "rad/s", [1.0, 1e4], ROTOR | LINEAR, (vehicle.omega_max), "Upper limit of rotor speed" }
    real rho 208 { "kg/m3", [1e-3, 10.0], ROTOR | LINEAR, (rotors.rho), "Air density" }
    real g 209 { "m/s2", [0.0, 100.0], LINEAR, (vehicle.g), "Gravitational acceleration (along +z NED)" }
    real drag_area_x 210 {
        "m2", [0.0, 100.0], FORCE | LINEAR, (vehicle.drag_area[0]), "Fuselage drag area CD*A along body x"
    }
    real drag_area_y 211 {
        "m2", [0.0, 100.0], FORCE | LINEAR, (vehicle.drag_area[1]), "Fuselage drag area CD*A along body y"
    }
    real drag_area_z 212 {
        "m2", [0.0, 100.0], FORCE | LINEAR, (vehicle.drag_area[2]), "Fuselage drag area CD*A along body z"
    }
    // The rotor loads (rotor_loads::RotorLoadInputs).
    code rotor_model 213 {
        RotorModelKind, [1, 3], ROTOR | LINEAR, (rotors.rotor_model),
        "Rotor load model: 1 quadratic (T = k_thrust*Omega^2, Q = k_torque*Omega^2), 2 load map (interpolated in loadmap_file, C1 cubic), 3 blade-element model solved at every evaluation (slow)"
    }
    // side force and pitching moment: the body's force, not a rotor's
    // thrust or torque
    switch six_component_loads 214 {
        FORCE | LINEAR, (rotors.six_component_loads),
        "Use all six rotor loads (true) or the paper's four: thrust, H-force, torque, rolling moment (false)"
    }
    real k_thrust 215 {
        "N.s2/rad2", [1e-12, 1.0], THRUST | FORCE | LINEAR, (rotors.k_thrust),
        "Quadratic thrust coefficient (rotor_model = 1)"
    }
    real k_torque 216 {
        "N.m.s2/rad2", [0.0, 1.0], TORQUE | LINEAR, (rotors.k_torque),
        "Quadratic torque coefficient (rotor_model = 1)"
    }
    file loadmap_file 217 {
        LOADMAP_FILE, ROTOR | LINEAR, (loadmap_file),
        "Load-map file, relative to the FMU's resources directory (rotor_model = 2 and 3): binary (loadmap_15x4.bin, the default) or JSON (loadmap_15x4.json, the same map)"
    }
    real max_step 218 {
        "s", [1e-6, 1.0], NONE, (max_step),
        "Largest internal RK4 step; each communication step is split into equal sub-steps"
    }
    // The surfaces near the rotors (docs/ARCHITECTURE.md §2.6, surfaces::Surroundings,
    // part of the rotor-load inputs). They scale each rotor's thrust; the
    // torque declares them too (the safe error), as it does the gear.
    code surface_effects 232 {
        SurfaceModel, [0, 2], ROTOR, (rotors.surroundings.model),
        "Ground and ceiling effect on each rotor's thrust: 0 off, 1 Cheeseman-Bennett (1955) single rotor, 2 Sanchez-Cuevas et al. (2017) multirotor (neighbouring rotors and body); the ceiling effect applies in 1 and 2 when ceiling_present"
    }
    real rotor_radius 233 {
        "m", [1e-3, 10.0], ROTOR, (rotors.surroundings.rotor_radius),
        "Rotor radius R of the surface models (0.1905 m: 15 in propeller)"
    }
    // the ground and the table carry the landing gear too
    real ground_altitude 234 {
        "m", [-1e4, 1e4], ROTOR | CONTACT, (rotors.surroundings.ground_altitude),
        "Altitude (-z NED) of the ground plane"
    }
    real table_altitude 235 {
        "m", [-1e4, 1e4], ROTOR | CONTACT, (rotors.surroundings.table_altitude),
        "Altitude (-z NED) of the table's top: a raised rectangle on the ground"
    }
    real table_x_min 236 {
        "m", [-1e6, 1e6], ROTOR | CONTACT, (rotors.surroundings.table_x[0]),
        "Table extent north, lower edge (no table when table_x_min >= table_x_max)"
    }
    real table_x_max 237 {
        "m", [-1e6, 1e6], ROTOR | CONTACT, (rotors.surroundings.table_x[1]), "Table extent north, upper edge"
    }
    real table_y_min 238 {
        "m", [-1e6, 1e6], ROTOR | CONTACT, (rotors.surroundings.table_y[0]),
        "Table extent east, lower edge (no table when table_y_min >= table_y_max)"
    }
    real table_y_max 239 {
        "m", [-1e6, 1e6], ROTOR | CONTACT, (rotors.surroundings.table_y[1]), "Table extent east, upper edge"
    }
    switch ceiling_present 240 {
        ROTOR, (rotors.surroundings.ceiling_present),
        "Is there a ceiling at ceiling_altitude (its effect applies when surface_effects > 0)?"
    }
    real ceiling_altitude 241 {
        "m", [-1e4, 1e4], ROTOR, (rotors.surroundings.ceiling_altitude), "Altitude (-z NED) of the ceiling"
    }
    real ground_effect_kb 242 {
        "1", [0.0, 100.0], ROTOR, (rotors.surroundings.body_coefficient),
        "Body coefficient K_b of the multirotor ground-effect model (surface_effects = 2)"
    }
    real ceiling_k1 243 {
        "1", [1e-3, 1e3], ROTOR, (rotors.surroundings.ceiling_k1),
        "K1 of the ceiling model T_ICE/T_OCE = 1/(1 - (R/(z + K2))^2/K1)"
    }
    real ceiling_k2 244 {
        "m", [0.0, 10.0], ROTOR, (rotors.surroundings.ceiling_k2), "K2 of the ceiling model (a length)"
    }
    // The landing gear (docs/ARCHITECTURE.md §2.7, contact::LandingGear).
    switch ground_contact 245 {
        TORQUE | FORCE | CONTACT, (gear.enabled),
        "Model the landing gear's contact with the ground plane and the table top (four feet, spring-damper and friction)"
    }
    real gear_radius 246 {
        "m", [0.0, 10.0], TORQUE | FORCE | CONTACT, (gear.radius),
        "Horizontal distance of each foot from the centre (feet under the arms)"
    }
    real gear_depth 247 {
        "m", [0.0, 10.0], TORQUE | FORCE | CONTACT, (gear.depth),
        "Depth of the feet below the centre of mass along z_body"
    }
    real contact_stiffness 248 {
        "N/m", [0.0, 1e8], TORQUE | FORCE | CONTACT, (gear.stiffness), "Normal stiffness of each foot"
    }
    real contact_damping 249 {
        "N.s/m", [0.0, 1e6], TORQUE | FORCE | CONTACT, (gear.damping),
        "Normal damping of each foot (the force is clipped at zero: no pull)"
    }
    real friction_coefficient 250 {
        "1", [0.0, 10.0], TORQUE | FORCE | CONTACT, (gear.friction), "Coulomb friction coefficient of the feet"
    }
    real friction_slip_speed 251 {
        "m/s", [1e-6, 10.0], TORQUE | FORCE | CONTACT, (gear.slip_speed),
        "Slip speed of the regularized Coulomb friction"
    }
    // The powertrain (docs/ARCHITECTURE.md §2.8, powertrain::PowertrainParams;
    // defaults and their sources in §2.8.5).
    switch powertrain 252 {
        POWER, (powertrain.enabled),
        "Model each rotor's brushless motor, its speed controller (PI on speed, duty cycle in [0, 1]) and the battery, the rotor speeds driven by the torque balance (true), or the first-order lag of motor_time_constant (false); with true, motor_time_constant is the speed controllers' closed-loop time constant"
    }
    real motor_kt 253 {
        "N.m/A", [1e-6, 10.0], POWER, (powertrain.motor.kt),
        "Motor torque constant Kt = back-EMF constant, 60/(2 pi Kv) for Kv in rpm/V (default: the T-Motor AT4130 KV300, Kv = 300 rpm/V)"
    }
    real motor_resistance 254 {
        "Ohm", [1e-6, 100.0], POWER, (powertrain.motor.resistance),
        "Motor winding resistance, with the speed controller's"
    }
    real motor_no_load_current 255 {
        "A", [0.0, 1000.0], POWER, (powertrain.motor.no_load_current),
        "Motor no-load current I0: the shaft loses Kt*I0 to friction and iron losses"
    }
    code battery_cells_series 256 {
        CellCount, [1, 100], POWER, (powertrain.battery.series), "Battery cells in series"
    }
    code battery_cells_parallel 257 {
        CellCount, [1, 1000], POWER, (powertrain.battery.parallel), "Battery strings of cells in parallel"
    }
    real battery_cell_capacity 258 {
        "A.s", [1e-3, 1e7], POWER, (powertrain.battery.cell_capacity),
        "Capacity of one cell (1 mAh = 3.6 A.s)"
    }
    real battery_cell_r0 259 {
        "Ohm", [0.0, 10.0], POWER, (powertrain.battery.cell_r0), "Series resistance of one cell"
    }
    real battery_cell_r1 260 {
        "Ohm", [0.0, 10.0], POWER, (powertrain.battery.cell_r1),
        "Resistance of one cell's RC pair (0: none)"
    }
    real battery_cell_c1 261 {
        "F", [1e-6, 1e9], POWER, (powertrain.battery.cell_c1), "Capacitance of one cell's RC pair"
    }
    real battery_cell_cutoff 262 {
        "V", [0.0, 5.0], POWER, (powertrain.battery.cell_cutoff),
        "Cut-off voltage per cell: the speed controllers draw no more power than holds the battery voltage at cells_series times this"
    }
    real battery_initial_soc 263 {
        "1", [0.0, 1.0], POWER, (powertrain.battery.initial_soc), "State of charge at initialization"
    }
    // The initial conditions (params::InitialConditions): the position
    // reaches the surfaces' thrust and the contact, the motion every load;
    // the linear model keeps the position and trims the rest.
    real x0 220 { "m", unbounded, THRUST | FORCE | CONTACT | LINEAR, (initial.position[0]), "Initial position north (NED)" }
    real y0 221 { "m", unbounded, THRUST | FORCE | CONTACT | LINEAR, (initial.position[1]), "Initial position east (NED)" }
    real z0 222 {
        "m", unbounded, THRUST | FORCE | CONTACT | LINEAR, (initial.position[2]),
        "Initial position down (NED; -altitude)"
    }
    real u0 223 {
        "m/s", [-MAX_SPEED, MAX_SPEED], ROTOR | CONTACT, (initial.velocity[0]), "Initial velocity along body x"
    }
    real v0 224 {
        "m/s", [-MAX_SPEED, MAX_SPEED], ROTOR | CONTACT, (initial.velocity[1]), "Initial velocity along body y"
    }
    real w0 225 {
        "m/s", [-MAX_SPEED, MAX_SPEED], ROTOR | CONTACT, (initial.velocity[2]), "Initial velocity along body z"
    }
    real phi0 226 { "rad", unbounded, ROTOR | CONTACT, (initial.euler[0]), "Initial roll angle" }
    real theta0 227 { "rad", unbounded, ROTOR | CONTACT, (initial.euler[1]), "Initial pitch angle" }
    real psi0 228 { "rad", unbounded, ROTOR | CONTACT, (initial.euler[2]), "Initial yaw angle" }
    real p0 229 { "rad/s", [-MAX_RATE, MAX_RATE], ROTOR | CONTACT, (initial.rates[0]), "Initial roll rate" }
    real q0 230 { "rad/s", [-MAX_RATE, MAX_RATE], ROTOR | CONTACT, (initial.rates[1]), "Initial pitch rate" }
    real r0 231 { "rad/s", [-MAX_RATE, MAX_RATE], ROTOR | CONTACT, (initial.rates[2]), "Initial yaw rate" }
}

/// The parameters' rows of the variable table, for any model that presents
/// the plant's fields.
pub(crate) fn parameter_variables<M: PlantVariables>() -> Vec<Variable<M>> {
    let access = accessors::<M>();
    debug_assert_eq!(access.len(), PARAMETERS.len());
    PARAMETERS.iter().zip(access).map(|(p, a)| p.variable(a)).collect()
}

/// The parameter named `name`, if the plant has one.
pub fn parameter(name: &str) -> Option<&'static Parameter> {
    PARAMETERS.iter().find(|p| p.name == name)
}

/// The names of the parameters that do not reach `what`.
pub(crate) fn parameters_not_reaching(what: Affects) -> impl Iterator<Item = &'static str> {
    PARAMETERS
        .iter()
        .filter(move |p| !p.affects.contains(what))
        .map(|p| p.name)
}

/// The names of the parameters that reach none of `whats`.
pub(crate) fn parameters_reaching_none(whats: &'static [Affects]) -> impl Iterator<Item = &'static str> {
    PARAMETERS
        .iter()
        .filter(move |p| whats.iter().all(|w| !p.affects.contains(*w)))
        .map(|p| p.name)
}
