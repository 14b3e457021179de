//! The planner's shared vocabulary: which engine, the options and limits a solve runs under,
//! its outcome with bounds and statistics, and the reasons for "no plan". Every engine and
//! `solve` import this; it imports no engine and knows no search.

use crate::task::{FactId, Plan};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

/// Which search answers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Engine {
    /// FF with packing, the lower bound, then step-optimal search within a work budget.
    #[default]
    Auto,
    /// Graphplan (Blum & Furst): the planning graph and its backward search; step-optimal.
    Graphplan,
    /// FF (Hoffmann & Nebel): the goal agenda, enforced hill climbing and best-first search on
    /// the relaxed-plan heuristic; fast, not optimal.
    Ff,
    /// Breadth-first search over states: the reference, for tiny problems.
    Bfs,
    /// Planning as satisfiability between FF's plan and the lower bound (`planner::sat`).
    Sat,
}

impl Engine {
    /// The engine's name on the command line (`--engine NAME`) and in the statistics.
    pub fn name(self) -> &'static str {
        match self {
            Engine::Auto => "auto",
            Engine::Graphplan => "graphplan",
            Engine::Ff => "ff",
            Engine::Bfs => "bfs",
            Engine::Sat => "sat",
        }
    }
}

/// The memory budget when the caller gives none. The command line passes one derived from
/// the machine's memory (docs/cli.md); this fallback keeps library callers safe too.
pub const DEFAULT_MAX_MEMORY_MB: usize = 4096;

/// Upper bound on `--timeout` seconds: any deadline up to this is representable.
pub const MAX_TIMEOUT_SECS: f64 = 1.0e9;

/// What a solve (and the grounding before it) runs under: the engine, optimality, and the
/// limits of time, steps, memory, cancellation and counted work.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Which search answers.
    pub engine: Engine,
    /// The plan must have the fewest parallel steps, proven.
    pub optimal: bool,
    /// Wall time from `clock`'s origin (grounding included when grounding runs under these
    /// options).
    pub timeout: Option<Duration>,
    /// No plan of more parallel steps is returned (`Limit::Steps` instead); `None`: no limit.
    pub max_steps: Option<usize>,
    /// Memory budget for the structures that grow with the task; `None`:
    /// [`DEFAULT_MAX_MEMORY_MB`].
    pub max_memory_mb: Option<usize>,
    /// Set to true from another thread (Ctrl-C) to stop the search.
    pub cancel: Option<Arc<AtomicBool>>,
    /// The clock limits are measured on. Only limits read it: answers never depend on it.
    pub clock: Clock,
    /// Budgets of counted work the engines spend before settling for what they have.
    pub work: WorkBudgets,
}

/// Budgets of counted work (never time): with them an answer is the same on every machine.
/// The defaults are calibrated to a few hundred milliseconds each on the IPC corpus
/// (docs/benchmarks.md, "Work budgets").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WorkBudgets {
    /// Graphplan work `auto` spends below FF's plan, in search steps (goal-set nodes plus
    /// achiever choices tried).
    pub improve: u64,
    /// SAT solver conflicts over all horizons of one SAT run.
    pub sat_conflicts: u64,
    /// Plan post-processing work, in words of state touched.
    pub postprocess: u64,
    /// After the goal agenda's plan, FF's hill climbing on the whole task for a shorter one
    /// (groups planned apart repeat moves), in heuristic evaluations times operators.
    pub whole_task: u64,
}

impl Default for WorkBudgets {
    fn default() -> WorkBudgets {
        WorkBudgets {
            improve: 2_000_000,
            sat_conflicts: 2_000_000,
            postprocess: 4_000_000,
            whole_task: 20_000_000,
        }
    }
}

impl Options {
    /// The memory budget in bytes: `max_memory_mb`, or the default, in MiB.
    pub fn memory_budget_bytes(&self) -> usize {
        self.max_memory_mb
            .unwrap_or(DEFAULT_MAX_MEMORY_MB)
            .saturating_mul(1 << 20)
    }
}

/// Wall time since an origin; `slowed` makes it run `factor` times faster than real time, as
/// if the machine were that much slower (the determinism tests use it).
#[derive(Clone, Debug)]
pub struct Clock {
    origin: Instant,
    factor: u32,
}

impl Default for Clock {
    fn default() -> Clock {
        Clock::start()
    }
}

impl Clock {
    /// The real clock, starting now.
    pub fn start() -> Clock {
        Clock {
            origin: Instant::now(),
            factor: 1,
        }
    }

    /// A clock on which every real second counts as `factor` seconds.
    pub fn slowed(factor: u32) -> Clock {
        Clock {
            origin: Instant::now(),
            factor: factor.max(1),
        }
    }

    /// Time since the origin, as this clock counts it.
    pub fn elapsed(&self) -> Duration {
        self.origin.elapsed().saturating_mul(self.factor)
    }
}

/// The structures whose size is checked against the memory budget before they are allocated.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Structure {
    /// The grounded operator table.
    Operators,
    /// The planning graph's fact-mutex matrices, when building fact level `level`.
    PlanningGraph {
        /// The fact level being built.
        level: usize,
    },
    /// Graphplan's memo of failing goal sets.
    Memo,
    /// States stored by a forward search (FF's best-first search, BFS).
    SearchStates,
    /// Clauses of a SAT encoding.
    SatClauses,
    /// FF's relaxed planning tables (per fact and operator), and the goal agenda's sub-tasks.
    HeuristicTables,
    /// The landmark analysis's candidate sets.
    Landmarks,
}

impl Structure {
    /// The structure for people, as in "the planning graph would take 5.0 GiB".
    pub fn name(self) -> &'static str {
        match self {
            Structure::Operators => "the grounded operator table",
            Structure::PlanningGraph { .. } => "the planning graph",
            Structure::Memo => "the memo of failing goal sets",
            Structure::SearchStates => "the search's stored states",
            Structure::SatClauses => "the SAT encoding",
            Structure::HeuristicTables => "FF's relaxed planning tables",
            Structure::Landmarks => "the landmark analysis",
        }
    }
}

/// Which limit stopped the search.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    /// The `timeout` passed.
    Time {
        /// The timeout that passed.
        timeout: Duration,
    },
    /// No plan within `max` parallel steps (`Options::max_steps`).
    Steps {
        /// The step limit.
        max: usize,
    },
    /// `what` would have needed `needed` bytes in all; the budget is `budget` bytes.
    Memory {
        /// The memory budget, in bytes.
        budget: usize,
        /// What `what` would have taken, in bytes.
        needed: usize,
        /// The structure that would not fit.
        what: Structure,
    },
    /// `Options::cancel` was set.
    Cancelled,
    /// An engine spent its budget of work (`auto`'s hand-over; not a user limit).
    Work {
        /// The budget spent, in search nodes.
        nodes: u64,
    },
    /// An engine produced a plan that failed validation (a bug); the plan was withheld.
    EngineFault,
}

/// Why there is no plan: proofs, with the goals they are about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Why {
    /// No sequence of actions can ever make these goal facts true (even ignoring deletes).
    Unreachable {
        /// The unreachable goal facts.
        goals: Vec<FactId>,
    },
    /// These goal pairs stay mutually exclusive in the planning graph after it levels off.
    Mutex {
        /// The mutually exclusive goal pairs.
        pairs: Vec<(FactId, FactId)>,
    },
    /// The graph levelled off and the memo of failing goal sets stopped growing (Blum & Furst):
    /// these goals cannot hold together. `goals` is a minimal failing subset when found.
    Memo {
        /// The goals that fail together.
        goals: Vec<FactId>,
        /// The level at which the planning graph levelled off.
        level: usize,
    },
    /// Every reachable state was explored and none satisfies these goals.
    Exhausted {
        /// The goals no reachable state satisfies.
        goals: Vec<FactId>,
        /// The number of reachable states explored.
        states: usize,
    },
}

/// Where a lower bound on the number of steps comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum BoundSource {
    /// Nothing better than the trivial bound (one step when the goal does not hold).
    #[default]
    Trivial,
    /// Disjoint action landmarks on one `uses` resource.
    ResourceLandmarks,
    /// The first planning-graph level where the goals appear (in the relaxed graph, or pairwise
    /// non-mutex in Graphplan's).
    GraphLevel,
    /// A search proved that no plan has fewer steps (Graphplan's levels, or SAT).
    SearchProof,
}

impl BoundSource {
    /// The source for people, as in "lower 4 (resource landmarks)".
    pub fn name(self) -> &'static str {
        match self {
            BoundSource::Trivial => "trivial",
            BoundSource::ResourceLandmarks => "resource landmarks",
            BoundSource::GraphLevel => "planning-graph level",
            BoundSource::SearchProof => "proof by search",
        }
    }
}

/// What is known about the fewest parallel steps a plan needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Bounds {
    /// No plan has fewer steps than this.
    pub lower: usize,
    /// Where `lower` comes from.
    pub source: BoundSource,
    /// A plan with this many steps exists (the one returned), when one was found.
    pub upper: Option<usize>,
}

impl Bounds {
    /// Raises the lower bound when `lower` is better.
    pub fn raise(&mut self, lower: usize, source: BoundSource) {
        if lower > self.lower {
            self.lower = lower;
            self.source = source;
        }
    }

    /// Lower and upper bound meet.
    pub fn met(&self) -> bool {
        self.upper == Some(self.lower)
    }
}

/// Figures for the statistics line and the benchmarks.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Stats {
    /// Facts of the grounded task.
    pub facts: usize,
    /// Operators of the grounded task (or grounded so far, when grounding stopped).
    pub ops: usize,
    /// Planning-graph fact levels built.
    pub levels: usize,
    /// The level at which the planning graph stopped changing, when it did.
    pub level_off: Option<usize>,
    /// Fact mutex pairs at the last level built.
    pub mutex_pairs: usize,
    /// The best lower bound on the number of steps, and where it came from.
    pub bounds: Bounds,
    /// Search nodes (goal sets or states expanded).
    pub nodes: u64,
    /// Graphplan's look-ups that found a goal set in the memo of failing ones.
    pub memo_hits: u64,
    /// Goal sets in Graphplan's memo at the end.
    pub memo_size: usize,
    /// Bytes of the planning graph at the end.
    pub graph_bytes: usize,
    /// The largest size checked against the memory budget, in bytes.
    pub peak_bytes: usize,
    /// Engines tried, in order, with a word on how each ended.
    pub attempts: Vec<(Engine, String)>,
    /// Wall time per phase.
    pub phases: Vec<(String, Duration)>,
}

impl Stats {
    /// Records phase `name` as having taken the time since `since`.
    pub fn phase(&mut self, name: &str, since: Instant) {
        self.phases.push((name.to_string(), since.elapsed()));
    }

    /// The time of all phases recorded.
    pub fn total_time(&self) -> Duration {
        self.phases.iter().map(|p| p.1).sum()
    }
}

/// What a solve ends with: a validated plan, a proof there is none, or the limit that stopped
/// it; each with the statistics.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// A plan, validated against the task.
    Solved {
        /// The plan.
        plan: Plan,
        /// The engine whose plan it is.
        engine: Engine,
        /// The step count is proven minimal: exactly when `stats.bounds` meet.
        optimal: bool,
        /// The figures of the solve.
        stats: Stats,
    },
    /// A proof that there is no plan.
    Unsolvable {
        /// The proof, with the goals it is about.
        why: Why,
        /// The figures of the solve.
        stats: Stats,
    },
    /// A limit stopped the solve before it had a plan or a proof.
    LimitReached {
        /// Which limit.
        limit: Limit,
        /// The figures of the solve so far.
        stats: Stats,
    },
}

impl Outcome {
    /// The statistics, whatever the outcome.
    pub fn stats(&self) -> &Stats {
        match self {
            Outcome::Solved { stats, .. }
            | Outcome::Unsolvable { stats, .. }
            | Outcome::LimitReached { stats, .. } => stats,
        }
    }

    /// The plan, when solved.
    pub fn plan(&self) -> Option<&Plan> {
        match self {
            Outcome::Solved { plan, .. } => Some(plan),
            Outcome::Unsolvable { .. } | Outcome::LimitReached { .. } => None,
        }
    }

    /// The bounds on the fewest steps, whatever the outcome.
    pub fn bounds(&self) -> Bounds {
        self.stats().bounds
    }
}

/// Shared by engines: a plan wrapped as an outcome (`solve` validates it and settles
/// `optimal` from the bounds).
pub(crate) fn solved(plan: Plan, engine: Engine, stats: &mut Stats) -> Outcome {
    Outcome::Solved {
        plan,
        engine,
        optimal: false,
        stats: std::mem::take(stats),
    }
}

pub(crate) fn limit(limit: Limit, stats: &mut Stats) -> Outcome {
    Outcome::LimitReached {
        limit,
        stats: std::mem::take(stats),
    }
}

pub(crate) fn unsolvable(why: Why, stats: &mut Stats) -> Outcome {
    Outcome::Unsolvable {
        why,
        stats: std::mem::take(stats),
    }
}
