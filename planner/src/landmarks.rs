//! Admissible lower bounds on the number of steps from `uses` resources: disjoint action
//! landmarks whose every operator uses one resource need that many distinct steps (operators
//! sharing a resource are mutex). Landmarks come from goal achievers, regressed through
//! aligned preconditions; each fact learns which of them it needs by a reachability test
//! with the landmark removed. Knows nothing of the graph or the search.

use crate::task::{FactId, Task};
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
    /// Computes the landmarks of `task`. Always succeeds; on large tasks it may find fewer.
    pub fn new(task: &Task) -> ResourceBound {
        let n_facts = task.facts.len();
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
        while next < cands.len() && cands.len() < MAX_CANDIDATES && work < MAX_WORK {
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
        // Which facts need each picked landmark: unreachable once its operators are removed.
        let mut fact_lms: Vec<Vec<u32>> = vec![Vec::new(); n_facts];
        let per_test = task
            .ops
            .iter()
            .map(|o| o.pre.len() + o.add.len())
            .sum::<usize>()
            + n_facts;
        let affordable = picked.len().saturating_mul(per_test) <= MAX_WORK;
        let mut lm_resource = Vec::new();
        let mut removed = vec![false; task.ops.len()];
        for (lm, &(ci, ri)) in picked.iter().enumerate() {
            lm_resource.push(ri);
            for &o in &cands[ci] {
                removed[o as usize] = true;
            }
            if affordable {
                let reach = reachable_without(task, &removed);
                for (f, lms) in fact_lms.iter_mut().enumerate() {
                    if !reach[f] {
                        lms.push(lm as u32);
                    }
                }
            } else {
                // Too large to test every fact: credit only the goals whose achievers it holds.
                for g in &task.goal {
                    if achievers[g.idx()].iter().all(|&o| removed[o as usize]) {
                        fact_lms[g.idx()].push(lm as u32);
                    }
                }
            }
            for &o in &cands[ci] {
                removed[o as usize] = false;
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

    /// Number of landmarks found.
    pub fn len(&self) -> usize {
        self.lm_resource.len()
    }

    pub fn is_empty(&self) -> bool {
        self.lm_resource.is_empty()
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

fn reachable_without(task: &Task, removed: &[bool]) -> Vec<bool> {
    let n = task.facts.len();
    let mut reach = vec![false; n];
    let mut users: Vec<Vec<u32>> = vec![Vec::new(); n];
    let mut missing: Vec<usize> = vec![0; task.ops.len()];
    for (oi, op) in task.ops.iter().enumerate() {
        if removed[oi] {
            continue;
        }
        missing[oi] = op.pre.len();
        for p in &op.pre {
            users[p.idx()].push(oi as u32);
        }
    }
    let mut queue: Vec<usize> = Vec::new();
    for f in &task.init {
        if !reach[f.idx()] {
            reach[f.idx()] = true;
            queue.push(f.idx());
        }
    }
    let mut ready: Vec<usize> = (0..task.ops.len())
        .filter(|&o| !removed[o] && missing[o] == 0)
        .collect();
    loop {
        while let Some(f) = queue.pop() {
            for &o in &users[f] {
                missing[o as usize] -= 1;
                if missing[o as usize] == 0 {
                    ready.push(o as usize);
                }
            }
        }
        let Some(o) = ready.pop() else { break };
        for f in &task.ops[o].add {
            if !reach[f.idx()] {
                reach[f.idx()] = true;
                queue.push(f.idx());
            }
        }
    }
    reach
}
