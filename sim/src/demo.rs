//! Hand-built `SceneSpec`s with the geometry of `examples/*.asm` (corner, tee, butt, frame,
//! two_arms), and their plans as robot calls in plan order: for tests, benchmarks and trying
//! the sandbox without the front end. They mirror the example files; they do not read them.

use stdlib::welding::{self, Joint};
use stdlib::{Handle, Kind, Robot, RobotCall, RobotResult, SceneFact, SceneObject, SceneSpec};

/// A scene under construction.
#[derive(Default)]
pub struct SceneBuilder {
    spec: SceneSpec,
}

impl SceneBuilder {
    fn add(
        &mut self,
        name: &str,
        type_name: &str,
        kind: Kind,
        attrs: Vec<(&str, Vec<f64>)>,
    ) -> Handle {
        self.spec.objects.push(SceneObject {
            name: name.into(),
            type_name: type_name.into(),
            kind,
            attrs: attrs.into_iter().map(|(n, v)| (n.to_string(), v)).collect(),
        });
        Handle(self.spec.objects.len() as u32 - 1)
    }
    /// Add a robot with its base at `base` on the table plan and its `reach`, mm.
    pub fn robot(&mut self, name: &str, base: [f64; 2], reach: f64) -> Handle {
        self.add(
            name,
            "robot",
            Kind::Robot,
            vec![("base", base.to_vec()), ("reach", vec![reach])],
        )
    }
    /// Add a container (tray) centred at `at` on the table plan, mm.
    pub fn container(&mut self, name: &str, at: [f64; 2]) -> Handle {
        self.add(
            name,
            "container",
            Kind::Container,
            vec![("at", at.to_vec())],
        )
    }
    /// Add a fastener (clamp) at `at`, mm, its axis at `angle` degrees from the x axis.
    pub fn fastener(&mut self, name: &str, at: [f64; 2], angle: f64) -> Handle {
        self.add(
            name,
            "fastener",
            Kind::Fastener,
            vec![("at", at.to_vec()), ("angle", vec![angle])],
        )
    }
    /// Add a tube of `length` and `diameter`, mm.
    pub fn tube(&mut self, name: &str, length: f64, diameter: f64) -> Handle {
        self.add(
            name,
            "tube",
            Kind::Tube,
            vec![("length", vec![length]), ("diameter", vec![diameter])],
        )
    }
    /// Add the initial fact `pred(args…)`.
    pub fn init(&mut self, pred: &str, args: &[Handle]) {
        self.spec.init.push(SceneFact {
            pred: pred.into(),
            args: args.to_vec(),
        });
    }
    /// Add the goal `pred(args…)`.
    pub fn goal(&mut self, pred: &str, args: &[Handle]) {
        self.spec.goals.push(SceneFact {
            pred: pred.into(),
            args: args.to_vec(),
        });
    }
    /// The finished scene.
    pub fn build(self) -> SceneSpec {
        self.spec
    }
}

/// Make the calls in order, stopping at the first failure.
pub fn run_calls(robot: &mut dyn Robot, calls: &[RobotCall]) -> RobotResult {
    for c in calls {
        c.apply(robot)?;
    }
    Ok(())
}

/// An example scene and a valid plan for it, one action per step in the given order.
pub struct Example {
    /// The scene.
    pub spec: SceneSpec,
    /// The plan's robot calls, in order.
    pub calls: Vec<RobotCall>,
}

struct Plan {
    calls: Vec<RobotCall>,
    step: usize,
}

impl Plan {
    fn new() -> Plan {
        Plan {
            calls: Vec::new(),
            step: 0,
        }
    }
    /// One plan step holding the given actions (each a list of calls, opened by its track).
    fn step(&mut self, actions: Vec<Vec<RobotCall>>) {
        self.calls.push(RobotCall::BeginStep(self.step));
        for a in actions {
            for c in a {
                self.calls.push(match c {
                    RobotCall::BeginTrack { robot, .. } => RobotCall::BeginTrack {
                        step: self.step,
                        robot,
                    },
                    other @ (RobotCall::PickAndPlace { .. }
                    | RobotCall::OffsetX { .. }
                    | RobotCall::OffsetY { .. }
                    | RobotCall::Open { .. }
                    | RobotCall::Close { .. }
                    | RobotCall::Weld { .. }
                    | RobotCall::BeginStep(_)
                    | RobotCall::EndStep(_)) => other,
                });
            }
        }
        self.calls.push(RobotCall::EndStep(self.step));
        self.step += 1;
    }
}

fn weld(r: Handle, a: Handle, b: Handle) -> Vec<RobotCall> {
    vec![
        RobotCall::BeginTrack { step: 0, robot: r },
        RobotCall::Weld { robot: r, a, b },
    ]
}

fn pick(r: Handle, c: Handle, f: Handle, t: Handle) -> Vec<RobotCall> {
    vec![
        RobotCall::BeginTrack { step: 0, robot: r },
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

fn standard(arm: [f64; 2], reach: f64) -> (SceneBuilder, Handle, Handle) {
    let mut b = SceneBuilder::default();
    let r = b.robot("arm", arm, reach);
    let tray = b.container("tray", [-400.0, 250.0]);
    (b, r, tray)
}

/// A two-tube example: fixtures, tubes, the static fact and the goal.
fn pair(
    fixtures: [(&str, [f64; 2], f64); 2],
    tubes: [(&str, f64); 2],
    fixture_fact: &str,
    goal: &str,
) -> Example {
    let (mut b, r, tray) = standard([0.0, -450.0], 900.0);
    let f1 = b.fastener(fixtures[0].0, fixtures[0].1, fixtures[0].2);
    let f2 = b.fastener(fixtures[1].0, fixtures[1].1, fixtures[1].2);
    let t1 = b.tube(tubes[0].0, tubes[0].1, 25.0);
    let t2 = b.tube(tubes[1].0, tubes[1].1, 25.0);
    b.init(welding::IN, &[t1, tray]);
    b.init(welding::IN, &[t2, tray]);
    b.init(welding::EMPTY, &[f1]);
    b.init(welding::EMPTY, &[f2]);
    for p in [tray, f1, f2] {
        b.init(welding::REACH, &[r, p]);
    }
    b.init(fixture_fact, &[f1, f2]);
    b.goal(goal, &[t1, t2]);
    let mut plan = Plan::new();
    plan.step(vec![pick(r, tray, f1, t1)]);
    plan.step(vec![pick(r, tray, f2, t2)]);
    plan.step(vec![weld(r, t1, t2)]);
    Example {
        spec: b.build(),
        calls: plan.calls,
    }
}

/// `examples/corner.asm`: two tubes welded at a 90° corner.
pub fn corner() -> Example {
    pair(
        [("f1", [0.0, 0.0], 0.0), ("f2", [162.5, 137.5], 90.0)],
        [("tube1", 300.0), ("tube2", 300.0)],
        Joint::Corner90.relation(),
        Joint::Corner90.pred(),
    )
}

/// `examples/tee.asm`: a stem welded to the middle of a bar.
pub fn tee() -> Example {
    pair(
        [("f_stem", [0.0, 162.5], 90.0), ("f_bar", [0.0, 0.0], 0.0)],
        [("stem", 300.0), ("bar", 400.0)],
        Joint::Tee.relation(),
        Joint::Tee.pred(),
    )
}

/// `examples/butt.asm`: two tubes welded end to end.
pub fn butt() -> Example {
    pair(
        [("f1", [-150.0, 0.0], 0.0), ("f2", [150.0, 0.0], 0.0)],
        [("left", 300.0), ("right", 300.0)],
        Joint::Butt.relation(),
        Joint::Butt.pred(),
    )
}

/// Four fixtures of a pinwheel frame centred at `c` and four tubes, for robot `r` and tray `tray`.
fn frame_cell(
    b: &mut SceneBuilder,
    r: Handle,
    tray: Handle,
    c: [f64; 2],
    names: [&str; 4],
    tubes: [&str; 4],
) -> ([Handle; 4], [Handle; 4]) {
    let at = |dx: f64, dy: f64| [c[0] + dx, c[1] + dy];
    let f = [
        b.fastener(names[0], at(-12.5, -150.0), 0.0),
        b.fastener(names[1], at(150.0, -12.5), 90.0),
        b.fastener(names[2], at(12.5, 150.0), 0.0),
        b.fastener(names[3], at(-150.0, 12.5), 90.0),
    ];
    let t = tubes.map(|n| b.tube(n, 300.0, 25.0));
    for tube in t {
        b.init(welding::IN, &[tube, tray]);
    }
    for fx in f {
        b.init(welding::EMPTY, &[fx]);
    }
    b.init(welding::REACH, &[r, tray]);
    for fx in f {
        b.init(welding::REACH, &[r, fx]);
    }
    for i in 0..4 {
        b.init(Joint::Corner90.relation(), &[f[i], f[(i + 1) % 4]]);
    }
    for i in 0..4 {
        b.goal(Joint::Corner90.pred(), &[t[i], t[(i + 1) % 4]]);
    }
    (f, t)
}

/// `examples/frame.asm`: four tubes welded into a square frame by one arm.
pub fn frame() -> Example {
    let (mut b, r, tray) = standard([0.0, -450.0], 900.0);
    let (f, t) = frame_cell(
        &mut b,
        r,
        tray,
        [0.0, 0.0],
        ["f_bottom", "f_right", "f_top", "f_left"],
        ["bottom", "right", "top", "left"],
    );
    let mut plan = Plan::new();
    for i in 0..4 {
        plan.step(vec![pick(r, tray, f[i], t[i])]);
    }
    for i in 0..4 {
        plan.step(vec![weld(r, t[i], t[(i + 1) % 4])]);
    }
    Example {
        spec: b.build(),
        calls: plan.calls,
    }
}

/// `examples/two_arms.asm`: two arms, each with its own tray, working side by side.
pub fn two_arms() -> Example {
    let mut b = SceneBuilder::default();
    let west = b.robot("west", [-300.0, -450.0], 800.0);
    let east = b.robot("east", [300.0, -450.0], 800.0);
    let tray_w = b.container("tray_w", [-450.0, 250.0]);
    let tray_e = b.container("tray_e", [450.0, 250.0]);
    let (fw, tw) = frame_cell(
        &mut b,
        west,
        tray_w,
        [-250.0, 0.0],
        ["wb", "wr", "wt", "wl"],
        ["w1", "w2", "w3", "w4"],
    );
    let (fe, te) = frame_cell(
        &mut b,
        east,
        tray_e,
        [250.0, 0.0],
        ["eb", "er", "et", "el"],
        ["e1", "e2", "e3", "e4"],
    );
    let mut plan = Plan::new();
    for i in 0..4 {
        plan.step(vec![
            pick(west, tray_w, fw[i], tw[i]),
            pick(east, tray_e, fe[i], te[i]),
        ]);
    }
    for i in 0..4 {
        plan.step(vec![
            weld(west, tw[i], tw[(i + 1) % 4]),
            weld(east, te[i], te[(i + 1) % 4]),
        ]);
    }
    Example {
        spec: b.build(),
        calls: plan.calls,
    }
}

/// The examples by name.
pub fn example(name: &str) -> Option<Example> {
    match name {
        "corner" => Some(corner()),
        "tee" => Some(tee()),
        "butt" => Some(butt()),
        "frame" => Some(frame()),
        "two_arms" => Some(two_arms()),
        _ => None,
    }
}
