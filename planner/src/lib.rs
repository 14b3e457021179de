//! The planner: grounds a checked `lang::model::Program` into a STRIPS `Task`, builds the
//! planning graph, searches it (Graphplan; FF-style fallback; BFS reference), validates plans.
//! It never sees syntax trees, Rhai or physics.

pub mod task;

pub use task::{Fact, FactId, OpId, Operator, Plan, Task};
