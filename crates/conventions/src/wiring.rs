//! The variable names the models meet by (docs/ARCHITECTURE.md §5.1): the
//! plant's outputs the autopilot measures, the autopilot's rotor commands
//! the plant takes, the wind the plant takes. Each model declares its own
//! variables in its table; these lists are the one place a host, a bench or
//! a test spells the loop's wiring, and `crates/cli/tests/wiring.rs` checks
//! them against the tables (every name is an output of the one model and an
//! input of the other, and the two models share no other name).

/// The plant's outputs that are the autopilot's measurement inputs: NED
/// velocity \[m/s\], body rates \[rad/s\], Euler angles \[rad\], altitude \[m\].
pub const MEASUREMENTS: [&str; 10] = ["v_n", "v_e", "v_d", "p", "q", "r", "phi", "theta", "psi", "altitude"];

/// The autopilot's outputs that are the plant's rotor-speed commands
/// \[rad/s\], rotors 1 to 4 (docs/ARCHITECTURE.md §1.3).
pub const ROTOR_COMMANDS: [&str; 4] = ["omega_cmd_1", "omega_cmd_2", "omega_cmd_3", "omega_cmd_4"];

/// Wind.fmu's outputs that are the plant's wind inputs: where the air
/// moves to, NED \[m/s\].
pub const WIND: [&str; 3] = ["wind_n", "wind_e", "wind_d"];
