//! Graphplan: backward search over the planning graph, level by level, with memoised failing
//! goal sets, goal ordering by level, a resource-landmark lower bound that both picks the
//! first level worth searching and prunes goal sets inside the search, and the Blum & Furst
//! termination test (memo stable after level-off ⇒ no plan). Plans it returns are step-optimal;
//! every level it fails at raises the proven lower bound. The graph and the memo are sized
//! against the memory budget before they grow.

use crate::budget::Budget;
use crate::graph::Graph;
use crate::landmarks::ResourceBound;
use crate::task::{FactId, OpId, Plan, Task};
use crate::vocab::{
    BoundSource, Engine, Limit, Options, Outcome, Stats, Structure, Why, limit, solved, unsolvable,
};
use std::collections::HashSet;
use std::time::{Duration, Instant};

/// Runs Graphplan to a proven answer or a limit.
pub(crate) fn run(task: &Task, opts: &Options, budget: &Budget, stats: &mut Stats) -> Outcome {
    match levels(task, opts.max_steps, None, None, budget, stats) {
        Ok(Answer::Plan(plan)) => {
            stats.attempts.push((
                Engine::Graphplan,
                format!("plan in {} steps, optimal", plan.steps.len()),
            ));
            solved(plan, Engine::Graphplan, stats)
        }
        Ok(Answer::NoPlan(why)) => {
            stats
                .attempts
                .push((Engine::Graphplan, "proved no plan".into()));
            let why = minimise(task, why, budget);
            unsolvable(why, stats)
        }
        Ok(Answer::NoneBelow(t)) => {
            // Only reachable with a ceiling, which `run` does not set.
            limit(Limit::Steps { max: t }, stats)
        }
        Err(l) => limit(l, stats),
    }
}

/// What a search over levels ended with.
pub(crate) enum Answer {
    /// A step-optimal plan.
    Plan(Plan),
    NoPlan(Why),
    /// No plan has fewer than this many steps (the ceiling was reached).
    NoneBelow(usize),
}

/// Searches levels from the lower bound up, stopping below `ceiling` steps when given (a plan
/// of that length is known) or past `max_steps`. Fills in the graph, memo and bound figures
/// of `stats` whichever way it ends; a limit is noted with how far the search got.
pub(crate) fn levels(
    task: &Task,
    max_steps: Option<usize>,
    ceiling: Option<usize>,
    bound: Option<ResourceBound>,
    budget: &Budget,
    stats: &mut Stats,
) -> Result<Answer, Limit> {
    let t0 = Instant::now();
    let graph = match Graph::new(task, budget) {
        Ok(g) => g,
        Err(l) => {
            stats.attempts.push((
                Engine::Graphplan,
                "stopped before building the planning graph".into(),
            ));
            return Err(l);
        }
    };
    let mut bound = bound.unwrap_or_else(|| ResourceBound::new(task, budget));
    let lb = bound.bound(&task.goal);
    stats.bounds.raise(lb, BoundSource::ResourceLandmarks);
    stats.phase("landmarks", t0);
    let mut search = Search {
        task,
        graph,
        bound,
        memo: Vec::new(),
        plain_memo: Vec::new(),
        memo_bytes: 0,
        use_bound: true,
        steps: Vec::new(),
        nodes: 0,
        memo_hits: 0,
        budget,
    };
    let result = search.solve(max_steps, ceiling, stats, lb);
    stats.levels = search.graph.last() + 1;
    stats.level_off = search.graph.level_off();
    stats.mutex_pairs = search.graph.mutex_pairs(search.graph.last());
    stats.graph_bytes = search.graph.bytes();
    stats.nodes += search.nodes;
    stats.memo_hits += search.memo_hits;
    stats.memo_size = search.memo.iter().map(HashSet::len).sum::<usize>()
        + search.plain_memo.iter().map(HashSet::len).sum::<usize>();
    if result.is_err() {
        stats.attempts.push((
            Engine::Graphplan,
            format!(
                "stopped at {} graph levels, {} nodes; no plan has fewer than {} steps",
                stats.levels, search.nodes, stats.bounds.lower
            ),
        ));
    }
    result
}

struct Search<'t, 'b> {
    task: &'t Task,
    graph: Graph<'t>,
    bound: ResourceBound,
    /// `memo[k]`: goal sets that cannot be reached in `k` steps (any sound reason).
    memo: Vec<HashSet<Box<[u32]>>>,
    /// Failures found without the resource bound: these alone feed the termination test.
    plain_memo: Vec<HashSet<Box<[u32]>>>,
    /// Estimated bytes of both memos, checked against the budget on every insertion.
    memo_bytes: usize,
    use_bound: bool,
    steps: Vec<Vec<OpId>>,
    nodes: u64,
    memo_hits: u64,
    budget: &'b Budget,
}

#[derive(Clone, Copy)]
enum Choice {
    Noop(FactId),
    Op(OpId),
}

impl Search<'_, '_> {
    fn build(&mut self, level: usize, graph_time: &mut Duration) -> Result<(), Limit> {
        let g0 = Instant::now();
        let r = self.graph.build_to(level, self.budget).and_then(|()| {
            self.budget
                .check_memory(Structure::Memo, self.memo_bytes + self.graph.bytes())
        });
        *graph_time += g0.elapsed();
        r
    }

    fn solve(
        &mut self,
        max_steps: Option<usize>,
        ceiling: Option<usize>,
        stats: &mut Stats,
        lb: usize,
    ) -> Result<Answer, Limit> {
        let goals: Vec<FactId> = sorted(self.task.goal.clone());
        let mut graph_time = Duration::ZERO;
        let search_start = Instant::now();
        let result = self.levels(&goals, max_steps, ceiling, stats, lb, &mut graph_time);
        stats.phases.push(("graph".into(), graph_time));
        stats.phase("search", search_start);
        result
    }

    fn levels(
        &mut self,
        goals: &[FactId],
        max_steps: Option<usize>,
        ceiling: Option<usize>,
        stats: &mut Stats,
        lb: usize,
        graph_time: &mut Duration,
    ) -> Result<Answer, Limit> {
        let mut t = 1usize.max(lb);
        // The first level where every goal is present and no two are mutex.
        let mut level = 0usize;
        loop {
            self.build(level, graph_time)?;
            if self.goals_ok(goals, level) {
                break;
            }
            if let Some(off) = self.graph.level_off()
                && level >= off
            {
                let pairs = self.mutex_goal_pairs(goals, off);
                return Ok(Answer::NoPlan(Why::Mutex { pairs }));
            }
            level += 1;
            stats.bounds.raise(level, BoundSource::GraphLevel);
        }
        t = t.max(level);
        let mut last_plain: Option<usize> = None;
        loop {
            if let Some(c) = ceiling
                && t >= c
            {
                return Ok(Answer::NoneBelow(t));
            }
            if let Some(max) = max_steps
                && t > max
            {
                return Err(Limit::Steps { max });
            }
            self.build(t, graph_time)?;
            self.use_bound = true;
            self.steps.clear();
            if self.extract(goals, t)? {
                return Ok(Answer::Plan(Plan {
                    steps: std::mem::take(&mut self.steps),
                }));
            }
            if let Some(off) = self.graph.level_off()
                && t > off
            {
                // Blum & Furst on a plain search (no level-dependent bound): when the memo at the
                // level-off level stops growing between two consecutive stages, no plan exists.
                self.use_bound = false;
                self.steps.clear();
                let found = self.extract(goals, t)?;
                self.use_bound = true;
                if found {
                    return Ok(Answer::Plan(Plan {
                        steps: std::mem::take(&mut self.steps),
                    }));
                }
                let size = self.plain_memo.get(off).map_or(0, HashSet::len);
                if last_plain == Some(size) {
                    return Ok(Answer::NoPlan(Why::Memo {
                        goals: goals.to_vec(),
                        level: off,
                    }));
                }
                last_plain = Some(size);
            }
            // No plan of `t` steps: a proof by search.
            stats.bounds.raise(t + 1, BoundSource::SearchProof);
            t += 1;
        }
    }

    fn goals_ok(&self, goals: &[FactId], level: usize) -> bool {
        goals.iter().all(|&g| self.graph.has_fact(g, level))
            && goals.iter().enumerate().all(|(i, &p)| {
                goals[i + 1..]
                    .iter()
                    .all(|&q| !self.graph.fact_mutex(p, q, level))
            })
    }

    fn mutex_goal_pairs(&self, goals: &[FactId], level: usize) -> Vec<(FactId, FactId)> {
        let mut pairs = Vec::new();
        for (i, &p) in goals.iter().enumerate() {
            for &q in &goals[i + 1..] {
                if self.graph.has_fact(p, level)
                    && self.graph.has_fact(q, level)
                    && self.graph.fact_mutex(p, q, level)
                {
                    pairs.push((p, q));
                }
            }
        }
        pairs
    }

    fn memo_has(&mut self, goals: &[u32], k: usize) -> bool {
        let plain = self.plain_memo.get(k).is_some_and(|m| m.contains(goals));
        let any = plain || (self.use_bound && self.memo.get(k).is_some_and(|m| m.contains(goals)));
        if any {
            self.memo_hits += 1;
        }
        any
    }

    /// Records a failing goal set, once the memo's new size is known to fit the budget.
    fn memo_add(&mut self, goals: &[u32], k: usize) -> Result<(), Limit> {
        // The boxed slice, its allocation header and the hash table's slot and control byte.
        let entry = goals.len() * 4 + 16 + 16 + 9;
        self.budget.check_memory(
            Structure::Memo,
            self.memo_bytes + entry + self.graph.bytes(),
        )?;
        self.memo_bytes += entry;
        let table = if self.use_bound {
            &mut self.memo
        } else {
            &mut self.plain_memo
        };
        if table.len() <= k {
            table.resize_with(k + 1, HashSet::new);
        }
        table[k].insert(goals.into());
        Ok(())
    }

    /// Can `goals` (sorted) all hold after `k` steps? Records the steps on success.
    fn extract(&mut self, goals: &[FactId], k: usize) -> Result<bool, Limit> {
        if k == 0 {
            return Ok(goals.iter().all(|&g| self.graph.has_fact(g, 0)));
        }
        self.nodes += 1;
        self.budget.spend(1)?;
        if self.nodes.is_multiple_of(512) {
            self.budget.check()?;
        }
        let key: Vec<u32> = goals.iter().map(|g| g.0).collect();
        if self.memo_has(&key, k) {
            return Ok(false);
        }
        if self.use_bound && self.bound.bound(goals) > k {
            self.memo_add(&key, k)?;
            return Ok(false);
        }
        // Hardest goals (latest to appear) first; ties by id.
        let mut order: Vec<FactId> = goals.to_vec();
        order.sort_by_key(|g| (std::cmp::Reverse(self.graph.fact_level[g.idx()]), g.0));
        let mut options: Vec<Option<Vec<Choice>>> = vec![None; order.len()];
        // Iterative assignment: `next[i]` is the next option to try for goal `i`.
        let n = order.len();
        let mut next = vec![0usize; n];
        let mut chosen: Vec<(usize, Choice)> = Vec::new();
        let mut pos = 0usize;
        loop {
            if pos == n {
                let mut sub: Vec<FactId> = Vec::new();
                let mut ops: Vec<OpId> = Vec::new();
                for &(_, c) in &chosen {
                    match c {
                        Choice::Noop(g) => sub.push(g),
                        Choice::Op(o) => {
                            ops.push(o);
                            sub.extend(self.task.op(o).pre.iter().copied());
                        }
                    }
                }
                let sub = sorted(sub);
                if self.extract(&sub, k - 1)? {
                    ops.sort_unstable();
                    self.steps.push(ops);
                    return Ok(true);
                }
                // Backtrack into the last goal that made a choice.
                match self.backtrack(&mut chosen, &mut next, &mut pos) {
                    true => continue,
                    false => break,
                }
            }
            let g = order[pos];
            let covered = chosen.iter().any(|&(_, c)| match c {
                Choice::Op(o) => self.task.op(o).add.contains(&g),
                Choice::Noop(_) => false,
            });
            if covered && next[pos] == 0 {
                next[pos] = usize::MAX;
                pos += 1;
                continue;
            }
            let mut placed = false;
            if options[pos].is_none() {
                options[pos] = Some(self.options_for(g, k));
            }
            let opts = options[pos].as_deref().unwrap_or(&[]);
            while next[pos] < opts.len() {
                let c = opts[next[pos]];
                next[pos] += 1;
                // Work is the choices tried, each costing its compatibility test: counting
                // nodes alone lets one node's assignment run for seconds.
                self.budget.spend(1 + chosen.len() as u64)?;
                if self.compatible(c, &chosen, k) {
                    chosen.push((pos, c));
                    placed = true;
                    break;
                }
            }
            if placed {
                pos += 1;
                continue;
            }
            next[pos] = 0;
            if !self.backtrack(&mut chosen, &mut next, &mut pos) {
                break;
            }
        }
        self.memo_add(&key, k)?;
        Ok(false)
    }

    /// Ways to make `g` true in step `k`: its no-op first, then achievers by level.
    fn options_for(&self, g: FactId, k: usize) -> Vec<Choice> {
        let mut opts = Vec::new();
        if self.graph.has_fact(g, k - 1) {
            opts.push(Choice::Noop(g));
        }
        for &o in &self.graph.achievers[g.idx()] {
            if self.graph.op_in_step(o, k) {
                opts.push(Choice::Op(o));
            }
        }
        opts
    }

    /// Moves `pos` back to the latest goal with a choice, undoing it. False when none is left.
    fn backtrack(
        &self,
        chosen: &mut Vec<(usize, Choice)>,
        next: &mut [usize],
        pos: &mut usize,
    ) -> bool {
        match chosen.pop() {
            Some((p, _)) => {
                // Goals skipped as covered after `p` start over.
                for slot in next.iter_mut().take(*pos).skip(p + 1) {
                    *slot = 0;
                }
                *pos = p;
                true
            }
            None => false,
        }
    }

    fn compatible(&self, c: Choice, chosen: &[(usize, Choice)], k: usize) -> bool {
        chosen.iter().all(|&(_, other)| match (c, other) {
            (Choice::Noop(a), Choice::Noop(b)) => !self.graph.fact_mutex(a, b, k - 1),
            (Choice::Noop(g), Choice::Op(o)) | (Choice::Op(o), Choice::Noop(g)) => {
                !self.graph.noop_mutex(g, o, k)
            }
            (Choice::Op(a), Choice::Op(b)) => a != b && !self.graph.ops_mutex(a, b, k),
        })
    }
}

fn sorted(mut v: Vec<FactId>) -> Vec<FactId> {
    v.sort_unstable();
    v.dedup();
    v
}

/// Nodes each trial of `minimise` may spend: a budget of work, so the explanation is the same
/// on every machine.
const MINIMISE_NODES: u64 = 20_000;

/// Shrinks a memo proof to a minimal failing goal subset, when that is cheap.
fn minimise(task: &Task, why: Why, budget: &Budget) -> Why {
    let Why::Memo { goals, level } = why else {
        return why;
    };
    if goals.len() > 12 {
        return Why::Memo { goals, level };
    }
    let mut keep = goals.clone();
    let mut i = 0;
    while i < keep.len() && keep.len() > 1 {
        let mut trial = keep.clone();
        trial.remove(i);
        let sub = Task {
            goal: trial.clone(),
            goal_src: Vec::new(),
            ..task.clone()
        };
        let work = budget.with_work(MINIMISE_NODES);
        let mut st = Stats::default();
        match levels(&sub, None, None, None, &work, &mut st) {
            Ok(Answer::NoPlan(Why::Memo { .. } | Why::Mutex { .. })) => keep = trial,
            Ok(_) | Err(Limit::Work { .. }) => i += 1,
            // Out of time or cancelled: the explanation so far is sound, if not minimal.
            Err(_) => break,
        }
    }
    Why::Memo { goals: keep, level }
}
