//! The hostile pools the generator draws arguments from: Reals (NaN with
//! any payload, ±∞, ±10³⁰⁰, subnormals, ±0), Integers (the extremes, off by
//! one from the start value), Booleans that are neither 0 nor 1, strings
//! (format directives, `..`, absolute paths, URIs, 10 kB, the hostile files
//! of [`crate::files`]), value references the model does not have, step
//! sizes from 10⁻⁶ s to 10⁶ s and the invalid ones.
//!
//! Every draw's order is part of the generator's output: a change here
//! changes every case of every seed (and so every reproducer printed
//! before it).

use cosim::{ScalarVariable, VarType};

use super::call::{NullArg, Slot, Text};
use super::rng::Rng;
use super::Target;
use crate::files;

pub(super) fn hostile_real(r: &mut Rng) -> f64 {
    const POOL: [f64; 22] = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e300,
        -1e300,
        f64::MAX,
        f64::MIN,
        f64::MIN_POSITIVE,
        5e-324,
        -5e-324,
        1e-310,
        0.0,
        -0.0,
        1.0,
        -1.0,
        1e-9,
        1e9,
        -1e9,
        0.5,
        2.0,
        1e-300,
        1e30,
    ];
    if r.chance(0.1) {
        // a NaN with another payload and sign
        return f64::from_bits(0x7FF0_0000_0000_0001 | (r.next_u64() & 0x800F_FFFF_FFFF_FFFF));
    }
    *r.pick(&POOL)
}

fn start_of(v: Option<&ScalarVariable>) -> f64 {
    v.and_then(|v| v.start.as_deref())
        .and_then(|s| s.trim().parse::<f64>().ok())
        .unwrap_or(0.0)
}

pub(super) fn real_value(r: &mut Rng, v: Option<&ScalarVariable>) -> f64 {
    let start = start_of(v);
    match r.below(10) {
        0..=3 => {
            // near the start value: deep into the valid regime
            let scale = if start == 0.0 { 1.0 } else { start.abs() };
            start + scale * (r.unit() - 0.5) * r.pick(&[1e-6, 1e-3, 0.1, 1.0, 10.0])
        }
        4 => start,
        5 => (r.unit() - 0.5) * r.log_uniform(-6.0, 6.0),
        _ => hostile_real(r),
    }
}

pub(super) fn integer_value(r: &mut Rng, v: Option<&ScalarVariable>) -> i32 {
    let start = start_of(v) as i32;
    match r.below(8) {
        0 | 1 => start,
        2 => start.wrapping_add(r.range(0, 4) as i32 - 2),
        3 => r.next_u64() as i32,
        _ => *r.pick(&[
            0,
            1,
            -1,
            2,
            3,
            4,
            5,
            100,
            i32::MIN,
            i32::MAX,
            i32::MIN + 1,
            i32::MAX - 1,
        ]),
    }
}

pub(super) fn boolean_value(r: &mut Rng) -> i32 {
    if r.chance(0.7) {
        r.below(2) as i32
    } else {
        *r.pick(&[2, -1, 255, i32::MIN, i32::MAX])
    }
}

pub(super) fn text(r: &mut Rng, v: Option<&ScalarVariable>) -> Text {
    const POOL: [&str; 17] = [
        "",
        "../x",
        "/etc/passwd",
        "loadmap_15x4.json",
        "./loadmap_15x4.json",
        "nonexistent.json",
        "README.txt",
        "a/../../b",
        "..",
        "/",
        "%s%n%s%n%p%x",
        "#r1#",
        "file:///etc/passwd",
        "C:\\Windows\\x",
        "loadmap_15x4.json/",
        "\u{1F681}",
        " ",
    ];
    match r.below(16) {
        12 | 13 => Text::Bytes(r.pick(&files::IN_RESOURCES).as_bytes().to_vec()),
        14 => Text::Bytes(r.pick(&files::ABSOLUTE).as_bytes().to_vec()),
        15 => {
            let name: &&'static str = r.pick(&files::IN_RESOURCES);
            Text::Resource(name)
        }
        0 => Text::Null,
        1 => Text::Repeat(b'x', 10 * 1024),
        2 => Text::Repeat(b'/', r.range(1, 5000) as usize),
        3 => Text::Bytes(vec![0xFF, 0xFE, b'a', 0x80]),
        4 => Text::Bytes(
            v.and_then(|v| v.start.clone())
                .unwrap_or_default()
                .into_bytes()
                .into_iter()
                .filter(|&b| b != 0)
                .collect(),
        ),
        _ => Text::Bytes(r.pick(&POOL).as_bytes().to_vec()),
    }
}

/// A value reference for the API of `kind`: mostly one of the model's,
/// sometimes one it does not have.
fn vr(r: &mut Rng, t: &Target, kind: VarType) -> u32 {
    let valid: Vec<u32> = t.of(kind).map(|v| v.vr).collect();
    if !valid.is_empty() && r.chance(0.85) {
        return *r.pick(&valid);
    }
    let max = t.model.variables.iter().map(|v| v.vr).max().unwrap_or(0);
    let other: Vec<u32> = t
        .model
        .variables
        .iter()
        .filter(|v| v.kind.access() != kind.access())
        .map(|v| v.vr)
        .collect();
    match r.below(5) {
        0 => u32::MAX,
        1 => max + 1,
        2 if !other.is_empty() => *r.pick(&other),
        3 => r.next_u64() as u32,
        _ => r.below(max as u64 + 2) as u32,
    }
}

pub(super) fn vrs(r: &mut Rng, t: &Target, kind: VarType) -> Vec<u32> {
    let n = *r.pick(&[0usize, 1, 1, 1, 1, 2, 2, 3, 5, 8]);
    (0..n).map(|_| vr(r, t, kind)).collect()
}

pub(super) fn null_arg(r: &mut Rng) -> NullArg {
    match r.below(40) {
        0 => NullArg::Vr,
        1 => NullArg::Value,
        _ => NullArg::No,
    }
}

pub(super) fn slot(r: &mut Rng) -> Slot {
    if r.chance(0.1) {
        1
    } else {
        0
    }
}

pub(super) fn step_size(r: &mut Rng) -> f64 {
    match r.below(20) {
        0..=13 => r.log_uniform(-6.0, -1.0),
        14..=16 => r.log_uniform(-1.0, 6.0),
        _ => *r.pick(&[
            0.0,
            -0.0,
            -1e-3,
            -1.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            5e-324,
            1e300,
            f64::MAX,
        ]),
    }
}
