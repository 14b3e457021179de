//! Time in the cell: one physics tick (pose the kinematic bodies, step, watch), the watchdog that
//! turns contacts into failures, and the motions built on ticks: tool moves along straight lines
//! with IK at every tick, finger and jaw travel, waiting. Every loop is bounded by `max_steps`.

use crate::cell::{Cell, FINGER_OPEN_GAP};
use crate::kinematics::{self, IkFailure};
use crate::physics::{Part, from_pose};
use crate::tracks::{Goal, Micro};
use nalgebra::{Point3, Vector3};
use std::f64::consts::PI;

/// Straight moves in free space, mm/s.
pub const FAST: f64 = 600.0;
/// Straight moves near parts, mm/s.
pub const SLOW: f64 = 150.0;
/// Tool turning speed, rad/s.
pub const TURN: f64 = 3.0;
/// A held tube farther than this from where the grip holds it has slipped, mm.
const SLIP_LIMIT: f64 = 2.0;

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

impl Cell {
    pub(crate) fn name_of_part(&self, p: Part) -> String {
        let n = |h: stdlib::Handle| self.spec.name(h).to_string();
        match p {
            Part::Table => "the table".into(),
            Part::Tray(i) => format!(
                "container `{}`",
                self.layout
                    .containers
                    .get(i as usize)
                    .map_or("?".into(), |c| c.name.clone())
            ),
            Part::Pad(i) => format!(
                "the cradle of `{}`",
                self.clamps
                    .get(i as usize)
                    .map_or("?".into(), |c| c.geom.name.clone())
            ),
            Part::Jaw(i) => format!(
                "a jaw of `{}`",
                self.clamps
                    .get(i as usize)
                    .map_or("?".into(), |c| c.geom.name.clone())
            ),
            Part::Tube(i) => {
                let holder = self
                    .arms
                    .iter()
                    .find(|a| a.grasp.as_ref().is_some_and(|g| g.tube == i as usize))
                    .map(|a| format!(" (held by `{}`)", a.geom.name))
                    .unwrap_or_default();
                format!(
                    "tube `{}`{holder}",
                    self.tubes
                        .get(i as usize)
                        .map_or("?".into(), |t| t.geom.name.clone())
                )
            }
            Part::Link(r, l) => {
                let link = ["turret", "upper arm", "forearm", "wrist", "tool"][l.min(4) as usize];
                format!(
                    "the {link} of `{}`",
                    self.arms
                        .get(r as usize)
                        .map_or("?".into(), |a| n(a.geom.handle))
                )
            }
            Part::Finger(r, _) => format!(
                "a finger of `{}`",
                self.arms
                    .get(r as usize)
                    .map_or("?".into(), |a| n(a.geom.handle))
            ),
        }
    }

    /// Advance the world one time step and check it.
    pub fn tick(&mut self) -> Result<(), String> {
        if self.steps >= self.config.max_steps {
            return Err(format!(
                "the run exceeded its bound of {} physics steps",
                self.config.max_steps
            ));
        }
        self.pose_kinematics(false);
        self.phys.step();
        self.steps += 1;
        self.time = self.steps as f64 * self.config.dt;
        if self.config.trace_every > 0 && self.steps.is_multiple_of(self.config.trace_every) {
            self.record_trace();
        }

        self.watch()
    }

    pub(crate) fn record_trace(&mut self) {
        let joints = self
            .arms
            .iter()
            .map(|a| a.joints.map(|q| ((q * 1e5).round() / 1e5) as f32))
            .collect();
        let fingers = self
            .arms
            .iter()
            .map(|a| ((a.finger_gap * 100.0).round() / 100.0) as f32)
            .collect();
        self.trace
            .frame(&self.phys, self.time, self.step, joints, fingers);
    }

    /// The watchdog: penetration, arm collisions, fingers knocking parts, held tubes slipping.
    fn watch(&mut self) -> Result<(), String> {
        for t in self.phys.touches(0.3, self.config.max_penetration) {
            let arm_part = |p: Part| matches!(p, Part::Link(..) | Part::Finger(..));
            if arm_part(t.a) && arm_part(t.b) {
                match self.arm_contact(t.a, t.b) {
                    Some(e) => return Err(e),
                    None => continue,
                }
            }
            if t.dist < -self.config.max_penetration {
                return Err(format!(
                    "{} and {} interpenetrate by {:.1} mm (more than {:.1} mm)",
                    self.name_of_part(t.a),
                    self.name_of_part(t.b),
                    -t.dist,
                    self.config.max_penetration
                ));
            }
            for (me, other) in [(t.a, t.b), (t.b, t.a)] {
                match (me, other) {
                    (Part::Link(..) | Part::Finger(..), Part::Link(..) | Part::Finger(..)) => {}
                    (Part::Link(r, _), _) => {
                        self.blame = Some(r as usize);
                        return Err(format!(
                            "collision: {} hit {}",
                            self.name_of_part(me),
                            self.name_of_part(other)
                        ));
                    }
                    (Part::Finger(r, _), Part::Tube(ti))
                        if self.arms[r as usize].target_tube != Some(ti as usize) =>
                    {
                        self.blame = Some(r as usize);
                        return Err(format!(
                            "collision: {} knocked {}",
                            self.name_of_part(me),
                            self.name_of_part(other)
                        ));
                    }
                    (
                        Part::Finger(r, _),
                        Part::Table | Part::Tray(_) | Part::Pad(_) | Part::Jaw(_),
                    ) => {
                        self.blame = Some(r as usize);
                        return Err(format!(
                            "collision: {} hit {}",
                            self.name_of_part(me),
                            self.name_of_part(other)
                        ));
                    }
                    _ => {}
                }
            }
        }
        for ai in 0..self.arms.len() {
            let Some(g) = self.arms[ai].grasp.clone() else {
                continue;
            };
            let Some(body) = self.tube_body(g.tube) else {
                continue;
            };
            let expected = self.tool_pose(ai) * g.rel;
            let actual = from_pose(self.phys.world.bodies[body].position());
            let off = (actual.translation.vector - expected.translation.vector).norm();
            if off > SLIP_LIMIT {
                self.blame = Some(ai);
                let me = Part::Tube(g.tube as u32);
                let pushers: Vec<String> = self
                    .phys
                    .touches(0.3, 0.0)
                    .iter()
                    .filter_map(|t| {
                        let other = if t.a == me {
                            t.b
                        } else if t.b == me {
                            t.a
                        } else {
                            return None;
                        };
                        (!matches!(other, Part::Finger(..))).then(|| self.name_of_part(other))
                    })
                    .collect();
                let by = if pushers.is_empty() {
                    String::new()
                } else {
                    format!(", pushed by {}", pushers.join(" and "))
                };
                return Err(format!(
                    "tube `{}` slipped out of `{}`'s gripper ({off:.1} mm from its grip{by})",
                    self.tubes[g.tube].geom.name, self.arms[ai].geom.name
                ));
            }
        }
        Ok(())
    }

    /// Two arm parts touching: a failure unless they are adjacent links of one arm (the
    /// turret and upper arm, …, the tool and its fingers), which always touch at their joint.
    fn arm_contact(&mut self, a: Part, b: Part) -> Option<String> {
        let slot = |p: Part| match p {
            Part::Link(r, l) => Some((r, l)),
            Part::Finger(r, _) => Some((r, 5)),
            Part::Table | Part::Tray(_) | Part::Pad(_) | Part::Jaw(_) | Part::Tube(_) => None,
        };
        let ((ra, la), (rb, lb)) = (slot(a)?, slot(b)?);
        if ra == rb && (la.abs_diff(lb) <= 1 || (la == 5 && lb == 5)) {
            return None;
        }
        self.blame = Some(ra as usize);
        Some(if ra == rb {
            format!(
                "self-collision: {} hit {}",
                self.name_of_part(a),
                self.name_of_part(b)
            )
        } else {
            format!(
                "collision between two arms: {} hit {}",
                self.name_of_part(a),
                self.name_of_part(b)
            )
        })
    }

    /// Joint angles for a tool pose: closed-form IK, then the arm's joint limits.
    pub(crate) fn solve(
        &self,
        arm: usize,
        at: Point3<f64>,
        r: &nalgebra::Rotation3<f64>,
        place: &str,
    ) -> Result<kinematics::Joints, String> {
        let a = &self.arms[arm];
        let q = kinematics::inverse(&a.dims, at, r, &a.joints)
            .map_err(|e| ik_message(&a.geom.name, place, &e))?;
        a.limits
            .check(&q, a.home_yaw)
            .map_err(|e| format!("joint limit: `{}` cannot reach {place}: {e}", a.geom.name))?;
        Ok(q)
    }

    /// Check that the arm can stand at `wp`: the tool point itself within the declared reach
    /// (horizontally from the base axis), and the pose solvable within the joint limits.
    pub fn check_reach(
        &self,
        arm: usize,
        wp: Waypoint,
        place: &str,
        _declared: Option<[f64; 2]>,
    ) -> Result<(), String> {
        let a = &self.arms[arm];
        let d = (wp.at.x - a.geom.base[0]).hypot(wp.at.y - a.geom.base[1]);
        if d > a.geom.reach + 1e-6 {
            return Err(format!(
                "unreachable: {place}: the tool point ({:.1}, {:.1}) is {d:.0} mm from `{}`'s base, beyond its reach of {:.0} mm",
                wp.at.x, wp.at.y, a.geom.name, a.geom.reach
            ));
        }
        let r = kinematics::tool_down(nearest_half_turn(wp.yaw, a.yaw));
        self.solve(arm, wp.at, &r, place).map(|_| ())
    }

    /// Check a whole tool path before moving: every corner and points along each straight line
    /// between them (every 25 mm), from where the tool is now.
    pub(crate) fn check_path(&self, arm: usize, path: &[(Waypoint, &str)]) -> Result<(), String> {
        let mut from = {
            let p = self.tool_pose(arm).translation.vector;
            Waypoint {
                at: Point3::from(p),
                yaw: self.arms[arm].yaw,
            }
        };
        for (wp, place) in path {
            let len = (wp.at - from.at).norm();
            let n = (len / 25.0).ceil().max(1.0) as usize;
            for k in 1..=n {
                let s = k as f64 / n as f64;
                let p = Waypoint {
                    at: from.at + (wp.at - from.at) * s,
                    yaw: wp.yaw,
                };
                self.check_reach(arm, p, place, None)?;
            }
            from = *wp;
        }
        Ok(())
    }

    /// Move the tool in a straight line to `wp`, re-solving IK every tick.
    pub fn move_tool(
        &mut self,
        arm: usize,
        wp: Waypoint,
        speed: f64,
        place: &str,
    ) -> Result<(), String> {
        self.run_micros(vec![Micro::Tool {
            arm,
            goal: Goal::To(wp),
            speed,
            place: place.to_string(),
        }])
    }

    /// Under a `slip:` fault, the grip on that tube gives way (the joint is gone; the fingers stay).
    pub(crate) fn maybe_slip(&mut self, arm: usize) {
        let Some(g) = &self.arms[arm].grasp else {
            return;
        };
        if !self.slip_armed.contains(&g.tube) {
            return;
        }
        let tube = g.tube;
        self.slip_armed.retain(|t| *t != tube);
        if let Some(j) = self.arms[arm].grasp.as_mut().and_then(|g| g.joint.take()) {
            self.phys.world.remove_impulse_joint(j);
            let name = self.tubes[tube].geom.name.clone();
            self.event(format!("fault injected: the grip on `{name}` gives way"));
        }
    }

    /// Open or close the fingers to `gap` (inner face from the tool's centre plane).
    pub fn move_fingers(&mut self, arm: usize, gap: f64) -> Result<(), String> {
        self.run_micros(vec![Micro::Fingers { arm, gap }])
    }

    /// The finger gap that clears a tube of `radius`, mm: the radius plus `FINGER_OPEN_GAP`.
    pub fn finger_open_gap(&self, radius: f64) -> f64 {
        radius + FINGER_OPEN_GAP
    }

    /// Move a clamp's jaws to `gap` from its axis.
    pub fn move_jaws(&mut self, clamp: usize, gap: f64) -> Result<(), String> {
        self.run_micros(vec![Micro::Jaws { clamp, gap }])
    }

    /// Let the cell run for `seconds` of simulated time with nothing commanded.
    pub fn wait(&mut self, seconds: f64) -> Result<(), String> {
        self.run_micros(vec![Micro::Wait { seconds }])
    }

    pub(crate) fn event(&mut self, what: String) {
        let kind = event_kind(&what);
        self.trace.events.push(crate::trace::TraceEvent {
            t: (self.time * 1e6).round() / 1e6,
            step: self.step.map(|s| s + 1),
            kind,
            what: what.clone(),
        });
        self.events.push(crate::report::Event {
            time: self.time,
            step: self.step,
            command: self.command.clone(),
            what,
        });
    }
}

/// The trace's event kind of an event text.
fn event_kind(what: &str) -> &'static str {
    if what.starts_with("log") {
        "log"
    } else if what.starts_with("fault") {
        "fault"
    } else if what.contains(" grasped ") {
        "grasp"
    } else if what.contains(" released ") {
        "release"
    } else if what.starts_with("welded") {
        "weld"
    } else if what.starts_with("failure") {
        "failure"
    } else {
        "note"
    }
}

pub(crate) fn ik_message(arm: &str, place: &str, e: &IkFailure) -> String {
    match e {
        IkFailure::TooFar { needed, available } => format!(
            "unreachable: `{arm}` cannot reach {place}: its wrist would need {needed:.0} mm from the shoulder, the arm spans {available:.0} mm"
        ),
        IkFailure::TooClose => {
            format!("unreachable: {place} is too close to `{arm}`'s base for its elbow to fold")
        }
    }
}

/// The point on a segment nearest a point, as a parameter in 0..1.
pub fn param_on(a: Vector3<f64>, b: Vector3<f64>, p: Vector3<f64>) -> f64 {
    let ab = b - a;
    let l2 = ab.norm_squared();
    if l2 < 1e-12 {
        return 0.0;
    }
    ((p - a).dot(&ab) / l2).clamp(0.0, 1.0)
}
