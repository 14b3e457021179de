//! Why a robot program stopped: the error kinds, the error with its script positions, and the
//! translation of Rhai's compile and run errors into them (sandbox and limit errors named as such).
//! It knows nothing of robots or of the source map.

use rhai::{EvalAltResult, ParseError, ParseErrorType};

/// Why a run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// The script does not compile.
    Syntax,
    /// The script reached for something the sandbox does not offer (files, modules, `eval`,
    /// functions outside the robot API).
    Sandbox,
    /// A limit (operations, call depth, sizes, robot calls) was reached.
    Limit,
    /// The robot refused or failed a command.
    Robot,
    /// Any other script error (wrong argument, unknown object, steps out of order, …).
    Script,
}

/// A run error with where it happened in the script. Lines are 1-based script lines.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RuntimeError {
    /// What kind of error it is.
    pub kind: ErrorKind,
    /// The error message.
    pub message: String,
    /// The line where the error arose (inside an action function, if it arose there).
    pub line: Option<usize>,
    /// The column (1-based) where the error arose, when known.
    pub column: Option<usize>,
    /// The line of the outermost call on the way there: in a lowered script, the plan step's
    /// action call. `None` when the error arose at the top level.
    pub call_line: Option<usize>,
    /// The plan step (0-based, as in `Plan::steps`) that was open, if any.
    pub step: Option<usize>,
}

impl std::fmt::Display for RuntimeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some(l) = self.line {
            write!(f, "line {l}: ")?;
        }
        f.write_str(&self.message)?;
        if let Some(s) = self.step {
            write!(f, " (in plan step {})", s + 1)?;
        }
        Ok(())
    }
}

impl std::error::Error for RuntimeError {}

pub(crate) fn internal(message: String) -> RuntimeError {
    RuntimeError {
        kind: ErrorKind::Script,
        message,
        line: None,
        column: None,
        call_line: None,
        step: None,
    }
}

/// Rhai's type names in a signature, as a script writer knows them.
fn friendly_types(sig: &str) -> String {
    sig.replace("&str | ImmutableString | String", "string")
        .replace("i64", "integer")
        .replace("f64", "number")
        .replace("stdlib::engine::ObjHandle", "object")
}

/// A compile error as a runtime error; `import` and `eval` are sandbox errors.
// Rhai's error enums are `#[non_exhaustive]`: a catch-all arm is required.
#[allow(clippy::wildcard_enum_match_arm)]
pub fn from_parse(e: &ParseError) -> RuntimeError {
    let (kind, message) = match &*e.0 {
        ParseErrorType::Reserved(w) if w == "import" || w == "export" => (
            ErrorKind::Sandbox,
            format!("`{w}` is not available: robot programs cannot load modules or files"),
        ),
        ParseErrorType::BadInput(rhai::LexError::ImproperSymbol(s, _)) if s == "eval" => (
            ErrorKind::Sandbox,
            "`eval` is disabled: robot programs cannot run generated code".to_string(),
        ),
        other => (ErrorKind::Syntax, other.to_string()),
    };
    RuntimeError {
        kind,
        message,
        line: e.1.line(),
        column: e.1.position(),
        call_line: None,
        step: None,
    }
}

/// A script error with its positions (the innermost, and the outermost call site).
// Rhai's error enums are `#[non_exhaustive]`: catch-all arms are required.
#[allow(clippy::wildcard_enum_match_arm)]
pub(crate) fn from_eval(
    e: &EvalAltResult,
    robot_failed: bool,
    step: Option<usize>,
) -> RuntimeError {
    let call_line = match e {
        EvalAltResult::ErrorInFunctionCall(_, _, _, pos) => pos.line(),
        _ => None,
    };
    let inner = e.unwrap_inner();
    let pos = inner.position();
    let (kind, message) = match inner {
        EvalAltResult::ErrorTooManyOperations(_) => (
            ErrorKind::Limit,
            "the script ran past its operation limit (an endless loop?)".to_string(),
        ),
        EvalAltResult::ErrorStackOverflow(_) => (
            ErrorKind::Limit,
            "the script nested calls past the call-depth limit".to_string(),
        ),
        EvalAltResult::ErrorDataTooLarge(what, _) => {
            (ErrorKind::Limit, format!("limit reached: {what}"))
        }
        EvalAltResult::ErrorFunctionNotFound(sig, _)
            if !sig.starts_with(|c: char| c.is_alphabetic() || c == '_') =>
        {
            let (op, types) = sig.split_once(' ').unwrap_or((sig, ""));
            let types = friendly_types(types);
            let hint = if op == "+" && types.contains("string") {
                "; build text with backquotes: `a ${x} b`"
            } else {
                ""
            };
            (
                ErrorKind::Script,
                format!("`{op}` does not apply to {types}{hint}"),
            )
        }
        EvalAltResult::ErrorFunctionNotFound(sig, _) => {
            let name = sig.split(" (").next().unwrap_or(sig).to_string();
            let hint = crate::catalogue::suggest(&name)
                .map(|n| format!("did you mean `{n}`? "))
                .unwrap_or_default();
            let kind = if crate::catalogue::lookup(&name).is_some() {
                ErrorKind::Script
            } else {
                ErrorKind::Sandbox
            };
            let what = if kind == ErrorKind::Script {
                format!(
                    "`{name}` was called with arguments it does not take {}",
                    friendly_types(sig.trim_start_matches(name.as_str()).trim())
                )
            } else {
                format!(
                    "unknown function `{name}`: {hint}robot programs can call only the robot API \
                     (docs/robot-api.md); there is no file, module or eval access"
                )
            };
            (kind, what)
        }
        EvalAltResult::ErrorRuntime(d, _) => {
            let kind = if robot_failed {
                ErrorKind::Robot
            } else {
                ErrorKind::Script
            };
            (kind, d.to_string())
        }
        other => {
            let s = other.to_string();
            let s = match s.rfind(" (line ") {
                Some(i) => s[..i].to_string(),
                None => s,
            };
            (ErrorKind::Script, s)
        }
    };
    RuntimeError {
        kind,
        message,
        line: pos.line(),
        column: pos.position(),
        call_line: call_line.filter(|&l| Some(l) != pos.line()),
        step,
    }
}
