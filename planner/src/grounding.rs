//! The grounding entry points: `ground_with` tries partial grounding (`partial.rs`'s runs,
//! grounded by `ground.rs`) where a problem has many independent goal groups, keeps that task
//! when FF's goal agenda finds a plan on it, and grounds whole otherwise. Sits above both
//! `ground` and `partial`, so that neither needs the other's caller.

use crate::budget::Budget;
use crate::ground::{GroundError, MAX_OPS, Scope, ground_scoped, ground_within};
use crate::task::Task;
use crate::vocab::{Engine, Limit, Options};
use lang::model::Program;

/// Grounds with the default operator limit and the default memory budget.
pub fn ground(program: &Program) -> Result<Task, GroundError> {
    ground_with(program, &Options::default())
}

/// Grounds under the limits of `opts`: its clock and timeout, cancellation, and its memory
/// budget, against which the operator table is sized as it grows.
/// With `auto` or `ff` and no `optimal`, a problem of many independent goal groups is first
/// grounded group by group (`partial.rs`), and whole when that task has no plan FF finds.
pub fn ground_with(program: &Program, opts: &Options) -> Result<Task, GroundError> {
    let budget = Budget::new(opts);
    if matches!(opts.engine, Engine::Auto | Engine::Ff)
        && !opts.optimal
        && let Some(task) = ground_partial(program, opts, &budget)?
    {
        return Ok(task);
    }
    ground_within(program, MAX_OPS, &budget)
}

/// Search nodes the check that a partial task has a plan may spend: at least this many, and
/// this many per operator (frames-2500's 80,000 operators need some 25,000).
const CHECK_NODES: u64 = 5_000;
const CHECK_NODES_PER_OP: u64 = 1;

/// Spare clusters per goal group, tried in turn before the whole grounding.
const SPARES: [usize; 3] = [1, 2, 4];

/// The partial task of `program`, when it decomposes and FF finds a plan on it; `None` to
/// ground whole. Time and cancellation stop it as they stop grounding.
fn ground_partial(
    program: &Program,
    opts: &Options,
    budget: &Budget,
) -> Result<Option<Task>, GroundError> {
    let fluent = program.domain.changing_preds();
    if crate::partial::goal_groups(program, &fluent).len() < crate::partial::MIN_GROUPS {
        return Ok(None);
    }
    for spare in SPARES {
        let task = match ground_scoped(program, MAX_OPS, budget, Scope::Partial { spare }) {
            Ok(t) => t,
            Err(GroundError::Limit {
                limit: limit @ (Limit::Time { .. } | Limit::Cancelled),
                ops,
            }) => return Err(GroundError::Limit { limit, ops }),
            // Does not decompose, or too large: the whole grounding says what it can.
            Err(_) => return Ok(None),
        };
        let mut whole = Budget::new(opts);
        whole.base_bytes = task.bytes();
        // A partial task without a plan could have a large state space: the check is bounded
        // by counted work (the same on every machine), then the next try.
        let check = whole
            .with_work(CHECK_NODES.max(CHECK_NODES_PER_OP.saturating_mul(task.ops.len() as u64)));
        // The goal agenda (FF's own first try) must answer: a partial task is only worth
        // keeping when its groups plan one by one.
        match crate::agenda::plan_by_groups(&task, &check) {
            Ok(Some(_)) => return Ok(Some(task)),
            Err(limit @ (Limit::Time { .. } | Limit::Cancelled)) => {
                return Err(GroundError::Limit {
                    limit,
                    ops: task.ops.len(),
                });
            }
            // A group without a plan among its operators, or out of work: the next try.
            Ok(None) | Err(_) => {}
        }
    }
    Ok(None)
}
