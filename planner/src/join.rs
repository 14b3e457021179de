//! Instantiating one action schema by joining its positive atoms against tables of ground
//! tuples, most selective atom first: never the cartesian product of the parameter types.
//! Knows nothing of which tables are static or reachable; the grounder decides that.

use crate::fxhash::{FxHashMap, FxHashSet};
use lang::model::{ObjectId, Term};

/// An action instance's arguments as a set key: inline up to seven objects (no allocation).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum ArgKey {
    Inline(u8, [u32; 7]),
    Heap(Box<[ObjectId]>),
}

pub fn arg_key(args: &[ObjectId]) -> ArgKey {
    if args.len() <= 7 {
        let mut a = [0u32; 7];
        for (slot, o) in a.iter_mut().zip(args) {
            *slot = o.0;
        }
        ArgKey::Inline(args.len() as u8, a)
    } else {
        ArgKey::Heap(args.into())
    }
}

/// The ground argument tuples of one predicate, with an index per (position, object).
#[derive(Debug, Default, Clone)]
pub struct AtomTable {
    pub tuples: Vec<Vec<ObjectId>>,
    set: FxHashSet<ArgKey>,
    index: FxHashMap<(u32, ObjectId), Vec<u32>>,
}

impl AtomTable {
    /// Adds a tuple; false when it was already there.
    pub fn insert(&mut self, args: Vec<ObjectId>) -> bool {
        let key = arg_key(&args);
        if self.set.contains(&key) {
            return false;
        }
        let at = self.tuples.len() as u32;
        for (pos, &o) in args.iter().enumerate() {
            self.index.entry((pos as u32, o)).or_default().push(at);
        }
        self.set.insert(key);
        self.tuples.push(args);
        true
    }

    pub fn contains(&self, args: &[ObjectId]) -> bool {
        self.set.contains(&arg_key(args))
    }

    pub fn len(&self) -> usize {
        self.tuples.len()
    }

    fn with(&self, pos: usize, o: ObjectId) -> &[u32] {
        self.index.get(&(pos as u32, o)).map_or(&[], Vec::as_slice)
    }
}

/// One atom to join: its argument terms and the table it must match.
pub struct JoinAtom<'a> {
    pub args: &'a [Term],
    pub table: &'a AtomTable,
}

/// `a == b` or `a != b` between two terms, checked as soon as both are bound.
#[derive(Clone, Copy, Debug)]
pub struct EqTest {
    pub a: Term,
    pub b: Term,
    pub equal: bool,
}

/// The fixed part of a join: parameter domains and equality tests.
pub struct JoinSpec<'a> {
    /// `domain[param][object]`: the object has the parameter's type.
    pub domain: &'a [&'a [bool]],
    /// Only these objects may be bound (`None`: every object), for grounding one goal
    /// group's objects at a time.
    pub allow: Option<&'a [bool]>,
    pub eqs: &'a [EqTest],
}

/// Calls `emit` once per binding of all parameters that matches every atom and equality.
/// Parameters no atom binds range over their type. Returns false when `emit` asked to stop.
pub fn join(
    spec: &JoinSpec,
    atoms: &[JoinAtom],
    emit: &mut dyn FnMut(&[ObjectId]) -> bool,
) -> bool {
    let n = spec.domain.len();
    let mut binding: Vec<Option<ObjectId>> = vec![None; n];
    let mut done = vec![false; atoms.len()];
    step(spec, atoms, &mut binding, &mut done, emit)
}

fn allowed(spec: &JoinSpec, o: ObjectId) -> bool {
    spec.allow
        .is_none_or(|a| a.get(o.idx()).copied().unwrap_or(false))
}

fn value(binding: &[Option<ObjectId>], t: Term) -> Option<ObjectId> {
    match t {
        Term::Object(o) => Some(o),
        Term::Param(i) => binding.get(i as usize).copied().flatten(),
    }
}

fn eqs_ok(spec: &JoinSpec, binding: &[Option<ObjectId>]) -> bool {
    spec.eqs
        .iter()
        .all(|e| match (value(binding, e.a), value(binding, e.b)) {
            (Some(x), Some(y)) => (x == y) == e.equal,
            _ => true,
        })
}

/// Candidate tuple indices for an atom under the current binding, and their count.
fn candidates<'t>(atom: &JoinAtom<'t>, binding: &[Option<ObjectId>]) -> Option<&'t [u32]> {
    let mut best: Option<&[u32]> = None;
    for (pos, &t) in atom.args.iter().enumerate() {
        if let Some(o) = value(binding, t) {
            let list = atom.table.with(pos, o);
            if best.is_none_or(|b| list.len() < b.len()) {
                best = Some(list);
            }
        }
    }
    best
}

fn step(
    spec: &JoinSpec,
    atoms: &[JoinAtom],
    binding: &mut Vec<Option<ObjectId>>,
    done: &mut Vec<bool>,
    emit: &mut dyn FnMut(&[ObjectId]) -> bool,
) -> bool {
    // Pick the not-yet-joined atom with the fewest candidate tuples; a fully bound atom is
    // a single membership test.
    let mut pick: Option<(usize, usize)> = None;
    for (ai, atom) in atoms.iter().enumerate() {
        if done.get(ai).copied().unwrap_or(true) {
            continue;
        }
        let mut buf = [ObjectId(0); 8];
        let all_bound = atom.args.len() <= 8
            && atom
                .args
                .iter()
                .zip(buf.iter_mut())
                .all(|(&t, slot)| match value(binding, t) {
                    Some(o) => {
                        *slot = o;
                        true
                    }
                    None => false,
                });
        if all_bound {
            if !atom.table.contains(&buf[..atom.args.len()]) {
                return true;
            }
            if let Some(d) = done.get_mut(ai) {
                *d = true;
            }
            let more = step(spec, atoms, binding, done, emit);
            if let Some(d) = done.get_mut(ai) {
                *d = false;
            }
            return more;
        }
        let cost = candidates(atom, binding).map_or(atom.table.len(), <[u32]>::len);
        if pick.is_none_or(|(_, c)| cost < c) {
            pick = Some((ai, cost));
        }
    }
    let Some((ai, _)) = pick else {
        return enumerate_free(spec, binding, 0, emit);
    };
    let Some(atom) = atoms.get(ai) else {
        return true;
    };
    if let Some(d) = done.get_mut(ai) {
        *d = true;
    }
    let all: Vec<u32>;
    let list: &[u32] = match candidates(atom, binding) {
        Some(l) => l,
        None => {
            all = (0..atom.table.len() as u32).collect();
            &all
        }
    };
    let mut newly: Vec<usize> = Vec::with_capacity(atom.args.len());
    let mut keep_going = true;
    for &ti in list {
        let Some(tuple) = atom.table.tuples.get(ti as usize) else {
            continue;
        };
        newly.clear();
        let mut ok = tuple.len() == atom.args.len();
        for (&t, &o) in atom.args.iter().zip(tuple) {
            if !ok {
                break;
            }
            match t {
                Term::Object(c) => ok = c == o,
                Term::Param(p) => {
                    let p = p as usize;
                    match binding.get(p).copied().flatten() {
                        Some(b) => ok = b == o,
                        None => {
                            let typed = spec
                                .domain
                                .get(p)
                                .and_then(|d| d.get(o.idx()))
                                .copied()
                                .unwrap_or(false)
                                && allowed(spec, o);
                            if typed {
                                if let Some(slot) = binding.get_mut(p) {
                                    *slot = Some(o);
                                }
                                newly.push(p);
                            } else {
                                ok = false;
                            }
                        }
                    }
                }
            }
        }
        if ok && eqs_ok(spec, binding) && !step(spec, atoms, binding, done, emit) {
            keep_going = false;
        }
        for &p in &newly {
            if let Some(slot) = binding.get_mut(p) {
                *slot = None;
            }
        }
        if !keep_going {
            break;
        }
    }
    if let Some(d) = done.get_mut(ai) {
        *d = false;
    }
    keep_going
}

/// Binds the parameters no atom mentions, each over its type, then emits.
fn enumerate_free(
    spec: &JoinSpec,
    binding: &mut Vec<Option<ObjectId>>,
    from: usize,
    emit: &mut dyn FnMut(&[ObjectId]) -> bool,
) -> bool {
    let Some(p) = (from..binding.len()).find(|&p| binding.get(p).copied().flatten().is_none())
    else {
        let args: Vec<ObjectId> = binding.iter().map(|b| b.unwrap_or(ObjectId(0))).collect();
        return emit(&args);
    };
    let domain = spec.domain.get(p).copied().unwrap_or(&[]);
    for (oi, &typed) in domain.iter().enumerate() {
        if !typed || !allowed(spec, ObjectId(oi as u32)) {
            continue;
        }
        if let Some(slot) = binding.get_mut(p) {
            *slot = Some(ObjectId(oi as u32));
        }
        if eqs_ok(spec, binding) && !enumerate_free(spec, binding, p + 1, emit) {
            if let Some(slot) = binding.get_mut(p) {
                *slot = None;
            }
            return false;
        }
    }
    if let Some(slot) = binding.get_mut(p) {
        *slot = None;
    }
    true
}
