//! Use case `lower`: a problem planned (or a plan read from a file and validated), lowered to
//! a generic-level Rhai robot program by `stdlib`. Returns the script and its figures.

use super::failure::Failure;
use super::input::{Input, Source, load};
use super::json;
use super::options::PlanOptions;
use super::plan::{Solved, plan_loaded};
use super::progress::{Phase, Progress};
use super::validate::solved_from_plan;
use serde_json::{Value, json};

/// A plan and its robot program.
#[derive(Debug, Clone)]
pub struct Lowered {
    pub solved: Solved,
    pub program: stdlib::Program,
}

/// Plan `input` (or take the plan in `plan_file`) and validate it: the shared front half of
/// `lower` and `run`.
pub fn solve(
    input: &Input,
    opts: &PlanOptions,
    plan_file: Option<&Source>,
    progress: &dyn Progress,
) -> Result<Solved, Failure> {
    solve_checked(input, opts, plan_file, progress, false)
}

/// `solve` for a command that simulates: a cell whose numbers the physics sandbox cannot take
/// (E0507, e.g. a 100 m reach that planning benchmarks use) is refused before any planning.
pub fn solve_for_sim(
    input: &Input,
    opts: &PlanOptions,
    plan_file: Option<&Source>,
    progress: &dyn Progress,
) -> Result<Solved, Failure> {
    solve_checked(input, opts, plan_file, progress, true)
}

fn solve_checked(
    input: &Input,
    opts: &PlanOptions,
    plan_file: Option<&Source>,
    progress: &dyn Progress,
    for_sim: bool,
) -> Result<Solved, Failure> {
    let popts = opts.to_planner()?;
    let loaded = load(input)?;
    if for_sim {
        let errors = stdlib::prelude::check_attr_ranges(&loaded.program);
        if !errors.is_empty() {
            return Err(Failure::Input {
                db: loaded.db,
                diagnostics: errors,
            });
        }
    }
    match plan_file {
        Some(p) => solved_from_plan(loaded, p, progress),
        None => plan_loaded(loaded, opts, &popts, progress)?.into_solved(),
    }
}

/// Lower a solved problem; `source_name` is the `.asm` name for the script's header.
pub fn lower_solved(solved: Solved, progress: &dyn Progress) -> Result<Lowered, Failure> {
    progress.phase(Phase::Lowering);
    let name = solved
        .loaded
        .db
        .files()
        .next()
        .map(|(_, f)| f.name.clone())
        .unwrap_or_default();
    let opts = stdlib::LowerOptions {
        source_name: Some(&name),
        sources: Some(&solved.loaded.db),
        planner: Some(&solved.source),
    };
    let program =
        match stdlib::lower_with(&solved.loaded.program, &solved.task, &solved.plan, &opts) {
            Ok(p) => p,
            Err(stdlib::LowerError::DoBlocks(d)) => {
                return Err(Failure::Input {
                    db: solved.loaded.db.clone(),
                    diagnostics: d,
                });
            }
            Err(e @ stdlib::LowerError::BadPlan(_)) => {
                return Err(Failure::Internal(e.to_string()));
            }
        };
    Ok(Lowered { solved, program })
}

/// `lower`: plan (or read the plan) and lower.
pub fn lower(
    input: &Input,
    opts: &PlanOptions,
    plan_file: Option<&Source>,
    progress: &dyn Progress,
) -> Result<Lowered, Failure> {
    lower_solved(solve(input, opts, plan_file, progress)?, progress)
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

impl Lowered {
    /// "(N lines, S steps, A actions)".
    pub fn figures(&self) -> String {
        let (s, a) = (self.solved.plan.steps.len(), self.solved.plan.n_actions());
        format!(
            "{} lines, {s} step{}, {a} action{}",
            self.program.script.lines().count(),
            plural(s),
            plural(a)
        )
    }

    /// `lower --json`: the script and its figures; `wrote` when it went to a file.
    pub fn to_json(&self, wrote: Option<&str>) -> Value {
        json::envelope(
            "lower",
            0,
            json!({
                "planner": self.solved.source,
                "optimal": self.solved.optimal,
                "stats": super::plan::stats_json(&self.solved.stats),
                "n_steps": self.solved.plan.steps.len(),
                "n_actions": self.solved.plan.n_actions(),
                "lines": self.program.script.lines().count(),
                "wrote": wrote,
                "script": if wrote.is_some() { Value::Null } else { json!(self.program.script) },
            }),
        )
    }
}
