//! The report's fixed sets of words come with their data: a tube's `state` (beside `status`),
//! a command's `result` (beside `outcome`), a goal's `why` (beside `note`), and a failed
//! recovery's `RecoveryError`. The words stay what they were.

use nalgebra::{Isometry3, Translation3, UnitQuaternion};
use sim::report::{CommandResult, GoalMiss, Report, StepRecord, TubeState, TubeStatus};
use sim::{Cause, Cell, Fault, RecoveryError, SimConfig, demo, run_calls, run_calls_in};
use stdlib::RobotCall;

/// The calls of the first `n` plan steps of an example.
fn first_steps(calls: &[RobotCall], n: usize) -> &[RobotCall] {
    let end = calls
        .iter()
        .position(|c| *c == RobotCall::EndStep(n - 1))
        .expect("the step exists");
    &calls[..=end]
}

fn tube<'a>(rec: &'a StepRecord, name: &str) -> &'a TubeState {
    rec.tubes
        .iter()
        .find(|t| t.name == name)
        .unwrap_or_else(|| panic!("{name} in {rec:?}"))
}

fn last_step(r: &Report) -> &StepRecord {
    r.steps
        .iter()
        .rev()
        .find(|s| !s.tubes.is_empty())
        .expect("a step with tube states")
}

#[test]
fn a_placed_tube_is_clamped_and_the_others_are_in_their_tray() {
    let ex = demo::corner();
    let r = run_calls_in(&ex.spec, &ex.calls, SimConfig::default()).expect("cell builds");
    let first = &r.steps[0];
    let t1 = tube(first, "tube1");
    assert_eq!(
        t1.state,
        TubeStatus::Clamped {
            fastener: "f1".into()
        }
    );
    assert_eq!(t1.status(), "clamped in f1");
    let t2 = tube(first, "tube2");
    assert_eq!(
        t2.state,
        TubeStatus::InContainer {
            container: "tray".into()
        }
    );
    assert_eq!(t2.status(), "in tray");
    for s in &r.steps {
        for c in &s.commands {
            assert_eq!(c.result, CommandResult::Ok, "{}", c.call);
            assert!(c.result.is_ok() && c.result.cause().is_none());
            assert_eq!(c.outcome(), "ok");
        }
    }
    assert!(
        r.goals
            .iter()
            .all(|g| g.verified && g.why.is_none() && g.note.is_empty())
    );
}

#[test]
fn a_missing_tube_is_missing_and_its_pick_failed_with_the_cause() {
    let ex = demo::corner();
    let faults = vec![Fault::Missing("tube2".into())];
    let r = run_calls_in(
        &ex.spec,
        &ex.calls,
        SimConfig::default().with_faults(faults),
    )
    .expect("cell builds");
    let t2 = tube(last_step(&r), "tube2");
    assert_eq!(t2.state, TubeStatus::Missing);
    assert_eq!(t2.status(), "missing");
    let failed: Vec<_> = r
        .steps
        .iter()
        .flat_map(|s| &s.commands)
        .filter(|c| !c.result.is_ok())
        .collect();
    assert_eq!(failed.len(), 1, "{failed:?}");
    let c = failed[0];
    assert!(
        c.call.starts_with("pick_and_place(arm, tray, f2, tube2)"),
        "{}",
        c.call
    );
    let cause = c.result.cause().expect("a failed command has a cause");
    assert!(
        matches!(cause, Cause::ClosedOnNothing { tube, .. } if tube == "tube2"),
        "{cause:?}"
    );
    assert_eq!(c.outcome(), cause.to_string());
    // The run's failure is the same cause (before the injected fault is named).
    let f = r.failure.as_ref().expect("failed");
    assert_eq!(&f.cause, cause);
}

#[test]
fn a_goal_not_welded_says_so_as_data() {
    let ex = demo::corner();
    let r = run_calls_in(&ex.spec, first_steps(&ex.calls, 2), SimConfig::default())
        .expect("cell builds");
    let g = &r.goals[0];
    assert!(!g.verified);
    assert_eq!(g.why, Some(GoalMiss::NotWelded));
    assert_eq!(g.note, "not welded");
}

#[test]
fn a_tube_knocked_onto_the_table_is_loose() {
    let ex = demo::corner();
    let mut cell = Cell::new(&ex.spec, SimConfig::default()).expect("cell");
    assert_eq!(run_calls(&mut cell, first_steps(&ex.calls, 1)), Ok(()));
    let h = cell.tubes[0]
        .collider
        .and_then(|c| cell.phys.world.colliders.get(c))
        .and_then(|c| c.parent())
        .expect("tube1's body");
    let off = Isometry3::from_parts(
        Translation3::new(300.0, 300.0, 12.6),
        UnitQuaternion::identity(),
    );
    cell.phys.world.bodies[h].set_position(sim::physics::to_pose(&off), true);
    for _ in 0..24 {
        let _ = cell.tick();
    }
    let states = cell.tube_states();
    assert_eq!(states[0].state, TubeStatus::Loose);
    assert_eq!(states[0].status(), "loose");
}

/// Two arms: west's grip gives way while east carries `e2` in the same step.
fn two_arms_failed() -> Cell {
    let ex = demo::two_arms();
    let config = SimConfig::default().with_faults(vec![Fault::Slip("w2".into())]);
    let mut cell = Cell::new(&ex.spec, config).expect("cell");
    assert!(run_calls(&mut cell, &ex.calls).is_err());
    cell
}

#[test]
fn a_carried_tube_is_held_and_the_other_tracks_command_was_stopped() {
    let cell = two_arms_failed();
    let rec = cell
        .records
        .iter()
        .rev()
        .find(|r| !r.tubes.is_empty())
        .expect("the failed step's record");
    let e2 = tube(rec, "e2");
    assert_eq!(e2.state, TubeStatus::Held { arm: "east".into() });
    assert_eq!(e2.status(), "held by east");
    let west = rec
        .commands
        .iter()
        .find(|c| c.call.contains("(west,") && c.result.cause().is_some())
        .expect("west's failed command");
    assert!(
        matches!(west.result.cause(), Some(Cause::Slipped { tube, arm, .. }) if tube == "w2" && arm == "west"),
        "{:?}",
        west.result
    );
    let east = rec
        .commands
        .iter()
        .find(|c| c.call.contains("(east,") && c.result == CommandResult::Stopped)
        .expect("east's stopped command");
    assert_eq!(east.outcome(), "stopped: another track failed");
}

#[test]
fn a_recovery_that_fails_returns_its_failure_as_data() {
    let mut cell = two_arms_failed();
    let first = cell.failure.clone().expect("failed");
    // The step bound is reached on the recovery's first motion.
    cell.config.max_steps = cell.steps + 1;
    let err = cell
        .recover()
        .expect_err("the recovery runs out of physics steps");
    let RecoveryError::Failed { failure } = &err else {
        panic!("{err:?}");
    };
    assert!(
        matches!(failure.cause, Cause::StepBound { max_steps } if max_steps == cell.config.max_steps),
        "{failure:?}"
    );
    assert!(
        failure.command.starts_with("recovery("),
        "{}",
        failure.command
    );
    assert_eq!(failure.recovering_from.as_deref(), Some(&first));
    assert_eq!(err.failure(), Some(&**failure));
    // The words are the failure's, as `Cell::recover` gave them before; it is the run's now.
    assert_eq!(err.to_string(), failure.to_string());
    assert_eq!(cell.failure.as_ref(), Some(&**failure));
    let rec = cell
        .records
        .iter()
        .flat_map(|r| &r.commands)
        .find(|c| c.call == failure.command)
        .expect("the recovery's command record");
    assert_eq!(rec.result.cause(), Some(&failure.cause));
}

#[test]
fn a_recovery_that_succeeds_puts_the_carried_tube_back() {
    let mut cell = two_arms_failed();
    let done = cell.recover().expect("recovers");
    assert!(
        done.contains(&"`east` puts `e2` back in container `tray_e`".to_string()),
        "{done:?}"
    );
    let seen = cell.observe();
    let e2 = seen.tubes.iter().find(|t| t.name == "e2").expect("e2");
    assert_eq!(e2.seen, sim::Seen::Container("tray_e".into()));
    // The step states say what the observation sees: on its tray, though put back 75 mm
    // along its axis from the tray's centre line.
    let states = cell.tube_states();
    for t in &states {
        let seen = &seen
            .tubes
            .iter()
            .find(|s| s.name == t.name)
            .expect("seen")
            .seen;
        if let sim::Seen::Container(c) = seen {
            assert_eq!(
                t.state,
                TubeStatus::InContainer {
                    container: c.clone()
                },
                "{}",
                t.name
            );
        }
    }
    let e2 = states.iter().find(|t| t.name == "e2").expect("e2");
    assert_eq!(e2.status(), "in tray_e");
}

#[test]
fn tubes_on_a_shifted_tray_are_in_it() {
    // two_arms' trays lie off their tubes' centres: before any pick every tube is in its tray.
    let ex = demo::two_arms();
    let cell = Cell::new(&ex.spec, SimConfig::default()).expect("cell");
    for t in cell.tube_states() {
        let tray = if t.name.starts_with('w') {
            "tray_w"
        } else {
            "tray_e"
        };
        assert_eq!(
            t.state,
            TubeStatus::InContainer {
                container: tray.into()
            },
            "{}",
            t.name
        );
    }
}

#[test]
fn the_json_has_the_typed_fields_beside_the_words() {
    let ex = demo::corner();
    let faults = vec![Fault::Missing("tube2".into())];
    let r = run_calls_in(
        &ex.spec,
        &ex.calls,
        SimConfig::default().with_faults(faults),
    )
    .expect("cell builds");
    let v: serde_json::Value = serde_json::from_str(&r.to_json()).expect("JSON");
    let steps = v["steps"].as_array().expect("steps");
    let t1 = &steps[0]["tubes"][0];
    assert_eq!(t1["name"], "tube1");
    assert_eq!(t1["status"], "clamped in f1");
    assert_eq!(
        t1["state"],
        serde_json::json!({"kind": "clamped", "fastener": "f1"})
    );
    let t2 = &steps[0]["tubes"][1];
    assert_eq!(t2["status"], "missing");
    assert_eq!(t2["state"], serde_json::json!({"kind": "missing"}));
    let mut keys: Vec<&str> = t1
        .as_object()
        .expect("object")
        .keys()
        .map(String::as_str)
        .collect();
    keys.sort_unstable();
    assert_eq!(
        keys,
        ["centre", "name", "state", "status", "tilt_deg", "yaw_deg"]
    );
    let ok = &steps[0]["commands"][0];
    assert_eq!(ok["outcome"], "ok");
    assert_eq!(ok["result"], serde_json::json!({"kind": "ok"}));
    let failed = steps
        .iter()
        .flat_map(|s| s["commands"].as_array().expect("commands"))
        .find(|c| c["outcome"] != "ok")
        .expect("the failed command");
    assert_eq!(failed["result"]["kind"], "failed");
    assert_eq!(failed["result"]["cause"]["kind"], "closed_on_nothing");
    assert_eq!(failed["result"]["cause"]["tube"], "tube2");
    assert_eq!(
        failed["outcome"],
        "grasp failed at container `tray`: the fingers closed on nothing (tube `tube2` is not there)"
    );
    let g = &v["goals"][0];
    assert_eq!(g["note"], "not welded");
    assert_eq!(g["why"], serde_json::json!({"kind": "not_welded"}));
}
