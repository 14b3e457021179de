//! Each robot command expanded, when it starts, into the motions and instant actions that do it
//! physically, after the physical rules are checked on the cell as it stands: a pick needs the
//! tube where the program says and its destination free of interference; a weld needs both tubes
//! in closed clamps, at rest and touching (a negative gap is interference); an offset moves only
//! a free tube; a clamp is worked only by an arm that reaches it. Every tool path is checked for
//! reach and joint limits before it is driven. A refusal is a `Cause`; it does not run motions
//! (`tracks` does) or know the command rules of the recording robot (`robot`).

use crate::cause::{Cause, PartName, Place};
use crate::cell::{Cell, plan_iso};
use crate::judge;
use crate::layout::{JAW_OPEN_GAP, Layout, PlanPose};
use crate::moves::{APPROACH, Cmd, FAST, Micro, RELEASE_DROP, SLOW, TRAVEL_Z, Waypoint};
use crate::ops::JAW_CLEARANCE;
use crate::physics::Part;
use crate::report::WeldRecord;
use crate::trace::EventKind;
use nalgebra::{Point3, Vector3};
use rapier3d::prelude::*;
use stdlib::Handle;

/// Below this (mm) two shapes are taken to overlap: the f32 shapes' numeric floor, not a slack.
/// Used on designed poses (fixture targets, where things start).
pub const INTERFERENCE_FLOOR: f64 = 0.01;
/// On simulated poses (tubes as the physics leaves them at a weld), contacts settle this far
/// into each other (the solver's contact slack, the jaws' clearance); more is interference, mm.
pub const SETTLED_OVERLAP: f64 = 0.25;
/// A tube moving faster than this is not at rest, mm/s and rad/s.
const REST_SPEED: f64 = 2.0;
const REST_SPIN: f64 = 0.02;
/// A tube farther than this from where the program believes it is is not there, mm.
const WHERE_SAID: f64 = 5.0;

impl Cell {
    pub(crate) fn expand(&mut self, cmd: &Cmd, track: Option<Handle>) -> Result<Vec<Micro>, Cause> {
        match *cmd {
            Cmd::Pick {
                robot,
                from,
                to,
                object,
            } => self.expand_pick(robot, from, to, object),
            Cmd::Offset {
                object,
                dx,
                dy,
                robot,
            } => self.expand_offset(object, dx, dy, robot.or(track)),
            Cmd::Clamp {
                robot,
                fastener,
                close,
            } => self.expand_clamp(robot, fastener, close),
            Cmd::Weld { robot, a, b } => self.expand_weld(robot, a, b),
        }
    }

    /// The signed distance between two tubes' surfaces and the point between them (negative:
    /// they overlap by that much), from their exact shapes as they lie.
    pub(crate) fn tube_gap(&self, ia: usize, ib: usize) -> Option<(f64, Vector3<f64>)> {
        let cols = &self.phys.world.colliders;
        let a = cols.get(self.tubes[ia].collider?)?;
        let b = cols.get(self.tubes[ib].collider?)?;
        let c =
            rapier3d::parry::query::contact(a.position(), a.shape(), b.position(), b.shape(), 1e4)
                .ok()
                .flatten()?;
        let (sa, sb) = (self.segment(ia)?, self.segment(ib)?);
        let m = judge::meet(&sa, &sb);
        Some((f64::from(c.dist), (m.point_a + m.point_b) / 2.0))
    }

    /// The deepest overlap of a shape at `pose` with any collider of the cell except `skip`.
    fn overlaps_at(
        &self,
        shape: &dyn rapier3d::parry::shape::Shape,
        pose: &Pose,
        skip: impl Fn(Part) -> bool,
    ) -> Option<(f64, Part)> {
        let mut worst: Option<(f64, Part)> = None;
        for (_, c) in self.phys.world.colliders.iter() {
            let Some(part) = Part::decode(c.user_data) else {
                continue;
            };
            if skip(part) {
                continue;
            }
            let Ok(Some(k)) =
                rapier3d::parry::query::contact(pose, shape, c.position(), c.shape(), 0.0)
            else {
                continue;
            };
            let d = f64::from(k.dist);
            if d < -INTERFERENCE_FLOOR && worst.is_none_or(|(w, _)| d < w) {
                worst = Some((d, part));
            }
        }
        worst
    }

    /// A tube set at `target` must not overlap any other tube or any fixture (its own
    /// included, as it stands: an open clamp's jaws and rails leave its seat clear).
    fn check_destination(&self, ti: usize, place: Handle, target: &PlanPose) -> Result<(), Cause> {
        let Some(c) = self.tubes[ti].collider else {
            return Ok(());
        };
        let Some(col) = self.phys.world.colliders.get(c) else {
            return Ok(());
        };
        let own_tray = self
            .layout
            .containers
            .iter()
            .position(|c| c.handle == place)
            .map(|k| k as u32);
        let pose = crate::physics::to_pose(&plan_iso(target));
        // Other tubes the program has set in fasteners are judged at their designed targets
        // (the physics leaves them a few hundredths of a millimetre off).
        for (k, t) in self.tubes.iter().enumerate() {
            let Some(oc) = t.collider.and_then(|c| self.phys.world.colliders.get(c)) else {
                continue;
            };
            let Some(f) = self
                .rules
                .location(t.geom.handle)
                .and_then(|h| self.layout.fastener(h))
            else {
                continue;
            };
            if k == ti {
                continue;
            }
            let other = crate::physics::to_pose(&plan_iso(&Layout::seat_pose(f, t.geom.radius)));
            if let Ok(Some(c)) =
                rapier3d::parry::query::contact(&pose, col.shape(), &other, oc.shape(), 0.0)
                && f64::from(c.dist) < -INTERFERENCE_FLOOR
            {
                return Err(Cause::Interference {
                    tube: self.tubes[ti].geom.name.clone(),
                    place: self.place_name(place),
                    with: Box::new(PartName::Tube {
                        name: t.geom.name.clone(),
                        held_by: None,
                    }),
                    overlap_mm: -f64::from(c.dist),
                });
            }
        }
        let in_fastener = |k: usize| {
            self.rules
                .location(self.tubes[k].geom.handle)
                .is_some_and(|h| self.layout.fastener(h).is_some())
        };
        let hit = self.overlaps_at(col.shape(), &pose, |p| match p {
            Part::Tube(k) => k as usize == ti || in_fastener(k as usize),
            // Its own fixture too, as it physically stands (open): a displaced fastener's
            // rails or jaws in the way are found before the tube is lowered onto them.
            Part::Pad(_) | Part::Jaw(_) => false,
            Part::Tray(k) => Some(k) == own_tray,
            Part::Table => own_tray.is_some(),
            Part::Link(..) | Part::Finger(..) => true,
        });
        if let Some((d, part)) = hit {
            return Err(Cause::Interference {
                tube: self.tubes[ti].geom.name.clone(),
                place: self.place_name(place),
                with: Box::new(self.name_of_part(part)),
                overlap_mm: -d,
            });
        }
        Ok(())
    }

    fn expand_pick(
        &mut self,
        robot: Handle,
        from: Handle,
        to: Handle,
        object: Handle,
    ) -> Result<Vec<Micro>, Cause> {
        let arm = self.arm_of(robot)?;
        let ti = self.tube_of(object)?;
        let (src_tube, dst_tube) = (self.believed_pose(ti, from)?, self.believed_pose(ti, to)?);
        let (from_name, to_name) = (self.place_name(from), self.place_name(to));
        let name = self.tubes[ti].geom.name.clone();
        if let Some(p) = self.tube_pose(ti) {
            let off = (p.translation.vector - plan_iso(&src_tube).translation.vector).norm();
            if off > WHERE_SAID {
                return Err(Cause::NotWhereSaid {
                    tube: name,
                    place: from_name,
                    off_mm: off,
                });
            }
        }
        self.check_destination(ti, to, &dst_tube)?;
        let (src, dst) = self.grip_points(arm, ti, &src_tube, &dst_tube);
        self.origins.insert(arm, (from, src));
        self.seen.remove(&ti);
        let src_travel = Cell::travel(&src);
        let lift = Cell::above(&src, APPROACH.min(src_travel.at.z - src.centre[2]));
        let path = [
            (Cell::travel(&src), &from_name),
            (Cell::above(&src, 0.0), &from_name),
            (lift, &from_name),
            (src_travel, &from_name),
            (Cell::travel(&dst), &to_name),
            (Cell::above(&dst, 20.0), &to_name),
            (Cell::above(&dst, RELEASE_DROP), &to_name),
        ];
        self.check_path(arm, &path)?;
        let mut m = self.grasp_micros(arm, ti, &src, &from_name);
        m.push(Micro::tool(arm, lift, SLOW, &from_name));
        m.push(Micro::tool(arm, src_travel, SLOW, &from_name));
        m.push(Micro::tool(arm, Cell::travel(&dst), FAST, &to_name));
        m.push(Micro::tool(arm, Cell::above(&dst, 20.0), SLOW, &to_name));
        m.push(Micro::tool(
            arm,
            Cell::above(&dst, RELEASE_DROP),
            SLOW / 3.0,
            &to_name,
        ));
        m.extend(self.release_micros(arm, ti));
        m.push(Micro::Wait { seconds: 0.1 });
        m.push(Micro::CheckSeated {
            tube: ti,
            place: to,
            name: to_name,
        });
        m.extend(Micro::retreat(arm));
        Ok(m)
    }

    /// The clamp whose closed jaws hold tube `ti` now, if any.
    pub(crate) fn clamp_holding(&self, ti: usize) -> Option<usize> {
        let p = self.tube_pose(ti)?;
        let c = p.translation.vector;
        self.clamps.iter().position(|cl| {
            cl.closed && (c.x - cl.geom.actual_at[0]).hypot(c.y - cl.geom.actual_at[1]) < 3.0
        })
    }

    fn expand_clamp(&mut self, robot: Handle, f: Handle, close: bool) -> Result<Vec<Micro>, Cause> {
        let arm = self.arm_of(robot)?;
        let ci = self.clamp_of(f)?;
        let g = &self.clamps[ci].geom;
        let at = Waypoint {
            at: Point3::new(g.actual_at[0], g.actual_at[1], TRAVEL_Z),
            yaw: g.angle_deg.to_radians(),
        };
        let place = self.place_name(f);
        self.check_reach(arm, at, &place)?;
        let size = self.clamps[ci].size;
        if !close {
            return Ok(vec![
                Micro::Jaws {
                    clamp: ci,
                    gap: size + JAW_OPEN_GAP,
                },
                Micro::ClampState {
                    clamp: ci,
                    closed: false,
                },
            ]);
        }
        // Close onto the tube lying between the jaws, if any; on an empty clamp, to its stop.
        let centre = Vector3::new(g.actual_at[0], g.actual_at[1], 0.0);
        let inside = (0..self.tubes.len()).find(|&i| {
            self.tube_pose(i).is_some_and(|p| {
                let mut d = p.translation.vector - centre;
                d.z = 0.0;
                d.norm() < 40.0
            })
        });
        let gap = inside.map_or(size - 4.0, |i| self.tubes[i].geom.radius + JAW_CLEARANCE);
        Ok(vec![
            Micro::Jaws { clamp: ci, gap },
            Micro::Wait { seconds: 0.05 },
            Micro::ClampState {
                clamp: ci,
                closed: true,
            },
        ])
    }

    /// A tube to be welded must lie in a closed clamp and be at rest.
    fn ready_to_weld(&self, ti: usize) -> Result<(), Cause> {
        let tube = || self.tubes[ti].geom.name.clone();
        if self.clamp_holding(ti).is_none() && self.weld_group(ti).len() == 1 {
            return Err(Cause::NotClamped { tube: tube() });
        }
        if let Some(b) = self.tube_body(ti) {
            let body = &self.phys.world.bodies[b];
            let (v, w) = (body.linvel().length(), body.angvel().length());
            if f64::from(v) > REST_SPEED || f64::from(w) > REST_SPIN {
                return Err(Cause::Moving {
                    tube: tube(),
                    speed_mm_s: f64::from(v),
                });
            }
        }
        Ok(())
    }

    /// The two tubes' gap, refused when they overlap or do not touch.
    fn weld_gap(&self, ia: usize, ib: usize) -> Result<(f64, Vector3<f64>), Cause> {
        let (a, b) = self.pair_names(ia, ib);
        let Some((gap, point)) = self.tube_gap(ia, ib) else {
            return Err(Cause::WeldMissing { a, b });
        };
        if gap < -SETTLED_OVERLAP {
            return Err(Cause::WeldOverlap {
                a,
                b,
                overlap_mm: -gap,
            });
        }
        if gap > self.config.weld_gap {
            return Err(Cause::WeldApart {
                a,
                b,
                gap_mm: gap,
                tolerance_mm: self.config.weld_gap,
            });
        }
        Ok((gap, point))
    }

    fn pair_names(&self, ia: usize, ib: usize) -> (String, String) {
        (
            self.tubes[ia].geom.name.clone(),
            self.tubes[ib].geom.name.clone(),
        )
    }

    fn expand_weld(&mut self, robot: Handle, a: Handle, b: Handle) -> Result<Vec<Micro>, Cause> {
        let arm = self.arm_of(robot)?;
        let (ia, ib) = (self.tube_of(a)?, self.tube_of(b)?);
        let missing = || {
            let (a, b) = self.pair_names(ia, ib);
            Cause::WeldMissing { a, b }
        };
        if self.tube_pose(ia).is_none() || self.tube_pose(ib).is_none() {
            return Err(missing());
        }
        self.ready_to_weld(ia)?;
        self.ready_to_weld(ib)?;
        let (_, point) = self.weld_gap(ia, ib)?;
        let (sa, sb) = (
            self.segment(ia).ok_or_else(missing)?,
            self.segment(ib).ok_or_else(missing)?,
        );
        let yaw = {
            let d = sa.dir();
            d.y.atan2(d.x)
        };
        let spot = PlanPose {
            centre: [point.x, point.y, point.z + sa.radius.max(sb.radius) + 25.0],
            yaw,
        };
        let (a, b) = self.pair_names(ia, ib);
        let place = Place::Joint { a, b };
        self.check_path(
            arm,
            &[
                (Cell::travel(&spot), &place),
                (Cell::above(&spot, 0.0), &place),
            ],
        )?;
        Ok(vec![
            Micro::Fingers { arm, gap: 6.0 },
            Micro::tool(arm, Cell::travel(&spot), FAST, &place),
            Micro::tool(arm, Cell::above(&spot, 0.0), SLOW, &place),
            Micro::Wait { seconds: 0.25 },
            Micro::Weld { arm, a: ia, b: ib },
            Micro::tool(arm, Cell::travel(&spot), SLOW, &place),
        ])
    }

    /// The weld itself, on the tubes as they lie at that moment.
    pub(crate) fn weld_now(&mut self, _arm: usize, ia: usize, ib: usize) -> Result<(), Cause> {
        self.ready_to_weld(ia)?;
        self.ready_to_weld(ib)?;
        let (gap, point) = self.weld_gap(ia, ib)?;
        self.join_bodies(ia, ib);
        let (na, nb) = (
            self.tubes[ia].geom.name.clone(),
            self.tubes[ib].geom.name.clone(),
        );
        self.welds.push(WeldRecord {
            a: na.clone(),
            b: nb.clone(),
            point: point.into(),
            gap,
            step: self.step,
        });
        self.event(
            EventKind::Weld,
            format!("welded `{na}` to `{nb}` (gap {gap:.2} mm)"),
        );
        Ok(())
    }

    fn expand_offset(
        &mut self,
        object: Handle,
        dx: f64,
        dy: f64,
        robot: Option<Handle>,
    ) -> Result<Vec<Micro>, Cause> {
        let ti = self.tube_of(object)?;
        let name = self.tubes[ti].geom.name.clone();
        let Some(pose) = self.tube_pose(ti) else {
            return Err(Cause::TubeMissing { tube: name });
        };
        if let Some(ci) = self.clamp_holding(ti) {
            return Err(Cause::ShiftClamped {
                tube: name,
                fastener: self.clamps[ci].geom.name.clone(),
            });
        }
        if let Some(&other) = self.weld_group(ti).iter().find(|&&k| k != ti) {
            return Err(Cause::ShiftWelded {
                tube: name,
                welded_to: self.tubes[other].geom.name.clone(),
            });
        }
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
        let place = Place::Tube { name };
        let fits = |a: usize| {
            self.check_path(
                a,
                &[
                    (Cell::travel(&here), &place),
                    (Cell::above(&here, 0.0), &place),
                    (Cell::above(&there, 0.0), &place),
                ],
            )
        };
        let arm = match robot.and_then(|r| self.arm_index(r)) {
            Some(a) => {
                fits(a)?;
                a
            }
            None => (0..self.arms.len())
                .find(|&a| fits(a).is_ok())
                .ok_or_else(|| Cause::NoArmReaches {
                    place: place.clone(),
                })?,
        };
        let mut m = self.grasp_micros(arm, ti, &here, &place);
        m.push(Micro::tool(
            arm,
            Cell::above(&there, 0.0),
            SLOW / 3.0,
            &place,
        ));
        m.extend(self.release_micros(arm, ti));
        m.extend(Micro::retreat(arm));
        Ok(m)
    }
}
