//! Lowered Rhai programs (stdlib's golden scripts) run in the physics sandbox through the
//! stdlib runtime: the scene comes from the script's own declarations.

use sim::{SimConfig, run_script};

fn golden(name: &str) -> String {
    let path = format!(
        "{}/../stdlib/tests/golden/{name}.rhai",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn the_lowered_corner_program_is_verified() {
    let r = run_script(&golden("corner"), SimConfig::default()).expect("script runs");
    assert!(r.all_verified(), "{}", r.human());
    assert_eq!(r.script_error, None);
}

#[test]
fn a_script_that_does_not_compile_is_a_setup_error() {
    let e = run_script("begin_step(0", SimConfig::default()).expect_err("setup error");
    assert!(
        e.to_string().contains("scene") || e.to_string().contains("compile"),
        "{e}"
    );
}
