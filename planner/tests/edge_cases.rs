//! Hand-made edge cases (STYLE.md T5): one layer, forced sequence, already at the goal, a goal
//! no action adds, goals that exclude each other, goals only the memo proves impossible,
//! resources, limits, cancellation — on tasks built by hand, so each case shows one thing.

#![allow(clippy::wildcard_enum_match_arm)]

mod support;

use planner::{Engine, Limit, Options, Outcome, Why};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Duration;
use support::TaskBuilder;

fn graphplan() -> Options {
    Options {
        engine: Engine::Graphplan,
        ..Options::default()
    }
}

fn steps(out: &Outcome) -> Option<usize> {
    out.plan().map(|p| p.steps.len())
}

#[test]
fn solvable_in_one_layer() {
    let t = TaskBuilder::new(3)
        .init(&[0])
        .goal(&[1, 2])
        .op(&[0], &[1], &[], &[])
        .op(&[0], &[2], &[], &[])
        .build();
    let out = planner::solve(&t, &graphplan());
    assert_eq!(steps(&out), Some(1));
    assert_eq!(out.plan().map(|p| p.n_actions()), Some(2));
}

#[test]
fn interfering_actions_go_one_after_the_other() {
    // The first deletes the second's precondition: they cannot share a step, and the
    // second must come first.
    let t = TaskBuilder::new(4)
        .init(&[0, 1])
        .goal(&[2, 3])
        .op(&[0], &[2], &[1], &[])
        .op(&[1], &[3], &[], &[])
        .build();
    let out = planner::solve(&t, &graphplan());
    assert!(
        matches!(out, Outcome::Solved { optimal: true, .. }),
        "{out:?}"
    );
    assert_eq!(steps(&out), Some(2));
    assert_eq!(
        out.plan().map(|p| p.steps[0].clone()),
        Some(vec![planner::OpId(1)])
    );
}

#[test]
fn a_shared_resource_serialises_independent_actions() {
    let free = TaskBuilder::new(3)
        .init(&[0])
        .goal(&[1, 2])
        .op(&[0], &[1], &[], &[])
        .op(&[0], &[2], &[], &[])
        .build();
    let shared = TaskBuilder::new(3)
        .init(&[0])
        .goal(&[1, 2])
        .op(&[0], &[1], &[], &[7])
        .op(&[0], &[2], &[], &[7])
        .build();
    assert_eq!(steps(&planner::solve(&free, &graphplan())), Some(1));
    let out = planner::solve(&shared, &graphplan());
    assert_eq!(steps(&out), Some(2));
    assert_eq!(
        out.stats().bounds.lower,
        2,
        "the resource landmark bound sees both"
    );
}

#[test]
fn already_at_the_goal_is_an_empty_plan() {
    let t = TaskBuilder::new(2)
        .init(&[0, 1])
        .goal(&[1])
        .op(&[0], &[1], &[], &[])
        .build();
    let out = planner::solve(&t, &Options::default());
    assert!(
        matches!(&out, Outcome::Solved { plan, optimal: true, .. } if plan.steps.is_empty()),
        "{out:?}"
    );
}

#[test]
fn a_goal_no_action_adds_is_named() {
    let t = TaskBuilder::new(3)
        .init(&[0])
        .goal(&[1, 2])
        .op(&[0], &[1], &[], &[])
        .build();
    let out = planner::solve(&t, &graphplan());
    match out {
        Outcome::Unsolvable {
            why: Why::Unreachable { goals },
            ..
        } => assert_eq!(goals, vec![planner::FactId(2)]),
        other => panic!("{other:?}"),
    }
}

#[test]
fn goals_that_exclude_each_other_are_a_mutex_proof() {
    // 1 and 2 are each reachable, but only by deleting the other, from a state with neither.
    let t = TaskBuilder::new(3)
        .init(&[0])
        .goal(&[1, 2])
        .op(&[0], &[1], &[2, 0], &[])
        .op(&[0], &[2], &[1, 0], &[])
        .build();
    match planner::solve(&t, &graphplan()) {
        Outcome::Unsolvable {
            why: Why::Mutex { pairs },
            ..
        } => {
            assert_eq!(pairs, vec![(planner::FactId(1), planner::FactId(2))])
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn three_goals_pairwise_fine_but_never_together_need_the_memo() {
    // Each op adds two goals and deletes the third: any two hold together, never all three.
    let t = TaskBuilder::new(3)
        .goal(&[0, 1, 2])
        .op(&[], &[0, 1], &[2], &[])
        .op(&[], &[1, 2], &[0], &[])
        .op(&[], &[0, 2], &[1], &[])
        .build();
    match planner::solve(&t, &graphplan()) {
        Outcome::Unsolvable {
            why: Why::Memo { goals, .. },
            ..
        } => assert_eq!(goals.len(), 3),
        other => panic!("{other:?}"),
    }
    // The brute force agrees, and so does FF's exhaustive fallback.
    assert!(matches!(
        planner::reference::sequential(&t, 1000),
        planner::reference::Reference::NoPlan { .. }
    ));
    let ff = planner::solve(
        &t,
        &Options {
            engine: Engine::Ff,
            ..Options::default()
        },
    );
    assert!(
        matches!(
            ff,
            Outcome::Unsolvable {
                why: Why::Exhausted { .. },
                ..
            }
        ),
        "{ff:?}"
    );
}

#[test]
fn a_delete_and_add_of_the_same_fact_leaves_it_true() {
    // Delete-then-add: the op both deletes and adds 1; 1 must hold afterwards.
    let t = TaskBuilder::new(3)
        .init(&[0, 1])
        .goal(&[1, 2])
        .op(&[0], &[1, 2], &[1], &[])
        .build();
    let out = planner::solve(&t, &graphplan());
    assert_eq!(steps(&out), Some(1), "{out:?}");
}

#[test]
fn max_steps_is_its_own_outcome() {
    let t = TaskBuilder::new(4)
        .init(&[0])
        .goal(&[3])
        .op(&[0], &[1], &[], &[])
        .op(&[1], &[2], &[], &[])
        .op(&[2], &[3], &[], &[])
        .build();
    let out = planner::solve(
        &t,
        &Options {
            max_steps: Some(2),
            ..graphplan()
        },
    );
    assert!(
        matches!(
            out,
            Outcome::LimitReached {
                limit: Limit::Steps { max: 2 },
                ..
            }
        ),
        "{out:?}"
    );
    assert_eq!(steps(&planner::solve(&t, &graphplan())), Some(3));
}

#[test]
fn a_raised_cancel_flag_stops_the_search() {
    let t = TaskBuilder::new(3)
        .init(&[0])
        .goal(&[2])
        .op(&[0], &[1], &[], &[])
        .op(&[1], &[2], &[], &[])
        .build();
    let out = planner::solve(
        &t,
        &Options {
            cancel: Some(Arc::new(AtomicBool::new(true))),
            ..graphplan()
        },
    );
    assert!(
        matches!(
            out,
            Outcome::LimitReached {
                limit: Limit::Cancelled,
                ..
            }
        ),
        "{out:?}"
    );
}

#[test]
fn a_tiny_timeout_is_a_time_limit_on_a_big_problem() {
    let program = support::compile(&support::frames(6));
    let task = planner::ground(&program).unwrap();
    let out = planner::solve(
        &task,
        &Options {
            timeout: Some(Duration::from_nanos(1)),
            ..graphplan()
        },
    );
    assert!(
        matches!(
            out,
            Outcome::LimitReached {
                limit: Limit::Time { .. },
                ..
            }
        ),
        "{out:?}"
    );
}

#[test]
fn validate_rejects_broken_plans() {
    use planner::{OpId, Plan, PlanFault};
    let t = TaskBuilder::new(4)
        .init(&[0, 1])
        .goal(&[2, 3])
        .op(&[0], &[2], &[1], &[])
        .op(&[1], &[3], &[0], &[])
        .build();
    let both = Plan {
        steps: vec![vec![OpId(0), OpId(1)]],
    };
    assert!(matches!(
        planner::validate(&t, &both),
        Err(PlanFault::Conflict { step: 0, .. })
    ));
    let one = Plan {
        steps: vec![vec![OpId(0)]],
    };
    assert_eq!(
        planner::validate(&t, &one),
        Err(PlanFault::GoalUnmet {
            fact: planner::FactId(3)
        })
    );
    let late = Plan {
        steps: vec![vec![OpId(0)], vec![OpId(1)]],
    };
    assert_eq!(
        planner::validate(&t, &late),
        Err(PlanFault::Precondition {
            step: 1,
            op: OpId(1),
            fact: planner::FactId(1)
        })
    );
    let bogus = Plan {
        steps: vec![vec![OpId(9)]],
    };
    assert!(matches!(
        planner::validate(&t, &bogus),
        Err(PlanFault::UnknownOp { .. })
    ));
}

#[test]
fn frames_need_eight_steps_each_and_graphplan_proves_it() {
    for k in [1, 2, 3] {
        let out = support::check_plan_program(
            &support::compile(&support::frames(k)),
            &Options {
                optimal: true,
                ..graphplan()
            },
        );
        assert!(
            out.starts_with(&format!(
                "solved by graphplan in {} steps, {} actions, optimal",
                8 * k,
                8 * k
            )),
            "{out}"
        );
    }
}

#[test]
fn the_same_problem_gives_the_same_plan_text() {
    let a = support::check_plan(&support::frames(2));
    let b = support::check_plan(&support::frames(2));
    assert_eq!(a, b);
}
