//! The planner's one door: `solve` answers the trivial cases, computes the lower bound,
//! dispatches to an engine through a name → function table, and gates every plan through
//! `validate`, settling "optimal" from the bounds. `auto` is cheap first: FF with packing,
//! then step-optimal search between the bounds within a budget of work.

use crate::budget::Budget;
use crate::landmarks::ResourceBound;
use crate::task::{FactId, Plan, Task};
use crate::vocab::{
    BoundSource, Engine, Limit, Options, Outcome, Stats, Why, limit, solved, unsolvable,
};
use crate::{bfs, ff, graphplan, validate};
use std::time::Instant;

/// An engine: runs on a task within a budget, adding to the stats.
type EngineFn = fn(&Task, &Options, &Budget, &mut Stats) -> Outcome;

/// The engines by name, for the CLI's `--engine` and the REPL.
pub const ENGINES: &[(&str, Engine)] = &[
    ("auto", Engine::Auto),
    ("graphplan", Engine::Graphplan),
    ("ff", Engine::Ff),
    ("bfs", Engine::Bfs),
    ("sat", Engine::Sat),
];

fn engine_fn(engine: Engine) -> EngineFn {
    match engine {
        Engine::Auto => run_auto,
        Engine::Graphplan => graphplan::run,
        Engine::Ff => ff::run,
        Engine::Bfs => bfs::run,
        Engine::Sat => crate::sat::run,
    }
}

/// Bytes of planning graph and memo `auto`'s improvement may build beyond the task.
const IMPROVE_GRAPH_BYTES: usize = 16 << 20;

/// Plans `task` with the engine and limits in `opts`.
pub fn solve(task: &Task, opts: &Options) -> Outcome {
    let mut budget = Budget::new(opts);
    budget.base_bytes = task.bytes();
    let mut stats = Stats {
        facts: task.facts.len(),
        ops: task.ops.len(),
        ..Stats::default()
    };
    let t0 = Instant::now();
    if let Some(outcome) = trivial(task, &mut stats) {
        stats.phase("check", t0);
        let outcome = gate(task, opts, outcome);
        return match task.partial {
            true => no_proof_from_a_partial_task(outcome),
            false => outcome,
        };
    }
    stats.bounds.raise(1, BoundSource::Trivial);
    stats.phase("check", t0);
    let outcome = match budget.check() {
        Ok(()) => engine_fn(opts.engine)(task, opts, &budget, &mut stats),
        Err(l) => limit(l, &mut stats),
    };
    let mut outcome = gate(task, opts, outcome);
    if task.partial {
        outcome = no_proof_from_a_partial_task(outcome);
    }
    let (Outcome::Solved { stats, .. }
    | Outcome::Unsolvable { stats, .. }
    | Outcome::LimitReached { stats, .. }) = &mut outcome;
    stats.peak_bytes = stats.peak_bytes.max(budget.peak_bytes());
    outcome
}

/// A task grounded group by group lacks operators the problem has: "no plan" on it proves
/// nothing about the problem, so it is reported as the search having run out of work.
fn no_proof_from_a_partial_task(outcome: Outcome) -> Outcome {
    match outcome {
        Outcome::Unsolvable { mut stats, .. } => {
            stats.attempts.push((
                Engine::Auto,
                "no plan among the operators grounded group by group; that proves nothing about the whole problem".into(),
            ));
            let nodes = stats.nodes;
            Outcome::LimitReached {
                limit: Limit::Work { nodes },
                stats,
            }
        }
        other @ (Outcome::Solved { .. } | Outcome::LimitReached { .. }) => other,
    }
}

/// The gate: nothing leaves unvalidated, and "optimal" means the bounds meet.
fn gate(task: &Task, opts: &Options, outcome: Outcome) -> Outcome {
    match outcome {
        Outcome::Solved {
            plan,
            engine,
            mut stats,
            ..
        } => match validate(task, &plan) {
            Ok(()) => match opts.max_steps {
                Some(max) if plan.steps.len() > max => Outcome::LimitReached {
                    limit: Limit::Steps { max },
                    stats,
                },
                _ => {
                    stats.bounds.upper = Some(plan.steps.len());
                    Outcome::Solved {
                        plan,
                        engine,
                        optimal: stats.bounds.met(),
                        stats,
                    }
                }
            },
            Err(fault) => {
                stats.attempts.push((
                    engine,
                    format!("internal error: plan failed validation: {fault}"),
                ));
                Outcome::LimitReached {
                    limit: Limit::EngineFault,
                    stats,
                }
            }
        },
        other @ (Outcome::Unsolvable { .. } | Outcome::LimitReached { .. }) => other,
    }
}

/// Goals already true, or goals no action can ever reach: answered before any engine.
fn trivial(task: &Task, stats: &mut Stats) -> Option<Outcome> {
    let init: std::collections::HashSet<FactId> = task.init.iter().copied().collect();
    if task.goal.iter().all(|g| init.contains(g)) {
        return Some(solved(Plan::default(), Engine::Auto, stats));
    }
    let reach = crate::graph::relaxed_reachable(task);
    let unreachable: Vec<FactId> = task
        .goal
        .iter()
        .copied()
        .filter(|g| !reach.contains(g.idx()))
        .collect();
    if !unreachable.is_empty() {
        return Some(unsolvable(Why::Unreachable { goals: unreachable }, stats));
    }
    None
}

/// Cheap first: FF's plan, the resource-landmark lower bound, and when they do not meet,
/// Graphplan's levels between them within `opts.work.improve` (its plan is then optimal, or
/// its failures prove FF's plan optimal or raise the bound). With `optimal`, the SAT engine
/// answers (it proves what Graphplan's search cannot).
fn run_auto(task: &Task, opts: &Options, budget: &Budget, stats: &mut Stats) -> Outcome {
    if opts.optimal {
        // SAT between FF's plan and the lower bound proves what Graphplan's search cannot.
        return crate::sat::run(task, opts, budget, stats);
    }
    if task.partial {
        // Landmarks and step-optimal search on a part of the problem would prove nothing.
        stats.attempts.push((
            Engine::Auto,
            format!(
                "grounded goal group by goal group ({} operators): FF's plan, no lower bound",
                task.ops.len()
            ),
        ));
        return ff::run(task, opts, budget, stats);
    }
    let t0 = Instant::now();
    let mut bound = ResourceBound::new(task, budget);
    stats
        .bounds
        .raise(bound.bound(&task.goal), BoundSource::ResourceLandmarks);
    stats.phase("landmarks", t0);
    let ff_out = ff::run(task, opts, budget, stats);
    let (plan, ff_stats) = match ff_out {
        Outcome::Solved { plan, stats, .. } => (plan, stats),
        Outcome::Unsolvable { .. } => {
            // FF's exhaustion names every goal; Graphplan's proof names the ones that
            // conflict, when it finds one within the budget of work.
            let mut st = ff_out.stats().clone();
            return match graphplan::run(task, opts, &budget.with_work(opts.work.improve), &mut st) {
                gp @ Outcome::Unsolvable { .. } => gp,
                Outcome::Solved { .. } | Outcome::LimitReached { .. } => ff_out,
            };
        }
        Outcome::LimitReached {
            limit: limit @ (Limit::Time { .. } | Limit::Cancelled),
            ..
        } => {
            let mut st = ff_out.stats().clone();
            return crate::vocab::limit(limit, &mut st);
        }
        Outcome::LimitReached { stats: st, .. } => {
            // FF ran out of memory or work: only the step-optimal search is left.
            *stats = st;
            return graphplan::run(task, opts, budget, stats);
        }
    };
    *stats = ff_stats;
    let steps = plan.steps.len();
    if stats.bounds.lower >= steps {
        stats.attempts.push((
            Engine::Auto,
            format!("FF's {steps} steps meet the lower bound: optimal"),
        ));
        return solved(plan, Engine::Ff, stats);
    }
    // Between the bounds: step-optimal search below FF's plan.
    // Its graph is capped too: building a large one costs seconds no work count sees.
    let mut work = budget.with_work(opts.work.improve);
    work.max_bytes = work
        .max_bytes
        .min(work.base_bytes.saturating_add(IMPROVE_GRAPH_BYTES));
    let mut bound = Some(bound);
    let answer = graphplan::levels(
        task,
        opts.max_steps,
        Some(steps),
        bound.take(),
        &work,
        stats,
    );
    match answer {
        Ok(graphplan::Answer::Plan(better)) => {
            stats.attempts.push((
                Engine::Graphplan,
                format!(
                    "plan in {} steps below FF's {steps}, optimal",
                    better.steps.len()
                ),
            ));
            solved(better, Engine::Graphplan, stats)
        }
        Ok(graphplan::Answer::NoneBelow(t)) => {
            stats.bounds.raise(t, BoundSource::SearchProof);
            stats.attempts.push((
                Engine::Graphplan,
                format!("no plan below {t} steps: FF's plan is optimal"),
            ));
            solved(plan, Engine::Ff, stats)
        }
        Ok(graphplan::Answer::NoPlan(_)) => {
            // FF's plan validated, so this cannot be; keep the plan and say so.
            stats.attempts.push((
                Engine::Graphplan,
                "internal error: claimed no plan beside a valid one".into(),
            ));
            solved(plan, Engine::Ff, stats)
        }
        Err(Limit::Cancelled) => limit(Limit::Cancelled, stats),
        Err(l) => {
            stats.attempts.push((
                Engine::Auto,
                format!("kept FF's plan: step-optimal search ended on {}", short(&l)),
            ));
            solved(plan, Engine::Ff, stats)
        }
    }
}

fn short(l: &Limit) -> &'static str {
    match l {
        Limit::Time { .. } => "the time limit",
        Limit::Steps { .. } => "the step limit",
        Limit::Memory { .. } => "the memory budget",
        Limit::Cancelled => "cancellation",
        Limit::Work { .. } => "its work budget",
        Limit::EngineFault => "an internal error",
    }
}
