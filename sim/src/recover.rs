//! After a failed step, the controller's recovery before another program runs on the same
//! cell: every arm lets go of a tube its grip lost, puts a tube it still holds back where it
//! picked it from (when the way there is clear of the reach and joint limits), opens its
//! fingers and raises its tool to travel height; all of it simulated and watched like any
//! command. Then the command rules are re-synchronised with what the cell shows (`observe`).
//! It does not plan: which commands follow is the caller's business.

use crate::cause::Place;
use crate::cell::{Cell, FINGER_OPEN_GAP, Grasp};
use crate::moves::{APPROACH, FAST, Goal, Micro, RELEASE_DROP, SLOW, TRAVEL_Z, Waypoint};
use crate::observe::Seen;
use crate::physics::{from_pose, to_pose};
use crate::report::{CommandResult, Failure, RecoveryError};
use crate::trace::EventKind;
use nalgebra::Vector3;
use rapier3d::prelude::*;

impl Cell {
    /// Clear the failure and bring every arm clear, so another program can run from the cell
    /// as it physically stands. Returns what was done, one line per arm; `Err` when the cell
    /// cannot go on (the physics engine panicked, or a recovery motion failed: that failure is
    /// then the run's, and the error's).
    pub fn recover(&mut self) -> Result<Vec<String>, RecoveryError> {
        if self.poisoned {
            return Err(RecoveryError::EnginePanicked);
        }
        let Some(failed) = self.failure.take() else {
            return Ok(Vec::new());
        };
        self.pending.clear();
        self.step = None;
        self.track = None;
        self.blame = None;
        // Every arm's grip first (a lost grasp would trip the watchdog in another arm's move).
        for arm in 0..self.arms.len() {
            let lost = self.arms[arm]
                .grasp
                .as_ref()
                .is_some_and(|g| g.joint.is_none());
            if lost {
                self.let_go(arm);
            }
            self.regrip(arm);
        }
        let mut done = Vec::new();
        for arm in 0..self.arms.len() {
            let name = self.arms[arm].geom.name.clone();
            self.command = format!("recovery({name})");
            let held = self.arms[arm].grasp.as_ref().map(|g| g.tube);
            let (what, micros) = match held {
                Some(ti) => self.put_back(arm, ti),
                None => {
                    let r = self.arms[arm]
                        .target_tube
                        .map_or(self.clamp_size(), |t| self.tubes[t].geom.radius);
                    let open = Micro::Fingers {
                        arm,
                        gap: self.arms[arm].finger_gap.max(r + FINGER_OPEN_GAP),
                    };
                    let mut micros = vec![open];
                    micros.extend(Micro::retreat(arm));
                    ("opens its fingers and lifts clear".to_string(), micros)
                }
            };
            let call = format!("recovery({name}): {what}");
            self.event(EventKind::Note, call.clone());
            let rec = self.start_record(&call);
            match self.run_micros(micros) {
                Ok(()) => {
                    self.finish_record(rec, CommandResult::Ok);
                    done.push(format!("`{name}` {what}"));
                }
                Err(cause) => {
                    self.finish_record(
                        rec,
                        CommandResult::Failed {
                            cause: cause.clone(),
                        },
                    );
                    let f =
                        Failure::new(None, call, self.time, cause, Some(name)).recovering(failed);
                    self.failure = Some(f.clone());
                    self.snapshot();
                    return Err(RecoveryError::Failed {
                        failure: Box::new(f),
                    });
                }
            }
        }
        self.resync();
        self.snapshot();
        Ok(done)
    }

    /// A tube still held but pushed along in the fingers (the failure may be just that) is
    /// gripped again where it lies now: the fingers are still closed on it.
    fn regrip(&mut self, arm: usize) {
        let Some(g) = self.arms[arm].grasp.clone() else {
            return;
        };
        let (Some(j), Some(body)) = (g.joint, self.tube_body(g.tube)) else {
            return;
        };
        let tool = self.tool_pose(arm);
        let rel = tool.inverse() * from_pose(self.phys.world.bodies[body].position());
        self.phys.world.remove_impulse_joint(j);
        let joint = FixedJointBuilder::new()
            .local_frame1(to_pose(&rel))
            .local_frame2(Pose::IDENTITY);
        let tool_body = self.arms[arm].links[4];
        let j = self.phys.world.insert_impulse_joint(tool_body, body, joint);
        self.arms[arm].grasp = Some(Grasp {
            tube: g.tube,
            joint: Some(j),
            rel,
        });
    }

    /// A note on the run's clock (the trace's `note` events), e.g. where a repaired plan starts.
    pub fn note(&mut self, what: &str) {
        self.event(EventKind::Note, what.to_string());
    }

    fn clamp_size(&self) -> f64 {
        self.clamps.first().map_or(12.5, |c| c.size)
    }

    /// Put tube `ti`, held by `arm`, back on the container it was picked from; if the way is
    /// not clear (or it came from a fastener), lift it clear and keep holding it.
    fn put_back(&mut self, arm: usize, ti: usize) -> (String, Vec<Micro>) {
        let name = self.tubes[ti].geom.name.clone();
        let up = Micro::Tool {
            arm,
            goal: Goal::Up,
            speed: SLOW,
            place: Place::Retreat,
        };
        let keep = (
            format!("lifts `{name}` clear and keeps holding it"),
            vec![up.clone()],
        );
        let Some((from, src)) = self.origins.get(&arm).copied() else {
            return keep;
        };
        if self.layout.container(from).is_none() {
            return keep;
        }
        let place = self.place_name(from);
        let p = self.tool_pose(arm).translation.vector;
        let lifted = Waypoint {
            at: nalgebra::Point3::new(p.x, p.y, TRAVEL_Z.max(p.z + APPROACH)),
            yaw: self.arms[arm].yaw,
        };
        let path = [
            (lifted, &place),
            (Cell::travel(&src), &place),
            (Cell::above(&src, 20.0), &place),
            (Cell::above(&src, RELEASE_DROP), &place),
        ];
        if self.check_path(arm, &path).is_err() {
            return keep;
        }
        let mut m = vec![
            up,
            Micro::tool(arm, Cell::travel(&src), FAST, &place),
            Micro::tool(arm, Cell::above(&src, 20.0), SLOW, &place),
            Micro::tool(arm, Cell::above(&src, RELEASE_DROP), SLOW / 3.0, &place),
        ];
        m.extend(self.release_micros(arm, ti));
        m.push(Micro::Wait { seconds: 0.1 });
        m.extend(Micro::retreat(arm));
        (format!("puts `{name}` back in {place}"), m)
    }

    /// The command rules take the cell as observed: where each tube lies (nowhere, for one
    /// loose, held or missing), which clamps are open, what is welded. A tube seen in a
    /// container is picked where it lies.
    fn resync(&mut self) {
        let obs = self.observe();
        let mut location = Vec::new();
        self.seen.clear();
        for (i, t) in obs.tubes.iter().enumerate() {
            let h = self.tubes[i].geom.handle;
            let at = match &t.seen {
                Seen::Container(c) | Seen::Fastener(c) => self.spec.handle(c),
                Seen::DisplacedFastener(_) | Seen::Gripper(_) | Seen::Loose | Seen::Missing => None,
            };
            if let (Seen::Container(_), Some(c), Some(p)) = (&t.seen, at, self.tube_pose(i)) {
                let x = p.rotation * Vector3::x();
                let pose = crate::layout::PlanPose {
                    centre: p.translation.vector.into(),
                    yaw: x.y.atan2(x.x),
                };
                self.seen.insert(i, (c, pose));
            }
            location.push((h, at));
        }
        let open: Vec<(stdlib::Handle, bool)> = self
            .clamps
            .iter()
            .map(|c| (c.geom.handle, !c.closed))
            .collect();
        let welds: Vec<(stdlib::Handle, stdlib::Handle)> = obs
            .welds
            .iter()
            .filter_map(|w| Some((self.spec.handle(&w.a)?, self.spec.handle(&w.b)?)))
            .collect();
        self.rules.resync(&location, &open, &welds);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::SimConfig;

    #[test]
    fn a_cell_whose_engine_panicked_does_not_recover() {
        let ex = crate::demo::corner();
        let mut cell = Cell::new(&ex.spec, SimConfig::default()).expect("cell");
        cell.poisoned = true;
        let err = cell.recover().expect_err("nothing more can be simulated");
        assert_eq!(err, RecoveryError::EnginePanicked);
        assert_eq!(err.failure(), None);
        assert_eq!(
            err.to_string(),
            "the physics engine panicked: nothing more can be simulated"
        );
    }
}
