//! Cost of one fmi2DoStep of Autopilot.fmu through the C ABI: the release
//! `libAutopilot.so` is loaded with dlopen and called through its exported
//! symbols, as an importer does. Run with `cargo xtask package` and `cargo bench -p quadrotor-fmu --bench autopilot_do_step` (which builds
//! the library first); the target is ≤ 0.3 µs per step.
//!
//! The inputs are those of a tilted, moving vehicle in velocity mode with
//! both enhancements on, so every law does its work (no shortcut through a
//! trivial hover); the integrals and filters evolve from step to step.
//! Only fmi2DoStep is timed (the master's fmi2SetReal/fmi2GetReal calls are
//! the export layer's cost, the same for every model).

use std::ffi::CString;
use std::os::raw::{c_int, c_void};
use std::path::PathBuf;

use criterion::{criterion_group, criterion_main, Criterion};
// the workspace's one set of FMI 2.0 function-pointer types, statuses as c_int
use cosim::library::{
    CallbackFunctions, FnDoStep as DoStep, FnFree as Free, FnInstantiate as Instantiate, FnSetInt,
    FnSetReal as SetReal, FnSetup as Setup, FnSimple as Simple,
};

/// `fmi2OK`.
const OK: c_int = 0;
use fmi_export::FmuModel;
use quadrotor_autopilot::Autopilot;

fn library() -> PathBuf {
    std::env::var_os("AUTOPILOT_SO")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/release/libAutopilot.so"))
}

fn vr(name: &str) -> u32 {
    Autopilot::interface()
        .table
        .by_name(name)
        .unwrap_or_else(|| panic!("{name}"))
        .vr
}

fn bench(c: &mut Criterion) {
    let path = library();
    // SAFETY: loading our own library, whose initialisers are Rust's.
    let lib = unsafe { libloading::Library::new(&path) }
        .unwrap_or_else(|e| panic!("{}: {e} (run `cargo xtask package`, which builds it)", path.display()));
    unsafe {
        let instantiate: libloading::Symbol<Instantiate> = lib.get(b"fmi2Instantiate").unwrap();
        let setup: libloading::Symbol<Setup> = lib.get(b"fmi2SetupExperiment").unwrap();
        let enter: libloading::Symbol<Simple> = lib.get(b"fmi2EnterInitializationMode").unwrap();
        let exit: libloading::Symbol<Simple> = lib.get(b"fmi2ExitInitializationMode").unwrap();
        let do_step: libloading::Symbol<DoStep> = lib.get(b"fmi2DoStep").unwrap();
        let set_real: libloading::Symbol<SetReal> = lib.get(b"fmi2SetReal").unwrap();
        let set_boolean: libloading::Symbol<FnSetInt> = lib.get(b"fmi2SetBoolean").unwrap();
        let free: libloading::Symbol<Free> = lib.get(b"fmi2FreeInstance").unwrap();
        let cb = CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut::<c_void>(),
        };
        let name = CString::new("bench").unwrap();
        let guid = CString::new(Autopilot::interface().guid.as_str()).unwrap();
        let inst = instantiate(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &cb, 0, 0);
        assert!(!inst.is_null(), "fmi2Instantiate failed (GUID of a stale build?)");
        assert_eq!(setup(inst, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(enter(inst), OK);
        let switches = [vr("enhanced_altitude"), vr("enhanced_azimuth")];
        assert_eq!(set_boolean(inst, switches.as_ptr(), 2, [1, 1].as_ptr()), OK);
        let names: Vec<&str> = conventions::wiring::MEASUREMENTS
            .into_iter()
            .chain(["u_ref", "v_ref", "psi_ref"])
            .collect();
        let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
        let values = [3.0, -1.0, 0.2, 0.05, -0.03, 0.02, 0.1, -0.15, 0.4, 50.0, 5.0, 1.0, 0.5];
        assert_eq!(set_real(inst, vrs.as_ptr(), vrs.len(), values.as_ptr()), OK);
        assert_eq!(exit(inst), OK);
        let mut t = 0.0;
        let h = 1e-3;
        c.bench_function("Autopilot fmi2DoStep 1 ms (C ABI, both enhancements)", |b| {
            b.iter(|| {
                let s = do_step(inst, t, h, 1);
                t += h;
                std::hint::black_box(s)
            })
        });
        free(inst);
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
