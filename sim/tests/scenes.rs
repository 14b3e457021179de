//! The example cells run physically to "all joints verified": final tube poses within 1 mm and
//! 1° of their fixture targets, joint types equal to the goals. Headless, bounded, deterministic.

use sim::report::Report;
use sim::{SimConfig, demo, run_calls_in};

fn run(name: &str) -> Report {
    let ex = demo::example(name).expect("example exists");
    run_calls_in(&ex.spec, &ex.calls, SimConfig::default()).expect("cell builds")
}

fn assert_verified(name: &str, tubes: usize) -> Report {
    let r = run(name);
    assert!(r.all_verified(), "{name} not verified:\n{}", r.human());
    assert_eq!(r.final_poses.len(), tubes, "{name}");
    for p in &r.final_poses {
        let (mm, deg) = (
            p.error_mm.expect("in a fixture"),
            p.error_deg.expect("in a fixture"),
        );
        assert!(
            mm <= 1.0 && deg <= 1.0,
            "{name}: tube {} is {mm:.2} mm / {deg:.2}° off its fixture",
            p.name
        );
    }
    for g in &r.goals {
        assert_eq!(g.found, Some(g.expected), "{name}: {}", g.goal);
        assert!(g.welded, "{name}: {}", g.goal);
    }
    let hold = r.hold.as_ref().expect("hold check ran");
    assert!(hold.held, "{name}: hold check: {}", hold.note);
    assert!(
        !hold.lifted.is_empty(),
        "{name}: the lift test lifted nothing"
    );
    r
}

#[test]
fn corner_is_verified() {
    assert_verified("corner", 2);
}

#[test]
fn tee_is_verified() {
    let r = assert_verified("tee", 2);
    let j = r.joints.iter().find(|j| j.welded).expect("a welded joint");
    assert_eq!(j.stem.as_deref(), Some("stem"));
}

#[test]
fn butt_is_verified() {
    assert_verified("butt", 2);
}

#[test]
fn frame_is_verified_at_four_corners() {
    let r = assert_verified("frame", 4);
    assert_eq!(r.welds.len(), 4);
    assert_eq!(r.goals.len(), 4);
    // The whole frame is one welded assembly: lifting one tube raised all four.
    assert_eq!(r.hold.as_ref().map(|h| h.lifted.len()), Some(4));
}

#[test]
fn two_arms_build_two_frames() {
    let r = assert_verified("two_arms", 8);
    assert_eq!(r.welds.len(), 8);
    assert_eq!(r.hold.as_ref().map(|h| h.lifted.len()), Some(8));
}

#[test]
fn runs_are_deterministic() {
    let (a, b) = (run("corner"), run("corner"));
    assert_eq!(a.to_json(), b.to_json());
    assert_eq!(a.trace_json(), b.trace_json());
}
