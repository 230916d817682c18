//! A panic inside a model never crosses the C boundary: the call returns
//! fmi2Fatal, the logger is told, and only fmi2FreeInstance is accepted.

mod common;

use std::path::Path;
use std::sync::OnceLock;

use fmi_export::fmi2::ffi;
use fmi_export::fmi2::types::fmi2Status;
use fmi_export::logging::ModelLog;
use fmi_export::variables::{row, Causality, Variability};
use fmi_export::{FmuModel, Interface};

/// A model whose step panics when its input is negative.
#[derive(Clone, Default)]
struct Fragile {
    u: f64,
}

impl FmuModel for Fragile {
    const MODEL_IDENTIFIER: &'static str = "Fragile";
    const DESCRIPTION: &'static str = "test model";
    fn interface() -> &'static Interface<Self> {
        static CELL: OnceLock<Interface<Fragile>> = OnceLock::new();
        CELL.get_or_init(|| {
            let u = row::real(
                "u",
                1,
                Causality::Input,
                Variability::Continuous,
                "m",
                "input",
                |m: &Fragile| m.u,
                Some(|m: &mut Fragile, x| {
                    m.u = x;
                    Ok(())
                }),
            );
            common::test_interface(vec![u], &Fragile::default())
        })
    }
    fn instantiate(_: Option<&Path>, _: &mut dyn ModelLog) -> Result<Self, String> {
        Ok(Fragile::default())
    }
    fn exit_initialization(&mut self, _: f64, _: &mut dyn ModelLog) -> Result<(), String> {
        Ok(())
    }
    fn do_step(&mut self, _: f64, _: f64, _: &mut dyn ModelLog) -> Result<(), String> {
        let v: Vec<f64> = Vec::new();
        if self.u < 0.0 {
            let _ = v[self.u as usize + 7];
        }
        Ok(())
    }
    type State = f64;
    fn save_state(&self) -> f64 {
        self.u
    }
    fn restore_state(&mut self, u: f64) -> Result<(), String> {
        self.u = u;
        Ok(())
    }
}

#[test]
fn a_panic_becomes_fmi2_fatal_with_a_log_line() {
    let f = common::Fmu::<Fragile>::new();
    f.init(0.0);
    assert_eq!(f.step(0.0, 0.1), fmi2Status::fmi2OK);
    assert_eq!(f.set_real("u", -1.0), fmi2Status::fmi2OK);
    assert_eq!(f.step(0.1, 0.1), fmi2Status::fmi2Fatal);
    let last = f.messages().last().cloned().unwrap();
    assert_eq!(last.status, fmi2Status::fmi2Fatal);
    assert!(
        last.message.contains("fmi2DoStep: internal error (panic"),
        "{}",
        last.message
    );
    // Fatal is final: even Reset is refused; FreeInstance (Drop) still works.
    assert_eq!(unsafe { ffi::reset::<Fragile>(f.c) }, fmi2Status::fmi2Error);
}
