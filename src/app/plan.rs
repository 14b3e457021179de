//! Use case `plan`: load a problem, ground it, solve it; the outcome (solved, proven unsolvable,
//! stopped by a limit) with its statistics, as JSON, as an IPC plan text, or as a `Failure`.
//! Moved here from `commands/plan.rs`: `limit_text`, `to_json` (now `PlanReport::to_json`),
//! `ipc_text` and the options check (now `options::PlanOptions`).

use super::failure::Failure;
use super::input::{Input, Loaded, load};
use super::json;
use super::options::PlanOptions;
use super::progress::{Phase, Progress};
use planner::{Outcome, Plan, Stats, Task};
use serde_json::{Value, json};
use std::time::Instant;

/// A limit in one line, without the statistics (the REPL's short form).
pub fn limit_text(limit: &planner::Limit) -> String {
    let stats = planner::Stats::default();
    let what = planner::limit_progress(limit, &stats);
    match limit {
        planner::Limit::Time { .. } => format!("{what} before an answer (raise --timeout)"),
        planner::Limit::Steps { .. } => format!("{what} (raise --max-steps)"),
        planner::Limit::Memory { .. } => format!("{what} (raise --max-memory)"),
        planner::Limit::Cancelled | planner::Limit::Work { .. } | planner::Limit::EngineFault => {
            what
        }
    }
}

/// A limit with how far the search got and how to raise it.
pub fn limit_report(limit: &planner::Limit, stats: &Stats, o: &PlanOptions) -> String {
    format!(
        "{}{}",
        planner::limit_progress(limit, stats),
        raise_hint(limit, o)
    )
}

fn raise_hint(limit: &planner::Limit, o: &PlanOptions) -> &'static str {
    match limit {
        planner::Limit::Time { .. } => " (raise --timeout)",
        planner::Limit::Steps { .. } => " (raise --max-steps)",
        planner::Limit::Memory { .. } if o.max_memory.is_some() => " (raise --max-memory)",
        planner::Limit::Memory { .. } => {
            " (the default budget is half the machine's memory; --max-memory sets another)"
        }
        planner::Limit::Cancelled | planner::Limit::Work { .. } | planner::Limit::EngineFault => "",
    }
}

/// The one-word kind of a limit, for JSON.
pub fn limit_kind(limit: &planner::Limit) -> &'static str {
    match limit {
        planner::Limit::Time { .. } => "time",
        planner::Limit::Steps { .. } => "steps",
        planner::Limit::Memory { .. } => "memory",
        planner::Limit::Cancelled => "cancelled",
        planner::Limit::Work { .. } => "work",
        planner::Limit::EngineFault => "engine_fault",
    }
}

/// Ground a loaded problem under the planner's options; too large or a limit is a limit, an
/// inconsistent model a bug (a grounding failure as a `Failure`, was `ground_failed`).
pub fn ground(loaded: &Loaded, popts: &planner::Options, o: &PlanOptions) -> Result<Task, Failure> {
    planner::ground_with(&loaded.program, popts).map_err(|e| match &e {
        planner::GroundError::TooLarge { .. } => Failure::Limit(e.to_string()),
        planner::GroundError::Limit { limit, .. } => {
            Failure::Limit(format!("{e}{}", raise_hint(limit, o)))
        }
        planner::GroundError::BadModel(_) => Failure::Internal(e.to_string()),
    })
}

/// A planning run: whatever the planner answered, with the statistics (grounding included).
#[derive(Debug, Clone)]
pub struct PlanReport {
    pub loaded: Loaded,
    pub task: Task,
    pub outcome: Outcome,
    pub stats: Stats,
    /// The options as given (for the limit's hint).
    pub opts: PlanOptions,
}

/// Plan `input` with `opts`.
pub fn plan(
    input: &Input,
    opts: &PlanOptions,
    progress: &dyn Progress,
) -> Result<PlanReport, Failure> {
    let popts = opts.to_planner()?;
    let loaded = load(input)?;
    plan_loaded(loaded, opts, &popts, progress)
}

/// Plan a problem already loaded (the REPL plans its edited state this way).
pub fn plan_loaded(
    loaded: Loaded,
    opts: &PlanOptions,
    popts: &planner::Options,
    progress: &dyn Progress,
) -> Result<PlanReport, Failure> {
    progress.phase(Phase::Grounding);
    let t0 = Instant::now();
    let task = ground(&loaded, popts, opts)?;
    let ground_time = t0.elapsed();
    progress.phase(Phase::Searching);
    let outcome = planner::solve(&task, popts);
    let mut stats = outcome.stats().clone();
    stats.phases.insert(0, ("ground".into(), ground_time));
    Ok(PlanReport {
        loaded,
        task,
        outcome,
        stats,
        opts: opts.clone(),
    })
}

/// A plan found (or read from a file) and validated, ready to lower.
#[derive(Debug, Clone)]
pub struct Solved {
    pub loaded: Loaded,
    pub task: Task,
    pub plan: Plan,
    /// The engine that found it, or where it came from (`plan file sas_plan`).
    pub source: String,
    pub optimal: bool,
    pub stats: Stats,
}

impl PlanReport {
    /// `None` when a plan was found; else the failure its outcome means.
    pub fn failure(&self) -> Option<Failure> {
        let program = &self.loaded.program;
        match &self.outcome {
            Outcome::Solved { .. } => None,
            Outcome::Unsolvable { why, .. } => Some(Failure::Unsolvable {
                db: self.loaded.db.clone(),
                diagnostic: Box::new(planner::outcome_diagnostic(program, &self.task, why)),
                reason: planner::render_why(program, &self.task, why),
            }),
            Outcome::LimitReached { limit, .. } => {
                Some(Failure::Limit(limit_report(limit, &self.stats, &self.opts)))
            }
        }
    }

    /// The exit code of this run (0 when solved).
    pub fn exit_code(&self) -> u8 {
        self.failure().map_or(0, |f| f.exit_code())
    }

    /// The plan, or the failure; `solve` then validates it once more before anything runs.
    pub fn into_solved(self) -> Result<Solved, Failure> {
        if let Some(f) = self.failure() {
            return Err(f);
        }
        let Outcome::Solved {
            plan,
            engine,
            optimal,
            ..
        } = self.outcome
        else {
            return Err(Failure::Internal("a solved outcome without a plan".into()));
        };
        // `solve` validates already; this is the independent gate before anything runs.
        planner::validate(&self.task, &plan)
            .map_err(|e| Failure::Internal(format!("the plan does not validate: {e}")))?;
        Ok(Solved {
            loaded: self.loaded,
            task: self.task,
            plan,
            source: engine.name().to_string(),
            optimal,
            stats: self.stats,
        })
    }

    /// The IPC plan text when solved.
    pub fn ipc_text(&self) -> Option<String> {
        self.outcome
            .plan()
            .map(|p| ipc_text(&self.loaded.program, &self.task, p))
    }

    /// The outcome as the `plan --json` document.
    pub fn to_json(&self) -> Value {
        let body = match &self.outcome {
            Outcome::Solved {
                plan,
                engine,
                optimal,
                ..
            } => json!({
                "outcome": "solved", "engine": engine.name(), "optimal": optimal,
                "bounds": bounds_json(&self.stats.bounds),
                "n_steps": plan.steps.len(), "n_actions": plan.n_actions(),
                "steps": steps_json(&self.loaded.program, &self.task, plan),
                "stats": stats_json(&self.stats),
            }),
            Outcome::Unsolvable { .. } | Outcome::LimitReached { .. } => {
                let outcome = match self.outcome {
                    Outcome::Unsolvable { .. } => "unsolvable",
                    Outcome::Solved { .. } | Outcome::LimitReached { .. } => "limit",
                };
                let mut v = self.failure().map_or(Value::Null, |f| f.to_json("plan"));
                v["outcome"] = json!(outcome);
                match &self.outcome {
                    Outcome::Unsolvable { why, .. } => {
                        v["reason"] =
                            json!(planner::render_why(&self.loaded.program, &self.task, why));
                    }
                    Outcome::LimitReached { limit, .. } => {
                        v["limit"] = json!(limit_report(limit, &self.stats, &self.opts));
                        v["limit_kind"] = json!(limit_kind(limit));
                        v["bounds"] = bounds_json(&self.stats.bounds);
                    }
                    Outcome::Solved { .. } => {}
                }
                v["stats"] = stats_json(&self.stats);
                return v;
            }
        };
        json::envelope("plan", self.exit_code(), body)
    }
}

/// Steps as `[{"step": 1, "actions": [{"action", "args"}]}]`.
pub fn steps_json(program: &lang::model::Program, task: &Task, plan: &Plan) -> Value {
    Value::Array(
        plan.steps
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let actions: Vec<Value> = s
                    .iter()
                    .map(|&o| {
                        let op = task.op(o);
                        json!({
                            "action": program.domain.action(op.action).name,
                            "args": op.args.iter().map(|a| program.problem.object(*a).name.clone()).collect::<Vec<_>>(),
                        })
                    })
                    .collect();
                json!({"step": i + 1, "actions": actions})
            })
            .collect(),
    )
}

/// The step bounds as JSON.
pub fn bounds_json(b: &planner::Bounds) -> Value {
    json!({"lower": b.lower, "lower_source": b.source.name(), "upper": b.upper, "met": b.met()})
}

/// The planner's figures as JSON.
pub fn stats_json(stats: &Stats) -> Value {
    json!({
        "facts": stats.facts,
        "operators": stats.ops,
        "levels": stats.levels,
        "level_off": stats.level_off,
        "mutex_pairs": stats.mutex_pairs,
        "lower_bound": stats.bounds.lower,
        "peak_bytes": stats.peak_bytes,
        "nodes": stats.nodes,
        "memo_hits": stats.memo_hits,
        "memo_size": stats.memo_size,
        "graph_bytes": stats.graph_bytes,
        "attempts": stats.attempts.iter().map(|(e, n)| json!({"engine": e.name(), "note": n})).collect::<Vec<_>>(),
        "phases_ms": stats.phases.iter().map(|(n, d)| json!({"phase": n, "ms": d.as_secs_f64() * 1000.0})).collect::<Vec<_>>(),
    })
}

/// The plan in IPC format: one `(action arg…)` per line, steps in order, with the names the
/// PDDL export uses, ending in the `; cost = N (unit cost)` line that PDDL tools expect.
pub fn ipc_text(program: &lang::model::Program, task: &Task, plan: &Plan) -> String {
    let names = lang::pddl::Names::new(program);
    let mut out = String::new();
    for step in &plan.steps {
        for &o in step {
            let op = task.op(o);
            out.push_str(&names.plan_line(op.action, &op.args));
            out.push('\n');
        }
    }
    out.push_str(&format!("; cost = {} (unit cost)\n", plan.n_actions()));
    out
}
