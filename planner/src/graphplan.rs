//! Graphplan: backward search over the planning graph, level by level, with memoised failing
//! goal sets, goal ordering by level, a resource-landmark lower bound that both picks the
//! first level worth searching and prunes goal sets inside the search, and the Blum & Furst
//! termination test (memo stable after level-off ⇒ no plan). Plans it returns are step-optimal.

use crate::budget::Budget;
use crate::graph::Graph;
use crate::landmarks::ResourceBound;
use crate::solve::{Engine, Limit, Options, Outcome, Stats, Why, limit, solved, unsolvable};
use crate::task::{FactId, OpId, Plan, Task};
use std::collections::HashSet;
use std::time::Instant;

/// Runs Graphplan to a proven answer or a limit.
pub fn run(task: &Task, opts: &Options, budget: &Budget, stats: &mut Stats) -> Outcome {
    let t0 = Instant::now();
    // Level 0 and the two working matrices of the first extension must fit.
    if let Err(l) = budget.check_memory(4 * Graph::bytes_per_level(task.facts.len())) {
        stats.attempts.push((
            Engine::Graphplan,
            format!("planning graph would not fit: {l:?}"),
        ));
        return limit(l, stats);
    }
    let mut bound = ResourceBound::new(task);
    let lb = bound.bound(&task.goal);
    stats.lower_bound = lb;
    stats.phase("landmarks", t0);
    let mut search = Search {
        task,
        graph: Graph::new(task),
        bound,
        memo: Vec::new(),
        plain_memo: Vec::new(),
        use_bound: true,
        steps: Vec::new(),
        nodes: 0,
        memo_hits: 0,
        budget,
    };
    let result = search.solve(opts, stats, lb);
    stats.levels = search.graph.last() + 1;
    stats.level_off = search.graph.level_off();
    stats.mutex_pairs = search.graph.mutex_pairs(search.graph.last());
    stats.graph_bytes = search.graph.bytes();
    stats.nodes += search.nodes;
    stats.memo_hits += search.memo_hits;
    stats.memo_size = search.memo.iter().map(HashSet::len).sum::<usize>()
        + search.plain_memo.iter().map(HashSet::len).sum::<usize>();
    match result {
        Ok(Answer::Plan(plan)) => {
            stats.attempts.push((
                Engine::Graphplan,
                format!("plan in {} steps, optimal", plan.steps.len()),
            ));
            solved(plan, Engine::Graphplan, true, stats)
        }
        Ok(Answer::NoPlan(why)) => {
            stats
                .attempts
                .push((Engine::Graphplan, "proved no plan".into()));
            let why = minimise(task, why, budget);
            unsolvable(why, stats)
        }
        Err(l) => {
            stats
                .attempts
                .push((Engine::Graphplan, format!("stopped: {l:?}")));
            limit(l, stats)
        }
    }
}

enum Answer {
    Plan(Plan),
    NoPlan(Why),
}

struct Search<'t, 'b> {
    task: &'t Task,
    graph: Graph<'t>,
    bound: ResourceBound,
    /// `memo[k]`: goal sets that cannot be reached in `k` steps (any sound reason).
    memo: Vec<HashSet<Box<[u32]>>>,
    /// Failures found without the resource bound: these alone feed the termination test.
    plain_memo: Vec<HashSet<Box<[u32]>>>,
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
    fn solve(&mut self, opts: &Options, stats: &mut Stats, lb: usize) -> Result<Answer, Limit> {
        let goals: Vec<FactId> = sorted(self.task.goal.clone());
        let mut graph_time = std::time::Duration::ZERO;
        let mut t = 1usize.max(lb);
        // The first level where every goal is present and no two are mutex.
        let mut level = 0usize;
        loop {
            let g0 = Instant::now();
            self.graph.build_to(level, self.budget)?;
            graph_time += g0.elapsed();
            if self.goals_ok(&goals, level) {
                break;
            }
            if let Some(off) = self.graph.level_off()
                && level >= off
            {
                stats.phases.push(("graph".into(), graph_time));
                let pairs = self.mutex_goal_pairs(&goals, off);
                return Ok(Answer::NoPlan(Why::Mutex { pairs }));
            }
            level += 1;
        }
        t = t.max(level);
        let search_start = Instant::now();
        let mut last_plain: Option<usize> = None;
        loop {
            if let Some(max) = opts.max_steps
                && t > max
            {
                stats.phases.push(("graph".into(), graph_time));
                stats.phase("search", search_start);
                return Err(Limit::Steps { max });
            }
            let g0 = Instant::now();
            self.graph.build_to(t, self.budget)?;
            graph_time += g0.elapsed();
            self.use_bound = true;
            self.steps.clear();
            if self.extract(&goals, t)? {
                stats.phases.push(("graph".into(), graph_time));
                stats.phase("search", search_start);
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
                let found = self.extract(&goals, t)?;
                self.use_bound = true;
                if found {
                    stats.phases.push(("graph".into(), graph_time));
                    stats.phase("search", search_start);
                    return Ok(Answer::Plan(Plan {
                        steps: std::mem::take(&mut self.steps),
                    }));
                }
                let size = self.plain_memo.get(off).map_or(0, HashSet::len);
                if last_plain == Some(size) {
                    stats.phases.push(("graph".into(), graph_time));
                    stats.phase("search", search_start);
                    return Ok(Answer::NoPlan(Why::Memo {
                        goals: goals.clone(),
                        level: off,
                    }));
                }
                last_plain = Some(size);
            }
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

    fn memo_add(&mut self, goals: &[u32], k: usize) {
        let table = if self.use_bound {
            &mut self.memo
        } else {
            &mut self.plain_memo
        };
        if table.len() <= k {
            table.resize_with(k + 1, HashSet::new);
        }
        table[k].insert(goals.into());
    }

    /// Can `goals` (sorted) all hold after `k` steps? Records the steps on success.
    fn extract(&mut self, goals: &[FactId], k: usize) -> Result<bool, Limit> {
        if k == 0 {
            return Ok(goals.iter().all(|&g| self.graph.has_fact(g, 0)));
        }
        self.nodes += 1;
        if self.nodes.is_multiple_of(512) {
            self.budget.check()?;
        }
        let key: Vec<u32> = goals.iter().map(|g| g.0).collect();
        if self.memo_has(&key, k) {
            return Ok(false);
        }
        if self.use_bound && self.bound.bound(goals) > k {
            self.memo_add(&key, k);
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
        self.memo_add(&key, k);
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
        let slice = budget.slice(std::time::Duration::from_millis(200));
        let mut st = Stats::default();
        let fails = matches!(
            run(&sub, &Options::default(), &slice, &mut st),
            Outcome::Unsolvable {
                why: Why::Memo { .. } | Why::Mutex { .. },
                ..
            }
        );
        if fails {
            keep = trial;
        } else {
            i += 1;
        }
    }
    Why::Memo { goals: keep, level }
}
