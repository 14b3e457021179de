//! The reference searches: breadth-first over explicit states, sequential (fewest actions)
//! and parallel (fewest steps under `validate`'s rule). Slow and obviously right: the oracle
//! of the property tests, and `--engine bfs` for tiny problems.

use crate::bits::BitSet;
use crate::budget::Budget;
use crate::pack::pack;
use crate::solve::{Engine, Limit, Options, Outcome, Stats, Why, limit, solved, unsolvable};
use crate::task::{OpId, Plan, Task};
use std::collections::{HashMap, VecDeque};
use std::time::Instant;

/// What a reference search found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Reference {
    /// A shortest plan: one operator per step (sequential) or a minimal-makespan parallel plan.
    Plan(Plan),
    /// Every reachable state was seen; none satisfies the goal.
    NoPlan { states: usize },
    /// More than the allowed number of states.
    TooBig,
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

/// Applies a set of operators at once: all deletes, then all adds.
pub fn apply(task: &Task, s: &BitSet, ops: &[OpId]) -> BitSet {
    let mut n = s.clone();
    for &o in ops {
        for d in &task.op(o).del {
            n.remove(d.idx());
        }
    }
    for &o in ops {
        for a in &task.op(o).add {
            n.insert(a.idx());
        }
    }
    n
}

/// Breadth-first search where each step is one operator: a plan with the fewest actions.
pub fn sequential(task: &Task, max_states: usize) -> Reference {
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
pub fn parallel(task: &Task, max_states: usize) -> Reference {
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

/// `--engine bfs`: the sequential reference, its plan packed into parallel steps.
pub fn run(task: &Task, opts: &Options, budget: &Budget, stats: &mut Stats) -> Outcome {
    let t0 = Instant::now();
    let cap = opts.max_memory_mb.map_or(2_000_000, |mb| {
        (mb << 20) / (task.facts.len() / 8 + 64).max(1)
    });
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
            solved(packed, Engine::Bfs, false, stats)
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
        Reference::TooBig => {
            stats
                .attempts
                .push((Engine::Bfs, format!("more than {cap} states")));
            limit(
                Limit::Memory {
                    mb: opts.max_memory_mb.unwrap_or(0),
                },
                stats,
            )
        }
    }
}
