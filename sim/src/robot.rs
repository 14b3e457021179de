//! `stdlib::Robot` for the cell: each call runs its motions to completion in simulated time,
//! is recorded under the current plan step, and the first failure stops the run (every later
//! call fails with the same reason). Step ends snapshot where every tube is.

use crate::cell::Cell;
use crate::report::{CommandRecord, Failure, StepRecord, TubeState};
use nalgebra::Vector3;
use stdlib::{Handle, Robot, RobotError, RobotResult};

impl Cell {
    fn record_mut(&mut self) -> &mut StepRecord {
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

    fn command(
        &mut self,
        call: String,
        f: impl FnOnce(&mut Cell) -> Result<(), String>,
    ) -> RobotResult {
        if let Some(fail) = &self.failure {
            return Err(RobotError::new(format!("the run already failed: {fail}")));
        }
        self.command = call.clone();
        let start = self.time;
        let outcome = f(self);
        let end = self.time;
        let text = match &outcome {
            Ok(()) => "ok".to_string(),
            Err(e) => e.clone(),
        };
        self.record_mut().commands.push(CommandRecord {
            call: call.clone(),
            start,
            end,
            outcome: text,
        });
        match outcome {
            Ok(()) => Ok(()),
            Err(reason) => {
                let failure = Failure {
                    step: self.step,
                    command: call,
                    time: self.time,
                    reason,
                };
                let msg = failure.to_string();
                self.failure = Some(failure);
                self.snapshot();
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
                        status: "missing".into(),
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
                let status = if let Some(a) = held {
                    format!("held by {}", a.geom.name)
                } else if let Some(cl) = self.clamps.iter().find(|cl| {
                    let d = (c.x - cl.geom.actual_at[0]).hypot(c.y - cl.geom.actual_at[1]);
                    d < 5.0
                }) {
                    if cl.closed {
                        format!("clamped in {}", cl.geom.name)
                    } else {
                        format!("in {} (open)", cl.geom.name)
                    }
                } else if let Some(tray) = self.layout.containers.iter().find(|t| {
                    (c.y - t.at[1]).abs() < t.pitch * (t.slots.len() as f64) / 2.0 + 5.0
                        && (c.x - t.at[0]).abs() < 10.0
                }) {
                    format!("in {}", tray.name)
                } else {
                    "loose".into()
                };
                TubeState {
                    name,
                    status,
                    centre: [c.x, c.y, c.z],
                    yaw_deg: axis.y.atan2(axis.x).to_degrees(),
                    tilt_deg: axis.z.abs().asin().to_degrees(),
                }
            })
            .collect()
    }

    fn snapshot(&mut self) {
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
        self.command(call, |c| c.do_pick_and_place(robot, from, to, object))
    }

    fn offset_x(&mut self, object: Handle, mm: f64) -> RobotResult {
        let call = format!("offset_x({}, {mm})", self.n(object));
        self.command(call, |c| c.do_offset(object, mm, 0.0))
    }

    fn offset_y(&mut self, object: Handle, mm: f64) -> RobotResult {
        let call = format!("offset_y({}, {mm})", self.n(object));
        self.command(call, |c| c.do_offset(object, 0.0, mm))
    }

    fn open(&mut self, robot: Handle, fastener: Handle) -> RobotResult {
        let call = format!("open({}, {})", self.n(robot), self.n(fastener));
        self.command(call, |c| c.do_clamp(robot, fastener, false))
    }

    fn close(&mut self, robot: Handle, fastener: Handle) -> RobotResult {
        let call = format!("close({}, {})", self.n(robot), self.n(fastener));
        self.command(call, |c| c.do_clamp(robot, fastener, true))
    }

    fn weld(&mut self, robot: Handle, a: Handle, b: Handle) -> RobotResult {
        let call = format!("weld({}, {}, {})", self.n(robot), self.n(a), self.n(b));
        self.command(call, |c| c.do_weld(robot, a, b))
    }

    fn begin_step(&mut self, step: usize) -> RobotResult {
        self.step = Some(step);
        Ok(())
    }

    fn end_step(&mut self, step: usize) -> RobotResult {
        if self.failure.is_none() {
            self.step = Some(step);
            self.snapshot();
        }
        self.step = None;
        match &self.failure {
            Some(f) => Err(RobotError::new(f.to_string())),
            None => Ok(()),
        }
    }

    fn log(&mut self, message: &str) {
        self.event(format!("log: {message}"));
    }
}
