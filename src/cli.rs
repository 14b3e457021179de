//! The command line: one clap-derive enum whose doc comments are the help text, the man page
//! and the shell completions. Parsing only: values become the application layer's options.

use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(
    name = "asmplan",
    version,
    propagate_version = true,
    about = "Plan, program and simulate robot welding assemblies"
)]
pub struct Cli {
    /// When to colour diagnostics (NO_COLOR is respected with `auto`).
    #[arg(long, value_enum, default_value_t = ColorChoice::Auto, global = true)]
    pub color: ColorChoice,
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum ColorChoice {
    Auto,
    Always,
    Never,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Parse and check `.asm` (or PDDL domain + problem) files; report every diagnostic.
    Check(CheckArgs),
    /// Plan a problem: print the parallel steps and the statistics.
    Plan(PlanArgs),
    /// Lower a problem's plan into a generic-level Rhai robot program.
    Lower(LowerArgs),
    /// Run a lowered Rhai robot program.
    Exec(ExecArgs),
    /// Check, plan, validate, lower and simulate a problem in the physics sandbox.
    Run(RunArgs),
    /// Write a `.asm` problem as PDDL domain and problem files.
    Export(ExportArgs),
    /// Check a plan made elsewhere (IPC format) against a problem, as VAL does.
    Validate(ValidateArgs),
    /// An interactive session: load a cell, plan, step, lower, run.
    Repl(ReplArgs),
    /// Explain a diagnostic code (`asmplan explain E0212`), or print the whole index with `--all`.
    Explain(ExplainArgs),
    /// Print a shell completion script (bash, zsh, fish, elvish, powershell).
    Completions(CompletionsArgs),
    /// Print the manual page (roff) on standard output.
    Man,
    /// The workbench: a local web page to edit, check, plan and watch the cells of DIR.
    Serve(ServeArgs),
}

#[derive(Args, Debug)]
pub struct CheckArgs {
    /// `.asm` files (`-` for standard input), or one PDDL domain followed by its problem.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Print the diagnostics and a summary per file as JSON on standard output.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug, Clone)]
pub struct PlanOpts {
    /// Return a plan with the fewest parallel steps, proven.
    #[arg(long)]
    pub optimal: bool,
    /// Search engine: auto (FF first, then the lower bound and optimal search within a work
    /// budget), Graphplan, FF, breadth-first, or SAT over the planning graph.
    #[arg(long, default_value = "auto", value_parser = clap::builder::PossibleValuesParser::new(crate::app::options::engine_names()))]
    pub engine: String,
    /// Give up after this many seconds.
    #[arg(long)]
    pub timeout: Option<f64>,
    /// Give up past this many parallel steps.
    #[arg(long)]
    pub max_steps: Option<usize>,
    /// Give up past this much memory for the search, in MiB.
    #[arg(long)]
    pub max_memory: Option<usize>,
}

impl PlanOpts {
    /// The application layer's options.
    pub fn to_app(&self) -> crate::app::PlanOptions {
        crate::app::PlanOptions {
            optimal: self.optimal,
            engine: Some(self.engine.clone()),
            timeout: self.timeout,
            max_steps: self.max_steps,
            max_memory: self.max_memory,
            default_memory: Some(crate::os::default_memory_mb()),
            cancel: None,
        }
    }

    /// `to_app` with Ctrl-C stopping the planner (the commands; the REPL has its own handler).
    pub fn to_app_cancellable(&self) -> crate::app::PlanOptions {
        crate::app::PlanOptions {
            cancel: Some(crate::os::cancel_flag()),
            ..self.to_app()
        }
    }
}

#[derive(Args, Debug)]
pub struct PlanArgs {
    /// A `.asm` file (`-` for standard input), or a PDDL domain and problem.
    #[arg(required = true, num_args = 1..=2)]
    pub files: Vec<PathBuf>,
    #[command(flatten)]
    pub opts: PlanOpts,
    /// Print the outcome as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write the plan in IPC format (one `(action args…)` per line); `-` for standard output.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Overwrite the output file (or write through a symlink) if it exists.
    #[arg(long)]
    pub force: bool,
}

#[derive(Args, Debug)]
pub struct LowerArgs {
    /// A `.asm` file (`-` for standard input).
    pub file: PathBuf,
    #[command(flatten)]
    pub opts: PlanOpts,
    /// Lower this plan (IPC format, e.g. Fast Downward's `sas_plan`) instead of planning.
    #[arg(long, value_name = "PLAN")]
    pub plan: Option<PathBuf>,
    /// Print the figures (and the script, without `-o`) as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write the script here instead of standard output (`-`: standard output).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Overwrite the output file (or write through a symlink) if it exists.
    #[arg(long)]
    pub force: bool,
}

#[derive(Args, Debug)]
pub struct ExecArgs {
    /// A Rhai script written by `asmplan lower` (`-` for standard input).
    pub script: PathBuf,
    /// Run against the recording robot (a symbolic check, no physics).
    #[arg(long)]
    pub dry_run: bool,
    /// Print the call trace or the report as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct RunArgs {
    /// A `.asm` file with geometry (`-` for standard input).
    pub file: PathBuf,
    #[command(flatten)]
    pub opts: PlanOpts,
    /// Simulate this plan (IPC format, e.g. Fast Downward's `sas_plan`) instead of planning.
    #[arg(long, value_name = "PLAN")]
    pub plan: Option<PathBuf>,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
    /// Draw the table from above as SVG.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Write the motion trace (every body at 30 Hz, joint angles, events; docs/sim.md).
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// Inject a fault (repeatable): `slip:TUBE` (the grip gives way while carried),
    /// `missing:TUBE` (not in its container), `moved:FASTENER[:DX,DY]` (displaced DX mm along
    /// its axis and DY mm across; default 0,30).
    #[arg(long)]
    pub fault: Vec<String>,
    /// When a step fails: observe the cell, plan again from what is there and carry on, at
    /// most N times (default 3; each replan under the planner's limits).
    #[arg(long, value_name = "N", num_args = 0..=1, default_missing_value = "3", require_equals = true)]
    pub replan: Option<usize>,
    /// Overwrite output files (or write through symlinks) if they exist.
    #[arg(long)]
    pub force: bool,
}

#[derive(Args, Debug)]
pub struct ExportArgs {
    /// A `.asm` file (`-` for standard input).
    pub file: PathBuf,
    /// Write DIR/domain.pddl and DIR/problem.pddl.
    #[arg(long, required = true)]
    pub pddl: PathBuf,
    /// Print the files written as JSON.
    #[arg(long)]
    pub json: bool,
    /// Overwrite existing files.
    #[arg(long)]
    pub force: bool,
}

#[derive(Args, Debug)]
pub struct ValidateArgs {
    /// FILE.asm PLAN, or DOMAIN.pddl PROBLEM.pddl PLAN.
    #[arg(required = true, num_args = 2..=3, value_name = "FILES")]
    pub files: Vec<PathBuf>,
    /// Print the verdict as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct ReplArgs {
    /// A `.asm` file to load first.
    pub file: Option<PathBuf>,
}

#[derive(Args, Debug)]
pub struct ExplainArgs {
    /// A diagnostic code such as `E0212` or `W0230` (as printed in brackets by every command).
    #[arg(required_unless_present = "all", conflicts_with = "all")]
    pub code: Option<String>,
    /// Print every code, as the Markdown of docs/diagnostics.md.
    #[arg(long)]
    pub all: bool,
    /// Print the entry (or every entry) as JSON on standard output.
    #[arg(long)]
    pub json: bool,
}

#[derive(Args, Debug)]
pub struct CompletionsArgs {
    /// The shell to complete for.
    #[arg(value_enum)]
    pub shell: clap_complete::Shell,
}

/// `asmplan serve`'s arguments.
#[derive(Args, Debug)]
pub struct ServeArgs {
    /// The folder whose `.asm` files the workbench edits (default: the current directory).
    pub dir: Option<PathBuf>,
    /// Address to listen on; loopback unless you say otherwise (port 0 picks a free port).
    #[arg(long, default_value = "127.0.0.1:8765")]
    pub addr: std::net::SocketAddr,
    /// Open the workbench in the default browser.
    #[arg(long)]
    pub open: bool,
    /// Stop a plan, lower or run the page asked for after this many seconds.
    #[arg(long, default_value_t = 300)]
    pub job_timeout: u64,
}
