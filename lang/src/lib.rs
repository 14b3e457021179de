//! The `.asm` language front end: source texts, spans, diagnostics, the lexer and chumsky
//! parser, the checker, and the checked `model` that the planner consumes.
//! It does no IO and knows nothing of planning, Rhai, physics, files or terminals.

#![deny(clippy::unwrap_used, clippy::expect_used)]
#![warn(missing_docs)]

mod ast;
mod check;
pub mod codes;
pub mod compile;
pub mod diagnostic;
pub mod eval;
mod lexer;
pub mod model;
mod parser;
pub mod pddl;
pub mod prelude;
pub mod render;
pub mod source;
pub mod span;
pub mod suggest;
mod token;

pub use compile::{Compiled, compile};
pub use diagnostic::{Diagnostic, Label, Severity, has_errors};
pub use prelude::{AttrRule, AttrShape, Prelude};
pub use render::{render_json, render_text};
pub use source::{SourceDb, SourceFile};
pub use span::{FileId, Span};
