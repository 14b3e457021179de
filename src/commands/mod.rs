//! One module per subcommand; each returns its exit code.

pub mod check;
pub mod exec;
pub mod export;
pub mod lower;
pub mod plan;
pub mod repl;
pub mod run;
