//! The observation reads the cell from the physics, not from what the program believes: a
//! displaced fastener is not usable (no `empty` fact), a placed tube is `in` its fastener, a
//! tube knocked off its fixture is loose although the program believes it clamped, a weld is
//! a joint fact of the type its tubes form.

use nalgebra::{Isometry3, Translation3, UnitQuaternion};
use sim::{Cell, Fault, Seen, SimConfig, demo, run_calls};
use stdlib::RobotCall;

/// The calls of the first `n` plan steps of an example.
fn first_steps(calls: &[RobotCall], n: usize) -> &[RobotCall] {
    let end = calls
        .iter()
        .position(|c| *c == RobotCall::EndStep(n - 1))
        .expect("the step exists");
    &calls[..=end]
}

#[test]
fn the_observation_reads_the_physics_not_the_belief() {
    let ex = demo::corner();
    let moved = Fault::Moved {
        fastener: "f2".into(),
        along: 0.0,
        across: 30.0,
    };
    let mut cell =
        Cell::new(&ex.spec, SimConfig::default().with_faults(vec![moved])).expect("cell");
    let o = cell.observe();
    assert_eq!(
        o.fact_texts(&ex.spec),
        ["empty(f1)", "in(tube1, tray)", "in(tube2, tray)"],
        "f2 stands displaced: not usable"
    );
    let f2 = o.fasteners.iter().find(|f| f.name == "f2").expect("f2");
    assert!(
        !f2.usable && (f2.displaced_mm - 30.0).abs() < 0.01,
        "{f2:?}"
    );
    assert!(o.arms.iter().all(|a| a.holding.is_none()));

    assert_eq!(run_calls(&mut cell, first_steps(&ex.calls, 1)), Ok(()));
    let o = cell.observe();
    assert_eq!(o.fact_texts(&ex.spec), ["in(tube1, f1)", "in(tube2, tray)"]);

    // Knock tube1 off its fixture onto the table: the program still believes it in f1.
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
    let o = cell.observe();
    assert_eq!(o.tubes[0].seen, Seen::Loose, "{:?}", o.tubes[0]);
    assert_eq!(o.fact_texts(&ex.spec), ["empty(f1)", "in(tube2, tray)"]);
}

#[test]
fn a_weld_is_observed_as_the_joint_its_tubes_form() {
    let ex = demo::tee();
    let mut cell = Cell::new(&ex.spec, SimConfig::default()).expect("cell");
    assert_eq!(run_calls(&mut cell, &ex.calls), Ok(()));
    let o = cell.observe();
    let facts = o.fact_texts(&ex.spec);
    assert!(
        facts.contains(&"tee(stem, bar)".to_string()),
        "the stem first: {facts:?}"
    );
    assert!(facts.contains(&"in(stem, f_stem)".to_string()), "{facts:?}");
    assert_eq!(o.welds.len(), 1);
}
