//! The SAT engine: step-optimal planning as satisfiability over the planning graph (the
//! BLACKBOX / Madagascar scheme). FF's plan, shortened by `postprocess`, is the upper bound;
//! the resource landmarks and the graph level where the goals first appear non-mutex are the
//! lower bound; only the horizons between them are solved, from the bound upward: SAT at k is
//! a k-step plan, UNSAT proves none exists, so the first SAT horizon (or FF's plan, when every
//! horizon below it is UNSAT) is optimal. Work is counted in solver conflicts (`Options::work`), so an answer
//! never depends on the machine's speed; the formula is counted before it is allocated.
//! Knows nothing of the CLI; decoded plans still pass `solve`'s `validate` gate.

mod encode;
mod solver;

use crate::budget::Budget;
use crate::graph::Graph;
use crate::landmarks::ResourceBound;
use crate::task::{FactId, Plan, Task};
use crate::vocab::{
    BoundSource, Engine, Limit, Options, Outcome, Stats, Structure, Why, limit, solved, unsolvable,
};
use encode::{Index, Size, encode, mutex_pairs};
use solver::{Answer, Solver};
use std::time::Instant;

pub use encode::Size as FormulaSize;

/// Conflicts between two looks at the clock and the cancel flag.
const CHUNK: u64 = 20_000;

/// The graph's mutexes go into the formula only while they add at most this many clauses
/// per clause of the base encoding (they are redundant: they speed up, never change, answers).
const MUTEX_RATIO: usize = 2;

/// Runs the SAT engine to a proven step count, or returns FF's plan when the budget ends
/// first (unless `opts.optimal`, which wants a proof).
pub fn run(task: &Task, opts: &Options, budget: &Budget, stats: &mut Stats) -> Outcome {
    let upper = upper_bound(task, opts, budget, stats);
    let upper = match upper {
        Ok(plan) => plan,
        Err(done) => return *done,
    };
    let t1 = Instant::now();
    let mut graph = match Graph::new(task, budget) {
        Ok(g) => g,
        Err(l) => {
            stats.attempts.push((
                Engine::Sat,
                format!(
                    "stopped: {}",
                    crate::explain::limit_progress(&l, &Stats::default())
                ),
            ));
            return fallback(upper, opts, l, stats);
        }
    };
    let landmarks = ResourceBound::new(task, budget).bound(&task.goal);
    stats
        .bounds
        .raise(landmarks, BoundSource::ResourceLandmarks);
    let first = match first_level(task, &mut graph, budget) {
        Ok(Some(level)) => level,
        Ok(None) => {
            let pairs = goal_mutexes(task, &graph);
            stats
                .attempts
                .push((Engine::Sat, "goals mutex after level-off".into()));
            return unsolvable(Why::Mutex { pairs }, stats);
        }
        Err(l) => return fallback(upper, opts, l, stats),
    };
    stats.bounds.raise(first, BoundSource::GraphLevel);
    let lb = stats.bounds.lower.max(landmarks).max(first).max(1);
    stats.phase("sat bounds", t1);
    let ub = upper.as_ref().map(|p| p.steps.len());
    if let (Some(plan), Some(ub)) = (&upper, ub)
        && lb >= ub
    {
        stats.attempts.push((
            Engine::Sat,
            format!("FF's {ub} steps meet the lower bound {lb}: optimal, no SAT call"),
        ));
        return solved(plan.clone(), Engine::Sat, stats);
    }
    let t2 = Instant::now();
    let index = Index::new(task);
    let mut spent = 0u64;
    let mut mutexes: Vec<Vec<(FactId, FactId)>> = Vec::new();
    let mut k = lb;
    let result = loop {
        if ub.is_some_and(|u| k >= u) {
            break Ok(None);
        }
        if let Some(max) = opts.max_steps
            && k > max
        {
            break Err(Limit::Steps { max });
        }
        match horizon(
            task,
            &mut graph,
            &index,
            k,
            &mut mutexes,
            budget,
            (&mut spent, opts.work.sat_conflicts),
        ) {
            Ok(Some(plan)) => break Ok(Some(plan)),
            Ok(None) => {
                stats.bounds.raise(k + 1, BoundSource::SearchProof);
                k += 1;
            }
            Err(l) => break Err(l),
        }
    };
    stats.nodes += spent;
    stats.levels = stats.levels.max(graph.last() + 1);
    stats.level_off = graph.level_off();
    stats.phase("sat", t2);
    match result {
        Ok(Some(plan)) => {
            stats.attempts.push((
                Engine::Sat,
                format!(
                    "horizons {lb}..{k}: UNSAT below {k}, SAT at {k} ({spent} conflicts), optimal"
                ),
            ));
            solved(plan, Engine::Sat, stats)
        }
        Ok(None) => match upper {
            Some(plan) => {
                stats.attempts.push((
                    Engine::Sat,
                    format!(
                        "horizons {lb}..{k} UNSAT ({spent} conflicts): FF's {k} steps are optimal"
                    ),
                ));
                solved(plan, Engine::Sat, stats)
            }
            None => limit(Limit::EngineFault, stats),
        },
        Err(l) => {
            stats.attempts.push((
                Engine::Sat,
                format!(
                    "stopped at horizon {k} ({spent} conflicts): {}",
                    crate::explain::limit_progress(&l, &Stats::default())
                ),
            ));
            fallback(upper, opts, l, stats)
        }
    }
}

/// FF's plan, shortened, as the upper bound. `Err` carries a finished outcome (FF proved
/// there is no plan); `Ok(None)` means FF stopped on a limit and the search goes on unbounded.
fn upper_bound(
    task: &Task,
    opts: &Options,
    budget: &Budget,
    stats: &mut Stats,
) -> Result<Option<Plan>, Box<Outcome>> {
    let ff_opts = Options {
        optimal: false,
        ..opts.clone()
    };
    let out = crate::ff::run(task, &ff_opts, budget, stats);
    *stats = out.stats().clone();
    match out {
        // FF's plans come shortened by `postprocess` already.
        Outcome::Solved { plan, .. } => Ok(Some(plan)),
        Outcome::Unsolvable { why, .. } => Err(Box::new(unsolvable(why, stats))),
        Outcome::LimitReached { .. } => Ok(None),
    }
}

/// No proof: FF's plan when the caller takes one that is not proven, else the limit.
fn fallback(upper: Option<Plan>, opts: &Options, l: Limit, stats: &mut Stats) -> Outcome {
    match upper {
        Some(plan) if !opts.optimal => solved(plan, Engine::Sat, stats),
        Some(_) | None => limit(l, stats),
    }
}

/// The first graph level with every goal present and no two goals mutex; `None` when the
/// graph levels off before.
fn first_level(task: &Task, graph: &mut Graph, budget: &Budget) -> Result<Option<usize>, Limit> {
    let mut level = 0usize;
    loop {
        graph.build_to(level, budget)?;
        let ok = task.goal.iter().all(|&g| graph.has_fact(g, level))
            && task.goal.iter().enumerate().all(|(i, &p)| {
                task.goal[i + 1..]
                    .iter()
                    .all(|&q| !graph.fact_mutex(p, q, level))
            });
        if ok {
            return Ok(Some(level));
        }
        if graph.level_off().is_some_and(|off| level >= off) {
            return Ok(None);
        }
        level += 1;
    }
}

fn goal_mutexes(task: &Task, graph: &Graph) -> Vec<(FactId, FactId)> {
    let level = graph.last();
    let mut pairs = Vec::new();
    for (i, &p) in task.goal.iter().enumerate() {
        for &q in &task.goal[i + 1..] {
            if graph.fact_mutex(p, q, level) {
                pairs.push((p, q));
            }
        }
    }
    pairs
}

/// Solves horizon `k`: a plan, `None` for a proof that no k-step plan exists, or a limit.
fn horizon(
    task: &Task,
    graph: &mut Graph,
    index: &Index,
    k: usize,
    mutexes: &mut Vec<Vec<(FactId, FactId)>>,
    budget: &Budget,
    (spent, max): (&mut u64, u64),
) -> Result<Option<Plan>, Limit> {
    budget.check()?;
    graph.build_to(k, budget)?;
    let mut base = Size::default();
    encode(task, graph, index, k, None, &mut base);
    // The pair lists cost 8 bytes a pair: only built when level 1 (the largest) is small.
    let listable = graph.mutex_pairs(1) <= MUTEX_RATIO * base.clauses / k.max(1);
    if listable {
        mutex_pairs(graph, task, mutexes, k);
    }
    let extra: usize = mutexes.iter().take(k + 1).map(Vec::len).sum();
    let use_mutexes = listable && extra <= MUTEX_RATIO * base.clauses;
    let size = if use_mutexes {
        Size {
            clauses: base.clauses + extra,
            lits: base.lits + 2 * extra,
            ..base
        }
    } else {
        base
    };
    let list_bytes: usize = mutexes.iter().map(|m| m.capacity() * 8).sum();
    budget.check_memory(
        Structure::SatClauses,
        graph.bytes() + list_bytes + size.solver_bytes(),
    )?;
    let mut solver = Solver::new(budget);
    let vars = encode(
        task,
        graph,
        index,
        k,
        use_mutexes.then_some(mutexes.as_slice()),
        &mut solver,
    );
    loop {
        let left = max.saturating_sub(*spent);
        if left == 0 {
            return Err(Limit::Work { nodes: max });
        }
        let before = solver.spent();
        let answer = solver.solve(left.min(CHUNK));
        *spent += solver.spent() - before;
        match answer {
            Answer::Sat => {
                let steps = vars.ops[1..]
                    .iter()
                    .map(|ops| {
                        ops.iter()
                            .filter(|&&(_, v)| solver.value(v))
                            .map(|&(o, _)| o)
                            .collect::<Vec<_>>()
                    })
                    .filter(|s| !s.is_empty())
                    .collect();
                return Ok(Some(Plan { steps }));
            }
            Answer::Unsat => return Ok(None),
            Answer::Unknown => budget.check()?,
        }
    }
}

/// The formula of horizon `k` as DIMACS text, and its size: for measuring SAT solvers on the
/// planner's own formulas (docs/benchmarks.md). `None` when the graph has not the goals by `k`
/// or does not fit `budget`.
pub fn dimacs(task: &Task, k: usize, with_mutexes: bool) -> Option<(String, FormulaSize)> {
    let budget = Budget::new(&Options::default());
    let mut graph = Graph::new(task, &budget).ok()?;
    graph.build_to(k, &budget).ok()?;
    let index = Index::new(task);
    let mutexes = with_mutexes.then(|| {
        let mut lists = Vec::new();
        mutex_pairs(&graph, task, &mut lists, k);
        lists
    });
    let mut size = Size::default();
    encode(task, &graph, &index, k, mutexes.as_deref(), &mut size);
    let mut text = encode::Dimacs::default();
    encode(task, &graph, &index, k, mutexes.as_deref(), &mut text);
    Some((text.text(), size))
}
