//! A failure's cause is data: the right `Cause` variant with the names and numbers of what went
//! wrong (an arm beyond its reach or its span, interference, a collision, a slip, an injected
//! fault), its words are the report's `reason`, its JSON has a `kind` tag; events carry the
//! kind set where they happened.

use nalgebra::Point3;
use sim::motion::Waypoint;
use sim::report::{EventKind, Failure, Report};
use sim::{Cause, Cell, Fault, PartName, Place, SimConfig, demo, run_calls_in};
use stdlib::{RobotCall, SceneSpec};

fn run(spec: &SceneSpec, calls: &[RobotCall], faults: Vec<Fault>) -> Report {
    run_calls_in(spec, calls, SimConfig::default().with_faults(faults)).expect("cell builds")
}

fn failure(r: &Report) -> &Failure {
    let f = r
        .failure
        .as_ref()
        .unwrap_or_else(|| panic!("expected a failure:\n{}", r.human()));
    assert_eq!(f.reason, f.words(), "the reason is the cause's words");
    f
}

fn set_attr(spec: &mut SceneSpec, object: &str, attr: &str, v: Vec<f64>) {
    let o = spec
        .objects
        .iter_mut()
        .find(|o| o.name == object)
        .expect("object");
    o.attrs.retain(|(n, _)| n != attr);
    o.attrs.push((attr.to_string(), v));
}

fn fastener(name: &str) -> Place {
    Place::Fastener { name: name.into() }
}

#[test]
fn a_pose_below_the_arms_span_is_beyond_span_with_the_ik_numbers() {
    // Within the declared reach on the plan (890 of 900 mm), but far below the table: the
    // wrist would have to be farther from the shoulder than the stretched arm.
    let ex = demo::corner();
    let cell = Cell::new(&ex.spec, SimConfig::default()).expect("cell");
    let wp = Waypoint {
        at: Point3::new(0.0, -450.0 + 890.0, -300.0),
        yaw: 0.0,
    };
    let e = cell
        .check_reach(0, wp, &fastener("f1"))
        .expect_err("out of span");
    let Cause::BeyondSpan {
        arm,
        place,
        needed_mm,
        available_mm,
    } = &e
    else {
        panic!("expected BeyondSpan: {e:?}");
    };
    assert_eq!((arm.as_str(), place), ("arm", &fastener("f1")));
    assert!(needed_mm > available_mm, "{needed_mm} > {available_mm}");
    assert!(e.is_unreachable());
    assert!(
        e.to_string()
            .starts_with("unreachable: `arm` cannot reach fastener `f1`: its wrist would need "),
        "{e}"
    );
}

#[test]
fn a_fastener_beyond_the_reach_is_beyond_reach_with_its_distance() {
    let mut ex = demo::corner();
    set_attr(&mut ex.spec, "f2", "at", vec![700.0, 400.0]);
    let r = run(&ex.spec, &ex.calls, vec![]);
    let f = failure(&r);
    assert_eq!(f.step, Some(1));
    let Cause::BeyondReach {
        arm,
        place,
        distance_mm,
        reach_mm,
        ..
    } = &f.cause
    else {
        panic!("expected BeyondReach: {:?}", f.cause);
    };
    assert_eq!((arm.as_str(), place), ("arm", &fastener("f2")));
    assert_eq!(*reach_mm, 900.0);
    assert!(*distance_mm > 900.0, "{distance_mm}");
}

#[test]
fn a_tube_too_long_is_interference_naming_the_tube_it_would_overlap() {
    let mut ex = demo::corner();
    set_attr(&mut ex.spec, "tube1", "length", vec![303.0]);
    let r = run(&ex.spec, &ex.calls, vec![]);
    let f = failure(&r);
    assert_eq!(f.step, Some(1), "{f}");
    let Cause::Interference {
        tube,
        place,
        with,
        overlap_mm,
    } = &f.cause
    else {
        panic!("expected Interference: {:?}", f.cause);
    };
    assert_eq!((tube.as_str(), place), ("tube2", &fastener("f2")));
    assert_eq!(
        **with,
        PartName::Tube {
            name: "tube1".into(),
            held_by: None
        }
    );
    assert!((overlap_mm - 1.5).abs() < 0.01, "{overlap_mm}");
    assert!(
        f.reason.contains("would overlap tube `tube1` by 1.50 mm"),
        "{f}"
    );
}

#[test]
fn two_arms_grasping_neighbouring_slots_collide_naming_both_arms() {
    let mut b = demo::SceneBuilder::default();
    let west = b.robot("west", [-300.0, -450.0], 900.0);
    let east = b.robot("east", [300.0, -450.0], 900.0);
    let tray = b.container("tray", [0.0, 300.0]);
    let fw = b.fastener("fw", [-300.0, -50.0], 0.0);
    let fe = b.fastener("fe", [300.0, -50.0], 0.0);
    let tw = b.tube("tw", 300.0, 25.0);
    let te = b.tube("te", 300.0, 25.0);
    b.init("in", &[tw, tray]);
    b.init("in", &[te, tray]);
    for (r, f) in [(west, fw), (east, fe)] {
        b.init("reach", &[r, tray]);
        b.init("reach", &[r, f]);
    }
    let mut calls = vec![RobotCall::BeginStep(0)];
    for (r, f, t) in [(west, fw, tw), (east, fe, te)] {
        calls.push(RobotCall::BeginTrack { step: 0, robot: r });
        calls.push(RobotCall::Open {
            robot: r,
            fastener: f,
        });
        calls.push(RobotCall::PickAndPlace {
            robot: r,
            from: tray,
            to: f,
            object: t,
        });
    }
    calls.push(RobotCall::EndStep(0));
    let r = run(&b.build(), &calls, vec![]);
    let f = failure(&r);
    assert_eq!(f.step, Some(0), "{f}");
    let arm_of = |p: &PartName| {
        let (PartName::Link { arm, .. } | PartName::Finger { arm }) = p else {
            panic!("an arm's part, not {p:?}");
        };
        arm.clone()
    };
    let Cause::ArmsCollide { part, hit } = &f.cause else {
        panic!("expected ArmsCollide: {:?}", f.cause);
    };
    let mut arms = [arm_of(part), arm_of(hit)];
    arms.sort();
    assert_eq!(arms, ["east", "west"]);
    assert!(f.cause.is_collision());
}

#[test]
fn a_slipping_tube_is_slipped_from_the_arm_and_the_fault_is_named() {
    let ex = demo::corner();
    let r = run(&ex.spec, &ex.calls, vec![Fault::Slip("tube1".into())]);
    let f = failure(&r);
    assert_eq!(f.step, Some(0), "{f}");
    let Cause::Slipped {
        tube, arm, off_mm, ..
    } = &f.cause
    else {
        panic!("expected Slipped: {:?}", f.cause);
    };
    assert_eq!((tube.as_str(), arm.as_str()), ("tube1", "arm"));
    assert!(*off_mm > 2.0, "{off_mm}");
    assert_eq!(f.injected, [Fault::Slip("tube1".into())]);
    assert!(
        f.reason
            .ends_with(" [injected fault: the grip on `tube1` was made to give way]"),
        "{f}"
    );
}

#[test]
fn a_displaced_fastener_fails_at_the_weld_with_the_fault_beside_the_cause() {
    let ex = demo::corner();
    let moved = Fault::Moved {
        fastener: "f1".into(),
        along: 5.0,
        across: 0.0,
    };
    let r = run(&ex.spec, &ex.calls, vec![moved.clone()]);
    let f = failure(&r);
    assert_eq!(f.step, Some(2), "at the weld: {f}");
    assert_eq!(
        f.cause,
        Cause::NotClamped {
            tube: "tube1".into()
        }
    );
    assert_eq!(f.injected, [moved]);
    assert_eq!(
        f.reason,
        "cannot weld: tube `tube1` is not held by a closed clamp [injected fault: fastener `f1` was displaced 5 mm along its axis and 0 mm across it]"
    );
}

#[test]
fn a_missing_tube_is_a_grasp_that_closed_on_nothing() {
    let ex = demo::corner();
    let r = run(&ex.spec, &ex.calls, vec![Fault::Missing("tube2".into())]);
    let f = failure(&r);
    assert_eq!(
        f.cause,
        Cause::ClosedOnNothing {
            tube: "tube2".into(),
            place: Place::Container {
                name: "tray".into()
            },
        }
    );
}

#[test]
fn events_carry_the_kind_set_where_they_happen() {
    let ex = demo::corner();
    let r = run(&ex.spec, &ex.calls, vec![Fault::Slip("tube1".into())]);
    let kinds = |k: EventKind| r.events.iter().filter(move |e| e.kind == k);
    assert!(kinds(EventKind::Grasp).all(|e| e.what.contains(" grasped ")));
    assert!(kinds(EventKind::Fault).all(|e| e.what.starts_with("fault injected: the grip")));
    assert_eq!(kinds(EventKind::Fault).count(), 1);
    assert_eq!(kinds(EventKind::Failure).count(), 1);
    assert!(kinds(EventKind::Grasp).count() >= 1);
    // The trace's events are the report's, kind for kind, as the same words.
    let trace: Vec<EventKind> = r.trace.events.iter().map(|e| e.kind).collect();
    let report: Vec<EventKind> = r.events.iter().map(|e| e.kind).collect();
    assert_eq!(trace, report);
    let v: serde_json::Value = serde_json::from_str(&r.trace_json()).expect("trace json");
    assert_eq!(v["events"][0]["kind"], "grasp", "{}", v["events"]);

    let ok = run(&ex.spec, &ex.calls, vec![]);
    for (k, n) in [
        (EventKind::Grasp, 2),
        (EventKind::Release, 2),
        (EventKind::Weld, 1),
    ] {
        let got: Vec<&str> = ok
            .events
            .iter()
            .filter(|e| e.kind == k)
            .map(|e| e.what.as_str())
            .collect();
        assert!(got.len() >= n, "{k:?}: {got:?}");
    }
    assert!(
        ok.events
            .iter()
            .filter(|e| e.kind == EventKind::Weld)
            .all(|e| e.what.starts_with("welded `tube1` to `tube2`"))
    );
}

#[test]
fn the_json_failure_has_a_tagged_cause_beside_its_reason() {
    let mut ex = demo::corner();
    set_attr(&mut ex.spec, "f2", "at", vec![700.0, 400.0]);
    let r = run(&ex.spec, &ex.calls, vec![]);
    let v: serde_json::Value = serde_json::from_str(&r.to_json()).expect("json");
    let f = &v["failure"];
    assert_eq!(f["cause"]["kind"], "beyond_reach", "{f}");
    assert_eq!(f["cause"]["arm"], "arm");
    assert_eq!(f["cause"]["place"]["kind"], "fastener");
    assert_eq!(f["cause"]["place"]["name"], "f2");
    assert_eq!(f["cause"]["reach_mm"], 900.0);
    assert!(
        f["reason"]
            .as_str()
            .is_some_and(|s| s.starts_with("unreachable: fastener `f2`: the tool point")),
        "{f}"
    );
    assert!(f["recovering_from"].is_null() && f["injected"] == serde_json::json!([]));
    assert!(
        v["events"]
            .as_array()
            .is_some_and(|e| e.iter().all(|e| e["kind"].is_string()))
    );
}
