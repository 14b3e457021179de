//! The `asmplan` binary: the command line over lang, planner, stdlib and sim.
//! The only crate that reads files, writes to the terminal and chooses exit codes; every
//! command, the REPL and the server go through the IO-free application layer in `app`.

mod app;
mod cli;
mod commands;
mod os;
mod out;
mod pipeline;
mod progress;
mod repl;
mod serve;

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
            // `--json` promises one JSON document on stdout, bad flags included.
            let argv: Vec<String> = std::env::args().collect();
            if e.use_stderr() && argv.iter().any(|a| a == "--json") {
                let command = argv.get(1).map_or("asmplan", String::as_str);
                let first = text.lines().next().unwrap_or("bad usage");
                let message = first.strip_prefix("error: ").unwrap_or(first);
                let failure = app::Failure::Usage(message.to_string());
                out::println(&failure.to_json(command).to_string());
            } else if e.use_stderr() {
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
        cli::Command::Explain(args) => commands::explain::run(&args),
        cli::Command::Completions(args) => commands::completions::completions(&args),
        cli::Command::Man => commands::completions::man(),
        cli::Command::Serve(args) => serve::run(&args),
    };
    ExitCode::from(out::finish(code))
}
