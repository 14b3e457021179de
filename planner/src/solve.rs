//! The planner's front door: options, outcomes, statistics, and `solve`, which checks the
//! trivial cases and dispatches to an engine through a name → function table.
//! Every plan it returns has passed `validate`.

use crate::budget::Budget;
use crate::task::{FactId, Plan, Task};
use crate::{bfs, ff, graphplan, validate};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

/// Which search answers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Engine {
    /// Graphplan within a budget, then the FF-style engine.
    #[default]
    Auto,
    Graphplan,
    Ff,
    /// Breadth-first search over states: the reference, for tiny problems.
    Bfs,
    /// Planning as satisfiability between FF's plan and the lower bound (`sat`).
    Sat,
}

impl Engine {
    pub fn name(self) -> &'static str {
        match self {
            Engine::Auto => "auto",
            Engine::Graphplan => "graphplan",
            Engine::Ff => "ff",
            Engine::Bfs => "bfs",
            Engine::Sat => "sat",
        }
    }
}

#[derive(Clone, Debug, Default)]
pub struct Options {
    pub engine: Engine,
    /// The plan must have the fewest parallel steps, proven (Graphplan only).
    pub optimal: bool,
    pub timeout: Option<Duration>,
    pub max_steps: Option<usize>,
    pub max_memory_mb: Option<usize>,
    /// Set to true from another thread (Ctrl-C) to stop the search.
    pub cancel: Option<Arc<AtomicBool>>,
}

/// Which limit stopped the search.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    Time,
    Steps {
        max: usize,
    },
    Memory {
        mb: usize,
    },
    Cancelled,
    /// An engine's work budget (SAT conflicts) ran out.
    Work,
    /// An engine produced a plan that failed validation (a bug); the plan was withheld.
    EngineFault,
}

/// Why there is no plan: proofs, with the goals they are about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Why {
    /// No sequence of actions can ever make these goal facts true (even ignoring deletes).
    Unreachable { goals: Vec<FactId> },
    /// These goal pairs stay mutually exclusive in the planning graph after it levels off.
    Mutex { pairs: Vec<(FactId, FactId)> },
    /// The graph levelled off and the memo of failing goal sets stopped growing (Blum & Furst):
    /// these goals cannot hold together. `goals` is a minimal failing subset when found.
    Memo { goals: Vec<FactId>, level: usize },
    /// Every reachable state was explored and none satisfies these goals.
    Exhausted { goals: Vec<FactId>, states: usize },
}

/// Figures for the statistics line and the benchmarks.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    pub facts: usize,
    pub ops: usize,
    /// Planning-graph fact levels built.
    pub levels: usize,
    pub level_off: Option<usize>,
    /// Fact mutex pairs at the last level built.
    pub mutex_pairs: usize,
    /// Admissible lower bound on the number of steps (resource landmarks).
    pub lower_bound: usize,
    /// Search nodes (goal sets or states expanded).
    pub nodes: u64,
    pub memo_hits: u64,
    pub memo_size: usize,
    pub graph_bytes: usize,
    /// Engines tried, in order, with a word on how each ended.
    pub attempts: Vec<(Engine, String)>,
    /// Wall time per phase.
    pub phases: Vec<(String, Duration)>,
}

impl Stats {
    pub fn phase(&mut self, name: &str, since: Instant) {
        self.phases.push((name.to_string(), since.elapsed()));
    }

    pub fn total_time(&self) -> Duration {
        self.phases.iter().map(|p| p.1).sum()
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    Solved {
        plan: Plan,
        engine: Engine,
        /// The step count is proven minimal.
        optimal: bool,
        stats: Stats,
    },
    Unsolvable {
        why: Why,
        stats: Stats,
    },
    LimitReached {
        limit: Limit,
        stats: Stats,
    },
}

impl Outcome {
    pub fn stats(&self) -> &Stats {
        match self {
            Outcome::Solved { stats, .. }
            | Outcome::Unsolvable { stats, .. }
            | Outcome::LimitReached { stats, .. } => stats,
        }
    }

    pub fn plan(&self) -> Option<&Plan> {
        match self {
            Outcome::Solved { plan, .. } => Some(plan),
            Outcome::Unsolvable { .. } | Outcome::LimitReached { .. } => None,
        }
    }
}

/// An engine: runs on a task within a budget, adding to the stats.
pub type EngineFn = fn(&Task, &Options, &Budget, &mut Stats) -> Outcome;

/// The engines by name, for the CLI's `--engine` and the REPL.
pub const ENGINES: &[(&str, Engine, EngineFn)] = &[
    ("auto", Engine::Auto, run_auto),
    ("graphplan", Engine::Graphplan, graphplan::run),
    ("ff", Engine::Ff, ff::run),
    ("bfs", Engine::Bfs, bfs::run),
    ("sat", Engine::Sat, crate::sat::run),
];

/// Plans `task` with the engine and limits in `opts`.
pub fn solve(task: &Task, opts: &Options) -> Outcome {
    let budget = Budget::new(opts.timeout, opts.cancel.clone(), opts.max_memory_mb);
    let mut stats = Stats {
        facts: task.facts.len(),
        ops: task.ops.len(),
        ..Stats::default()
    };
    let t0 = Instant::now();
    if let Some(outcome) = trivial(task, &mut stats) {
        stats.phase("check", t0);
        return outcome;
    }
    stats.phase("check", t0);
    let engine = ENGINES
        .iter()
        .find(|e| e.1 == opts.engine)
        .map_or(run_auto as EngineFn, |e| e.2);
    let outcome = engine(task, opts, &budget, &mut stats);
    // The gate: nothing leaves unvalidated.
    match outcome {
        Outcome::Solved {
            plan,
            engine,
            optimal,
            stats,
        } => match validate(task, &plan) {
            Ok(()) => match opts.max_steps {
                Some(max) if plan.steps.len() > max => Outcome::LimitReached {
                    limit: Limit::Steps { max },
                    stats,
                },
                _ => Outcome::Solved {
                    plan,
                    engine,
                    optimal,
                    stats,
                },
            },
            Err(fault) => {
                let mut stats = stats;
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
        return Some(Outcome::Solved {
            plan: Plan::default(),
            engine: Engine::Auto,
            optimal: true,
            stats: std::mem::take(stats),
        });
    }
    let reach = crate::graph::relaxed_reachable(task);
    let unreachable: Vec<FactId> = task
        .goal
        .iter()
        .copied()
        .filter(|g| !reach.contains(g.idx()))
        .collect();
    if !unreachable.is_empty() {
        return Some(Outcome::Unsolvable {
            why: Why::Unreachable { goals: unreachable },
            stats: std::mem::take(stats),
        });
    }
    None
}

/// Graphplan within a budget, then FF with what is left. With `optimal`, Graphplan alone.
fn run_auto(task: &Task, opts: &Options, budget: &Budget, stats: &mut Stats) -> Outcome {
    if opts.optimal {
        // SAT between FF's plan and the lower bound: proves what Graphplan's search cannot.
        return crate::sat::run(task, opts, budget, stats);
    }
    let slice = budget.remaining().map_or(Duration::from_secs(2), |r| {
        (r / 3).min(Duration::from_secs(2))
    });
    let gp_budget = Budget {
        max_bytes: Some(budget.max_bytes.unwrap_or(usize::MAX).min(512 << 20)),
        ..budget.slice(slice)
    };
    let gp = graphplan::run(task, opts, &gp_budget, stats);
    match gp {
        Outcome::LimitReached {
            limit: Limit::Time | Limit::Memory { .. },
            ..
        } if budget.check().is_ok() => {
            let mut stats = gp.stats().clone();
            ff::run(task, opts, budget, &mut stats)
        }
        other @ (Outcome::Solved { .. }
        | Outcome::Unsolvable { .. }
        | Outcome::LimitReached { .. }) => other,
    }
}

/// Shared by engines: a validated plan wrapped as an outcome.
pub(crate) fn solved(plan: Plan, engine: Engine, optimal: bool, stats: &mut Stats) -> Outcome {
    Outcome::Solved {
        plan,
        engine,
        optimal,
        stats: std::mem::take(stats),
    }
}

pub(crate) fn limit(limit: Limit, stats: &mut Stats) -> Outcome {
    Outcome::LimitReached {
        limit,
        stats: std::mem::take(stats),
    }
}

pub(crate) fn unsolvable(why: Why, stats: &mut Stats) -> Outcome {
    Outcome::Unsolvable {
        why,
        stats: std::mem::take(stats),
    }
}
