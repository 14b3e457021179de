//! The satisficing engine, FF-style: independent goal groups first (the agenda, then a
//! bounded whole-task attempt at a shorter plan), else
//! enforced hill climbing on h_FF with helpful actions, then complete greedy best-first search
//! when hill climbing stalls. Relaxed dead ends (h = ∞) are exact dead ends and are pruned.
//! The sequential plan is packed into parallel steps. Not optimal; knows no planning graph.

use crate::bits::BitSet;
use crate::budget::Budget;
use crate::pack::pack;
use crate::relaxed::Relaxed;
use crate::search::{best_first, hill_climb};
use crate::task::Task;
use crate::vocab::{Engine, Options, Outcome, Stats, Structure, Why, limit, solved, unsolvable};
use std::time::Instant;

/// The fewest heuristic evaluations worth a whole-task attempt after the goal agenda.
const WHOLE_TASK_MIN_EVALS: u64 = 1000;

/// Runs the goal agenda, else enforced hill climbing, then greedy best-first search.
pub(crate) fn run(task: &Task, opts: &Options, budget: &Budget, stats: &mut Stats) -> Outcome {
    let t0 = Instant::now();
    if let Err(l) = budget.check_memory(Structure::HeuristicTables, Relaxed::bytes(task)) {
        stats
            .attempts
            .push((Engine::Ff, "stopped before building its tables".into()));
        return limit(l, stats);
    }
    let mut h = Relaxed::new(task);
    let start = {
        let mut s = BitSet::new(task.facts.len());
        for f in &task.init {
            s.insert(f.idx());
        }
        s
    };
    // Distinct states best-first search reached when it exhausted them.
    let mut exhausted = 0usize;
    // Independent goal groups first, each on its own small sub-task.
    let result = match crate::agenda::plan_by_groups(task, budget) {
        Ok(Some((seq, groups, evals))) => {
            stats.nodes += evals;
            stats.attempts.push((
                Engine::Ff,
                format!("goal agenda: {groups} independent goal groups"),
            ));
            // Groups planned apart repeat shared moves (logistics' trucks): hill climbing on
            // the whole task, within a budget of work that shrinks as the task grows, may
            // find a shorter plan. Any limit keeps the agenda's plan.
            // Under a thousand evaluations it would rarely get anywhere: not tried.
            let evals = opts.work.whole_task / (task.ops.len() as u64).max(1);
            let whole = match evals {
                0..WHOLE_TASK_MIN_EVALS => Ok(None),
                _ => hill_climb(task, &mut h, &start, &budget.with_work(evals)),
            };
            match whole {
                Ok(Some(whole)) if whole.len() < seq.len() => {
                    stats.attempts.push((
                        Engine::Ff,
                        format!(
                            "whole-task hill climbing: {} actions against the agenda's {}",
                            whole.len(),
                            seq.len()
                        ),
                    ));
                    Ok(Some(whole))
                }
                Ok(_) | Err(_) => Ok(Some(seq)),
            }
        }
        Ok(None) => match hill_climb(task, &mut h, &start, budget) {
            Ok(Some(seq)) => Ok(Some(seq)),
            Ok(None) => {
                stats.attempts.push((
                    Engine::Ff,
                    "hill climbing stalled; best-first search".into(),
                ));
                match best_first(task, &mut h, &start, budget) {
                    Ok(Ok(seq)) => Ok(Some(seq)),
                    Ok(Err(states)) => {
                        exhausted = states;
                        Ok(None)
                    }
                    Err(l) => Err(l),
                }
            }
            Err(l) => Err(l),
        },
        Err(l) => Err(l),
    };
    // Counted once, whichever way the search ended.
    stats.nodes += h.evals;
    stats.phase("ff", t0);
    match result {
        Ok(Some(seq)) => {
            let t1 = Instant::now();
            let plan = crate::postprocess::shorten_within(
                task,
                &pack(task, &seq),
                budget,
                opts.work.postprocess,
            );
            stats.phase("pack", t1);
            stats.attempts.push((
                Engine::Ff,
                format!(
                    "{} actions, {} after post-processing, packed into {} steps",
                    seq.len(),
                    plan.n_actions(),
                    plan.steps.len()
                ),
            ));
            solved(plan, Engine::Ff, stats)
        }
        Ok(None) => {
            stats
                .attempts
                .push((Engine::Ff, "state space exhausted".into()));
            unsolvable(
                Why::Exhausted {
                    goals: task.goal.clone(),
                    states: exhausted,
                },
                stats,
            )
        }
        Err(l) => {
            stats.attempts.push((
                Engine::Ff,
                format!("stopped after {} heuristic evaluations", stats.nodes),
            ));
            limit(l, stats)
        }
    }
}
