//! Repository rules as tests: the crate dependency direction, `//!` headers on every module,
//! no trailing whitespace, every diagnostic code registered, documented, emitted and tested.

use crate::support::{asmplan, code, json, root, stderr, stdout};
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

/// Every code emitted in `files` (a `codes::E0123` path outside test code), with the first
/// file naming it. Emitting sites name the registries' constants, so an unregistered code does
/// not compile; what this finds is which registered codes something emits.
fn emitted_codes(files: &[PathBuf]) -> Vec<(String, PathBuf)> {
    let mut out = Vec::new();
    for file in files {
        let text = fs::read_to_string(file).expect("readable");
        let text = text.split("#[cfg(test)]").next().unwrap_or("");
        let bytes = text.as_bytes();
        for (i, _) in text.match_indices("codes::") {
            let w = &bytes[i + 7..(i + 12).min(bytes.len())];
            if w.len() == 5
                && (w[0] == b'E' || w[0] == b'W')
                && w[1..].iter().all(u8::is_ascii_digit)
            {
                out.push((text[i + 7..i + 12].to_string(), file.clone()));
            }
        }
    }
    out.sort();
    out.dedup_by(|a, b| a.0 == b.0);
    out
}

/// No code is written as a string literal outside the registries and tests: emitting sites
/// use the typed constants (`codes::E0123`), which carry the severity.
#[test]
fn codes_are_emitted_through_the_registries_not_as_strings() {
    let mut found = Vec::new();
    for file in emitting_sources() {
        if file.file_name().and_then(|n| n.to_str()) == Some("tests.rs") {
            continue;
        }
        let text = fs::read_to_string(&file).expect("readable");
        let code = text.split("#[cfg(test)]").next().unwrap_or("");
        let bytes = code.as_bytes();
        for i in 0..bytes.len().saturating_sub(6) {
            let w = &bytes[i..i + 7];
            if w[0] == b'"'
                && (w[1] == b'E' || w[1] == b'W')
                && w[2..6].iter().all(u8::is_ascii_digit)
                && w[6] == b'"'
            {
                found.push(format!("{}: {}", file.display(), &code[i..i + 7]));
            }
        }
    }
    assert!(
        found.is_empty(),
        "code literals outside the registries:\n{}",
        found.join("\n")
    );
}

/// The library and application sources, without the registries (`codes.rs`) themselves.
fn emitting_sources() -> Vec<PathBuf> {
    let mut files = Vec::new();
    for dir in ["src", "lang/src", "planner/src", "stdlib/src", "sim/src"] {
        rust_files(&root().join(dir), &mut files);
    }
    files.retain(|f| f.file_name().and_then(|n| n.to_str()) != Some("codes.rs"));
    files
}

/// The registered codes, from `asmplan explain --all --json`.
fn registered() -> Vec<(String, String)> {
    let out = asmplan(&["explain", "--all", "--json"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let doc = json(&out);
    assert_eq!(doc["schema"], 1);
    doc["codes"]
        .as_array()
        .expect("codes")
        .iter()
        .map(|c| {
            (
                c["code"].as_str().expect("code").to_string(),
                c["severity"].as_str().expect("severity").to_string(),
            )
        })
        .collect()
}

/// docs/diagnostics.md is generated from the registries: `UPDATE_EXPECT=1` rewrites it.
#[test]
fn diagnostics_index_is_generated_from_the_registries() {
    let out = asmplan(&["explain", "--all"]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let generated = stdout(&out);
    let path = root().join("docs/diagnostics.md");
    if std::env::var_os("UPDATE_EXPECT").is_some() {
        fs::write(&path, &generated).expect("write docs/diagnostics.md");
    }
    let docs = fs::read_to_string(&path).expect("docs/diagnostics.md");
    assert!(
        docs == generated,
        "docs/diagnostics.md differs from `asmplan explain --all` (edit the registries in \
         */src/codes.rs, then UPDATE_EXPECT=1 cargo test --test cli tidy)"
    );
}

/// One rule for every code: registered (so documented), emitted somewhere, shown by a test.
#[test]
fn every_code_is_registered_emitted_and_tested() {
    let registered = registered();
    assert!(
        registered.len() > 80,
        "found the codes: {}",
        registered.len()
    );
    let mut problems = Vec::new();
    let emitted = emitted_codes(&emitting_sources());
    for (code, file) in &emitted {
        if !registered.iter().any(|(c, _)| c == code) {
            problems.push(format!(
                "{code} (used in {}) is not in any */src/codes.rs registry",
                file.display()
            ));
        }
    }
    // What tests can show: test sources, fixtures and expected outputs, in-source test modules.
    let mut shown = String::new();
    for dir in [
        "tests",
        "lang/tests",
        "planner/tests",
        "stdlib/tests",
        "sim/tests",
    ] {
        for file in all_files(&root().join(dir)) {
            shown += &fs::read_to_string(file).unwrap_or_default();
        }
    }
    for file in emitting_sources() {
        let text = fs::read_to_string(&file).unwrap_or_default();
        if file.file_name().and_then(|n| n.to_str()) == Some("tests.rs") {
            shown += &text;
        } else if let Some(at) = text.find("#[cfg(test)]") {
            shown += &text[at..];
        }
    }
    for (code, severity) in &registered {
        let letter = if severity == "error" { "E" } else { "W" };
        if !code.starts_with(letter) {
            problems.push(format!("{code} is registered as a {severity}"));
        }
        if !emitted.iter().any(|(c, _)| c == code) {
            problems.push(format!("{code} is registered but nothing emits it"));
        }
        if !shown.contains(code.as_str()) {
            problems.push(format!("{code} is not shown by any test or fixture"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// Every file under `dir` (fixtures have many extensions), skipping build output.
fn all_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let Ok(entries) = fs::read_dir(dir) else {
        return out;
    };
    let mut entries: Vec<_> = entries.flatten().map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
        if p.is_dir() {
            if name != "target" && name != "node_modules" && !name.starts_with('.') {
                out.extend(all_files(&p));
            }
        } else {
            out.push(p);
        }
    }
    out
}

#[test]
fn explain_prints_one_code_and_refuses_an_unknown_one() {
    let o = asmplan(&["explain", "w0230"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stdout(&o).starts_with("W0230 (warning; Checking)\na fact written by hand"),
        "{}",
        stdout(&o)
    );
    let o = asmplan(&["explain", "E0213x"]);
    assert_eq!(code(&o), 2);
    assert!(
        stderr(&o).contains("did you mean `E0213`"),
        "{}",
        stderr(&o)
    );
    let o = asmplan(&["explain", "E0212", "--json"]);
    let v = json(&o);
    assert_eq!(v["severity"], "error", "{v}");
    assert_eq!(v["section"], "Checking (E02xx, W02xx)", "{v}");
}
