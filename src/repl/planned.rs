//! What the REPL keeps of a `:plan`: the plan, its task and program, how far `:step` has
//! applied it, and the robot `:rhai` drives. Plain data; the session and the views read it.

use crate::app::state::State;
use lang::model::Program;

/// A plan made by `:plan`, and how far `:step` has applied it.
pub struct Planned {
    pub task: planner::Task,
    pub plan: planner::Plan,
    pub program: Program,
    /// Steps applied so far; `history[i]` is the state before step `i`.
    pub history: Vec<State>,
    pub summary: String,
}

/// The robot `:rhai` drives: the physics cell, or the symbolic one for a cell without geometry.
pub enum LiveRobot {
    Physics(Box<sim::Cell>),
    Symbolic(Box<stdlib::RecordingRobot>),
}
