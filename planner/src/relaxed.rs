//! FF's heuristic: the relaxed planning graph from a state, its relaxed plan's length and
//! its first-layer helpful actions, with scratch space reused across evaluations. Knows
//! nothing of search order.

use crate::bits::BitSet;
use crate::task::{OpId, Task};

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
    /// Each operator's precondition count.
    pre_len: Vec<u32>,
    /// Scratch lists reused across evaluations.
    frontier: Vec<u32>,
    next: Vec<u32>,
    ready: Vec<u32>,
    by_layer: Vec<Vec<u32>>,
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
    /// Bytes the tables of `new(task)` take (before any evaluation's scratch lists).
    pub fn bytes(task: &Task) -> usize {
        let n = task.facts.len();
        let pres: usize = task.ops.iter().map(|o| o.pre.len()).sum();
        // Per fact: a user list (24 + its header), layer, supporter, needed, goal mark;
        // per operator: missing count and plan mark; the user lists' entries.
        n.saturating_mul(24 + 16 + 4 + 4 + 2)
            .saturating_add(task.ops.len().saturating_mul(4 + 1))
            .saturating_add(pres.saturating_mul(4))
    }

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
            pre_len: task.ops.iter().map(|o| o.pre.len() as u32).collect(),
            frontier: Vec::new(),
            next: Vec::new(),
            ready: Vec::new(),
            by_layer: Vec::new(),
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
            self.missing[o as usize] = self.pre_len[o as usize];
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
        let mut frontier = std::mem::take(&mut self.frontier);
        let mut next = std::mem::take(&mut self.next);
        let mut ready = std::mem::take(&mut self.ready);
        frontier.clear();
        ready.clear();
        ready.extend_from_slice(&self.no_pre);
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
        while goals_left > 0 {
            for &f in &frontier {
                for &o in &self.users[f as usize] {
                    let m = &mut self.missing[o as usize];
                    if *m == self.pre_len[o as usize] {
                        self.touched_ops.push(o);
                    }
                    *m -= 1;
                    if *m == 0 {
                        ready.push(o);
                    }
                }
            }
            if ready.is_empty() {
                self.frontier = frontier;
                self.next = next;
                self.ready = ready;
                return None;
            }
            next.clear();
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
            std::mem::swap(&mut frontier, &mut next);
            layer += 1;
        }
        self.frontier = frontier;
        self.next = next;
        self.ready = ready;
        // Extract the relaxed plan, latest layer first.
        let mut by_layer = std::mem::take(&mut self.by_layer);
        for l in by_layer.iter_mut() {
            l.clear();
        }
        if by_layer.len() < layer as usize + 1 {
            by_layer.resize(layer as usize + 1, Vec::new());
        }
        for g in &task.goal {
            let l = self.fact_layer[g.idx()];
            if l > 0 && !self.needed[g.idx()] {
                self.needed[g.idx()] = true;
                by_layer[l as usize].push(g.0);
            }
        }
        let mut h = 0usize;
        for l in (1..=layer as usize).rev() {
            let facts = std::mem::take(&mut by_layer[l]);
            for &f in &facts {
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
            by_layer[l] = facts;
        }
        self.by_layer = by_layer;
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
        Some(Eval {
            h,
            helpful,
            applicable,
        })
    }
}
