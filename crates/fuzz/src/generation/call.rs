//! The calls a case is made of, and their arguments: data, not behaviour
//! (the runner, [`crate::runner`], gives them to the FMU). Their `Debug`
//! text is what a trace and a finding print.

use cosim::VarType;

/// Which of the two instance slots a call goes to.
pub type Slot = u8;

/// The GUID passed to fmi2Instantiate.
#[derive(Debug, Clone, PartialEq)]
pub enum Guid {
    /// The model description's.
    Right,
    /// Another string.
    Wrong(String),
    /// NULL.
    Null,
}

/// The resource location passed to fmi2Instantiate.
#[derive(Debug, Clone, PartialEq)]
pub enum Uri {
    /// The extracted archive's `resources/`, as the master passes it.
    Valid,
    /// Any other text.
    Garbage(String),
    /// NULL.
    Null,
}

/// The callback struct passed to fmi2Instantiate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Callbacks {
    /// Logger, allocator, free.
    Full,
    /// No logger (NULL function pointer).
    NoLogger,
    /// A NULL struct pointer.
    Null,
}

/// A string argument.
#[derive(Debug, Clone, PartialEq)]
pub enum Text {
    /// These bytes (no NUL).
    Bytes(Vec<u8>),
    /// `n` times the byte `b`.
    Repeat(u8, usize),
    /// The absolute path of this file in the extracted resources (one of
    /// the hostile files planted there).
    Resource(&'static str),
    /// NULL.
    Null,
}

/// Which pointer of a get/set call is NULL, if any.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NullArg {
    /// None.
    No,
    /// The value-reference array.
    Vr,
    /// The value array.
    Value,
}

/// Values of a set call.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// fmi2SetReal.
    Real(Vec<f64>),
    /// fmi2SetInteger.
    Integer(Vec<i32>),
    /// fmi2SetBoolean (any int: fmi2Boolean is an int).
    Boolean(Vec<i32>),
    /// fmi2SetString.
    String(Vec<Text>),
}

/// `currentCommunicationPoint` of fmi2DoStep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepTime {
    /// The time the host believes the FMU is at.
    Current,
    /// This value.
    Value(f64),
}

/// A damage to a serialized FMU state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mutation {
    /// Flip bit `bit` of the byte at `pos` (mod length).
    BitFlip {
        /// Position (mod length).
        pos: u64,
        /// Bit 0-7.
        bit: u8,
    },
    /// Keep the first `keep` (mod length) bytes.
    Truncate {
        /// Bytes kept (mod length).
        keep: u64,
    },
    /// Overwrite 8 bytes at `pos` (mod length) with a NaN's bit pattern.
    NanWord {
        /// Position (mod length).
        pos: u64,
    },
    /// Append `n` bytes 0xA5.
    Append {
        /// Bytes appended.
        n: u16,
    },
}

/// What fmi2DeSerializeFMUstate reads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Source {
    /// The buffer in this slot (empty if none was serialized).
    Buffer(u8),
    /// `len` pseudo-random bytes from `seed`.
    Random {
        /// Length.
        len: u16,
        /// Seed of the bytes.
        seed: u64,
    },
    /// A NULL pointer with this size.
    Null(u16),
}

/// An optional Co-Simulation function.
#[derive(Debug, Clone, PartialEq)]
pub enum Optional {
    /// fmi2GetDirectionalDerivative with these unknown and known references.
    DirectionalDerivative(Vec<u32>, Vec<u32>),
    /// fmi2SetRealInputDerivatives with these references and orders.
    SetRealInputDerivatives(Vec<u32>, Vec<i32>),
    /// fmi2GetRealOutputDerivatives with these references and orders.
    GetRealOutputDerivatives(Vec<u32>, Vec<i32>),
    /// fmi2CancelStep.
    CancelStep,
    /// fmi2Get{,Real,Integer,Boolean,String}Status (0-4) of this kind.
    Status(u8, i32),
}

/// A Model Exchange function (refused by a Co-Simulation slave).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModelExchange {
    /// fmi2SetTime.
    SetTime(f64),
    /// fmi2EnterEventMode.
    EnterEventMode,
    /// fmi2NewDiscreteStates.
    NewDiscreteStates,
    /// fmi2EnterContinuousTimeMode.
    EnterContinuousTimeMode,
    /// fmi2CompletedIntegratorStep.
    CompletedIntegratorStep,
    /// fmi2SetContinuousStates with n values.
    SetContinuousStates(u8),
    /// fmi2GetDerivatives of n.
    GetDerivatives(u8),
    /// fmi2GetEventIndicators of n.
    GetEventIndicators(u8),
    /// fmi2GetContinuousStates of n.
    GetContinuousStates(u8),
    /// fmi2GetNominalsOfContinuousStates of n.
    GetNominals(u8),
}

/// One step of a case.
#[derive(Debug, Clone, PartialEq)]
#[allow(missing_docs)]
pub enum Call {
    /// fmi2Instantiate into the slot (an instance already there is freed
    /// first, with its FMU states).
    Instantiate {
        slot: Slot,
        name: Text,
        fmu_type: i32,
        guid: Guid,
        uri: Uri,
        callbacks: Callbacks,
        visible: i32,
        logging_on: i32,
    },
    /// fmi2FreeInstance (the FMU states taken from it are freed first).
    FreeInstance {
        slot: Slot,
    },
    SetDebugLogging {
        slot: Slot,
        on: i32,
        categories: Vec<Text>,
        null_array: bool,
    },
    SetupExperiment {
        slot: Slot,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInitializationMode {
        slot: Slot,
    },
    ExitInitializationMode {
        slot: Slot,
    },
    Terminate {
        slot: Slot,
    },
    Reset {
        slot: Slot,
    },
    /// `fmi2Get<kind>` of these references.
    Get {
        slot: Slot,
        kind: VarType,
        vrs: Vec<u32>,
        null: NullArg,
    },
    /// `fmi2Set<kind>`.
    Set {
        slot: Slot,
        vrs: Vec<u32>,
        values: Values,
        null: NullArg,
    },
    DoStep {
        slot: Slot,
        time: StepTime,
        h: f64,
        no_prior: i32,
    },
    /// fmi2GetFMUstate into a state slot (overwriting the state there, if
    /// any and taken from the same instance).
    GetFmuState {
        slot: Slot,
        state: u8,
        null: bool,
    },
    SetFmuState {
        slot: Slot,
        state: u8,
    },
    FreeFmuState {
        slot: Slot,
        state: u8,
    },
    /// fmi2SerializedFMUstateSize, then fmi2SerializeFMUstate into a buffer
    /// of size + `delta` bytes (clamped at 0).
    Serialize {
        slot: Slot,
        state: u8,
        buffer: u8,
        delta: i32,
    },
    /// Damage a buffer (no FMI call).
    Mutate {
        buffer: u8,
        mutation: Mutation,
    },
    DeSerialize {
        slot: Slot,
        source: Source,
        state: u8,
    },
    Optional {
        slot: Slot,
        call: Optional,
    },
    ModelExchange {
        slot: Slot,
        call: ModelExchange,
    },
}
