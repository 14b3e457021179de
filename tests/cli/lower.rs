//! CLI tests: `asmplan lower` writes the generic-level program, `asmplan exec --dry-run` runs it
//! against the recording robot, and a bad `do` block is caught by `asmplan check`.

use crate::support::{asmplan, code, root, stderr, stdout};
use std::path::PathBuf;

/// A fresh directory for one test's files.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("asmplan-lower-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

fn s(p: &std::path::Path) -> &str {
    p.to_str().expect("utf-8 path")
}

#[test]
fn lower_prints_the_golden_script_of_an_example() {
    let o = asmplan(&["lower", "examples/frame.asm"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let golden =
        std::fs::read_to_string(root().join("stdlib/tests/golden/frame.rhai")).expect("golden");
    assert_eq!(
        stdout(&o),
        golden,
        "the CLI prints what the golden test checks"
    );
    assert!(stdout(&o).contains("PickAndPlace(arm, tray, "));
}

#[test]
fn lower_writes_a_file_and_refuses_to_overwrite_it() {
    let dir = scratch("write");
    let out = dir.join("corner.rhai");
    let o = asmplan(&["lower", "examples/corner.asm", "-o", s(&out)]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stderr(&o).contains("wrote "), "{}", stderr(&o));
    let first = std::fs::read_to_string(&out).expect("written");
    let o = asmplan(&["lower", "examples/corner.asm", "-o", s(&out)]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("pass --force"), "{}", stderr(&o));
    let o = asmplan(&["lower", "examples/corner.asm", "-o", s(&out), "--force"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&out).expect("rewritten"), first);
}

#[test]
fn lower_of_a_problem_without_a_plan_says_so() {
    let o = asmplan(&["lower", "examples/no_plan_unreachable.asm"]);
    assert_eq!(code(&o), 3, "{}", stderr(&o));
    assert!(stderr(&o).contains("nothing to lower"), "{}", stderr(&o));
    assert!(stdout(&o).is_empty());
}

#[test]
fn exec_dry_run_replays_a_lowered_script_on_its_own() {
    let dir = scratch("exec");
    let out = dir.join("two_arms.rhai");
    let o = asmplan(&["lower", "examples/two_arms.asm", "-o", s(&out)]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let o = asmplan(&["exec", s(&out), "--dry-run"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let trace = stdout(&o);
    assert!(
        trace.contains("step 1 [west] pick_and_place(west, tray_w, "),
        "{trace}"
    );
    assert!(trace.contains("[east] weld(east, "), "{trace}");
    assert!(
        trace.ends_with("8 joints welded (recording robot, no physics)\n"),
        "{trace}"
    );
}

#[test]
fn exec_reports_a_robot_error_with_line_step_and_asm_line() {
    let dir = scratch("broken");
    let out = dir.join("corner.rhai");
    let o = asmplan(&["lower", "examples/corner.asm", "-o", s(&out)]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    // Forget to close the clamps: the first weld must fail.
    let script = std::fs::read_to_string(&out)
        .expect("written")
        .replace("    close(r, f);\n", "");
    std::fs::write(&out, script).expect("rewritten");
    let o = asmplan(&["exec", s(&out), "--dry-run"]);
    assert_eq!(code(&o), 5, "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("robot: `"), "{err}");
    assert!(
        err.contains("which is open: close it before welding"),
        "{err}"
    );
    assert!(
        err.contains("= plan step 3 of 3: the call `WeldCorner90("),
        "{err}"
    );
    assert!(
        err.contains("= in `WeldCorner90`, line 1 of its do block, at <std::welding>:"),
        "{err}"
    );
}

#[test]
fn exec_stops_an_endless_loop_and_refuses_files_and_modules() {
    let dir = scratch("sandbox");
    let looping = dir.join("loop.rhai");
    std::fs::write(&looping, "begin_step(1);\nloop {\n}\n").expect("written");
    let o = asmplan(&["exec", s(&looping), "--dry-run"]);
    assert_eq!(code(&o), 5, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("limit: the script ran past its operation limit"),
        "{}",
        stderr(&o)
    );
    assert!(stderr(&o).contains("= plan step 1"), "{}", stderr(&o));
    let import = dir.join("import.rhai");
    std::fs::write(&import, "import \"fs\" as fs;\n").expect("written");
    let o = asmplan(&["exec", s(&import), "--dry-run"]);
    assert_ne!(code(&o), 0);
    assert!(
        stderr(&o).contains("cannot load modules or files"),
        "{}",
        stderr(&o)
    );
    let read = dir.join("read.rhai");
    std::fs::write(&read, "let t = read_file(\"/etc/passwd\");\n").expect("written");
    let o = asmplan(&["exec", s(&read), "--dry-run"]);
    assert_eq!(code(&o), 5);
    assert!(
        stderr(&o).contains("sandbox: unknown function `read_file`"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn an_endless_loop_in_a_do_block_is_stopped_with_its_step() {
    let dir = scratch("spin");
    let file = dir.join("spin.asm");
    std::fs::write(
        &file,
        "domain d {\n    type robot, tube;\n    pred done(tube);\n    action Spin(r: robot, t: tube) {\n        uses r;\n        eff done(t);\n        do {\n            let n = 0;\n            while n >= 0 { n += 1; }\n        }\n    }\n}\nproblem p: d { objects { arm: robot; t1: tube; } goal { done(t1); } }\n",
    )
    .expect("written");
    let o = asmplan(&["check", s(&file)]);
    assert_eq!(
        code(&o),
        0,
        "an endless loop is not a check error: {}",
        stderr(&o)
    );
    let out = dir.join("spin.rhai");
    let o = asmplan(&["lower", s(&file), "-o", s(&out)]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let o = asmplan(&["exec", s(&out), "--dry-run"]);
    assert_eq!(code(&o), 5, "{}", stderr(&o));
    let err = stderr(&o);
    assert!(
        err.contains("limit: the script ran past its operation limit"),
        "{err}"
    );
    assert!(
        err.contains("= plan step 1 of 1: the call `Spin(arm, t1);`"),
        "{err}"
    );
}

#[test]
fn exec_without_dry_run_simulates_the_script() {
    let dir = scratch("physics");
    let out = dir.join("corner.rhai");
    let o = asmplan(&["lower", "examples/corner.asm", "-o", s(&out)]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let o = asmplan(&["exec", s(&out)]);
    assert_eq!(code(&o), 0, "{}{}", stdout(&o), stderr(&o));
    assert!(
        stdout(&o).contains("weld(arm, tube1, tube2)"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn exec_of_a_missing_script_is_a_usage_error() {
    let o = asmplan(&["exec", "no/such/script.rhai", "--dry-run"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("no such file"), "{}", stderr(&o));
}

#[test]
fn check_reports_a_bad_do_block_at_its_place() {
    let dir = scratch("check");
    let file = dir.join("bad.asm");
    std::fs::write(
        &file,
        "domain d {\n    type robot, tube;\n    pred done(tube);\n    action A(r: robot, t: tube) {\n        eff done(t);\n        do {\n            wled(r, t, t);\n        }\n    }\n}\nproblem p: d { objects { arm: robot; t1: tube; } goal { done(t1); } }\n",
    )
    .expect("written");
    let o = asmplan(&["check", s(&file)]);
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("E0502"), "{err}");
    assert!(err.contains("unknown robot function `wled`"), "{err}");
    assert!(err.contains("bad.asm:7:13"), "{err}");
    assert!(err.contains("did you mean `weld`"), "{err}");
}
