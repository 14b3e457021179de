//! Repository rules as tests: the crate dependency direction, `//!` headers on every module,
//! no trailing whitespace, every diagnostic code documented.

use crate::support::root;
use std::fs;
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    let mut entries: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if p.is_dir() {
            if name != "target" && !name.starts_with('.') {
                rust_files(&p, out);
            }
        } else if name.ends_with(".rs") {
            out.push(p);
        }
    }
}

fn workspace_deps(krate: &str) -> Vec<String> {
    let text = fs::read_to_string(root().join(krate).join("Cargo.toml")).expect("crate manifest");
    let mut deps = Vec::new();
    let mut in_deps = false;
    for line in text.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            in_deps = line == "[dependencies]";
            continue;
        }
        if in_deps {
            let name = line.split(['.', '=', ' ']).next().unwrap_or("");
            if ["lang", "planner", "stdlib", "sim"].contains(&name) {
                deps.push(name.to_string());
            }
        }
    }
    deps
}

#[test]
fn crates_depend_one_way() {
    let order = ["lang", "planner", "stdlib", "sim"];
    for (i, krate) in order.iter().enumerate() {
        for dep in workspace_deps(krate) {
            let j = order.iter().position(|c| *c == dep).expect("known crate");
            assert!(
                j < i,
                "{krate} depends on {dep}: arrows must point lang ◀ planner ◀ stdlib ◀ sim"
            );
        }
    }
    // sim may build on stdlib only; it never names lang or planner.
    assert_eq!(workspace_deps("sim"), vec!["stdlib".to_string()]);
    for file in {
        let mut v = Vec::new();
        rust_files(&root().join("sim"), &mut v);
        v
    } {
        let text = fs::read_to_string(&file).expect("readable");
        for banned in ["lang::", "planner::"] {
            assert!(
                !text
                    .lines()
                    .any(|l| l.trim_start().starts_with("use ") && l.contains(banned)),
                "{} imports {banned}: sim must not know lang or planner",
                file.display()
            );
        }
    }
}

#[test]
fn every_module_has_a_header_and_no_trailing_whitespace() {
    let mut files = Vec::new();
    for dir in ["src", "lang/src", "planner/src", "stdlib/src", "sim/src"] {
        rust_files(&root().join(dir), &mut files);
    }
    assert!(files.len() > 10, "found the sources");
    for file in files {
        let text = fs::read_to_string(&file).expect("readable");
        assert!(
            text.trim_start().starts_with("//!"),
            "{} must open with a `//!` line saying what it does",
            file.display()
        );
        for (n, line) in text.lines().enumerate() {
            assert!(
                line.trim_end() == line,
                "{}:{} has trailing whitespace",
                file.display(),
                n + 1
            );
        }
    }
}

/// Every `"E0123"`/`"W0123"` code literal in the sources.
fn codes_in_sources() -> Vec<(String, PathBuf)> {
    let mut files = Vec::new();
    for dir in ["src", "lang/src", "planner/src", "stdlib/src", "sim/src"] {
        rust_files(&root().join(dir), &mut files);
    }
    let mut out = Vec::new();
    for file in files {
        let text = fs::read_to_string(&file).expect("readable");
        let bytes = text.as_bytes();
        for i in 0..bytes.len().saturating_sub(6) {
            let w = &bytes[i..i + 7];
            if w[0] == b'"'
                && (w[1] == b'E' || w[1] == b'W')
                && w[2..6].iter().all(u8::is_ascii_digit)
                && w[6] == b'"'
            {
                out.push((text[i + 1..i + 6].to_string(), file.clone()));
            }
        }
    }
    out.sort();
    out.dedup_by(|a, b| a.0 == b.0);
    out
}

#[test]
fn every_diagnostic_code_is_documented() {
    let docs = fs::read_to_string(root().join("docs/diagnostics.md")).expect("docs/diagnostics.md");
    let codes = codes_in_sources();
    assert!(codes.len() > 40, "found the codes: {}", codes.len());
    for (code, file) in codes {
        assert!(
            docs.contains(&format!("`{code}`")),
            "{code} (used in {}) has no line in docs/diagnostics.md",
            file.display()
        );
    }
}
