//! One robot call as data: what a script asked the robot to do, applied to any `Robot` and
//! shown with object names. The runtime sends these to the robot; the recording robot keeps them.

use crate::robot::{Robot, RobotResult};
use crate::scene::{Handle, SceneSpec};

/// A call of the `Robot` trait (steps are 0-based here, as the trait counts them).
#[derive(Clone, Debug, PartialEq)]
pub enum RobotCall {
    /// `pick_and_place(robot, from, to, object)`.
    PickAndPlace {
        /// The robot that carries the object.
        robot: Handle,
        /// The place it is picked from.
        from: Handle,
        /// The place it is set into.
        to: Handle,
        /// The object moved.
        object: Handle,
    },
    /// `offset_x(object, mm)`.
    OffsetX {
        /// The placed object to shift.
        object: Handle,
        /// How far along the table's x axis, mm.
        mm: f64,
    },
    /// `offset_y(object, mm)`.
    OffsetY {
        /// The placed object to shift.
        object: Handle,
        /// How far along the table's y axis, mm.
        mm: f64,
    },
    /// `open(robot, fastener)`.
    Open {
        /// The robot that opens it.
        robot: Handle,
        /// The fastener whose clamp opens.
        fastener: Handle,
    },
    /// `close(robot, fastener)`.
    Close {
        /// The robot that closes it.
        robot: Handle,
        /// The fastener whose clamp closes.
        fastener: Handle,
    },
    /// `weld(robot, a, b)`.
    Weld {
        /// The robot that welds.
        robot: Handle,
        /// One tube.
        a: Handle,
        /// The other tube.
        b: Handle,
    },
    /// `begin_step(step)`: plan step `step` begins.
    BeginStep(usize),
    /// `end_step(step)`: plan step `step` ends.
    EndStep(usize),
    /// `begin_track(step, robot)`: the following commands of the step are `robot`'s.
    BeginTrack {
        /// The open plan step.
        step: usize,
        /// The robot whose track begins.
        robot: Handle,
    },
}

impl RobotCall {
    /// Carry the call out on `robot`.
    pub fn apply(&self, robot: &mut dyn Robot) -> RobotResult {
        match *self {
            RobotCall::PickAndPlace {
                robot: r,
                from,
                to,
                object,
            } => robot.pick_and_place(r, from, to, object),
            RobotCall::OffsetX { object, mm } => robot.offset_x(object, mm),
            RobotCall::OffsetY { object, mm } => robot.offset_y(object, mm),
            RobotCall::Open { robot: r, fastener } => robot.open(r, fastener),
            RobotCall::Close { robot: r, fastener } => robot.close(r, fastener),
            RobotCall::Weld { robot: r, a, b } => robot.weld(r, a, b),
            RobotCall::BeginStep(s) => robot.begin_step(s),
            RobotCall::EndStep(s) => robot.end_step(s),
            RobotCall::BeginTrack { step, robot: r } => robot.begin_track(step, r),
        }
    }

    /// A generic-level command (not a barrier or track marker).
    pub fn is_command(&self) -> bool {
        !matches!(
            self,
            RobotCall::BeginStep(_) | RobotCall::EndStep(_) | RobotCall::BeginTrack { .. }
        )
    }

    /// The robot that carries the command out, if it names one.
    pub fn robot(&self) -> Option<Handle> {
        match *self {
            RobotCall::PickAndPlace { robot, .. }
            | RobotCall::Open { robot, .. }
            | RobotCall::Close { robot, .. }
            | RobotCall::Weld { robot, .. }
            | RobotCall::BeginTrack { robot, .. } => Some(robot),
            RobotCall::OffsetX { .. }
            | RobotCall::OffsetY { .. }
            | RobotCall::BeginStep(_)
            | RobotCall::EndStep(_) => None,
        }
    }

    /// The call as a script line would write it, with names (steps 1-based, as in scripts).
    pub fn show(&self, scene: &SceneSpec) -> String {
        let n = |h: Handle| scene.name(h).to_string();
        match *self {
            RobotCall::PickAndPlace {
                robot,
                from,
                to,
                object,
            } => format!(
                "pick_and_place({}, {}, {}, {})",
                n(robot),
                n(from),
                n(to),
                n(object)
            ),
            RobotCall::OffsetX { object, mm } => format!(
                "offset_x({}, {})",
                n(object),
                crate::engine::float_literal(mm)
            ),
            RobotCall::OffsetY { object, mm } => format!(
                "offset_y({}, {})",
                n(object),
                crate::engine::float_literal(mm)
            ),
            RobotCall::Open { robot, fastener } => format!("open({}, {})", n(robot), n(fastener)),
            RobotCall::Close { robot, fastener } => format!("close({}, {})", n(robot), n(fastener)),
            RobotCall::Weld { robot, a, b } => format!("weld({}, {}, {})", n(robot), n(a), n(b)),
            RobotCall::BeginStep(s) => format!("begin_step({})", s + 1),
            RobotCall::EndStep(s) => format!("end_step({})", s + 1),
            RobotCall::BeginTrack { robot, .. } => format!("track({})", n(robot)),
        }
    }
}
