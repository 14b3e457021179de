//! Limits that hold (issues 11 and 17): every structure that grows with the task is sized
//! against the memory budget before it is allocated, grounding and search watch the clock and
//! the cancel flag, `auto` moves on to an engine that fits, and answers do not depend on the
//! clock (a deliberately slowed clock gives the same plans and explanations).

#![allow(clippy::wildcard_enum_match_arm)]

mod support;

use planner::{
    BoundSource, Clock, Engine, Limit, Options, Outcome, Structure, Task, Why, ground_with,
};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Duration;
use support::TaskBuilder;

/// A task whose planning graph needs gigabytes per level while the task itself is small:
/// one operator adds `wide` facts, a second step reaches the goal from one of them.
fn wide(wide: u32) -> Task {
    let adds: Vec<u32> = (2..2 + wide).collect();
    TaskBuilder::new(2 + wide as usize + 1)
        .init(&[0])
        .goal(&[1])
        .op(&[0], &adds, &[], &[])
        .op(&[2], &[1], &[], &[])
        .build()
}

fn with(engine: Engine, mb: usize) -> Options {
    Options {
        engine,
        max_memory_mb: Some(mb),
        ..Options::default()
    }
}

#[test]
fn a_graph_past_the_budget_stops_graphplan_with_its_size() {
    let task = wide(200_000);
    // The task itself is a few MiB; one graph level of 200,003 facts is ~4.7 GiB.
    assert!(task.bytes() < 8 << 20, "{}", task.bytes());
    let out = planner::solve(&task, &with(Engine::Graphplan, 64));
    match out {
        Outcome::LimitReached {
            limit:
                Limit::Memory {
                    budget,
                    needed,
                    what: Structure::PlanningGraph { .. },
                },
            ..
        } => {
            assert_eq!(budget, 64 << 20);
            assert!(needed > 4 << 30, "the graph's size is named: {needed}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn auto_moves_on_to_an_engine_that_fits_and_states_its_bounds() {
    let task = wide(200_000);
    let out = planner::solve(&task, &with(Engine::Auto, 64));
    match &out {
        Outcome::Solved {
            plan,
            engine: Engine::Ff,
            optimal,
            stats,
        } => {
            assert_eq!(plan.steps.len(), 2);
            assert_eq!(stats.bounds.upper, Some(2));
            assert!(stats.bounds.lower >= 1);
            assert_eq!(*optimal, stats.bounds.met());
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn optimal_on_a_graph_past_the_budget_is_a_memory_limit_not_an_abort() {
    let task = wide(200_000);
    let out = planner::solve(
        &task,
        &Options {
            optimal: true,
            ..with(Engine::Graphplan, 300)
        },
    );
    assert!(
        matches!(
            out,
            Outcome::LimitReached {
                limit: Limit::Memory {
                    what: Structure::PlanningGraph { .. },
                    ..
                },
                ..
            }
        ),
        "{out:?}"
    );
}

#[test]
fn the_memo_is_counted() {
    // Graphplan's backward search on gripper with 8 balls grows a memo of failing goal sets
    // far past one MiB before it proves its first level; the graph itself fits.
    let program = gripper(8);
    let task = planner::ground(&program).unwrap();
    let budget_mb = 1 + (task.bytes() >> 20);
    let out = planner::solve(&task, &with(Engine::Graphplan, budget_mb));
    match out {
        Outcome::LimitReached {
            limit: Limit::Memory { budget, needed, .. },
            stats,
        } => {
            assert!(needed > budget);
            assert!(stats.peak_bytes <= budget, "the peak is what was allowed");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn grounding_counts_its_table_and_watches_the_clock() {
    let program = support::compile(&support::frames(30));
    let tight = ground_with(
        &program,
        &Options {
            max_memory_mb: Some(1),
            ..Options::default()
        },
    );
    match tight {
        Err(planner::GroundError::Limit {
            limit:
                Limit::Memory {
                    what: Structure::Operators,
                    ..
                },
            ops,
        }) => assert!(ops > 0),
        other => panic!("{:?}", other.map(|t| t.ops.len())),
    }
    let late = ground_with(
        &program,
        &Options {
            timeout: Some(Duration::from_nanos(1)),
            ..Options::default()
        },
    );
    assert!(
        matches!(
            late,
            Err(planner::GroundError::Limit {
                limit: Limit::Time { .. },
                ..
            })
        ),
        "{:?}",
        late.map(|t| t.ops.len())
    );
    let cancelled = ground_with(
        &program,
        &Options {
            cancel: Some(Arc::new(AtomicBool::new(true))),
            ..Options::default()
        },
    );
    assert!(matches!(
        cancelled,
        Err(planner::GroundError::Limit {
            limit: Limit::Cancelled,
            ..
        })
    ));
    assert!(ground_with(&program, &Options::default()).is_ok());
}

#[test]
fn the_largest_timeout_is_accepted() {
    let task = wide(10);
    let out = planner::solve(
        &task,
        &Options {
            timeout: Some(Duration::MAX),
            ..Options::default()
        },
    );
    assert_eq!(out.plan().map(|p| p.steps.len()), Some(2));
}

/// Plans and explanations on a real clock and on one running 10,000 times too fast: a
/// wall-clock slice anywhere in the engines would give another answer on the slow one.
#[test]
fn a_slowed_clock_changes_no_answer() {
    let mut tasks: Vec<Task> = vec![
        planner::ground(&support::compile(&support::frames(2))).unwrap(),
        planner::ground(&support::compile(&support::frames(6))).unwrap(),
        planner::ground(&gripper(4)).unwrap(),
        planner::ground(&support::example("two_arms")).unwrap(),
        // Three goals that cannot hold together: the explanation is minimised.
        TaskBuilder::new(3)
            .goal(&[0, 1, 2])
            .op(&[], &[0, 1], &[2], &[])
            .op(&[], &[1, 2], &[0], &[])
            .op(&[], &[0, 2], &[1], &[])
            .build(),
    ];
    tasks.push(
        TaskBuilder::new(5)
            .goal(&[0, 1, 2, 3])
            .op(&[], &[0, 1], &[2], &[])
            .op(&[], &[1, 2], &[0], &[])
            .op(&[], &[0, 2], &[1], &[])
            .op(&[], &[3], &[], &[])
            .build(),
    );
    for (i, task) in tasks.iter().enumerate() {
        for engine in [Engine::Auto, Engine::Graphplan, Engine::Ff] {
            for optimal in [false, true] {
                if optimal && engine == Engine::Ff {
                    continue;
                }
                let run = |clock: Clock| {
                    planner::solve(
                        task,
                        &Options {
                            engine,
                            optimal,
                            timeout: Some(Duration::from_secs(100_000_000)),
                            clock,
                            ..Options::default()
                        },
                    )
                };
                let real = run(Clock::start());
                let slow = run(Clock::slowed(10_000));
                let key = |o: &Outcome| match o {
                    Outcome::Solved { plan, optimal, .. } => {
                        format!("plan {:?} optimal {optimal} {:?}", plan.steps, o.bounds())
                    }
                    Outcome::Unsolvable { why, .. } => format!("no plan {why:?}"),
                    Outcome::LimitReached { limit, .. } => format!("limit {limit:?}"),
                };
                assert_eq!(
                    key(&real),
                    key(&slow),
                    "task {i}, {engine:?}, optimal {optimal}"
                );
                assert!(
                    !matches!(real, Outcome::LimitReached { .. }),
                    "task {i}: {real:?}"
                );
            }
        }
    }
    // The minimised explanation names exactly the three goals that conflict.
    let out = planner::solve(&tasks[5], &Options::default());
    assert!(
        matches!(&out, Outcome::Unsolvable { why: Why::Memo { goals, .. }, .. } if goals.len() == 3),
        "{out:?}"
    );
}

#[test]
fn bounds_that_meet_make_an_answer_optimal() {
    // One arm, 2 frames: FF's 16 steps meet the resource-landmark bound, so `auto` stops
    // there without any step-optimal search.
    let task = planner::ground(&support::compile(&support::frames(2))).unwrap();
    let out = planner::solve(&task, &Options::default());
    match &out {
        Outcome::Solved {
            plan,
            optimal: true,
            stats,
            ..
        } => {
            assert_eq!(plan.steps.len(), 16);
            assert_eq!(stats.bounds.lower, 16);
            assert_eq!(stats.bounds.source, BoundSource::ResourceLandmarks);
            assert_eq!(stats.bounds.upper, Some(16));
        }
        other => panic!("{other:?}"),
    }
}

/// Gripper with `n` balls in PDDL (two rooms, two grippers), read by `lang::pddl`.
fn gripper(n: usize) -> lang::model::Program {
    let domain = include_str!("../../tests/pddl/gripper/domain.pddl");
    let balls: Vec<String> = (1..=n).map(|i| format!("ball{i}")).collect();
    let problem = format!(
        "(define (problem g{n}) (:domain gripper-strips)
  (:objects rooma roomb left right {})
  (:init (room rooma) (room roomb) (gripper left) (gripper right) (at-robby rooma)
         (free left) (free right) {})
  (:goal (and {})))",
        balls.join(" "),
        balls
            .iter()
            .map(|b| format!("(ball {b}) (at {b} rooma)"))
            .collect::<Vec<_>>()
            .join(" "),
        balls
            .iter()
            .map(|b| format!("(at {b} roomb)"))
            .collect::<Vec<_>>()
            .join(" ")
    );
    let mut db = lang::SourceDb::new();
    let d = db.add("domain.pddl", domain);
    let p = db.add("problem.pddl", &problem);
    let (program, diags) = lang::pddl::read(&db, d, p);
    match program {
        Some(p) => p,
        None => panic!("{}", lang::render_text(&db, &diags, false)),
    }
}

#[test]
fn the_memory_limit_names_the_graph_level_its_size_and_the_budget() {
    let task = wide(200_000);
    let out = planner::solve(&task, &with(Engine::Graphplan, 64));
    let Outcome::LimitReached { limit, stats } = &out else {
        panic!("{out:?}");
    };
    let text = planner::limit_progress(limit, stats);
    assert!(
        text.starts_with("the planning graph at level 1 would take ")
            && text.contains(" GiB of mutex matrices in all; the memory budget is 64.0 MiB"),
        "{text}"
    );
    // What was allowed is what the statistics call the peak: never more than the budget.
    assert!(stats.peak_bytes <= 64 << 20, "{}", stats.peak_bytes);
}
