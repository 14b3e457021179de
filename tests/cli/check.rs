//! CLI tests: `asmplan check` — exit codes, text and JSON output, IO errors.

use crate::support::{asmplan, code, stderr, stdout};
use std::fs;

fn temp_file(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("asmplan-cli-check-{}", std::process::id()));
    fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    fs::write(&path, text).expect("write temp file");
    path
}

#[test]
fn every_example_checks_clean() {
    let mut files: Vec<String> = fs::read_dir(crate::support::root().join("examples"))
        .expect("examples/")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "asm"))
        .map(|p| {
            format!(
                "examples/{}",
                p.file_name().and_then(|n| n.to_str()).unwrap_or("")
            )
        })
        .collect();
    files.sort();
    assert!(
        files.len() >= 8,
        "all design examples are present: {files:?}"
    );
    let mut args = vec!["check"];
    args.extend(files.iter().map(String::as_str));
    let out = asmplan(&args);
    assert_eq!(code(&out), 0, "stderr:\n{}", stderr(&out));
    assert!(!stderr(&out).contains("error"), "{}", stderr(&out));
}

#[test]
fn a_typo_in_a_predicate_names_line_column_and_the_intended_name() {
    let src = "use std::welding;\nproblem p: welding {\n    objects { arm: robot; tray: container; t: tube; }\n    init { in(t, tray), reech(arm, tray); }\n    goal { in(t, tray); }\n}\n";
    let path = temp_file("typo.asm", src);
    let out = asmplan(&["check", path.to_str().expect("utf-8 path")]);
    let err = stderr(&out);
    assert_eq!(code(&out), 1, "{err}");
    assert!(err.contains("reech"), "{err}");
    assert!(
        err.contains("reach"),
        "names the likely intended predicate:\n{err}"
    );
    assert!(err.contains("typo.asm:4:"), "names the line:\n{err}");
}

#[test]
fn json_output_has_positions_and_codes() {
    let src = "use std::welding;\nproblem p: welding {\n    objects { t: tube; }\n    goal { in(t, nowhere); }\n}\n";
    let path = temp_file("json.asm", src);
    let out = asmplan(&["check", "--json", path.to_str().expect("utf-8 path")]);
    assert_eq!(code(&out), 1);
    let doc: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("stdout is JSON");
    assert_eq!(doc["schema"], 1, "{doc}");
    assert_eq!(doc["files"][0]["errors"], 1, "{doc}");
    let v = &doc["diagnostics"];
    let first = &v.as_array().expect("an array")[0];
    for key in ["file", "line", "column", "severity", "code", "message"] {
        assert!(first.get(key).is_some(), "{key} in {first}");
    }
    assert_eq!(first["line"], 4);
    assert!(
        v.as_array()
            .expect("array")
            .iter()
            .any(|d| d["message"].as_str().unwrap_or("").contains("nowhere"))
    );
}

#[test]
fn a_missing_file_is_one_line_and_exit_2() {
    let out = asmplan(&["check", "no/such/file.asm"]);
    assert_eq!(code(&out), 2);
    let err = stderr(&out);
    assert!(
        err.contains("no/such/file.asm") && err.contains("no such file"),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "{err}");
}

#[test]
fn bad_usage_is_exit_2() {
    assert_eq!(code(&asmplan(&["check"])), 2);
    assert_eq!(code(&asmplan(&["frobnicate"])), 2);
}

#[test]
fn non_utf8_input_is_a_diagnostic_not_a_crash() {
    let dir = std::env::temp_dir().join(format!("asmplan-cli-bytes-{}", std::process::id()));
    fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("bytes.asm");
    fs::write(&path, b"domain d { type \xff\xfe; }\n").expect("write");
    let out = asmplan(&["check", path.to_str().expect("utf-8 path")]);
    assert_eq!(code(&out), 1, "{}", stderr(&out));
}
