//! Tests of the stdlib crate at its boundaries: the runtime and sandbox, `do` block checks,
//! lowering with its golden scripts, the recording robot, and the generated API docs.

mod api_doc;
mod check;
mod derived;
mod golden;
mod lower;
mod recording;
mod runtime;
mod support;
