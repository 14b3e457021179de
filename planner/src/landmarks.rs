//! Admissible lower bounds on the number of steps from `uses` resources: disjoint action
//! landmarks whose every operator uses one resource need that many distinct steps (operators
//! sharing a resource are mutex). Landmarks come from goal achievers, regressed through
//! aligned preconditions; each fact learns which of them it needs by a decremental
//! reachability test with the landmark removed. Knows nothing of the graph or the search.

use crate::budget::Budget;
use crate::task::{FactId, Task};
use crate::vocab::Structure;
use std::collections::HashSet;

/// Per-fact resource landmarks, and the bound they give on any goal set.
pub struct ResourceBound {
    /// For each fact, the landmark ids it needs (sorted).
    fact_lms: Vec<Vec<u32>>,
    /// The resource slot each landmark belongs to.
    lm_resource: Vec<u32>,
    n_resources: usize,
    mark: Vec<u32>,
    stamp: u32,
    counts: Vec<usize>,
}

/// Caps that keep the analysis cheap on large tasks.
const MAX_CANDIDATES: usize = 50_000;
const MAX_WORK: usize = 80_000_000;

impl ResourceBound {
    /// No landmarks: the bound is 0 on every goal set.
    fn none(task: &Task) -> ResourceBound {
        ResourceBound {
            fact_lms: vec![Vec::new(); task.facts.len()],
            lm_resource: Vec::new(),
            n_resources: 0,
            mark: Vec::new(),
            stamp: 0,
            counts: Vec::new(),
        }
    }

    /// Computes the landmarks of `task`. Always succeeds; on large tasks it may find fewer,
    /// and none when its tables would not fit the memory budget (its candidate sets are
    /// capped to a quarter of what is left of it).
    pub fn new(task: &Task, budget: &Budget) -> ResourceBound {
        let n_facts = task.facts.len();
        let adds: usize = task.ops.iter().map(|o| o.add.len() + o.pre.len()).sum();
        // Per fact: achievers, users, the fact's landmarks (24 each), marks and counts;
        // per operator: marks; the lists' entries.
        let fixed = n_facts
            .saturating_mul(3 * 24 + 16)
            .saturating_add(task.ops.len().saturating_mul(8))
            .saturating_add(adds.saturating_mul(4));
        if budget.check_memory(Structure::Landmarks, fixed).is_err() {
            return ResourceBound::none(task);
        }
        let left = budget
            .max_bytes
            .saturating_sub(budget.base_bytes.saturating_add(fixed));
        let max_work = MAX_WORK.min(left / 4 / 4);
        let mut init = vec![false; n_facts];
        for f in &task.init {
            init[f.idx()] = true;
        }
        let mut achievers: Vec<Vec<u32>> = vec![Vec::new(); n_facts];
        for (oi, op) in task.ops.iter().enumerate() {
            for f in &op.add {
                achievers[f.idx()].push(oi as u32);
            }
        }
        // Candidate landmarks by regression from the goals.
        let mut seen: HashSet<Vec<u32>> = HashSet::new();
        let mut cands: Vec<Vec<u32>> = Vec::new();
        for g in &task.goal {
            let l = achievers[g.idx()].clone();
            if !init[g.idx()] && !l.is_empty() && seen.insert(l.clone()) {
                cands.push(l);
            }
        }
        let mut next = 0usize;
        let mut work = 0usize;
        while next < cands.len() && cands.len() < MAX_CANDIDATES && work < max_work {
            let l = cands[next].clone();
            next += 1;
            let Some(&first) = l.first() else { continue };
            let op0 = &task.ops[first as usize];
            let aligned = l.iter().all(|&o| {
                let op = &task.ops[o as usize];
                op.action == op0.action && op.pre.len() == op0.pre.len()
            });
            if !aligned {
                continue;
            }
            for j in 0..op0.pre.len() {
                if l.iter().any(|&o| init[task.ops[o as usize].pre[j].idx()]) {
                    continue;
                }
                let mut u: Vec<u32> = l
                    .iter()
                    .flat_map(|&o| achievers[task.ops[o as usize].pre[j].idx()].iter().copied())
                    .collect();
                u.sort_unstable();
                u.dedup();
                work += u.len();
                if !u.is_empty() && seen.insert(u.clone()) {
                    cands.push(u);
                }
            }
        }
        // Per resource: the landmarks whose every operator uses it, picked pairwise disjoint.
        let mut res_ids: Vec<lang::model::ObjectId> =
            task.ops.iter().flat_map(|o| o.resources.clone()).collect();
        res_ids.sort_unstable();
        res_ids.dedup();
        let mut per_res: Vec<Vec<usize>> = vec![Vec::new(); res_ids.len()];
        for (ci, l) in cands.iter().enumerate() {
            let Some(&first) = l.first() else { continue };
            for r in &task.ops[first as usize].resources {
                if l.iter()
                    .all(|&o| task.ops[o as usize].resources.contains(r))
                    && let Ok(ri) = res_ids.binary_search(r)
                {
                    per_res[ri].push(ci);
                }
            }
        }
        let mut picked: Vec<(usize, u32)> = Vec::new();
        let mut used = vec![u32::MAX; task.ops.len()];
        for (ri, list) in per_res.iter_mut().enumerate() {
            list.sort_by_key(|&ci| (cands[ci].len(), cands[ci].first().copied()));
            for &ci in list.iter() {
                if cands[ci].iter().any(|&o| used[o as usize] == ri as u32) {
                    continue;
                }
                for &o in &cands[ci] {
                    used[o as usize] = ri as u32;
                }
                picked.push((ci, ri as u32));
            }
        }
        // Which facts need each picked landmark: those that die when its operators are
        // removed (decremental reachability; support cycles only make it credit fewer facts).
        let mut fact_lms: Vec<Vec<u32>> = vec![Vec::new(); n_facts];
        let mut users: Vec<Vec<u32>> = vec![Vec::new(); n_facts];
        for (oi, op) in task.ops.iter().enumerate() {
            for p in &op.pre {
                users[p.idx()].push(oi as u32);
            }
        }
        let alive0: Vec<u32> = achievers.iter().map(|a| a.len() as u32).collect();
        let mut alive = alive0.clone();
        let mut op_dead = vec![false; task.ops.len()];
        let mut fact_dead = vec![false; n_facts];
        let mut lm_resource = Vec::new();
        let mut dead_ops: Vec<u32> = Vec::new();
        let mut dead_facts: Vec<u32> = Vec::new();
        for (lm, &(ci, ri)) in picked.iter().enumerate() {
            lm_resource.push(ri);
            let mut stack: Vec<u32> = Vec::new();
            for &o in &cands[ci] {
                if !op_dead[o as usize] {
                    op_dead[o as usize] = true;
                    dead_ops.push(o);
                    stack.push(o);
                }
            }
            while let Some(o) = stack.pop() {
                for a in &task.ops[o as usize].add {
                    let f = a.idx();
                    alive[f] -= 1;
                    if alive[f] == 0 && !init[f] && !fact_dead[f] {
                        fact_dead[f] = true;
                        dead_facts.push(f as u32);
                        fact_lms[f].push(lm as u32);
                        for &u in &users[f] {
                            if !op_dead[u as usize] {
                                op_dead[u as usize] = true;
                                dead_ops.push(u);
                                stack.push(u);
                            }
                        }
                    }
                }
            }
            for o in dead_ops.drain(..) {
                op_dead[o as usize] = false;
                for a in &task.ops[o as usize].add {
                    alive[a.idx()] = alive0[a.idx()];
                }
            }
            for f in dead_facts.drain(..) {
                fact_dead[f as usize] = false;
            }
        }
        let n_lms = lm_resource.len();
        ResourceBound {
            fact_lms,
            lm_resource,
            n_resources: res_ids.len(),
            mark: vec![0; n_lms],
            stamp: 0,
            counts: vec![0; res_ids.len()],
        }
    }

    /// A lower bound on the steps any plan needs to make all of `facts` true together.
    pub fn bound(&mut self, facts: &[FactId]) -> usize {
        if self.n_resources == 0 || self.lm_resource.is_empty() {
            return 0;
        }
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.mark.iter_mut().for_each(|m| *m = 0);
            self.stamp = 1;
        }
        self.counts.iter_mut().for_each(|c| *c = 0);
        for f in facts {
            for &lm in self.fact_lms.get(f.idx()).map_or(&[][..], Vec::as_slice) {
                let m = &mut self.mark[lm as usize];
                if *m != self.stamp {
                    *m = self.stamp;
                    self.counts[self.lm_resource[lm as usize] as usize] += 1;
                }
            }
        }
        self.counts.iter().copied().max().unwrap_or(0)
    }
}
