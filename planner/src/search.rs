//! Forward searches on h_FF shared by the FF engine and its goal agenda: enforced hill
//! climbing with helpful actions, and complete greedy best-first search. They spend the
//! budget's work and check its clock and memory; they know nothing of engines or outcomes.

use crate::bits::BitSet;
use crate::budget::Budget;
use crate::fxhash::{FxHashMap, FxHashSet};
use crate::relaxed::{Eval, Relaxed};
use crate::task::{FactId, OpId, Task, apply};
use crate::vocab::{Limit, Structure};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, VecDeque};

fn goal_reached(task: &Task, s: &BitSet) -> bool {
    task.goal.iter().all(|g: &FactId| s.contains(g.idx()))
}

/// States one breadth-first plateau search of hill climbing may see before the climb gives
/// up for best-first search. FF's climb has no such cap; at 20,000 blocksworld prob09 spent
/// 26,200 evaluations (0.2 s) climbing before it stalled anyway, and best-first search from
/// the start then needed 3,600. On the IPC corpus the largest plateau a climb escaped was
/// 11,063 states (blocksworld prob08, which now goes to best-first search too); with this cap
/// all 47 corpus plans are the same as with 20,000 (docs/benchmarks.md, the IPC corpus).
pub(crate) const PLATEAU_STATES: usize = 2_000;

/// Enforced hill climbing with helpful actions: `Ok(None)` when it stalls (a plateau search
/// exhausts its states or passes [`PLATEAU_STATES`]).
pub(crate) fn hill_climb(
    task: &Task,
    h: &mut Relaxed,
    start: &BitSet,
    budget: &Budget,
) -> Result<Option<Vec<OpId>>, Limit> {
    let mut plan: Vec<OpId> = Vec::new();
    let mut cur = start.clone();
    let Some(mut cur_eval) = h.eval(&cur) else {
        return Ok(None);
    };
    while !goal_reached(task, &cur) {
        // Breadth-first from `cur` until a strictly better state. A node is its state, its
        // parent node and the operator from there (node 0 is `cur`).
        let mut seen: FxHashSet<BitSet> = FxHashSet::default();
        seen.insert(cur.clone());
        let mut nodes: Vec<(BitSet, usize, OpId)> = vec![(cur.clone(), usize::MAX, OpId(0))];
        let mut queue: VecDeque<(usize, Vec<OpId>)> = VecDeque::new();
        queue.push_back((0, cur_eval.helpful.clone()));
        let mut found: Option<(usize, Eval)> = None;
        // A stored state: its words in `seen` and in the nodes, hashing and a link.
        let per_state = cur.n_words() * 16 + 96 + plan.len().min(64) * 4;
        'bfs: while let Some((ni, helpful)) = queue.pop_front() {
            for o in helpful {
                budget.check()?;
                budget.spend(1)?;
                let child = apply(task, &nodes[ni].0, &[o]);
                if !seen.insert(child.clone()) {
                    continue;
                }
                budget.check_memory(
                    Structure::SearchStates,
                    (seen.len() + queue.len()).saturating_mul(per_state),
                )?;
                let Some(e) = h.eval(&child) else { continue };
                let better = e.h < cur_eval.h || goal_reached(task, &child);
                nodes.push((child, ni, o));
                if better {
                    found = Some((nodes.len() - 1, e));
                    break 'bfs;
                }
                queue.push_back((nodes.len() - 1, e.helpful));
            }
            if seen.len() > PLATEAU_STATES {
                break;
            }
        }
        match found {
            Some((ni, e)) => {
                let mut p = Vec::new();
                let mut at = ni;
                while at != 0 {
                    p.push(nodes[at].2);
                    at = nodes[at].1;
                }
                p.reverse();
                plan.extend(p);
                cur = nodes.swap_remove(ni).0;
                cur_eval = e;
            }
            None => return Ok(None),
        }
    }
    Ok(Some(plan))
}

/// Greedy best-first search on h_FF over all applicable operators, helpful ones first.
/// Complete: `Ok(Err(n))` means every reachable live state was expanded, `n` distinct states
/// reached in all (relaxed dead ends included). Each state is evaluated once, when
/// generated; its applicable and helpful operators wait with it.
pub(crate) fn best_first(
    task: &Task,
    h: &mut Relaxed,
    start: &BitSet,
    budget: &Budget,
) -> Result<Result<Vec<OpId>, usize>, Limit> {
    let mut parent: FxHashMap<BitSet, Option<(BitSet, OpId)>> = FxHashMap::default();
    let mut heap: BinaryHeap<Reverse<(usize, bool, u64, usize)>> = BinaryHeap::new();
    // Generated states with their evaluation, until expanded.
    let mut states: Vec<(BitSet, Option<Eval>)> = Vec::new();
    let Some(e0) = h.eval(start) else {
        return Ok(Err(1));
    };
    let op_bytes = |e: &Eval| (e.helpful.len() + e.applicable.len()) * 4 + 32;
    let mut eval_bytes = op_bytes(&e0);
    parent.insert(start.clone(), None);
    heap.push(Reverse((e0.h, false, 0, 0)));
    states.push((start.clone(), Some(e0)));
    let mut counter = 0u64;
    // A stored state: in `states`, as a key of `parent` and as a parent value, plus entries.
    let per_state = start.n_words() * 24 + 160;
    while let Some(Reverse((_, _, _, si))) = heap.pop() {
        budget.check()?;
        budget.spend(1)?;
        let s = states[si].0.clone();
        if goal_reached(task, &s) {
            let mut seq = Vec::new();
            let mut cur = s;
            while let Some(Some((prev, o))) = parent.get(&cur) {
                seq.push(*o);
                cur = prev.clone();
            }
            seq.reverse();
            return Ok(Ok(seq));
        }
        let Some(e) = states[si].1.take() else {
            continue;
        };
        eval_bytes = eval_bytes.saturating_sub(op_bytes(&e));
        let helpful: FxHashSet<OpId> = e.helpful.iter().copied().collect();
        for o in e.applicable {
            let child = apply(task, &s, &[o]);
            if parent.contains_key(&child) {
                continue;
            }
            let Some(ce) = h.eval(&child) else {
                parent.insert(child, Some((s.clone(), o)));
                continue;
            };
            counter += 1;
            eval_bytes = eval_bytes.saturating_add(op_bytes(&ce));
            budget.check_memory(
                Structure::SearchStates,
                parent
                    .len()
                    .saturating_add(1)
                    .saturating_mul(per_state)
                    .saturating_add(eval_bytes),
            )?;
            parent.insert(child.clone(), Some((s.clone(), o)));
            heap.push(Reverse((
                ce.h,
                !helpful.contains(&o),
                counter,
                states.len(),
            )));
            states.push((child, Some(ce)));
        }
    }
    Ok(Err(parent.len()))
}
