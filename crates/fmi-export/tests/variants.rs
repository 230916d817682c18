//! Model variants (docs/ARCHITECTURE.md §5.7) through the C-side functions:
//! a `variant.txt` in the resources gives the instance its identity and
//! start values, and the GUID of the description they make; the packager's
//! description and the binary's expectation agree by construction; a
//! variant file edited after packaging, or one that sets what it may not,
//! makes fmi2Instantiate fail with a message that says so.

mod common;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use common::Fmu;
use fmi_export::fmi2::ffi;
use fmi_export::fmi2::types::fmi2Status;
use fmi_export::logging::ModelLog;
use fmi_export::variables::{row, Variability};
use fmi_export::variant::{Variant, VARIANT_FILE_NAME};
use fmi_export::{FmuModel, Interface};
use serde::{Deserialize, Serialize};

use fmi2Status::fmi2OK;

/// y integrates gain·u; `gain` a fixed parameter ≥ 0, `label` a String
/// parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Plain {
    u: f64,
    gain: f64,
    label: String,
    y: f64,
}

impl Default for Plain {
    fn default() -> Self {
        Plain {
            u: 1.0,
            gain: 1.0,
            label: "base".into(),
            y: 0.0,
        }
    }
}

impl FmuModel for Plain {
    const MODEL_IDENTIFIER: &'static str = "Plain";
    const DESCRIPTION: &'static str = "variant test model";
    fn interface() -> &'static Interface<Self> {
        static CELL: OnceLock<Interface<Plain>> = OnceLock::new();
        CELL.get_or_init(|| {
            let v = vec![
                row::input(
                    "u",
                    1,
                    "m",
                    "input",
                    |m: &Plain| m.u,
                    |m: &mut Plain, x| {
                        m.u = x;
                        Ok(())
                    },
                ),
                row::output(
                    "y",
                    100,
                    "m",
                    "integral of gain·u",
                    |m: &Plain| m.y,
                    fmi_export::variables::Dependencies::NONE,
                ),
                row::parameter(
                    "gain",
                    200,
                    Variability::Fixed,
                    "m",
                    (Some(0.0), Some(10.0)),
                    "gain",
                    |m: &Plain| m.gain,
                    |m: &mut Plain, x| {
                        m.gain = x;
                        Ok(())
                    },
                ),
                fmi_export::variables::Variable {
                    name: "label",
                    vr: 201,
                    causality: fmi_export::variables::Causality::Parameter,
                    variability: Variability::Fixed,
                    initial: Some(fmi_export::variables::Initial::Exact),
                    unit: None,
                    display_unit: None,
                    min: None,
                    max: None,
                    description: "a label",
                    access: fmi_export::variables::Access::String {
                        get: |m: &Plain| m.label.as_str(),
                        set: Some(|m: &mut Plain, x: &str| {
                            m.label = x.to_owned();
                            Ok(())
                        }),
                    },
                    initial_dependencies: fmi_export::variables::Dependencies::NONE,
                },
            ];
            common::test_interface(v, &Plain::default())
        })
    }
    fn instantiate(_: Option<&Path>, _: &mut dyn ModelLog) -> Result<Self, String> {
        Ok(Plain::default())
    }
    fn exit_initialization(&mut self, _: f64, _: &mut dyn ModelLog) -> Result<(), String> {
        self.y = 0.0;
        Ok(())
    }
    fn do_step(&mut self, _: f64, h: f64, _: &mut dyn ModelLog) -> Result<(), String> {
        self.y += self.gain * self.u * h;
        Ok(())
    }
    type State = Plain;
    fn save_state(&self) -> Plain {
        self.clone()
    }
    fn restore_state(&mut self, saved: Plain) -> Result<(), String> {
        *self = saved;
        Ok(())
    }
}

/// A resources directory holding `variant` (and its URI).
fn resources_with(variant: &str, tag: &str) -> (PathBuf, String) {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("variant-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join(VARIANT_FILE_NAME), variant).unwrap();
    let uri = format!("file://{}", dir.display());
    (dir, uri)
}

fn doubled() -> (Variant, String) {
    let m = Plain {
        gain: 2.0,
        label: "doubled".into(),
        ..Default::default()
    };
    let v = Variant::of("Doubled", "the test model with twice the gain", &m, &Plain::default());
    let (guid, xml) = v.model_description(&m);
    assert!(xml.contains(r#"modelIdentifier="Doubled""#) && xml.contains(&guid));
    (v, guid)
}

#[test]
fn a_variant_instance_has_its_start_values_identity_and_guid() {
    let (v, guid) = doubled();
    assert_eq!(
        v.starts,
        vec![
            ("gain".to_owned(), "2.0".to_owned()),
            ("label".into(), "doubled".into())
        ]
    );
    assert_ne!(guid, Plain::interface().guid);
    let (_dir, uri) = resources_with(&v.to_text(), "ok");
    let (f, log) = Fmu::<Plain>::try_new("d", &guid, Some(&uri), true);
    let f = f.unwrap_or_else(|| panic!("{log:?}"));
    assert!(
        log.iter().any(|e| e.message.contains("instantiated Doubled")),
        "{log:?}"
    );
    f.init(0.0);
    assert_eq!(f.step(0.0, 0.5), fmi2OK);
    assert_eq!(f.get_real("y"), 1.0, "2 · 1 · 0.5");
    // fmi2Reset returns to the variant's values, not the model's defaults
    assert_eq!(unsafe { ffi::reset::<Plain>(f.c) }, fmi2OK);
    f.init(0.0);
    assert_eq!(f.step(0.0, 0.5), fmi2OK);
    assert_eq!(f.get_real("y"), 1.0);
    // the plain model's GUID is not this FMU's
    let (f, log) = Fmu::<Plain>::try_new("p", &Plain::interface().guid, Some(&uri), false);
    assert!(f.is_none());
    assert!(
        log[0].message.contains("does not match the GUID") && log[0].message.contains("model variant Doubled"),
        "{log:?}"
    );
}

#[test]
fn a_variant_file_edited_after_packaging_is_refused() {
    let (v, guid) = doubled();
    let edited = v.to_text().replace("gain = 2.0", "gain = 3.0");
    let (_dir, uri) = resources_with(&edited, "edited");
    let (f, log) = Fmu::<Plain>::try_new("e", &guid, Some(&uri), false);
    assert!(f.is_none());
    assert!(log[0].message.contains("does not match the GUID"), "{log:?}");
}

#[test]
fn a_variant_that_sets_what_it_may_not_is_refused_naming_it() {
    for (text, fault) in [
        ("start gain = 20", "gain"), // out of its range [0, 10]
        ("start gain = fast", "is not a number"),
        ("start y = 1", "'y', which is not a parameter or an input"),
        ("start nope = 1", "'nope', which Plain has not"),
    ] {
        let file = format!("# quadrotor-fmu model variant\nmodel_identifier = Bad\ndescription = d\n{text}\n");
        let (_dir, uri) = resources_with(&file, "bad");
        let (f, log) = Fmu::<Plain>::try_new("b", "{any}", Some(&uri), false);
        assert!(f.is_none(), "{text}");
        assert!(
            log[0].message.contains("fmi2Instantiate: variant.txt") && log[0].message.contains(fault),
            "{text}: {log:?}"
        );
    }
}

#[test]
fn an_fmu_state_of_a_variant_carries_its_guid() {
    let (v, guid) = doubled();
    let (_dir, uri) = resources_with(&v.to_text(), "state");
    let (f, _) = Fmu::<Plain>::try_new("s", &guid, Some(&uri), false);
    let f = f.unwrap();
    f.init(0.0);
    let mut state: *mut std::ffi::c_void = std::ptr::null_mut();
    assert_eq!(unsafe { ffi::get_fmu_state::<Plain>(f.c, &mut state) }, fmi2OK);
    let mut size = 0usize;
    assert_eq!(
        unsafe { ffi::serialized_fmu_state_size::<Plain>(f.c, state, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { ffi::serialize_fmu_state::<Plain>(f.c, state, bytes.as_mut_ptr().cast(), size) },
        fmi2OK
    );
    // the variant's GUID is in the bytes (it is checked on the way back in)
    let needle = guid.as_bytes();
    assert!(bytes.windows(needle.len()).any(|w| w == needle));
    let mut back: *mut std::ffi::c_void = std::ptr::null_mut();
    assert_eq!(
        unsafe { ffi::deserialize_fmu_state::<Plain>(f.c, bytes.as_ptr().cast(), size, &mut back) },
        fmi2OK
    );
    unsafe {
        ffi::free_fmu_state::<Plain>(f.c, &mut state);
        ffi::free_fmu_state::<Plain>(f.c, &mut back);
    }
}
