//! The committed `modelDescription/<Model>.xml` is, byte for byte, the
//! description this FMU ships (generated from its model's variable table):
//! plain `cargo test` fails when it is stale (`cargo xtask codegen`
//! rewrites it; `cargo xtask codegen --check` checks it too).

use fmi_export::FmuModel;

type Model = wind::Wind;

#[test]
fn the_committed_model_description_is_current() {
    let path = format!(
        "{}/../../modelDescription/{}.xml",
        env!("CARGO_MANIFEST_DIR"),
        Model::MODEL_IDENTIFIER
    );
    let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    assert!(
        committed == Model::interface().model_description,
        "{path} is stale: run `cargo xtask codegen`"
    );
}
