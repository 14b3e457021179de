//! Why a command or a check failed, as data: one `Cause` variant per kind of failure, with the
//! names (`named::PartName`, `named::Place`) and numbers it is about. `Display` gives the words
//! the reports and the trace show. It knows the words, not the cell: causes are made where
//! failures are found (`motion`, `ops`, `commands`, `finish`, `robot`, `script`).

use crate::kinematics::LimitBreach;
pub use crate::named::{ArmLink, PartName, Place};
use serde::Serialize;
use std::fmt;

/// Why a run failed: what the sandbox found, with its data. `Display` is the failure's words.
/// Serialised (the JSON report's `failure.cause`) with a `kind` tag, its fields beside it.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Cause {
    /// The run took more physics steps than its bound.
    StepBound {
        /// The bound (`SimConfig::max_steps`).
        max_steps: u64,
    },
    /// Two passive parts sank into each other deeper than allowed.
    Interpenetration {
        /// One part.
        a: PartName,
        /// The other.
        b: PartName,
        /// How deep, mm.
        depth_mm: f64,
        /// The allowed depth, mm.
        limit_mm: f64,
    },
    /// An arm link hit something, or a finger hit the table, a tray or a fixture.
    Collision {
        /// The arm's part.
        part: PartName,
        /// What it hit.
        hit: PartName,
    },
    /// A finger touched a tube its command does not work on.
    Knocked {
        /// The finger.
        finger: PartName,
        /// The tube.
        tube: PartName,
    },
    /// Two non-adjacent links (or fingers) of one arm touched.
    SelfCollision {
        /// One part of the arm.
        part: PartName,
        /// The other.
        hit: PartName,
    },
    /// Parts of two arms touched.
    ArmsCollide {
        /// The blamed arm's part.
        part: PartName,
        /// The other arm's part.
        hit: PartName,
    },
    /// A held tube left its grip (pushed, or its grasp gave way).
    Slipped {
        /// The tube.
        tube: String,
        /// The arm that held it.
        arm: String,
        /// How far from its grip, mm.
        off_mm: f64,
        /// What touched it then (fingers aside).
        pushed_by: Vec<PartName>,
    },
    /// The tool point would stand farther from the base axis than the declared reach.
    BeyondReach {
        /// The robot.
        arm: String,
        /// Where it was going.
        place: Place,
        /// The tool point on the table plan, mm.
        at: [f64; 2],
        /// Its horizontal distance from the base axis, mm.
        distance_mm: f64,
        /// The declared reach, mm.
        reach_mm: f64,
    },
    /// Inverse kinematics: the wrist centre lies beyond the stretched arm.
    BeyondSpan {
        /// The robot.
        arm: String,
        /// Where it was going.
        place: Place,
        /// Shoulder to wrist centre, mm.
        needed_mm: f64,
        /// Upper arm plus forearm, mm.
        available_mm: f64,
    },
    /// Inverse kinematics: the place is too close to the base for the elbow to fold.
    TooClose {
        /// The robot.
        arm: String,
        /// Where it was going.
        place: Place,
    },
    /// The pose is solvable but a joint would leave its range.
    JointLimit {
        /// The robot.
        arm: String,
        /// Where it was going.
        place: Place,
        /// Which joint, how far, and its range.
        breach: LimitBreach,
    },
    /// An offset no arm can make.
    NoArmReaches {
        /// The tube to shift.
        place: Place,
    },
    /// A command names an object that is neither a container nor a fastener as a place.
    NoGeometry {
        /// The object.
        object: String,
    },
    /// A command names as its robot an object that is not an arm of the cell.
    NotARobot {
        /// The object.
        name: String,
    },
    /// A command names as its tube an object that is not a tube of the cell.
    NotATube {
        /// The object.
        name: String,
    },
    /// A command names as its fastener an object that is not a fastener of the cell.
    NotAFastener {
        /// The object.
        name: String,
    },
    /// The fingers closed and touched nothing: the tube is not there.
    ClosedOnNothing {
        /// The tube to grasp.
        tube: String,
        /// Where.
        place: Place,
    },
    /// The fingers closed and only one touched the tube.
    OneFinger {
        /// The tube to grasp.
        tube: String,
        /// Where.
        place: Place,
    },
    /// The tube is heavier than the arm's payload.
    Payload {
        /// The tube.
        tube: String,
        /// Its mass, kg.
        mass_kg: f64,
        /// The robot.
        arm: String,
        /// The robot's payload, kg.
        payload_kg: f64,
    },
    /// After its release a tube does not lie in its place's seat.
    NotSeated {
        /// The tube.
        tube: String,
        /// The place it was set in.
        place: Place,
        /// How far off the place's axis, mm.
        off_mm: f64,
    },
    /// A pick finds the tube away from where the program says it is.
    NotWhereSaid {
        /// The tube.
        tube: String,
        /// The place the program picks it from.
        place: Place,
        /// How far from there it lies, mm.
        off_mm: f64,
    },
    /// A tube set at its destination would overlap something.
    Interference {
        /// The tube.
        tube: String,
        /// Its destination.
        place: Place,
        /// What it would overlap.
        with: Box<PartName>,
        /// By how much, mm.
        overlap_mm: f64,
    },
    /// A tube to weld lies in no closed clamp (and is welded to nothing).
    NotClamped {
        /// The tube.
        tube: String,
    },
    /// A tube to weld is not at rest.
    Moving {
        /// The tube.
        tube: String,
        /// Its speed, mm/s.
        speed_mm_s: f64,
    },
    /// One of the tubes to weld is not in the cell.
    WeldMissing {
        /// One tube.
        a: String,
        /// The other.
        b: String,
    },
    /// The tubes to weld overlap at the joint.
    WeldOverlap {
        /// One tube.
        a: String,
        /// The other.
        b: String,
        /// By how much, mm.
        overlap_mm: f64,
    },
    /// The tubes to weld do not touch.
    WeldApart {
        /// One tube.
        a: String,
        /// The other.
        b: String,
        /// The gap between their surfaces, mm.
        gap_mm: f64,
        /// The largest gap a weld bridges, mm.
        tolerance_mm: f64,
    },
    /// The tube to shift is not in the cell.
    TubeMissing {
        /// The tube.
        tube: String,
    },
    /// The tube to shift lies in a closed clamp.
    ShiftClamped {
        /// The tube.
        tube: String,
        /// The clamp's fastener.
        fastener: String,
    },
    /// The tube to shift is welded to another.
    ShiftWelded {
        /// The tube.
        tube: String,
        /// A tube it is welded to.
        welded_to: String,
    },
    /// Hold check: with the clamps open the tubes moved more than the pose tolerance.
    Drift {
        /// Largest move of a tube's centre, mm.
        mm: f64,
        /// Largest turn of a tube's axis, degrees.
        deg: f64,
    },
    /// Hold check: lifting an assembly by one tube did not raise another with it.
    CameApart {
        /// The tube lifted.
        lifted: String,
        /// The tube that did not rise with it.
        tube: String,
        /// How far it rose, mm.
        rose_mm: f64,
        /// How far the lift went, mm.
        expected_mm: f64,
    },
    /// The command rules (the recording robot's, as `exec --dry-run`) refused the command.
    Refused {
        /// The rules' words.
        rule: String,
    },
    /// The program itself stopped: a bad argument, a limit of the script runtime.
    Script {
        /// The runtime's words.
        message: String,
    },
    /// The physics engine panicked: a bug in asmplan, not in the program.
    EnginePanic {
        /// The panic's message.
        message: String,
    },
}

impl Cause {
    /// An arm's pose out of reach: too far for the declared reach or the arm's span, too
    /// close to fold, or past a joint limit.
    pub fn is_unreachable(&self) -> bool {
        matches!(
            self,
            Cause::BeyondReach { .. }
                | Cause::BeyondSpan { .. }
                | Cause::TooClose { .. }
                | Cause::JointLimit { .. }
                | Cause::NoArmReaches { .. }
        )
    }

    /// A contact the watchdog refuses: a collision, self-collision, interpenetration.
    pub fn is_collision(&self) -> bool {
        matches!(
            self,
            Cause::Interpenetration { .. }
                | Cause::Collision { .. }
                | Cause::Knocked { .. }
                | Cause::SelfCollision { .. }
                | Cause::ArmsCollide { .. }
        )
    }
}

impl fmt::Display for Cause {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Cause::StepBound { max_steps } => {
                write!(f, "the run exceeded its bound of {max_steps} physics steps")
            }
            Cause::Interpenetration {
                a,
                b,
                depth_mm,
                limit_mm,
            } => write!(
                f,
                "{a} and {b} interpenetrate by {depth_mm:.1} mm (more than {limit_mm:.1} mm)"
            ),
            Cause::Collision { part, hit } => write!(f, "collision: {part} hit {hit}"),
            Cause::Knocked { finger, tube } => write!(f, "collision: {finger} knocked {tube}"),
            Cause::SelfCollision { part, hit } => write!(f, "self-collision: {part} hit {hit}"),
            Cause::ArmsCollide { part, hit } => {
                write!(f, "collision between two arms: {part} hit {hit}")
            }
            Cause::Slipped {
                tube,
                arm,
                off_mm,
                pushed_by,
            } => {
                write!(
                    f,
                    "tube `{tube}` slipped out of `{arm}`'s gripper ({off_mm:.1} mm from its grip"
                )?;
                for (k, p) in pushed_by.iter().enumerate() {
                    f.write_str(if k == 0 { ", pushed by " } else { " and " })?;
                    write!(f, "{p}")?;
                }
                f.write_str(")")
            }
            Cause::BeyondReach {
                arm,
                place,
                at,
                distance_mm,
                reach_mm,
            } => write!(
                f,
                "unreachable: {place}: the tool point ({:.1}, {:.1}) is {distance_mm:.0} mm from `{arm}`'s base, beyond its reach of {reach_mm:.0} mm",
                at[0], at[1]
            ),
            Cause::BeyondSpan {
                arm,
                place,
                needed_mm,
                available_mm,
            } => write!(
                f,
                "unreachable: `{arm}` cannot reach {place}: its wrist would need {needed_mm:.0} mm from the shoulder, the arm spans {available_mm:.0} mm"
            ),
            Cause::TooClose { arm, place } => write!(
                f,
                "unreachable: {place} is too close to `{arm}`'s base for its elbow to fold"
            ),
            Cause::JointLimit { arm, place, breach } => {
                write!(f, "joint limit: `{arm}` cannot reach {place}: {breach}")
            }
            Cause::NoArmReaches { place } => write!(
                f,
                "unreachable: no arm reaches {place} and its offset position"
            ),
            Cause::NoGeometry { object } => write!(
                f,
                "`{object}` has no geometry: it is neither a container nor a fastener"
            ),
            Cause::NotARobot { name } => write!(f, "`{name}` is not a robot of this cell"),
            Cause::NotATube { name } => write!(f, "`{name}` is not a tube of this cell"),
            Cause::NotAFastener { name } => write!(f, "`{name}` is not a fastener of this cell"),
            Cause::ClosedOnNothing { tube, place } => write!(
                f,
                "grasp failed at {place}: the fingers closed on nothing (tube `{tube}` is not there)"
            ),
            Cause::OneFinger { tube, place } => write!(
                f,
                "grasp failed at {place}: only one finger touches tube `{tube}`"
            ),
            Cause::Payload {
                tube,
                mass_kg,
                arm,
                payload_kg,
            } => write!(
                f,
                "payload: tube `{tube}` weighs {mass_kg:.2} kg, more than `{arm}`'s payload of {payload_kg:.2} kg"
            ),
            Cause::NotSeated {
                tube,
                place,
                off_mm,
            } => write!(
                f,
                "tube `{tube}` is not seated in {place}: it lies {off_mm:.1} mm off the place's axis"
            ),
            Cause::NotWhereSaid {
                tube,
                place,
                off_mm,
            } => write!(
                f,
                "tube `{tube}` is not where the program says: it lies {off_mm:.1} mm from its place in {place}"
            ),
            Cause::Interference {
                tube,
                place,
                with,
                overlap_mm,
            } => write!(
                f,
                "interference: tube `{tube}` set in {place} would overlap {with} by {overlap_mm:.2} mm"
            ),
            Cause::NotClamped { tube } => write!(
                f,
                "cannot weld: tube `{tube}` is not held by a closed clamp"
            ),
            Cause::Moving { tube, speed_mm_s } => write!(
                f,
                "cannot weld: tube `{tube}` is moving ({speed_mm_s:.1} mm/s)"
            ),
            Cause::WeldMissing { a, b } => write!(
                f,
                "cannot weld `{a}` to `{b}`: one of them is not in the cell"
            ),
            Cause::WeldOverlap { a, b, overlap_mm } => write!(
                f,
                "interference: `{a}` and `{b}` overlap by {overlap_mm:.2} mm at the joint"
            ),
            Cause::WeldApart {
                a,
                b,
                gap_mm,
                tolerance_mm,
            } => write!(
                f,
                "cannot weld `{a}` to `{b}`: they do not touch (gap {gap_mm:.2} mm, tolerance {tolerance_mm:.1} mm)"
            ),
            Cause::TubeMissing { tube } => write!(f, "tube `{tube}` is not in the cell"),
            Cause::ShiftClamped { tube, fastener } => write!(
                f,
                "`{tube}` is clamped in closed fastener `{fastener}` and cannot be shifted"
            ),
            Cause::ShiftWelded { tube, welded_to } => write!(
                f,
                "`{tube}` is welded to `{welded_to}` and cannot be shifted alone"
            ),
            Cause::Drift { mm, deg } => write!(
                f,
                "with the clamps open the tubes moved {mm:.2} mm / {deg:.2}°"
            ),
            Cause::CameApart {
                lifted,
                tube,
                rose_mm,
                expected_mm,
            } => write!(
                f,
                "lifting `{lifted}` raised `{tube}` by {rose_mm:.1} mm, not {expected_mm} mm: the assembly came apart"
            ),
            Cause::Refused { rule } => f.write_str(rule),
            Cause::Script { message } => f.write_str(message),
            Cause::EnginePanic { message } => write!(
                f,
                "internal error: the physics engine panicked ({message}); this is a bug in asmplan, not in the program"
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cause_fits_in_an_error_without_boxing_it() {
        // clippy's result_large_err threshold: every `Result<_, Cause>` stays cheap to return.
        assert!(
            std::mem::size_of::<Cause>() <= 128,
            "{}",
            std::mem::size_of::<Cause>()
        );
    }

    #[test]
    fn the_json_tag_is_the_variant_in_snake_case() {
        let causes = [
            (Cause::StepBound { max_steps: 9 }, "step_bound"),
            (
                Cause::Interference {
                    tube: "a".into(),
                    place: Place::Fastener { name: "f".into() },
                    with: Box::new(PartName::Jaw {
                        fastener: "f".into(),
                    }),
                    overlap_mm: 1.0,
                },
                "interference",
            ),
            (
                Cause::BeyondSpan {
                    arm: "r".into(),
                    place: Place::Retreat,
                    needed_mm: 1.0,
                    available_mm: 0.5,
                },
                "beyond_span",
            ),
            (
                Cause::JointLimit {
                    arm: "r".into(),
                    place: Place::Retreat,
                    breach: LimitBreach::Wrist {
                        deg: 130.0,
                        limit_deg: 120.0,
                    },
                },
                "joint_limit",
            ),
            (
                Cause::EnginePanic {
                    message: "x".into(),
                },
                "engine_panic",
            ),
        ];
        for (c, kind) in causes {
            let v = serde_json::to_value(&c).expect("serialises");
            assert_eq!(v["kind"], kind, "{v}");
        }
        let v = serde_json::to_value(Cause::JointLimit {
            arm: "r".into(),
            place: Place::Retreat,
            breach: LimitBreach::Wrist {
                deg: 130.0,
                limit_deg: 120.0,
            },
        })
        .expect("serialises");
        assert_eq!(v["breach"]["joint"], "wrist", "{v}");
        assert_eq!(v["place"]["kind"], "retreat", "{v}");
    }

    #[test]
    fn parts_and_places_read_as_before() {
        let held = PartName::Tube {
            name: "t1".into(),
            held_by: Some("east".into()),
        };
        assert_eq!(held.to_string(), "tube `t1` (held by `east`)");
        let link = PartName::Link {
            arm: "arm".into(),
            link: ArmLink::of_index(1),
        };
        assert_eq!(link.to_string(), "the upper arm of `arm`");
        let slipped = Cause::Slipped {
            tube: "t1".into(),
            arm: "arm".into(),
            off_mm: 2.34,
            pushed_by: vec![PartName::Table, link],
        };
        assert_eq!(
            slipped.to_string(),
            "tube `t1` slipped out of `arm`'s gripper (2.3 mm from its grip, pushed by the table and the upper arm of `arm`)"
        );
        let apart = Cause::CameApart {
            lifted: "a".into(),
            tube: "b".into(),
            rose_mm: 1.04,
            expected_mm: 30.0,
        };
        assert!(apart.to_string().contains("not 30 mm"), "{apart}");
    }
}
