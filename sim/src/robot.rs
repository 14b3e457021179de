//! `stdlib::Robot` for the cell: each call is checked against the command rules (the recording
//! robot's, the same as `exec --dry-run`), then queued in its robot's track; at `end_step` all
//! tracks of the step run together on one clock. Outside a step a call runs at once. The first
//! failure stops the run (every later call fails with the same reason). Step ends snapshot
//! where every tube is; a panic of the physics engine is an internal-error failure. It does not
//! expand commands into motions (`commands`) or run them (`tracks`).

use crate::cause::Cause;
use crate::cell::Cell;
use crate::moves::{Cmd, Track};
use crate::report::{CommandRecord, CommandResult, Failure, StepRecord, TubeState, TubeStatus};
use crate::trace::EventKind;
use nalgebra::Vector3;
use stdlib::{Handle, Robot, RobotError, RobotResult};

impl Cell {
    pub(crate) fn record_mut(&mut self) -> &mut StepRecord {
        let step = self.step;
        if self
            .records
            .last()
            .is_none_or(|r| r.step != step || !r.tubes.is_empty())
        {
            self.records.push(StepRecord {
                step,
                commands: Vec::new(),
                tubes: Vec::new(),
            });
        }
        let n = self.records.len() - 1;
        &mut self.records[n]
    }

    /// A command that fails before it runs (a broken rule): recorded and the run stops.
    fn refuse(&mut self, call: String, reason: String) -> RobotResult {
        let time = self.time;
        let cause = Cause::Refused { rule: reason };
        self.record_mut().commands.push(CommandRecord {
            call: call.clone(),
            start: time,
            end: time,
            result: CommandResult::Failed {
                cause: cause.clone(),
            },
        });
        let robot = self.track.map(|h| self.spec.name(h).to_string());
        let failure = Failure::new(self.step, call, time, cause, robot);
        let msg = failure.to_string();
        self.failure = Some(failure);
        self.event(EventKind::Failure, format!("failure: {msg}"));
        self.snapshot();
        Err(RobotError::new(msg))
    }

    /// Check a command against the rules, then queue it in its robot's track of the open step
    /// (tracks run together at `end_step`), or run it now outside a step.
    fn submit(
        &mut self,
        call: String,
        rule: impl FnOnce(&mut stdlib::RecordingRobot) -> RobotResult,
        cmd: Cmd,
        robot: Option<Handle>,
    ) -> RobotResult {
        if let Some(fail) = &self.failure {
            return Err(RobotError::new(format!("the run already failed: {fail}")));
        }
        if let Err(e) = rule(&mut self.rules) {
            return self.refuse(call, e.message);
        }
        let key = self.track.or(robot);
        if self.step.is_some() {
            match self.pending.iter_mut().find(|t| t.robot == key) {
                Some(t) => t.cmds.push_back((call, cmd)),
                None => {
                    let mut t = Track::new(key);
                    t.cmds.push_back((call, cmd));
                    self.pending.push(t);
                }
            }
            return Ok(());
        }
        let mut t = Track::new(key);
        t.cmds.push_back((call, cmd));
        self.run_guarded(vec![t])
    }

    /// Run tracks; a panic of the physics engine becomes an internal-error failure of the step
    /// and nothing more is simulated.
    fn run_guarded(&mut self, tracks: Vec<Track>) -> RobotResult {
        if tracks.is_empty() {
            return Ok(());
        }
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            self.run_step_tracks(tracks)
        }));
        match r {
            Ok(r) => r,
            Err(payload) => {
                self.poisoned = true;
                let cause = Cause::EnginePanic {
                    message: stdlib::runtime::panic_text(&*payload).to_string(),
                };
                let failure = Failure::new(self.step, self.command.clone(), self.time, cause, None);
                let msg = failure.to_string();
                self.failure = Some(failure);
                Err(RobotError::new(msg))
            }
        }
    }

    fn n(&self, h: Handle) -> String {
        self.spec.name(h).to_string()
    }

    /// What each tube is doing now and where it is.
    pub fn tube_states(&self) -> Vec<TubeState> {
        (0..self.tubes.len())
            .map(|i| {
                let name = self.tubes[i].geom.name.clone();
                let Some(p) = self.tube_pose(i) else {
                    return TubeState {
                        name,
                        state: TubeStatus::Missing,
                        centre: [0.0; 3],
                        yaw_deg: 0.0,
                        tilt_deg: 0.0,
                    };
                };
                let c = p.translation.vector;
                let axis = p.rotation * Vector3::x();
                let held = self.arms.iter().find(|a| {
                    a.grasp
                        .as_ref()
                        .is_some_and(|g| g.tube == i && g.joint.is_some())
                });
                let state = if let Some(a) = held {
                    TubeStatus::Held {
                        arm: a.geom.name.clone(),
                    }
                } else if let Some(cl) = self.clamps.iter().find(|cl| {
                    let d = (c.x - cl.geom.actual_at[0]).hypot(c.y - cl.geom.actual_at[1]);
                    d < 5.0
                }) {
                    let fastener = cl.geom.name.clone();
                    if cl.closed {
                        TubeStatus::Clamped { fastener }
                    } else {
                        TubeStatus::InOpen { fastener }
                    }
                } else if let Some(k) = self.tray_of(i) {
                    // On a slot as the observation sees it (the container's shift and yaw
                    // counted), so a tube put back along its axis is still in its tray.
                    TubeStatus::InContainer {
                        container: self.layout.containers[k].name.clone(),
                    }
                } else {
                    TubeStatus::Loose
                };
                TubeState {
                    name,
                    state,
                    centre: [c.x, c.y, c.z],
                    yaw_deg: axis.y.atan2(axis.x).to_degrees(),
                    tilt_deg: axis.z.abs().asin().to_degrees(),
                }
            })
            .collect()
    }

    pub(crate) fn snapshot(&mut self) {
        let states = self.tube_states();
        self.record_mut().tubes = states;
        self.record_trace();
    }
}

impl Robot for Cell {
    fn pick_and_place(
        &mut self,
        robot: Handle,
        from: Handle,
        to: Handle,
        object: Handle,
    ) -> RobotResult {
        let call = format!(
            "pick_and_place({}, {}, {}, {})",
            self.n(robot),
            self.n(from),
            self.n(to),
            self.n(object)
        );
        let cmd = Cmd::Pick {
            robot,
            from,
            to,
            object,
        };
        self.submit(
            call,
            |r| r.pick_and_place(robot, from, to, object),
            cmd,
            Some(robot),
        )
    }

    fn offset_x(&mut self, object: Handle, mm: f64) -> RobotResult {
        let call = format!("offset_x({}, {mm})", self.n(object));
        let cmd = Cmd::Offset {
            object,
            dx: mm,
            dy: 0.0,
            robot: None,
        };
        self.submit(call, |r| r.offset_x(object, mm), cmd, None)
    }

    fn offset_y(&mut self, object: Handle, mm: f64) -> RobotResult {
        let call = format!("offset_y({}, {mm})", self.n(object));
        let cmd = Cmd::Offset {
            object,
            dx: 0.0,
            dy: mm,
            robot: None,
        };
        self.submit(call, |r| r.offset_y(object, mm), cmd, None)
    }

    fn open(&mut self, robot: Handle, fastener: Handle) -> RobotResult {
        let call = format!("open({}, {})", self.n(robot), self.n(fastener));
        let cmd = Cmd::Clamp {
            robot,
            fastener,
            close: false,
        };
        self.submit(call, |r| r.open(robot, fastener), cmd, Some(robot))
    }

    fn close(&mut self, robot: Handle, fastener: Handle) -> RobotResult {
        let call = format!("close({}, {})", self.n(robot), self.n(fastener));
        let cmd = Cmd::Clamp {
            robot,
            fastener,
            close: true,
        };
        self.submit(call, |r| r.close(robot, fastener), cmd, Some(robot))
    }

    fn weld(&mut self, robot: Handle, a: Handle, b: Handle) -> RobotResult {
        let call = format!("weld({}, {}, {})", self.n(robot), self.n(a), self.n(b));
        let cmd = Cmd::Weld { robot, a, b };
        self.submit(call, |r| r.weld(robot, a, b), cmd, Some(robot))
    }

    fn begin_step(&mut self, step: usize) -> RobotResult {
        self.step = Some(self.step_base + step);
        self.track = None;
        self.pending.clear();
        let _ = self.rules.begin_step(step);
        Ok(())
    }

    fn begin_track(&mut self, step: usize, robot: Handle) -> RobotResult {
        self.track = Some(robot);
        if let Err(e) = self.rules.begin_track(step, robot) {
            let call = format!("track({})", self.n(robot));
            return self.refuse(call, e.message);
        }
        Ok(())
    }

    fn end_step(&mut self, step: usize) -> RobotResult {
        let tracks = std::mem::take(&mut self.pending);
        if self.failure.is_none() {
            self.step = Some(self.step_base + step);
            let _ = self.run_guarded(tracks);
        }
        if self.failure.is_none() {
            self.snapshot();
        }
        let _ = self.rules.end_step(step);
        self.step = None;
        self.track = None;
        match &self.failure {
            Some(f) => Err(RobotError::new(f.to_string())),
            None => Ok(()),
        }
    }

    fn log(&mut self, message: &str) {
        self.event(EventKind::Log, format!("log: {message}"));
    }
}
