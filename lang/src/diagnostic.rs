//! The renderer-neutral diagnostic: code, severity, message, labelled spans, hint.
//! Every stage (parser, checker, PDDL reader, planner explanations, lowering) speaks it;
//! `render` turns it into ariadne text or JSON.

use crate::span::Span;
use serde::Serialize;

/// How serious a diagnostic is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// The input is wrong: no program is produced.
    Error,
    /// Worth a look, but the program is still produced.
    Warning,
}

impl Severity {
    /// The word printed for it: `error` or `warning`.
    pub const fn word(self) -> &'static str {
        match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
        }
    }
}

/// One stable diagnostic code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Code {
    /// `E0101`, `W0230`, …: a letter for the severity, two digits for the area, two for the case.
    pub code: &'static str,
    /// Whether the code stops a program from being built.
    pub severity: Severity,
    /// What it means, one sentence, as printed in the index.
    pub summary: &'static str,
}

impl Code {
    /// An error code.
    pub const fn error(code: &'static str, summary: &'static str) -> Code {
        Code {
            code,
            severity: Severity::Error,
            summary,
        }
    }

    /// A warning code.
    pub const fn warning(code: &'static str, summary: &'static str) -> Code {
        Code {
            code,
            severity: Severity::Warning,
            summary,
        }
    }

    /// The code's line in the index: "- `E0101` error: …".
    pub fn markdown(&self) -> String {
        format!(
            "- `{}` {}: {}",
            self.code,
            self.severity.word(),
            self.summary
        )
    }
}

/// A span with a short message shown under it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Label {
    /// The source range it points at.
    pub span: Span,
    /// The text shown under the span (may be empty).
    pub message: String,
}

/// One problem found in the sources: its code, severity, message, labelled spans and a hint.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// Stable code, e.g. `E0101`; documented in `docs/diagnostics.md`.
    pub code: &'static str,
    /// What is wrong, in one sentence.
    pub message: String,
    /// The main span and its label.
    pub primary: Label,
    /// Further spans with their labels (e.g. "first given here").
    pub secondary: Vec<Label>,
    /// How to fix it, when that is known.
    pub hint: Option<String>,
}

impl Diagnostic {
    /// A diagnostic of `code` (whose severity it takes) with `message` at `span`.
    pub fn new(code: Code, message: impl Into<String>, span: Span) -> Diagnostic {
        Diagnostic {
            severity: code.severity,
            code: code.code,
            message: message.into(),
            primary: Label {
                span,
                message: String::new(),
            },
            secondary: Vec::new(),
            hint: None,
        }
    }

    /// The text under the primary span.
    pub fn with_label(mut self, message: impl Into<String>) -> Diagnostic {
        self.primary.message = message.into();
        self
    }

    /// Add a further span with the text shown under it.
    pub fn with_secondary(mut self, span: Span, message: impl Into<String>) -> Diagnostic {
        self.secondary.push(Label {
            span,
            message: message.into(),
        });
        self
    }

    /// Set the hint.
    pub fn with_hint(mut self, hint: impl Into<String>) -> Diagnostic {
        self.hint = Some(hint.into());
        self
    }

    /// Whether the severity is `Error`.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// True when any diagnostic is an error.
pub fn has_errors(diags: &[Diagnostic]) -> bool {
    diags.iter().any(Diagnostic::is_error)
}
