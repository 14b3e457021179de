//! The parts of the cell (`PartName`) and the places an arm works at (`Place`), by the names
//! of their scene objects, as failures name them; `Display` gives their words ("a jaw of
//! `f1`", "the joint of `a` and `b`"). It knows names, not indices, bodies or the cell.

use serde::Serialize;
use std::fmt;

/// A link of an arm, turret to tool.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ArmLink {
    /// Link 0, turned by the base joint.
    Turret,
    /// Link 1, shoulder to elbow.
    UpperArm,
    /// Link 2, elbow to wrist.
    Forearm,
    /// Link 3, the wrist.
    Wrist,
    /// Link 4, the tool and its palm.
    Tool,
}

impl ArmLink {
    /// The link of index `l` (0 turret … 4 tool; higher is the tool).
    pub fn of_index(l: u32) -> ArmLink {
        match l {
            0 => ArmLink::Turret,
            1 => ArmLink::UpperArm,
            2 => ArmLink::Forearm,
            3 => ArmLink::Wrist,
            _ => ArmLink::Tool,
        }
    }

    /// The link in words (`upper arm`).
    pub fn word(self) -> &'static str {
        match self {
            ArmLink::Turret => "turret",
            ArmLink::UpperArm => "upper arm",
            ArmLink::Forearm => "forearm",
            ArmLink::Wrist => "wrist",
            ArmLink::Tool => "tool",
        }
    }
}

/// A physical part of the cell, by the names of the objects it belongs to.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum PartName {
    /// The table top.
    Table,
    /// A container's tray plate.
    Container {
        /// The container.
        name: String,
    },
    /// A fastener's fixed rails.
    Cradle {
        /// The fastener.
        fastener: String,
    },
    /// One of a fastener's jaws.
    Jaw {
        /// The fastener.
        fastener: String,
    },
    /// A tube, and the arm holding it, if one does.
    Tube {
        /// The tube.
        name: String,
        /// The arm whose grasp holds it.
        held_by: Option<String>,
    },
    /// A link of an arm.
    Link {
        /// The robot.
        arm: String,
        /// Which link.
        link: ArmLink,
    },
    /// One of an arm's two fingers.
    Finger {
        /// The robot.
        arm: String,
    },
}

impl fmt::Display for PartName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PartName::Table => f.write_str("the table"),
            PartName::Container { name } => write!(f, "container `{name}`"),
            PartName::Cradle { fastener } => write!(f, "the cradle of `{fastener}`"),
            PartName::Jaw { fastener } => write!(f, "a jaw of `{fastener}`"),
            PartName::Tube { name, held_by } => {
                write!(f, "tube `{name}`")?;
                match held_by {
                    Some(arm) => write!(f, " (held by `{arm}`)"),
                    None => Ok(()),
                }
            }
            PartName::Link { arm, link } => write!(f, "the {} of `{arm}`", link.word()),
            PartName::Finger { arm } => write!(f, "a finger of `{arm}`"),
        }
    }
}

/// Where an arm's tool goes: the place a command works at, or a motion of the controller's own.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Place {
    /// A fastener's seat.
    Fastener {
        /// The fastener.
        name: String,
    },
    /// A container's slot.
    Container {
        /// The container.
        name: String,
    },
    /// An object that is neither a container nor a fastener.
    Object {
        /// The object.
        name: String,
    },
    /// The joint of two tubes, where a weld is made.
    Joint {
        /// One tube.
        a: String,
        /// The other.
        b: String,
    },
    /// A tube where it lies (an offset's grasp).
    Tube {
        /// The tube.
        name: String,
    },
    /// The tool's rise to travel height after a command.
    Retreat,
    /// Where an arm is parked out of the way of the lift test.
    Parking,
    /// The hold check's lift, before a tube is chosen.
    LiftTest,
    /// The tube the hold check lifts an assembly by.
    LiftTube {
        /// The tube.
        name: String,
    },
}

impl fmt::Display for Place {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Place::Fastener { name } => write!(f, "fastener `{name}`"),
            Place::Container { name } => write!(f, "container `{name}`"),
            Place::Object { name } => write!(f, "place `{name}`"),
            Place::Joint { a, b } => write!(f, "the joint of `{a}` and `{b}`"),
            Place::Tube { name } => write!(f, "tube `{name}`"),
            Place::Retreat => f.write_str("its retreat"),
            Place::Parking => f.write_str("its parking place"),
            Place::LiftTest => f.write_str("the lift test"),
            Place::LiftTube { name } => write!(f, "tube `{name}` for the lift test"),
        }
    }
}
