//! The plan validator: an oracle independent of every search. A parallel step is valid when
//! its operators pairwise do not conflict (`Task::conflicts`) and each one's preconditions hold
//! before the step; then every order of the step applies cleanly. The goal must hold at the end.

use crate::bits::BitSet;
use crate::fxhash::FxHashMap;
use crate::task::{FactId, OpId, Plan, Task};
use lang::model::ObjectId;
use std::fmt;

/// The first thing wrong with a plan.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PlanFault {
    /// An operator id that is not the task's.
    UnknownOp {
        /// The step, counted from 0.
        step: usize,
        /// The unknown id.
        op: OpId,
    },
    /// An operator twice in one step.
    Repeated {
        /// The step, counted from 0.
        step: usize,
        /// The operator.
        op: OpId,
    },
    /// Two operators of one step that may not share it (`Task::conflicts`).
    Conflict {
        /// The step, counted from 0.
        step: usize,
        /// The first of the two.
        a: OpId,
        /// The second of the two.
        b: OpId,
    },
    /// A precondition that does not hold before its operator's step.
    Precondition {
        /// The step, counted from 0.
        step: usize,
        /// The operator.
        op: OpId,
        /// The precondition that is false.
        fact: FactId,
    },
    /// A goal fact false at the end of the plan.
    GoalUnmet {
        /// The goal fact.
        fact: FactId,
    },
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

/// Checks `plan` against `task` step by step. Linear in the plan's size: within a step, the
/// first operator that deletes, needs or adds each fact and uses each resource is remembered,
/// so the earliest operator a new one conflicts with is found without comparing every pair.
pub fn validate(task: &Task, plan: &Plan) -> Result<(), PlanFault> {
    let mut state = BitSet::new(task.facts.len());
    for f in &task.init {
        state.insert(f.idx());
    }
    let mut first_del: FxHashMap<FactId, usize> = FxHashMap::default();
    let mut first_pre: FxHashMap<FactId, usize> = FxHashMap::default();
    let mut first_add: FxHashMap<FactId, usize> = FxHashMap::default();
    let mut first_res: FxHashMap<ObjectId, usize> = FxHashMap::default();
    let mut in_step: FxHashMap<OpId, usize> = FxHashMap::default();
    for (step, ops) in plan.steps.iter().enumerate() {
        first_del.clear();
        first_pre.clear();
        first_add.clear();
        first_res.clear();
        in_step.clear();
        for (i, &o) in ops.iter().enumerate() {
            if o.idx() >= task.ops.len() {
                return Err(PlanFault::UnknownOp { step, op: o });
            }
            if in_step.contains_key(&o) {
                return Err(PlanFault::Repeated { step, op: o });
            }
            let op = task.op(o);
            // `Task::conflicts` with an earlier b: b deletes what o needs or adds, o deletes
            // what b needs or adds, or they share a resource.
            let hits = |map: &FxHashMap<FactId, usize>, facts: &[FactId]| {
                facts.iter().filter_map(|f| map.get(f).copied()).min()
            };
            let earliest = [
                hits(&first_del, &op.pre),
                hits(&first_del, &op.add),
                hits(&first_pre, &op.del),
                hits(&first_add, &op.del),
                op.resources
                    .iter()
                    .filter_map(|r| first_res.get(r).copied())
                    .min(),
            ]
            .into_iter()
            .flatten()
            .min();
            if let Some(j) = earliest {
                return Err(PlanFault::Conflict {
                    step,
                    a: ops[j],
                    b: o,
                });
            }
            if let Some(&fact) = op.pre.iter().find(|p| !state.contains(p.idx())) {
                return Err(PlanFault::Precondition { step, op: o, fact });
            }
            in_step.insert(o, i);
            for &f in &op.del {
                first_del.entry(f).or_insert(i);
            }
            for &f in &op.pre {
                first_pre.entry(f).or_insert(i);
            }
            for &f in &op.add {
                first_add.entry(f).or_insert(i);
            }
            for &r in &op.resources {
                first_res.entry(r).or_insert(i);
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
