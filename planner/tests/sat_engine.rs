//! The SAT engine against the references: on random small tasks (the generator of
//! properties.rs, with `uses` resources and operators that delete what they add back) it
//! agrees with Graphplan and with the brute-force parallel search on solvability and on the
//! minimal step count, and its plans validate; plan post-processing never lengthens a plan
//! and keeps it valid. Hand-made cases pin resource mutexes and the bounds short-cut.

#![allow(clippy::wildcard_enum_match_arm)]

mod support;

use planner::reference::{self as bfs, Reference};
use planner::{Engine, Options, Outcome, Plan, Task};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use std::time::Duration;
use support::TaskBuilder;

fn task() -> impl Strategy<Value = Task> {
    support::random::task(7, 10, 4)
}

fn config() -> Config {
    Config {
        cases: 400,
        rng_seed: RngSeed::Fixed(0x5a7_5eed),
        failure_persistence: None,
        ..Config::default()
    }
}

fn opts(engine: Engine, optimal: bool) -> Options {
    Options {
        engine,
        optimal,
        timeout: Some(Duration::from_secs(20)),
        ..Options::default()
    }
}

fn steps(out: &Outcome) -> Option<usize> {
    out.plan().map(|p| p.steps.len())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn sat_agrees_with_graphplan_and_brute_force(task in task()) {
        let par = bfs::parallel(&task, 100_000);
        let gp = planner::solve(&task, &opts(Engine::Graphplan, true));
        let sat = planner::solve(&task, &opts(Engine::Sat, true));
        match (&par, &gp, &sat) {
            (
                Reference::Plan(p),
                Outcome::Solved { .. },
                Outcome::Solved { plan, optimal, .. },
            ) => {
                prop_assert!(planner::validate(&task, plan).is_ok());
                prop_assert!(*optimal);
                prop_assert_eq!(steps(&sat), steps(&gp), "SAT and Graphplan step counts");
                prop_assert_eq!(plan.steps.len(), p.steps.len(), "minimal makespan");
            }
            (Reference::NoPlan { .. }, Outcome::Unsolvable { .. }, Outcome::Unsolvable { .. }) => {}
            _ => prop_assert!(false, "disagree: bfs {:?} / graphplan {:?} / sat {:?}", par, gp, sat),
        }
    }

    #[test]
    fn shortening_keeps_plans_valid_and_never_longer(task in task()) {
        if let Reference::Plan(s) = bfs::sequential(&task, 100_000) {
            // A deliberately wasteful plan: the shortest one with a useless detour doubled in.
            let mut seq = s.linearize();
            let copy = seq.clone();
            seq.extend(copy);
            let wasteful = Plan { steps: seq.iter().map(|&o| vec![o]).collect() };
            if planner::validate(&task, &wasteful).is_ok() {
                let short = planner::postprocess::shorten(&task, &wasteful);
                prop_assert!(planner::validate(&task, &short).is_ok());
                prop_assert!(short.n_actions() <= wasteful.n_actions());
                prop_assert!(short.steps.len() <= wasteful.steps.len());
                // Tiny tasks: the widening neighbourhood covers every reachable state, so the
                // detour goes and the fewest actions are found.
                prop_assert_eq!(short.n_actions(), s.n_actions());
            }
            let short = planner::postprocess::shorten(&task, &s);
            prop_assert!(planner::validate(&task, &short).is_ok());
            prop_assert_eq!(short.n_actions(), s.n_actions(), "a shortest plan stays as long");
        }
    }
}

/// Two operators that touch disjoint facts but `use` one robot: two steps, not one.
#[test]
fn a_shared_resource_serialises_independent_actions() {
    let task = TaskBuilder::new(2)
        .goal(&[0, 1])
        .op(&[], &[0], &[], &[7])
        .op(&[], &[1], &[], &[7])
        .build();
    let out = planner::solve(&task, &opts(Engine::Sat, true));
    assert_eq!(steps(&out), Some(2), "{out:?}");
    let free = TaskBuilder::new(2)
        .goal(&[0, 1])
        .op(&[], &[0], &[], &[7])
        .op(&[], &[1], &[], &[8])
        .build();
    let out = planner::solve(&free, &opts(Engine::Sat, true));
    assert_eq!(steps(&out), Some(1), "{out:?}");
}

/// An operator that deletes and re-adds a fact still conflicts with one that needs it
/// (`Task::conflicts`), so they take two steps.
#[test]
fn delete_and_re_add_still_interferes() {
    let mut task = TaskBuilder::new(3)
        .init(&[0])
        .goal(&[1, 2])
        .op(&[0], &[1], &[], &[])
        .op(&[], &[0, 2], &[], &[])
        .build();
    // TaskBuilder drops deletes that are also adds; put one back by hand.
    task.ops[1].del.push(planner::FactId(0));
    let out = planner::solve(&task, &opts(Engine::Sat, true));
    assert_eq!(steps(&out), Some(2), "{out:?}");
    let gp = planner::solve(&task, &opts(Engine::Graphplan, true));
    assert_eq!(steps(&gp), Some(2), "{gp:?}");
}

/// When FF's plan meets the lower bound no formula is solved at all.
#[test]
fn bounds_meeting_need_no_sat_call() {
    let task = TaskBuilder::new(3)
        .goal(&[0, 1, 2])
        .op(&[], &[0], &[], &[1])
        .op(&[], &[1], &[], &[1])
        .op(&[], &[2], &[], &[1])
        .build();
    let out = planner::solve(&task, &opts(Engine::Sat, true));
    match &out {
        Outcome::Solved {
            plan,
            optimal,
            stats,
            ..
        } => {
            assert_eq!(plan.steps.len(), 3);
            assert!(*optimal);
            assert_eq!(stats.bounds.lower, 3);
            assert!(
                stats.attempts.iter().any(|a| a.1.contains("no SAT call")),
                "{:?}",
                stats.attempts
            );
        }
        other => panic!("{other:?}"),
    }
}
