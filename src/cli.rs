//! The command line: one clap-derive enum whose doc comments are the help text.

use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(
    name = "asmplan",
    version,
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
    /// An interactive session: load a cell, plan, step, lower, run.
    Repl(ReplArgs),
    /// The workbench: a local web page to edit, check, plan and watch the cells of DIR.
    Serve(crate::serve::ServeArgs),
}

#[derive(Args, Debug)]
pub struct CheckArgs {
    /// `.asm` files, or one PDDL domain followed by its problem.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Print diagnostics as JSON.
    #[arg(long)]
    pub json: bool,
}

#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum Engine {
    Auto,
    Graphplan,
    Ff,
    Bfs,
}

#[derive(Args, Debug, Clone)]
pub struct PlanOpts {
    /// Return a plan with the fewest parallel steps, proven.
    #[arg(long)]
    pub optimal: bool,
    /// Search engine: Graphplan, FF-style, or Graphplan with a budget then FF.
    #[arg(long, value_enum, default_value_t = Engine::Auto)]
    pub engine: Engine,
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

#[derive(Args, Debug)]
pub struct PlanArgs {
    /// A `.asm` file, or a PDDL domain and problem.
    #[arg(required = true, num_args = 1..=2)]
    pub files: Vec<PathBuf>,
    #[command(flatten)]
    pub opts: PlanOpts,
    /// Print the outcome as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write the plan in IPC format (one `(action args…)` per line).
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Overwrite the output file if it exists.
    #[arg(long)]
    pub force: bool,
}

#[derive(Args, Debug)]
pub struct LowerArgs {
    /// A `.asm` file.
    pub file: PathBuf,
    #[command(flatten)]
    pub opts: PlanOpts,
    /// Write the script here instead of standard output.
    #[arg(short, long)]
    pub output: Option<PathBuf>,
    /// Overwrite the output file if it exists.
    #[arg(long)]
    pub force: bool,
}

#[derive(Args, Debug)]
pub struct ExecArgs {
    /// A Rhai script written by `asmplan lower`.
    pub script: PathBuf,
    /// Run against the recording robot (a symbolic check, no physics).
    #[arg(long)]
    pub dry_run: bool,
}

#[derive(Args, Debug)]
pub struct RunArgs {
    /// A `.asm` file with geometry.
    pub file: PathBuf,
    #[command(flatten)]
    pub opts: PlanOpts,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
    /// Draw the table from above as SVG.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Write poses per step for replay.
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// Inject a fault, e.g. `slip:TUBE`, `missing:TUBE`, `moved:FASTENER` (repeatable).
    #[arg(long)]
    pub fault: Vec<String>,
    /// Overwrite output files if they exist.
    #[arg(long)]
    pub force: bool,
}

#[derive(Args, Debug)]
pub struct ExportArgs {
    /// A `.asm` file.
    pub file: PathBuf,
    /// Write DIR/domain.pddl and DIR/problem.pddl.
    #[arg(long, required = true)]
    pub pddl: PathBuf,
    /// Overwrite existing files.
    #[arg(long)]
    pub force: bool,
}

#[derive(Args, Debug)]
pub struct ReplArgs {
    /// A `.asm` file to load first.
    pub file: Option<PathBuf>,
}
