//! Grounding a checked `Program` into a STRIPS `Task`: actions are instantiated by joining
//! their preconditions against static facts and the relaxed-reachable fluents (a fixpoint),
//! statics and `==`/`!=` are folded away, negative preconditions become complement facts,
//! and what is unreachable or irrelevant to the goal is pruned. One run over every object, or
//! `partial.rs`'s runs; which one is `grounding.rs`'s choice. Knows no search.

use crate::budget::Budget;
use crate::fxhash::{FxHashMap as HashMap, FxHashSet as HashSet};
use crate::join::{ArgKey, AtomTable, EqTest, JoinAtom, JoinSpec, arg_key, join};
use crate::task::{Fact, FactId, Operator, Task};
use crate::vocab::{Limit, Options, Structure};
use lang::model::{ActionId, Condition, ObjectId, PredId, Program, Term};
use std::fmt;

/// Why a program could not be grounded.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum GroundError {
    /// More operators than the limit would be instantiated.
    TooLarge {
        /// Operators instantiated when grounding stopped.
        ops: usize,
        /// The operator limit.
        limit: usize,
    },
    /// The model is inconsistent (an id out of range, a wrong arity): a front-end bug.
    BadModel(String),
    /// A limit of the options (time, memory, cancellation) stopped grounding after `ops`
    /// operators.
    Limit {
        /// Which limit.
        limit: Limit,
        /// Operators instantiated when grounding stopped.
        ops: usize,
    },
}

impl fmt::Display for GroundError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GroundError::TooLarge { ops, limit } => write!(
                f,
                "grounding would create more than {limit} operators (stopped at {ops}); the problem is too large"
            ),
            GroundError::BadModel(m) => write!(f, "inconsistent model: {m}"),
            GroundError::Limit { limit, ops } => {
                let stats = crate::vocab::Stats {
                    ops: *ops,
                    ..Default::default()
                };
                write!(
                    f,
                    "grounding stopped: {}",
                    crate::explain::limit_progress(limit, &stats)
                )
            }
        }
    }
}

impl std::error::Error for GroundError {}

/// Default bound on the number of grounded operators.
pub const MAX_OPS: usize = 5_000_000;

/// The program without the `derive` rules of predicates no goal can need (borrowed when
/// every rule is needed). A predicate is needed when a goal names it, or a precondition
/// (positive or negative) of an action that adds a needed predicate does.
fn rules_needed(program: &Program) -> std::borrow::Cow<'_, Program> {
    let dom = &program.domain;
    if dom.rules.is_empty() {
        return std::borrow::Cow::Borrowed(program);
    }
    let mut needed = vec![false; dom.preds.len()];
    let mark = |p: PredId, needed: &mut Vec<bool>| -> bool {
        match needed.get_mut(p.idx()) {
            Some(n) if !*n => {
                *n = true;
                true
            }
            Some(_) | None => false,
        }
    };
    for g in &program.problem.goal {
        mark(g.atom.pred, &mut needed);
    }
    loop {
        let mut grew = false;
        for a in &dom.actions {
            let adds_needed = a
                .eff
                .iter()
                .any(|e| e.positive && needed.get(e.atom.pred.idx()).copied().unwrap_or(false));
            if !adds_needed {
                continue;
            }
            for c in &a.pre {
                if let Condition::Lit(l) = c {
                    grew |= mark(l.atom.pred, &mut needed);
                }
            }
        }
        if !grew {
            break;
        }
    }
    let is_needed = |p: PredId| needed.get(p.idx()).copied().unwrap_or(true);
    if dom.rules.iter().all(|r| is_needed(r.pred)) {
        return std::borrow::Cow::Borrowed(program);
    }
    let mut pruned = program.clone();
    pruned.domain.rules.retain(|r| is_needed(r.pred));
    std::borrow::Cow::Owned(pruned)
}

/// Grounds whole, stopping with `TooLarge` past `max_ops` operators.
pub fn ground_with_limit(program: &Program, max_ops: usize) -> Result<Task, GroundError> {
    ground_within(program, max_ops, &Budget::new(&Options::default()))
}

/// Bytes one operator takes at the peak of grounding: its raw form and its key in the set of
/// instances seen during the fixpoint, then its STRIPS form and its `Task` operator while
/// compiling (measured on the welding cells; see docs/benchmarks.md).
const GROUND_BYTES_PER_OP: usize = 900;
/// Bytes one interned atom takes (list entry, map key and slot).
const GROUND_BYTES_PER_ATOM: usize = 160;

fn ground_check(budget: &Budget, ops: usize, atoms: usize) -> Result<(), GroundError> {
    budget
        .check()
        .and_then(|()| {
            budget.check_memory(
                Structure::Operators,
                ops.saturating_mul(GROUND_BYTES_PER_OP)
                    .saturating_add(atoms.saturating_mul(GROUND_BYTES_PER_ATOM)),
            )
        })
        .map_err(|limit| GroundError::Limit { limit, ops })
}

type AtomId = u32;

/// An instance found by the fixpoint: its atoms in one list (preconditions, negative
/// preconditions, adds, deletes), so that an operator costs two allocations, not five (a
/// timed-out grounding of a million operators frees them all before it can answer).
struct RawOp {
    action: ActionId,
    args: Vec<ObjectId>,
    lits: Vec<AtomId>,
    n_pre: u32,
    n_neg: u32,
    n_add: u32,
}

impl RawOp {
    fn part(&self, from: u32, len: u32) -> &[AtomId] {
        self.lits
            .get(from as usize..(from + len) as usize)
            .unwrap_or(&[])
    }
    fn pre(&self) -> &[AtomId] {
        self.part(0, self.n_pre)
    }
    fn neg_pre(&self) -> &[AtomId] {
        self.part(self.n_pre, self.n_neg)
    }
    fn add(&self) -> &[AtomId] {
        self.part(self.n_pre + self.n_neg, self.n_add)
    }
    fn del(&self) -> &[AtomId] {
        let from = (self.n_pre + self.n_neg + self.n_add) as usize;
        self.lits.get(from..).unwrap_or(&[])
    }
}

#[derive(Default)]
struct Atoms {
    map: HashMap<(PredId, ArgKey), AtomId>,
    list: Vec<(PredId, Vec<ObjectId>)>,
}

impl Atoms {
    fn intern(&mut self, pred: PredId, args: Vec<ObjectId>) -> AtomId {
        let key = (pred, arg_key(&args));
        if let Some(&id) = self.map.get(&key) {
            return id;
        }
        let id = self.list.len() as AtomId;
        self.list.push((pred, args));
        self.map.insert(key, id);
        id
    }

    fn get(&self, pred: PredId, args: &[ObjectId]) -> Option<AtomId> {
        self.map.get(&(pred, arg_key(args))).copied()
    }
}

fn check_model(program: &Program) -> Result<(), GroundError> {
    let dom = &program.domain;
    let n_obj = program.problem.objects.len();
    let atom_ok = |pred: PredId, n_args: usize| {
        dom.preds
            .get(pred.idx())
            .is_some_and(|p| p.params.len() == n_args)
    };
    for a in &dom.actions {
        let term_ok = |t: &Term| match *t {
            Term::Param(i) => (i as usize) < a.params.len(),
            Term::Object(o) => o.idx() < n_obj,
        };
        let lits = a
            .eff
            .iter()
            .map(|l| &l.atom)
            .chain(a.pre.iter().filter_map(|c| match c {
                Condition::Lit(l) => Some(&l.atom),
                Condition::Eq { .. } => None,
            }));
        for atom in lits {
            if !atom_ok(atom.pred, atom.args.len()) || !atom.args.iter().all(term_ok) {
                return Err(GroundError::BadModel(format!(
                    "an atom of action {} does not fit its predicate",
                    a.name
                )));
            }
        }
        if a.uses.iter().any(|&u| u as usize >= a.params.len())
            || a.params.iter().any(|p| p.ty.idx() >= dom.types.len())
        {
            return Err(GroundError::BadModel(format!(
                "action {} names a missing parameter or type",
                a.name
            )));
        }
    }
    let ground_atoms = program
        .problem
        .init
        .iter()
        .chain(program.problem.goal.iter().map(|g| &g.atom));
    for g in ground_atoms {
        if !atom_ok(g.pred, g.args.len()) || g.args.iter().any(|o| o.idx() >= n_obj) {
            return Err(GroundError::BadModel(
                "an init or goal atom does not fit its predicate".into(),
            ));
        }
    }
    Ok(())
}

/// Everything at once, or goal group by goal group over the objects each may use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Scope {
    Full,
    /// `crate::partial`'s runs, with this many spare object clusters per goal group.
    Partial {
        spare: usize,
    },
}

pub(crate) fn ground_within(
    program: &Program,
    max_ops: usize,
    budget: &Budget,
) -> Result<Task, GroundError> {
    ground_scoped(program, max_ops, budget, Scope::Full)
}

pub(crate) fn ground_scoped(
    program: &Program,
    max_ops: usize,
    budget: &Budget,
    scope: Scope,
) -> Result<Task, GroundError> {
    check_model(program)?;
    // Rules for predicates no goal needs, directly or through the preconditions of the
    // actions that could add a needed fact, would make facts the relevance pruning drops
    // (std::welding's tee_at and butt_at in a cell of corners: 10⁸ fastener pairs at 10,000
    // goals): they are not evaluated.
    let needed = rules_needed(program);
    let program: &Program = &needed;
    // Derived facts join the statics; numeric conditions filter bindings (numeric.rs).
    let derived = crate::numeric::with_derived(program);
    let program: &Program = &derived;
    let numeric = crate::numeric::NumCheck::new(program);
    let dom = &program.domain;
    let prob = &program.problem;
    let n_preds = dom.preds.len();

    // Which predicates can change, which are only ever goals, which appear negated.
    let fluent = dom.changing_preds();
    let mut in_pre = vec![false; n_preds];
    let mut negated_somewhere = vec![false; n_preds];
    for a in &dom.actions {
        for c in &a.pre {
            if let Condition::Lit(l) = c {
                in_pre[l.atom.pred.idx()] = true;
                if !l.positive {
                    negated_somewhere[l.atom.pred.idx()] = true;
                }
            }
        }
    }
    for g in &prob.goal {
        if !g.positive {
            negated_somewhere[g.atom.pred.idx()] = true;
        }
    }

    let mut atoms = Atoms::default();
    // Goal atoms first, so that goal facts get the first ids, in goal order.
    for g in &prob.goal {
        if fluent[g.atom.pred.idx()] {
            atoms.intern(g.atom.pred, g.atom.args.clone());
        }
    }
    let mut static_table: Vec<AtomTable> = vec![AtomTable::default(); n_preds];
    let mut init_atoms: Vec<AtomId> = Vec::new();
    // Indices into `prob.init` of the fluent atoms (each run's reachability starts there).
    let mut fluent_init: Vec<usize> = Vec::new();
    for (i, a) in prob.init.iter().enumerate() {
        if fluent[a.pred.idx()] {
            fluent_init.push(i);
            init_atoms.push(atoms.intern(a.pred, a.args.clone()));
        } else {
            static_table[a.pred.idx()].insert(a.args.clone());
        }
    }
    // One run over everything, or one per goal group over the objects it may use.
    let runs: Vec<crate::partial::Run> = match scope {
        Scope::Full => vec![crate::partial::Run::everything(program, &fluent_init)],
        Scope::Partial { spare } => {
            crate::partial::runs(program, &fluent, spare).ok_or_else(|| {
                GroundError::BadModel(
                    "partial grounding asked for a problem it does not fit".into(),
                )
            })?
        }
    };
    let mut allow: Vec<bool> = match scope {
        Scope::Full => Vec::new(),
        Scope::Partial { .. } => vec![false; prob.objects.len()],
    };

    // Per-type membership, computed once.
    let type_members: Vec<Vec<bool>> = (0..dom.types.len())
        .map(|t| {
            prob.objects
                .iter()
                .map(|o| dom.is_subtype(o.ty, lang::model::TypeId(t as u32)))
                .collect()
        })
        .collect();

    let mut seen: HashSet<(ActionId, ArgKey)> = HashSet::default();
    let mut raw: Vec<RawOp> = Vec::new();
    for run in &runs {
        budget.check().map_err(|limit| GroundError::Limit {
            limit,
            ops: raw.len(),
        })?;
        let restricted = scope != Scope::Full;
        for &o in &run.objects {
            if let Some(a) = allow.get_mut(o.idx()) {
                *a = true;
            }
        }
        let allow_mask: Option<&[bool]> = restricted.then_some(allow.as_slice());
        let mut goal_table: Vec<AtomTable> = vec![AtomTable::default(); n_preds];
        for &gi in &run.goals {
            if let Some(g) = prob.goal.get(gi)
                && fluent[g.atom.pred.idx()]
                && g.positive
            {
                goal_table[g.atom.pred.idx()].insert(g.atom.args.clone());
            }
        }
        let mut reached: Vec<AtomTable> = vec![AtomTable::default(); n_preds];
        for &ii in &run.init {
            if let Some(a) = prob.init.get(ii) {
                reached[a.pred.idx()].insert(a.args.clone());
            }
        }
        // The sizes of the fluent tables each action was last joined against: unchanged ⇒ skip.
        let mut last_sizes: Vec<Option<Vec<usize>>> = vec![None; dom.actions.len()];
        let mut cursors: Vec<Vec<(usize, usize)>> = vec![Vec::new(); dom.actions.len()];
        loop {
            let before = raw.len();
            for (ai, action) in dom.actions.iter().enumerate() {
                let action_id = ActionId(ai as u32);
                // Count, per fluent precondition, the reached tuples its types admit (tables only
                // grow, so a cursor per atom suffices): an action whose counts did not change
                // would find nothing new.
                let fluent_atoms: Vec<&lang::model::Atom> = action
                    .pre
                    .iter()
                    .filter_map(|c| match c {
                        Condition::Lit(l) if l.positive && fluent[l.atom.pred.idx()] => {
                            Some(&l.atom)
                        }
                        Condition::Lit(_) | Condition::Eq { .. } => None,
                    })
                    .collect();
                if cursors[ai].len() != fluent_atoms.len() {
                    cursors[ai] = vec![(0, 0); fluent_atoms.len()];
                }
                for (atom, (cur, count)) in fluent_atoms.iter().zip(cursors[ai].iter_mut()) {
                    let table = &reached[atom.pred.idx()];
                    for t in table.tuples.get(*cur..).unwrap_or(&[]) {
                        let fits = atom.args.iter().zip(t).all(|(term, o)| match *term {
                            Term::Object(c) => c == *o,
                            Term::Param(p) => {
                                action
                                    .params
                                    .get(p as usize)
                                    .and_then(|par| type_members.get(par.ty.idx()))
                                    .and_then(|m| m.get(o.idx()))
                                    .copied()
                                    .unwrap_or(false)
                                    && allow_mask
                                        .is_none_or(|a| a.get(o.idx()).copied().unwrap_or(false))
                            }
                        });
                        if fits {
                            *count += 1;
                        }
                    }
                    *cur = table.len();
                }
                let sizes: Vec<usize> = cursors[ai].iter().map(|c| c.1).collect();
                if last_sizes[ai].as_ref() == Some(&sizes) {
                    continue;
                }
                last_sizes[ai] = Some(sizes);
                let domain: Vec<&[bool]> = action
                    .params
                    .iter()
                    .map(|p| type_members.get(p.ty.idx()).map_or(&[][..], Vec::as_slice))
                    .collect();
                let eqs: Vec<EqTest> = action
                    .pre
                    .iter()
                    .filter_map(|c| match *c {
                        Condition::Eq { a, b, equal, .. } => Some(EqTest { a, b, equal }),
                        Condition::Lit(_) => None,
                    })
                    .collect();
                let spec = JoinSpec {
                    domain: &domain,
                    eqs: &eqs,
                    allow: allow_mask,
                };
                let mut base: Vec<JoinAtom> = Vec::new();
                for c in &action.pre {
                    if let Condition::Lit(l) = c
                        && l.positive
                    {
                        let p = l.atom.pred.idx();
                        let table = if fluent[p] {
                            &reached[p]
                        } else {
                            &static_table[p]
                        };
                        base.push(JoinAtom {
                            args: &l.atom.args,
                            table,
                        });
                    }
                }
                let adds: Vec<&lang::model::Atom> = action
                    .eff
                    .iter()
                    .filter(|e| e.positive)
                    .map(|e| &e.atom)
                    .collect();
                let goal_driven = !adds.is_empty()
                    && adds
                        .iter()
                        .all(|a| !in_pre[a.pred.idx()] && !negated_somewhere[a.pred.idx()])
                    && action
                        .eff
                        .iter()
                        .filter(|e| !e.positive)
                        .all(|e| !negated_somewhere[e.atom.pred.idx()]);
                // The instances found, their arguments one after another.
                let arity = action.params.len();
                let mut found: Vec<ObjectId> = Vec::new();
                let mut n_found = 0usize;
                let mut over = false;
                let mut stopped: Option<GroundError> = None;
                let mut calls = 0u32;
                let n_atoms = atoms.list.len();
                let mut collect = |args: &[ObjectId]| {
                    // The clock and the growing table, now and then: a join can run long.
                    calls = calls.wrapping_add(1);
                    if calls.is_multiple_of(4096)
                        && let Err(e) = ground_check(budget, raw.len() + n_found, n_atoms)
                    {
                        stopped = Some(e);
                        return false;
                    }
                    if seen.contains(&(action_id, arg_key(args))) || !numeric.holds(action, args) {
                        return true;
                    }
                    let negs_ok = action.pre.iter().all(|c| match c {
                        Condition::Lit(l) if !l.positive && !fluent[l.atom.pred.idx()] => {
                            let g = ground_args(&l.atom.args, args);
                            !static_table[l.atom.pred.idx()].contains(&g)
                        }
                        Condition::Lit(_) | Condition::Eq { .. } => true,
                    });
                    if negs_ok {
                        seen.insert((action_id, arg_key(args)));
                        found.extend_from_slice(args);
                        n_found += 1;
                        if raw.len() + n_found > max_ops {
                            over = true;
                            return false;
                        }
                    }
                    true
                };
                if goal_driven {
                    for add in &adds {
                        let mut with_goal: Vec<JoinAtom> = Vec::with_capacity(base.len() + 1);
                        with_goal.push(JoinAtom {
                            args: &add.args,
                            table: &goal_table[add.pred.idx()],
                        });
                        with_goal.extend(base.iter().map(|j| JoinAtom {
                            args: j.args,
                            table: j.table,
                        }));
                        if !join(&spec, &with_goal, &mut collect) {
                            break;
                        }
                    }
                } else {
                    join(&spec, &base, &mut collect);
                }
                if let Some(e) = stopped {
                    return Err(e);
                }
                if over {
                    return Err(GroundError::TooLarge {
                        ops: raw.len() + n_found,
                        limit: max_ops,
                    });
                }
                drop(base);
                ground_check(budget, raw.len() + n_found, atoms.list.len())?;
                // Preconditions, negative preconditions, adds, deletes of one instance.
                let mut bufs: [Vec<AtomId>; 4] = Default::default();
                for k in 0..n_found {
                    let args = found.get(k * arity..(k + 1) * arity).unwrap_or(&[]);
                    // Interning a million operators' atoms takes seconds: the clock, now and then.
                    if k % 4096 == 4095 {
                        ground_check(budget, raw.len(), atoms.list.len())?;
                    }
                    // Interned in the schema's order (fact ids follow it), laid out by kind.
                    for b in bufs.iter_mut() {
                        b.clear();
                    }
                    for c in &action.pre {
                        if let Condition::Lit(l) = c
                            && fluent[l.atom.pred.idx()]
                        {
                            let id = atoms.intern(l.atom.pred, ground_args(&l.atom.args, args));
                            bufs[usize::from(!l.positive)].push(id);
                        }
                    }
                    for e in &action.eff {
                        let g = ground_args(&e.atom.args, args);
                        if e.positive {
                            reached[e.atom.pred.idx()].insert(g.clone());
                            bufs[2].push(atoms.intern(e.atom.pred, g));
                        } else {
                            bufs[3].push(atoms.intern(e.atom.pred, g));
                        }
                    }
                    let mut lits = Vec::with_capacity(bufs.iter().map(Vec::len).sum());
                    for b in &bufs {
                        lits.extend_from_slice(b);
                    }
                    let op = RawOp {
                        action: action_id,
                        args: args.to_vec(),
                        lits,
                        n_pre: bufs[0].len() as u32,
                        n_neg: bufs[1].len() as u32,
                        n_add: bufs[2].len() as u32,
                    };
                    raw.push(op);
                }
            }
            if raw.len() == before {
                break;
            }
        }
        for &o in &run.objects {
            if let Some(a) = allow.get_mut(o.idx()) {
                *a = false;
            }
        }
    }
    ground_check(budget, raw.len(), atoms.list.len())?;
    let mut task = compile(program, &atoms, &raw, &init_atoms, &fluent, budget)?;
    task.partial = scope != Scope::Full;
    Ok(task)
}

fn ground_args(terms: &[Term], args: &[ObjectId]) -> Vec<ObjectId> {
    terms
        .iter()
        .map(|t| match *t {
            Term::Object(o) => o,
            Term::Param(i) => args.get(i as usize).copied().unwrap_or(ObjectId(0)),
        })
        .collect()
}

/// Removes repeats, keeping first occurrences in place (preconditions keep schema order,
/// which the landmark analysis relies on).
fn ordered_dedup(v: Vec<u32>) -> Vec<u32> {
    let mut out: Vec<u32> = Vec::with_capacity(v.len());
    for x in v {
        if !out.contains(&x) {
            out.push(x);
        }
    }
    out
}

fn sorted_dedup(mut v: Vec<u32>) -> Vec<u32> {
    v.sort_unstable();
    v.dedup();
    v
}

/// An operator over pre-renumbering fact ids: (raw index, pre, add, del).
type StripsOp = (usize, Vec<u32>, Vec<u32>, Vec<u32>);

/// Complement facts, the STRIPS operators, reachability and relevance pruning, renumbering.
fn compile(
    program: &Program,
    atoms: &Atoms,
    raw: &[RawOp],
    init_atoms: &[AtomId],
    fluent: &[bool],
    budget: &Budget,
) -> Result<Task, GroundError> {
    // Compiling two million operators takes seconds too: the clock every 64k of them.
    let tick = |i: usize| -> Result<(), GroundError> {
        if i % 65536 == 65535 {
            budget.check().map_err(|limit| GroundError::Limit {
                limit,
                ops: raw.len(),
            })?;
        }
        Ok(())
    };
    let prob = &program.problem;
    let dom = &program.domain;
    let n_atoms = atoms.list.len();
    // Fact ids before renumbering: atom i is fact i; the complement of atom i is n_atoms + slot.
    let mut neg_slot: HashMap<AtomId, u32> = HashMap::default();
    let mut neg_order: Vec<AtomId> = Vec::new();
    let mut need_neg = |a: AtomId, neg_slot: &mut HashMap<AtomId, u32>| -> u32 {
        if let Some(&s) = neg_slot.get(&a) {
            return n_atoms as u32 + s;
        }
        let s = neg_order.len() as u32;
        neg_order.push(a);
        neg_slot.insert(a, s);
        n_atoms as u32 + s
    };
    for op in raw {
        for &a in op.neg_pre() {
            need_neg(a, &mut neg_slot);
        }
    }
    // Goals: fluent atoms (or complements); statics folded, false ones kept as facts no one adds.
    let mut extra_facts: Vec<Fact> = Vec::new();
    let mut goal_old: Vec<(u32, usize)> = Vec::new();
    let static_init: HashSet<(PredId, &[ObjectId])> = prob
        .init
        .iter()
        .filter(|a| !fluent[a.pred.idx()])
        .map(|a| (a.pred, a.args.as_slice()))
        .collect();
    let mut pending_static: Vec<(Fact, usize)> = Vec::new();
    for (gi, g) in prob.goal.iter().enumerate() {
        let p = g.atom.pred;
        if fluent[p.idx()] {
            let a = atoms.get(p, &g.atom.args);
            if let Some(a) = a {
                let id = if g.positive {
                    a
                } else {
                    need_neg(a, &mut neg_slot)
                };
                goal_old.push((id, gi));
            }
        } else {
            let holds = static_init.contains(&(p, g.atom.args.as_slice())) == g.positive;
            if !holds {
                pending_static.push((
                    Fact {
                        pred: p,
                        args: g.atom.args.clone(),
                        negated: !g.positive,
                    },
                    gi,
                ));
            }
        }
    }
    let n_old = n_atoms + neg_order.len();
    for (fact, gi) in pending_static {
        goal_old.push(((n_old + extra_facts.len()) as u32, gi));
        extra_facts.push(fact);
    }
    let n_total = n_old + extra_facts.len();

    // STRIPS operators over old ids.
    let neg_of = |a: AtomId| neg_slot.get(&a).map(|s| n_atoms as u32 + s);
    let mut ops: Vec<StripsOp> = Vec::with_capacity(raw.len());
    for (ri, op) in raw.iter().enumerate() {
        tick(ri)?;
        let mut pre: Vec<u32> = op.pre().to_vec();
        pre.extend(op.neg_pre().iter().filter_map(|&a| neg_of(a)));
        let add_set: &[AtomId] = op.add();
        let mut add: Vec<u32> = op.add().to_vec();
        let mut del: Vec<u32> = op
            .del()
            .iter()
            .copied()
            .filter(|a| !add_set.contains(a))
            .collect();
        let del_atoms = del.clone();
        add.extend(del_atoms.iter().filter_map(|&a| neg_of(a)));
        del.extend(op.add().iter().filter_map(|&a| neg_of(a)));
        ops.push((ri, ordered_dedup(pre), sorted_dedup(add), sorted_dedup(del)));
    }
    let init_set: HashSet<AtomId> = init_atoms.iter().copied().collect();
    let mut init_old: Vec<u32> = init_atoms.to_vec();
    for (s, &a) in neg_order.iter().enumerate() {
        if !init_set.contains(&a) {
            init_old.push(n_atoms as u32 + s as u32);
        }
    }
    let init_old = sorted_dedup(init_old);

    // Forward relaxed reachability.
    let mut reach = vec![false; n_total];
    let mut users: Vec<Vec<u32>> = vec![Vec::new(); n_total];
    let mut missing: Vec<usize> = Vec::with_capacity(ops.len());
    for (oi, (_, pre, _, _)) in ops.iter().enumerate() {
        missing.push(pre.len());
        for &p in pre {
            users[p as usize].push(oi as u32);
        }
    }
    let mut queue: Vec<u32> = Vec::new();
    let mut op_reached = vec![false; ops.len()];
    for &f in &init_old {
        reach[f as usize] = true;
        queue.push(f);
    }
    let mut ready: Vec<usize> = (0..ops.len()).filter(|&o| missing[o] == 0).collect();
    loop {
        while let Some(f) = queue.pop() {
            for &o in &users[f as usize] {
                let m = &mut missing[o as usize];
                *m -= 1;
                if *m == 0 {
                    ready.push(o as usize);
                }
            }
        }
        let Some(o) = ready.pop() else { break };
        tick(o)?;
        if op_reached[o] {
            continue;
        }
        op_reached[o] = true;
        for &f in &ops[o].2 {
            if !reach[f as usize] {
                reach[f as usize] = true;
                queue.push(f);
            }
        }
    }

    // Backward relevance from the goals.
    let mut achievers: Vec<Vec<u32>> = vec![Vec::new(); n_total];
    for (oi, (_, _, add, _)) in ops.iter().enumerate() {
        if op_reached[oi] {
            for &f in add {
                achievers[f as usize].push(oi as u32);
            }
        }
    }
    let mut relevant = vec![false; n_total];
    let mut op_relevant = vec![false; ops.len()];
    let mut stack: Vec<u32> = Vec::new();
    for &(g, _) in &goal_old {
        if !relevant[g as usize] {
            relevant[g as usize] = true;
            stack.push(g);
        }
    }
    while let Some(f) = stack.pop() {
        for &o in &achievers[f as usize] {
            if !op_relevant[o as usize] {
                op_relevant[o as usize] = true;
                for &p in &ops[o as usize].1 {
                    if !relevant[p as usize] {
                        relevant[p as usize] = true;
                        stack.push(p);
                    }
                }
            }
        }
    }

    // Renumber: kept facts in old-id order (goal atoms were interned first).
    let mut new_id = vec![u32::MAX; n_total];
    let mut facts: Vec<Fact> = Vec::new();
    for old in 0..n_total {
        if !relevant[old] {
            continue;
        }
        new_id[old] = facts.len() as u32;
        let fact = if old < n_atoms {
            let (pred, args) = &atoms.list[old];
            Fact {
                pred: *pred,
                args: args.clone(),
                negated: false,
            }
        } else if old < n_old {
            let (pred, args) = &atoms.list[neg_order[old - n_atoms] as usize];
            Fact {
                pred: *pred,
                args: args.clone(),
                negated: true,
            }
        } else {
            extra_facts[old - n_old].clone()
        };
        facts.push(fact);
    }
    let map = |v: &[u32]| -> Vec<FactId> {
        v.iter()
            .filter_map(|&f| {
                new_id
                    .get(f as usize)
                    .copied()
                    .filter(|&n| n != u32::MAX)
                    .map(FactId)
            })
            .collect()
    };
    let mut task_ops: Vec<Operator> = Vec::new();
    for (oi, (ri, pre, add, del)) in ops.iter().enumerate() {
        tick(oi)?;
        if !op_relevant[oi] {
            continue;
        }
        let r = &raw[*ri];
        let action = dom.action(r.action);
        let mut resources: Vec<ObjectId> = action
            .uses
            .iter()
            .filter_map(|&u| r.args.get(u as usize).copied())
            .collect();
        resources.sort_unstable();
        resources.dedup();
        task_ops.push(Operator {
            action: r.action,
            args: r.args.clone(),
            pre: map(pre),
            add: map(add),
            del: map(del),
            resources,
        });
    }
    let mut goal = Vec::new();
    let mut goal_src = Vec::new();
    for &(g, gi) in &goal_old {
        let id = FactId(new_id[g as usize]);
        if !goal.contains(&id) {
            goal.push(id);
            goal_src.push(gi);
        }
    }
    Ok(Task {
        facts,
        ops: task_ops,
        init: map(&init_old),
        goal,
        goal_src,
        partial: false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn welding(problem: &str) -> Program {
        let attrs: &[lang::AttrRule] = {
            use lang::{AttrRule, AttrShape};
            include!("../../stdlib/src/prelude/welding_attrs.rs.in")
        };
        let preludes = [lang::Prelude {
            path: "std::welding",
            text: include_str!("../../stdlib/src/prelude/welding.asm"),
            attrs,
        }];
        let mut db = lang::SourceDb::new();
        let file = db.add("t.asm", problem);
        match lang::compile(&mut db, file, &preludes).program {
            Some(p) => p,
            None => panic!("does not compile"),
        }
    }

    fn rule_names(p: &Program) -> Vec<String> {
        p.domain
            .rules
            .iter()
            .map(|r| p.domain.preds[r.pred.idx()].name.clone())
            .collect()
    }

    #[test]
    fn only_the_rules_a_goal_can_need_are_kept() {
        let corner = welding(
            "use std::welding;\nproblem p: welding { objects { arm: robot { base: [0, 0], reach: 900 }; \
             tray: container { at: [0, 300] }; fa: fastener { at: [0, 0], angle: 0 }; \
             fb: fastener { at: [150, 150], angle: 90 }; a, b: tube { length: 300, diameter: 25 }; } \
             init { in(a, tray), in(b, tray), empty(fa), empty(fb); } goal { corner90(a, b); } }",
        );
        assert_eq!(
            rule_names(&corner),
            ["reach", "corner90_at", "tee_at", "butt_at"]
        );
        // A corner needs reach and corner90_at; tee_at and butt_at feed only the welds of
        // other joints, which the relevance pruning drops.
        assert_eq!(rule_names(&rules_needed(&corner)), ["reach", "corner90_at"]);
        let tee = welding(
            "use std::welding;\nproblem p: welding { objects { arm: robot { base: [0, 0], reach: 900 }; \
             tray: container { at: [0, 300] }; fa, fb: fastener { at: [0, 0], angle: 0 }; \
             a, b: tube { length: 300, diameter: 25 }; } \
             init { in(a, tray), in(b, tray), empty(fa), empty(fb); } goal { tee(a, b), butt(a, b); } }",
        );
        assert_eq!(
            rule_names(&rules_needed(&tee)),
            ["reach", "tee_at", "butt_at"]
        );
    }
}
