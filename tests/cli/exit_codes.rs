//! CLI tests: every documented exit code, for every command, including `repl FILE` with a
//! missing or broken file and `--fault` with an unknown kind or an unknown object.

use crate::support::{asmplan, code, stderr, stdout, temp_dir};

#[test]
fn exit_codes_as_documented() {
    let dir = temp_dir("codes");
    let bad = dir.join("bad.asm");
    std::fs::write(&bad, "domain d { type t; pred p(q); }\n").expect("write");
    let bad = bad.to_str().expect("utf-8");
    let cases: Vec<(Vec<&str>, i32)> = vec![
        (vec!["check", "examples/corner.asm"], 0),
        (vec!["check", bad], 1),
        (vec!["check", "missing.asm"], 2),
        (vec!["plan", "examples/corner.asm"], 0),
        (vec!["plan", bad], 1),
        (vec!["plan", "missing.asm"], 2),
        (vec!["plan", "examples/no_plan_unreachable.asm"], 3),
        (vec!["plan", "examples/frame.asm", "--max-steps", "2"], 4),
        (vec!["lower", "missing.asm"], 2),
        (vec!["lower", "examples/no_plan_conflict.asm"], 3),
        (vec!["exec", "missing.rhai"], 2),
        (vec!["run", "missing.asm"], 2),
        (vec!["run", "examples/kitting.asm"], 1),
        (
            vec!["run", "examples/corner.asm", "--fault", "slip:tube1"],
            5,
        ),
        (vec!["run", "examples/corner.asm", "--fault", "bogus:x"], 2),
        (
            vec!["run", "examples/corner.asm", "--fault", "slip:nosuchtube"],
            2,
        ),
        (vec!["export", "missing.asm", "--pddl", "/nonexistent"], 2),
        (
            vec![
                "validate",
                "examples/corner.asm",
                "tests/cli/fixtures/corner.sas_plan",
            ],
            0,
        ),
        (
            vec![
                "validate",
                "examples/corner.asm",
                "tests/cli/fixtures/corner_bad.plan",
            ],
            6,
        ),
        (vec!["validate", "examples/corner.asm", "missing.plan"], 2),
        (vec!["plan", "examples/corner.asm", "-o", "/dev/full"], 2),
        (vec!["repl", "missing.asm"], 2),
        (vec!["repl", bad], 1),
        (vec!["completions", "nosuchshell"], 2),
        (vec!["frobnicate"], 2),
    ];
    for (args, want) in cases {
        let o = asmplan(&args);
        assert_eq!(
            code(&o),
            want,
            "{args:?}\nstdout:\n{}\nstderr:\n{}",
            stdout(&o),
            stderr(&o)
        );
        assert!(!stderr(&o).contains("panicked"), "{args:?}: {}", stderr(&o));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_unknown_fault_object_is_named_with_a_suggestion() {
    let o = asmplan(&["run", "examples/corner.asm", "--fault", "slip:tube"]);
    assert_eq!(code(&o), 2);
    let err = stderr(&o);
    assert!(err.contains("no tube named `tube`"), "{err}");
    assert!(err.contains("tube1"), "{err}");
}

#[test]
fn version_works_on_every_subcommand() {
    for sub in [
        "check",
        "plan",
        "lower",
        "exec",
        "run",
        "export",
        "validate",
        "repl",
        "completions",
    ] {
        let o = asmplan(&[sub, "--version"]);
        assert_eq!(code(&o), 0, "{sub}: {}", stderr(&o));
        assert!(
            stdout(&o).contains(env!("CARGO_PKG_VERSION")),
            "{sub}: {}",
            stdout(&o)
        );
    }
}

#[test]
fn completions_and_the_man_page() {
    for (shell, marker) in [
        ("bash", "complete -F"),
        ("zsh", "#compdef asmplan"),
        ("fish", "complete -c asmplan"),
    ] {
        let o = asmplan(&["completions", shell]);
        assert_eq!(code(&o), 0, "{shell}");
        let out = stdout(&o);
        assert!(out.contains(marker), "{shell}: {out}");
        assert!(
            out.contains("validate") && out.contains("graphplan"),
            "{shell} knows the subcommands and engines"
        );
    }
    let o = asmplan(&["man"]);
    assert_eq!(code(&o), 0);
    let page = stdout(&o);
    assert!(page.contains(".TH asmplan"), "{page}");
    assert!(
        page.contains("asmplan\\-validate") || page.contains("asmplan-validate"),
        "subcommand pages follow"
    );
}

/// A number the sandbox cannot take: `check` and `plan` warn (W0507, exit 0), `run` refuses
/// before planning (E0507 at the value, exit 1), and nothing panics or hangs.
#[test]
fn out_of_range_numbers_warn_for_planning_and_stop_a_run() {
    let dir = temp_dir("ranges");
    let path = dir.join("far.asm");
    let text = std::fs::read_to_string("examples/corner.asm")
        .expect("corner")
        .replace("reach: 900", "reach: 1e20");
    std::fs::write(&path, text).expect("write");
    let p = path.to_str().expect("utf-8");
    let o = asmplan(&["check", p]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stderr(&o).contains("W0507"), "{}", stderr(&o));
    let o = asmplan(&["plan", p]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let o = asmplan(&["run", "--json", p]);
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON");
    let d = &json["error"]["diagnostics"][0];
    assert_eq!(d["code"], "E0507", "{json}");
    assert_eq!(d["line"], 6, "at the value: {d}");
    assert!(
        json["error"]["diagnostics"].as_array().expect("list").len() == 1,
        "{json}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
