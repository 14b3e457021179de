//! The shipped examples plan as their headers promise (issue 3's "done when").

#![allow(clippy::wildcard_enum_match_arm)]

mod support;

use planner::{Engine, Options, Outcome};
use std::time::{Duration, Instant};
use support::{example, summary};

fn solve(name: &str, opts: &Options) -> (String, Outcome, Duration) {
    let program = example(name);
    let t0 = Instant::now();
    let task = planner::ground(&program).unwrap();
    let outcome = planner::solve(&task, opts);
    let took = t0.elapsed();
    (summary(&program, &task, &outcome), outcome, took)
}

#[test]
fn frame_is_eight_steps_proven_optimal() {
    let (text, outcome, _) = solve(
        "frame",
        &Options {
            optimal: true,
            ..Options::default()
        },
    );
    assert!(
        text.starts_with("solved by ") && text.contains(" in 8 steps, 8 actions, optimal\n"),
        "{text}"
    );
    assert!(matches!(outcome, Outcome::Solved { optimal: true, .. }));
}

#[test]
fn two_arms_work_in_parallel() {
    let (text, _, _) = solve("two_arms", &Options::default());
    assert!(
        text.starts_with("solved by ") && text.contains(" in 8 steps, 16 actions, optimal\n"),
        "{text}"
    );
}

#[test]
fn the_other_examples_solve() {
    for name in ["corner", "tee", "butt", "kitting"] {
        let (text, outcome, _) = solve(name, &Options::default());
        assert!(matches!(outcome, Outcome::Solved { .. }), "{name}: {text}");
    }
}

#[test]
fn kitting_needs_negative_preconditions() {
    let (text, _, _) = solve(
        "kitting",
        &Options {
            optimal: true,
            ..Options::default()
        },
    );
    assert!(
        text.starts_with("solved by ") && text.contains(" in 6 steps, 6 actions, optimal\n"),
        "{text}"
    );
}

#[test]
fn no_plan_unreachable_names_the_goal() {
    let (text, outcome, took) = solve("no_plan_unreachable", &Options::default());
    assert!(
        text.starts_with("no plan: no action can ever make this goal true: corner90(tube1, tube2)"),
        "{text}"
    );
    assert!(matches!(outcome, Outcome::Unsolvable { .. }));
    assert!(took < Duration::from_secs(1));
}

#[test]
fn no_plan_conflict_names_both_goals() {
    let (text, outcome, took) = solve("no_plan_conflict", &Options::default());
    assert!(matches!(outcome, Outcome::Unsolvable { .. }), "{text}");
    assert!(
        text.contains("corner90(tube1, tube2)") && text.contains("corner90(tube1, tube3)"),
        "{text}"
    );
    assert!(took < Duration::from_secs(1), "{took:?}");
}

#[test]
fn every_engine_agrees_on_frame() {
    for engine in [Engine::Graphplan, Engine::Ff, Engine::Bfs, Engine::Auto] {
        let (text, outcome, _) = solve(
            "frame",
            &Options {
                engine,
                ..Options::default()
            },
        );
        match outcome {
            Outcome::Solved { plan, .. } => assert_eq!(plan.n_actions(), 8, "{engine:?}: {text}"),
            other => panic!("{engine:?}: {other:?}"),
        }
    }
}
