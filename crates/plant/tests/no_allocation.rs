//! A master's communication step through the export layer allocates
//! nothing (no allocation per step): fmi2SetReal of the seven
//! inputs, fmi2DoStep and fmi2GetReal of ten outputs, counted by a global
//! allocator that counts this thread's allocations, for each rotor model
//! that flies without a per-call model solution (quadratic and load map).
//! The blade-element model allocates nothing per step by design either, but
//! is not part of this guarantee.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use fmi_export::fmi2::ffi;
use fmi_export::fmi2::types::fmi2Status::fmi2OK;
use quadrotor_plant::Quadrotor;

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

type F = common::Fmu<Quadrotor>;

#[test]
fn a_communication_step_allocates_nothing() {
    let inputs: Vec<u32> = conventions::wiring::ROTOR_COMMANDS
        .into_iter()
        .chain(conventions::wiring::WIND)
        .map(F::vr)
        .collect();
    let outputs: Vec<u32> = conventions::wiring::MEASUREMENTS.map(F::vr).to_vec();
    for model in [1, 2] {
        let f = F::new();
        let vr = F::vr("rotor_model");
        assert_eq!(unsafe { ffi::set_integer::<Quadrotor>(f.c, &vr, 1, &model) }, fmi2OK);
        f.init(0.0);
        let omega = f.get_real("omega_1");
        // a gust and unequal commands, so that every branch of the step runs
        let u = [omega + 5.0, omega - 5.0, omega + 3.0, omega - 3.0, 2.0, -1.0, 0.5];
        let mut y = [0.0; 10];
        let mut t = 0.0;
        let mut step = |t: &mut f64| unsafe {
            assert_eq!(ffi::set_real::<Quadrotor>(f.c, inputs.as_ptr(), 7, u.as_ptr()), fmi2OK);
            assert_eq!(ffi::do_step::<Quadrotor>(f.c, *t, 1e-3, 1), fmi2OK);
            assert_eq!(
                ffi::get_real::<Quadrotor>(f.c, outputs.as_ptr(), 10, y.as_mut_ptr()),
                fmi2OK
            );
            *t += 1e-3;
        };
        step(&mut t); // the first step may initialize lazily held things
        let before = allocations();
        for _ in 0..1000 {
            step(&mut t);
        }
        let during = allocations() - before;
        assert_eq!(during, 0, "rotor_model {model}: {during} allocations in 1000 steps");
        assert!(y.iter().all(|v| v.is_finite()));
    }
}
