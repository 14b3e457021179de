//! Use case `check`: compile every input and gather every diagnostic; the per-file summary and
//! the `check --json` document. Errors are data here, not a `Failure`.

use super::failure::exit;
use super::input::{Compiled, Input, compile};
use super::json;
use serde_json::{Value, json};

/// One input checked.
#[derive(Debug, Clone)]
pub struct FileCheck {
    pub name: String,
    pub compiled: Compiled,
}

impl FileCheck {
    pub fn errors(&self) -> usize {
        self.compiled
            .diagnostics
            .iter()
            .filter(|d| d.is_error())
            .count()
    }

    pub fn warnings(&self) -> usize {
        self.compiled.diagnostics.len() - self.errors()
    }

    /// `NAME: ok (N warnings)` or `NAME: E errors, W warnings`.
    pub fn summary(&self) -> String {
        let s = |n: usize| if n == 1 { "" } else { "s" };
        let (e, w) = (self.errors(), self.warnings());
        if e == 0 {
            format!("{}: ok ({w} warning{})", self.name, s(w))
        } else {
            format!("{}: {e} error{}, {w} warning{}", self.name, s(e), s(w))
        }
    }
}

/// Check every input.
pub fn check(inputs: &[Input]) -> Vec<FileCheck> {
    inputs
        .iter()
        .map(|i| FileCheck {
            name: i.name().to_string(),
            compiled: compile(i),
        })
        .collect()
}

/// 0, or 1 when any file has an error.
pub fn exit_code(files: &[FileCheck]) -> u8 {
    if files.iter().any(|f| f.errors() > 0) {
        exit::INPUT
    } else {
        exit::OK
    }
}

/// `check --json`: every diagnostic of every file, and a summary per file.
pub fn to_json(files: &[FileCheck], code: u8) -> Value {
    let mut diagnostics = Vec::new();
    for f in files {
        if let Value::Array(items) = lang::render_json(&f.compiled.db, &f.compiled.diagnostics) {
            diagnostics.extend(items);
        }
    }
    let summaries: Vec<Value> = files
        .iter()
        .map(|f| json!({"file": f.name, "errors": f.errors(), "warnings": f.warnings()}))
        .collect();
    json::envelope(
        "check",
        code,
        json!({"files": summaries, "diagnostics": diagnostics}),
    )
}
