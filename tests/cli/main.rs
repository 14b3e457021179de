//! End-to-end tests of the `asmplan` binary, one module per area.

mod check;
mod examples;
mod hostile;
mod lower;
mod pddl;
mod plan;
mod repl;
mod run;
mod support;
mod tidy;
