//! The plan validator: an oracle independent of every search. A parallel step is valid when
//! its operators pairwise do not conflict (`Task::conflicts`) and each one's preconditions hold
//! before the step; then every order of the step applies cleanly. The goal must hold at the end.

use crate::bits::BitSet;
use crate::task::{FactId, OpId, Plan, Task};
use std::fmt;

/// The first thing wrong with a plan.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PlanFault {
    UnknownOp { step: usize, op: OpId },
    Repeated { step: usize, op: OpId },
    Conflict { step: usize, a: OpId, b: OpId },
    Precondition { step: usize, op: OpId, fact: FactId },
    GoalUnmet { fact: FactId },
}

impl fmt::Display for PlanFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlanFault::UnknownOp { step, op } => {
                write!(f, "step {}: operator #{} does not exist", step + 1, op.0)
            }
            PlanFault::Repeated { step, op } => {
                write!(f, "step {}: operator #{} appears twice", step + 1, op.0)
            }
            PlanFault::Conflict { step, a, b } => {
                write!(
                    f,
                    "step {}: operators #{} and #{} conflict",
                    step + 1,
                    a.0,
                    b.0
                )
            }
            PlanFault::Precondition { step, op, fact } => write!(
                f,
                "step {}: operator #{} needs fact #{} which does not hold",
                step + 1,
                op.0,
                fact.0
            ),
            PlanFault::GoalUnmet { fact } => {
                write!(f, "goal fact #{} does not hold at the end", fact.0)
            }
        }
    }
}

impl std::error::Error for PlanFault {}

/// Checks `plan` against `task` step by step.
pub fn validate(task: &Task, plan: &Plan) -> Result<(), PlanFault> {
    let mut state = BitSet::new(task.facts.len());
    for f in &task.init {
        state.insert(f.idx());
    }
    for (step, ops) in plan.steps.iter().enumerate() {
        for (i, &o) in ops.iter().enumerate() {
            if o.idx() >= task.ops.len() {
                return Err(PlanFault::UnknownOp { step, op: o });
            }
            if ops[..i].contains(&o) {
                return Err(PlanFault::Repeated { step, op: o });
            }
            for &b in &ops[..i] {
                if task.conflicts(b, o) {
                    return Err(PlanFault::Conflict { step, a: b, b: o });
                }
            }
            if let Some(&fact) = task.op(o).pre.iter().find(|p| !state.contains(p.idx())) {
                return Err(PlanFault::Precondition { step, op: o, fact });
            }
        }
        for &o in ops {
            for d in &task.op(o).del {
                state.remove(d.idx());
            }
        }
        for &o in ops {
            for a in &task.op(o).add {
                state.insert(a.idx());
            }
        }
    }
    match task.goal.iter().find(|g| !state.contains(g.idx())) {
        Some(&fact) => Err(PlanFault::GoalUnmet { fact }),
        None => Ok(()),
    }
}
