//! The `.asm` language front end: source texts, spans, diagnostics, the lexer and chumsky
//! parser, the checker, and the checked `model` that the planner consumes.
//! It does no IO and knows nothing of planning, Rhai, physics, files or terminals.

#![deny(clippy::unwrap_used, clippy::expect_used)]

pub mod diagnostic;
pub mod model;
pub mod pddl;
pub mod prelude;
pub mod source;
pub mod span;

pub use prelude::{AttrRule, AttrShape, Prelude};
pub use diagnostic::{Diagnostic, Label, Severity, has_errors};
pub use source::{SourceDb, SourceFile};
pub use span::{FileId, Span};
