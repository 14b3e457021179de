//! Time in the cell: one physics tick (pose the kinematic bodies, step, watch), the watchdog
//! that turns contacts and slips into failures (`Cause`), the reach, IK and joint-limit checks
//! of tool poses and paths, the slip fault, and the run's events. It does not queue or drive
//! motions: `tracks` does, one tick at a time.

use crate::cause::{ArmLink, Cause, PartName, Place};
use crate::cell::{Cell, FINGER_OPEN_GAP};
use crate::kinematics::{self, IkFailure};
use crate::physics::{Part, from_pose};
use crate::trace::EventKind;
use nalgebra::{Point3, Vector3};

pub use crate::moves::{FAST, SLOW, TURN, Waypoint, nearest_half_turn};

/// A held tube farther than this from where the grip holds it has slipped, mm.
const SLIP_LIMIT: f64 = 2.0;

impl Cell {
    /// A part of the cell by the names of its objects (`?` for an index out of range).
    pub(crate) fn name_of_part(&self, p: Part) -> PartName {
        let q = || "?".to_string();
        let arm = |r: u32| {
            self.arms
                .get(r as usize)
                .map_or_else(q, |a| self.spec.name(a.geom.handle).to_string())
        };
        let fastener = |i: u32| {
            self.clamps
                .get(i as usize)
                .map_or_else(q, |c| c.geom.name.clone())
        };
        match p {
            Part::Table => PartName::Table,
            Part::Tray(i) => PartName::Container {
                name: self
                    .layout
                    .containers
                    .get(i as usize)
                    .map_or_else(q, |c| c.name.clone()),
            },
            Part::Pad(i) => PartName::Cradle {
                fastener: fastener(i),
            },
            Part::Jaw(i) => PartName::Jaw {
                fastener: fastener(i),
            },
            Part::Tube(i) => PartName::Tube {
                name: self
                    .tubes
                    .get(i as usize)
                    .map_or_else(q, |t| t.geom.name.clone()),
                held_by: self
                    .arms
                    .iter()
                    .find(|a| a.grasp.as_ref().is_some_and(|g| g.tube == i as usize))
                    .map(|a| a.geom.name.clone()),
            },
            Part::Link(r, l) => PartName::Link {
                arm: arm(r),
                link: ArmLink::of_index(l),
            },
            Part::Finger(r, _) => PartName::Finger { arm: arm(r) },
        }
    }

    /// Advance the world one time step and check it.
    pub fn tick(&mut self) -> Result<(), Cause> {
        if self.steps >= self.config.max_steps {
            return Err(Cause::StepBound {
                max_steps: self.config.max_steps,
            });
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
    fn watch(&mut self) -> Result<(), Cause> {
        for t in self.phys.touches(0.3, self.config.max_penetration) {
            let arm_part = |p: Part| matches!(p, Part::Link(..) | Part::Finger(..));
            if arm_part(t.a) && arm_part(t.b) {
                match self.arm_contact(t.a, t.b) {
                    Some(e) => return Err(e),
                    None => continue,
                }
            }
            if t.dist < -self.config.max_penetration {
                return Err(Cause::Interpenetration {
                    a: self.name_of_part(t.a),
                    b: self.name_of_part(t.b),
                    depth_mm: -t.dist,
                    limit_mm: self.config.max_penetration,
                });
            }
            for (me, other) in [(t.a, t.b), (t.b, t.a)] {
                match (me, other) {
                    (Part::Link(..) | Part::Finger(..), Part::Link(..) | Part::Finger(..)) => {}
                    (Part::Link(r, _), _) => {
                        self.blame = Some(r as usize);
                        return Err(Cause::Collision {
                            part: self.name_of_part(me),
                            hit: self.name_of_part(other),
                        });
                    }
                    (Part::Finger(r, _), Part::Tube(ti))
                        if self.arms[r as usize].target_tube != Some(ti as usize) =>
                    {
                        self.blame = Some(r as usize);
                        return Err(Cause::Knocked {
                            finger: self.name_of_part(me),
                            tube: self.name_of_part(other),
                        });
                    }
                    (
                        Part::Finger(r, _),
                        Part::Table | Part::Tray(_) | Part::Pad(_) | Part::Jaw(_),
                    ) => {
                        self.blame = Some(r as usize);
                        return Err(Cause::Collision {
                            part: self.name_of_part(me),
                            hit: self.name_of_part(other),
                        });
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
                let pushed_by: Vec<PartName> = self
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
                return Err(Cause::Slipped {
                    tube: self.tubes[g.tube].geom.name.clone(),
                    arm: self.arms[ai].geom.name.clone(),
                    off_mm: off,
                    pushed_by,
                });
            }
        }
        Ok(())
    }

    /// Two arm parts touching: a failure unless they are adjacent links of one arm (the
    /// turret and upper arm, …, the tool and its fingers), which always touch at their joint.
    fn arm_contact(&mut self, a: Part, b: Part) -> Option<Cause> {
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
        let (part, hit) = (self.name_of_part(a), self.name_of_part(b));
        Some(if ra == rb {
            Cause::SelfCollision { part, hit }
        } else {
            Cause::ArmsCollide { part, hit }
        })
    }

    /// Joint angles for a tool pose: closed-form IK, then the arm's joint limits.
    pub(crate) fn solve(
        &self,
        arm: usize,
        at: Point3<f64>,
        r: &nalgebra::Rotation3<f64>,
        place: &Place,
    ) -> Result<kinematics::Joints, Cause> {
        let a = &self.arms[arm];
        let (name, place) = (|| a.geom.name.clone(), || place.clone());
        let q = kinematics::inverse(&a.dims, at, r, &a.joints).map_err(|e| match e {
            IkFailure::TooFar { needed, available } => Cause::BeyondSpan {
                arm: name(),
                place: place(),
                needed_mm: needed,
                available_mm: available,
            },
            IkFailure::TooClose => Cause::TooClose {
                arm: name(),
                place: place(),
            },
        })?;
        a.limits
            .check(&q, a.home_yaw)
            .map_err(|breach| Cause::JointLimit {
                arm: name(),
                place: place(),
                breach,
            })?;
        Ok(q)
    }

    /// Check that the arm can stand at `wp`: the tool point itself within the declared reach
    /// (horizontally from the base axis), and the pose solvable within the joint limits.
    pub fn check_reach(&self, arm: usize, wp: Waypoint, place: &Place) -> Result<(), Cause> {
        let a = &self.arms[arm];
        let d = (wp.at.x - a.geom.base[0]).hypot(wp.at.y - a.geom.base[1]);
        if d > a.geom.reach + 1e-6 {
            return Err(Cause::BeyondReach {
                arm: a.geom.name.clone(),
                place: place.clone(),
                at: [wp.at.x, wp.at.y],
                distance_mm: d,
                reach_mm: a.geom.reach,
            });
        }
        let r = kinematics::tool_down(nearest_half_turn(wp.yaw, a.yaw));
        self.solve(arm, wp.at, &r, place).map(|_| ())
    }

    /// Check a whole tool path before moving: every corner and points along each straight line
    /// between them (every 25 mm), from where the tool is now.
    pub(crate) fn check_path(&self, arm: usize, path: &[(Waypoint, &Place)]) -> Result<(), Cause> {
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
                self.check_reach(arm, p, place)?;
            }
            from = *wp;
        }
        Ok(())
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
            self.event(
                EventKind::Fault,
                format!("fault injected: the grip on `{name}` gives way"),
            );
        }
    }

    /// The finger gap that clears a tube of `radius`, mm: the radius plus `FINGER_OPEN_GAP`.
    pub fn finger_open_gap(&self, radius: f64) -> f64 {
        radius + FINGER_OPEN_GAP
    }

    /// Record an event of `kind` on the run's clock, for the report and the trace.
    pub(crate) fn event(&mut self, kind: EventKind, what: String) {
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
            kind,
            what,
        });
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
