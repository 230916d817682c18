//! A structure-aware fuzzer of the load-map reader: a valid map
//! file is mutated field by field — numbers replaced by hostile values,
//! arrays emptied, truncated or grown, counts made huge, types changed —
//! and every mutant goes through what fmi2Instantiate does with a map file:
//! parse, validate, build the lookup table and rebuild the blade-element
//! model from the metadata. Every mutant must come back as `Ok` or as `Err`
//! naming the file; none may panic, and none may allocate from an unchecked
//! size (a huge count is refused before it is used). Seeded and
//! deterministic: a failing case prints its seed and index.

use rotor_aero::loadmap::{Axes, LoadMap, LoadMapFile};
use serde_json::Value;

/// splitmix64: a small, well-mixed, reproducible generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// A small but complete map: the paper's rotor on a 3 × 3 × 4 grid.
fn small_map() -> LoadMapFile {
    let axes = Axes {
        omega: vec![0.0, 600.0, 1200.0],
        v_inplane: vec![0.0, 10.0, 30.0],
        v_axial: vec![-15.0, -5.0, 5.0, 20.0],
    };
    rotor_aero::loadmap::generate(&rotor_aero::paper_15x4(), &axes, 1.225, &|_, _| {}).unwrap()
}

/// Every path to a leaf or container of the JSON tree (object keys and
/// array indices; long arrays contribute their first, middle and last).
fn paths(v: &Value, here: Vec<String>, out: &mut Vec<Vec<String>>) {
    out.push(here.clone());
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let mut p = here.clone();
                p.push(k.clone());
                paths(x, p, out);
            }
        }
        Value::Array(a) if !a.is_empty() => {
            let mut picks = vec![0, a.len() / 2, a.len() - 1];
            picks.dedup();
            for i in picks {
                let mut p = here.clone();
                p.push(i.to_string());
                paths(&a[i], p, out);
            }
        }
        _ => {}
    }
}

/// The node at `path`, if an earlier mutation of the same case left it.
fn at<'a>(v: &'a mut Value, path: &[String]) -> Option<&'a mut Value> {
    path.iter().try_fold(v, |v, k| match v {
        Value::Object(m) => m.get_mut(k),
        Value::Array(a) => k.parse::<usize>().ok().and_then(|i| a.get_mut(i)),
        _ => None,
    })
}

fn mutate(node: &mut Value, rng: &mut Rng) {
    let hostile = [
        Value::from(1e300),
        Value::from(-1e300),
        Value::from(5e-324),
        Value::from(0),
        Value::from(-1),
        Value::from(u64::MAX),
        Value::from(1_000_000_000_000_000u64),
        Value::from(i64::MIN),
        Value::Null,
        Value::from(""),
        Value::from("x".repeat(10_000)),
        Value::Bool(true),
        Value::Array(vec![]),
        Value::Object(Default::default()),
    ];
    match (rng.below(4), node.as_array_mut()) {
        (0, Some(a)) if !a.is_empty() => a.truncate(rng.below(a.len())),
        (1, Some(a)) if !a.is_empty() => {
            let x = a[0].clone();
            a.extend(std::iter::repeat_n(x, 1 + rng.below(5)));
        }
        (2, Some(a)) if !a.is_empty() => {
            let i = rng.below(a.len());
            a.swap(0, i);
        }
        _ => *node = hostile[rng.below(hostile.len())].clone(),
    }
}

#[test]
fn mutated_map_files_are_refused_or_accepted_never_a_panic() {
    let base = serde_json::to_value(small_map()).unwrap();
    let mut all = Vec::new();
    paths(&base, Vec::new(), &mut all);
    let seed = 0x005e_ed15;
    let mut rng = Rng(seed);
    let (mut accepted, mut refused) = (0, 0);
    for case in 0..3000 {
        let mut v = base.clone();
        for _ in 0..1 + rng.below(3) {
            let p = &all[rng.below(all.len())];
            if let Some(node) = at(&mut v, p) {
                mutate(node, &mut rng);
            }
        }
        let text = v.to_string();
        let outcome = std::panic::catch_unwind(|| {
            // what the plant's RotorAero::from_file does: the map's errors
            // name the file themselves, the model's get it prefixed
            let (map, file) = LoadMap::from_json(&text, "mutant.json")?;
            file.rotor().map_err(|e| format!("load map mutant.json: {e}"))?;
            // a lookup anywhere, inside and outside the envelope, is finite
            for (o, vip, vax) in [(600.0, 5.0, 0.0), (-1.0, 1e9, -1e9), (f64::MAX, 0.0, f64::MIN)] {
                let (l, _) = map.lookup(o, vip, vax, 1.225);
                let all = [
                    l.thrust,
                    l.h_force,
                    l.side_force,
                    l.torque,
                    l.roll_moment,
                    l.pitch_moment,
                ];
                if all.iter().any(|x| !x.is_finite()) {
                    return Err(format!("NON-FINITE lookup at ({o}, {vip}, {vax}): {l:?}"));
                }
            }
            Ok::<(), String>(())
        });
        match outcome {
            Ok(Ok(())) => accepted += 1,
            Ok(Err(e)) => {
                assert!(
                    e.contains("mutant.json") && !e.contains("NON-FINITE"),
                    "case {case} (seed {seed:#x}): {e}"
                );
                refused += 1;
            }
            Err(_) => panic!(
                "case {case} (seed {seed:#x}) panicked on the mutant:\n{}",
                &text[..text.len().min(2000)]
            ),
        }
    }
    println!("3000 mutants: {accepted} accepted, {refused} refused with a message");
    assert!(
        refused > 1000,
        "the mutations should mostly break the file ({refused} refused)"
    );
}

/// A count from the file that would size an allocation is refused before it
/// is used (an allocation failure aborts the host; catch_unwind cannot).
#[test]
fn huge_counts_are_refused_before_allocation() {
    let mut file = small_map();
    file.radial_stations = usize::MAX / 2;
    let e = file.rotor().unwrap_err();
    assert!(e.contains("exceeds"), "{e}");
    let mut file = small_map();
    file.azimuth_stations = 1 << 40;
    assert!(file.rotor().unwrap_err().contains("exceeds"));
}

/// A load-map file larger than `MAX_FILE_BYTES` is refused from its size,
/// before a byte of it is read (a sparse file: nothing is written to disk).
#[test]
fn an_oversized_file_is_refused_before_it_is_read() {
    let dir = std::env::temp_dir().join(format!("loadmap-oversized-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("huge.json");
    let f = std::fs::File::create(&path).unwrap();
    f.set_len(LoadMapFile::MAX_FILE_BYTES + 1).unwrap();
    drop(f);
    let e = LoadMapFile::read(&path).unwrap_err();
    std::fs::remove_file(&path).unwrap();
    assert!(e.contains("huge.json") && e.contains("more than"), "{e}");
    // the bounded reader still reads an ordinary map, byte for byte
    let small = dir.join("small.json");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(&small, small_map().to_json()).unwrap();
    let back = LoadMapFile::read(&small);
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(back.unwrap().to_json(), small_map().to_json());
}
