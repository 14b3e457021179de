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
use crate::pack::pack;
use crate::task::apply;
use crate::task::{OpId, Plan, Task};
use crate::validate::validate;
use std::collections::{HashMap, VecDeque};

/// States the neighbourhood graph may hold over all rounds of one call.
pub const MAX_STATES: usize = 400_000;
/// Bytes of states the neighbourhood graph may hold (less when the budget says so).
const MAX_STATE_BYTES: usize = 128 << 20;
/// Work one call may spend, in words of state touched (a state copy costs its length in
/// words, an applicability test its precondition count): a few hundred milliseconds.
pub const WORK: usize = 400_000_000;

/// Counted work: deterministic, unlike a time slice.
struct Work {
    left: usize,
    words: usize,
}

impl Work {
    fn spend(&mut self, n: usize) -> bool {
        self.left = self.left.saturating_sub(n);
        self.left > 0
    }

    fn apply(&mut self, task: &Task, s: &BitSet, o: OpId) -> BitSet {
        self.spend(self.words);
        apply(task, s, &[o])
    }
}

/// A plan no longer than `plan` in actions or steps, as short as the budget finds.
pub fn shorten(task: &Task, plan: &Plan) -> Plan {
    shorten_within(task, plan, &Budget::new(&crate::vocab::Options::default()))
}

/// [`shorten`] under a budget: the clock and cancel flag stop it early, the memory bound
/// caps the neighbourhood graph.
pub fn shorten_within(task: &Task, plan: &Plan, budget: &Budget) -> Plan {
    let mut best = plan.clone();
    let mut seq = plan.linearize();
    let mut per_state = 16usize;
    let words = task.facts.len().div_ceil(64).max(1);
    let mut work = Work {
        left: WORK,
        words: words + 4,
    };
    let state_bytes = words * 8 * 2 + 96;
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
                neighbourhood(task, &seq, per_state, max_states, budget, &mut work)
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
        left: WORK,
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

    fn of(&self, task: &Task, s: &BitSet, out: &mut Vec<OpId>, work: &mut Work) {
        out.clear();
        out.extend(self.free.iter().copied());
        for f in s.iter() {
            work.spend(self.by_first[f].len() + 1);
            for &o in &self.by_first[f] {
                if applies(task, s, o) {
                    out.push(o);
                }
            }
        }
        out.sort_unstable();
    }
}

/// Plan neighbourhood graph search: breadth-first from every state of `seq`, `per_state` new
/// states each and at most `room` in all, then a shortest path from the initial state to a
/// goal state. `None` when a limit stopped it; otherwise the path and the states it held.
fn neighbourhood(
    task: &Task,
    seq: &[OpId],
    per_state: usize,
    room: usize,
    budget: &Budget,
    work: &mut Work,
) -> Option<(Vec<OpId>, usize)> {
    let succ = Successors::new(task);
    let mut ids: HashMap<BitSet, u32> = HashMap::new();
    let mut states: Vec<BitSet> = Vec::new();
    let mut edges: Vec<Vec<(u32, OpId)>> = Vec::new();
    let mut expanded: Vec<bool> = Vec::new();
    let mut intern = |s: BitSet,
                      states: &mut Vec<BitSet>,
                      edges: &mut Vec<Vec<(u32, OpId)>>,
                      expanded: &mut Vec<bool>|
     -> u32 {
        if let Some(&id) = ids.get(&s) {
            return id;
        }
        let id = states.len() as u32;
        ids.insert(s.clone(), id);
        states.push(s);
        edges.push(Vec::new());
        expanded.push(false);
        id
    };
    // The plan's own trajectory.
    let mut trajectory = vec![intern(
        initial(task),
        &mut states,
        &mut edges,
        &mut expanded,
    )];
    for &o in seq {
        let last = trajectory[trajectory.len() - 1];
        let next = work.apply(task, &states[last as usize], o);
        let id = intern(next, &mut states, &mut edges, &mut expanded);
        // The plan's own edges, whether or not its states get expanded.
        edges[last as usize].push((id, o));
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
            succ.of(task, &states[sid as usize], &mut buf, work);
            for &o in &buf {
                let child = work.apply(task, &states[sid as usize], o);
                let n0 = states.len();
                let cid = intern(child, &mut states, &mut edges, &mut expanded);
                edges[sid as usize].push((cid, o));
                if states.len() > n0 {
                    fresh += 1;
                    queue.push_back(cid);
                }
            }
            if states.len() >= room || work.left == 0 {
                break 'roots;
            }
            if fresh >= per_state {
                break;
            }
        }
    }
    // Breadth-first shortest path over the graph (unit costs).
    let mut parent: Vec<Option<(u32, OpId)>> = vec![None; states.len()];
    let mut seen = vec![false; states.len()];
    let start = trajectory[0];
    seen[start as usize] = true;
    let mut queue = VecDeque::from([start]);
    while let Some(sid) = queue.pop_front() {
        if goal_holds(task, &states[sid as usize]) {
            let mut path = Vec::new();
            let mut cur = sid;
            while let Some((p, o)) = parent[cur as usize] {
                path.push(o);
                cur = p;
            }
            path.reverse();
            return Some((path, states.len()));
        }
        for &(cid, o) in &edges[sid as usize] {
            if !seen[cid as usize] {
                seen[cid as usize] = true;
                parent[cid as usize] = Some((sid, o));
                queue.push_back(cid);
            }
        }
    }
    Some((seq.to_vec(), states.len()))
}
