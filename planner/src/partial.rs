//! Partial grounding, for problems of many independent goal groups (issue 11, "ten times the
//! goals"): the welding cell of K frames has 4K tubes any of which fits any of 4K fasteners, so
//! its full grounding is quadratic (10⁸ operators for 10,000 goals) though each frame's goals
//! need only one frame's worth of fasteners. Here each goal group is grounded on its own over
//! the objects it may use: its goals' objects, the hubs (objects in a large share of the
//! initial facts, such as the one robot and its tray) and `spare` clusters of the other objects
//! (objects linked by initial facts not through a hub, such as one frame's four fasteners),
//! each spare cluster given to one group. The union of the runs is a task whose plans are plans
//! of the problem (its operators are the problem's, with the same preconditions and effects);
//! `ground_with` (`grounding.rs`) keeps it only when FF's goal agenda finds a plan on it, and
//! `solve` draws no bound or proof from it (`Task::partial`). This module is the analysis only
//! (goal groups, hubs, clusters, the runs); the grounder (`ground.rs`) grounds the runs. Knows
//! no search and no grounding.

use lang::model::{ObjectId, Program};

/// Fewer independent goal groups than this are grounded whole (their grounding is small
/// enough, and only a whole task gives bounds and proofs).
pub const MIN_GROUPS: usize = 64;

/// One run of the grounder: the objects it may bind, its goals and its initial fluent facts.
pub(crate) struct Run {
    /// Objects the run may bind (empty: every object, when grounding whole).
    pub objects: Vec<ObjectId>,
    /// Indices into `problem.goal`.
    pub goals: Vec<usize>,
    /// Indices into `problem.init` of the fluent facts over the run's objects.
    pub init: Vec<usize>,
}

impl Run {
    /// The whole grounding's single run.
    pub fn everything(program: &Program, fluent_init: &[usize]) -> Run {
        Run {
            objects: Vec::new(),
            goals: (0..program.problem.goal.len()).collect(),
            init: fluent_init.to_vec(),
        }
    }
}

fn find(p: &mut [usize], mut x: usize) -> usize {
    while p[x] != x {
        p[x] = p[p[x]];
        x = p[x];
    }
    x
}

fn union(p: &mut [usize], a: usize, b: usize) {
    let (ra, rb) = (find(p, a), find(p, b));
    if ra != rb {
        p[ra.max(rb)] = ra.min(rb);
    }
}

/// Indices of the fluent goal literals, grouped by shared objects, in goal order.
pub(crate) fn goal_groups(program: &Program, fluent: &[bool]) -> Vec<Vec<usize>> {
    let goals = &program.problem.goal;
    let mut parent: Vec<usize> = (0..goals.len()).collect();
    let mut owner: crate::fxhash::FxHashMap<ObjectId, usize> = Default::default();
    for (i, g) in goals.iter().enumerate() {
        if !fluent.get(g.atom.pred.idx()).copied().unwrap_or(false) {
            continue;
        }
        for &o in &g.atom.args {
            match owner.get(&o) {
                Some(&j) => union(&mut parent, i, j),
                None => {
                    owner.insert(o, i);
                }
            }
        }
    }
    let mut slot = vec![usize::MAX; goals.len()];
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for (i, g) in goals.iter().enumerate() {
        if !fluent.get(g.atom.pred.idx()).copied().unwrap_or(false) {
            continue;
        }
        let r = find(&mut parent, i);
        if slot[r] == usize::MAX {
            slot[r] = groups.len();
            groups.push(Vec::new());
        }
        groups[slot[r]].push(i);
    }
    groups
}

/// The runs of a partial grounding with `spare` clusters per group; `None` when the problem
/// does not decompose (too few goal groups, a goal on a hub, one cluster holding a large share
/// of the objects).
pub(crate) fn runs(program: &Program, fluent: &[bool], spare: usize) -> Option<Vec<Run>> {
    let prob = &program.problem;
    let n = prob.objects.len();
    let groups = goal_groups(program, fluent);
    if groups.len() < MIN_GROUPS || n == 0 {
        return None;
    }
    // Hubs: objects in more initial facts than a few times the square root of their number.
    let mut degree = vec![0usize; n];
    for a in &prob.init {
        for (k, o) in a.args.iter().enumerate() {
            if !a.args[..k].contains(o)
                && let Some(d) = degree.get_mut(o.idx())
            {
                *d += 1;
            }
        }
    }
    let threshold = 32usize.max(2 * (prob.init.len() as f64).sqrt() as usize);
    let hub: Vec<bool> = degree.iter().map(|&d| d > threshold).collect();
    let is_hub = |o: ObjectId| hub.get(o.idx()).copied().unwrap_or(false);
    if prob
        .goal
        .iter()
        .any(|g| g.atom.args.iter().any(|&o| is_hub(o)))
    {
        return None;
    }
    // Clusters: non-hub objects linked by an initial fact.
    let mut parent: Vec<usize> = (0..n).collect();
    for a in &prob.init {
        let mut first: Option<usize> = None;
        for &o in &a.args {
            if is_hub(o) || o.idx() >= n {
                continue;
            }
            match first {
                Some(f) => union(&mut parent, f, o.idx()),
                None => first = Some(o.idx()),
            }
        }
    }
    let mut members: Vec<Vec<ObjectId>> = vec![Vec::new(); n];
    for (o, &h) in hub.iter().enumerate() {
        if !h {
            let r = find(&mut parent, o);
            members[r].push(ObjectId(o as u32));
        }
    }
    let largest = members.iter().map(Vec::len).max().unwrap_or(0);
    if largest > 64usize.max(n / 16) {
        return None;
    }
    // Clusters holding a goal object belong to their groups; the others are spare, in the
    // order of their first object.
    let mut owned = vec![false; n];
    for g in &prob.goal {
        for &o in &g.atom.args {
            if o.idx() < n {
                let r = find(&mut parent, o.idx());
                owned[r] = true;
            }
        }
    }
    let spares: Vec<usize> = (0..n)
        .filter(|&r| !members[r].is_empty() && !owned[r])
        .collect();
    let hubs: Vec<ObjectId> = (0..n)
        .filter(|&o| hub[o])
        .map(|o| ObjectId(o as u32))
        .collect();
    // Fluent initial facts by object, and those over hubs only.
    let mut facts_of: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut hub_facts: Vec<usize> = Vec::new();
    for (i, a) in prob.init.iter().enumerate() {
        if !fluent.get(a.pred.idx()).copied().unwrap_or(false) {
            continue;
        }
        match a.args.iter().find(|&&o| !is_hub(o)) {
            Some(o) => {
                if let Some(f) = facts_of.get_mut(o.idx()) {
                    f.push(i);
                }
            }
            None => hub_facts.push(i),
        }
    }
    let mut in_run = vec![false; n];
    let mut out = Vec::with_capacity(groups.len());
    let mut total = 0usize;
    for (gi, goals) in groups.into_iter().enumerate() {
        let mut objects: Vec<ObjectId> = hubs.clone();
        let mut roots: Vec<usize> = Vec::new();
        for &g in &goals {
            for &o in &prob.goal[g].atom.args {
                if o.idx() < n {
                    roots.push(find(&mut parent, o.idx()));
                }
            }
        }
        if !spares.is_empty() {
            for j in 0..spare {
                roots.push(spares[(gi * spare + j) % spares.len()]);
            }
        }
        roots.sort_unstable();
        roots.dedup();
        for r in roots {
            objects.extend(members[r].iter().copied());
        }
        for &o in &objects {
            in_run[o.idx()] = true;
        }
        let mut init: Vec<usize> = hub_facts.clone();
        for &o in &objects {
            for &i in facts_of.get(o.idx()).map_or(&[][..], Vec::as_slice) {
                if prob.init[i]
                    .args
                    .iter()
                    .all(|a| in_run.get(a.idx()) == Some(&true))
                {
                    init.push(i);
                }
            }
        }
        init.sort_unstable();
        init.dedup();
        for &o in &objects {
            in_run[o.idx()] = false;
        }
        total += objects.len();
        if total > 8 * n + 64 * hubs.len() {
            return None;
        }
        out.push(Run {
            objects,
            goals,
            init,
        });
    }
    Some(out)
}
