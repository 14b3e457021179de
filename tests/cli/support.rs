//! Helpers for running the built binary.

use std::path::PathBuf;
use std::process::{Command, Output};

/// The repository root (where `examples/` lives).
#[allow(dead_code)]
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Run `asmplan ARGS` from the repository root with colour off.
#[allow(dead_code)]
pub fn asmplan(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_asmplan"))
        .args(args)
        .current_dir(root())
        .env("NO_COLOR", "1")
        .output()
        .expect("the asmplan binary runs")
}

#[allow(dead_code)]
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[allow(dead_code)]
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[allow(dead_code)]
pub fn code(o: &Output) -> i32 {
    o.status.code().unwrap_or(-1)
}
