//! The generic robot functions done physically: pick and place with approach, grasp, lift,
//! transfer, lower, release and retreat waypoints; clamp open/close; weld (only where two tubes
//! touch; welded tubes become one rigid body); offsets along the table axes.

use crate::cell::{
    Cell, FINGER_LEN, FINGER_OPEN_GAP, FINGER_THICK, FINGER_TIP, FINGER_WIDTH, Grasp, plan_iso,
};
use crate::judge::{self, Segment};
use crate::kinematics;
use crate::layout::{JAW_OPEN_GAP, Layout, PlanPose, Start};
use crate::motion::{FAST, SLOW, Waypoint, nearest_half_turn};
use crate::physics::{from_pose, to_pose};
use crate::report::WeldRecord;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rapier3d::prelude::*;
use stdlib::Handle;

/// Height of the tool centre point when carrying or travelling, mm above the table.
pub const TRAVEL_Z: f64 = 130.0;
/// The tool stands this high above a place before descending to it, mm.
const APPROACH: f64 = 70.0;
/// A tube is released this far above its seat and drops onto it, mm.
const RELEASE_DROP: f64 = 0.3;
/// Fingers "touch" a tube within this distance, mm.
const TOUCH: f64 = 0.5;
/// A closed jaw stands this far from the tube's side: it locates the tube without wedging a
/// welded assembly held by several clamps, mm.
const JAW_CLEARANCE: f64 = 0.25;

impl Cell {
    fn place_name(&self, h: Handle) -> String {
        let kind = if self.layout.fastener(h).is_some() {
            "fastener"
        } else if self.layout.container(h).is_some() {
            "container"
        } else {
            "place"
        };
        format!("{kind} `{}`", self.spec.name(h))
    }

    /// Where the program believes tube `ti` lies when it is in place `place`.
    fn believed_pose(&self, ti: usize, place: Handle) -> Result<PlanPose, String> {
        let t = &self.tubes[ti].geom;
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
        Err(format!(
            "`{}` has no geometry: it is neither a container nor a fastener",
            self.spec.name(place)
        ))
    }

    fn arm_of(&self, robot: Handle) -> Result<usize, String> {
        self.arm_index(robot)
            .ok_or_else(|| format!("`{}` is not a robot of this cell", self.spec.name(robot)))
    }

    fn tube_of(&self, object: Handle) -> Result<usize, String> {
        self.tube_index(object)
            .ok_or_else(|| format!("`{}` is not a tube of this cell", self.spec.name(object)))
    }

    fn clamp_of(&self, f: Handle) -> Result<usize, String> {
        self.clamp_index(f)
            .ok_or_else(|| format!("`{}` is not a fastener of this cell", self.spec.name(f)))
    }

    fn above(p: &PlanPose, dz: f64) -> Waypoint {
        Waypoint {
            at: Point3::new(p.centre[0], p.centre[1], p.centre[2] + dz),
            yaw: p.yaw,
        }
    }

    fn travel(p: &PlanPose) -> Waypoint {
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
    fn grasp_at(
        &mut self,
        arm: usize,
        ti: usize,
        pose: &PlanPose,
        place: &str,
    ) -> Result<(), String> {
        let radius = self.tubes[ti].geom.radius;
        self.arms[arm].target_tube = Some(ti);
        self.move_fingers(arm, radius + FINGER_OPEN_GAP)?;
        self.move_tool(arm, Cell::travel(pose), FAST, place)?;
        self.move_tool(arm, Cell::above(pose, 0.0), SLOW, place)?;
        self.move_fingers(arm, radius + 0.05)?;
        self.wait(0.03)?;
        self.attach(arm, ti, place)
    }

    /// Form the grasp: a fixed joint between tool and tube, only if both fingers touch the tube.
    pub(crate) fn attach(&mut self, arm: usize, ti: usize, place: &str) -> Result<(), String> {
        let name = self.tubes[ti].geom.name.clone();
        let touching = self.fingers_touching(arm, ti);
        let Some(body) = self.tube_body(ti).filter(|_| touching == [true, true]) else {
            return Err(match touching {
                [false, false] => format!(
                    "grasp failed at {place}: the fingers closed on nothing (tube `{name}` is not there)"
                ),
                _ => format!("grasp failed at {place}: only one finger touches tube `{name}`"),
            });
        };
        let tool = self.tool_pose(arm);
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
        self.event(format!(
            "`{}` grasped `{name}` at {place}",
            self.arms[arm].geom.name
        ));
        Ok(())
    }

    /// Let go of the held tube and lift the tool clear.
    fn release(&mut self, arm: usize) -> Result<(), String> {
        if let Some(g) = self.arms[arm].grasp.take()
            && let Some(j) = g.joint
        {
            self.phys.world.remove_impulse_joint(j);
        }
        let radius = self.arms[arm]
            .target_tube
            .map_or(12.5, |t| self.tubes[t].geom.radius);
        self.move_fingers(arm, radius + FINGER_OPEN_GAP)?;
        Ok(())
    }

    fn retreat(&mut self, arm: usize) -> Result<(), String> {
        let p = self.tool_pose(arm).translation.vector;
        let yaw = self.arms[arm].yaw;
        let wp = Waypoint {
            at: Point3::new(p.x, p.y, TRAVEL_Z.max(p.z + APPROACH)),
            yaw,
        };
        self.move_tool(arm, wp, SLOW, "its retreat")?;
        self.arms[arm].target_tube = None;
        Ok(())
    }

    /// The point a place's reach is judged by: its declared `at`.
    fn declared_at(&self, place: Handle) -> Option<[f64; 2]> {
        self.layout
            .fastener(place)
            .map(|f| f.at)
            .or_else(|| self.layout.container(place).map(|c| c.at))
    }

    /// Would the open fingers, with the tool at `tool`, stay clear of every other tube?
    fn fingers_clear(&self, ti: usize, tool: &Isometry3<f64>, gap: f64) -> bool {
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
            self.tubes.iter().enumerate().all(|(i, t)| {
                let Some(c) = t.collider.and_then(|c| cols.get(c)) else {
                    return true;
                };
                i == ti
                    || rapier3d::parry::query::distance(&pose, &shape, c.position(), c.shape())
                        .map_or(true, |d| f64::from(d.distance) > 1.0)
            })
        })
    }

    /// Tool poses to grasp a tube at `src` and set it at `dst`, gripping it at the middle or,
    /// where another tube lies there (a tee's bar), 35 mm to one side.
    fn grip_points(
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
        for u in [0.0, 35.0, -35.0] {
            let (a, b) = (at(src, yaw_src, u), at(dst, yaw_dst, u));
            let tool = |p: &PlanPose| {
                Isometry3::from_parts(
                    Translation3::new(p.centre[0], p.centre[1], p.centre[2]),
                    UnitQuaternion::from_rotation_matrix(&kinematics::tool_down(p.yaw)),
                )
            };
            if self.fingers_clear(ti, &tool(&a), gap) && self.fingers_clear(ti, &tool(&b), gap) {
                return (a, b);
            }
        }
        (at(src, yaw_src, 0.0), at(dst, yaw_dst, 0.0))
    }

    pub(crate) fn do_pick_and_place(
        &mut self,
        robot: Handle,
        from: Handle,
        to: Handle,
        object: Handle,
    ) -> Result<(), String> {
        let arm = self.arm_of(robot)?;
        let ti = self.tube_of(object)?;
        let (src_tube, dst_tube) = (self.believed_pose(ti, from)?, self.believed_pose(ti, to)?);
        let (from_name, to_name) = (self.place_name(from), self.place_name(to));
        let (src, dst) = self.grip_points(arm, ti, &src_tube, &dst_tube);
        for (p, name, h) in [(&src, &from_name, from), (&dst, &to_name, to)] {
            let declared = self.declared_at(h);
            self.check_reach(arm, Cell::above(p, 0.0), name, declared)?;
            self.check_reach(arm, Cell::travel(p), name, declared)?;
        }
        self.grasp_at(arm, ti, &src, &from_name)?;
        let src_travel = Cell::travel(&src);
        self.move_tool(
            arm,
            Cell::above(&src, APPROACH.min(src_travel.at.z - src.centre[2])),
            SLOW,
            &from_name,
        )?;
        self.move_tool(arm, src_travel, SLOW, &from_name)?;
        self.move_tool(arm, Cell::travel(&dst), FAST, &to_name)?;
        self.move_tool(arm, Cell::above(&dst, 20.0), SLOW, &to_name)?;
        self.move_tool(arm, Cell::above(&dst, RELEASE_DROP), SLOW / 3.0, &to_name)?;
        self.release(arm)?;
        self.wait(0.1)?;
        self.check_seated(ti, to, &to_name)?;
        self.retreat(arm)?;
        Ok(())
    }

    /// After a release: the tube must lie where the place holds it (the clamp as it physically stands).
    fn check_seated(&self, ti: usize, place: Handle, place_name: &str) -> Result<(), String> {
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
            return Err(format!(
                "tube `{name}` is not seated in {place_name}: it lies {across:.1} mm off the place's axis"
            ));
        }
        Ok(())
    }

    pub(crate) fn do_clamp(&mut self, robot: Handle, f: Handle, close: bool) -> Result<(), String> {
        self.arm_of(robot)?;
        let ci = self.clamp_of(f)?;
        let size = self.clamps[ci].size;
        if !close {
            self.move_jaws(ci, size + JAW_OPEN_GAP)?;
            self.clamps[ci].closed = false;
            return Ok(());
        }
        // Close onto the tube lying between the jaws, if any; on an empty clamp, close to its stop.
        let centre = Vector3::new(
            self.clamps[ci].geom.actual_at[0],
            self.clamps[ci].geom.actual_at[1],
            0.0,
        );
        let inside = (0..self.tubes.len()).find(|&i| {
            self.tube_pose(i).is_some_and(|p| {
                let mut d = p.translation.vector - centre;
                d.z = 0.0;
                d.norm() < 40.0
            })
        });
        let gap = inside.map_or(size - 4.0, |i| self.tubes[i].geom.radius + JAW_CLEARANCE);
        self.move_jaws(ci, gap)?;
        self.wait(0.05)?;
        self.clamps[ci].closed = true;
        Ok(())
    }

    fn segment(&self, ti: usize) -> Option<Segment> {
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

    pub(crate) fn do_weld(&mut self, robot: Handle, a: Handle, b: Handle) -> Result<(), String> {
        let arm = self.arm_of(robot)?;
        let (ia, ib) = (self.tube_of(a)?, self.tube_of(b)?);
        let (na, nb) = (
            self.tubes[ia].geom.name.clone(),
            self.tubes[ib].geom.name.clone(),
        );
        let (Some(sa), Some(sb)) = (self.segment(ia), self.segment(ib)) else {
            return Err(format!(
                "cannot weld `{na}` to `{nb}`: one of them is not in the cell"
            ));
        };
        let m = judge::meet(&sa, &sb);
        // Surface gap: axis distance less the radii, for end-to-side meetings; end to end for butts.
        let gap = if m.angle_deg < judge::ANGLE_TOL {
            m.distance
        } else {
            m.distance - sa.radius.max(sb.radius)
        };
        if gap > self.config.weld_gap {
            return Err(format!(
                "cannot weld `{na}` to `{nb}`: they do not touch (gap {gap:.1} mm, tolerance {:.1} mm)",
                self.config.weld_gap
            ));
        }
        let point = (m.point_a + m.point_b) / 2.0;
        let yaw = {
            let d = sa.dir();
            d.y.atan2(d.x)
        };
        let spot = PlanPose {
            centre: [point.x, point.y, point.z + sa.radius.max(sb.radius) + 25.0],
            yaw,
        };
        let place = format!("the joint of `{na}` and `{nb}`");
        self.check_reach(arm, Cell::above(&spot, 0.0), &place, None)?;
        self.move_fingers(arm, 6.0)?;
        self.move_tool(arm, Cell::travel(&spot), FAST, &place)?;
        self.move_tool(arm, Cell::above(&spot, 0.0), SLOW, &place)?;
        self.wait(0.25)?;
        self.join_bodies(ia, ib);
        self.welds.push(WeldRecord {
            a: na.clone(),
            b: nb.clone(),
            point: point.into(),
            gap,
            step: self.step,
        });
        self.event(format!("welded `{na}` to `{nb}` (gap {gap:.2} mm)"));
        self.move_tool(arm, Cell::travel(&spot), SLOW, &place)?;
        Ok(())
    }

    /// A weld makes two tubes one rigid body: the colliders of `b`'s body move onto `a`'s.
    /// Tubes already one body (the weld closing a frame) stay so: the loop needs no joint.
    /// A weld is a multibody fixed joint between the two tubes' bodies (measured to hold
    /// exactly, where an impulse joint sags). A multibody cannot close a loop: the weld that
    /// closes a frame joins tubes already one rigid tree, so it needs no joint of its own.
    fn join_bodies(&mut self, ia: usize, ib: usize) {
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

    pub(crate) fn do_offset(&mut self, object: Handle, dx: f64, dy: f64) -> Result<(), String> {
        let ti = self.tube_of(object)?;
        let name = self.tubes[ti].geom.name.clone();
        let Some(pose) = self.tube_pose(ti) else {
            return Err(format!("tube `{name}` is not in the cell"));
        };
        let here = PlanPose {
            centre: pose.translation.vector.into(),
            yaw: {
                let x = pose.rotation * Vector3::x();
                x.y.atan2(x.x)
            },
        };
        let mut there = here;
        there.centre[0] += dx;
        there.centre[1] += dy;
        let place = format!("tube `{name}`");
        let arm = (0..self.arms.len())
            .find(|&a| {
                self.check_reach(a, Cell::above(&here, 0.0), &place, None)
                    .is_ok()
                    && self
                        .check_reach(a, Cell::above(&there, 0.0), &place, None)
                        .is_ok()
            })
            .ok_or_else(|| {
                format!("unreachable: no arm reaches {place} and its offset position")
            })?;
        self.grasp_at(arm, ti, &here, &place)?;
        self.move_tool(arm, Cell::above(&there, 0.0), SLOW / 3.0, &place)?;
        self.release(arm)?;
        self.retreat(arm)?;
        Ok(())
    }
}
