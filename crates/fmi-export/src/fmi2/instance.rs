//! One FMU instance: the model, its state machine, time, logger and the
//! bookkeeping the standard asks for. Everything here is safe Rust working on
//! slices; [`crate::fmi2::ffi`] turns the C arguments into these calls.

use std::ffi::CString;
use std::path::PathBuf;

use crate::fmi2::state_machine::MachineState;
use crate::fmi2::types::fmi2Status;
use crate::fmu_state;
use crate::logging::{Category, Logger};
use crate::model::FmuModel;
use crate::variables::{Access, RealRow, SetPhase, Variable, VariableTable};

/// A failed call: the message names the fault; the function name is added by
/// the caller.
pub type CallResult = Result<fmi2Status, String>;

/// An FMU instance of model `M`.
pub struct Instance<M: FmuModel> {
    magic: u64,
    /// The instance name given to fmi2Instantiate.
    pub name: String,
    /// The importer's logger.
    pub logger: Logger,
    logging_on_at_instantiation: bool,
    /// Where the state machine stands.
    pub state: MachineState,
    /// The model.
    pub model: M,
    pristine: M,
    /// The FMU's current communication time \[s\].
    pub time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    initial_state_stale: bool,
    string_cache: Vec<CString>,
    /// The unpacked resources directory.
    pub resources: Option<PathBuf>,
    /// The GUID this instance was instantiated with: the model's, or its
    /// variant's (`crate::variant`). FMU states carry it.
    guid: String,
}

/// A saved FMU state (fmi2GetFMUstate).
#[derive(Clone)]
pub struct Snapshot<M: FmuModel> {
    magic: u64,
    state: MachineState,
    time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    initial_state_stale: bool,
    model: M,
}

/// How many values one fmi2Set* call sets without a heap allocation (the
/// autopilot's 16 inputs fit).
pub const SET_INLINE: usize = 24;

/// The CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320) of `bytes`,
/// bitwise: evaluated at compile time for [`magic_of`], so the pointer check
/// at every call costs one comparison.
const fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = !0u32;
    let mut i = 0;
    while i < bytes.len() {
        crc ^= bytes[i] as u32;
        let mut bit = 0;
        while bit < 8 {
            crc = if crc & 1 == 1 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
            bit += 1;
        }
        i += 1;
    }
    !crc
}

/// A per-model tag so that a pointer of another kind is recognised (best
/// effort: the CRC-32 of the model identifier in the high word, the kind of
/// object in the low word: 1 an instance, 2 a saved state).
const fn magic_of(model_identifier: &str, salt: u64) -> u64 {
    ((crc32(model_identifier.as_bytes()) as u64) << 32) | (0x5146_0000 | salt)
}

impl<M: FmuModel> Instance<M> {
    /// This model's instance tag.
    const MAGIC: u64 = magic_of(M::MODEL_IDENTIFIER, 1);
}

impl<M: FmuModel> Snapshot<M> {
    /// This model's saved-state tag.
    const MAGIC: u64 = magic_of(M::MODEL_IDENTIFIER, 2);
}

impl<M: FmuModel> Instance<M> {
    /// A freshly instantiated instance around `model`.
    pub fn new(name: &str, logger: Logger, logging_on: bool, model: M, resources: Option<PathBuf>) -> Self {
        Self::with_guid(name, logger, logging_on, model, resources, M::interface().guid.clone())
    }

    /// [`Instance::new`] of a model variant, whose GUID is `guid`.
    pub fn with_guid(
        name: &str,
        logger: Logger,
        logging_on: bool,
        model: M,
        resources: Option<PathBuf>,
        guid: String,
    ) -> Self {
        Instance {
            magic: Self::MAGIC,
            name: name.to_owned(),
            logger,
            logging_on_at_instantiation: logging_on,
            state: MachineState::Instantiated,
            pristine: model.clone(),
            model,
            time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            initial_state_stale: true,
            string_cache: Vec::new(),
            resources,
            guid,
        }
    }

    /// Is this what we handed out (not freed memory or a foreign pointer)?
    pub fn is_valid(&self) -> bool {
        self.magic == Self::MAGIC
    }

    /// Mark the memory as no longer an instance (just before it is freed).
    pub fn invalidate(&mut self) {
        self.magic = 0;
    }

    /// Log an error naming `function`.
    pub fn log_error(&self, function: &str, message: &str) {
        self.logger.log(Category::Error, &format!("{function}: {message}"));
    }

    /// Log an event.
    pub fn log_event(&self, message: &str) {
        self.logger.log(Category::Events, message);
    }

    fn variable(&self, vr: u32) -> Result<&'static Variable<M>, String> {
        row_of(&M::interface().table, vr)
    }

    /// Bring the initial state up to date with the parameters set so far
    /// (outputs read during initialization reflect them).
    fn refresh_initial_state(&mut self) -> Result<(), String> {
        if self.initial_state_stale
            && matches!(
                self.state,
                MachineState::Instantiated | MachineState::InitializationMode
            )
        {
            self.model.exit_initialization(self.time, &mut self.logger)?;
            self.initial_state_stale = false;
        }
        Ok(())
    }

    // ----- setup and initialization --------------------------------------

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> CallResult {
        if !start_time.is_finite() {
            return Err(format!("startTime = {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if !stop.is_finite() || stop < start_time {
                return Err(format!(
                    "stopTime = {stop} is not a finite time at or after startTime = {start_time}"
                ));
            }
        }
        self.time = start_time;
        self.last_successful_time = start_time;
        self.stop_time = stop_time;
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization(&mut self) -> CallResult {
        self.initial_state_stale = true;
        self.state = MachineState::InitializationMode;
        self.refresh_initial_state()?;
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2ExitInitializationMode. The model was initialized when
    /// initialization mode was entered; it is initialized again only if a
    /// value was set since (a model is never initialized twice from the same
    /// values: a seeded generator, say, is seeded once).
    pub fn exit_initialization(&mut self) -> CallResult {
        if self.initial_state_stale {
            self.model.exit_initialization(self.time, &mut self.logger)?;
        }
        self.initial_state_stale = false;
        self.log_event(&format!("initialized at t = {} s", self.time));
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2Reset: back to the values right after fmi2Instantiate.
    pub fn reset(&mut self) -> CallResult {
        self.model = self.pristine.clone();
        self.time = 0.0;
        self.stop_time = None;
        self.last_successful_time = 0.0;
        self.initial_state_stale = true;
        self.string_cache.clear();
        self.logger.set_debug_logging(self.logging_on_at_instantiation, &[]);
        self.log_event("reset to the instantiated state");
        Ok(fmi2Status::fmi2OK)
    }

    // ----- values ---------------------------------------------------------

    fn prepare_get(&mut self) -> Result<(), String> {
        self.refresh_initial_state()
    }

    /// fmi2GetReal: per value the precomputed row of the table
    /// ([`crate::variables::VariableTable::real_row`]: one index load), its
    /// getter, and the finiteness check; the messages of an unknown
    /// reference or another type come from the table's rows, off this path.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> CallResult {
        self.prepare_get()?;
        let table = &M::interface().table;
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let Some(r) = table.real_row(vr) else {
                let v = row_of(table, vr)?;
                return Err(type_mismatch(v, "Real"));
            };
            let x = (r.get)(&self.model);
            // never a non-finite value with fmi2OK, whatever the model
            // computed
            if !x.is_finite() {
                let v = row_of(table, vr)?;
                return Err(format!(
                    "'{}' (vr {}) is {x}: the model produced a non-finite value; the instance cannot go on (fmi2Reset or fmi2SetFMUstate recovers it)",
                    v.name, v.vr
                ));
            }
            *slot = x;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> CallResult {
        self.prepare_get()?;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = self.variable(*vr)?;
            match v.access.integer() {
                Some((get, _)) => *slot = get(&self.model),
                None => return Err(type_mismatch(v, "Integer")),
            }
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2GetBoolean.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> CallResult {
        self.prepare_get()?;
        for (vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let v = self.variable(*vr)?;
            match v.access {
                Access::Boolean { get, .. } => *slot = get(&self.model) as i32,
                _ => return Err(type_mismatch(v, "Boolean")),
            }
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2GetString: the returned pointers stay valid until the next
    /// fmi2GetString on this instance (or its destruction).
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<*const std::os::raw::c_char>, String> {
        self.prepare_get()?;
        let mut cache = Vec::with_capacity(vrs.len());
        for vr in vrs {
            let v = self.variable(*vr)?;
            match v.access {
                Access::String { get, .. } => cache.push(crate::logging::to_c_string(get(&self.model))),
                _ => return Err(type_mismatch(v, "String")),
            }
        }
        self.string_cache = cache;
        Ok(self.string_cache.iter().map(|s| s.as_ptr()).collect())
    }

    fn set_phase(&self) -> SetPhase {
        match self.state {
            MachineState::Instantiated => SetPhase::BeforeInitialization,
            MachineState::InitializationMode => SetPhase::Initialization,
            _ => SetPhase::Running,
        }
    }

    /// Validate every value first, then apply them in order; when a setter
    /// refuses a value, the ones already applied are put back, so a rejected
    /// call changes nothing (and no model copy is made on the hot path).
    ///
    /// For each value, in this order: the value reference is known, the
    /// variable may be set now (causality, variability, phase), it has the
    /// type of the call (`settable`: no getter is called for that), `check`
    /// accepts the value. The variables and their old values wait in fixed
    /// arrays on the stack for a call of up to [`SET_INLINE`] values (every
    /// master's per-step set: no allocation, no bookkeeping), on the heap
    /// beyond.
    #[allow(clippy::too_many_arguments)]
    fn set_values<T: Clone + Default>(
        &mut self,
        type_name: &str,
        vrs: &[u32],
        values: &[T],
        settable: impl Fn(&Access<M>) -> bool,
        check: impl Fn(&Variable<M>, &T) -> Result<(), String>,
        read: impl Fn(&Variable<M>, &M) -> Option<T>,
        write: impl Fn(&Variable<M>, &mut M, T) -> Option<Result<(), String>>,
    ) -> CallResult {
        let n = vrs.len().min(values.len());
        let phase = self.set_phase();
        let table = &M::interface().table;
        let mut inline_targets: [Option<&'static Variable<M>>; SET_INLINE] = [None; SET_INLINE];
        let mut heap_targets = Vec::new();
        let targets: &mut [Option<&'static Variable<M>>] = if n <= SET_INLINE {
            &mut inline_targets[..n]
        } else {
            heap_targets.resize(n, None);
            &mut heap_targets
        };
        for ((vr, value), slot) in vrs.iter().zip(values).zip(targets.iter_mut()) {
            let v = row_of(table, *vr)?;
            if let Some(why) = v.set_forbidden(phase) {
                return Err(format!("cannot set '{}' (vr {}): {why}", v.name, v.vr));
            }
            if !settable(&v.access) {
                return Err(type_mismatch(v, type_name));
            }
            check(v, value).map_err(|e| format!("'{}' (vr {}): {e}", v.name, v.vr))?;
            *slot = Some(v);
        }
        let mut inline_old: [T; SET_INLINE] = std::array::from_fn(|_| T::default());
        let mut heap_old = Vec::new();
        let old: &mut [T] = if n <= SET_INLINE {
            &mut inline_old[..n]
        } else {
            heap_old.resize(n, T::default());
            &mut heap_old
        };
        for (i, (value, v)) in values.iter().zip(targets.iter().flatten()).enumerate() {
            old[i] = read(v, &self.model).ok_or_else(|| type_mismatch(v, type_name))?;
            match write(v, &mut self.model, value.clone()) {
                Some(Ok(())) => {}
                refused => {
                    for j in (0..i).rev() {
                        if let Some(w) = targets[j] {
                            let _ = write(w, &mut self.model, old[j].clone());
                        }
                    }
                    let e = match refused {
                        Some(Err(e)) => e,
                        _ => type_mismatch(v, type_name),
                    };
                    return Err(format!("'{}' (vr {}): {e}", v.name, v.vr));
                }
            }
        }
        if phase != SetPhase::Running {
            self.initial_state_stale = true;
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2SetReal's shortest path: when every value of the call is a plain
    /// field's ([`crate::variables::Access::Real::place`]) that the phase
    /// may set, finite and within its range, store them in order and say
    /// `true`; else change nothing and say `false` (the caller's paths then
    /// apply the call or name its fault). One pass checks a value, keeps
    /// the field's old value and stores the new one; a value that fails
    /// puts the fields back in reverse order (a variable given twice gets
    /// its value from before the call). `rows` is the table's
    /// [`crate::variables::VariableTable::reals_by_vr`].
    #[inline(always)]
    fn set_plain_fields(&mut self, rows: &[Option<RealRow<M>>], vrs: &[u32], values: &[f64], phase: SetPhase) -> bool {
        let bit = phase.bit();
        let place_of = |vr: u32| match rows.get(vr as usize) {
            Some(Some(RealRow { place: Some(place), .. })) => Some(*place),
            _ => None,
        };
        // one pass: check, keep the old value, store; a value that fails
        // puts back what the pass had stored, in reverse order
        let mut old = [0.0; SET_INLINE];
        for (i, (&vr, &x)) in vrs.iter().zip(values).enumerate() {
            let place = match rows.get(vr as usize) {
                Some(Some(r)) if r.accepts(bit, x) => r.place,
                _ => None,
            };
            let Some(place) = place else {
                for (&vr, &x) in vrs[..i].iter().zip(&old[..i]).rev() {
                    if let Some(place) = place_of(vr) {
                        *place(&mut self.model) = x;
                    }
                }
                return false;
            };
            let field = place(&mut self.model);
            old[i] = *field;
            *field = x;
        }
        if phase != SetPhase::Running {
            self.initial_state_stale = true;
        }
        true
    }

    /// fmi2SetReal: NaN and ±∞ are refused for every variable.
    ///
    /// The common path (a call of up to [`SET_INLINE`] values, each a Real
    /// the current phase may set, finite and within its range) validates
    /// every value with one test of the table's precomputed row
    /// ([`crate::variables::RealRow::accepts`]) before anything is written,
    /// then applies the values in order: when every one is a plain field
    /// by storing it there (`set_plain_fields`), else through
    /// the setters, keeping each old value in a stack array for the
    /// rollback should a setter refuse.
    /// Any value that fails the test sends the whole call to the general
    /// path ([`Instance::set_values`]), which checks the values again in
    /// the same order and names the first fault: the messages and the
    /// all-or-nothing behaviour are those of the general path.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> CallResult {
        let n = vrs.len().min(values.len());
        if n <= SET_INLINE {
            let (vrs, values) = (&vrs[..n], &values[..n]);
            let phase = self.set_phase();
            let bit = phase.bit();
            let table = &M::interface().table;
            if let Some(rows) = table.reals_by_vr() {
                if self.set_plain_fields(rows, vrs, values, phase) {
                    return Ok(fmi2Status::fmi2OK);
                }
            }
            let valid = vrs
                .iter()
                .zip(values)
                .all(|(&vr, &x)| table.real_row(vr).is_some_and(|r| r.accepts(bit, x)));
            if valid {
                let mut old = [0.0; SET_INLINE];
                for (i, (&vr, &x)) in vrs.iter().zip(values).enumerate() {
                    let Some((get, set)) = table.real_row(vr).and_then(|r| Some((r.get, r.set?))) else {
                        continue;
                    };
                    old[i] = get(&self.model);
                    if let Err(e) = set(&mut self.model, x) {
                        for (&vr, &x) in vrs[..i].iter().zip(&old[..i]).rev() {
                            if let Some(put_back) = table.real_row(vr).and_then(|r| r.set) {
                                let _ = put_back(&mut self.model, x);
                            }
                        }
                        let v = row_of(table, vrs[i])?;
                        return Err(format!("'{}' (vr {}): {e}", v.name, v.vr));
                    }
                }
                if phase != SetPhase::Running {
                    self.initial_state_stale = true;
                }
                return Ok(fmi2Status::fmi2OK);
            }
        }
        self.set_values(
            "Real",
            vrs,
            values,
            |a| matches!(a, Access::Real { set: Some(_), .. }),
            |v, x| {
                if !x.is_finite() {
                    return Err(format!("value {x} is not finite"));
                }
                bounds(v, *x)
            },
            |v, m| match v.access {
                Access::Real { get, .. } => Some(get(m)),
                _ => None,
            },
            |v, m, x| match v.access {
                Access::Real { set: Some(set), .. } => Some(set(m, x)),
                _ => None,
            },
        )
    }

    /// fmi2SetInteger (Integers and Enumerations; an Enumeration takes the
    /// values of its items only).
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> CallResult {
        self.set_values(
            "Integer",
            vrs,
            values,
            |a| matches!(a.integer(), Some((_, Some(_)))),
            |v, x| {
                if let Some(ty) = v.access.enumeration() {
                    if ty.item(*x).is_none() {
                        return Err(format!(
                            "value {x} is not an item of the enumeration {} ({})",
                            ty.name,
                            ty.listing()
                        ));
                    }
                }
                bounds(v, *x as f64)
            },
            |v, m| v.access.integer().map(|(get, _)| get(m)),
            |v, m, x| match v.access.integer() {
                Some((_, Some(set))) => Some(set(m, x)),
                _ => None,
            },
        )
    }

    /// fmi2SetBoolean.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> CallResult {
        self.set_values(
            "Boolean",
            vrs,
            values,
            |a| matches!(a, Access::Boolean { set: Some(_), .. }),
            |_, _| Ok(()),
            |v, m| match v.access {
                Access::Boolean { get, .. } => Some(get(m)),
                _ => None,
            },
            |v, m, x| match v.access {
                Access::Boolean { set: Some(set), .. } => Some(set(m, x)),
                _ => None,
            },
        )
    }

    /// fmi2SetString.
    pub fn set_string(&mut self, vrs: &[u32], values: &[String]) -> CallResult {
        self.set_values(
            "String",
            vrs,
            values,
            |a| matches!(a, Access::String { set: Some(_), .. }),
            |_, _| Ok(()),
            |v, m| match v.access {
                Access::String { get, .. } => Some(get(m).to_owned()),
                _ => None,
            },
            |v, m, x| match v.access {
                Access::String { set: Some(set), .. } => Some(set(m, &x)),
                _ => None,
            },
        )
    }

    // ----- stepping -------------------------------------------------------

    /// fmi2DoStep. Any finite step `h` ≥ 0 from the FMU's time is taken:
    /// the models step whatever `h` > 0 a host's time grid gives (a rounding
    /// remainder of 1e-13 s, steps summed from 0.01), and `h` = 0 (which
    /// some masters send to exchange values at one instant) changes nothing
    /// and returns fmi2OK: no model declares direct feedthrough, so the
    /// outputs at the FMU's time follow from its state, which a step of no
    /// time leaves as it is. The model is not called then
    /// ([`FmuModel::do_step`] is always given `h` > 0).
    pub fn do_step(&mut self, current: f64, h: f64) -> CallResult {
        if !(h >= 0.0 && h.is_finite()) {
            return Err(format!("communicationStepSize = {h} must be a finite number >= 0"));
        }
        let tol = 1e-9 * self.time.abs().max(h).max(1.0);
        if !current.is_finite() || (current - self.time).abs() > tol {
            return Err(format!(
                "currentCommunicationPoint = {current} s differs from the FMU's time {} s",
                self.time
            ));
        }
        if let Some(stop) = self.stop_time {
            if current + h > stop + tol {
                return Err(format!(
                    "the step to {} s goes past the stop time {stop} s set in fmi2SetupExperiment",
                    current + h
                ));
            }
        }
        if h == 0.0 {
            return Ok(fmi2Status::fmi2OK);
        }
        self.model.do_step(current, h, &mut self.logger)?;
        self.time = current + h;
        self.last_successful_time = self.time;
        Ok(fmi2Status::fmi2OK)
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    // ----- FMU state ------------------------------------------------------

    /// fmi2GetFMUstate.
    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            magic: Snapshot::<M>::MAGIC,
            state: self.state,
            time: self.time,
            stop_time: self.stop_time,
            last_successful_time: self.last_successful_time,
            initial_state_stale: self.initial_state_stale,
            model: self.model.clone(),
        }
    }

    /// fmi2SetFMUstate: the instance continues from the saved state, in the
    /// state-machine state it was saved in.
    pub fn restore(&mut self, s: &Snapshot<M>) {
        self.state = s.state;
        self.time = s.time;
        self.stop_time = s.stop_time;
        self.last_successful_time = s.last_successful_time;
        self.initial_state_stale = s.initial_state_stale;
        self.model = s.model.clone();
        self.log_event(&format!("FMU state restored at t = {} s", s.time));
    }

    /// fmi2SerializeFMUstate's bytes (layout: [`crate::fmu_state`]).
    pub fn serialize(&self, s: &Snapshot<M>) -> Result<Vec<u8>, String> {
        fmu_state::encode(&fmu_state::Envelope {
            guid: self.guid.clone(),
            machine_state: s.state.to_tag(),
            time: s.time,
            stop_time: s.stop_time,
            last_successful_time: s.last_successful_time,
            initial_state_stale: s.initial_state_stale,
            model: s.model.save_state(),
        })
    }

    /// fmi2DeSerializeFMUstate: bytes → a snapshot of this FMU. The bytes come
    /// from outside: the checksum, the format version and the GUID are checked
    /// before the model sees anything, and the model checks its own part.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, String> {
        let e: fmu_state::Envelope<M::State> = fmu_state::decode(bytes)?;
        if e.guid != self.guid {
            return Err(format!(
                "the FMU state belongs to GUID {}, this FMU is {}",
                e.guid, self.guid
            ));
        }
        let state = MachineState::from_tag(e.machine_state)
            .ok_or_else(|| format!("corrupt FMU state: machine state tag {}", e.machine_state))?;
        for (name, t) in [("time", e.time), ("last successful time", e.last_successful_time)] {
            if !t.is_finite() {
                return Err(format!("corrupt FMU state: {name} {t} is not finite"));
            }
        }
        if e.stop_time.is_some_and(|t| !t.is_finite()) {
            return Err(format!("corrupt FMU state: stop time {:?} is not finite", e.stop_time));
        }
        let mut model = self.pristine.clone();
        model
            .restore_state(e.model)
            .map_err(|m| format!("the FMU state cannot be restored: {m}"))?;
        // checked like a parameter set: every input and parameter within its
        // declared range, every Real output finite
        M::interface()
            .table
            .check_values(&model)
            .map_err(|m| format!("the FMU state cannot be restored: {m}"))?;
        Ok(Snapshot {
            magic: Snapshot::<M>::MAGIC,
            state,
            time: e.time,
            stop_time: e.stop_time,
            last_successful_time: e.last_successful_time,
            initial_state_stale: e.initial_state_stale,
            model,
        })
    }
}

impl<M: FmuModel> Snapshot<M> {
    /// Is this a snapshot of model `M` that we handed out?
    pub fn is_valid(&self) -> bool {
        self.magic == Self::MAGIC
    }
    /// Mark the memory as freed.
    pub fn invalidate(&mut self) {
        self.magic = 0;
    }
}

fn type_mismatch<M>(v: &Variable<M>, requested: &str) -> String {
    let t = v.base_type();
    let api = if t.api() == t.name() {
        String::new()
    } else {
        format!(" (accessed as {})", t.api())
    };
    let article = if t.name().starts_with(['A', 'E', 'I', 'O', 'U']) {
        "an"
    } else {
        "a"
    };
    format!(
        "'{}' (vr {}) is {article} {}{api}, not a {requested}",
        v.name,
        v.vr,
        t.name()
    )
}

/// The row of `vr` in `table`, or the message of an unknown reference.
#[inline]
fn row_of<M>(table: &'static VariableTable<M>, vr: u32) -> Result<&'static Variable<M>, String> {
    table.by_vr(vr).ok_or_else(|| format!("unknown value reference {vr}"))
}

fn bounds<M>(v: &Variable<M>, x: f64) -> Result<(), String> {
    if let Some(min) = v.min {
        if x < min {
            return Err(format!("value {x} is below the minimum {min}"));
        }
    }
    if let Some(max) = v.max {
        if x > max {
            return Err(format!("value {x} is above the maximum {max}"));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_compile_time_crc_is_crc_32() {
        // against the crc32fast crate (an independent implementation) and
        // the standard check value of "123456789"
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        for s in ["", "Quadrotor", "Autopilot", "QuadrotorLinear", "Manoeuvre", "Wind"] {
            assert_eq!(crc32(s.as_bytes()), crc32fast::hash(s.as_bytes()), "{s:?}");
        }
        assert_ne!(magic_of("Quadrotor", 1), magic_of("Autopilot", 1));
        assert_ne!(magic_of("Quadrotor", 1), magic_of("Quadrotor", 2));
    }
}
