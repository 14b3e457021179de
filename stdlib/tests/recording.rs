//! The recording robot refuses what the symbolic cell forbids, naming the objects.

use crate::support::{CELL_LETS, cell, replay};
use stdlib::{Handle, Robot};

fn refused(body: &str) -> String {
    let (_, r) = replay(&format!("{CELL_LETS}{body}"), &cell());
    r.expect_err("the recording robot refuses").message
}

fn fine(body: &str) -> stdlib::RecordingRobot {
    let (robot, r) = replay(&format!("{CELL_LETS}{body}"), &cell());
    r.unwrap_or_else(|e| panic!("{e}\n{}", robot.render()));
    robot
}

const PLACE_T1: &str = "open(arm, f1); pick_and_place(arm, tray, f1, t1); close(arm, f1);\n";

#[test]
fn picking_needs_the_object_where_it_is_said_to_be() {
    assert!(
        refused("open(arm, f1); pick_and_place(arm, f2, f1, t1);")
            .contains("`t1` is not in `f2` (it is in `tray`)")
    );
    let r = fine(PLACE_T1);
    assert_eq!(r.location(Handle(4)), Some(Handle(2)));
}

#[test]
fn placing_needs_an_open_empty_fastener() {
    assert!(refused("pick_and_place(arm, tray, f1, t1);").contains("fastener `f1` is closed"));
    let m = refused(&format!(
        "{PLACE_T1}open(arm, f1); pick_and_place(arm, tray, f1, t2);"
    ));
    assert!(m.contains("fastener `f1` already holds `t1`"), "{m}");
}

#[test]
fn welding_needs_both_tubes_clamped_shut() {
    assert!(
        refused(&format!("{PLACE_T1}weld(arm, t1, t2);")).contains("`t2` lies loose in `tray`")
    );
    let m = refused(&format!(
        "{PLACE_T1}open(arm, f2); pick_and_place(arm, tray, f2, t2); weld(arm, t1, t2);"
    ));
    assert!(m.contains("`t2` is in fastener `f2`, which is open"), "{m}");
    assert!(
        refused(&format!("{PLACE_T1}weld(arm, t1, t1);")).contains("cannot be welded to itself")
    );
    let r = fine(&format!(
        "{PLACE_T1}open(arm, f2); pick_and_place(arm, tray, f2, t2); close(arm, f2); weld(arm, t1, t2);"
    ));
    assert_eq!(r.welds(), &[(Handle(4), Handle(5))]);
    r.check_goals().expect("corner90(t1, t2) is welded");
}

#[test]
fn a_welded_tube_does_not_move_alone_and_a_clamped_one_does_not_shift() {
    let setup = format!(
        "{PLACE_T1}open(arm, f2); pick_and_place(arm, tray, f2, t2); close(arm, f2); weld(arm, t1, t2);\n"
    );
    let m = refused(&format!(
        "{setup}open(arm, f1); pick_and_place(arm, f1, tray, t1);"
    ));
    assert!(m.contains("`t1` is welded to `t2`"), "{m}");
    assert!(
        refused(&format!("{PLACE_T1}offset_x(t1, 2.0);"))
            .contains("clamped in closed fastener `f1`")
    );
    fine(&format!("{PLACE_T1}open(arm, f1); offset_y(t1, -1.5);"));
}

#[test]
fn roles_and_reach_are_checked() {
    assert!(refused("weld(tray, t1, t2);").contains("`tray` is a container, not a robot"));
    assert!(refused("open(arm, t1);").contains("`t1` is a tube, not a fastener"));
    // Drop reach(arm, f2): the arm no longer reaches it.
    let mut scene = cell();
    scene
        .init
        .retain(|f| !(f.pred == "reach" && f.args == vec![Handle(0), Handle(3)]));
    let (_, r) = replay(&format!("{CELL_LETS}open(arm, f2);"), &scene);
    assert!(
        r.expect_err("out of reach")
            .message
            .contains("`arm` cannot reach `f2`")
    );
}

#[test]
fn missing_joints_are_reported_after_the_run() {
    let r = fine(PLACE_T1);
    let e = r.check_goals().expect_err("nothing welded");
    assert!(
        e.message.contains("goals not reached: corner90(t1, t2)"),
        "{e}"
    );
}

#[test]
fn the_trace_renders_with_names_steps_and_tracks() {
    let mut r = stdlib::RecordingRobot::new(&cell());
    r.begin_step(0).expect("ok");
    r.begin_track(0, Handle(0)).expect("ok");
    r.open(Handle(0), Handle(2)).expect("ok");
    r.log("hi");
    r.end_step(0).expect("ok");
    assert_eq!(
        r.render(),
        "step 1 begin_step(1)\nstep 1 [arm] track(arm)\nstep 1 [arm] open(arm, f1)\nstep 1 [arm] log: hi\nstep 1 end_step(1)\n"
    );
}
