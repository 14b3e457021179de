//! The vocabulary of motion, as plain data: tool waypoints, the pieces (`Micro`) a robot
//! command is made of, the commands waiting in a track (`Cmd`), a track's queue (`Track`),
//! and the heights and speeds the motions use. It knows no `Cell` and no physics: `ops` and
//! `commands` build these, `tracks` runs them.

use crate::cause::Place;
use nalgebra::{Point3, Vector3};
use std::collections::VecDeque;
use std::f64::consts::PI;
use stdlib::Handle;

/// Straight moves in free space, mm/s.
pub const FAST: f64 = 600.0;
/// Straight moves near parts, mm/s.
pub const SLOW: f64 = 150.0;
/// Tool turning speed, rad/s.
pub const TURN: f64 = 3.0;
/// Height of the tool centre point when carrying or travelling, mm above the table.
pub const TRAVEL_Z: f64 = 130.0;
/// The tool stands this high above a place before descending to it, mm.
pub const APPROACH: f64 = 70.0;
/// A tube is released this far above its seat and drops onto it, mm.
pub const RELEASE_DROP: f64 = 0.3;

/// A tool target: the tool centre point and the tool's yaw on the table plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Waypoint {
    /// Tool centre point, mm, world frame.
    pub at: Point3<f64>,
    /// Tool yaw on the table plan (the tool's x axis), radians.
    pub yaw: f64,
}

/// The yaw equal to `yaw` modulo half a turn that lies nearest `near` (grippers are symmetric).
pub fn nearest_half_turn(yaw: f64, near: f64) -> f64 {
    let mut d = (yaw - near) % PI;
    if d > PI / 2.0 {
        d -= PI;
    }
    if d < -PI / 2.0 {
        d += PI;
    }
    near + d
}

/// Where a tool move goes.
#[derive(Clone, Debug, PartialEq)]
pub enum Goal {
    /// To a waypoint.
    To(Waypoint),
    /// Straight up from wherever the tool is when the move starts, to travel height.
    Up,
}

/// One piece of a command: a motion (tool, fingers, jaws, waiting) or an instant action.
#[derive(Clone, Debug, PartialEq)]
pub enum Micro {
    /// Move the tool in a straight line, IK at every tick; `place` names it in failures.
    Tool {
        arm: usize,
        goal: Goal,
        speed: f64,
        place: Place,
    },
    /// Open or close the fingers to `gap` (inner face from the tool's centre plane).
    Fingers { arm: usize, gap: f64 },
    /// Move a clamp's jaws to `gap` from its axis.
    Jaws { clamp: usize, gap: f64 },
    /// Let the cell run with nothing commanded.
    Wait { seconds: f64 },
    /// Which tube the arm's fingers may touch from now on.
    Target { arm: usize, tube: Option<usize> },
    /// Form the grasp, if both fingers touch the tube.
    Attach {
        arm: usize,
        tube: usize,
        place: Place,
    },
    /// Let go of the held tube.
    Release { arm: usize },
    /// The tube must lie in the seat of `place` as it physically stands.
    CheckSeated {
        tube: usize,
        place: Handle,
        name: Place,
    },
    /// Record the clamp as closed or open.
    ClampState { clamp: usize, closed: bool },
    /// Weld two tubes as they lie.
    Weld { arm: usize, a: usize, b: usize },
}

impl Micro {
    /// A straight tool move to `wp`.
    pub fn tool(arm: usize, wp: Waypoint, speed: f64, place: &Place) -> Micro {
        Micro::Tool {
            arm,
            goal: Goal::To(wp),
            speed,
            place: place.clone(),
        }
    }

    /// The tool's rise to travel height, then no tube to touch.
    pub fn retreat(arm: usize) -> [Micro; 2] {
        [
            Micro::Tool {
                arm,
                goal: Goal::Up,
                speed: SLOW,
                place: Place::Retreat,
            },
            Micro::Target { arm, tube: None },
        ]
    }
}

/// A robot command waiting in a track.
#[derive(Clone, Debug, PartialEq)]
pub enum Cmd {
    /// `pick_and_place(robot, from, to, object)`.
    Pick {
        robot: Handle,
        from: Handle,
        to: Handle,
        object: Handle,
    },
    /// `offset_x` / `offset_y`: shift a free tube, by the track's robot if any.
    Offset {
        object: Handle,
        dx: f64,
        dy: f64,
        robot: Option<Handle>,
    },
    /// `open` / `close`.
    Clamp {
        robot: Handle,
        fastener: Handle,
        close: bool,
    },
    /// `weld(robot, a, b)`.
    Weld { robot: Handle, a: Handle, b: Handle },
}

/// A motion in progress: interpolation from where it started.
#[derive(Clone, Debug)]
pub(crate) enum Active {
    Tool {
        arm: usize,
        start: Vector3<f64>,
        end: Vector3<f64>,
        yaw0: f64,
        yaw1: f64,
        place: Place,
        slip_at: u64,
    },
    Fingers {
        arm: usize,
        g0: f64,
        g1: f64,
    },
    Jaws {
        clamp: usize,
        g0: f64,
        g1: f64,
    },
    Wait,
}

/// One track of a step: its robot's commands in order, and where it is in them.
pub struct Track {
    /// The robot whose track it is (`None`: commands outside a step or the final checks).
    pub robot: Option<Handle>,
    /// The commands not started yet, each with its call as written.
    pub cmds: VecDeque<(String, Cmd)>,
    /// The running command's pieces not started yet.
    pub(crate) micros: VecDeque<Micro>,
    /// The motion running, its tick and its number of ticks.
    pub(crate) active: Option<(Active, u64, u64)>,
    /// The command running and its record's index in the step record.
    pub(crate) running: Option<(String, usize)>,
}

impl Track {
    /// An empty track of `robot`.
    pub fn new(robot: Option<Handle>) -> Track {
        Track {
            robot,
            cmds: VecDeque::new(),
            micros: VecDeque::new(),
            active: None,
            running: None,
        }
    }

    /// A track that runs `micros` and nothing else.
    pub(crate) fn of_micros(micros: Vec<Micro>) -> Track {
        let mut t = Track::new(None);
        t.micros = micros.into();
        t
    }

    pub(crate) fn done(&self) -> bool {
        self.cmds.is_empty() && self.micros.is_empty() && self.active.is_none()
    }
}
