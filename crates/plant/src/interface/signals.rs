//! The plant's inputs and outputs, one row each (docs/ARCHITECTURE.md §5.2),
//! in the order of modelDescription.xml: each rotor's command, speed,
//! thrust and torque, the wind, then the rigid body's outputs.
//!
//! An input row says what it reaches ([`Reach`]); an output row what its
//! initial value depends on ([`Depends`]): exactly some knowns, or every
//! known that reaches a load (the rows of the parameters and the inputs
//! flagged with it), so that a new parameter's flags place it among the
//! dependencies of the right outputs without a list to edit.

use std::sync::LazyLock;

use fmi_export::variables::{row, Access, Dependencies, Variable};

use super::parameters::{parameters_not_reaching, parameters_reaching_none, Affects};
use super::PlantVariables;
use crate::quadrotor::MAX_SPEED;

/// Range of the wind components \[m/s\]: the model's speed envelope.
pub const WIND_RANGE: f64 = MAX_SPEED;

/// What an input reaches at initialization.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reach {
    /// A rotor's command (0-based): that rotor's thrust and torque and the
    /// specific force.
    Rotor(usize),
    /// The wind: every rotor's thrust and torque and the specific force.
    Rotors,
    /// A fault of a rotor (0-based): what its command reaches; not in the
    /// linear model.
    Fault(usize),
}

impl Reach {
    /// Does it reach `what` of rotor `rotor` (`None`: a load of the body)?
    fn reaches(self, what: Affects, rotor: Option<usize>) -> bool {
        let own = match (self, rotor) {
            (Reach::Rotor(i) | Reach::Fault(i), Some(k)) => i == k,
            _ => true,
        };
        own && (Affects::ROTOR.contains(what) || what == Affects::POWER)
    }
}

/// What an output's value after initialization depends on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Depends {
    /// Exactly these knowns.
    On(&'static [&'static str]),
    /// Every known that reaches rotor `i`'s thrust.
    Thrust(usize),
    /// Every known that reaches rotor `i`'s shaft torque.
    Torque(usize),
    /// Every known that reaches the specific force.
    Force,
    /// Every known that reaches the landing gear's contact.
    Contact,
    /// Every known that reaches a rotor's shaft torque or the powertrain
    /// (its outputs; not in the linear model).
    Power,
}

/// An input or an output of the plant.
#[derive(Debug, Clone, Copy)]
pub enum Flow {
    /// An input: its range (if any) and what it reaches.
    Input(Option<(f64, f64)>, Reach),
    /// An output and what it depends on.
    Output(Depends),
}

/// One input or output of the plant, declared once.
#[derive(Debug, Clone, Copy)]
pub struct Signal {
    /// Name (the contract of docs/ARCHITECTURE.md §5).
    pub name: &'static str,
    /// Value reference (inputs from 1, outputs from 100).
    pub vr: u32,
    /// Unit.
    pub unit: &'static str,
    /// A rotor speed, shown in rpm by tools that honour display units.
    pub rpm: bool,
    /// Input or output, with its range or dependencies.
    pub flow: Flow,
    /// Human description, with unit and frame.
    pub description: &'static str,
}

impl Signal {
    /// Kept by QuadrotorLinear.fmu: every signal but what depends on the
    /// landing gear's contact (the linear model is a trim in free air).
    pub fn in_linear_model(&self) -> bool {
        !matches!(
            self.flow,
            Flow::Output(Depends::Contact | Depends::Power) | Flow::Input(_, Reach::Fault(_))
        )
    }

    /// Its row of the variable table, with `access` to its field.
    fn variable<M>(&self, access: Access<M>) -> Variable<M> {
        let v = match (self.flow, access) {
            (Flow::Input(range, _), access @ Access::Real { place: Some(_), .. }) => Variable {
                min: range.map(|r| r.0),
                max: range.map(|r| r.1),
                ..row::input_field(self.name, self.vr, self.unit, self.description, access)
            },
            (Flow::Output(depends), Access::Real { get, set: None, .. }) => row::output(
                self.name,
                self.vr,
                self.unit,
                self.description,
                get,
                dependencies(depends),
            ),
            // the rows and their accessors come from one line of
            // `signals!`, which gives each flow its access
            _ => unreachable!("signal {}: its accessor does not fit its flow", self.name),
        };
        if self.rpm {
            row::rpm(v)
        } else {
            v
        }
    }
}

/// The row data of one line of [`signals!`].
macro_rules! signal {
    (@row $name:ident $vr:literal $unit:literal, $rpm:expr, $flow:expr, $desc:literal) => {
        Signal {
            name: stringify!($name),
            vr: $vr,
            unit: $unit,
            rpm: $rpm,
            flow: $flow,
            description: $desc,
        }
    };
    (input $name:ident $vr:literal $unit:literal rpm, $reach:expr, ($($f:tt)+), $desc:literal) => {
        signal!(@row $name $vr $unit, true, Flow::Input(None, $reach), $desc)
    };
    (input $name:ident $vr:literal $unit:literal, [$min:expr, $max:expr], $reach:expr, ($($f:tt)+), $desc:literal) => {
        signal!(@row $name $vr $unit, false, Flow::Input(Some(($min, $max)), $reach), $desc)
    };
    (output $name:ident $vr:literal $unit:literal rpm, $depends:expr, |$q:ident| $get:expr, $desc:literal) => {
        signal!(@row $name $vr $unit, true, Flow::Output($depends), $desc)
    };
    (output $name:ident $vr:literal $unit:literal, $depends:expr, |$q:ident| $get:expr, $desc:literal) => {
        signal!(@row $name $vr $unit, false, Flow::Output($depends), $desc)
    };
}

/// The accessor of one line of [`signals!`] for a model `M` presenting the
/// plant: an input's field in [`crate::Inputs`], an output's value read
/// from the plant `q`.
macro_rules! access {
    (input $unit:literal $(rpm)?, $($rest:tt)*) => {
        access!(@input $($rest)*)
    };
    (@input [$min:expr, $max:expr], $reach:expr, ($($f:tt)+), $desc:literal) => {
        access!(@input $reach, ($($f)+), $desc)
    };
    (@input $reach:expr, ($($f:tt)+), $desc:literal) => {
        fmi_export::real_field!(
            |m: &M| m.plant().inputs().$($f)+,
            |m: &mut M| m.plant_mut().inputs_mut().$($f)+
        )
    };
    (output $unit:literal $(rpm)?, $depends:expr, |$q:ident| $get:expr, $desc:literal) => {
        Access::Real {
            get: |m: &M| {
                let $q = m.plant();
                $get
            },
            set: None,
            place: None,
        }
    };
}

/// The table: one line per signal, `input|output name vr { … }`, in the
/// order of modelDescription.xml: unit (`rpm` for a rotor speed), an
/// input's range (if any), what it reaches and its field in
/// [`crate::Inputs`]; an output's dependencies and its value read from the
/// plant; the description.
macro_rules! signals {
    ($($flow:ident $name:ident $vr:literal { $($row:tt)* })*) => {
        /// Every input and output of the plant, in the table's order.
        pub const SIGNALS: &[Signal] = &[$(signal!($flow $name $vr $($row)*)),*];

        /// The accessor of each row of [`SIGNALS`], in its order.
        fn accessors<M: PlantVariables>() -> Vec<Access<M>> {
            vec![$(access!($flow $($row)*)),*]
        }
    };
}

signals! {
    // Each rotor: command, speed, thrust, torque.
    input omega_cmd_1 1 {
        "rad/s" rpm, Reach::Rotor(0), (omega_cmd[0]), "Commanded speed of rotor 1 (clamped to [0, omega_max])"
    }
    output omega_1 116 {
        "rad/s" rpm, Depends::On(&["omega_cmd_1", "omega_max"]), |q| q.state().omega[0],
        "Speed of rotor 1 (first-order motor lag)"
    }
    output thrust_1 120 { "N", Depends::Thrust(0), |q| q.last_outputs().thrust[0], "Thrust of rotor 1 along -z_body" }
    output torque_1 124 {
        "N.m", Depends::Torque(0), |q| q.last_outputs().torque[0],
        "Shaft torque of rotor 1 (its reaction yaws the body)"
    }
    input omega_cmd_2 2 {
        "rad/s" rpm, Reach::Rotor(1), (omega_cmd[1]), "Commanded speed of rotor 2 (clamped to [0, omega_max])"
    }
    output omega_2 117 {
        "rad/s" rpm, Depends::On(&["omega_cmd_2", "omega_max"]), |q| q.state().omega[1],
        "Speed of rotor 2 (first-order motor lag)"
    }
    output thrust_2 121 { "N", Depends::Thrust(1), |q| q.last_outputs().thrust[1], "Thrust of rotor 2 along -z_body" }
    output torque_2 125 {
        "N.m", Depends::Torque(1), |q| q.last_outputs().torque[1],
        "Shaft torque of rotor 2 (its reaction yaws the body)"
    }
    input omega_cmd_3 3 {
        "rad/s" rpm, Reach::Rotor(2), (omega_cmd[2]), "Commanded speed of rotor 3 (clamped to [0, omega_max])"
    }
    output omega_3 118 {
        "rad/s" rpm, Depends::On(&["omega_cmd_3", "omega_max"]), |q| q.state().omega[2],
        "Speed of rotor 3 (first-order motor lag)"
    }
    output thrust_3 122 { "N", Depends::Thrust(2), |q| q.last_outputs().thrust[2], "Thrust of rotor 3 along -z_body" }
    output torque_3 126 {
        "N.m", Depends::Torque(2), |q| q.last_outputs().torque[2],
        "Shaft torque of rotor 3 (its reaction yaws the body)"
    }
    input omega_cmd_4 4 {
        "rad/s" rpm, Reach::Rotor(3), (omega_cmd[3]), "Commanded speed of rotor 4 (clamped to [0, omega_max])"
    }
    output omega_4 119 {
        "rad/s" rpm, Depends::On(&["omega_cmd_4", "omega_max"]), |q| q.state().omega[3],
        "Speed of rotor 4 (first-order motor lag)"
    }
    output thrust_4 123 { "N", Depends::Thrust(3), |q| q.last_outputs().thrust[3], "Thrust of rotor 4 along -z_body" }
    output torque_4 127 {
        "N.m", Depends::Torque(3), |q| q.last_outputs().torque[3],
        "Shaft torque of rotor 4 (its reaction yaws the body)"
    }
    // The wind.
    input wind_n 5 {
        "m/s", [-WIND_RANGE, WIND_RANGE], Reach::Rotors, (wind_ned[0]),
        "Wind velocity, north component (NED: where the air moves to)"
    }
    input wind_e 6 {
        "m/s", [-WIND_RANGE, WIND_RANGE], Reach::Rotors, (wind_ned[1]), "Wind velocity, east component (NED)"
    }
    input wind_d 7 {
        "m/s", [-WIND_RANGE, WIND_RANGE], Reach::Rotors, (wind_ned[2]), "Wind velocity, down component (NED)"
    }
    // The rigid body.
    output x 100 { "m", Depends::On(&["x0"]), |q| q.state().body.position.x, "Position north (NED)" }
    output y 101 { "m", Depends::On(&["y0"]), |q| q.state().body.position.y, "Position east (NED)" }
    output z 102 { "m", Depends::On(&["z0"]), |q| q.state().body.position.z, "Position down (NED)" }
    output altitude 103 { "m", Depends::On(&["z0"]), |q| -q.state().body.position.z, "Altitude h = -z" }
    output u 104 {
        "m/s", Depends::On(&["u0"]), |q| q.state().body.velocity.x, "Velocity along body x (FRD, relative to NED)"
    }
    output v 105 { "m/s", Depends::On(&["v0"]), |q| q.state().body.velocity.y, "Velocity along body y (FRD)" }
    output w 106 { "m/s", Depends::On(&["w0"]), |q| q.state().body.velocity.z, "Velocity along body z (FRD)" }
    output p 107 { "rad/s", Depends::On(&["p0"]), |q| q.state().body.rates.x, "Roll rate (body x)" }
    output q 108 { "rad/s", Depends::On(&["q0"]), |q| q.state().body.rates.y, "Pitch rate (body y)" }
    output r 109 { "rad/s", Depends::On(&["r0"]), |q| q.state().body.rates.z, "Yaw rate (body z)" }
    output phi 110 { "rad", Depends::On(EULER), |q| q.last_outputs().euler[0], "Roll angle (ZYX Euler)" }
    output theta 111 { "rad", Depends::On(EULER), |q| q.last_outputs().euler[1], "Pitch angle (ZYX Euler)" }
    output psi 112 {
        "rad", Depends::On(EULER), |q| q.last_outputs().euler[2], "Yaw angle, azimuth (ZYX Euler), in (-pi, pi]"
    }
    output v_n 113 { "m/s", Depends::On(VELOCITY_NED), |q| q.last_outputs().velocity_ned[0], "Velocity north (NED)" }
    output v_e 114 { "m/s", Depends::On(VELOCITY_NED), |q| q.last_outputs().velocity_ned[1], "Velocity east (NED)" }
    output v_d 115 { "m/s", Depends::On(VELOCITY_NED), |q| q.last_outputs().velocity_ned[2], "Velocity down (NED)" }
    output acc_x 128 {
        "m/s2", Depends::Force, |q| q.last_outputs().specific_force[0],
        "Specific force along body x (accelerometer)"
    }
    output acc_y 129 {
        "m/s2", Depends::Force, |q| q.last_outputs().specific_force[1],
        "Specific force along body y (accelerometer)"
    }
    output acc_z 130 {
        "m/s2", Depends::Force, |q| q.last_outputs().specific_force[2],
        "Specific force along body z (accelerometer; -g in hover)"
    }
    output inclination 131 {
        "rad", Depends::On(EULER), |q| q.last_outputs().inclination,
        "Inclination gamma of body z from the vertical: cos(gamma) = cos(phi) cos(theta)"
    }
    output contact_force 132 {
        "N", Depends::Contact, |q| q.last_outputs().contact_force,
        "Total normal force of the ground on the landing gear (0 in the air or with ground_contact off)"
    }
    // The rotors' faults (docs/ARCHITECTURE.md §2.8.4), with or without the powertrain.
    input kt_factor_1 8 {
        "1", [0.0, 1.0], Reach::Fault(0), (faults.kt_factor[0]),
        "Torque-constant factor of motor 1: 1 healthy, down to 0 (a fault: with the powertrain it scales Kt and the back-EMF, with the lag model the speed limit by its square root)"
    }
    input kt_factor_2 9 {
        "1", [0.0, 1.0], Reach::Fault(1), (faults.kt_factor[1]),
        "Torque-constant factor of motor 2: 1 healthy, down to 0 (a fault: with the powertrain it scales Kt and the back-EMF, with the lag model the speed limit by its square root)"
    }
    input kt_factor_3 10 {
        "1", [0.0, 1.0], Reach::Fault(2), (faults.kt_factor[2]),
        "Torque-constant factor of motor 3: 1 healthy, down to 0 (a fault: with the powertrain it scales Kt and the back-EMF, with the lag model the speed limit by its square root)"
    }
    input kt_factor_4 11 {
        "1", [0.0, 1.0], Reach::Fault(3), (faults.kt_factor[3]),
        "Torque-constant factor of motor 4: 1 healthy, down to 0 (a fault: with the powertrain it scales Kt and the back-EMF, with the lag model the speed limit by its square root)"
    }
    input motor_stop_1 12 {
        "1", [0.0, 1.0], Reach::Fault(0), (faults.motor_stop[0]),
        "Motor 1 stopped when >= 0.5 (a fault: its speed controller gives no voltage, the rotor spins down)"
    }
    input motor_stop_2 13 {
        "1", [0.0, 1.0], Reach::Fault(1), (faults.motor_stop[1]),
        "Motor 2 stopped when >= 0.5 (a fault: its speed controller gives no voltage, the rotor spins down)"
    }
    input motor_stop_3 14 {
        "1", [0.0, 1.0], Reach::Fault(2), (faults.motor_stop[2]),
        "Motor 3 stopped when >= 0.5 (a fault: its speed controller gives no voltage, the rotor spins down)"
    }
    input motor_stop_4 15 {
        "1", [0.0, 1.0], Reach::Fault(3), (faults.motor_stop[3]),
        "Motor 4 stopped when >= 0.5 (a fault: its speed controller gives no voltage, the rotor spins down)"
    }
    input prop_off_1 16 {
        "1", [0.0, 1.0], Reach::Fault(0), (faults.prop_off[0]),
        "Propeller of rotor 1 off when >= 0.5 (a fault: no thrust, torque or other rotor load)"
    }
    input prop_off_2 17 {
        "1", [0.0, 1.0], Reach::Fault(1), (faults.prop_off[1]),
        "Propeller of rotor 2 off when >= 0.5 (a fault: no thrust, torque or other rotor load)"
    }
    input prop_off_3 18 {
        "1", [0.0, 1.0], Reach::Fault(2), (faults.prop_off[2]),
        "Propeller of rotor 3 off when >= 0.5 (a fault: no thrust, torque or other rotor load)"
    }
    input prop_off_4 19 {
        "1", [0.0, 1.0], Reach::Fault(3), (faults.prop_off[3]),
        "Propeller of rotor 4 off when >= 0.5 (a fault: no thrust, torque or other rotor load)"
    }
    // The powertrain (docs/ARCHITECTURE.md §2.8).
    output motor_current_1 133 {
        "A", Depends::Power, |q| q.last_outputs().motor_current[0],
        "Current of motor 1 (powertrain = true; 0 otherwise)"
    }
    output motor_current_2 134 {
        "A", Depends::Power, |q| q.last_outputs().motor_current[1],
        "Current of motor 2 (powertrain = true; 0 otherwise)"
    }
    output motor_current_3 135 {
        "A", Depends::Power, |q| q.last_outputs().motor_current[2],
        "Current of motor 3 (powertrain = true; 0 otherwise)"
    }
    output motor_current_4 136 {
        "A", Depends::Power, |q| q.last_outputs().motor_current[3],
        "Current of motor 4 (powertrain = true; 0 otherwise)"
    }
    output motor_power_1 137 {
        "W", Depends::Power, |q| q.last_outputs().motor_power[0],
        "Electrical power of motor 1, voltage times current (powertrain = true; 0 otherwise)"
    }
    output motor_power_2 138 {
        "W", Depends::Power, |q| q.last_outputs().motor_power[1],
        "Electrical power of motor 2, voltage times current (powertrain = true; 0 otherwise)"
    }
    output motor_power_3 139 {
        "W", Depends::Power, |q| q.last_outputs().motor_power[2],
        "Electrical power of motor 3, voltage times current (powertrain = true; 0 otherwise)"
    }
    output motor_power_4 140 {
        "W", Depends::Power, |q| q.last_outputs().motor_power[3],
        "Electrical power of motor 4, voltage times current (powertrain = true; 0 otherwise)"
    }
    output battery_voltage 141 {
        "V", Depends::Power, |q| q.last_outputs().battery_voltage,
        "Battery terminal voltage (powertrain = true; 0 otherwise)"
    }
    output battery_current 142 {
        "A", Depends::Power, |q| q.last_outputs().battery_current,
        "Battery discharge current (powertrain = true; 0 otherwise)"
    }
    output battery_soc 143 {
        "1", Depends::Power, |q| q.last_outputs().battery_soc,
        "Battery state of charge, 0 to 1 (powertrain = true; 0 otherwise)"
    }
    output energy_used 144 {
        "J", Depends::Power, |q| q.last_outputs().energy_used,
        "Energy drawn from the battery since initialization (powertrain = true; 0 otherwise)"
    }
}

/// The initial attitude: what the Euler angles and the inclination start from.
const EULER: &[&str] = &["phi0", "theta0", "psi0"];
/// What the NED velocity starts from: the body velocity and the attitude.
const VELOCITY_NED: &[&str] = &["u0", "v0", "w0", "phi0", "theta0", "psi0"];

/// The knowns (inputs and parameters) that do not reach `what` of rotor
/// `rotor` (`None`: a load of the body): the exceptions of an output that
/// depends on every known that does.
fn not_reaching(what: Affects, rotor: Option<usize>) -> Vec<&'static str> {
    let inputs = SIGNALS.iter().filter_map(move |s| match s.flow {
        Flow::Input(_, reach) if !reach.reaches(what, rotor) => Some(s.name),
        _ => None,
    });
    inputs.chain(parameters_not_reaching(what)).collect()
}

/// The exception lists of the outputs that depend on every known reaching
/// a load, derived once from the rows' flags.
struct Exceptions {
    thrust: [Vec<&'static str>; 4],
    torque: [Vec<&'static str>; 4],
    force: Vec<&'static str>,
    contact: Vec<&'static str>,
    power: Vec<&'static str>,
}

static EXCEPTIONS: LazyLock<Exceptions> = LazyLock::new(|| Exceptions {
    thrust: std::array::from_fn(|i| not_reaching(Affects::THRUST, Some(i))),
    torque: std::array::from_fn(|i| not_reaching(Affects::TORQUE, Some(i))),
    force: not_reaching(Affects::FORCE, None),
    contact: not_reaching(Affects::CONTACT, None),
    power: {
        // every input reaches a rotor's torque or the powertrain
        let inputs = SIGNALS.iter().filter_map(|s| match s.flow {
            Flow::Input(_, reach) if !reach.reaches(Affects::POWER, None) => Some(s.name),
            _ => None,
        });
        inputs
            .chain(parameters_reaching_none(&[Affects::TORQUE, Affects::POWER]))
            .collect()
    },
});

/// The table's form of `depends`.
fn dependencies(depends: Depends) -> Dependencies {
    let e: &'static Exceptions = &EXCEPTIONS;
    match depends {
        Depends::On(names) => Dependencies::On(names),
        Depends::Thrust(i) => Dependencies::AllKnownsExcept(&e.thrust[i]),
        Depends::Torque(i) => Dependencies::AllKnownsExcept(&e.torque[i]),
        Depends::Force => Dependencies::AllKnownsExcept(&e.force),
        Depends::Contact => Dependencies::AllKnownsExcept(&e.contact),
        Depends::Power => Dependencies::AllKnownsExcept(&e.power),
    }
}

/// The inputs' and outputs' rows of the variable table, for any model that
/// presents the plant's fields.
pub(crate) fn signal_variables<M: PlantVariables>() -> Vec<Variable<M>> {
    let access = accessors::<M>();
    debug_assert_eq!(access.len(), SIGNALS.len());
    SIGNALS.iter().zip(access).map(|(s, a)| s.variable(a)).collect()
}

/// The signal named `name`, if the plant has one.
pub fn signal(name: &str) -> Option<&'static Signal> {
    SIGNALS.iter().find(|s| s.name == name)
}
