//! The binary form of the load map (docs/ARCHITECTURE.md §3.5):
//! JSON → binary → the same map bit for bit; every damaged file refused
//! with a message naming the file and the fault; and the parallel
//! generation the same, bit for bit, on any number of threads.

use rotor_aero::loadmap::{generate_with_threads, Axes, LoadMap, LoadMapFile};
use rotor_aero::loadmap_binary::{decode, encode, MAGIC};

/// A small but complete map: the paper's rotor on a 3 × 3 × 4 grid.
fn small_map() -> LoadMapFile {
    let axes = Axes {
        omega: vec![0.0, 600.0, 1200.0],
        v_inplane: vec![0.0, 10.0, 30.0],
        v_axial: vec![-15.0, -5.0, 5.0, 20.0],
    };
    generate_with_threads(&rotor_aero::paper_15x4(), &axes, 1.225, 2, &|_, _| {}).unwrap()
}

/// Every float of the axes, density and loads as its bit pattern (so that
/// −0.0 and 0.0, or two NaNs, are told apart: "the same map" means the
/// same bits, not equal values).
fn bits(f: &LoadMapFile) -> Vec<u64> {
    let a = &f.axes;
    let l = &f.loads;
    std::iter::once(&f.reference_density)
        .chain(&a.omega)
        .chain(&a.v_inplane)
        .chain(&a.v_axial)
        .chain(&l.thrust)
        .chain(&l.h_force)
        .chain(&l.side_force)
        .chain(&l.torque)
        .chain(&l.roll_moment)
        .chain(&l.pitch_moment)
        .map(|x| x.to_bits())
        .collect()
}

fn round_trip_is_bit_identical(json_file: &LoadMapFile) {
    // through the JSON text, as the package step does (read the JSON, encode)
    let from_json = LoadMapFile::from_json(&json_file.to_json(), "map.json").unwrap();
    let bytes = encode(&from_json).unwrap();
    let back = decode(&bytes, "map.bin").unwrap();
    assert_eq!(bits(&back), bits(json_file));
    assert_eq!(back, *json_file, "metadata differs");
    // what the plant does with either form gives the same loads, bit for bit
    let via_json = LoadMap::from_file(&from_json, "map.json").unwrap();
    let via_bin = LoadMap::from_file(&LoadMapFile::from_bytes(&bytes, "map.bin").unwrap(), "map.bin").unwrap();
    for k in 0..500u32 {
        let s = |m: u32, lo: f64, hi: f64| lo + (hi - lo) * ((k * m) % 499) as f64 / 498.0;
        let x = (s(7, -10.0, 1300.0), s(13, -1.0, 32.0), s(29, -16.0, 21.0));
        let (a, ca) = via_json.lookup(x.0, x.1, x.2, 1.1);
        let (b, cb) = via_bin.lookup(x.0, x.1, x.2, 1.1);
        assert_eq!(ca, cb);
        let l = |r: rotor_aero::RotorLoads| {
            [
                r.thrust,
                r.h_force,
                r.side_force,
                r.torque,
                r.roll_moment,
                r.pitch_moment,
            ]
            .map(f64::to_bits)
        };
        assert_eq!(l(a), l(b), "{x:?}");
    }
    // and the blade-element model rebuilt from the metadata is the same
    assert_eq!(
        format!("{:?}", from_json.rotor().unwrap()),
        format!("{:?}", back.rotor().unwrap())
    );
}

#[test]
fn a_small_map_round_trips_json_to_binary_bit_for_bit() {
    round_trip_is_bit_identical(&small_map());
}

/// The default map (the cache `cargo xtask package` keeps; generated here
/// when it is stale).
#[test]
fn the_default_map_round_trips_json_to_binary_bit_for_bit() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/loadmap");
    let file = rotor_aero::default_loadmap_cached(&dir).unwrap();
    round_trip_is_bit_identical(&file);
    // compact: the tables are 8 bytes a value (the JSON spends about 19)
    let bin = encode(&file).unwrap().len();
    let json = file.to_json().len();
    assert!(bin * 2 < json, "binary {bin} bytes, JSON {json}");
}

/// Re-seal a modified file with a valid checksum (to reach the checks
/// behind the checksum).
fn reseal(mut b: Vec<u8>) -> Vec<u8> {
    let n = b.len() - 4;
    let crc = crc32(&b[..n]);
    b[n..].copy_from_slice(&crc.to_le_bytes());
    b
}

/// CRC-32 (IEEE), bitwise: an independent implementation of the
/// documented checksum.
fn crc32(data: &[u8]) -> u32 {
    let mut c = !0u32;
    for &b in data {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 { (c >> 1) ^ 0xedb8_8320 } else { c >> 1 };
        }
    }
    !c
}

fn refused(bytes: &[u8], expected: &str) {
    let e = LoadMapFile::from_bytes(bytes, "bad.bin")
        .and_then(|f| LoadMap::from_file(&f, "bad.bin").map(|_| ()))
        .unwrap_err();
    assert!(
        e.contains("bad.bin") && e.contains(expected),
        "wanted '{expected}': {e}"
    );
}

#[test]
fn damaged_binary_maps_are_refused_naming_the_file_and_the_fault() {
    let good = encode(&small_map()).unwrap();
    // the documented checksum, computed independently
    let n = good.len() - 4;
    assert_eq!(u32::from_le_bytes(good[n..].try_into().unwrap()), crc32(&good[..n]));
    assert!(LoadMapFile::from_bytes(&good, "good.bin").is_ok());

    // truncated anywhere: header, axes, metadata, tables, checksum
    for len in [8, 12, 39, 43, 44, 100, good.len() / 2, good.len() - 5, good.len() - 1] {
        refused(&good[..len], "truncated");
    }
    // trailing bytes
    let mut long = good.clone();
    long.extend_from_slice(&[0; 8]);
    refused(&long, "over-long");
    // a flipped bit anywhere behind the header's sizes
    for at in [40, 100, good.len() / 2, good.len() - 20, good.len() - 2] {
        let mut b = good.clone();
        b[at] ^= 0x10;
        refused(&b, "checksum mismatch");
    }
    // another magic (a binary file of some other kind)
    let mut b = good.clone();
    b[..8].copy_from_slice(b"PK\x03\x04zzzz");
    refused(&b, "are not the magic");
    // another version, checksum valid
    let mut b = good.clone();
    b[8..12].copy_from_slice(&7u32.to_le_bytes());
    refused(&reseal(b), "binary format version 7 is not supported");
    // huge counts are refused by the size check, before any allocation
    // (and, read from a file, before its body is read)
    let mut b = good.clone();
    b[12..24].copy_from_slice(&[0xff; 12]);
    refused(&b, "its header declares");
    let mut b = good.clone();
    b[24..32].copy_from_slice(&u64::MAX.to_le_bytes());
    refused(&b, "its header declares");
    // sealed but wrong inside: the JSON form's validation applies
    let nan_at = good.len() - 4 - 8; // the last pitching moment
    let mut b = good.clone();
    b[nan_at..nan_at + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    refused(&reseal(b), "loads.pitch_moment[35] is not a finite number");
    let mut b = good.clone();
    b[40 + 8..40 + 16].copy_from_slice(&0.0f64.to_le_bytes()); // omega[1] = omega[0]
    refused(&reseal(b), "omega is not strictly increasing");
    let meta_at = 40 + 8 * (3 + 3 + 4);
    let mut b = good.clone();
    b[meta_at] = b'[';
    refused(&reseal(b), "metadata is not valid");
    // neither form
    refused(b"\x00\x01\x02\x03garbage!", "neither the binary form");
    refused(&MAGIC[..5], "truncated");
}

/// Cut, flipped and overwritten binary files: every one an `Err` naming
/// the file (or, for the unchanged file, `Ok`), never a panic.
#[test]
fn random_damage_to_a_binary_map_is_an_error_never_a_panic() {
    let good = encode(&small_map()).unwrap();
    let mut state = 0x5eed_u64;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 33) as usize
    };
    for case in 0..2000 {
        let mut b = good.clone();
        match case % 3 {
            0 => b.truncate(next() % good.len()),
            1 => {
                let at = next() % b.len();
                b[at] ^= 1 << (next() % 8);
            }
            _ => {
                let at = next() % 40;
                b[at] = next() as u8;
            }
        }
        let r = std::panic::catch_unwind(|| {
            LoadMapFile::from_bytes(&b, "fuzz.bin").and_then(|f| LoadMap::from_file(&f, "fuzz.bin").map(|_| ()))
        });
        match r {
            Ok(Ok(())) => assert_eq!(b, good, "case {case}: a damaged file was accepted"),
            Ok(Err(e)) => assert!(e.contains("fuzz.bin"), "case {case}: {e}"),
            Err(_) => panic!("case {case}: the reader panicked"),
        }
    }
}

/// The generation's result does not depend on the number of threads (nor
/// on the run): the same bits on 1, 2 and 5 threads, twice.
#[test]
fn parallel_generation_is_bit_identical_to_serial_and_deterministic() {
    let axes = Axes {
        omega: vec![0.0, 150.0, 400.0, 600.0, 800.0, 1200.0],
        v_inplane: vec![0.0, 6.0, 30.0],
        v_axial: vec![-15.0, -3.0, 0.0, 2.0, 20.0],
    };
    let rotor = rotor_aero::paper_15x4();
    let run = |threads| generate_with_threads(&rotor, &axes, 1.225, threads, &|_, _| {}).unwrap();
    let serial = run(1);
    for threads in [2, 5, 2] {
        let parallel = run(threads);
        assert_eq!(bits(&parallel), bits(&serial), "{threads} threads");
        assert_eq!(parallel, serial);
    }
}
