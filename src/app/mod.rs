//! The application layer: one function per use case (check, plan, lower, exec, run, export,
//! validate) taking source texts and typed options and returning a typed result or one
//! `Failure`; the JSON shapes (`json`) and the one mapping of a failure to an exit code, a
//! diagnostic and JSON (`failure`). It does no IO: it never reads a file, prints or exits.
//! The CLI (`commands`), the REPL (`repl`) and the web server (`serve`) all go through it.

pub mod check;
pub mod codes;
pub mod exec;
pub mod export;
pub mod failure;
pub mod input;
pub mod ipc;
pub mod json;
pub mod lower;
pub mod options;
pub mod plan;
pub mod progress;
pub mod run;
pub mod state;
pub mod validate;

pub use failure::{Failure, exit};
pub use input::{Input, Source};
pub use options::PlanOptions;
pub use progress::{Phase, Progress, Quiet};
