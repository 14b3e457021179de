//! Plan post-processing after a satisficing search (Nakhost & Müller, ICAPS 2010): plan
//! neighbourhood graph search (breadth-first around every state the plan visits, then the
//! shortest path from the initial state to a goal state in that graph) and greedy action
//! elimination (drop an action and every later one that no longer applies while the goal
//! still holds), then re-packing into parallel steps. Bounded by counted work (states
//! expanded, operator applications) and memory, never by wall-clock slices, so the answer is
//! the same on every machine; the clock and Ctrl-C may only stop it early, keeping the best
//! plan so far. A result is kept only when it has fewer actions and no more steps.
//! Knows nothing of the engine that found the plan.

use crate::bits::BitSet;
use crate::budget::Budget;
use crate::fxhash::FxHasher;
use crate::pack::pack;
use crate::task::{OpId, Plan, Task};
use crate::validate::validate;
use std::collections::VecDeque;
use std::hash::Hasher;

/// States the neighbourhood graph may hold over all rounds of one call.
pub const MAX_STATES: usize = 400_000;
/// Bytes of states the neighbourhood graph may hold (less when the budget says so).
const MAX_STATE_BYTES: usize = 128 << 20;

/// Counted work: deterministic, unlike a time slice.
struct Work {
    left: usize,
    words: usize,
}

impl Work {
    fn spend(&mut self, n: usize) {
        self.left = self.left.saturating_sub(n);
    }
}

/// A plan no longer than `plan` in actions or steps, as short as the budget finds.
pub fn shorten(task: &Task, plan: &Plan) -> Plan {
    let opts = crate::vocab::Options::default();
    shorten_within(task, plan, &Budget::new(&opts), opts.work.postprocess)
}

/// [`shorten`] under a budget: the clock and cancel flag stop it early, the memory bound
/// caps the neighbourhood graph, and `work` (words of state touched: a state copy costs its
/// length in words, an applicability test its precondition count) bounds the effort.
pub fn shorten_within(task: &Task, plan: &Plan, budget: &Budget, work: u64) -> Plan {
    let mut best = plan.clone();
    let succ = Successors::new(task);
    let mut seq = plan.linearize();
    let mut per_state = 16usize;
    let words = task.facts.len().div_ceil(64).max(1);
    let mut work = Work {
        left: usize::try_from(work).unwrap_or(usize::MAX),
        words: words + 4,
    };
    // Its words in the arena, its chain link and hash slot, its edge list and flags.
    let state_bytes = words * 8 + 80;
    let max_states = MAX_STATES
        .min(MAX_STATE_BYTES / state_bytes)
        .min(budget.max_bytes / 4 / state_bytes);
    loop {
        let before = seq.len();
        seq = eliminate_within(task, &seq, &mut work);
        // A graph that filled its room (or never ran) makes a wider one pointless.
        let mut used = max_states;
        if work.left > 0
            && let Some((found, n)) =
                neighbourhood(task, &succ, &seq, per_state, max_states, budget, &mut work)
        {
            used = n;
            if found.len() < seq.len() {
                seq = eliminate_within(task, &found, &mut work);
            }
        }
        let packed = pack(task, &seq);
        if validate(task, &packed).is_ok()
            && packed.n_actions() < best.n_actions()
            && packed.steps.len() <= plan.steps.len()
        {
            best = packed;
        }
        if used >= max_states || work.left == 0 || budget.check().is_err() {
            break;
        }
        // No gain at this width: look wider.
        if seq.len() >= before {
            per_state *= 4;
            if per_state > max_states {
                break;
            }
        }
    }
    best
}

fn initial(task: &Task) -> BitSet {
    let mut s = BitSet::new(task.facts.len());
    for f in &task.init {
        s.insert(f.idx());
    }
    s
}

fn applies(task: &Task, s: &BitSet, o: OpId) -> bool {
    task.op(o).pre.iter().all(|p| s.contains(p.idx()))
}

fn goal_holds(task: &Task, s: &BitSet) -> bool {
    task.goal.iter().all(|g| s.contains(g.idx()))
}

/// Greedy action elimination, one pass: drop each action in turn, with every later action
/// that no longer applies, whenever the goal still holds without them.
pub fn eliminate(task: &Task, seq: &[OpId]) -> Vec<OpId> {
    let mut work = Work {
        left: usize::try_from(crate::vocab::WorkBudgets::default().postprocess)
            .unwrap_or(usize::MAX),
        words: task.facts.len().div_ceil(64) + 4,
    };
    eliminate_within(task, seq, &mut work)
}

fn eliminate_within(task: &Task, seq: &[OpId], work: &mut Work) -> Vec<OpId> {
    let mut plan = seq.to_vec();
    let mut i = 0usize;
    // The state before plan[i].
    let mut prefix = initial(task);
    while i < plan.len() && work.left > 0 {
        let mut s = prefix.clone();
        let mut keep: Vec<bool> = vec![true; plan.len()];
        keep[i] = false;
        for (j, &o) in plan.iter().enumerate().skip(i + 1) {
            work.spend(task.op(o).pre.len() + 1);
            if applies(task, &s, o) {
                apply_in_place(task, &mut s, o);
            } else {
                keep[j] = false;
            }
        }
        if goal_holds(task, &s) {
            plan = plan
                .iter()
                .zip(&keep)
                .filter(|&(_, &k)| k)
                .map(|(&o, _)| o)
                .collect();
        } else {
            apply_in_place(task, &mut prefix, plan[i]);
            i += 1;
        }
    }
    plan
}

fn apply_in_place(task: &Task, s: &mut BitSet, o: OpId) {
    let op = task.op(o);
    for d in &op.del {
        s.remove(d.idx());
    }
    for a in &op.add {
        s.insert(a.idx());
    }
}

/// For each fact, the operators whose first precondition it is; and those with none.
struct Successors {
    by_first: Vec<Vec<OpId>>,
    free: Vec<OpId>,
}

impl Successors {
    fn new(task: &Task) -> Successors {
        let mut by_first: Vec<Vec<OpId>> = vec![Vec::new(); task.facts.len()];
        let mut free = Vec::new();
        for (oi, op) in task.ops.iter().enumerate() {
            match op.pre.first() {
                Some(p) => by_first[p.idx()].push(OpId(oi as u32)),
                None => free.push(OpId(oi as u32)),
            }
        }
        Successors { by_first, free }
    }

    fn of(&self, task: &Task, s: &[u64], out: &mut Vec<OpId>, work: &mut Work) {
        out.clear();
        out.extend(self.free.iter().copied());
        for (wi, &w) in s.iter().enumerate() {
            let mut w = w;
            while w != 0 {
                let f = wi * 64 + w.trailing_zeros() as usize;
                w &= w - 1;
                let Some(users) = self.by_first.get(f) else {
                    continue;
                };
                work.spend(users.len() + 1);
                for &o in users {
                    if task.op(o).pre.iter().all(|p| has(s, p.idx())) {
                        out.push(o);
                    }
                }
            }
        }
        out.sort_unstable();
    }
}

fn has(s: &[u64], i: usize) -> bool {
    s.get(i / 64).is_some_and(|w| w & (1u64 << (i % 64)) != 0)
}

/// The neighbourhood graph's states, one flat arena of words, interned through an Fx hash
/// in an open-addressing table of ids: no allocation per state (hashing and allocating
/// boxed bitsets cost more than the search itself).
struct Arena {
    words: usize,
    data: Vec<u64>,
    /// State ids by hash, linear probing, `NONE` where empty; a power of two long, at most
    /// half full.
    slots: Vec<u32>,
    len: usize,
}

const NONE: u32 = u32::MAX;

impl Arena {
    fn new(words: usize) -> Arena {
        Arena {
            words,
            data: Vec::new(),
            slots: vec![NONE; 1024],
            len: 0,
        }
    }

    fn len(&self) -> usize {
        self.len
    }

    fn get(&self, id: u32) -> &[u64] {
        let at = id as usize * self.words;
        &self.data[at..at + self.words]
    }

    fn hash(state: &[u64]) -> usize {
        let mut h = FxHasher::default();
        for &w in state {
            h.write_u64(w);
        }
        // The Fx product's low bits depend only on the words' low bits: mix them in (the
        // finaliser of MurmurHash3) before the table takes the low bits.
        let mut x = h.finish();
        x ^= x >> 33;
        x = x.wrapping_mul(0xff51_afd7_ed55_8ccd);
        x ^= x >> 33;
        x as usize
    }

    /// The id of the state in `scratch`, adding it when new; `true` when it was new.
    fn intern(&mut self, scratch: &[u64]) -> (u32, bool) {
        let mask = self.slots.len() - 1;
        let mut at = Self::hash(scratch) & mask;
        loop {
            let id = self.slots[at];
            if id == NONE {
                break;
            }
            if self.get(id) == scratch {
                return (id, false);
            }
            at = (at + 1) & mask;
        }
        let id = self.len as u32;
        self.data.extend_from_slice(scratch);
        self.slots[at] = id;
        self.len += 1;
        if self.len * 2 > self.slots.len() {
            self.grow();
        }
        (id, true)
    }

    /// Doubles the table and re-inserts every id.
    fn grow(&mut self) {
        let n = self.slots.len() * 2;
        let mask = n - 1;
        let mut slots = vec![NONE; n];
        for id in 0..self.len as u32 {
            let mut at = Self::hash(self.get(id)) & mask;
            while slots[at] != NONE {
                at = (at + 1) & mask;
            }
            slots[at] = id;
        }
        self.slots = slots;
    }

    /// The state `id` with operator `o` applied, into `scratch`.
    fn successor(&self, task: &Task, id: u32, o: OpId, scratch: &mut Vec<u64>) {
        scratch.clear();
        scratch.extend_from_slice(self.get(id));
        let op = task.op(o);
        for d in &op.del {
            if let Some(w) = scratch.get_mut(d.idx() / 64) {
                *w &= !(1u64 << (d.idx() % 64));
            }
        }
        for a in &op.add {
            if let Some(w) = scratch.get_mut(a.idx() / 64) {
                *w |= 1u64 << (a.idx() % 64);
            }
        }
    }
}

/// Plan neighbourhood graph search: breadth-first from every state of `seq`, `per_state` new
/// states each and at most `room` in all, then a shortest path from the initial state to a
/// goal state. `None` when a limit stopped it; otherwise the path and the states it held.
fn neighbourhood(
    task: &Task,
    succ: &Successors,
    seq: &[OpId],
    per_state: usize,
    room: usize,
    budget: &Budget,
    work: &mut Work,
) -> Option<(Vec<OpId>, usize)> {
    let words = task.facts.len().div_ceil(64).max(1);
    let mut states = Arena::new(words);
    // The plan's own edges, by state of its trajectory (its states come first, from id 0).
    let mut plan_edges: Vec<Vec<(u32, OpId)>> = Vec::new();
    // Each expanded state's edges, one run `from..to` of `flat` (a state is expanded once).
    let mut flat: Vec<(u32, OpId)> = Vec::new();
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let mut expanded: Vec<bool> = Vec::new();
    let mut scratch: Vec<u64> = initial(task).words().to_vec();
    scratch.resize(words, 0);
    // The plan's own trajectory.
    let (start, _) = states.intern(&scratch);
    plan_edges.push(Vec::new());
    runs.push((0, 0));
    expanded.push(false);
    let mut trajectory = vec![start];
    for &o in seq {
        let last = trajectory[trajectory.len() - 1];
        work.spend(work.words);
        states.successor(task, last, o, &mut scratch);
        let (id, new) = states.intern(&scratch);
        if new {
            plan_edges.push(Vec::new());
            runs.push((0, 0));
            expanded.push(false);
        }
        // The plan's own edges, whether or not its states get expanded.
        plan_edges[last as usize].push((id, o));
        trajectory.push(id);
    }
    if states.len() >= room {
        return None;
    }
    let mut buf = Vec::new();
    'roots: for &root in &trajectory {
        budget.check().ok()?;
        let mut queue: VecDeque<u32> = VecDeque::from([root]);
        let mut fresh = 0usize;
        while let Some(sid) = queue.pop_front() {
            if expanded[sid as usize] {
                continue;
            }
            expanded[sid as usize] = true;
            succ.of(task, states.get(sid), &mut buf, work);
            let run_start = flat.len();
            for &o in &buf {
                // Checked per successor: one state of a large task can have 10⁵ of them.
                if states.len() >= room || work.left == 0 {
                    runs[sid as usize] = (run_start, flat.len());
                    break 'roots;
                }
                work.spend(work.words);
                states.successor(task, sid, o, &mut scratch);
                let (cid, new) = states.intern(&scratch);
                if new {
                    runs.push((0, 0));
                    expanded.push(false);
                    fresh += 1;
                    queue.push_back(cid);
                }
                flat.push((cid, o));
            }
            runs[sid as usize] = (run_start, flat.len());
            if states.len() >= room || work.left == 0 {
                break 'roots;
            }
            if fresh >= per_state {
                break;
            }
        }
    }
    // Breadth-first shortest path over the graph (unit costs).
    let n = states.len();
    let mut parent: Vec<Option<(u32, OpId)>> = vec![None; n];
    let mut seen = vec![false; n];
    seen[start as usize] = true;
    let mut queue = VecDeque::from([start]);
    while let Some(sid) = queue.pop_front() {
        if task.goal.iter().all(|g| has(states.get(sid), g.idx())) {
            let mut path = Vec::new();
            let mut cur = sid;
            while let Some((p, o)) = parent[cur as usize] {
                path.push(o);
                cur = p;
            }
            path.reverse();
            return Some((path, n));
        }
        let (from, to) = runs[sid as usize];
        let own = plan_edges.get(sid as usize).map_or(&[][..], Vec::as_slice);
        let expansion = &flat[from..to];
        for &(cid, o) in own.iter().chain(expansion) {
            if !seen[cid as usize] {
                seen[cid as usize] = true;
                parent[cid as usize] = Some((sid, o));
                queue.push_back(cid);
            }
        }
    }
    Some((seq.to_vec(), n))
}
