//! Property tests on random tiny tasks (≤ 6 facts, ≤ 8 operators) against the brute-force
//! references in `planner::bfs`: solvable iff solvable, Graphplan's step count is the minimal
//! makespan, every plan validates, the same input gives the same plan. Fixed seed.

#![allow(clippy::wildcard_enum_match_arm)]

mod support;

use planner::reference::{self as bfs, Reference};
use planner::{Engine, Options, Outcome, Task};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use std::time::Duration;

fn task() -> impl Strategy<Value = Task> {
    support::random::task(6, 8, 3)
}

fn config() -> Config {
    Config {
        cases: 400,
        rng_seed: RngSeed::Fixed(0x5eed_a5a1),
        failure_persistence: None,
        ..Config::default()
    }
}

fn opts(engine: Engine) -> Options {
    Options {
        engine,
        timeout: Some(Duration::from_secs(20)),
        ..Options::default()
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn graphplan_agrees_with_brute_force(task in task()) {
        let seq = bfs::sequential(&task, 100_000);
        let par = bfs::parallel(&task, 100_000);
        let out = planner::solve(&task, &opts(Engine::Graphplan));
        match (&seq, &par, &out) {
            (Reference::Plan(s), Reference::Plan(p), Outcome::Solved { plan, optimal, .. }) => {
                prop_assert!(planner::validate(&task, plan).is_ok());
                prop_assert!(*optimal);
                prop_assert_eq!(plan.steps.len(), p.steps.len(), "makespan");
                prop_assert!(plan.steps.len() <= s.steps.len());
                prop_assert!(planner::validate(&task, p).is_ok());
            }
            (Reference::NoPlan { .. }, Reference::NoPlan { .. }, Outcome::Unsolvable { .. }) => {}
            _ => prop_assert!(false, "disagree: bfs {:?} / graphplan {:?}", seq, out),
        }
    }

    #[test]
    fn ff_agrees_on_solvability_and_validates(task in task()) {
        let seq = bfs::sequential(&task, 100_000);
        let par = bfs::parallel(&task, 100_000);
        let out = planner::solve(&task, &opts(Engine::Ff));
        match (&seq, &out) {
            (Reference::Plan(_), Outcome::Solved { plan, optimal, stats, .. }) => {
                prop_assert!(planner::validate(&task, plan).is_ok());
                // "Optimal" exactly when the bounds meet, and then it is.
                prop_assert_eq!(*optimal, stats.bounds.met());
                if let (true, Reference::Plan(p)) = (*optimal, &par) {
                    prop_assert_eq!(plan.steps.len(), p.steps.len());
                }
            }
            (Reference::NoPlan { .. }, Outcome::Unsolvable { .. }) => {}
            _ => prop_assert!(false, "disagree: bfs {:?} / ff {:?}", seq, out),
        }
    }

    #[test]
    fn auto_bounds_are_sound_and_optimal_means_they_meet(task in task()) {
        let par = bfs::parallel(&task, 100_000);
        let out = planner::solve(&task, &opts(Engine::Auto));
        match (&par, &out) {
            (Reference::Plan(p), Outcome::Solved { plan, optimal, stats, .. }) => {
                let best = p.steps.len();
                prop_assert!(stats.bounds.lower <= best, "lower bound {:?} above {}", stats.bounds, best);
                prop_assert_eq!(stats.bounds.upper, Some(plan.steps.len()));
                prop_assert_eq!(*optimal, stats.bounds.met());
                if *optimal {
                    prop_assert_eq!(plan.steps.len(), best);
                }
            }
            (Reference::NoPlan { .. }, Outcome::Unsolvable { .. }) => {}
            _ => prop_assert!(false, "disagree: bfs {:?} / auto {:?}", par, out),
        }
    }

    #[test]
    fn auto_is_deterministic(task in task()) {
        let a = planner::solve(&task, &opts(Engine::Auto));
        let b = planner::solve(&task, &opts(Engine::Auto));
        prop_assert_eq!(a.plan(), b.plan());
        prop_assert_eq!(
            std::mem::discriminant(&a),
            std::mem::discriminant(&b)
        );
    }

    #[test]
    fn packing_keeps_plans_valid(task in task()) {
        if let Reference::Plan(s) = bfs::sequential(&task, 100_000) {
            let packed = planner::pack::pack(&task, &s.linearize());
            prop_assert!(planner::validate(&task, &packed).is_ok());
            prop_assert!(packed.steps.len() <= s.steps.len());
            prop_assert_eq!(packed.n_actions(), s.n_actions());
        }
    }
}
