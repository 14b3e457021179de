//! Forward searches on h_FF shared by the FF engine and its goal agenda: enforced hill
//! climbing with helpful actions, and complete greedy best-first search. They spend the
//! budget's work and check its clock and memory; they know nothing of engines or outcomes.

use crate::bits::BitSet;
use crate::budget::Budget;
use crate::relaxed::{Eval, Relaxed};
use crate::task::{FactId, OpId, Task, apply};
use crate::vocab::{Limit, Structure};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap, HashSet, VecDeque};

fn goal_reached(task: &Task, s: &BitSet) -> bool {
    task.goal.iter().all(|g: &FactId| s.contains(g.idx()))
}

/// Enforced hill climbing with helpful actions: `Ok(None)` when it stalls.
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
        // Breadth-first from `cur` until a strictly better state.
        let mut seen: HashSet<BitSet> = HashSet::new();
        seen.insert(cur.clone());
        let mut queue: VecDeque<(BitSet, Vec<OpId>, Vec<OpId>)> = VecDeque::new();
        queue.push_back((cur.clone(), Vec::new(), cur_eval.helpful.clone()));
        let mut found: Option<(BitSet, Vec<OpId>, Eval)> = None;
        // A stored state: its words in `seen` and in the queue, hashing and a path.
        let per_state = cur.n_words() * 16 + 96 + plan.len().min(64) * 4;
        'bfs: while let Some((s, path, helpful)) = queue.pop_front() {
            for o in helpful {
                budget.check()?;
                budget.spend(1)?;
                let child = apply(task, &s, &[o]);
                if !seen.insert(child.clone()) {
                    continue;
                }
                budget.check_memory(
                    Structure::SearchStates,
                    (seen.len() + queue.len()).saturating_mul(per_state),
                )?;
                let Some(e) = h.eval(&child) else { continue };
                let mut p = path.clone();
                p.push(o);
                if e.h < cur_eval.h || goal_reached(task, &child) {
                    found = Some((child, p, e));
                    break 'bfs;
                }
                let hl = e.helpful;
                queue.push_back((child, p, hl));
            }
            if seen.len() > 20_000 {
                break;
            }
        }
        match found {
            Some((s, p, e)) => {
                plan.extend(p);
                cur = s;
                cur_eval = e;
            }
            None => return Ok(None),
        }
    }
    Ok(Some(plan))
}

/// Greedy best-first search on h_FF over all applicable operators, helpful ones first.
/// Complete: `Ok(None)` means every reachable live state was expanded.
pub(crate) fn best_first(
    task: &Task,
    h: &mut Relaxed,
    start: &BitSet,
    budget: &Budget,
) -> Result<Option<Vec<OpId>>, Limit> {
    let mut parent: HashMap<BitSet, Option<(BitSet, OpId)>> = HashMap::new();
    let mut heap: BinaryHeap<Reverse<(usize, bool, u64, usize)>> = BinaryHeap::new();
    let mut states: Vec<BitSet> = Vec::new();
    let Some(e0) = h.eval(start) else {
        return Ok(None);
    };
    parent.insert(start.clone(), None);
    states.push(start.clone());
    heap.push(Reverse((e0.h, false, 0, 0)));
    let mut counter = 0u64;
    // A stored state: in `states`, as a key of `parent` and as a parent value, plus entries.
    let per_state = start.n_words() * 24 + 160;
    while let Some(Reverse((_, _, _, si))) = heap.pop() {
        budget.check()?;
        budget.spend(1)?;
        let s = states[si].clone();
        if goal_reached(task, &s) {
            let mut seq = Vec::new();
            let mut cur = s;
            while let Some(Some((prev, o))) = parent.get(&cur) {
                seq.push(*o);
                cur = prev.clone();
            }
            seq.reverse();
            return Ok(Some(seq));
        }
        let Some(e) = h.eval(&s) else { continue };
        let helpful: HashSet<OpId> = e.helpful.iter().copied().collect();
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
            budget.check_memory(
                Structure::SearchStates,
                parent.len().saturating_add(1).saturating_mul(per_state),
            )?;
            parent.insert(child.clone(), Some((s.clone(), o)));
            states.push(child);
            heap.push(Reverse((
                ce.h,
                !helpful.contains(&o),
                counter,
                states.len() - 1,
            )));
        }
    }
    Ok(None)
}
