//! The variable table: one row per FMI variable, holding everything the
//! standard needs to know about it *and* its getter and setter. Runtime access
//! (fmi2Get*/fmi2Set*) and `modelDescription.xml` are both generated from it.

/// FMI 2.0 `causality` (§2.2.7), every value the standard defines: the one
/// set of these types of the workspace (the master reads other FMUs'
/// descriptions into it too).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// `parameter`.
    Parameter,
    /// `calculatedParameter`: computed from parameters, read-only.
    CalculatedParameter,
    /// `input`.
    Input,
    /// `output`.
    Output,
    /// `local` (the default).
    Local,
    /// `independent`: the independent variable (time); no value reference
    /// may be set or read through it.
    Independent,
}

impl Causality {
    /// Every value, in the standard's order.
    pub const ALL: [Causality; 6] = [
        Causality::Parameter,
        Causality::CalculatedParameter,
        Causality::Input,
        Causality::Output,
        Causality::Local,
        Causality::Independent,
    ];

    /// The attribute value as modelDescription.xml writes it.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }

    /// The value of the attribute text `name`.
    pub fn parse(name: &str) -> Option<Causality> {
        Causality::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// FMI 2.0 `variability` (§2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// `constant`.
    Constant,
    /// `fixed`.
    Fixed,
    /// `tunable`.
    Tunable,
    /// `discrete`.
    Discrete,
    /// `continuous` (the default).
    Continuous,
}

impl Variability {
    /// Every value, in the standard's order.
    pub const ALL: [Variability; 5] = [
        Variability::Constant,
        Variability::Fixed,
        Variability::Tunable,
        Variability::Discrete,
        Variability::Continuous,
    ];

    /// The attribute value as modelDescription.xml writes it.
    pub fn name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }

    /// The value of the attribute text `name`.
    pub fn parse(name: &str) -> Option<Variability> {
        Variability::ALL.into_iter().find(|v| v.name() == name)
    }
}

/// FMI `initial` attribute (None in the table = the standard's default for the
/// causality/variability pair, written out explicitly in the XML).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// The [`Access::Real`] of a Real stored in a plain `f64` field of the
/// model: `real_field!(|m: &M| <the field through m>, |m: &mut M| <the
/// same field through m>)` writes the getter, the setter (the store, which
/// refuses nothing: the table's range and phases are the checks) and the
/// [`Place`] from the two paths, so that they cannot disagree.
///
/// ```
/// # use fmi_export::{real_field, variables::Access};
/// struct Model { inputs: [f64; 2] }
/// let access: Access<Model> = real_field!(|m: &Model| m.inputs[1], |m: &mut Model| m.inputs[1]);
/// let Access::Real { get, set: Some(set), place: Some(place) } = access else { unreachable!() };
/// let mut m = Model { inputs: [0.0; 2] };
/// set(&mut m, 2.5).unwrap();
/// *place(&mut m) += 1.0;
/// assert_eq!((get(&m), m.inputs), (3.5, [0.0, 3.5]));
/// ```
#[macro_export]
macro_rules! real_field {
    (|$m:ident: &$M:ty| $get:expr, |$mm:ident: &mut $MM:ty| $field:expr) => {
        $crate::variables::Access::Real {
            get: |$m: &$M| $get,
            set: Some(|$mm: &mut $MM, x: f64| {
                $field = x;
                Ok(())
            }),
            place: Some({
                let place: $crate::variables::Place<$MM> = |$mm: &mut $MM| &mut $field;
                place
            }),
        }
    };
}

/// A setter: writes a value into the model or says why it is refused.
pub type Setter<M, T> = fn(&mut M, T) -> Result<(), String>;
/// The field of a Real stored as a plain `f64` ([`Access::Real::place`]).
pub type Place<M> = fn(&mut M) -> &mut f64;
/// A setter of a String variable.
pub type StrSetter<M> = for<'a> fn(&mut M, &'a str) -> Result<(), String>;

/// One item of an [`EnumerationType`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EnumerationItem {
    /// Item name (`<Item name>`).
    pub name: &'static str,
    /// The integer that fmi2GetInteger/fmi2SetInteger carry for it.
    pub value: i32,
    /// What the item means.
    pub description: &'static str,
}

/// An enumeration type: a `<SimpleType>` with an `<Enumeration>` in
/// `<TypeDefinitions>` (FMI 2.0.4 §2.2.3). Declared once by the model (a
/// `static`), referred to by every variable of that type.
#[derive(Debug, PartialEq, Eq)]
pub struct EnumerationType {
    /// `<SimpleType name>`, unique within the model (the variables'
    /// `declaredType`).
    pub name: &'static str,
    /// `<SimpleType description>`.
    pub description: &'static str,
    /// The items, in the order written.
    pub items: &'static [EnumerationItem],
}

impl EnumerationType {
    /// The item whose value is `value`.
    pub fn item(&self, value: i32) -> Option<&EnumerationItem> {
        self.items.iter().find(|i| i.value == value)
    }

    /// `1 quadratic, 2 load_map, ...`: the items for messages.
    pub fn listing(&self) -> String {
        let items: Vec<String> = self.items.iter().map(|i| format!("{} {}", i.value, i.name)).collect();
        items.join(", ")
    }
}

/// The base type of a variable, with its getter and setter. Setters validate
/// the value (range, finiteness) and return a message naming the fault.
pub enum Access<M> {
    /// fmi2Real.
    Real {
        /// Read the value.
        get: fn(&M) -> f64,
        /// Write the value, or explain why not.
        set: Option<Setter<M, f64>>,
        /// The field the value is stored in, when `set` is exactly the
        /// store `*place(m) = x` (it can refuse nothing the table's range
        /// and phases have not already refused): fmi2SetReal's common path
        /// then writes the field directly, with no old value to keep for a
        /// rollback (docs/ARCHITECTURE.md §5.4). Give it with
        /// [`real_field!`](crate::real_field), which writes `set` from it.
        place: Option<Place<M>>,
    },
    /// fmi2Integer.
    Integer {
        /// Read the value.
        get: fn(&M) -> i32,
        /// Write the value, or explain why not.
        set: Option<Setter<M, i32>>,
    },
    /// An Enumeration of type `ty`: accessed with fmi2GetInteger and
    /// fmi2SetInteger (FMI 2.0.4 §2.2.7); the export layer refuses a value
    /// that is not one of the items before the setter sees it.
    Enumeration {
        /// The type (its `<SimpleType>`).
        ty: &'static EnumerationType,
        /// Read the value.
        get: fn(&M) -> i32,
        /// Write the value, or explain why not.
        set: Option<Setter<M, i32>>,
    },
    /// fmi2Boolean.
    Boolean {
        /// Read the value.
        get: fn(&M) -> bool,
        /// Write the value, or explain why not.
        set: Option<Setter<M, bool>>,
    },
    /// fmi2String.
    String {
        /// Read the value.
        get: fn(&M) -> &str,
        /// Write the value, or explain why not.
        set: Option<StrSetter<M>>,
    },
}

impl<M> Access<M> {
    /// Getter and setter of an Integer or Enumeration (what fmi2GetInteger
    /// and fmi2SetInteger reach), None for the other types.
    #[allow(clippy::type_complexity)]
    pub fn integer(&self) -> Option<(fn(&M) -> i32, Option<Setter<M, i32>>)> {
        match *self {
            Access::Integer { get, set } | Access::Enumeration { get, set, .. } => Some((get, set)),
            _ => None,
        }
    }

    /// The enumeration type, for an Enumeration.
    pub fn enumeration(&self) -> Option<&'static EnumerationType> {
        match *self {
            Access::Enumeration { ty, .. } => Some(ty),
            _ => None,
        }
    }
}

/// The FMI 2.0 variable types of a ScalarVariable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl BaseType {
    /// The element name in modelDescription.xml.
    pub fn name(self) -> &'static str {
        match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
            BaseType::Enumeration => "Enumeration",
        }
    }

    /// The suffix of the fmi2Get*/fmi2Set* functions that access it
    /// (an Enumeration goes through Integer's).
    pub(crate) fn api(self) -> &'static str {
        match self {
            BaseType::Enumeration => "Integer",
            t => t.name(),
        }
    }
}

/// One FMI variable.
pub struct Variable<M> {
    /// Name (the contract of docs/ARCHITECTURE.md §5).
    pub name: &'static str,
    /// Value reference, unique within the model.
    pub vr: u32,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// `initial`, when it differs from the causality's default.
    pub initial: Option<Initial>,
    /// Unit (a name from the model's unit table), Reals only.
    pub unit: Option<&'static str>,
    /// Display unit (e.g. `deg` for `rad`).
    pub display_unit: Option<&'static str>,
    /// Lower bound (Reals and Integers), also written to the XML.
    pub min: Option<f64>,
    /// Upper bound.
    pub max: Option<f64>,
    /// Human description (units and frame included).
    pub description: &'static str,
    /// Getter and setter.
    pub access: Access<M>,
    /// The inputs and exact parameters that this output's value after
    /// initialization depends on (ModelStructure/InitialUnknowns); resolved
    /// to names by [`VariableTable::initial_dependencies`].
    pub initial_dependencies: Dependencies,
}

/// What an output's initial value depends on, declared once per output.
///
/// An output that depends on nearly everything (a force that sums every
/// load) declares what it does *not* depend on: a parameter added later is
/// then a dependency without anyone copying its name into a list. Declaring
/// a known that in fact has no effect is the safe error (an importer only
/// re-evaluates more often); missing one is not, and a test of each model
/// perturbs every known to check that the declarations cover what changes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dependencies {
    /// Exactly these inputs and exact parameters.
    On(&'static [&'static str]),
    /// Every input and exact parameter of the table but these.
    AllKnownsExcept(&'static [&'static str]),
}

impl Dependencies {
    /// No dependency.
    pub const NONE: Dependencies = Dependencies::On(&[]);
}

impl From<&'static [&'static str]> for Dependencies {
    fn from(names: &'static [&'static str]) -> Self {
        Dependencies::On(names)
    }
}

impl<const N: usize> From<&'static [&'static str; N]> for Dependencies {
    fn from(names: &'static [&'static str; N]) -> Self {
        Dependencies::On(names)
    }
}

impl<M> Variable<M> {
    /// The base type.
    pub fn base_type(&self) -> BaseType {
        match self.access {
            Access::Real { .. } => BaseType::Real,
            Access::Integer { .. } => BaseType::Integer,
            Access::Enumeration { .. } => BaseType::Enumeration,
            Access::Boolean { .. } => BaseType::Boolean,
            Access::String { .. } => BaseType::String,
        }
    }

    /// The effective `initial` (FMI 2.0.4 Table on p. 50: parameters and
    /// inputs are exact, outputs calculated unless stated).
    pub fn effective_initial(&self) -> Option<Initial> {
        match (self.causality, self.initial) {
            (Causality::Input | Causality::Independent, _) => None,
            (_, Some(i)) => Some(i),
            (Causality::Parameter, None) => Some(Initial::Exact),
            (Causality::Output | Causality::Local | Causality::CalculatedParameter, None) => Some(Initial::Calculated),
        }
    }

    /// Does the XML carry a start value (FMI 2.0.4 §2.2.7: required for
    /// inputs and for initial exact/approx, forbidden for calculated)?
    pub fn has_start(&self) -> bool {
        self.causality == Causality::Input || matches!(self.effective_initial(), Some(Initial::Exact | Initial::Approx))
    }

    /// Why setting this variable in `phase` is forbidden, if it is.
    pub(crate) fn set_forbidden(&self, phase: SetPhase) -> Option<&'static str> {
        let writable = match self.access {
            Access::Real { set, .. } => set.is_some(),
            Access::Integer { set, .. } | Access::Enumeration { set, .. } => set.is_some(),
            Access::Boolean { set, .. } => set.is_some(),
            Access::String { set, .. } => set.is_some(),
        };
        if !writable || matches!(self.causality, Causality::Output | Causality::Local) {
            return Some("it is an output: only inputs and parameters can be set");
        }
        if matches!(self.causality, Causality::CalculatedParameter | Causality::Independent) {
            return Some("it is computed by the model: only inputs and parameters can be set");
        }
        if self.variability == Variability::Constant {
            return Some("it is a constant");
        }
        match phase {
            SetPhase::BeforeInitialization | SetPhase::Initialization => None,
            SetPhase::Running => match (self.causality, self.variability) {
                (Causality::Input, _) => None,
                (Causality::Parameter, Variability::Tunable) => None,
                _ => Some("it is a fixed parameter: it can only be set before fmi2ExitInitializationMode"),
            },
        }
    }
}

/// When a set happens, which decides what the standard allows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SetPhase {
    /// Instantiated state.
    BeforeInitialization,
    /// Initialization mode.
    Initialization,
    /// StepComplete.
    Running,
}

impl SetPhase {
    /// Every phase.
    const ALL: [SetPhase; 3] = [
        SetPhase::BeforeInitialization,
        SetPhase::Initialization,
        SetPhase::Running,
    ];

    /// This phase's bit in [`RealRow::phases`].
    #[inline]
    pub(crate) fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// What fmi2SetReal and fmi2GetReal need of a Real row, derived from it
/// once, when the table is built (docs/ARCHITECTURE.md §5.4): the
/// accessors, the phases in which the variable may be set, and its range
/// as two finite bounds, so that one range check `lo <= x <= hi` says that
/// a value is finite (NaN fails both comparisons, ±∞ lies outside
/// [−MAX, MAX]) and within the declared `[min, max]`.
pub(crate) struct RealRow<M> {
    /// The getter.
    pub(crate) get: fn(&M) -> f64,
    /// The setter (`None`: not settable; then [`RealRow::phases`] is 0).
    pub(crate) set: Option<Setter<M, f64>>,
    /// The field `set` stores into, if it is a plain store
    /// ([`Access::Real::place`]).
    pub(crate) place: Option<Place<M>>,
    /// `min`, or −[`f64::MAX`].
    pub(crate) lo: f64,
    /// `max`, or [`f64::MAX`].
    pub(crate) hi: f64,
    /// [`SetPhase::bit`] of each phase in which
    /// [`Variable::set_forbidden`] allows a set.
    pub(crate) phases: u8,
}

impl<M> RealRow<M> {
    /// The row of `v`, if it is a Real.
    fn of(v: &Variable<M>) -> Option<RealRow<M>> {
        let Access::Real { get, set, place } = v.access else {
            return None;
        };
        let phases = SetPhase::ALL
            .into_iter()
            .filter(|&p| set.is_some() && v.set_forbidden(p).is_none())
            .fold(0, |bits, p| bits | p.bit());
        Some(RealRow {
            get,
            set,
            place: if set.is_some() { place } else { None },
            lo: v.min.map_or(-f64::MAX, |a| a.max(-f64::MAX)),
            hi: v.max.map_or(f64::MAX, |b| b.min(f64::MAX)),
            phases,
        })
    }

    /// May `x` be set in the phase whose bit is `phase`: is the variable
    /// settable then, and is `x` finite and within its range? One test of
    /// the bits and one range check; `false` sends the call to the general
    /// path, which finds and names the fault.
    #[inline]
    pub(crate) fn accepts(&self, phase: u8, x: f64) -> bool {
        self.phases & phase != 0 && self.lo <= x && x <= self.hi
    }
}

/// A model's table with a value-reference index.
pub struct VariableTable<M: 'static> {
    variables: Vec<Variable<M>>,
    by_vr: VrIndex,
    /// [`RealRow`] of each Real (`None`: no Real there): by value
    /// reference when the references are below [`REALS_BY_VR_LIMIT`] (one
    /// index, no search), else by row.
    reals: Vec<Option<RealRow<M>>>,
    reals_by_vr: bool,
}

/// The largest value reference for which [`VariableTable`] keeps its Real
/// rows in an array indexed by the reference itself (160 KiB at most).
const REALS_BY_VR_LIMIT: u32 = 1 << 12;

/// Value reference → row, for the lookup every fmi2Get*/fmi2Set* value
/// makes (docs/ARCHITECTURE.md §5.4): a direct array when the references
/// are small numbers, as ours are (one load and one comparison per value),
/// else a sorted list searched by bisection.
enum VrIndex {
    /// `rows[vr]` is the row of `vr`, or [`VrIndex::NONE`].
    Dense(Vec<u32>),
    /// (vr, row), sorted by vr.
    Sorted(Vec<(u32, u32)>),
}

impl VrIndex {
    /// No row.
    const NONE: u32 = u32::MAX;
    /// The largest value reference the direct array is built for (a table
    /// of 256 KiB at most).
    const DENSE_LIMIT: u32 = 1 << 16;

    /// The index of `vrs` (row `i` has value reference `vrs[i]`); panics on
    /// a duplicate (a programming error caught by every test of the model).
    fn new(vrs: &[u32]) -> VrIndex {
        let mut sorted: Vec<(u32, u32)> = vrs.iter().enumerate().map(|(i, &vr)| (vr, i as u32)).collect();
        sorted.sort_unstable();
        if let Some(w) = sorted.windows(2).find(|w| w[0].0 == w[1].0) {
            panic!("duplicate value reference {}", w[0].0);
        }
        match sorted.last() {
            Some(&(max, _)) if max < Self::DENSE_LIMIT => {
                let mut rows = vec![Self::NONE; max as usize + 1];
                for &(vr, row) in &sorted {
                    rows[vr as usize] = row;
                }
                VrIndex::Dense(rows)
            }
            _ => VrIndex::Sorted(sorted),
        }
    }

    #[inline]
    fn row(&self, vr: u32) -> Option<usize> {
        match self {
            VrIndex::Dense(rows) => match rows.get(vr as usize) {
                Some(&row) if row != Self::NONE => Some(row as usize),
                _ => None,
            },
            VrIndex::Sorted(sorted) => sorted
                .binary_search_by_key(&vr, |&(v, _)| v)
                .ok()
                .map(|k| sorted[k].1 as usize),
        }
    }
}

impl<M> VariableTable<M> {
    /// Build the index; panics on duplicate names or value references (a
    /// programming error caught by every test that touches the model).
    pub fn new(variables: Vec<Variable<M>>) -> Self {
        let by_vr = VrIndex::new(&variables.iter().map(|v| v.vr).collect::<Vec<_>>());
        let mut names = std::collections::HashSet::new();
        for v in &variables {
            assert!(names.insert(v.name), "duplicate variable name {}", v.name);
        }
        let max_vr = variables.iter().map(|v| v.vr).max().unwrap_or(0);
        let reals_by_vr = max_vr < REALS_BY_VR_LIMIT;
        let reals = if reals_by_vr {
            let mut reals: Vec<Option<RealRow<M>>> = (0..=max_vr).map(|_| None).collect();
            for v in &variables {
                reals[v.vr as usize] = RealRow::of(v);
            }
            reals
        } else {
            variables.iter().map(RealRow::of).collect()
        };
        let table = VariableTable {
            variables,
            by_vr,
            reals,
            reals_by_vr,
        };
        let types = table.enumeration_types();
        for (i, t) in types.iter().enumerate() {
            assert!(!t.items.is_empty(), "enumeration type {} has no item", t.name);
            assert!(
                types[..i].iter().all(|u| u.name != t.name),
                "two enumeration types named {}",
                t.name
            );
            for (j, item) in t.items.iter().enumerate() {
                assert!(
                    t.items[..j]
                        .iter()
                        .all(|o| o.value != item.value && o.name != item.name),
                    "enumeration type {}: item {} {} declared twice",
                    t.name,
                    item.value,
                    item.name
                );
            }
        }
        table
    }

    /// All variables in declaration order (the ModelVariables order).
    pub fn all(&self) -> &[Variable<M>] {
        &self.variables
    }

    /// Look up by value reference.
    pub fn by_vr(&self, vr: u32) -> Option<&Variable<M>> {
        self.by_vr.row(vr).map(|i| &self.variables[i])
    }

    /// The precomputed Real row of `vr`: `None` for an unknown reference or
    /// a variable of another type (the general path then says which).
    #[inline]
    pub(crate) fn real_row(&self, vr: u32) -> Option<&RealRow<M>> {
        let i = if self.reals_by_vr {
            vr as usize
        } else {
            self.by_vr.row(vr)?
        };
        self.reals.get(i)?.as_ref()
    }

    /// The Real rows indexed by value reference itself, when the references
    /// are small enough for that ([`REALS_BY_VR_LIMIT`]): the common paths
    /// of fmi2SetReal and fmi2GetReal take this slice once per call and then
    /// find each value's row with one bounds-checked index.
    #[inline]
    pub(crate) fn reals_by_vr(&self) -> Option<&[Option<RealRow<M>>]> {
        self.reals_by_vr.then_some(&self.reals[..])
    }

    /// Look up by name.
    pub fn by_name(&self, name: &str) -> Option<&Variable<M>> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The enumeration types the variables use, each once, in the order of
    /// first use (the `<TypeDefinitions>`).
    pub fn enumeration_types(&self) -> Vec<&'static EnumerationType> {
        let mut types: Vec<&'static EnumerationType> = Vec::new();
        for ty in self.variables.iter().filter_map(|v| v.access.enumeration()) {
            if !types.iter().any(|t| std::ptr::eq(*t, ty)) {
                types.push(ty);
            }
        }
        types
    }

    /// The knowns (inputs, and parameters with `initial="exact"`) that `v`'s
    /// initial value depends on, in table order. Panics on a name that is
    /// not a known of the table (a programming error every test catches).
    pub fn initial_dependencies(&self, v: &Variable<M>) -> Vec<&'static str> {
        let is_known = |k: &Variable<M>| {
            k.causality == Causality::Input
                || (k.causality == Causality::Parameter && k.effective_initial() == Some(Initial::Exact))
        };
        let check = |names: &[&str]| {
            for n in names {
                assert!(
                    self.by_name(n).is_some_and(is_known),
                    "{}: initial dependency {n} is not an input or exact parameter of the table",
                    v.name
                );
            }
        };
        match v.initial_dependencies {
            Dependencies::On(names) => {
                check(names);
                let mut out: Vec<&'static str> = self
                    .variables
                    .iter()
                    .filter(|k| names.contains(&k.name))
                    .map(|k| k.name)
                    .collect();
                out.dedup();
                out
            }
            Dependencies::AllKnownsExcept(names) => {
                check(names);
                self.variables
                    .iter()
                    .filter(|k| is_known(k) && !names.contains(&k.name))
                    .map(|k| k.name)
                    .collect()
            }
        }
    }

    /// Check a whole model against the table: every Real input and parameter
    /// finite and within its declared min/max, every Integer within its
    /// min/max and (Enumeration) one of its items, every Real output finite.
    /// What fmi2SetReal checks value by value, for a model that did not come
    /// through the setters (a restored FMU state), and what a model's
    /// fmi2ExitInitializationMode checks before it trusts its parameters.
    /// The message names the variable, its value and its range.
    pub fn check_values(&self, m: &M) -> Result<(), String> {
        let range = |v: &Variable<M>| match (v.min, v.max) {
            (Some(a), Some(b)) => format!(" (range [{a}, {b}])"),
            (Some(a), None) => format!(" (minimum {a})"),
            (None, Some(b)) => format!(" (maximum {b})"),
            (None, None) => String::new(),
        };
        let within = |v: &Variable<M>, x: f64| v.min.is_none_or(|a| x >= a) && v.max.is_none_or(|b| x <= b);
        for v in &self.variables {
            let known = matches!(v.causality, Causality::Input | Causality::Parameter);
            match &v.access {
                Access::Real { get, .. } => {
                    let x = get(m);
                    if !x.is_finite() || (known && !within(v, x)) {
                        return Err(format!("{} = {x} is out of its range{}", v.name, range(v)));
                    }
                }
                Access::Integer { get, .. } if known => {
                    let x = get(m);
                    if !within(v, f64::from(x)) {
                        return Err(format!("{} = {x} is out of its range{}", v.name, range(v)));
                    }
                }
                Access::Enumeration { ty, get, .. } if known => {
                    let x = get(m);
                    if ty.item(x).is_none() {
                        return Err(format!("{} = {x} is not an item of {}", v.name, ty.name));
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// 1-based index in ModelVariables (what ModelStructure refers to).
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name).map(|i| i + 1)
    }
}

/// Shorthand constructors so that a model's table reads like a table.
pub mod row {
    use super::*;

    /// A Real variable with the common fields; refine with struct update.
    #[allow(clippy::too_many_arguments)]
    pub fn real<M>(
        name: &'static str,
        vr: u32,
        causality: Causality,
        variability: Variability,
        unit: &'static str,
        description: &'static str,
        get: fn(&M) -> f64,
        set: Option<Setter<M, f64>>,
    ) -> Variable<M> {
        let display_unit = match unit {
            "rad" => Some("deg"),
            "rad/s" => Some("deg/s"),
            _ => None,
        };
        Variable {
            name,
            vr,
            causality,
            variability,
            initial: None,
            unit: Some(unit),
            display_unit,
            min: None,
            max: None,
            description,
            access: Access::Real { get, set, place: None },
            initial_dependencies: Dependencies::NONE,
        }
    }

    /// A Real parameter with an exact start (`initial="exact"`) and optional
    /// bounds, settable through `set` — the row every model's parameters
    /// share; `variability` is `Fixed` or `Tunable`.
    #[allow(clippy::too_many_arguments)]
    pub fn parameter<M>(
        name: &'static str,
        vr: u32,
        variability: Variability,
        unit: &'static str,
        (min, max): (Option<f64>, Option<f64>),
        description: &'static str,
        get: fn(&M) -> f64,
        set: Setter<M, f64>,
    ) -> Variable<M> {
        Variable {
            initial: Some(Initial::Exact),
            min,
            max,
            ..real(
                name,
                vr,
                Causality::Parameter,
                variability,
                unit,
                description,
                get,
                Some(set),
            )
        }
    }

    /// A continuous Real input with a setter.
    pub fn input<M>(
        name: &'static str,
        vr: u32,
        unit: &'static str,
        description: &'static str,
        get: fn(&M) -> f64,
        set: Setter<M, f64>,
    ) -> Variable<M> {
        real(
            name,
            vr,
            Causality::Input,
            Variability::Continuous,
            unit,
            description,
            get,
            Some(set),
        )
    }

    /// A continuous Real input stored in a plain field: `access` from
    /// [`real_field!`](crate::real_field), so that fmi2SetReal's common path
    /// writes the field directly.
    pub fn input_field<M>(
        name: &'static str,
        vr: u32,
        unit: &'static str,
        description: &'static str,
        access: Access<M>,
    ) -> Variable<M> {
        assert!(
            matches!(access, Access::Real { place: Some(_), .. }),
            "input {name}: input_field takes the access of real_field!"
        );
        Variable {
            access,
            ..real(
                name,
                vr,
                Causality::Input,
                Variability::Continuous,
                unit,
                description,
                |_| 0.0,
                None,
            )
        }
    }

    /// A continuous Real output whose initial value depends on `deps`.
    pub fn output<M>(
        name: &'static str,
        vr: u32,
        unit: &'static str,
        description: &'static str,
        get: fn(&M) -> f64,
        deps: impl Into<Dependencies>,
    ) -> Variable<M> {
        Variable {
            initial_dependencies: deps.into(),
            ..real(
                name,
                vr,
                Causality::Output,
                Variability::Continuous,
                unit,
                description,
                get,
                None,
            )
        }
    }

    /// A Boolean parameter (a switch) with an exact start; `variability`
    /// is `Fixed` or `Tunable`.
    pub fn boolean_parameter<M>(
        name: &'static str,
        vr: u32,
        variability: Variability,
        description: &'static str,
        get: fn(&M) -> bool,
        set: Setter<M, bool>,
    ) -> Variable<M> {
        Variable {
            name,
            vr,
            causality: Causality::Parameter,
            variability,
            initial: Some(Initial::Exact),
            unit: None,
            display_unit: None,
            min: None,
            max: None,
            description,
            access: Access::Boolean { get, set: Some(set) },
            initial_dependencies: Dependencies::NONE,
        }
    }

    /// An Integer parameter with an exact start and optional bounds;
    /// `variability` is `Fixed` or `Tunable`.
    pub fn integer_parameter<M>(
        name: &'static str,
        vr: u32,
        variability: Variability,
        (min, max): (Option<f64>, Option<f64>),
        description: &'static str,
        get: fn(&M) -> i32,
        set: Setter<M, i32>,
    ) -> Variable<M> {
        Variable {
            name,
            vr,
            causality: Causality::Parameter,
            variability,
            initial: Some(Initial::Exact),
            unit: None,
            display_unit: None,
            min,
            max,
            description,
            access: Access::Integer { get, set: Some(set) },
            initial_dependencies: Dependencies::NONE,
        }
    }

    /// Piecewise constant between communication points (the outputs of a
    /// sampled controller): `variability="discrete"`.
    pub fn discrete<M>(mut v: Variable<M>) -> Variable<M> {
        v.variability = Variability::Discrete;
        v
    }

    /// A rotor speed: shown in rpm by tools that honour display units.
    pub fn rpm<M>(mut v: Variable<M>) -> Variable<M> {
        v.display_unit = Some("rpm");
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct M {
        a: f64,
    }

    fn param(name: &'static str, vr: u32) -> Variable<M> {
        Variable {
            initial: Some(Initial::Exact),
            ..row::real(
                name,
                vr,
                Causality::Parameter,
                Variability::Fixed,
                "m",
                "p",
                |m: &M| m.a,
                Some(|m: &mut M, x| {
                    m.a = x;
                    Ok(())
                }),
            )
        }
    }

    fn table(extra: bool, deps: Dependencies) -> VariableTable<M> {
        let mut v = vec![
            row::input(
                "u",
                1,
                "m",
                "input",
                |m: &M| m.a,
                |m: &mut M, x| {
                    m.a = x;
                    Ok(())
                },
            ),
            param("p", 2),
            param("q", 3),
        ];
        if extra {
            v.push(param("added_later", 4));
        }
        v.push(row::output("y", 10, "m", "output", |m: &M| m.a, deps));
        VariableTable::new(v)
    }

    #[test]
    fn value_references_find_their_rows_dense_and_sparse() {
        // small references: the direct array; 4e9: the sorted list
        for vrs in [vec![7u32, 0, 3, 100], vec![7, 0, 4_000_000_000, 65_536]] {
            let index = VrIndex::new(&vrs);
            assert_eq!(
                matches!(index, VrIndex::Dense(_)),
                vrs.iter().all(|&v| v < VrIndex::DENSE_LIMIT)
            );
            for (row, &vr) in vrs.iter().enumerate() {
                assert_eq!(index.row(vr), Some(row), "vr {vr}");
            }
            for unknown in [1, 2, 99, 101, 65_535, u32::MAX] {
                assert_eq!(index.row(unknown), None, "vr {unknown}");
            }
        }
        let t = table(false, Dependencies::NONE);
        assert_eq!(t.by_vr(10).map(|v| v.name), Some("y"));
        assert!(t.by_vr(4).is_none());
    }

    #[test]
    #[should_panic(expected = "duplicate value reference 3")]
    fn a_duplicate_value_reference_is_refused() {
        VrIndex::new(&[1, 3, 2, 3]);
    }

    #[test]
    fn all_knowns_except_takes_in_a_parameter_added_later() {
        let deps = Dependencies::AllKnownsExcept(&["q"]);
        let t = table(false, deps);
        let y = t.by_name("y").unwrap();
        assert_eq!(t.initial_dependencies(y), ["u", "p"]);
        let t = table(true, deps);
        let y = t.by_name("y").unwrap();
        assert_eq!(t.initial_dependencies(y), ["u", "p", "added_later"]);
    }

    #[test]
    fn explicit_dependencies_come_in_table_order() {
        let t = table(true, Dependencies::On(&["q", "u"]));
        let y = t.by_name("y").unwrap();
        assert_eq!(t.initial_dependencies(y), ["u", "q"]);
    }

    #[test]
    #[should_panic(expected = "initial dependency nope is not an input or exact parameter")]
    fn an_unknown_name_is_a_programming_error() {
        let t = table(false, Dependencies::AllKnownsExcept(&["nope"]));
        let y = t.by_name("y").unwrap();
        let _ = t.initial_dependencies(y);
    }
}
