//! One module per subcommand: each parses its arguments into the application layer's inputs,
//! calls one use case and prints the result (text or `--json`); each returns its exit code.
//! The helpers here print a failure and warnings the same way for every command.

pub mod check;
pub mod completions;
pub mod exec;
pub mod explain;
pub mod export;
pub mod lower;
pub mod plan;
pub mod repl;
pub mod run;
pub mod validate;

use crate::app::Failure;
use crate::app::input::Loaded;
use crate::out;
use serde_json::Value;

/// Print `failure` (JSON on stdout with `--json`, else rendered on stderr); its exit code.
pub fn fail(command: &str, failure: &Failure, json: bool, color: bool, what: Option<&str>) -> u8 {
    if json {
        out::println(&failure.to_json(command).to_string());
    } else {
        out::eprint(&failure.render_text(color, what));
    }
    failure.exit_code()
}

/// Print the warnings of a loaded input on stderr (in JSON they are in the document).
pub fn warnings(loaded: &Loaded, json: bool, color: bool) {
    if !json && !loaded.warnings.is_empty() {
        out::eprint(&lang::render_text(&loaded.db, &loaded.warnings, color));
    }
}

/// A JSON document with the input's warnings as `diagnostics`, printed on stdout.
pub fn print_json(mut doc: Value, loaded: Option<&Loaded>) {
    if let Some(l) = loaded
        && doc.get("diagnostics").is_none()
    {
        doc["diagnostics"] = lang::render_json(&l.db, &l.warnings);
    }
    out::println(&doc.to_string());
}
