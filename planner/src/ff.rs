//! The satisficing engine, FF-style: the relaxed planning graph's plan length as heuristic,
//! its first-layer helpful actions, enforced hill climbing, and complete greedy best-first
//! search when hill climbing stalls. Relaxed dead ends (h = ∞) are exact dead ends and are
//! pruned. The sequential plan is packed into parallel steps. Not optimal.

use crate::bfs::apply;
use crate::bits::BitSet;
use crate::budget::Budget;
use crate::pack::pack;
use crate::solve::{Engine, Limit, Options, Outcome, Stats, Why, limit, solved, unsolvable};
use crate::task::{FactId, OpId, Task};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap, HashSet, VecDeque};
use std::time::Instant;

/// Runs enforced hill climbing, then greedy best-first search.
pub fn run(task: &Task, _opts: &Options, budget: &Budget, stats: &mut Stats) -> Outcome {
    let t0 = Instant::now();
    let mut h = Relaxed::new(task);
    let start = {
        let mut s = BitSet::new(task.facts.len());
        for f in &task.init {
            s.insert(f.idx());
        }
        s
    };
    // Independent goal groups first, each on its own small sub-task.
    match crate::agenda::plan_by_groups(task, budget) {
        Ok(Some((seq, groups))) => {
            stats.attempts.push((
                Engine::Ff,
                format!("goal agenda: {groups} independent goal groups"),
            ));
            return finish(task, seq, &h, budget, stats, t0);
        }
        Ok(None) => {}
        Err(l) => {
            stats.attempts.push((Engine::Ff, format!("stopped: {l:?}")));
            return limit(l, stats);
        }
    }
    let ehc = hill_climb(task, &mut h, &start, budget);
    let result = match ehc {
        Ok(Some(seq)) => Ok(Some(seq)),
        Ok(None) => {
            stats.attempts.push((
                Engine::Ff,
                "hill climbing stalled; best-first search".into(),
            ));
            best_first(task, &mut h, &start, budget)
        }
        Err(l) => Err(l),
    };
    stats.nodes += h.evals;
    stats.phase("ff", t0);
    match result {
        Ok(Some(seq)) => {
            let t1 = Instant::now();
            let plan = crate::postprocess::shorten_within(task, &pack(task, &seq), budget);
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
            solved(plan, Engine::Ff, false, stats)
        }
        Ok(None) => {
            stats
                .attempts
                .push((Engine::Ff, "state space exhausted".into()));
            unsolvable(
                Why::Exhausted {
                    goals: task.goal.clone(),
                    states: h.evals as usize,
                },
                stats,
            )
        }
        Err(l) => {
            stats.nodes += h.evals;
            stats.phase("ff", t0);
            stats.attempts.push((Engine::Ff, format!("stopped: {l:?}")));
            limit(l, stats)
        }
    }
}

fn finish(
    task: &Task,
    seq: Vec<OpId>,
    h: &Relaxed,
    budget: &Budget,
    stats: &mut Stats,
    t0: Instant,
) -> Outcome {
    stats.nodes += h.evals;
    stats.phase("ff", t0);
    let t1 = Instant::now();
    let plan = crate::postprocess::shorten_within(task, &pack(task, &seq), budget);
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
    solved(plan, Engine::Ff, false, stats)
}

/// The relaxed planning graph, with scratch space reused across evaluations.
pub struct Relaxed<'t> {
    task: &'t Task,
    users: Vec<Vec<u32>>,
    no_pre: Vec<u32>,
    fact_layer: Vec<u32>,
    supporter: Vec<u32>,
    missing: Vec<u32>,
    needed: Vec<bool>,
    in_plan: Vec<bool>,
    touched_facts: Vec<u32>,
    touched_ops: Vec<u32>,
    is_goal: Vec<bool>,
    pub evals: u64,
}

/// A heuristic value and the helpful actions of a state.
pub struct Eval {
    pub h: usize,
    /// Applicable operators adding a fact the relaxed plan needs at layer 1, first.
    pub helpful: Vec<OpId>,
    /// All applicable operators.
    pub applicable: Vec<OpId>,
}

const INF: u32 = u32::MAX;

impl<'t> Relaxed<'t> {
    pub fn new(task: &'t Task) -> Relaxed<'t> {
        let n = task.facts.len();
        let mut users: Vec<Vec<u32>> = vec![Vec::new(); n];
        let mut no_pre = Vec::new();
        for (oi, op) in task.ops.iter().enumerate() {
            if op.pre.is_empty() {
                no_pre.push(oi as u32);
            }
            for p in &op.pre {
                users[p.idx()].push(oi as u32);
            }
        }
        let mut is_goal = vec![false; n];
        for g in &task.goal {
            is_goal[g.idx()] = true;
        }
        Relaxed {
            task,
            users,
            no_pre,
            fact_layer: vec![INF; n],
            supporter: vec![INF; n],
            missing: task.ops.iter().map(|o| o.pre.len() as u32).collect(),
            needed: vec![false; n],
            in_plan: vec![false; task.ops.len()],
            touched_facts: Vec::new(),
            touched_ops: Vec::new(),
            is_goal,
            evals: 0,
        }
    }

    fn reset(&mut self) {
        for &f in &self.touched_facts {
            self.fact_layer[f as usize] = INF;
            self.supporter[f as usize] = INF;
            self.needed[f as usize] = false;
        }
        for &o in &self.touched_ops {
            self.missing[o as usize] = self.task.ops[o as usize].pre.len() as u32;
            self.in_plan[o as usize] = false;
        }
        self.touched_facts.clear();
        self.touched_ops.clear();
    }

    /// h_FF of `state`; `None` when some goal is unreachable even ignoring deletes.
    pub fn eval(&mut self, state: &BitSet) -> Option<Eval> {
        self.evals += 1;
        self.reset();
        let task = self.task;
        let mut frontier: Vec<u32> = Vec::new();
        for f in state.iter() {
            self.fact_layer[f] = 0;
            self.touched_facts.push(f as u32);
            frontier.push(f as u32);
        }
        let mut goals_left = task
            .goal
            .iter()
            .filter(|g| !state.contains(g.idx()))
            .count();
        let mut applicable: Vec<OpId> = Vec::new();
        let mut layer = 0u32;
        let mut ready: Vec<u32> = self.no_pre.clone();
        while goals_left > 0 {
            for &f in &frontier {
                for &o in &self.users[f as usize] {
                    let m = &mut self.missing[o as usize];
                    if *m == task.ops[o as usize].pre.len() as u32 {
                        self.touched_ops.push(o);
                    }
                    *m -= 1;
                    if *m == 0 {
                        ready.push(o);
                    }
                }
            }
            if ready.is_empty() {
                return None;
            }
            let mut next: Vec<u32> = Vec::new();
            for &o in &ready {
                if layer == 0 {
                    applicable.push(OpId(o));
                }
                for a in &task.ops[o as usize].add {
                    let ai = a.idx();
                    if self.fact_layer[ai] == INF {
                        self.fact_layer[ai] = layer + 1;
                        self.supporter[ai] = o;
                        self.touched_facts.push(ai as u32);
                        next.push(ai as u32);
                        if self.is_goal[ai] {
                            goals_left -= 1;
                        }
                    }
                }
            }
            ready.clear();
            frontier = next;
            layer += 1;
        }
        // Extract the relaxed plan, latest layer first.
        let mut by_layer: Vec<Vec<u32>> = vec![Vec::new(); layer as usize + 1];
        for g in &task.goal {
            let l = self.fact_layer[g.idx()];
            if l > 0 && !self.needed[g.idx()] {
                self.needed[g.idx()] = true;
                by_layer[l as usize].push(g.0);
            }
        }
        let mut h = 0usize;
        let mut layer1: Vec<u32> = Vec::new();
        for l in (1..by_layer.len()).rev() {
            let facts = std::mem::take(&mut by_layer[l]);
            for f in facts {
                if l == 1 {
                    layer1.push(f);
                }
                let o = self.supporter[f as usize];
                if o == INF || self.in_plan[o as usize] {
                    continue;
                }
                self.in_plan[o as usize] = true;
                h += 1;
                for p in &task.ops[o as usize].pre {
                    let pl = self.fact_layer[p.idx()];
                    if pl > 0 && pl != INF && !self.needed[p.idx()] {
                        self.needed[p.idx()] = true;
                        by_layer[pl as usize].push(p.0);
                    }
                }
            }
        }
        let mut helpful: Vec<OpId> = applicable
            .iter()
            .copied()
            .filter(|o| {
                task.op(*o)
                    .add
                    .iter()
                    .any(|a| self.needed[a.idx()] && self.fact_layer[a.idx()] == 1)
            })
            .collect();
        // Operators the relaxed plan itself chose go first.
        helpful.sort_by_key(|o| (!self.in_plan[o.idx()], o.0));
        let _ = layer1;
        Some(Eval {
            h,
            helpful,
            applicable,
        })
    }
}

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
        'bfs: while let Some((s, path, helpful)) = queue.pop_front() {
            for o in helpful {
                budget.check()?;
                let child = apply(task, &s, &[o]);
                if !seen.insert(child.clone()) {
                    continue;
                }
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
    let mut bytes = 0usize;
    while let Some(Reverse((_, _, _, si))) = heap.pop() {
        budget.check()?;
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
            bytes += child.n_words() * 16 + 64;
            budget.check_memory(bytes)?;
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
