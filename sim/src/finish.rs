//! The end of a run: joints classified from the final poses and compared with the goals, pose
//! errors against the fixtures, then the hold check (clamps open, settle, lift each welded
//! assembly by one tube and see that all of it rises), and the `Report`. It does not run the
//! program: it judges the cell the program left.

use crate::cause::{Cause, Place};
use crate::cell::{Cell, FINGER_OPEN_GAP};
use crate::judge;
use crate::layout::{JAW_OPEN_GAP, Layout, PlanPose};
use crate::moves::{FAST, SLOW, TRAVEL_Z, Waypoint};
use crate::report::{
    Failure, FinalPose, GoalCheck, GoalMiss, HoldCheck, JointFound, JointKind, PlaceCheck,
    PlaceMiss, Report, Sketch, Verdict,
};
use nalgebra::{Isometry3, Point3, Vector3};
use std::collections::BTreeMap;

const SETTLE_S: f64 = 1.0;
const LIFT_MM: f64 = 30.0;

fn yaw_tilt(p: &Isometry3<f64>) -> (f64, f64) {
    let a = p.rotation * Vector3::x();
    (
        a.y.atan2(a.x).to_degrees(),
        a.z.abs().min(1.0).asin().to_degrees(),
    )
}

/// Angle between two tube axes, 0..90° (a tube is the same either way round).
fn axis_angle(a: &Isometry3<f64>, b: &Isometry3<f64>) -> f64 {
    let (x, y) = (a.rotation * Vector3::x(), b.rotation * Vector3::x());
    x.dot(&y).abs().min(1.0).acos().to_degrees()
}

/// The tubes lifted and how far each rose, and the assemblies not lifted (their tubes' names).
type Lifted = (Vec<(String, f64)>, Vec<Vec<String>>);

/// The hold check's note on an assembly not lifted.
fn not_lifted_note(names: &[String]) -> String {
    format!(
        "no free grasp to lift the assembly of {}: its welds were not load-tested",
        names.join(", ")
    )
}

impl Cell {
    fn welded(&self, a: &str, b: &str) -> bool {
        self.welds
            .iter()
            .any(|w| (w.a == a && w.b == b) || (w.a == b && w.b == a))
    }

    fn joints_found(&self) -> Vec<JointFound> {
        let segs = self.segments();
        let mut out = Vec::new();
        for i in 0..segs.len() {
            for j in i + 1..segs.len() {
                let (Some(a), Some(b)) = (&segs[i], &segs[j]) else {
                    continue;
                };
                let (na, nb) = (&self.tubes[i].geom.name, &self.tubes[j].geom.name);
                let (kind, stem, m) = judge::classify(a, b);
                let welded = self.welded(na, nb);
                if kind.is_none() && !welded {
                    continue;
                }
                out.push(JointFound {
                    a: na.clone(),
                    b: nb.clone(),
                    kind,
                    stem: stem.map(|a_is_stem| if a_is_stem { na.clone() } else { nb.clone() }),
                    angle_deg: m.angle_deg,
                    distance_mm: m.distance,
                    welded,
                    point: ((m.point_a + m.point_b) / 2.0).into(),
                });
            }
        }
        out
    }

    fn goal_checks(&self, joints: &[JointFound]) -> Vec<GoalCheck> {
        let mut out = Vec::new();
        for g in &self.spec.goals {
            let Some(expected) = JointKind::from_pred(&g.pred) else {
                continue;
            };
            let [a, b] = g.args.as_slice() else {
                continue;
            };
            let (na, nb) = (
                self.spec.name(*a).to_string(),
                self.spec.name(*b).to_string(),
            );
            let goal = format!("{}({na}, {nb})", g.pred);
            let j = joints
                .iter()
                .find(|j| (j.a == na && j.b == nb) || (j.a == nb && j.b == na));
            let found = j.and_then(|j| j.kind);
            let welded = self.welded(&na, &nb);
            let mut why = None;
            let mut verified = welded && found == Some(expected);
            if expected == JointKind::Tee
                && found == Some(JointKind::Tee)
                && let Some(stem) = j.and_then(|j| j.stem.clone())
                && stem != na
            {
                verified = false;
                why = Some(GoalMiss::WrongStem {
                    stem,
                    expected: na.clone(),
                });
            }
            if !welded {
                why = Some(GoalMiss::NotWelded);
            } else if found != Some(expected) {
                why = Some(GoalMiss::WrongType { found });
            }
            out.push(GoalCheck {
                goal,
                expected,
                found,
                welded,
                verified,
                note: why.as_ref().map_or(String::new(), ToString::to_string),
                why,
            });
        }
        out
    }

    /// Each tube's final pose, and for a tube the program left in a fastener, its error from
    /// that fixture's target (where the program believes the fastener is) and whether it is
    /// within tolerance.
    fn final_poses(&self) -> Vec<FinalPose> {
        (0..self.tubes.len())
            .filter_map(|i| {
                let p = self.tube_pose(i)?;
                let (yaw, tilt) = yaw_tilt(&p);
                let g = &self.tubes[i].geom;
                let c = p.translation.vector;
                let place = self.rules.location(g.handle);
                let seat = place.and_then(|h| self.layout.fastener(h));
                let (fixture, err_mm, err_deg, ok) = match seat {
                    Some(f) => {
                        let t = crate::cell::plan_iso(&Layout::seat_pose(f, g.radius));
                        let (mm, deg) = ((c - t.translation.vector).norm(), axis_angle(&p, &t));
                        (
                            Some(f.name.clone()),
                            Some(mm),
                            Some(deg),
                            Some(mm <= self.config.pose_tol_mm && deg <= self.config.pose_tol_deg),
                        )
                    }
                    None => (None, None, None, None),
                };
                Some(FinalPose {
                    name: g.name.clone(),
                    centre: c.into(),
                    yaw_deg: yaw,
                    tilt_deg: tilt,
                    fixture,
                    error_mm: err_mm,
                    error_deg: err_deg,
                    within_tolerance: ok,
                })
            })
            .collect()
    }

    /// `in(t, p)` goals: the program put the tube there, and it physically lies there (in a
    /// fastener: within the pose tolerance of its target; in a tray: on the tray's plate).
    fn place_checks(&self, poses: &[FinalPose]) -> Vec<PlaceCheck> {
        let mut out = Vec::new();
        for g in &self.spec.goals {
            let (stdlib::welding::IN, [t, p]) = (g.pred.as_str(), g.args.as_slice()) else {
                continue;
            };
            let (tn, pn) = (
                self.spec.name(*t).to_string(),
                self.spec.name(*p).to_string(),
            );
            let said = self.rules.location(*t) == Some(*p);
            let pose = poses.iter().find(|f| f.name == tn);
            let (verified, why) = if !said {
                (false, Some(PlaceMiss::Elsewhere { tube: tn.clone() }))
            } else if let Some(f) = self.layout.fastener(*p) {
                match pose.and_then(|x| x.within_tolerance) {
                    Some(true) => (true, None),
                    _ => (
                        false,
                        Some(PlaceMiss::OffTarget {
                            tube: tn.clone(),
                            fastener: f.name.clone(),
                        }),
                    ),
                }
            } else if let Some(c) = self.layout.container(*p) {
                let on_tray = self.tube_pose_index(*t).is_some_and(|i| {
                    let r = self.tubes[i].geom.radius;
                    (0..=c.slots.len()).any(|k| {
                        let s = self.layout.slot_pose(c, k, r);
                        self.tube_pose(i).is_some_and(|q| {
                            let d = q.translation.vector;
                            (d.x - s.centre[0]).hypot(d.y - s.centre[1]) < c.pitch / 2.0
                                && (d.z - s.centre[2]).abs() < 2.0
                        })
                    })
                });
                if on_tray {
                    (true, None)
                } else {
                    (
                        false,
                        Some(PlaceMiss::NotIn {
                            tube: tn.clone(),
                            container: pn.clone(),
                        }),
                    )
                }
            } else {
                (said, None)
            };
            out.push(PlaceCheck {
                goal: format!("in({tn}, {pn})"),
                verified,
                note: why.as_ref().map_or(String::new(), ToString::to_string),
                why,
            });
        }
        out
    }

    fn tube_pose_index(&self, h: stdlib::Handle) -> Option<usize> {
        self.tube_index(h)
    }

    fn open_all_clamps(&mut self) -> Result<(), Cause> {
        let n = ((JAW_OPEN_GAP + 4.0) / 60.0 / self.config.dt).ceil() as u64;
        let starts: Vec<f64> = self.clamps.iter().map(|c| c.gap).collect();
        for i in 1..=n {
            for (c, g0) in self.clamps.iter_mut().zip(&starts) {
                let g1 = c.size + JAW_OPEN_GAP;
                c.gap = g0 + (g1 - g0) * (i as f64 / n as f64);
            }
            self.tick()?;
        }
        for c in &mut self.clamps {
            c.closed = false;
        }
        Ok(())
    }

    /// A grasp for the lift test: an arm, a tube of the assembly and a point along it where
    /// the open fingers touch nothing else and the arm reaches.
    fn lift_point(&self, members: &[usize]) -> Option<(usize, usize, PlanPose)> {
        for &m in members {
            let p = self.tube_pose(m)?;
            let (yaw, _) = yaw_tilt(&p);
            let g = &self.tubes[m].geom;
            let room = g.length / 2.0 - crate::cell::FINGER_WIDTH / 2.0 - 5.0;
            let axis = p.rotation * Vector3::x();
            for u in crate::ops::GRIP_OFFSETS.iter().filter(|u| u.abs() <= room) {
                let c = p.translation.vector + axis * *u;
                let here = PlanPose {
                    centre: [c.x, c.y, c.z],
                    yaw: yaw.to_radians(),
                };
                let tool = nalgebra::Isometry3::from_parts(
                    nalgebra::Translation3::from(c),
                    nalgebra::UnitQuaternion::from_rotation_matrix(&crate::kinematics::tool_down(
                        here.yaw,
                    )),
                );
                if !self.fingers_clear(m, &tool, g.radius + FINGER_OPEN_GAP) {
                    continue;
                }
                let place = &Place::LiftTest;
                let wp = |z: f64| Waypoint {
                    at: Point3::new(c.x, c.y, z),
                    yaw: here.yaw,
                };
                if let Some(arm) = (0..self.arms.len()).find(|&a| {
                    self.check_path(
                        a,
                        &[
                            (wp(TRAVEL_Z), place),
                            (wp(c.z), place),
                            (wp(c.z + LIFT_MM), place),
                        ],
                    )
                    .is_ok()
                }) {
                    return Some((arm, m, here));
                }
            }
        }
        None
    }

    /// Move every arm but `arm` back to its home pose (up and out of the way of the lift).
    fn park_others(&mut self, arm: usize) -> Result<(), Cause> {
        let centre = {
            let (lo, hi) = self.layout.table_extent();
            [(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0]
        };
        for a in 0..self.arms.len() {
            if a == arm {
                continue;
            }
            // Straight out from its base, away from the assembly it might reach over.
            let base = self.arms[a].geom.base;
            let (dx, dy) = (base[0] - centre[0], base[1] - centre[1]);
            let d = dx.hypot(dy).max(1.0);
            let r = 0.55 * self.arms[a].geom.reach;
            // A quarter turn from home, to the side facing away from the table centre.
            let h = self.arms[a].home_yaw;
            let side = |az: f64| az.cos() * dx / d + az.sin() * dy / d;
            let (left, right) = (
                h + std::f64::consts::FRAC_PI_2,
                h - std::f64::consts::FRAC_PI_2,
            );
            let az = if side(left) >= side(right) {
                left
            } else {
                right
            };
            let park = Point3::new(base[0] + r * az.cos(), base[1] + r * az.sin(), 200.0);
            let p = self.tool_pose(a).translation.vector;
            let up = Waypoint {
                at: Point3::new(p.x, p.y, TRAVEL_Z.max(p.z)),
                yaw: self.arms[a].yaw,
            };
            self.move_tool(a, up, SLOW, &Place::Parking)?;
            // Swing there along an arc at the parking radius (a chord would fold the arm).
            let az0 = (p.y - base[1]).atan2(p.x - base[0]);
            let az1 = (park.y - base[1]).atan2(park.x - base[0]);
            let mut turn = az1 - az0;
            while turn > std::f64::consts::PI {
                turn -= 2.0 * std::f64::consts::PI;
            }
            while turn < -std::f64::consts::PI {
                turn += 2.0 * std::f64::consts::PI;
            }
            let n = (turn.abs() / 15f64.to_radians()).ceil().max(1.0) as usize;
            for k in 0..=n {
                let az = az0 + turn * k as f64 / n as f64;
                let wp = Waypoint {
                    at: Point3::new(base[0] + r * az.cos(), base[1] + r * az.sin(), park.z),
                    yaw: self.arms[a].yaw,
                };
                self.move_tool(a, wp, FAST, &Place::Parking)?;
            }
        }
        Ok(())
    }

    /// Lift each welded assembly by a free grasp on one of its tubes; every tube of it must
    /// rise with it. An assembly with no free grasp is not lifted: a note, not a failure.
    fn lift_test(&mut self) -> Result<Lifted, Cause> {
        let mut groups: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
        for i in 0..self.tubes.len() {
            let g = self.weld_group(i);
            if g.len() > 1 {
                groups.insert(g[0], g);
            }
        }
        let mut lifted = Vec::new();
        let mut not_lifted = Vec::new();
        for (_, members) in groups {
            let Some((arm, first, here)) = self.lift_point(&members) else {
                not_lifted.push(
                    members
                        .iter()
                        .map(|&m| self.tubes[m].geom.name.clone())
                        .collect(),
                );
                continue;
            };
            self.park_others(arm)?;
            let c = Vector3::from(here.centre);
            let name = self.tubes[first].geom.name.clone();
            let place = Place::LiftTube { name: name.clone() };
            let before: Vec<f64> = members
                .iter()
                .map(|&m| self.tube_pose(m).map_or(0.0, |p| p.translation.vector.z))
                .collect();
            self.lift_grasp(arm, first, &here, &place)?;
            let up = Waypoint {
                at: Point3::new(c.x, c.y, c.z + LIFT_MM),
                yaw: here.yaw,
            };
            self.move_tool(arm, up, SLOW / 3.0, &place)?;
            self.wait(0.3)?;
            for (k, &m) in members.iter().enumerate() {
                let z = self.tube_pose(m).map_or(0.0, |p| p.translation.vector.z);
                let rose = z - before[k];
                lifted.push((self.tubes[m].geom.name.clone(), rose));
                if (rose - LIFT_MM).abs() > 2.0 {
                    return Err(Cause::CameApart {
                        lifted: name,
                        tube: self.tubes[m].geom.name.clone(),
                        rose_mm: rose,
                        expected_mm: LIFT_MM,
                    });
                }
            }
            self.move_tool(
                arm,
                Waypoint {
                    at: Point3::from(c),
                    yaw: here.yaw,
                },
                SLOW / 3.0,
                &place,
            )?;
            self.lift_release(arm, first)?;
        }
        Ok((lifted, not_lifted))
    }

    fn lift_grasp(
        &mut self,
        arm: usize,
        ti: usize,
        here: &PlanPose,
        place: &Place,
    ) -> Result<(), Cause> {
        let r = self.tubes[ti].geom.radius;
        self.arms[arm].target_tube = Some(ti);
        self.move_fingers(arm, r + FINGER_OPEN_GAP)?;
        let above = Waypoint {
            at: Point3::new(here.centre[0], here.centre[1], TRAVEL_Z),
            yaw: here.yaw,
        };
        self.move_tool(arm, above, FAST, place)?;
        let at = Waypoint {
            at: Point3::from(here.centre),
            yaw: here.yaw,
        };
        self.move_tool(arm, at, SLOW, place)?;
        self.move_fingers(arm, r + 0.05)?;
        self.wait(0.03)?;
        self.attach(arm, ti, place)
    }

    fn lift_release(&mut self, arm: usize, ti: usize) -> Result<(), Cause> {
        if let Some(g) = self.arms[arm].grasp.take()
            && let Some(j) = g.joint
        {
            self.phys.world.remove_impulse_joint(j);
        }
        let r = self.tubes[ti].geom.radius;
        self.move_fingers(arm, r + FINGER_OPEN_GAP)?;
        let p = self.tool_pose(arm).translation.vector;
        let up = Waypoint {
            at: Point3::new(p.x, p.y, TRAVEL_Z),
            yaw: self.arms[arm].yaw,
        };
        self.move_tool(arm, up, SLOW, &Place::Retreat)?;
        self.arms[arm].target_tube = None;
        Ok(())
    }

    /// The hold check, and the cause when it failed.
    fn hold_check(&mut self) -> (HoldCheck, Option<Cause>) {
        let before: Vec<Option<Isometry3<f64>>> =
            (0..self.tubes.len()).map(|i| self.tube_pose(i)).collect();
        let mut check = HoldCheck {
            settle_s: SETTLE_S,
            max_drift_mm: 0.0,
            max_drift_deg: 0.0,
            held: false,
            lifted: Vec::new(),
            not_lifted: Vec::new(),
            note: String::new(),
        };
        if let Err(e) = self.open_all_clamps().and_then(|_| self.wait(SETTLE_S)) {
            return (check, Some(e));
        }
        for (i, b) in before.iter().enumerate() {
            let (Some(b), Some(a)) = (b, self.tube_pose(i)) else {
                continue;
            };
            check.max_drift_mm = check
                .max_drift_mm
                .max((a.translation.vector - b.translation.vector).norm());
            check.max_drift_deg = check.max_drift_deg.max(axis_angle(&a, b));
        }
        if check.max_drift_mm > self.config.pose_tol_mm
            || check.max_drift_deg > self.config.pose_tol_deg
        {
            let drift = Cause::Drift {
                mm: check.max_drift_mm,
                deg: check.max_drift_deg,
            };
            return (check, Some(drift));
        }
        match self.lift_test() {
            Ok((l, not_lifted)) => {
                check.lifted = l;
                let notes: Vec<String> = not_lifted.iter().map(|n| not_lifted_note(n)).collect();
                check.note = notes.join("; ");
                check.not_lifted = not_lifted;
            }
            Err(e) => return (check, Some(e)),
        }
        check.held = true;
        (check, None)
    }

    fn sketch(&self) -> Sketch {
        Sketch {
            table: self.layout.table_extent(),
            robots: self
                .arms
                .iter()
                .map(|a| (a.geom.name.clone(), a.geom.base, a.geom.reach))
                .collect(),
            containers: self
                .layout
                .containers
                .iter()
                .map(|c| (c.name.clone(), c.at))
                .collect(),
            fasteners: self
                .clamps
                .iter()
                .map(|c| {
                    (
                        c.geom.name.clone(),
                        c.geom.at,
                        c.geom.actual_at,
                        c.geom.angle_deg,
                    )
                })
                .collect(),
            tubes: self
                .tubes
                .iter()
                .map(|t| (t.geom.name.clone(), t.geom.length, t.geom.radius))
                .collect(),
        }
    }

    /// Judge the cell after the program and produce the report.
    pub fn finish(mut self) -> Report {
        self.step = None;
        self.command = "final check".into();
        let joints = self.joints_found();
        let goals = self.goal_checks(&joints);
        let final_poses = self.final_poses();
        let places = self.place_checks(&final_poses);
        let mut hold = None;
        if self.failure.is_none() && !self.poisoned && !self.welds.is_empty() {
            let (mut h, failed) = self.hold_check();
            if let Some(cause) = failed {
                h.note = cause.to_string();
                self.failure = Some(Failure::new(None, "hold check", self.time, cause, None));
            }
            hold = Some(h);
        }
        self.record_trace();
        if !self.config.faults.is_empty() {
            self.failure = self
                .failure
                .take()
                .map(|f| f.with_injected(&self.config.faults));
        }
        let poses_ok = final_poses
            .iter()
            .all(|p| p.within_tolerance != Some(false));
        let verdict = if self.failure.is_some() {
            Verdict::ExecutionFailed
        } else if goals.iter().all(|g| g.verified) && places.iter().all(|p| p.verified) && poses_ok
        {
            Verdict::AllVerified
        } else {
            Verdict::GoalsUnmet
        };
        let mut report = Report {
            verdict,
            failure: self.failure.clone(),
            goals,
            places,
            joints,
            welds: self.welds.clone(),
            hold,
            final_poses,
            steps: self.records.clone(),
            events: self.events.clone(),
            faults: self.config.faults.clone(),
            sim_time_s: self.time,
            physics_steps: self.steps,
            dt: self.config.dt,
            sketch: self.sketch(),
            script_error: None,
            script_line: None,
            trace: self.trace.clone(),
        };
        report.round_for_output();
        report
    }
}
