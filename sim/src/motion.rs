//! Time in the cell: one physics tick (pose the kinematic bodies, step, watch), the watchdog that
//! turns contacts into failures, and the motions built on ticks: tool moves along straight lines
//! with IK at every tick, finger and jaw travel, waiting. Every loop is bounded by `max_steps`.

use crate::cell::{Cell, FINGER_OPEN_GAP};
use crate::kinematics::{self, IkFailure};
use crate::physics::{Part, from_pose};
use crate::report::{TraceFrame, TracePose};
use nalgebra::{Point3, Vector3};
use std::f64::consts::PI;

/// Straight moves in free space and near parts, mm/s; tool turning, rad/s.
pub const FAST: f64 = 600.0;
pub const SLOW: f64 = 150.0;
pub const TURN: f64 = 3.0;
/// A held tube farther than this from where the grip holds it has slipped, mm.
const SLIP_LIMIT: f64 = 2.0;

/// A tool target: the tool centre point and the tool's yaw on the table plan.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Waypoint {
    pub at: Point3<f64>,
    pub yaw: f64,
}

fn smooth(s: f64) -> f64 {
    s * s * (3.0 - 2.0 * s)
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
            Part::Tube(i) => format!(
                "tube `{}`",
                self.tubes
                    .get(i as usize)
                    .map_or("?".into(), |t| t.geom.name.clone())
            ),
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
        let tubes = (0..self.tubes.len())
            .filter_map(|i| {
                let p = self.tube_pose(i)?;
                let q = p.rotation.quaternion();
                Some(TracePose {
                    name: self.tubes[i].geom.name.clone(),
                    centre: p.translation.vector.into(),
                    rotation: [q.i, q.j, q.k, q.w],
                })
            })
            .collect();
        let arms = self.arms.iter().map(|a| a.joints).collect();
        self.trace.push(TraceFrame {
            time: self.time,
            step: self.step,
            tubes,
            arms,
        });
    }

    /// The watchdog: penetration, arm collisions, fingers knocking parts, held tubes slipping.
    fn watch(&mut self) -> Result<(), String> {
        for t in self.phys.touches(0.3, self.config.max_penetration) {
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
                    (Part::Link(..), _) => {
                        return Err(format!(
                            "collision: {} hit {}",
                            self.name_of_part(me),
                            self.name_of_part(other)
                        ));
                    }
                    (Part::Finger(r, _), Part::Tube(ti)) => {
                        let arm = &self.arms[r as usize];
                        if arm.target_tube != Some(ti as usize) {
                            return Err(format!(
                                "collision: {} knocked {}",
                                self.name_of_part(me),
                                self.name_of_part(other)
                            ));
                        }
                    }
                    (
                        Part::Finger(..),
                        Part::Table | Part::Tray(_) | Part::Pad(_) | Part::Jaw(_),
                    ) => {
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

    /// Check that the arm can stand at `wp`: the place's declared point (`declared`, else the
    /// waypoint) within its declared reach, and the waypoint solvable by IK.
    pub fn check_reach(
        &self,
        arm: usize,
        wp: Waypoint,
        place: &str,
        declared: Option<[f64; 2]>,
    ) -> Result<(), String> {
        let a = &self.arms[arm];
        let at = declared.unwrap_or([wp.at.x, wp.at.y]);
        let d = (at[0] - a.geom.base[0]).hypot(at[1] - a.geom.base[1]);
        if d > a.geom.reach + 1e-6 {
            return Err(format!(
                "unreachable: {place} at ({:.1}, {:.1}) is {d:.0} mm from `{}`'s base, beyond its reach of {:.0} mm",
                at[0], at[1], a.geom.name, a.geom.reach
            ));
        }
        let r = kinematics::tool_down(nearest_half_turn(wp.yaw, a.yaw));
        kinematics::inverse(&a.dims, wp.at, &r, &a.joints)
            .map(|_| ())
            .map_err(|e| ik_message(&a.geom.name, place, &e))
    }

    /// Move the tool in a straight line to `wp`, re-solving IK every tick.
    pub fn move_tool(
        &mut self,
        arm: usize,
        wp: Waypoint,
        speed: f64,
        place: &str,
    ) -> Result<(), String> {
        let start = self.tool_pose(arm).translation.vector;
        let yaw0 = self.arms[arm].yaw;
        let yaw1 = nearest_half_turn(wp.yaw, yaw0);
        let dist = (wp.at.coords - start).norm();
        let dur = (dist / speed).max((yaw1 - yaw0).abs() / TURN).max(0.05);
        let n = (dur / self.config.dt).ceil().max(1.0) as u64;
        let slip_at = n * 2 / 5;
        for i in 1..=n {
            let s = smooth(i as f64 / n as f64);
            let p = start + (wp.at.coords - start) * s;
            let yaw = yaw0 + (yaw1 - yaw0) * s;
            let a = &self.arms[arm];
            let r = kinematics::tool_down(yaw);
            let q = kinematics::inverse(&a.dims, Point3::from(p), &r, &a.joints)
                .map_err(|e| ik_message(&a.geom.name, place, &e))?;
            let a = &mut self.arms[arm];
            a.joints = q;
            a.yaw = yaw;
            if i == slip_at {
                self.maybe_slip(arm);
            }
            self.tick()?;
        }
        Ok(())
    }

    /// Under a `slip:` fault, the grip on that tube gives way (the joint is gone; the fingers stay).
    fn maybe_slip(&mut self, arm: usize) {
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
        let g0 = self.arms[arm].finger_gap;
        let n = (((gap - g0).abs() / 80.0) / self.config.dt).ceil().max(1.0) as u64;
        for i in 1..=n {
            self.arms[arm].finger_gap = g0 + (gap - g0) * (i as f64 / n as f64);
            self.tick()?;
        }
        Ok(())
    }

    pub fn finger_open_gap(&self, radius: f64) -> f64 {
        radius + FINGER_OPEN_GAP
    }

    /// Move a clamp's jaws to `gap` from its axis.
    pub fn move_jaws(&mut self, clamp: usize, gap: f64) -> Result<(), String> {
        let g0 = self.clamps[clamp].gap;
        let n = (((gap - g0).abs() / 60.0) / self.config.dt).ceil().max(1.0) as u64;
        for i in 1..=n {
            self.clamps[clamp].gap = g0 + (gap - g0) * (i as f64 / n as f64);
            self.tick()?;
        }
        Ok(())
    }

    pub fn wait(&mut self, seconds: f64) -> Result<(), String> {
        let n = (seconds / self.config.dt).ceil() as u64;
        for _ in 0..n {
            self.tick()?;
        }
        Ok(())
    }

    pub(crate) fn event(&mut self, what: String) {
        self.events.push(crate::report::Event {
            time: self.time,
            step: self.step,
            command: self.command.clone(),
            what,
        });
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
