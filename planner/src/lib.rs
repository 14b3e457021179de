//! The planner: grounds a checked `lang::model::Program` into a STRIPS `Task`, builds the
//! planning graph, searches it (Graphplan; FF-style fallback; BFS reference), validates plans.
//! It never sees syntax trees, Rhai or physics, and does no IO.

#![deny(clippy::unwrap_used, clippy::expect_used)]

mod agenda;
pub mod bfs;
mod bits;
mod budget;
mod explain;
pub mod ff;
pub(crate) mod fxhash;
pub mod graph;
pub mod graphplan;
mod ground;
mod join;
pub mod landmarks;
pub mod pack;
pub mod postprocess;
pub mod sat;
mod solve;
pub mod task;
mod validate;

pub use budget::Budget;
pub use explain::{describe_fact, outcome_diagnostic, render_plan, render_stats, render_why};
pub use ground::{GroundError, MAX_OPS, ground, ground_with_limit};
pub use solve::{ENGINES, Engine, Limit, Options, Outcome, Stats, Why, solve};
pub use task::{Fact, FactId, OpId, Operator, Plan, Task};
pub use validate::{PlanFault, validate};
