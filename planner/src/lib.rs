//! The planner: grounds a checked `lang::model::Program` into a STRIPS `Task`, builds the
//! planning graph, searches it (Graphplan; FF-style; BFS reference), validates plans.
//! `solve` is the one door to the engines, which are private; the vocabulary sits below them.
//! It never sees syntax trees, Rhai or physics, and does no IO.

#![warn(missing_docs)]
#![deny(clippy::unwrap_used, clippy::expect_used)]

mod agenda;
mod bfs;
mod bits;
mod budget;
pub mod codes;
mod explain;
mod ff;
pub(crate) mod fxhash;
mod graph;
mod graphplan;
mod ground;
mod grounding;
mod join;
mod landmarks;
pub mod numeric;
pub mod pack;
mod partial;
pub mod postprocess;
pub mod reference;
mod relaxed;
pub mod sat;
mod search;
mod solve;
pub mod task;
mod validate;
mod vocab;

pub use explain::{
    describe_fact, limit_progress, outcome_diagnostic, render_plan, render_stats, render_why,
};
pub use ground::{GroundError, MAX_OPS, ground_with_limit};
pub use grounding::{ground, ground_with};
pub use solve::{ENGINES, solve};
pub use task::{Fact, FactId, OpId, Operator, Plan, Task};
pub use validate::{PlanFault, validate};
pub use vocab::{
    BoundSource, Bounds, Clock, DEFAULT_MAX_MEMORY_MB, Engine, Limit, MAX_TIMEOUT_SECS, Options,
    Outcome, Stats, Structure, Why, WorkBudgets,
};
