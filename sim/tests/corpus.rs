//! The adversarial corpus: cells and programs a real welding cell would refuse, each asserting
//! the exit code `asmplan run` would give (1 setup refused, 5 execution failed or goals unmet),
//! the named cause and the plan step; and acceptance cells that must verify (a tee-and-butt
//! ladder with one arm and with two, two arms sharing a tray).

use sim::demo::{self, SceneBuilder};
use sim::report::Report;
use sim::{Fault, SetupError, SimConfig, Verdict, run_calls_in};
use stdlib::{Handle, RobotCall, SceneSpec};

/// A plan under construction: steps of tracks of calls.
#[derive(Default)]
struct Calls {
    calls: Vec<RobotCall>,
    step: usize,
}

impl Calls {
    fn step(&mut self, tracks: Vec<(Handle, Vec<RobotCall>)>) -> &mut Calls {
        self.calls.push(RobotCall::BeginStep(self.step));
        for (robot, calls) in tracks {
            self.calls.push(RobotCall::BeginTrack {
                step: self.step,
                robot,
            });
            self.calls.extend(calls);
        }
        self.calls.push(RobotCall::EndStep(self.step));
        self.step += 1;
        self
    }
}

fn pick(r: Handle, c: Handle, f: Handle, t: Handle) -> Vec<RobotCall> {
    vec![
        RobotCall::Open {
            robot: r,
            fastener: f,
        },
        RobotCall::PickAndPlace {
            robot: r,
            from: c,
            to: f,
            object: t,
        },
        RobotCall::Close {
            robot: r,
            fastener: f,
        },
    ]
}

fn weld(r: Handle, a: Handle, b: Handle) -> Vec<RobotCall> {
    vec![RobotCall::Weld { robot: r, a, b }]
}

/// What `asmplan run` would exit with: 0 verified, 1 refused at setup, 5 failed or unmet.
fn exit_code(r: &Result<Report, SetupError>) -> u8 {
    match r {
        Err(_) => 1,
        Ok(r) if r.verdict == Verdict::AllVerified => 0,
        Ok(_) => 5,
    }
}

fn run(spec: &SceneSpec, calls: &[RobotCall], faults: Vec<Fault>) -> Result<Report, SetupError> {
    run_calls_in(spec, calls, SimConfig::default().with_faults(faults))
}

/// Refused at run time: exit 5, the cause in the failure's reason, at plan step `step` (1-based).
fn refused(r: &Result<Report, SetupError>, step: usize, cause: &str) {
    assert_eq!(exit_code(r), 5, "{cause}: {r:?}");
    let Ok(rep) = r else { unreachable!() };
    let f = rep
        .failure
        .as_ref()
        .unwrap_or_else(|| panic!("expected a failure ({cause}):\n{}", rep.human()));
    assert_eq!(f.step, Some(step - 1), "{cause}: {f}");
    assert!(f.reason.contains(cause), "expected `{cause}` in: {f}");
}

/// Refused before any motion: exit 1, the cause named.
fn refused_at_setup(r: &Result<Report, SetupError>, cause: &str) {
    assert_eq!(exit_code(r), 1, "{cause}");
    let Err(e) = r else { unreachable!() };
    assert!(e.to_string().contains(cause), "expected `{cause}` in: {e}");
}

/// A corner cell (as examples/corner.asm) with its handles, to mutate.
struct Corner {
    spec: SceneSpec,
    r: Handle,
    tray: Handle,
    f1: Handle,
    f2: Handle,
    t1: Handle,
    t2: Handle,
}

fn corner_with(reach: f64, len1: f64, len2: f64) -> Corner {
    let mut b = SceneBuilder::default();
    let r = b.robot("arm", [0.0, -450.0], reach);
    let tray = b.container("tray", [-400.0, 250.0]);
    let f1 = b.fastener("f1", [0.0, 0.0], 0.0);
    let f2 = b.fastener("f2", [162.5, 137.5], 90.0);
    let t1 = b.tube("tube1", len1, 25.0);
    let t2 = b.tube("tube2", len2, 25.0);
    b.init("in", &[t1, tray]);
    b.init("in", &[t2, tray]);
    for p in [tray, f1, f2] {
        b.init("reach", &[r, p]);
    }
    b.goal("corner90", &[t1, t2]);
    Corner {
        spec: b.build(),
        r,
        tray,
        f1,
        f2,
        t1,
        t2,
    }
}

impl Corner {
    fn plan(&self) -> Vec<RobotCall> {
        let mut c = Calls::default();
        c.step(vec![(self.r, pick(self.r, self.tray, self.f1, self.t1))])
            .step(vec![(self.r, pick(self.r, self.tray, self.f2, self.t2))])
            .step(vec![(self.r, weld(self.r, self.t1, self.t2))]);
        c.calls
    }
}

fn corner() -> Corner {
    corner_with(900.0, 300.0, 300.0)
}

/// Drop every call matching `f` from a plan.
fn without(calls: Vec<RobotCall>, f: impl Fn(&RobotCall) -> bool) -> Vec<RobotCall> {
    calls.into_iter().filter(|c| !f(c)).collect()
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

// ---- command rules: the same in the physics run as in `exec --dry-run` ----

#[test]
fn welding_unclamped_tubes_is_refused() {
    let c = corner();
    let calls = without(c.plan(), |x| matches!(x, RobotCall::Close { .. }));
    refused(&run(&c.spec.clone(), &calls, vec![]), 3, "which is open");
}

#[test]
fn opening_the_clamp_before_the_weld_is_refused() {
    let c = corner();
    let mut calls = c.plan();
    let at = calls
        .iter()
        .position(|x| matches!(x, RobotCall::Weld { .. }))
        .expect("weld");
    calls.insert(
        at,
        RobotCall::Open {
            robot: c.r,
            fastener: c.f1,
        },
    );
    refused(&run(&c.spec.clone(), &calls, vec![]), 3, "which is open");
}

#[test]
fn offsetting_a_clamped_tube_is_refused() {
    let c = corner();
    let mut calls = Calls::default();
    calls
        .step(vec![(c.r, pick(c.r, c.tray, c.f1, c.t1))])
        .step(vec![(
            c.r,
            vec![RobotCall::OffsetX {
                object: c.t1,
                mm: 10.0,
            }],
        )]);
    refused(
        &run(&c.spec.clone(), &calls.calls, vec![]),
        2,
        "cannot be shifted",
    );
}

#[test]
fn picking_a_tube_from_where_it_is_not_is_refused() {
    let c = corner();
    let mut calls = Calls::default();
    calls.step(vec![(c.r, pick(c.r, c.f2, c.f1, c.t1))]);
    refused(
        &run(&c.spec.clone(), &calls.calls, vec![]),
        1,
        "is not in `f2`",
    );
}

#[test]
fn placing_into_a_closed_fastener_is_refused() {
    let c = corner();
    let calls = without(c.plan(), |x| matches!(x, RobotCall::Open { .. }));
    refused(
        &run(&c.spec.clone(), &calls, vec![]),
        1,
        "is closed: open it",
    );
}

#[test]
fn placing_into_an_occupied_fastener_is_refused() {
    let c = corner();
    let mut calls = Calls::default();
    calls
        .step(vec![(c.r, pick(c.r, c.tray, c.f1, c.t1))])
        .step(vec![(c.r, pick(c.r, c.tray, c.f1, c.t2))]);
    refused(
        &run(&c.spec.clone(), &calls.calls, vec![]),
        2,
        "already holds",
    );
}

#[test]
fn working_a_clamp_the_program_says_is_out_of_reach_is_refused() {
    let c = corner();
    let mut spec = c.spec.clone();
    spec.init
        .retain(|f| !(f.pred == "reach" && f.args.get(1) == Some(&c.f2)));
    refused(&run(&spec, &c.plan(), vec![]), 2, "cannot reach `f2`");
}

#[test]
fn welding_a_tube_lying_in_the_tray_is_refused() {
    let c = corner();
    let mut calls = Calls::default();
    calls
        .step(vec![(c.r, pick(c.r, c.tray, c.f1, c.t1))])
        .step(vec![(c.r, weld(c.r, c.t1, c.t2))]);
    refused(&run(&c.spec.clone(), &calls.calls, vec![]), 2, "lies loose");
}

#[test]
fn commanding_a_robot_in_another_robots_track_is_refused() {
    let mut b = SceneBuilder::default();
    let west = b.robot("west", [-300.0, -450.0], 900.0);
    let east = b.robot("east", [300.0, -450.0], 900.0);
    let tray = b.container("tray", [-400.0, 250.0]);
    let f1 = b.fastener("f1", [0.0, 0.0], 0.0);
    let t1 = b.tube("tube1", 300.0, 25.0);
    b.init("in", &[t1, tray]);
    let mut calls = Calls::default();
    calls.step(vec![(west, pick(east, tray, f1, t1))]);
    refused(
        &run(&b.build(), &calls.calls, vec![]),
        1,
        "is commanded in `west`'s track",
    );
}

#[test]
fn a_domain_whose_pick_never_closes_cannot_weld() {
    let c = corner();
    let calls = without(c.plan(), |x| matches!(x, RobotCall::Close { .. }));
    let r = run(&c.spec.clone(), &calls, vec![]);
    refused(&r, 3, "close it before welding");
}

// ---- interference: exact geometry, zero tolerance ----

#[test]
fn a_tube_too_long_interferes_at_its_joint() {
    let c = corner_with(900.0, 303.0, 300.0);
    let r = run(&c.spec.clone(), &c.plan(), vec![]);
    refused(&r, 2, "interference");
    let f = r
        .as_ref()
        .ok()
        .and_then(|r| r.failure.clone())
        .expect("failure");
    assert!(f.reason.contains("by 1.50 mm"), "{f}");
}

#[test]
fn butt_tubes_too_long_interfere() {
    let ex = demo::butt();
    let mut spec = ex.spec.clone();
    set_attr(&mut spec, "right", "length", vec![301.0]);
    refused(&run(&spec, &ex.calls, vec![]), 2, "interference");
}

#[test]
fn clamps_whose_jaws_overlap_are_refused_before_motion() {
    let mut b = SceneBuilder::default();
    b.robot("arm", [0.0, -450.0], 900.0);
    let tray = b.container("tray", [-400.0, 250.0]);
    b.fastener("f1", [0.0, 0.0], 0.0);
    b.fastener("f2", [0.0, 60.0], 0.0);
    let t = b.tube("tube1", 300.0, 25.0);
    b.init("in", &[t, tray]);
    refused_at_setup(&run(&b.build(), &[], vec![]), "overlap by");
}

#[test]
fn tubes_that_do_not_touch_are_not_welded() {
    let c = corner_with(900.0, 296.0, 300.0);
    refused(&run(&c.spec.clone(), &c.plan(), vec![]), 3, "do not touch");
}

// ---- concurrency: all tracks of a step at once ----

fn shared_tray(pitch_ok: bool) -> (SceneSpec, Vec<RobotCall>) {
    let mut b = SceneBuilder::default();
    let (wx, ex) = if pitch_ok {
        (-450.0, 450.0)
    } else {
        (-300.0, 300.0)
    };
    let west = b.robot("west", [wx, -450.0], 900.0);
    let east = b.robot("east", [ex, -450.0], 900.0);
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
    let mut c = Calls::default();
    c.step(vec![
        (west, pick(west, tray, fw, tw)),
        (east, pick(east, tray, fe, te)),
    ]);
    (b.build(), c.calls)
}

#[test]
fn two_arms_grasping_neighbouring_slots_at_once_collide() {
    let (spec, calls) = shared_tray(false);
    let r = run(&spec, &calls, vec![]);
    assert_eq!(exit_code(&r), 5);
    let f = r
        .as_ref()
        .ok()
        .and_then(|r| r.failure.clone())
        .expect("failure");
    assert_eq!(f.step, Some(0), "{f}");
    assert!(
        f.reason.contains("`west`") && f.reason.contains("`east`"),
        "both arms named: {f}"
    );
}

#[test]
fn arms_on_overlapping_bases_are_refused_before_motion() {
    let mut b = SceneBuilder::default();
    b.robot("west", [0.0, -450.0], 900.0);
    b.robot("east", [50.0, -450.0], 900.0);
    refused_at_setup(&run(&b.build(), &[], vec![]), "overlapping bases");
}

#[test]
fn the_two_arm_example_runs_its_tracks_at_the_same_time() {
    let one = demo::frame();
    let two = demo::two_arms();
    let (a, b) = (
        run(&one.spec, &one.calls, vec![]).expect("frame"),
        run(&two.spec, &two.calls, vec![]).expect("two arms"),
    );
    assert!(b.all_verified(), "{}", b.human());
    // Two frames in the time of about one (not twice it): the program part of the run.
    let program_end = |r: &Report| {
        r.steps
            .iter()
            .flat_map(|s| s.commands.iter())
            .map(|c| c.end)
            .fold(0.0, f64::max)
    };
    assert!(
        program_end(&b) < 1.3 * program_end(&a),
        "two arms {:.1} s against one arm {:.1} s",
        program_end(&b),
        program_end(&a)
    );
}

// ---- kinematics: reach at the real points, payload ----

#[test]
fn a_tray_slot_beyond_the_reach_is_refused() {
    // The tray's centre is 750 mm from the base; the outer slot's grip point is farther.
    let c = corner_with(752.0, 300.0, 300.0);
    refused(
        &run(&c.spec.clone(), &c.plan(), vec![]),
        2,
        "beyond its reach",
    );
}

#[test]
fn a_fastener_beyond_the_reach_is_refused() {
    let c = corner();
    let mut spec = c.spec.clone();
    set_attr(&mut spec, "f2", "at", vec![162.5, 737.5]);
    let r = run(&spec, &c.plan(), vec![]);
    assert_eq!(exit_code(&r), 5);
    let f = r
        .as_ref()
        .ok()
        .and_then(|r| r.failure.clone())
        .expect("failure");
    assert!(
        f.reason.contains("unreachable") || f.reason.contains("joint limit"),
        "{f}"
    );
    assert_eq!(f.step, Some(1));
}

#[test]
fn a_tube_over_the_payload_is_refused_by_name() {
    let c = corner();
    let mut spec = c.spec.clone();
    set_attr(&mut spec, "arm", "payload", vec![0.2]);
    refused(
        &run(&spec, &c.plan(), vec![]),
        1,
        "payload: tube `tube1` weighs",
    );
}

#[test]
fn a_heavy_solid_tube_is_over_the_default_payload() {
    let c = corner();
    let mut spec = c.spec.clone();
    for t in ["tube1", "tube2"] {
        set_attr(&mut spec, t, "wall", vec![12.5]);
        set_attr(&mut spec, t, "density", vec![25000.0]);
    }
    set_attr(&mut spec, "tube1", "length", vec![1000.0]);
    let r = run(&spec, &c.plan(), vec![]);
    assert_eq!(exit_code(&r), 5);
}

#[test]
fn a_five_metre_tube_is_refused_at_setup() {
    let c = corner_with(900.0, 5000.0, 300.0);
    refused_at_setup(
        &run(&c.spec.clone(), &c.plan(), vec![]),
        "longer than 2000 mm",
    );
}

#[test]
fn a_reach_of_1e20_is_refused_at_setup() {
    let c = corner_with(1e20, 300.0, 300.0);
    refused_at_setup(
        &run(&c.spec.clone(), &c.plan(), vec![]),
        "outside 100..5000",
    );
}

// ---- the verdict judges what it reports ----

#[test]
fn an_unmet_in_goal_is_not_verified() {
    let c = corner();
    let mut spec = c.spec.clone();
    spec.goals.push(stdlib::SceneFact {
        pred: "in".into(),
        args: vec![c.t1, c.f2],
    });
    let r = run(&spec, &c.plan(), vec![]);
    assert_eq!(exit_code(&r), 5);
    let rep = r.expect("runs");
    assert_eq!(rep.verdict, Verdict::GoalsUnmet, "{}", rep.human());
    assert!(
        rep.places
            .iter()
            .any(|p| !p.verified && p.goal == "in(tube1, f2)")
    );
}

#[test]
fn a_met_in_goal_is_verified() {
    let c = corner();
    let mut spec = c.spec.clone();
    spec.goals.push(stdlib::SceneFact {
        pred: "in".into(),
        args: vec![c.t1, c.f1],
    });
    let rep = run(&spec, &c.plan(), vec![]).expect("runs");
    assert!(rep.all_verified(), "{}", rep.human());
}

// ---- faults name their cause ----

#[test]
fn a_moved_fastener_is_named_as_the_cause() {
    let ex = demo::butt();
    let r = run(
        &ex.spec,
        &ex.calls,
        vec![Fault::parse("moved:f2:0,30").expect("fault")],
    );
    refused(&r, 2, "`f2`");
    let f = r
        .as_ref()
        .ok()
        .and_then(|r| r.failure.clone())
        .expect("failure");
    assert!(
        f.reason.contains(
            "injected fault: fastener `f2` was displaced 0 mm along its axis and 30 mm across it"
        ),
        "{f}"
    );
}

#[test]
fn a_fastener_moved_slightly_across_leaves_a_tube_out_of_tolerance() {
    let ex = demo::corner();
    let r = run(
        &ex.spec,
        &ex.calls,
        vec![Fault::parse("moved:f1:0,1.5").expect("fault")],
    );
    assert_eq!(exit_code(&r), 5, "{r:?}");
}

// ---- acceptance: cells a real cell would build, which must verify ----

/// A ladder: two rails of two butted tubes each, and a rung teed between them.
/// `arms` = 1: one arm does everything; 2: west builds the west half, east the east half.
fn ladder(arms: usize) -> (SceneSpec, Vec<RobotCall>) {
    let mut b = SceneBuilder::default();
    let (west, east) = if arms == 1 {
        let r = b.robot("arm", [0.0, -500.0], 900.0);
        (r, r)
    } else {
        (
            b.robot("west", [-300.0, -500.0], 900.0),
            b.robot("east", [300.0, -500.0], 900.0),
        )
    };
    let tray_w = b.container("tray_w", [-450.0, -250.0]);
    let tray_e = b.container("tray_e", [450.0, -250.0]);
    // Rails along x at y = -100 and y = 225, each two 300 mm tubes butted at x = 0.
    let fa1 = b.fastener("fa1", [-150.0, -100.0], 0.0);
    let fa2 = b.fastener("fa2", [150.0, -100.0], 0.0);
    let fb1 = b.fastener("fb1", [-150.0, 225.0], 0.0);
    let fb2 = b.fastener("fb2", [150.0, 225.0], 0.0);
    // The rung along y at x = -150, its ends on both rails' sides.
    let fr = b.fastener("fr", [-150.0, 62.5], 90.0);
    let a1 = b.tube("a1", 300.0, 25.0);
    let a2 = b.tube("a2", 300.0, 25.0);
    let b1 = b.tube("b1", 300.0, 25.0);
    let b2 = b.tube("b2", 300.0, 25.0);
    let rung = b.tube("rung", 300.0, 25.0);
    for t in [a1, b1, rung] {
        b.init("in", &[t, tray_w]);
    }
    for t in [a2, b2] {
        b.init("in", &[t, tray_e]);
    }
    b.goal("butt", &[a1, a2]);
    b.goal("butt", &[b1, b2]);
    b.goal("tee", &[rung, a1]);
    b.goal("tee", &[rung, b1]);
    let mut c = Calls::default();
    if arms == 1 {
        let r = west;
        for (tray, f, t) in [
            (tray_w, fa1, a1),
            (tray_e, fa2, a2),
            (tray_w, fb1, b1),
            (tray_e, fb2, b2),
            (tray_w, fr, rung),
        ] {
            c.step(vec![(r, pick(r, tray, f, t))]);
        }
        for (x, y) in [(a1, a2), (b1, b2), (rung, a1), (rung, b1)] {
            c.step(vec![(r, weld(r, x, y))]);
        }
    } else {
        c.step(vec![
            (west, pick(west, tray_w, fa1, a1)),
            (east, pick(east, tray_e, fa2, a2)),
        ]);
        c.step(vec![
            (west, pick(west, tray_w, fb1, b1)),
            (east, pick(east, tray_e, fb2, b2)),
        ]);
        c.step(vec![(west, pick(west, tray_w, fr, rung))]);
        c.step(vec![(west, weld(west, a1, a2)), (east, weld(east, b1, b2))]);
        c.step(vec![(west, weld(west, rung, a1))]);
        c.step(vec![(west, weld(west, rung, b1))]);
    }
    (b.build(), c.calls)
}

fn assert_accepted(spec: &SceneSpec, calls: &[RobotCall]) -> Report {
    let r = run(spec, calls, vec![]);
    assert_eq!(
        exit_code(&r),
        0,
        "{}",
        match &r {
            Ok(r) => r.human(),
            Err(e) => e.to_string(),
        }
    );
    r.expect("verified")
}

#[test]
fn a_tee_and_butt_ladder_verifies_with_one_arm() {
    let (spec, calls) = ladder(1);
    let r = assert_accepted(&spec, &calls);
    let hold = r.hold.expect("hold check ran");
    assert!(hold.held, "{}", hold.note);
    assert_eq!(
        hold.lifted.len(),
        5,
        "every tube rose with the assembly: {}",
        hold.note
    );
}

#[test]
fn a_tee_and_butt_ladder_verifies_with_two_arms() {
    let (spec, calls) = ladder(2);
    let r = assert_accepted(&spec, &calls);
    assert_eq!(r.welds.len(), 4);
}

#[test]
fn two_arms_sharing_a_tray_take_slots_far_apart_at_once() {
    let mut b = SceneBuilder::default();
    let west = b.robot("west", [-450.0, -450.0], 900.0);
    let east = b.robot("east", [450.0, -450.0], 900.0);
    let tray = b.container("tray", [0.0, 300.0]);
    let fw = b.fastener("fw", [-300.0, -50.0], 0.0);
    let fe = b.fastener("fe", [300.0, -50.0], 0.0);
    let tw = b.tube("tw", 300.0, 25.0);
    let m1 = b.tube("m1", 300.0, 25.0);
    let m2 = b.tube("m2", 300.0, 25.0);
    let te = b.tube("te", 300.0, 25.0);
    for t in [tw, m1, m2, te] {
        b.init("in", &[t, tray]);
    }
    for (r, f) in [(west, fw), (east, fe)] {
        b.init("reach", &[r, tray]);
        b.init("reach", &[r, f]);
    }
    b.goal("in", &[tw, fw]);
    b.goal("in", &[te, fe]);
    let mut c = Calls::default();
    c.step(vec![
        (west, pick(west, tray, fw, tw)),
        (east, pick(east, tray, fe, te)),
    ]);
    assert_accepted(&b.build(), &c.calls);
}

#[test]
fn the_shared_tray_two_arm_runs_are_byte_identical() {
    let (spec, calls) = ladder(2);
    let (a, b) = (run(&spec, &calls, vec![]), run(&spec, &calls, vec![]));
    let (a, b) = (a.expect("runs"), b.expect("runs"));
    assert_eq!(a.to_json(), b.to_json());
    assert_eq!(a.trace_json(), b.trace_json());
}

/// Arm self-contact between non-adjacent links: the arm's own joints swept through folded
/// poses (elbow bent back, wrist pitched towards the upper arm) until a link other than its
/// neighbour touches; the watchdog names it as a self-collision of that arm. The arm standing
/// still at home is not one.
#[test]
fn arm_self_contact_between_non_adjacent_links_is_refused() {
    let ex = demo::frame();
    let mut cell = sim::Cell::new(&ex.spec, SimConfig::default()).expect("cell");
    for _ in 0..10 {
        assert_eq!(cell.tick(), Ok(()), "the arm at home touches nothing");
    }
    let home = cell.arms[0].joints;
    let mut found = None;
    'sweep: for elbow in [100.0_f64, 115.0, 130.0, 145.0, 156.0] {
        for wrist in [-120.0_f64, -90.0, -60.0, 60.0, 90.0, 120.0] {
            let mut q = home;
            q[1] = 60f64.to_radians();
            q[2] = elbow.to_radians();
            q[4] = wrist.to_radians();
            cell.arms[0].joints = q;
            for _ in 0..2 {
                if let Err(e) = cell.tick() {
                    found = Some((elbow, wrist, e));
                    break 'sweep;
                }
            }
        }
    }
    let (elbow, wrist, e) = found.expect("some folded pose touches the arm's own links");
    let on_arm = |p: &sim::PartName| matches!(p, sim::PartName::Link { arm, .. } | sim::PartName::Finger { arm } if arm == "arm");
    assert!(
        matches!(&e, sim::Cause::SelfCollision { part, hit } if on_arm(part) && on_arm(hit)),
        "elbow {elbow}°, wrist {wrist}°: {e}"
    );
    assert!(e.to_string().starts_with("self-collision: "), "{e}");
}
