//! fmi2SetReal is all or nothing, with its bookkeeping on the stack (up to
//! `SET_INLINE` values, what every master's per-step set takes) and on the
//! heap beyond: a value refused by a check (type, causality, finiteness,
//! bounds) changes nothing, and a value refused by the model's own setter
//! puts back the values the same call had already written. The messages
//! name the variable, its value reference and the fault, the same for both
//! sizes. Inputs stored in plain fields (`real_field!`), which the common
//! path writes directly, obey the same rules.

mod common;

use std::path::Path;
use std::sync::OnceLock;

use fmi_export::fmi2::ffi;
use fmi_export::fmi2::types::fmi2Status::{self, fmi2Error, fmi2OK};
use fmi_export::fmi2::SET_INLINE;
use fmi_export::logging::ModelLog;
use fmi_export::variables::{row, Causality, Variability, Variable};
use fmi_export::{real_field, FmuModel, Interface};

/// More inputs than the stack arrays hold, so both sizes are exercised.
const N: usize = 30;

/// A model whose inputs refuse the value 13 in their setter (a fault the
/// export layer's checks cannot see before writing).
#[derive(Clone, Default)]
struct Picky {
    x: [f64; N],
    y: f64,
    /// Inputs in plain fields (vr 401–403, range [−100, 100]).
    z: [f64; 3],
}

const NAMES: [&str; N] = [
    "x0", "x1", "x2", "x3", "x4", "x5", "x6", "x7", "x8", "x9", "x10", "x11", "x12", "x13", "x14", "x15", "x16", "x17",
    "x18", "x19", "x20", "x21", "x22", "x23", "x24", "x25", "x26", "x27", "x28", "x29",
];

fn get_x<const I: usize>(m: &Picky) -> f64 {
    m.x[I]
}

fn set_x<const I: usize>(m: &mut Picky, x: f64) -> Result<(), String> {
    if x == 13.0 {
        return Err("13 is unlucky".to_owned());
    }
    m.x[I] = x;
    Ok(())
}

fn input<const I: usize>() -> Variable<Picky> {
    Variable {
        min: Some(-100.0),
        max: Some(100.0),
        ..row::real(
            NAMES[I],
            I as u32 + 1,
            Causality::Input,
            Variability::Continuous,
            "m",
            "input",
            get_x::<I>,
            Some(set_x::<I>),
        )
    }
}

impl FmuModel for Picky {
    const MODEL_IDENTIFIER: &'static str = "Picky";
    const DESCRIPTION: &'static str = "test model";
    fn interface() -> &'static Interface<Self> {
        static CELL: OnceLock<Interface<Picky>> = OnceLock::new();
        CELL.get_or_init(|| {
            let mut v = vec![
                input::<0>(),
                input::<1>(),
                input::<2>(),
                input::<3>(),
                input::<4>(),
                input::<5>(),
                input::<6>(),
                input::<7>(),
                input::<8>(),
                input::<9>(),
                input::<10>(),
                input::<11>(),
                input::<12>(),
                input::<13>(),
                input::<14>(),
                input::<15>(),
                input::<16>(),
                input::<17>(),
                input::<18>(),
                input::<19>(),
                input::<20>(),
                input::<21>(),
                input::<22>(),
                input::<23>(),
                input::<24>(),
                input::<25>(),
                input::<26>(),
                input::<27>(),
                input::<28>(),
                input::<29>(),
            ];
            for (i, name) in ["z0", "z1", "z2"].into_iter().enumerate() {
                let access = match i {
                    0 => real_field!(|m: &Picky| m.z[0], |m: &mut Picky| m.z[0]),
                    1 => real_field!(|m: &Picky| m.z[1], |m: &mut Picky| m.z[1]),
                    _ => real_field!(|m: &Picky| m.z[2], |m: &mut Picky| m.z[2]),
                };
                v.push(Variable {
                    min: Some(-100.0),
                    max: Some(100.0),
                    ..row::input_field(name, 401 + i as u32, "m", "plain input", access)
                });
            }
            v.push(row::real(
                "y",
                100,
                Causality::Output,
                Variability::Continuous,
                "m",
                "output",
                |m: &Picky| m.y,
                None,
            ));
            v.push(row::real(
                "p",
                200,
                Causality::Parameter,
                Variability::Fixed,
                "m",
                "fixed parameter",
                |m: &Picky| m.y,
                Some(|m: &mut Picky, x| {
                    m.y = x;
                    Ok(())
                }),
            ));
            v.push(row::boolean_parameter(
                "b",
                300,
                Variability::Tunable,
                "a Boolean",
                |_: &Picky| false,
                |_: &mut Picky, _| Ok(()),
            ));
            common::test_interface(v, &Picky::default())
        })
    }
    fn instantiate(_: Option<&Path>, _: &mut dyn ModelLog) -> Result<Self, String> {
        Ok(Picky::default())
    }
    fn exit_initialization(&mut self, _: f64, _: &mut dyn ModelLog) -> Result<(), String> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &mut dyn ModelLog) -> Result<(), String> {
        Ok(())
    }
    type State = Vec<f64>;
    fn save_state(&self) -> Vec<f64> {
        self.x.iter().chain(&self.z).copied().collect()
    }
    fn restore_state(&mut self, x: Vec<f64>) -> Result<(), String> {
        self.x.copy_from_slice(&x[..N]);
        self.z.copy_from_slice(&x[N..]);
        Ok(())
    }
}

type F = common::Fmu<Picky>;

/// An initialized instance (no resources: the model reads none).
fn running() -> F {
    let f = F::try_new("picky", &Picky::interface().guid, None, false)
        .0
        .expect("instantiates");
    f.init(0.0);
    f
}

fn set(f: &F, vrs: &[u32], values: &[f64]) -> fmi2Status {
    assert_eq!(vrs.len(), values.len());
    unsafe { ffi::set_real::<Picky>(f.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
}

fn inputs(f: &F, n: usize) -> Vec<f64> {
    (0..n).map(|i| f.get_real(NAMES[i])).collect()
}

/// The value references of the first `n` inputs.
fn first(n: usize) -> Vec<u32> {
    (1..=n as u32).collect()
}

// 16 (the autopilot's inputs) fit on the stack; N values do not, so the
// tests below cover both sizes.
const _: () = assert!(16 <= SET_INLINE && SET_INLINE < N);

#[test]
fn a_whole_call_is_applied_in_order_for_both_sizes() {
    for n in [1, 7, SET_INLINE, SET_INLINE + 1, N] {
        let f = running();
        let values: Vec<f64> = (0..n).map(|i| i as f64 + 0.5).collect();
        assert_eq!(set(&f, &first(n), &values), fmi2OK, "{n}: {}", f.last_error());
        assert_eq!(inputs(&f, n), values, "{n} values");
    }
    // the same variable twice in one call: the later value wins
    let f = running();
    assert_eq!(set(&f, &[1, 1], &[2.0, 3.0]), fmi2OK);
    assert_eq!(f.get_real("x0"), 3.0);
}

#[test]
fn a_setters_refusal_puts_back_what_the_call_had_written() {
    // the refusal at the last value: every earlier one was written first
    for n in [2, 16, SET_INLINE, SET_INLINE + 1, N] {
        let f = running();
        let mut values: Vec<f64> = (0..n).map(|i| i as f64 + 0.25).collect();
        values[n - 1] = 13.0;
        assert_eq!(set(&f, &first(n), &values), fmi2Error, "{n}");
        let e = f.last_error();
        let bad = NAMES[n - 1];
        assert!(
            e.contains(&format!("'{bad}' (vr {n}): 13 is unlucky")) && e.contains("fmi2SetReal"),
            "{n}: {e}"
        );
        // the instance is in the Error state, whose values can still be read
        assert_eq!(inputs(&f, n), vec![0.0; n], "{n}: nothing changed");
    }
    // a variable set twice before the refusal gets its value from before the call
    let f = running();
    assert_eq!(set(&f, &[1], &[4.0]), fmi2OK);
    assert_eq!(set(&f, &[1, 1, 2], &[5.0, 6.0, 13.0]), fmi2Error);
    assert_eq!(f.get_real("x0"), 4.0);
}

#[test]
fn a_value_refused_by_a_check_changes_nothing_and_names_the_fault() {
    let cases: [(u32, f64, &str); 6] = [
        (999, 1.0, "unknown value reference 999"),
        (100, 1.0, "cannot set 'y' (vr 100): it is an output"),
        (200, 1.0, "cannot set 'p' (vr 200): it is a fixed parameter"),
        (300, 1.0, "'b' (vr 300) is a Boolean, not a Real"),
        (3, f64::NAN, "'x2' (vr 3): value NaN is not finite"),
        (3, 100.5, "'x2' (vr 3): value 100.5 is above the maximum 100"),
    ];
    for (bad_vr, bad_value, message) in cases {
        for n in [4, N] {
            let f = running();
            let mut vrs = first(n);
            let mut values: Vec<f64> = (0..n).map(|i| i as f64 + 1.0).collect();
            // the faulty value last, so all the others would pass
            vrs[n - 1] = bad_vr;
            values[n - 1] = bad_value;
            assert_eq!(set(&f, &vrs, &values), fmi2Error, "{message} ({n} values)");
            let e = f.last_error();
            assert!(e.contains(message), "{n} values: {e}");
            assert_eq!(inputs(&f, n - 1), vec![0.0; n - 1], "{message}: nothing changed");
        }
    }
}

/// The plain fields' inputs (vr 401–403).
fn plain(f: &F) -> [f64; 3] {
    ["z0", "z1", "z2"].map(|n| f.get_real(n))
}

/// A call of plain fields only is stored in order (the later of two values
/// for one variable wins); mixed with setter-backed inputs it is applied
/// through the setters, and a setter's refusal puts the plain fields back
/// too.
#[test]
fn plain_fields_are_stored_in_order_and_put_back_with_the_rest() {
    let f = running();
    assert_eq!(set(&f, &[401, 402, 403, 401], &[1.0, 2.0, 3.0, 4.0]), fmi2OK);
    assert_eq!(plain(&f), [4.0, 2.0, 3.0]);
    assert_eq!(set(&f, &[401, 1, 403], &[7.0, 8.0, 9.0]), fmi2OK);
    assert_eq!((plain(&f), f.get_real("x0")), ([7.0, 2.0, 9.0], 8.0));
    assert_eq!(set(&f, &[402, 403, 1, 2], &[-1.0, -2.0, 5.0, 13.0]), fmi2Error);
    assert!(
        f.last_error().contains("'x1' (vr 2): 13 is unlucky"),
        "{}",
        f.last_error()
    );
    assert_eq!((plain(&f), f.get_real("x0")), ([7.0, 2.0, 9.0], 8.0), "nothing changed");
}

/// A plain field's value refused by a check (finiteness, bounds) changes
/// nothing, in a call of plain fields only, and the message names it.
#[test]
fn a_plain_fields_refused_value_changes_nothing_and_names_the_fault() {
    for (bad, message) in [
        (f64::NAN, "'z2' (vr 403): value NaN is not finite"),
        (f64::INFINITY, "'z2' (vr 403): value inf is not finite"),
        (-100.5, "'z2' (vr 403): value -100.5 is below the minimum -100"),
    ] {
        let f = running();
        assert_eq!(set(&f, &[401, 402, 403], &[1.0, 2.0, bad]), fmi2Error, "{message}");
        let e = f.last_error();
        assert!(e.contains(message), "{e}");
        assert_eq!(plain(&f), [0.0; 3], "{message}: nothing changed");
    }
}
