//! Cost of one 1 ms fmi2DoStep of Quadrotor.fmu through the C ABI: the
//! release `libQuadrotor.so` is loaded with dlopen and called through its
//! exported symbols, as an importer does. Run with `cargo xtask package && cargo bench -p quadrotor-fmu --bench do_step` (`cargo xtask bench` prints the speed table instead)
//! (which builds the library and the load map first). Targets: ≤ 1 µs per
//! step with the quadratic rotors, ≤ 1.5 µs with the load-map
//! rotors; the direct blade-element rotors are measured to show
//! the ratio that is the paper's reason for the maps. QuadrotorLinear.fmu's
//! step (`libQuadrotorLinear.so`, trimmed for hover on the same map) is
//! timed in the same run: the target is at least 3× faster
//! than the plant's with the load-map rotors.

use std::ffi::CString;
use std::os::raw::{c_int, c_void};
use std::path::PathBuf;

use criterion::{criterion_group, criterion_main, Criterion};
// the workspace's one set of FMI 2.0 function-pointer types, statuses as c_int
use cosim::library::{
    CallbackFunctions, FnDoStep as DoStep, FnFree as Free, FnInstantiate as Instantiate, FnSetInt, FnSetup as Setup,
    FnSimple as Simple,
};

/// `fmi2OK`.
const OK: c_int = 0;
use fmi_export::FmuModel;
use quadrotor_linear::QuadrotorLinear;
use quadrotor_plant::Quadrotor;

fn library(var: &str, file: &str) -> PathBuf {
    std::env::var_os(var).map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../target/release")
            .join(file)
    })
}

/// Value reference of `rotor_model` (crates/plant/src/interface.rs).
const VR_ROTOR_MODEL: u32 = 213;

/// The load map `cargo xtask package` generated (target/loadmap/).
fn resources_uri() -> CString {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/loadmap");
    CString::new(format!("file://{}", dir.display())).unwrap()
}

/// Time fmi2DoStep of 1 ms of the library `path` (GUID `guid`), its
/// `rotor_model` set to `model`, as `plant/<label>`.
fn bench_library(c: &mut Criterion, path: &PathBuf, guid: &str, model: c_int, label: &str) {
    // SAFETY: loading our own library, whose initialisers are Rust's.
    let lib = unsafe { libloading::Library::new(path) }
        .unwrap_or_else(|e| panic!("{}: {e} (run `cargo xtask package`, which builds it)", path.display()));
    let cb = CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut::<c_void>(),
    };
    let name = CString::new("bench").unwrap();
    let guid = CString::new(guid).unwrap();
    let resources = resources_uri();
    // SAFETY: the symbols have the FMI 2.0 signatures (checked against the
    // official headers by the C host test).
    unsafe {
        let instantiate: libloading::Symbol<Instantiate> = lib.get(b"fmi2Instantiate").unwrap();
        let setup: libloading::Symbol<Setup> = lib.get(b"fmi2SetupExperiment").unwrap();
        let enter: libloading::Symbol<Simple> = lib.get(b"fmi2EnterInitializationMode").unwrap();
        let exit: libloading::Symbol<Simple> = lib.get(b"fmi2ExitInitializationMode").unwrap();
        let set_integer: libloading::Symbol<FnSetInt> = lib.get(b"fmi2SetInteger").unwrap();
        let do_step: libloading::Symbol<DoStep> = lib.get(b"fmi2DoStep").unwrap();
        let free: libloading::Symbol<Free> = lib.get(b"fmi2FreeInstance").unwrap();
        let inst = instantiate(name.as_ptr(), 1, guid.as_ptr(), resources.as_ptr(), &cb, 0, 0);
        assert!(
            !inst.is_null(),
            "fmi2Instantiate failed (stale build, or no target/loadmap: run `cargo xtask package`)"
        );
        assert_eq!(set_integer(inst, &VR_ROTOR_MODEL, 1, &model), OK);
        assert_eq!(setup(inst, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(enter(inst), OK);
        assert_eq!(exit(inst), OK);
        let mut t = 0.0;
        let h = 1e-3;
        let mut group = c.benchmark_group("plant");
        if model == 3 {
            group.sample_size(10);
        }
        group.bench_function(label, |b| {
            b.iter(|| {
                let s = do_step(inst, t, h, 1);
                t += h;
                std::hint::black_box(s)
            })
        });
        group.finish();
        free(inst);
    }
}

fn bench(c: &mut Criterion) {
    let plant = library("QUADROTOR_SO", "libQuadrotor.so");
    let guid = &Quadrotor::interface().guid;
    for (model, label) in [
        (1, "doStep_1ms_quadratic"),
        (2, "doStep_1ms_loadmap"),
        (3, "doStep_1ms_blade_element"),
    ] {
        bench_library(c, &plant, guid, model, label);
    }
    // the same value reference: QuadrotorLinear.fmu has the plant's variables
    let linear = library("QUADROTOR_LINEAR_SO", "libQuadrotorLinear.so");
    bench_library(c, &linear, &QuadrotorLinear::interface().guid, 2, "doStep_1ms_linear");
}

criterion_group!(benches, bench);
criterion_main!(benches);
