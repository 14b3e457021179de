//! CLI tests: every command with `--json`, on success and on failure, prints one JSON document
//! on stdout with the `schema` field, `ok`, the exit code and (on failure) an `error` object.

use crate::support::{asmplan, code, json, temp_dir};

#[test]
fn every_command_prints_json_on_success() {
    let dir = temp_dir("json-ok");
    let script = dir.join("corner.rhai");
    let script = script.to_str().expect("utf-8");
    let pddl = dir.join("pddl");
    let pddl = pddl.to_str().expect("utf-8");
    let cases: Vec<Vec<&str>> = vec![
        vec!["check", "--json", "examples/corner.asm"],
        vec!["plan", "--json", "examples/corner.asm"],
        vec!["lower", "--json", "examples/corner.asm"],
        vec!["lower", "--json", "examples/corner.asm", "-o", script],
        vec!["exec", "--json", "--dry-run", script],
        vec!["run", "--json", "examples/corner.asm"],
        vec!["export", "--json", "examples/corner.asm", "--pddl", pddl],
        vec![
            "validate",
            "--json",
            "examples/corner.asm",
            "tests/cli/fixtures/corner.sas_plan",
        ],
    ];
    for args in cases {
        let o = asmplan(&args);
        let v = json(&o);
        assert_eq!(code(&o), 0, "{args:?}: {v}");
        assert_eq!(v["ok"], true, "{args:?}: {v}");
        assert_eq!(v["command"], args[0], "{args:?}: {v}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn every_command_prints_json_on_failure() {
    let cases: Vec<(Vec<&str>, i32, &str)> = vec![
        (vec!["check", "--json", "no/such.asm"], 2, "check"),
        (vec!["plan", "--json", "no/such.asm"], 2, "io"),
        (
            vec!["plan", "--json", "examples/no_plan_unreachable.asm"],
            3,
            "unsolvable",
        ),
        (
            vec!["plan", "--json", "--timeout", "-1", "examples/corner.asm"],
            2,
            "usage",
        ),
        (
            vec!["lower", "--json", "examples/no_plan_conflict.asm"],
            3,
            "unsolvable",
        ),
        (vec!["exec", "--json", "examples/corner.asm"], 1, "unusable"),
        (vec!["run", "--json", "examples/kitting.asm"], 1, "unusable"),
        (
            vec![
                "run",
                "--json",
                "examples/corner.asm",
                "--fault",
                "slip:nosuchtube",
            ],
            2,
            "usage",
        ),
        (vec!["export", "--json", "examples/corner.asm"], 2, "usage"),
        (
            vec!["export", "--json", "no/such.asm", "--pddl", "/nonexistent"],
            2,
            "io",
        ),
        (
            vec![
                "validate",
                "--json",
                "examples/corner.asm",
                "tests/cli/fixtures/corner_bad.plan",
            ],
            6,
            "plan_invalid",
        ),
    ];
    for (args, want, kind) in cases {
        let o = asmplan(&args);
        let v = json(&o);
        assert_eq!(code(&o), want, "{args:?}: {v}");
        assert_eq!(v["ok"], false, "{args:?}: {v}");
        if args[0] != "check" {
            assert_eq!(v["error"]["kind"], kind, "{args:?}: {v}");
            assert!(
                v["error"]["message"]
                    .as_str()
                    .is_some_and(|m| !m.is_empty()),
                "{v}"
            );
        }
    }
    // A usage error names what is missing, not only clap's first line.
    let v = json(&asmplan(&["export", "--json", "examples/corner.asm"]));
    assert_eq!(
        v["error"]["message"],
        "the following required arguments were not provided: --pddl <PDDL>"
    );
}

#[test]
fn a_file_with_errors_is_json_with_its_diagnostics() {
    let dir = temp_dir("json-bad");
    let bad = dir.join("bad.asm");
    std::fs::write(&bad, "use std::welding;\nproblem p: welding {\n    objects { t: tube; }\n    goal { in(t, nowhere); }\n}\n").expect("write");
    let bad = bad.to_str().expect("utf-8");
    for cmd in ["plan", "lower", "run", "export"] {
        let mut args = vec![cmd, "--json", bad];
        if cmd == "export" {
            args.extend(["--pddl", "/nonexistent-dir-for-test"]);
        }
        let o = asmplan(&args);
        let v = json(&o);
        assert_eq!(code(&o), 1, "{cmd}: {v}");
        assert_eq!(v["error"]["kind"], "input", "{cmd}: {v}");
        let d = &v["error"]["diagnostics"][0];
        assert_eq!(d["line"], 4, "{cmd}: {v}");
        assert!(
            d["code"].as_str().is_some_and(|c| c.starts_with('E')),
            "{v}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn run_json_counts_steps_from_one() {
    let o = asmplan(&["run", "--json", "examples/corner.asm"]);
    let v = json(&o);
    assert_eq!(code(&o), 0, "{v}");
    let steps: Vec<u64> = v["steps"]
        .as_array()
        .expect("steps")
        .iter()
        .filter_map(|s| s["step"].as_u64())
        .collect();
    assert_eq!(steps.first(), Some(&1), "{steps:?}");
    assert!(!steps.contains(&0), "{steps:?}");
}
