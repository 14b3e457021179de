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
