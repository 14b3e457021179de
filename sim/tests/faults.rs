//! Every injected fault is caught at the plan step it breaks, with a reason naming the culprit;
//! a fastener out of reach fails at the first move there; missing geometry is a setup error.

use sim::report::Report;
use sim::{Fault, SimConfig, Verdict, demo, run_calls_in};

fn run_with(name: &str, faults: Vec<Fault>) -> Report {
    let ex = demo::example(name).expect("example exists");
    run_calls_in(
        &ex.spec,
        &ex.calls,
        SimConfig::default().with_faults(faults),
    )
    .expect("cell builds")
}

fn setup_error(r: Result<sim::Cell, sim::SetupError>) -> String {
    match r {
        Ok(_) => panic!("expected a setup error"),
        Err(e) => e.to_string(),
    }
}

fn failure(r: &Report) -> (Option<usize>, String, String) {
    let f = r
        .failure
        .as_ref()
        .unwrap_or_else(|| panic!("expected a failure:\n{}", r.human()));
    assert_eq!(r.verdict, Verdict::ExecutionFailed);
    (f.step, f.command.clone(), f.reason.clone())
}

#[test]
fn a_slipping_tube_is_caught_while_carried() {
    let r = run_with("frame", vec![Fault::Slip("right".into())]);
    let (step, command, reason) = failure(&r);
    assert_eq!(step, Some(1), "right is placed in step 2: {reason}");
    assert!(
        command.starts_with("pick_and_place(arm, tray, f_right, right)"),
        "{command}"
    );
    assert!(
        reason.contains("`right` slipped out of `arm`'s gripper"),
        "{reason}"
    );
    assert!(r.events.iter().any(|e| e.what.contains("fault injected")));
}

#[test]
fn a_missing_tube_is_caught_at_the_grasp() {
    let r = run_with("corner", vec![Fault::Missing("tube2".into())]);
    let (step, command, reason) = failure(&r);
    assert_eq!(step, Some(1), "{reason}");
    assert!(command.contains("tube2"), "{command}");
    assert!(
        reason.contains("fingers closed on nothing") && reason.contains("`tube2`"),
        "{reason}"
    );
}

#[test]
fn a_moved_fastener_is_caught_when_its_tube_is_set_in() {
    let r = run_with("tee", vec![Fault::parse("moved:f_bar").expect("fault")]);
    let (step, command, reason) = failure(&r);
    assert_eq!(step, Some(1), "f_bar is filled in step 2: {reason}");
    assert!(command.contains("f_bar"), "{command}");
    assert!(
        reason.contains("f_bar"),
        "the reason names the fastener: {reason}"
    );
}

#[test]
fn a_fastener_out_of_reach_fails_at_the_first_move_there() {
    let mut ex = demo::corner();
    let f2 = ex.spec.handle("f2").expect("f2");
    let obj = &mut ex.spec.objects[f2.idx()];
    for (n, v) in &mut obj.attrs {
        if n == "at" {
            *v = vec![700.0, 400.0];
        }
    }
    let r = run_calls_in(&ex.spec, &ex.calls, SimConfig::default()).expect("cell builds");
    let (step, command, reason) = failure(&r);
    assert_eq!(step, Some(1), "{reason}");
    // Opening f2 is the first thing the arm must reach it for.
    assert!(command.starts_with("open(arm, f2)"), "{command}");
    assert!(
        reason.contains("unreachable") && reason.contains("fastener `f2`"),
        "{reason}"
    );
    // It failed before moving: tube2 is still in the tray.
    let t2 = r
        .steps
        .last()
        .and_then(|s| s.tubes.iter().find(|t| t.name == "tube2"))
        .expect("state");
    assert!(
        matches!(&t2.state, sim::report::TubeStatus::InContainer { container } if container.starts_with("tray")),
        "{:?}",
        t2.state
    );
    assert!(t2.status().starts_with("in tray"), "{}", t2.status());
}

#[test]
fn missing_geometry_names_every_attribute() {
    let mut ex = demo::corner();
    for o in &mut ex.spec.objects {
        if o.name == "arm" || o.name == "f1" {
            o.attrs.retain(|(n, _)| n != "reach" && n != "angle");
        }
    }
    let e = setup_error(sim::Cell::new(&ex.spec, SimConfig::default()));
    assert!(e.contains("robot `arm` needs `reach"), "{e}");
    assert!(e.contains("fastener `f1` needs `angle"), "{e}");
}

#[test]
fn a_fault_on_an_unknown_object_is_a_setup_error() {
    let ex = demo::corner();
    let e = setup_error(sim::Cell::new(
        &ex.spec,
        SimConfig::default().with_faults(vec![Fault::Slip("f1".into())]),
    ));
    assert!(e.contains("no tube named `f1`"), "{e}");
}

#[test]
fn welding_tubes_that_do_not_touch_fails() {
    // Weld before the second tube is placed: the rules refuse it (tube2 lies loose in the
    // tray), before any motion.
    let ex = demo::corner();
    let mut calls = ex.calls.clone();
    let weld = calls
        .iter()
        .position(|c| matches!(c, stdlib::RobotCall::Weld { .. }))
        .expect("weld");
    let w = calls.remove(weld);
    calls.insert(5, w);
    let r = run_calls_in(&ex.spec, &calls, SimConfig::default()).expect("cell builds");
    let (_, command, reason) = failure(&r);
    assert!(command.starts_with("weld"), "{command}");
    assert!(reason.contains("`tube2` lies loose in `tray`"), "{reason}");
}

/// The documented limit (docs/sim.md, "What `moved:F:DX,0` misses"): the cradle has no axial
/// stop, so a fastener moved 2 mm along its own axis leaves the tube where the program released
/// it and the weld gap as designed: verified. Past 3 mm the weld is refused, but by the clamp
/// test (the tube's centre within 3 mm of the fastener's in plan), not by an opened gap. If an
/// axial stop is ever modelled, this test must change: the gap would open by DX.
#[test]
fn moved_along_the_axis_is_missed_up_to_3_mm_without_an_axial_stop() {
    let moved = |along| Fault::Moved {
        fastener: "f1".into(),
        along,
        across: 0.0,
    };
    let r = run_with("corner", vec![moved(2.0)]);
    assert_eq!(r.verdict, Verdict::AllVerified, "{}", r.human());
    let w = r.welds.first().expect("welded");
    assert!(w.gap.abs() < 0.5, "the designed gap, not 2 mm: {}", w.gap);
    let r = run_with("corner", vec![moved(5.0)]);
    let (step, _, reason) = failure(&r);
    assert_eq!(step, Some(2), "at the weld: {reason}");
    assert!(
        reason.contains("`tube1` is not held by a closed clamp")
            && reason.contains("`f1` was displaced 5 mm along its axis"),
        "{reason}"
    );
}
