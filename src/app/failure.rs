//! `Failure`: every way a use case can end without its result, as one enum, and the one place
//! that maps a failure to its exit code, its diagnostic text and its JSON. It knows nothing of
//! terminals or files: the caller prints what it returns.

use super::json;
use lang::{Diagnostic, SourceDb};
use serde_json::{Value, json};

/// Exit codes, one meaning each (documented in docs/cli.md).
pub mod exit {
    /// Success: no errors, plan found, every joint verified.
    pub const OK: u8 = 0;
    /// The input has errors (diagnostics were printed).
    pub const INPUT: u8 = 1;
    /// Usage or IO problem: bad flags, missing file, refusing to overwrite, a failed write.
    pub const USAGE: u8 = 2;
    /// The planner proved there is no plan.
    pub const UNSOLVABLE: u8 = 3;
    /// A limit (time, steps, memory, size) was reached before an answer.
    pub const LIMIT: u8 = 4;
    /// Execution (recording robot or simulation) failed.
    pub const EXEC_FAILED: u8 = 5;
    /// A plan given with `validate` or `--plan` is not a valid plan of the problem.
    pub const PLAN_INVALID: u8 = 6;
    /// An internal error (a bug in asmplan): please report it.
    pub const INTERNAL: u8 = 70;
    /// Standard output was closed by the reader (`| head`): the conventional 128 + SIGPIPE.
    pub const BROKEN_PIPE: u8 = 141;
}

/// Why a use case produced no result.
#[derive(Debug, Clone)]
pub enum Failure {
    /// A bad option value or combination (exit 2).
    Usage(String),
    /// A file could not be read or written (exit 2); the message names it and why.
    Io(String),
    /// The input has errors: every diagnostic, with the sources to render them (exit 1).
    Input {
        db: SourceDb,
        diagnostics: Vec<Diagnostic>,
    },
    /// The input cannot be used for this command, said in one line (exit 1): a problem without
    /// geometry for `run`, a script whose scene does not build.
    Unusable(String),
    /// The planner proved there is no plan (exit 3).
    Unsolvable {
        db: SourceDb,
        diagnostic: Box<Diagnostic>,
        reason: String,
    },
    /// A limit stopped the work before an answer (exit 4).
    Limit(String),
    /// A plan made elsewhere does not solve the problem (exit 6): the first failing step (1-based),
    /// its action as written, and what is wrong.
    PlanInvalid {
        db: SourceDb,
        diagnostic: Box<Diagnostic>,
        step: Option<usize>,
        action: Option<String>,
        reason: String,
    },
    /// Execution failed (exit 5): a one-line message, context lines, an optional diagnostic
    /// at the `.asm` action, and the report as JSON when there is one.
    Exec {
        message: String,
        context: Vec<String>,
        diagnostic: Option<(SourceDb, Box<Diagnostic>)>,
        report: Option<Value>,
    },
    /// A bug in asmplan (exit 70).
    Internal(String),
}

impl Failure {
    /// The process exit code for this failure.
    pub fn exit_code(&self) -> u8 {
        match self {
            Failure::Usage(_) | Failure::Io(_) => exit::USAGE,
            Failure::Input { .. } | Failure::Unusable(_) => exit::INPUT,
            Failure::Unsolvable { .. } => exit::UNSOLVABLE,
            Failure::Limit(_) => exit::LIMIT,
            Failure::PlanInvalid { .. } => exit::PLAN_INVALID,
            Failure::Exec { .. } => exit::EXEC_FAILED,
            Failure::Internal(_) => exit::INTERNAL,
        }
    }

    /// A one-word kind for JSON and tests.
    pub fn kind(&self) -> &'static str {
        match self {
            Failure::Usage(_) => "usage",
            Failure::Io(_) => "io",
            Failure::Input { .. } => "input",
            Failure::Unusable(_) => "unusable",
            Failure::Unsolvable { .. } => "unsolvable",
            Failure::Limit(_) => "limit",
            Failure::PlanInvalid { .. } => "plan_invalid",
            Failure::Exec { .. } => "exec_failed",
            Failure::Internal(_) => "internal",
        }
    }

    /// The one-line summary (without the `error: ` prefix).
    pub fn message(&self) -> String {
        match self {
            Failure::Usage(m)
            | Failure::Io(m)
            | Failure::Unusable(m)
            | Failure::Limit(m)
            | Failure::Exec { message: m, .. } => m.clone(),
            Failure::Internal(m) => format!("internal error: {m}"),
            Failure::Input { diagnostics, .. } => {
                let n = diagnostics.iter().filter(|d| d.is_error()).count();
                format!("the input has {n} error{}", if n == 1 { "" } else { "s" })
            }
            Failure::Unsolvable { reason, .. } => format!("no plan: {reason}"),
            Failure::PlanInvalid { reason, .. } => reason.clone(),
        }
    }

    /// What to print on standard error: rendered diagnostics, then `error: …` lines.
    /// `what` names the goal of the command in "nothing to …" messages (`run`, `lower`).
    pub fn render_text(&self, color: bool, what: Option<&str>) -> String {
        let nothing = |m: String| match what {
            Some(w) => format!("error: nothing to {w}: {m}\n"),
            None => format!("error: {m}\n"),
        };
        match self {
            Failure::Input { db, diagnostics } => lang::render_text(db, diagnostics, color),
            Failure::Unsolvable {
                db,
                diagnostic,
                reason,
            } => {
                let mut s = lang::render_text(db, std::slice::from_ref(diagnostic), color);
                s.push_str(&nothing(reason.clone()));
                s
            }
            Failure::Limit(m) => nothing(m.clone()),
            Failure::PlanInvalid { db, diagnostic, .. } => {
                let mut s = lang::render_text(db, std::slice::from_ref(diagnostic), color);
                s.push_str(&format!("error: {}\n", self.message()));
                s
            }
            Failure::Exec {
                message,
                context,
                diagnostic,
                ..
            } => {
                let mut s = format!("error: {message}\n");
                for c in context {
                    s.push_str(&format!("  = {c}\n"));
                }
                if let Some((db, d)) = diagnostic {
                    s.push_str(&lang::render_text(db, std::slice::from_ref(d), color));
                }
                s
            }
            Failure::Usage(_) | Failure::Io(_) | Failure::Unusable(_) | Failure::Internal(_) => {
                format!("error: {}\n", self.message())
            }
        }
    }

    /// The diagnostics of this failure as JSON (the same shape as `check --json`).
    pub fn diagnostics_json(&self) -> Value {
        match self {
            Failure::Input { db, diagnostics } => lang::render_json(db, diagnostics),
            Failure::Unsolvable { db, diagnostic, .. }
            | Failure::PlanInvalid { db, diagnostic, .. } => {
                lang::render_json(db, std::slice::from_ref(diagnostic))
            }
            Failure::Exec {
                diagnostic: Some((db, d)),
                ..
            } => lang::render_json(db, std::slice::from_ref(d)),
            Failure::Exec { .. }
            | Failure::Usage(_)
            | Failure::Io(_)
            | Failure::Unusable(_)
            | Failure::Limit(_)
            | Failure::Internal(_) => Value::Array(Vec::new()),
        }
    }

    /// The whole failure as the JSON document a command prints on standard output.
    pub fn to_json(&self, command: &str) -> Value {
        let mut error = json!({
            "kind": self.kind(),
            "message": self.message(),
            "diagnostics": self.diagnostics_json(),
        });
        match self {
            Failure::PlanInvalid { step, action, .. } => {
                error["step"] = json!(step);
                error["action"] = json!(action);
            }
            Failure::Exec {
                context, report, ..
            } => {
                error["context"] = json!(context);
                if let Some(r) = report {
                    error["report"] = r.clone();
                }
            }
            Failure::Usage(_)
            | Failure::Io(_)
            | Failure::Input { .. }
            | Failure::Unusable(_)
            | Failure::Unsolvable { .. }
            | Failure::Limit(_)
            | Failure::Internal(_) => {}
        }
        json::envelope(command, self.exit_code(), json!({ "error": error }))
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message())
    }
}
