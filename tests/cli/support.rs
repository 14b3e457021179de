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

/// Run `asmplan ARGS` with `input` on standard input.
#[allow(dead_code)]
pub fn asmplan_stdin(args: &[&str], input: &[u8]) -> Output {
    use std::io::Write;
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_asmplan"))
        .args(args)
        .current_dir(root())
        .env("NO_COLOR", "1")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the asmplan binary runs");
    if let Some(mut stdin) = child.stdin.take() {
        let _ = stdin.write_all(input);
    }
    child.wait_with_output().expect("the asmplan binary ends")
}

/// A fresh temporary directory for one test.
#[allow(dead_code)]
pub fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("asmplan-cli-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Standard output parsed as one JSON document with the schema field.
#[allow(dead_code)]
pub fn json(o: &Output) -> serde_json::Value {
    let text = stdout(o);
    let v: serde_json::Value = serde_json::from_str(&text)
        .unwrap_or_else(|e| panic!("stdout is not JSON ({e}):\n{text}\nstderr:\n{}", stderr(o)));
    assert_eq!(v["schema"], 1, "the schema field: {v}");
    assert_eq!(v["exit"], code(o), "the exit field matches the status: {v}");
    v
}
