//! A master's communication step of the autopilot allocates nothing: the
//! sixteen inputs in one fmi2SetReal, fmi2DoStep, ten outputs in one
//! fmi2GetReal (what `cargo xtask bench` counts), through the export
//! layer's C-side functions, counted by a global allocator that counts this
//! thread's allocations. The export layer's set and get paths and the
//! controller's step are all on it.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use fmi_export::fmi2::ffi;
use fmi_export::fmi2::types::fmi2Status::fmi2OK;
use quadrotor_autopilot::Autopilot;

mod common;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; the counter is a const-initialized
// thread-local Cell, whose access does not allocate.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|n| n.set(n.get() + 1));
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.with(Cell::get)
}

type F = common::Fmu<Autopilot>;

const INPUTS: [&str; 16] = [
    "v_n",
    "v_e",
    "v_d",
    "p",
    "q",
    "r",
    "phi",
    "theta",
    "psi",
    "altitude",
    "u_ref",
    "v_ref",
    "climb_rate_ref",
    "psi_ref",
    "phi_ref",
    "theta_ref",
];

const OUTPUTS: [&str; 10] = [
    "omega_cmd_1",
    "omega_cmd_2",
    "omega_cmd_3",
    "omega_cmd_4",
    "phi_demand",
    "theta_demand",
    "altitude_hold",
    "u_phi",
    "u_theta",
    "u_psi",
];

#[test]
fn a_communication_step_allocates_nothing() {
    let inputs = INPUTS.map(F::vr);
    let outputs = OUTPUTS.map(F::vr);
    let f = F::new();
    f.init(0.0);
    // a flight: moving, tilted, climbing, turning
    let mut u = [
        2.0, -1.0, -0.5, 0.1, -0.05, 0.02, 0.1, -0.15, 0.3, 50.0, 3.0, 0.5, 1.0, 0.4, 0.0, 0.0,
    ];
    let mut y = [0.0; 10];
    let mut t = 0.0;
    let mut step = |t: &mut f64, u: &[f64; 16]| unsafe {
        assert_eq!(ffi::set_real::<Autopilot>(f.c, inputs.as_ptr(), 16, u.as_ptr()), fmi2OK);
        assert_eq!(ffi::do_step::<Autopilot>(f.c, *t, 1e-3, 1), fmi2OK);
        assert_eq!(
            ffi::get_real::<Autopilot>(f.c, outputs.as_ptr(), 10, y.as_mut_ptr()),
            fmi2OK
        );
        *t += 1e-3;
    };
    step(&mut t, &u); // the first step may initialize lazily held things
    let before = allocations();
    for k in 0..1000 {
        u[9] = 50.0 + 1e-3 * k as f64;
        step(&mut t, &u);
    }
    assert_eq!(allocations() - before, 0, "allocations in 1000 steps");
    assert!(y.iter().all(|x| x.is_finite()), "{y:?}");
}
