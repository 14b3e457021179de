//! The motion trace (`asmplan run --trace FILE`): a header with every body of the cell and its
//! shapes (enough to draw it), then frames at 30 Hz of simulated time with the pose of every
//! moving body, each arm's joint angles and finger opening, and the events on the same clock.
//! The format is documented in docs/sim.md ("The motion trace"); `TRACE_VERSION` names it.
//! It reads the rapier world; it knows nothing of programs, plans or goals.

use crate::physics::{Part, Phys};
use rapier3d::prelude::*;
use serde::Serialize;

/// Bumped whenever a field changes meaning or goes away (new fields may be added freely).
pub const TRACE_VERSION: u32 = 1;
/// Frames per second of simulated time.
pub const TRACE_HZ: u32 = 30;
/// The most bytes of frames one trace holds (about 20 minutes of a two-arm cell); then the
/// recording stops and `truncated` says so.
pub const TRACE_BUDGET_BYTES: usize = 96 << 20;

/// One collider shape of a body, in the body's frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ShapeOut {
    /// `cuboid` (`half`: half extents), `capsule` (`a`, `b`: the axis ends, `radius`) or `ball`
    /// (`radius`), in the body's frame moved by `pose`.
    #[serde(rename = "type")]
    pub kind: &'static str,
    /// Half extents of a cuboid, mm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub half: Option<[f32; 3]>,
    /// One end of a capsule's axis, mm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub a: Option<[f32; 3]>,
    /// The other end of a capsule's axis, mm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub b: Option<[f32; 3]>,
    /// Radius of a capsule or ball, mm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub radius: Option<f32>,
    /// The shape's pose in its body: `[x, y, z, qx, qy, qz, qw]`.
    pub pose: [f32; 7],
}

/// One rigid body of the cell and its shapes, as the trace header lists it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BodyOut {
    /// Index of the body in `bodies`; frames list the moving ones in `moving` order.
    pub id: usize,
    /// `table`, `tray`, `cradle`, `jaw`, `tube`, `link`, `finger`.
    pub part: &'static str,
    /// The object it belongs to (tube, fastener, container or robot name; `table`).
    pub object: String,
    /// For links: 0 turret, 1 upper arm, 2 forearm, 3 wrist, 4 tool; for fingers and jaws: which.
    pub index: u32,
    /// False for fixed bodies (their `pose` never changes).
    pub moves: bool,
    /// The pose at the start: `[x, y, z, qx, qy, qz, qw]`.
    pub pose: [f32; 7],
    /// Its collider shapes.
    pub shapes: Vec<ShapeOut>,
}

/// One arm's name and dimensions, mm.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ArmOut {
    /// The robot's name in the scene.
    pub name: String,
    /// Where the base axis stands on the table plan, mm.
    pub base: [f64; 2],
    /// The declared reach, mm.
    pub reach: f64,
    /// Height of the shoulder axis above the table top, mm.
    pub shoulder_height: f64,
    /// Upper arm, shoulder to elbow, mm.
    pub upper: f64,
    /// Forearm, elbow to wrist centre, mm.
    pub fore: f64,
    /// Wrist centre to tool centre point, mm.
    pub tool: f64,
}

/// The moving bodies' poses and the arms' state at one instant.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrameOut {
    /// Simulated time, s.
    pub t: f64,
    /// The 1-based plan step running (`null`: between steps or in the final checks).
    pub step: Option<usize>,
    /// One pose per moving body, in `moving` order: `[x, y, z, qx, qy, qz, qw]`.
    pub poses: Vec<[f32; 7]>,
    /// Each arm's six joint angles, radians.
    pub joints: Vec<[f32; 6]>,
    /// Each arm's finger opening: inner face from the tool's centre plane, mm.
    pub fingers: Vec<f32>,
}

/// What kind of thing an event is; serialised as its lower-case word.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum EventKind {
    /// An arm grasped a tube.
    Grasp,
    /// An arm let go of a tube.
    Release,
    /// Two tubes were welded.
    Weld,
    /// An injected fault acted (a `slip:` grip giving way).
    Fault,
    /// The run failed.
    Failure,
    /// The program's `log`/`print`.
    Log,
    /// Anything else: a recovery motion, where a repaired plan starts, the trace truncated.
    Note,
}

impl EventKind {
    /// The kind's word, as serialised (`grasp`, `release`, …).
    pub fn word(self) -> &'static str {
        match self {
            EventKind::Grasp => "grasp",
            EventKind::Release => "release",
            EventKind::Weld => "weld",
            EventKind::Fault => "fault",
            EventKind::Failure => "failure",
            EventKind::Log => "log",
            EventKind::Note => "note",
        }
    }
}

/// An event on the trace's clock.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TraceEvent {
    /// Simulated time, s.
    pub t: f64,
    /// The 1-based plan step running (`null`: between steps or in the final checks).
    pub step: Option<usize>,
    /// `grasp`, `release`, `weld`, `fault`, `failure`, `log`, `note`.
    pub kind: EventKind,
    /// What happened, in words.
    pub what: String,
}

/// The whole trace, serialised as one JSON object.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Trace {
    /// Always `asmplan-trace`.
    pub format: &'static str,
    /// The format version, `TRACE_VERSION`.
    pub version: u32,
    /// `mm`, `rad`, `s`, `kg`; z up, the table top at z = 0.
    pub units: [&'static str; 4],
    /// Frames per second of simulated time, `TRACE_HZ`.
    pub rate_hz: u32,
    /// Physics time step, s.
    pub dt: f64,
    /// Every body of the cell, fixed and moving.
    pub bodies: Vec<BodyOut>,
    /// Ids of the bodies that move, the order of every frame's `poses`.
    pub moving: Vec<usize>,
    /// Each arm's dimensions.
    pub arms: Vec<ArmOut>,
    /// The frames, in time order.
    pub frames: Vec<FrameOut>,
    /// The events, in time order.
    pub events: Vec<TraceEvent>,
    /// Whether frames were dropped because the trace reached `TRACE_BUDGET_BYTES`.
    pub truncated: bool,
    /// Estimated JSON size of the frames recorded so far, bytes.
    #[serde(skip)]
    pub bytes: usize,
    #[serde(skip)]
    handles: Vec<RigidBodyHandle>,
}

fn r(x: f32, unit: f32) -> f32 {
    ((f64::from(x) / f64::from(unit)).round() * f64::from(unit)) as f32
}

/// A pose as `[x, y, z, qx, qy, qz, qw]`, rounded to 0.01 mm and 1e-5.
pub fn pose7(p: &Pose) -> [f32; 7] {
    let t = p.translation;
    let q = p.rotation;
    [
        r(t.x, 0.01),
        r(t.y, 0.01),
        r(t.z, 0.01),
        r(q.x, 1e-5),
        r(q.y, 1e-5),
        r(q.z, 1e-5),
        r(q.w, 1e-5),
    ]
}

fn v3(v: Vector) -> [f32; 3] {
    [r(v.x, 0.01), r(v.y, 0.01), r(v.z, 0.01)]
}

fn part_name(p: Option<Part>) -> (&'static str, u32) {
    match p {
        Some(Part::Table) | None => ("table", 0),
        Some(Part::Tray(_)) => ("tray", 0),
        Some(Part::Pad(_)) => ("cradle", 0),
        Some(Part::Jaw(_)) => ("jaw", 0),
        Some(Part::Tube(_)) => ("tube", 0),
        Some(Part::Link(_, l)) => ("link", l),
        Some(Part::Finger(_, k)) => ("finger", k),
    }
}

impl Trace {
    /// The header of the cell as built: every body and its shapes. `name` names a part's object.
    pub fn new(phys: &Phys, dt: f64, arms: Vec<ArmOut>, name: impl Fn(Part) -> String) -> Trace {
        let mut bodies = Vec::new();
        let mut handles = Vec::new();
        let mut moving = Vec::new();
        for (h, body) in phys.world.bodies.iter() {
            let mut shapes = Vec::new();
            let mut part = None;
            for ch in body.colliders() {
                let Some(c) = phys.world.colliders.get(*ch) else {
                    continue;
                };
                part = part.or(Part::decode(c.user_data));
                let pose = c
                    .position_wrt_parent()
                    .map_or([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], pose7);
                let s = c.shape();
                let out = if let Some(b) = s.as_cuboid() {
                    ShapeOut {
                        kind: "cuboid",
                        half: Some(v3(b.half_extents)),
                        a: None,
                        b: None,
                        radius: None,
                        pose,
                    }
                } else if let Some(cap) = s.as_capsule() {
                    ShapeOut {
                        kind: "capsule",
                        half: None,
                        a: Some(v3(cap.segment.a)),
                        b: Some(v3(cap.segment.b)),
                        radius: Some(r(cap.radius, 0.01)),
                        pose,
                    }
                } else if let Some(ball) = s.as_ball() {
                    ShapeOut {
                        kind: "ball",
                        half: None,
                        a: None,
                        b: None,
                        radius: Some(r(ball.radius, 0.01)),
                        pose,
                    }
                } else {
                    continue;
                };
                shapes.push(out);
            }
            let (kind, mut index) = part_name(part);
            if let Some(Part::Jaw(_)) = part {
                index = bodies
                    .iter()
                    .filter(|b: &&BodyOut| {
                        b.part == "jaw" && Some(&b.object) == part.map(&name).as_ref()
                    })
                    .count() as u32;
            }
            let id = bodies.len();
            let moves = !body.is_fixed();
            if moves {
                moving.push(id);
            }
            bodies.push(BodyOut {
                id,
                part: kind,
                object: part.map_or_else(|| "table".to_string(), &name),
                index,
                moves,
                pose: pose7(body.position()),
                shapes,
            });
            handles.push(h);
        }
        Trace {
            format: "asmplan-trace",
            version: TRACE_VERSION,
            units: ["mm", "rad", "s", "kg"],
            rate_hz: TRACE_HZ,
            dt,
            bodies,
            moving,
            arms,
            frames: Vec::new(),
            events: Vec::new(),
            truncated: false,
            bytes: 0,
            handles,
        }
    }

    /// Record one frame (unless the budget is spent).
    pub fn frame(
        &mut self,
        phys: &Phys,
        t: f64,
        step: Option<usize>,
        joints: Vec<[f32; 6]>,
        fingers: Vec<f32>,
    ) {
        if self.truncated {
            return;
        }
        let poses: Vec<[f32; 7]> = self
            .moving
            .iter()
            .map(|&id| {
                phys.world
                    .bodies
                    .get(self.handles[id])
                    .map_or([0.0; 7], |b| pose7(b.position()))
            })
            .collect();
        // About 9 bytes a number in JSON.
        let size = 40 + 9 * (7 * poses.len() + 7 * joints.len());
        if self.bytes + size > TRACE_BUDGET_BYTES {
            self.truncated = true;
            self.events.push(TraceEvent {
                t,
                step,
                kind: EventKind::Note,
                what: format!(
                    "trace truncated: more than {} MiB of frames; later frames are not recorded",
                    TRACE_BUDGET_BYTES >> 20
                ),
            });
            return;
        }
        self.bytes += size;
        self.frames.push(FrameOut {
            t: (t * 1e6).round() / 1e6,
            step: step.map(|s| s + 1),
            poses,
            joints,
            fingers,
        });
    }

    /// The trace as compact JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }
}
