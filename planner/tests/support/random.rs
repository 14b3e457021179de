//! The random tiny-task generator of the property tests (properties.rs, sat_engine.rs):
//! up to `max_facts` facts and `max_ops` operators with preconditions, adds, deletes and
//! `uses` resources (two of them), a random initial state and goal. Knows no engine.

use super::TaskBuilder;
use planner::Task;
use proptest::prelude::*;

#[derive(Clone, Debug)]
struct OpSpec {
    pre: Vec<u32>,
    add: Vec<u32>,
    del: Vec<u32>,
    res: Vec<u32>,
}

fn op_spec(n: u32) -> impl Strategy<Value = OpSpec> {
    (
        prop::collection::vec(0..n, 0..=2),
        prop::collection::vec(0..n, 1..=2),
        prop::collection::vec(0..n, 0..=2),
        prop::collection::vec(0..2u32, 0..=1),
    )
        .prop_map(|(pre, add, del, res)| OpSpec { pre, add, del, res })
}

/// Tasks of 2..=`max_facts` facts, 1..=`max_ops` operators, 0..=3 initial facts and
/// 1..=`max_goals` goals (repeats removed).
pub fn task(max_facts: u32, max_ops: usize, max_goals: usize) -> impl Strategy<Value = Task> {
    (2..=max_facts)
        .prop_flat_map(move |n| {
            (
                Just(n),
                prop::collection::vec(op_spec(n), 1..=max_ops),
                prop::collection::vec(0..n, 0..=3),
                prop::collection::vec(0..n, 1..=max_goals),
            )
        })
        .prop_map(|(n, ops, init, goal)| {
            let mut init = init;
            init.sort();
            init.dedup();
            let mut goal = goal;
            goal.sort();
            goal.dedup();
            let mut b = TaskBuilder::new(n as usize).init(&init).goal(&goal);
            for o in ops {
                b = b.op(&o.pre, &o.add, &o.del, &o.res);
            }
            b.build()
        })
}
