//! The CNF of "a plan of exactly k parallel steps" over the planning graph, with Graphplan's
//! step semantics: an operator runs in step t only if the graph has it there, its
//! preconditions hold before the step, its effects after (deletes first, adds win); explanatory
//! frame axioms; two operators that conflict (`Task::conflicts`: one deletes what the other
//! needs or adds, or they share a `uses` resource) never share a step, encoded per fact and
//! per resource with linear at-most-one constraints; the graph's fact mutexes as redundant
//! binary clauses when they are few enough. Emits into any `Sink`, so the same pass counts
//! clauses before a solver allocates them. Knows nothing of which solver runs the formula.

use crate::graph::Graph;
use crate::task::{FactId, OpId, Task};

/// Literals are DIMACS integers; these two stand for the constants.
pub(crate) const TRUE: i32 = i32::MAX;
pub(crate) const FALSE: i32 = -i32::MAX;

/// Where clauses go: a counter, a DIMACS text, a solver.
pub(crate) trait Sink {
    /// A fresh variable, numbered from 1.
    fn new_var(&mut self) -> i32;
    /// One clause of non-constant literals (possibly empty: the formula is false).
    fn clause(&mut self, lits: &[i32]);
}

/// Counts what a formula would take, allocating nothing per clause.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Size {
    /// Variables.
    pub vars: usize,
    /// Clauses.
    pub clauses: usize,
    /// Literals over all clauses.
    pub lits: usize,
}

impl Size {
    /// Bytes a CDCL solver needs for the formula: literals, clause headers, two watches per
    /// clause, per-variable arrays, and as much again for learnt clauses (a measured bound
    /// on the corpus in docs/benchmarks.md is well under this).
    pub fn solver_bytes(&self) -> usize {
        let base = self.lits * 4 + self.clauses * (24 + 2 * 16) + self.vars * 96;
        base.saturating_mul(2)
    }
}

impl Sink for Size {
    fn new_var(&mut self) -> i32 {
        self.vars += 1;
        self.vars as i32
    }

    fn clause(&mut self, lits: &[i32]) {
        self.clauses += 1;
        self.lits += lits.len();
    }
}

/// DIMACS text, for measuring solvers outside the planner.
#[derive(Default)]
pub(crate) struct Dimacs {
    vars: usize,
    clauses: usize,
    body: String,
}

impl Sink for Dimacs {
    fn new_var(&mut self) -> i32 {
        self.vars += 1;
        self.vars as i32
    }

    fn clause(&mut self, lits: &[i32]) {
        use std::fmt::Write;
        self.clauses += 1;
        for l in lits {
            let _ = write!(self.body, "{l} ");
        }
        self.body.push_str("0\n");
    }
}

impl Dimacs {
    pub(crate) fn text(&self) -> String {
        format!("p cnf {} {}\n{}", self.vars, self.clauses, self.body)
    }
}

/// Adds one clause through `sink`, folding the constants.
fn emit<S: Sink>(sink: &mut S, buf: &mut Vec<i32>, lits: &[i32]) {
    buf.clear();
    for &l in lits {
        if l == TRUE {
            return;
        }
        if l != FALSE {
            buf.push(l);
        }
    }
    buf.sort_unstable();
    buf.dedup();
    // A clause with x and ¬x is always true.
    if buf.iter().any(|&l| l < 0 && buf.binary_search(&-l).is_ok()) {
        return;
    }
    sink.clause(buf);
}

/// At most one of `lits` (non-constant): pairwise for a few, Sinz's sequential counter beyond.
fn at_most_one<S: Sink>(sink: &mut S, buf: &mut Vec<i32>, lits: &[i32]) {
    if lits.len() <= 5 {
        for (i, &a) in lits.iter().enumerate() {
            for &b in &lits[i + 1..] {
                emit(sink, buf, &[-a, -b]);
            }
        }
        return;
    }
    // s_i: one of lits[0..=i] is true.
    let mut prev = sink.new_var();
    emit(sink, buf, &[-lits[0], prev]);
    for &x in &lits[1..lits.len() - 1] {
        let s = sink.new_var();
        emit(sink, buf, &[-x, s]);
        emit(sink, buf, &[-prev, s]);
        emit(sink, buf, &[-x, -prev]);
        prev = s;
    }
    if let Some(&last) = lits.last() {
        emit(sink, buf, &[-last, -prev]);
    }
}

/// Static per-task indexes the encoding of every horizon shares.
pub(crate) struct Index {
    /// Operators deleting each fact (and not adding it back).
    deleters: Vec<Vec<OpId>>,
    /// Resource slot per distinct `uses` object, per operator.
    op_resources: Vec<Vec<u32>>,
    n_resources: usize,
}

impl Index {
    pub(crate) fn new(task: &Task) -> Index {
        let mut deleters: Vec<Vec<OpId>> = vec![Vec::new(); task.facts.len()];
        let mut slot: std::collections::HashMap<lang::model::ObjectId, u32> =
            std::collections::HashMap::new();
        let mut op_resources = Vec::with_capacity(task.ops.len());
        for (oi, op) in task.ops.iter().enumerate() {
            for d in &op.del {
                if !op.add.contains(d) {
                    deleters[d.idx()].push(OpId(oi as u32));
                }
            }
            let mut rs: Vec<u32> = op
                .resources
                .iter()
                .map(|r| {
                    let n = slot.len() as u32;
                    *slot.entry(*r).or_insert(n)
                })
                .collect();
            rs.sort_unstable();
            rs.dedup();
            op_resources.push(rs);
        }
        Index {
            deleters,
            n_resources: slot.len(),
            op_resources,
        }
    }
}

/// Extends `lists` to the graph's fact mutex pairs at levels 0..=k (level 0 is constant and
/// left empty). Each level's list is a subset of the one before (mutexes only disappear as
/// levels grow), so only level 1 needs a scan of all pairs.
pub(crate) fn mutex_pairs(
    graph: &Graph,
    task: &Task,
    lists: &mut Vec<Vec<(FactId, FactId)>>,
    k: usize,
) {
    if lists.is_empty() {
        lists.push(Vec::new());
    }
    while lists.len() <= k {
        let t = lists.len();
        let next: Vec<(FactId, FactId)> = if t == 1 {
            let present: Vec<FactId> = (0..task.facts.len() as u32)
                .map(FactId)
                .filter(|&f| graph.has_fact(f, 1))
                .collect();
            let mut v = Vec::new();
            for (i, &p) in present.iter().enumerate() {
                for &q in &present[i + 1..] {
                    if graph.fact_mutex(p, q, 1) {
                        v.push((p, q));
                    }
                }
            }
            v
        } else {
            lists[t - 1]
                .iter()
                .copied()
                .filter(|&(p, q)| graph.fact_mutex(p, q, t))
                .collect()
        };
        lists.push(next);
    }
}

/// The variables of one horizon, for decoding a model.
pub(crate) struct Vars {
    /// `ops[t]`: (operator, variable) of step t (1-based; `ops[0]` empty).
    pub ops: Vec<Vec<(OpId, i32)>>,
}

/// Emits the formula "the goals hold after exactly `k` steps" into `sink`. `mutexes`, when
/// given (from [`mutex_pairs`] for at least `k` levels), adds the graph's fact mutexes.
pub(crate) fn encode<S: Sink>(
    task: &Task,
    graph: &Graph,
    index: &Index,
    k: usize,
    mutexes: Option<&[Vec<(FactId, FactId)>]>,
    sink: &mut S,
) -> Vars {
    let n = task.facts.len();
    let mut buf: Vec<i32> = Vec::new();
    let mut in_init = vec![false; n];
    for f in &task.init {
        in_init[f.idx()] = true;
    }
    // Fact literal per level: constants at level 0 and where the graph lacks the fact.
    let mut prev: Vec<i32> = in_init
        .iter()
        .map(|&b| if b { TRUE } else { FALSE })
        .collect();
    let mut vars = Vars {
        ops: vec![Vec::new()],
    };
    let mut op_var: Vec<i32> = vec![0; task.ops.len()];
    let mut clause: Vec<i32> = Vec::new();
    let mut dels: Vec<Vec<i32>> = vec![Vec::new(); n];
    let mut needs: Vec<Vec<i32>> = vec![Vec::new(); n];
    let mut res: Vec<Vec<i32>> = vec![Vec::new(); index.n_resources];
    let mut touched: Vec<usize> = Vec::new();
    for t in 1..=k {
        let cur: Vec<i32> = (0..n)
            .map(|f| {
                if graph.has_fact(FactId(f as u32), t) {
                    sink.new_var()
                } else {
                    FALSE
                }
            })
            .collect();
        let ops: Vec<(OpId, i32)> = (0..task.ops.len() as u32)
            .map(OpId)
            .filter(|&o| graph.op_in_step(o, t))
            .map(|o| (o, sink.new_var()))
            .collect();
        for &(o, v) in &ops {
            op_var[o.idx()] = v;
            let op = task.op(o);
            for p in &op.pre {
                emit(sink, &mut buf, &[-v, prev[p.idx()]]);
            }
            for a in &op.add {
                emit(sink, &mut buf, &[-v, cur[a.idx()]]);
            }
            for d in &op.del {
                if !op.add.contains(d) {
                    emit(sink, &mut buf, &[-v, -cur[d.idx()]]);
                }
                // Interference counts every delete, even one the operator adds back.
                if dels[d.idx()].is_empty() && needs[d.idx()].is_empty() {
                    touched.push(d.idx());
                }
                if dels[d.idx()].last() != Some(&v) {
                    dels[d.idx()].push(v);
                }
            }
            for f in op.pre.iter().chain(&op.add) {
                if dels[f.idx()].is_empty() && needs[f.idx()].is_empty() {
                    touched.push(f.idx());
                }
                if needs[f.idx()].last() != Some(&v) {
                    needs[f.idx()].push(v);
                }
            }
            for &r in &index.op_resources[o.idx()] {
                res[r as usize].push(v);
            }
        }
        // Explanatory frame axioms.
        for f in 0..n {
            if cur[f] == FALSE {
                continue;
            }
            clause.clear();
            clause.extend([-cur[f], prev[f]]);
            for &o in &graph.achievers[f] {
                if graph.op_in_step(o, t) {
                    clause.push(op_var[o.idx()]);
                }
            }
            emit(sink, &mut buf, &clause);
            if prev[f] != FALSE {
                clause.clear();
                clause.extend([cur[f], -prev[f]]);
                for &o in &index.deleters[f] {
                    if graph.op_in_step(o, t) {
                        clause.push(op_var[o.idx()]);
                    }
                }
                emit(sink, &mut buf, &clause);
            }
        }
        // Interference per fact: a deleter of f shares no step with another operator needing
        // or adding f. Operators in both roles (B) conflict with everyone in either role.
        for &f in &touched {
            let d = std::mem::take(&mut dels[f]);
            let pa = std::mem::take(&mut needs[f]);
            if d.is_empty() {
                continue;
            }
            let both: Vec<i32> = d.iter().copied().filter(|v| pa.contains(v)).collect();
            let d_only: Vec<i32> = d.iter().copied().filter(|v| !both.contains(v)).collect();
            let p_only: Vec<i32> = pa.iter().copied().filter(|v| !both.contains(v)).collect();
            let side = |sink: &mut S, buf: &mut Vec<i32>, group: &[i32]| -> Option<i32> {
                match group {
                    [] => None,
                    [one] => Some(*one),
                    _ => {
                        let x = sink.new_var();
                        for &g in group {
                            emit(sink, buf, &[-g, x]);
                        }
                        Some(x)
                    }
                }
            };
            let mut amo = both;
            if !p_only.is_empty() && (!d_only.is_empty() || !amo.is_empty()) {
                let x = side(sink, &mut buf, &d_only);
                let y = side(sink, &mut buf, &p_only);
                match (x, y) {
                    (Some(x), Some(y)) => {
                        emit(sink, &mut buf, &[-x, -y]);
                        if !amo.is_empty() {
                            let z = sink.new_var();
                            emit(sink, &mut buf, &[-x, z]);
                            emit(sink, &mut buf, &[-y, z]);
                            amo.push(z);
                        }
                    }
                    (None, Some(y)) => amo.push(y),
                    (Some(_), None) | (None, None) => {}
                }
            } else if !d_only.is_empty()
                && !amo.is_empty()
                && let Some(x) = side(sink, &mut buf, &d_only)
            {
                amo.push(x);
            }
            if amo.len() > 1 {
                at_most_one(sink, &mut buf, &amo);
            }
        }
        touched.clear();
        for group in &mut res {
            if group.len() > 1 {
                at_most_one(sink, &mut buf, group);
            }
            group.clear();
        }
        if let Some(pairs) = mutexes.and_then(|m| m.get(t)) {
            for &(p, q) in pairs {
                emit(sink, &mut buf, &[-cur[p.idx()], -cur[q.idx()]]);
            }
        }
        vars.ops.push(ops);
        prev = cur;
    }
    for g in &task.goal {
        emit(sink, &mut buf, &[prev[g.idx()]]);
    }
    vars
}
