//! The reference searches: breadth-first over explicit states, sequential (fewest actions)
//! and parallel (fewest steps under `validate`'s rule). Slow and obviously right: the oracle
//! of the property tests, and `--engine bfs` for tiny problems.

use crate::bits::BitSet;
use crate::budget::Budget;
use crate::pack::pack;
use crate::task::{OpId, Plan, Task, apply};
use crate::vocab::{
    Engine, Limit, Options, Outcome, Stats, Structure, Why, limit, solved, unsolvable,
};
use std::collections::{HashMap, VecDeque};
use std::time::Instant;

/// What a reference search found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Reference {
    /// A shortest plan: one operator per step (sequential) or a minimal-makespan parallel plan.
    Plan(Plan),
    /// Every reachable state was seen; none satisfies the goal.
    NoPlan {
        /// The number of reachable states.
        states: usize,
    },
    /// More than the allowed number of states.
    TooBig,
    /// The search's plan failed validation (a bug in the reference): withheld.
    Fault(String),
}

fn initial(task: &Task) -> BitSet {
    let mut s = BitSet::new(task.facts.len());
    for f in &task.init {
        s.insert(f.idx());
    }
    s
}

fn is_goal(task: &Task, s: &BitSet) -> bool {
    task.goal.iter().all(|g| s.contains(g.idx()))
}

fn applicable(task: &Task, s: &BitSet, o: OpId) -> bool {
    task.op(o).pre.iter().all(|p| s.contains(p.idx()))
}

/// Breadth-first search where each step is one operator: a plan with the fewest actions.
pub(crate) fn sequential(task: &Task, max_states: usize) -> Reference {
    search(task, max_states, |task, s| {
        (0..task.ops.len() as u32)
            .map(OpId)
            .filter(|&o| applicable(task, s, o))
            .map(|o| vec![o])
            .collect()
    })
}

/// Breadth-first search where each step is any non-empty set of applicable, pairwise
/// non-conflicting operators: a plan with the fewest parallel steps. Exponential; tiny tasks.
pub(crate) fn parallel(task: &Task, max_states: usize) -> Reference {
    search(task, max_states, |task, s| {
        let app: Vec<OpId> = (0..task.ops.len() as u32)
            .map(OpId)
            .filter(|&o| applicable(task, s, o))
            .collect();
        let mut sets: Vec<Vec<OpId>> = Vec::new();
        let mut cur: Vec<OpId> = Vec::new();
        subsets(task, &app, 0, &mut cur, &mut sets);
        sets
    })
}

fn subsets(task: &Task, app: &[OpId], from: usize, cur: &mut Vec<OpId>, out: &mut Vec<Vec<OpId>>) {
    for i in from..app.len() {
        let o = app[i];
        if cur.iter().all(|&c| !task.conflicts(c, o)) {
            cur.push(o);
            out.push(cur.clone());
            subsets(task, app, i + 1, cur, out);
            cur.pop();
        }
    }
}

fn search(
    task: &Task,
    max_states: usize,
    successors: impl Fn(&Task, &BitSet) -> Vec<Vec<OpId>>,
) -> Reference {
    let start = initial(task);
    let mut parent: HashMap<BitSet, Option<(BitSet, Vec<OpId>)>> = HashMap::new();
    parent.insert(start.clone(), None);
    let mut queue = VecDeque::from([start]);
    while let Some(s) = queue.pop_front() {
        if is_goal(task, &s) {
            let mut steps = Vec::new();
            let mut cur = s;
            while let Some(Some((prev, ops))) = parent.get(&cur) {
                steps.push(ops.clone());
                cur = prev.clone();
            }
            steps.reverse();
            return Reference::Plan(Plan { steps });
        }
        for ops in successors(task, &s) {
            let n = apply(task, &s, &ops);
            if !parent.contains_key(&n) {
                if parent.len() >= max_states {
                    return Reference::TooBig;
                }
                parent.insert(n.clone(), Some((s.clone(), ops)));
                queue.push_back(n);
            }
        }
    }
    Reference::NoPlan {
        states: parent.len(),
    }
}

/// `--engine bfs`: the sequential reference, its plan packed into parallel steps. The state
/// table is capped at what the memory budget holds.
pub(crate) fn run(task: &Task, _opts: &Options, budget: &Budget, stats: &mut Stats) -> Outcome {
    let t0 = Instant::now();
    // A stored state: the key, a parent copy, the queue entry and the step list.
    let per_state = task.facts.len().div_ceil(64) * 24 + 128;
    let room = budget.max_bytes.saturating_sub(budget.base_bytes);
    let cap = (room / per_state).max(1);
    if let Err(l) = budget.check() {
        return limit(l, stats);
    }
    let r = sequential(task, cap);
    stats.phase("bfs", t0);
    match r {
        Reference::Plan(plan) => {
            stats.nodes += plan.steps.len() as u64;
            stats
                .attempts
                .push((Engine::Bfs, format!("plan of {} actions", plan.n_actions())));
            let packed = pack(task, &plan.linearize());
            solved(packed, Engine::Bfs, stats)
        }
        Reference::NoPlan { states } => {
            stats.nodes += states as u64;
            stats
                .attempts
                .push((Engine::Bfs, "state space exhausted".into()));
            unsolvable(
                Why::Exhausted {
                    goals: task.goal.clone(),
                    states,
                },
                stats,
            )
        }
        Reference::Fault(f) => {
            stats
                .attempts
                .push((Engine::Bfs, format!("internal error: {f}")));
            limit(Limit::EngineFault, stats)
        }
        Reference::TooBig => {
            stats.nodes += cap as u64;
            stats
                .attempts
                .push((Engine::Bfs, format!("stopped after {cap} states")));
            limit(
                Limit::Memory {
                    budget: budget.max_bytes,
                    needed: budget
                        .base_bytes
                        .saturating_add(cap.saturating_add(1).saturating_mul(per_state)),
                    what: Structure::SearchStates,
                },
                stats,
            )
        }
    }
}
