//! The `asmplan` binary: the command line over lang, planner, stdlib and sim.
//! The only crate that reads files, writes to the terminal and chooses exit codes.

mod cli;
mod commands;
mod exit;
mod pipeline;
mod repl;
mod serve;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() {
                exit::USAGE
            } else {
                exit::OK
            };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let color = pipeline::use_color(cli.color);
    let code = match cli.command {
        cli::Command::Check(args) => commands::check::run(&args, color),
        cli::Command::Plan(args) => commands::plan::run(&args, color),
        cli::Command::Lower(args) => commands::lower::run(&args, color),
        cli::Command::Exec(args) => commands::exec::run(&args, color),
        cli::Command::Run(args) => commands::run::run(&args, color),
        cli::Command::Export(args) => commands::export::run(&args, color),
        cli::Command::Repl(args) => commands::repl::run(&args, color),
        cli::Command::Serve(args) => serve::run(&args),
    };
    ExitCode::from(code)
}
