//! The pieces the robot commands are made of: where the program believes a tube lies, grip
//! points clear of other tubes, the grasp (only on contact) and release, the seating check
//! after a placement, tube segments, and welded tubes joined into one rigid tree. It checks
//! single poses and contacts; which pieces a command needs is `commands`' business.

use crate::cause::{Cause, Place};
use crate::cell::{
    Cell, FINGER_LEN, FINGER_OPEN_GAP, FINGER_THICK, FINGER_TIP, FINGER_WIDTH, Grasp, plan_iso,
};
use crate::judge::Segment;
use crate::kinematics;
use crate::layout::{Layout, PlanPose, Start};
use crate::moves::{APPROACH, FAST, Micro, SLOW, TRAVEL_Z, Waypoint, nearest_half_turn};
use crate::physics::{from_pose, to_pose};
use crate::trace::EventKind;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rapier3d::prelude::*;
use stdlib::Handle;

/// Fingers "touch" a tube within this distance, mm.
const TOUCH: f64 = 0.5;
/// A closed jaw stands this far from the tube's side: it locates the tube without wedging a
/// welded assembly held by several clamps, mm.
pub(crate) const JAW_CLEARANCE: f64 = 0.25;

/// Where along a tube (from its middle, mm) a grasp is tried, in order.
pub(crate) const GRIP_OFFSETS: [f64; 9] = [
    0.0, 35.0, -35.0, 105.0, -105.0, 140.0, -140.0, 175.0, -175.0,
];

impl Cell {
    /// The place `h` names: a fastener, a container, or another object.
    pub(crate) fn place_name(&self, h: Handle) -> Place {
        let name = self.spec.name(h).to_string();
        if self.layout.fastener(h).is_some() {
            Place::Fastener { name }
        } else if self.layout.container(h).is_some() {
            Place::Container { name }
        } else {
            Place::Object { name }
        }
    }

    /// Where the program believes tube `ti` lies when it is in place `place`.
    pub(crate) fn believed_pose(&self, ti: usize, place: Handle) -> Result<PlanPose, Cause> {
        let t = &self.tubes[ti].geom;
        if let Some((h, p)) = self.seen.get(&ti)
            && *h == place
        {
            return Ok(*p);
        }
        if let Some(f) = self.layout.fastener(place) {
            return Ok(Layout::seat_pose(f, t.radius));
        }
        if let Some(c) = self.layout.container(place) {
            let slot = match t.start {
                Start::Container { container, slot } if container == place => slot,
                Start::Container { .. } | Start::Fastener(_) => c.slots.len(),
            };
            return Ok(self.layout.slot_pose(c, slot, t.radius));
        }
        Err(Cause::NoGeometry {
            object: self.spec.name(place).to_string(),
        })
    }

    pub(crate) fn arm_of(&self, robot: Handle) -> Result<usize, Cause> {
        self.arm_index(robot).ok_or_else(|| Cause::NotARobot {
            name: self.spec.name(robot).to_string(),
        })
    }

    pub(crate) fn tube_of(&self, object: Handle) -> Result<usize, Cause> {
        self.tube_index(object).ok_or_else(|| Cause::NotATube {
            name: self.spec.name(object).to_string(),
        })
    }

    pub(crate) fn clamp_of(&self, f: Handle) -> Result<usize, Cause> {
        self.clamp_index(f).ok_or_else(|| Cause::NotAFastener {
            name: self.spec.name(f).to_string(),
        })
    }

    pub(crate) fn above(p: &PlanPose, dz: f64) -> Waypoint {
        Waypoint {
            at: Point3::new(p.centre[0], p.centre[1], p.centre[2] + dz),
            yaw: p.yaw,
        }
    }

    pub(crate) fn travel(p: &PlanPose) -> Waypoint {
        Waypoint {
            at: Point3::new(
                p.centre[0],
                p.centre[1],
                TRAVEL_Z.max(p.centre[2] + APPROACH),
            ),
            yaw: p.yaw,
        }
    }

    /// Which fingers of `arm` touch tube `ti` now (exact shape distances, not cached contacts).
    fn fingers_touching(&self, arm: usize, ti: usize) -> [bool; 2] {
        let mut out = [false, false];
        let Some(tc) = self.tubes[ti].collider else {
            return out;
        };
        let cols = &self.phys.world.colliders;
        let bodies = &self.phys.world.bodies;
        let Some(tube) = cols.get(tc) else {
            return out;
        };
        for (k, fb) in self.arms[arm].fingers.iter().enumerate() {
            for fc in bodies[*fb].colliders() {
                let Some(f) = cols.get(*fc) else { continue };
                // The finger's collider pose at the kinematic target of this tick.
                if let Ok(d) = rapier3d::parry::query::distance(
                    f.position(),
                    f.shape(),
                    tube.position(),
                    tube.shape(),
                ) && f64::from(d.distance) <= TOUCH
                {
                    out[k] = true;
                }
            }
        }
        out
    }

    /// Descend on a tube at `pose`, close the fingers and form the grasp if both touch it.
    pub(crate) fn grasp_micros(
        &self,
        arm: usize,
        ti: usize,
        pose: &PlanPose,
        place: &Place,
    ) -> Vec<Micro> {
        let radius = self.tubes[ti].geom.radius;
        vec![
            Micro::Target {
                arm,
                tube: Some(ti),
            },
            Micro::Fingers {
                arm,
                gap: radius + FINGER_OPEN_GAP,
            },
            Micro::tool(arm, Cell::travel(pose), FAST, place),
            Micro::tool(arm, Cell::above(pose, 0.0), SLOW, place),
            Micro::Fingers {
                arm,
                gap: radius + 0.05,
            },
            Micro::Wait { seconds: 0.03 },
            Micro::Attach {
                arm,
                tube: ti,
                place: place.clone(),
            },
        ]
    }

    /// Form the grasp: a fixed joint between tool and tube, only if both fingers touch the tube.
    pub(crate) fn attach(&mut self, arm: usize, ti: usize, place: &Place) -> Result<(), Cause> {
        let name = self.tubes[ti].geom.name.clone();
        let touching = self.fingers_touching(arm, ti);
        let Some(body) = self.tube_body(ti).filter(|_| touching == [true, true]) else {
            let (tube, place) = (name, place.clone());
            return Err(match touching {
                [false, false] => Cause::ClosedOnNothing { tube, place },
                _ => Cause::OneFinger { tube, place },
            });
        };
        let tool = self.tool_pose(arm);
        let mass = self.tubes[ti].geom.mass;
        if mass > self.arms[arm].geom.payload {
            return Err(Cause::Payload {
                tube: name,
                mass_kg: mass,
                arm: self.arms[arm].geom.name.clone(),
                payload_kg: self.arms[arm].geom.payload,
            });
        }
        let rel = tool.inverse() * from_pose(self.phys.world.bodies[body].position());
        let tool_body = self.arms[arm].links[4];
        let joint = FixedJointBuilder::new()
            .local_frame1(to_pose(&rel))
            .local_frame2(Pose::IDENTITY);
        let j = self.phys.world.insert_impulse_joint(tool_body, body, joint);
        self.arms[arm].grasp = Some(Grasp {
            tube: ti,
            joint: Some(j),
            rel,
        });
        self.event(
            EventKind::Grasp,
            format!("`{}` grasped `{name}` at {place}", self.arms[arm].geom.name),
        );
        Ok(())
    }

    /// Let go of the held tube (the fingers stay closed until they open).
    pub(crate) fn let_go(&mut self, arm: usize) {
        if let Some(g) = self.arms[arm].grasp.take() {
            if let Some(j) = g.joint {
                self.phys.world.remove_impulse_joint(j);
            }
            let name = self.tubes[g.tube].geom.name.clone();
            self.event(
                EventKind::Release,
                format!("`{}` released `{name}`", self.arms[arm].geom.name),
            );
        }
    }

    /// Let go, open the fingers, wait for the tube to settle.
    pub(crate) fn release_micros(&self, arm: usize, ti: usize) -> Vec<Micro> {
        vec![
            Micro::Release { arm },
            Micro::Fingers {
                arm,
                gap: self.tubes[ti].geom.radius + FINGER_OPEN_GAP,
            },
        ]
    }

    /// Would the open fingers, with the tool at `tool`, stay more than 1 mm clear of every
    /// other tube and of every cradle and jaw?
    pub(crate) fn fingers_clear(&self, ti: usize, tool: &Isometry3<f64>, gap: f64) -> bool {
        let shape = Cuboid::new(Vector::new(
            (FINGER_WIDTH / 2.0) as f32,
            (FINGER_THICK / 2.0) as f32,
            (FINGER_LEN / 2.0) as f32,
        ));
        let cols = &self.phys.world.colliders;
        [-1.0, 1.0].iter().all(|side| {
            let at = tool
                * Translation3::new(
                    0.0,
                    side * (gap + FINGER_THICK / 2.0),
                    FINGER_TIP - FINGER_LEN / 2.0,
                );
            let pose = to_pose(&at);
            cols.iter().all(|(_, c)| {
                let other = match crate::physics::Part::decode(c.user_data) {
                    Some(crate::physics::Part::Tube(i)) => i as usize != ti,
                    Some(crate::physics::Part::Pad(_) | crate::physics::Part::Jaw(_)) => true,
                    _ => false,
                };
                !other
                    || rapier3d::parry::query::distance(&pose, &shape, c.position(), c.shape())
                        .map_or(true, |d| f64::from(d.distance) > 1.0)
            })
        })
    }

    /// Tool poses to grasp a tube at `src` and set it at `dst`: the first grip point along the
    /// tube (its middle, then 35, 105, … mm to either side) where the open fingers clear every
    /// other tube and fixture at both ends and the arm reaches both; else the first clear one.
    pub(crate) fn grip_points(
        &self,
        arm: usize,
        ti: usize,
        src: &PlanPose,
        dst: &PlanPose,
    ) -> (PlanPose, PlanPose) {
        let yaw_src = nearest_half_turn(src.yaw, self.arms[arm].yaw);
        let yaw_dst = nearest_half_turn(dst.yaw, yaw_src);
        let gap = self.tubes[ti].geom.radius + FINGER_OPEN_GAP;
        let at = |p: &PlanPose, yaw: f64, u: f64| PlanPose {
            centre: [
                p.centre[0] + yaw.cos() * u,
                p.centre[1] + yaw.sin() * u,
                p.centre[2],
            ],
            yaw,
        };
        let room = self.tubes[ti].geom.length / 2.0 - FINGER_WIDTH / 2.0 - 5.0;
        let mut first_clear = None;
        let here = Place::Tube {
            name: self.tubes[ti].geom.name.clone(),
        };
        for u in GRIP_OFFSETS.iter().copied().filter(|u| u.abs() <= room) {
            let (a, b) = (at(src, yaw_src, u), at(dst, yaw_dst, u));
            let tool = |p: &PlanPose| {
                Isometry3::from_parts(
                    Translation3::new(p.centre[0], p.centre[1], p.centre[2]),
                    UnitQuaternion::from_rotation_matrix(&kinematics::tool_down(p.yaw)),
                )
            };
            if self.fingers_clear(ti, &tool(&a), gap) && self.fingers_clear(ti, &tool(&b), gap) {
                let reaches = |p: &PlanPose| {
                    self.check_reach(arm, Cell::above(p, 0.0), &here).is_ok()
                        && self.check_reach(arm, Cell::travel(p), &here).is_ok()
                };
                if reaches(&a) && reaches(&b) {
                    return (a, b);
                }
                first_clear.get_or_insert((a, b));
            }
        }
        first_clear.unwrap_or((at(src, yaw_src, 0.0), at(dst, yaw_dst, 0.0)))
    }

    /// After a release: the tube must lie where the place holds it (the clamp as it physically stands).
    pub(crate) fn check_seated(
        &self,
        ti: usize,
        place: Handle,
        place_name: &Place,
    ) -> Result<(), Cause> {
        let Some(pose) = self.tube_pose(ti) else {
            return Ok(());
        };
        let name = &self.tubes[ti].geom.name;
        let radius = self.tubes[ti].geom.radius;
        let target = match self.layout.fastener(place) {
            Some(f) => {
                let mut g = f.clone();
                g.at = g.actual_at;
                Layout::seat_pose(&g, radius)
            }
            None => self.believed_pose(ti, place)?,
        };
        let t = plan_iso(&target);
        let d = pose.translation.vector - t.translation.vector;
        let axis = t.rotation * Vector3::x();
        let across = (d - axis * d.dot(&axis)).norm();
        if across > 3.0 {
            return Err(Cause::NotSeated {
                tube: name.clone(),
                place: place_name.clone(),
                off_mm: across,
            });
        }
        Ok(())
    }

    pub(crate) fn segment(&self, ti: usize) -> Option<Segment> {
        let p = self.tube_pose(ti)?;
        let g = &self.tubes[ti].geom;
        let half = p.rotation * Vector3::new(g.length / 2.0, 0.0, 0.0);
        Some(Segment {
            p0: p.translation.vector - half,
            p1: p.translation.vector + half,
            radius: g.radius,
        })
    }

    pub(crate) fn segments(&self) -> Vec<Option<Segment>> {
        (0..self.tubes.len()).map(|i| self.segment(i)).collect()
    }

    /// A weld makes two tubes one rigid body: the colliders of `b`'s body move onto `a`'s.
    /// Tubes already one body (the weld closing a frame) stay so: the loop needs no joint.
    /// A weld is a multibody fixed joint between the two tubes' bodies (measured to hold
    /// exactly, where an impulse joint sags). A multibody cannot close a loop: the weld that
    /// closes a frame joins tubes already one rigid tree, so it needs no joint of its own.
    pub(crate) fn join_bodies(&mut self, ia: usize, ib: usize) {
        let (Some(ba), Some(bb)) = (self.tube_body(ia), self.tube_body(ib)) else {
            return;
        };
        if self.weld_group(ia).contains(&ib) {
            return;
        }
        let w = &mut self.phys.world;
        let (pa, pb) = (
            from_pose(w.bodies[ba].position()),
            from_pose(w.bodies[bb].position()),
        );
        let joint = FixedJointBuilder::new()
            .local_frame1(to_pose(&(pa.inverse() * pb)))
            .local_frame2(Pose::IDENTITY);
        if w.insert_multibody_joint(ba, bb, joint).is_some() {
            self.joined.push((ia, ib));
        }
    }

    /// The tubes welded to tube `ti`, directly or through others (smallest index first).
    pub(crate) fn weld_group(&self, ti: usize) -> Vec<usize> {
        let mut group = vec![ti];
        let mut k = 0;
        while k < group.len() {
            let t = group[k];
            for &(a, b) in &self.joined {
                for (x, y) in [(a, b), (b, a)] {
                    if x == t && !group.contains(&y) {
                        group.push(y);
                    }
                }
            }
            k += 1;
        }
        group.sort_unstable();
        group
    }
}
