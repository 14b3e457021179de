//! The `asmplan` binary: the command line over lang, planner, stdlib and sim.
//! The only crate that reads files, writes to the terminal and chooses exit codes; every
//! command, the REPL and the server go through the IO-free application layer in `app`.

mod app;
mod cli;
mod commands;
mod out;
mod pipeline;
mod progress;
mod repl;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() {
                app::exit::USAGE
            } else {
                app::exit::OK
            };
            let text = e.render().to_string();
            if e.use_stderr() {
                out::eprint(&text);
            } else {
                out::print(&text);
            }
            return ExitCode::from(out::finish(code));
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
        cli::Command::Validate(args) => commands::validate::run(&args, color),
        cli::Command::Repl(args) => commands::repl::run(&args, color),
        cli::Command::Completions(args) => commands::completions::completions(&args),
        cli::Command::Man => commands::completions::man(),
    };
    ExitCode::from(out::finish(code))
}
