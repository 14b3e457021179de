//! End-to-end tests of the `asmplan` binary, one module per area.

mod check;
mod circles;
mod examples;
mod exit_codes;
mod hostile;
mod io;
mod json;
mod lower;
mod pddl;
mod plan;
mod repl;
mod run;
mod support;
mod tidy;
mod validate;
