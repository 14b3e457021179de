//! A goal agenda for the FF engine: goals that share no object are planned one group after
//! another, each on the small sub-task of operators relevant to that group (plus any earlier
//! goal those operators could delete). Satisficing and incomplete: when a group fails, the
//! caller falls back to search on the whole task. Knows nothing of the graph.

use crate::bits::BitSet;
use crate::budget::Budget;
use crate::relaxed::Relaxed;
use crate::search::{best_first, hill_climb};
use crate::task::{Fact, FactId, OpId, Operator, Task};
use crate::vocab::{Limit, Structure};

/// Groups of goal indices whose goal atoms are linked through shared objects, in goal order.
pub(crate) fn goal_groups(task: &Task) -> Vec<Vec<FactId>> {
    let n = task.goal.len();
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    let mut owner: crate::fxhash::FxHashMap<lang::model::ObjectId, usize> = Default::default();
    for (i, g) in task.goal.iter().enumerate() {
        for o in &task.fact(*g).args {
            match owner.get(o) {
                Some(&j) => {
                    let (a, b) = (find(&mut parent, i), find(&mut parent, j));
                    parent[a.max(b)] = a.min(b);
                }
                None => {
                    owner.insert(*o, i);
                }
            }
        }
    }
    let mut groups: Vec<Vec<FactId>> = Vec::new();
    let mut slot: Vec<usize> = vec![usize::MAX; n];
    for i in 0..n {
        let r = find(&mut parent, i);
        if slot[r] == usize::MAX {
            slot[r] = groups.len();
            groups.push(Vec::new());
        }
        groups[slot[r]].push(task.goal[i]);
    }
    groups
}

/// Plans group by group: the plan, the number of groups and the heuristic evaluations spent;
/// `Ok(None)` when there is a single group or some group fails.
pub(crate) fn plan_by_groups(
    task: &Task,
    budget: &Budget,
) -> Result<Option<(Vec<OpId>, usize, u64)>, Limit> {
    let groups = goal_groups(task);
    if groups.len() < 2 {
        return Ok(None);
    }
    let n = task.facts.len();
    let mut achievers: Vec<Vec<u32>> = vec![Vec::new(); n];
    for (oi, op) in task.ops.iter().enumerate() {
        for a in &op.add {
            achievers[a.idx()].push(oi as u32);
        }
    }
    let mut state = BitSet::new(n);
    for f in &task.init {
        state.insert(f.idx());
    }
    let mut plan: Vec<OpId> = Vec::new();
    let mut done: Vec<FactId> = Vec::new();
    let mut is_done = vec![false; n];
    let mut fact_mark = vec![false; n];
    let mut op_mark = vec![false; task.ops.len()];
    let mut evals = 0u64;
    for group in &groups {
        budget.check()?;
        let mut goals: Vec<FactId> = group
            .iter()
            .copied()
            .filter(|g| !state.contains(g.idx()))
            .collect();
        if goals.is_empty() {
            for g in group {
                is_done[g.idx()] = true;
            }
            done.extend(group.iter().copied());
            continue;
        }
        // Relevant operators, growing the goals by earlier goals they could delete (looked up
        // from the operators' deletes: the goals done so far can be thousands).
        let rel_ops = loop {
            let ops = relevant(&goals, &achievers, task, &mut fact_mark, &mut op_mark);
            let mut threatened: Vec<FactId> = ops
                .iter()
                .flat_map(|&o| task.ops[o as usize].del.iter().copied())
                .filter(|g| is_done[g.idx()] && !goals.contains(g))
                .collect();
            threatened.sort_unstable();
            threatened.dedup();
            if threatened.is_empty() {
                break ops;
            }
            goals.extend(threatened);
        };
        // The sub-task and its tables live beside the whole task's.
        let sub_ops = rel_ops
            .len()
            .saturating_mul(std::mem::size_of::<Operator>() + 96);
        budget.check_memory(
            Structure::HeuristicTables,
            Relaxed::bytes(task).saturating_add(sub_ops.saturating_mul(2)),
        )?;
        let (sub, back) = subtask(task, &rel_ops, &goals, &state);
        budget.check_memory(
            Structure::HeuristicTables,
            Relaxed::bytes(task)
                .saturating_add(sub.bytes())
                .saturating_add(Relaxed::bytes(&sub)),
        )?;
        let mut h = Relaxed::new(&sub);
        let mut start = BitSet::new(sub.facts.len());
        for f in &sub.init {
            start.insert(f.idx());
        }
        let found = match hill_climb(&sub, &mut h, &start, budget)? {
            Some(s) => Some(s),
            None => best_first(&sub, &mut h, &start, budget)?.ok(),
        };
        evals += h.evals;
        let Some(seq) = found else { return Ok(None) };
        for o in seq {
            let full = OpId(back[o.idx()]);
            let op = task.op(full);
            for d in &op.del {
                state.remove(d.idx());
            }
            for a in &op.add {
                state.insert(a.idx());
            }
            plan.push(full);
        }
        for g in group {
            is_done[g.idx()] = true;
        }
        done.extend(group.iter().copied());
    }
    if task.goal.iter().all(|g| state.contains(g.idx())) {
        Ok(Some((plan, groups.len(), evals)))
    } else {
        Ok(None)
    }
}

fn relevant(
    goals: &[FactId],
    achievers: &[Vec<u32>],
    task: &Task,
    fact_mark: &mut [bool],
    op_mark: &mut [bool],
) -> Vec<u32> {
    let mut facts: Vec<u32> = Vec::new();
    let mut ops: Vec<u32> = Vec::new();
    let mut stack: Vec<u32> = Vec::new();
    for g in goals {
        if !fact_mark[g.idx()] {
            fact_mark[g.idx()] = true;
            facts.push(g.0);
            stack.push(g.0);
        }
    }
    while let Some(f) = stack.pop() {
        for &o in &achievers[f as usize] {
            if !op_mark[o as usize] {
                op_mark[o as usize] = true;
                ops.push(o);
                for p in &task.ops[o as usize].pre {
                    if !fact_mark[p.idx()] {
                        fact_mark[p.idx()] = true;
                        facts.push(p.0);
                        stack.push(p.0);
                    }
                }
            }
        }
    }
    for f in facts {
        fact_mark[f as usize] = false;
    }
    for &o in &ops {
        op_mark[o as usize] = false;
    }
    ops.sort_unstable();
    ops
}

/// The sub-task over `ops` from `state`, and each sub-operator's id in the full task.
fn subtask(task: &Task, ops: &[u32], goals: &[FactId], state: &BitSet) -> (Task, Vec<u32>) {
    let mut map: crate::fxhash::FxHashMap<u32, u32> = Default::default();
    let mut facts: Vec<Fact> = Vec::new();
    let mut id = |f: FactId, facts: &mut Vec<Fact>| -> FactId {
        let next = facts.len() as u32;
        let v = *map.entry(f.0).or_insert(next);
        if v == next {
            facts.push(task.fact(f).clone());
        }
        FactId(v)
    };
    let goal: Vec<FactId> = goals.iter().map(|&g| id(g, &mut facts)).collect();
    let mut sub_ops: Vec<Operator> = Vec::with_capacity(ops.len());
    for &o in ops {
        let op = &task.ops[o as usize];
        let mut m = |v: &[FactId], facts: &mut Vec<Fact>| {
            v.iter().map(|&f| id(f, facts)).collect::<Vec<_>>()
        };
        let pre = m(&op.pre, &mut facts);
        let add = m(&op.add, &mut facts);
        let del = m(&op.del, &mut facts);
        sub_ops.push(Operator {
            action: op.action,
            args: op.args.clone(),
            pre,
            add,
            del,
            resources: op.resources.clone(),
        });
    }
    let mut init: Vec<FactId> = Vec::new();
    let mut pairs: Vec<(u32, u32)> = map.iter().map(|(&full, &sub)| (sub, full)).collect();
    pairs.sort_unstable();
    for (sub, full) in pairs {
        if state.contains(full as usize) {
            init.push(FactId(sub));
        }
    }
    (
        Task {
            facts,
            ops: sub_ops,
            init,
            goal,
            goal_src: Vec::new(),
            partial: false,
        },
        ops.to_vec(),
    )
}
