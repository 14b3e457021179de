//! The planning graph: fact levels with no-ops, the three mutex kinds (interference,
//! competing needs, inconsistent support) plus shared `uses` resources, and level-off.
//! Fact mutexes are stored as one bit matrix of non-mutex pairs per level; action mutexes
//! are decided on demand from them. Knows nothing of search order or memos.

use crate::bits::{BitMatrix, BitSet};
use crate::budget::Budget;
use crate::task::{FactId, OpId, Task};
use crate::vocab::{Limit, Structure};

/// Facts reachable from the initial state ignoring deletes.
pub fn relaxed_reachable(task: &Task) -> BitSet {
    let n = task.facts.len();
    let mut reach = BitSet::new(n);
    let mut users: Vec<Vec<u32>> = vec![Vec::new(); n];
    let mut missing: Vec<usize> = Vec::with_capacity(task.ops.len());
    for (oi, op) in task.ops.iter().enumerate() {
        missing.push(op.pre.len());
        for p in &op.pre {
            if let Some(u) = users.get_mut(p.idx()) {
                u.push(oi as u32);
            }
        }
    }
    let mut queue: Vec<FactId> = task.init.clone();
    for f in &task.init {
        reach.insert(f.idx());
    }
    let mut ready: Vec<usize> = (0..task.ops.len()).filter(|&o| missing[o] == 0).collect();
    loop {
        while let Some(f) = queue.pop() {
            for &o in users.get(f.idx()).map_or(&[][..], Vec::as_slice) {
                if let Some(m) = missing.get_mut(o as usize) {
                    *m -= 1;
                    if *m == 0 {
                        ready.push(o as usize);
                    }
                }
            }
        }
        let Some(o) = ready.pop() else { break };
        for f in task.ops.get(o).map_or(&[][..], |op| op.add.as_slice()) {
            if !reach.contains(f.idx()) {
                reach.insert(f.idx());
                queue.push(*f);
            }
        }
    }
    reach
}

struct Level {
    facts: BitSet,
    /// `nonmutex[p][q]`: p and q may hold together at this level (diagonal set for members).
    nonmutex: BitMatrix,
}

/// A planning graph over a task, built level by level on demand.
pub struct Graph<'t> {
    task: &'t Task,
    levels: Vec<Level>,
    /// First fact level where a fact appears (`u32::MAX`: not yet).
    pub fact_level: Vec<u32>,
    /// First fact level at which an operator's preconditions hold pairwise non-mutex: the
    /// operator can run in step `op_level + 1` (`u32::MAX`: not yet).
    pub op_level: Vec<u32>,
    /// Achievers of each fact, by operator id.
    pub achievers: Vec<Vec<OpId>>,
    level_off: Option<usize>,
    available: Vec<OpId>,
    /// Some two operators share no resource, so pairs of real operators must be examined.
    pairs_possible: bool,
}

impl<'t> Graph<'t> {
    /// Level 0, once its size and that of the first extension are known to fit the budget.
    pub fn new(task: &'t Task, budget: &Budget) -> Result<Graph<'t>, Limit> {
        let n = task.facts.len();
        // Level 0, and level 1 as `build_to` makes it: the new level, the witness matrix and
        // the union's working copy.
        budget.check_memory(
            Structure::PlanningGraph { level: 1 },
            Graph::bytes_per_level(n).saturating_mul(4),
        )?;
        let mut facts = BitSet::new(n);
        let mut nonmutex = BitMatrix::try_new(n).ok_or_else(|| {
            budget.refused(
                Structure::PlanningGraph { level: 0 },
                Graph::bytes_per_level(n),
            )
        })?;
        let mut fact_level = vec![u32::MAX; n];
        for f in &task.init {
            facts.insert(f.idx());
            fact_level[f.idx()] = 0;
        }
        for p in facts.iter() {
            for q in facts.iter() {
                nonmutex.set(p, q);
            }
        }
        let mut achievers: Vec<Vec<OpId>> = vec![Vec::new(); n];
        for (oi, op) in task.ops.iter().enumerate() {
            for f in &op.add {
                if let Some(a) = achievers.get_mut(f.idx()) {
                    a.push(OpId(oi as u32));
                }
            }
        }
        let common = task.ops.first().map_or(Vec::new(), |first| {
            first
                .resources
                .iter()
                .copied()
                .filter(|r| task.ops.iter().all(|o| o.resources.contains(r)))
                .collect()
        });
        Ok(Graph {
            task,
            pairs_possible: common.is_empty() && task.ops.len() > 1,
            levels: vec![Level { facts, nonmutex }],
            fact_level,
            op_level: vec![u32::MAX; task.ops.len()],
            achievers,
            level_off: None,
            available: Vec::new(),
        })
    }

    /// Bytes one level takes for a task of `n_facts` facts (saturating: a size past the
    /// address space is simply too large).
    pub fn bytes_per_level(n_facts: usize) -> usize {
        let rw = n_facts.div_ceil(64);
        rw.saturating_mul(rw)
            .saturating_mul(64 * 8)
            .saturating_add(rw * 8)
    }

    /// Bytes one more level would take.
    pub fn level_bytes(&self) -> usize {
        self.levels
            .first()
            .map_or(0, |l| l.nonmutex.bytes() + l.facts.n_words() * 8)
    }

    pub fn bytes(&self) -> usize {
        self.levels.len().saturating_mul(self.level_bytes())
    }

    /// Per-fact and per-operator tables that do not grow with the levels.
    fn fixed_bytes(&self) -> usize {
        let facts = self.task.facts.len() * (4 + 24);
        let ops = self.task.ops.len() * (4 + 4 + 4);
        facts + ops
    }

    /// Fact levels built so far minus one (the highest level index).
    pub fn last(&self) -> usize {
        self.levels.len() - 1
    }

    /// The level at which the graph stopped changing, once known.
    pub fn level_off(&self) -> Option<usize> {
        self.level_off
    }

    fn at(&self, level: usize) -> &Level {
        let i = level.min(self.levels.len() - 1);
        &self.levels[i]
    }

    pub fn has_fact(&self, f: FactId, level: usize) -> bool {
        self.at(level).facts.contains(f.idx())
    }

    pub fn fact_mutex(&self, p: FactId, q: FactId, level: usize) -> bool {
        let l = self.at(level);
        !l.nonmutex.get(p.idx(), q.idx())
    }

    /// Operator available in step `step` (between fact levels `step - 1` and `step`).
    pub fn op_in_step(&self, o: OpId, step: usize) -> bool {
        step >= 1
            && self
                .op_level
                .get(o.idx())
                .is_some_and(|&l| (l as usize) < step)
    }

    /// Two operators may not share step `step`.
    pub fn ops_mutex(&self, a: OpId, b: OpId, step: usize) -> bool {
        if self.task.conflicts(a, b) {
            return true;
        }
        let (x, y) = (self.task.op(a), self.task.op(b));
        x.pre
            .iter()
            .any(|&p| y.pre.iter().any(|&q| self.fact_mutex(p, q, step - 1)))
    }

    /// The no-op of `g` and operator `o` may not share step `step`.
    pub fn noop_mutex(&self, g: FactId, o: OpId, step: usize) -> bool {
        let op = self.task.op(o);
        op.del.contains(&g) || op.pre.iter().any(|&p| self.fact_mutex(g, p, step - 1))
    }

    /// Fact mutex pairs at a level (unordered pairs of present facts).
    pub fn mutex_pairs(&self, level: usize) -> usize {
        let l = self.at(level);
        let present: Vec<usize> = l.facts.iter().collect();
        let mut non = 0usize;
        for &p in &present {
            let row = l.nonmutex.row(p);
            non += row
                .iter()
                .zip(l.facts.words())
                .map(|(a, b)| (a & b).count_ones() as usize)
                .sum::<usize>();
        }
        let n = present.len();
        (n * n - non) / 2
    }

    /// Builds levels up to `level` (or level-off). `Err` on a limit.
    pub fn build_to(&mut self, level: usize, budget: &Budget) -> Result<(), Limit> {
        while self.levels.len() <= level && self.level_off.is_none() {
            budget.check()?;
            // The new level, the witness matrix and the union's working copy, plus one
            // compatibility row per available operator.
            let n_ops = self.task.ops.len();
            let compat = if self.pairs_possible {
                n_ops.saturating_mul(self.task.facts.len().div_ceil(64) * 8 + 24)
            } else {
                0
            };
            budget.check_memory(
                Structure::PlanningGraph {
                    level: self.levels.len(),
                },
                self.bytes()
                    .saturating_add(self.level_bytes().saturating_mul(3))
                    .saturating_add(compat)
                    .saturating_add(self.fixed_bytes()),
            )?;
            self.extend(budget)?;
        }
        Ok(())
    }

    fn extend(&mut self, budget: &Budget) -> Result<(), Limit> {
        let task = self.task;
        let n = task.facts.len();
        let i = self.levels.len() - 1;
        let prev = &self.levels[i];
        // New operators whose preconditions are present and pairwise non-mutex at level i.
        for (oi, op) in task.ops.iter().enumerate() {
            if self.op_level[oi] != u32::MAX {
                continue;
            }
            let present = op.pre.iter().all(|p| prev.facts.contains(p.idx()));
            let ok = present
                && op.pre.iter().enumerate().all(|(a, &p)| {
                    op.pre[a + 1..]
                        .iter()
                        .all(|&q| prev.nonmutex.get(p.idx(), q.idx()))
                });
            if ok {
                self.op_level[oi] = i as u32;
                self.available.push(OpId(oi as u32));
            }
        }
        // Witnesses of non-mutex pairs: an operator with the no-ops it is compatible with.
        let wanted = self
            .bytes()
            .saturating_add(Graph::bytes_per_level(n).saturating_mul(2));
        let refused =
            |budget: &Budget| budget.refused(Structure::PlanningGraph { level: i + 1 }, wanted);
        let mut witness = BitMatrix::try_new(n).ok_or_else(|| refused(budget))?;
        let mut compat: Vec<BitSet> = Vec::with_capacity(self.available.len());
        let mut facts = prev.facts.clone();
        for (k, &o) in self.available.iter().enumerate() {
            if k.is_multiple_of(4096) {
                budget.check()?;
            }
            let op = task.op(o);
            let mut c = prev.facts.clone();
            for p in &op.pre {
                for (w, r) in c.words_mut().iter_mut().zip(prev.nonmutex.row(p.idx())) {
                    *w &= r;
                }
            }
            for d in &op.del {
                c.remove(d.idx());
            }
            for a in &op.add {
                c.insert(a.idx());
                facts.insert(a.idx());
            }
            for a in &op.add {
                for (w, r) in witness.row_mut(a.idx()).iter_mut().zip(c.words()) {
                    *w |= r;
                }
            }
            if self.pairs_possible {
                compat.push(c);
            }
        }
        // Pairs of real operators that may run together: for each fact an operator adds, only
        // the facts still mutex with it are looked at, through their achievers.
        if self.pairs_possible {
            let mut av_index = vec![u32::MAX; task.ops.len()];
            for (k, &o) in self.available.iter().enumerate() {
                av_index[o.idx()] = k as u32;
            }
            let mut partners = BitSet::new(n);
            for (k1, &o1) in self.available.iter().enumerate() {
                if k1.is_multiple_of(256) {
                    budget.check()?;
                }
                let op1 = task.op(o1);
                let Some(c1) = compat.get(k1) else { continue };
                for a in &op1.add {
                    for ((w, f), (pm, wr)) in partners
                        .words_mut()
                        .iter_mut()
                        .zip(facts.words())
                        .zip(prev.nonmutex.row(a.idx()).iter().zip(witness.row(a.idx())))
                    {
                        *w = f & !pm & !wr;
                    }
                    for q in partners.iter() {
                        for &o2 in &self.achievers[q] {
                            if o2 == o1 || av_index[o2.idx()] == u32::MAX {
                                continue;
                            }
                            let op2 = task.op(o2);
                            let fits = op2.pre.iter().all(|p| c1.contains(p.idx()))
                                && !op2.add.iter().any(|x| op1.del.contains(x))
                                && !op1.conflicts_with(op2);
                            if fits {
                                for x in &op1.add {
                                    for y in &op2.add {
                                        witness.set(x.idx(), y.idx());
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        let mut nonmutex = BitMatrix::symmetric_union(&prev.nonmutex, &mut witness)
            .ok_or_else(|| refused(budget))?;
        drop(witness);
        for f in facts.iter() {
            nonmutex.set(f, f);
        }
        for f in facts.iter() {
            if self.fact_level[f] == u32::MAX {
                self.fact_level[f] = (i + 1) as u32;
            }
        }
        if facts == prev.facts && nonmutex == prev.nonmutex {
            self.level_off = Some(i);
            return Ok(());
        }
        self.levels.push(Level { facts, nonmutex });
        Ok(())
    }
}
