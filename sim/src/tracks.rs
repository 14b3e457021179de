//! Concurrent execution: each robot's track of a plan step (`moves::Track`) is a queue of
//! commands, each command a list of motions (tool moves, finger and jaw travel, waits) and
//! instant actions (grasp, release, weld, checks). All tracks advance together, one physics tick
//! at a time, on one clock; the first failure in any track stops the step and is recorded as
//! the step's `Failure`. It does not know what a command means: `commands` expands each into
//! motions when it starts.

use crate::cause::{Cause, Place};
use crate::cell::Cell;
use crate::kinematics;
use crate::moves::{
    APPROACH, Active, Goal, Micro, TRAVEL_Z, TURN, Track, Waypoint, nearest_half_turn,
};
use crate::report::{CommandRecord, CommandResult, Failure};
use crate::trace::EventKind;
use nalgebra::Point3;
use stdlib::{RobotError, RobotResult};

fn smooth(s: f64) -> f64 {
    s * s * (3.0 - 2.0 * s)
}

impl Cell {
    /// Run micros on their own (outside a plan step, or in the final checks).
    pub(crate) fn run_micros(&mut self, micros: Vec<Micro>) -> Result<(), Cause> {
        let mut tracks = vec![Track::of_micros(micros)];
        self.run_tracks(&mut tracks).map_err(|(_, e)| e)
    }

    /// Move the tool in a straight line to `wp`, re-solving IK every tick.
    pub fn move_tool(
        &mut self,
        arm: usize,
        wp: Waypoint,
        speed: f64,
        place: &Place,
    ) -> Result<(), Cause> {
        self.run_micros(vec![Micro::tool(arm, wp, speed, place)])
    }

    /// Open or close the fingers to `gap` (inner face from the tool's centre plane).
    pub fn move_fingers(&mut self, arm: usize, gap: f64) -> Result<(), Cause> {
        self.run_micros(vec![Micro::Fingers { arm, gap }])
    }

    /// Move a clamp's jaws to `gap` from its axis.
    pub fn move_jaws(&mut self, clamp: usize, gap: f64) -> Result<(), Cause> {
        self.run_micros(vec![Micro::Jaws { clamp, gap }])
    }

    /// Let the cell run for `seconds` of simulated time with nothing commanded.
    pub fn wait(&mut self, seconds: f64) -> Result<(), Cause> {
        self.run_micros(vec![Micro::Wait { seconds }])
    }

    /// Advance every track together until all are done; the first failure stops them all and
    /// is returned with the index of the track it is blamed on.
    pub(crate) fn run_tracks(&mut self, tracks: &mut [Track]) -> Result<(), (usize, Cause)> {
        loop {
            let mut any = false;
            for (k, t) in tracks.iter_mut().enumerate() {
                self.prepare(t).map_err(|e| (k, e))?;
                if !t.done() {
                    any = true;
                }
            }
            if !any {
                return Ok(());
            }
            for (k, t) in tracks.iter_mut().enumerate() {
                self.advance(t).map_err(|e| (k, e))?;
            }
            if let Err(e) = self.tick() {
                let blamed = self
                    .blame
                    .take()
                    .and_then(|arm| {
                        let h = self.arms.get(arm).map(|a| a.geom.handle);
                        tracks
                            .iter()
                            .position(|t| t.robot.is_some() && t.robot == h)
                    })
                    .or_else(|| tracks.iter().position(|t| !t.done()))
                    .unwrap_or(0);
                return Err((blamed, e));
            }
            for t in tracks.iter_mut() {
                if let Some((_, i, n)) = &t.active
                    && i >= n
                {
                    t.active = None;
                }
            }
        }
    }

    /// Start the track's next motion: run instant micros, expand the next command when its
    /// micros are used up. Ends with a motion active or the track done.
    fn prepare(&mut self, t: &mut Track) -> Result<(), Cause> {
        while t.active.is_none() {
            let Some(m) = t.micros.pop_front() else {
                if let Some((call, rec)) = t.running.take() {
                    self.finish_record(rec, CommandResult::Ok);
                    let _ = call;
                }
                let Some((call, cmd)) = t.cmds.pop_front() else {
                    return Ok(());
                };
                self.command = call.clone();
                let rec = self.start_record(&call);
                t.running = Some((call, rec));
                t.micros = self.expand(&cmd, t.robot)?.into();
                continue;
            };
            if let Some((call, _)) = &t.running {
                self.command = call.clone();
            }
            let dt = self.config.dt;
            let steps = |secs: f64| (secs / dt).ceil().max(1.0) as u64;
            match m {
                Micro::Tool {
                    arm,
                    goal,
                    speed,
                    place,
                } => {
                    let start = self.tool_pose(arm).translation.vector;
                    let wp = match goal {
                        Goal::To(wp) => wp,
                        Goal::Up => Waypoint {
                            at: Point3::new(start.x, start.y, TRAVEL_Z.max(start.z + APPROACH)),
                            yaw: self.arms[arm].yaw,
                        },
                    };
                    let yaw0 = self.arms[arm].yaw;
                    let yaw1 = nearest_half_turn(wp.yaw, yaw0);
                    let dist = (wp.at.coords - start).norm();
                    let dur = (dist / speed).max((yaw1 - yaw0).abs() / TURN).max(0.05);
                    let n = steps(dur);
                    t.active = Some((
                        Active::Tool {
                            arm,
                            start,
                            end: wp.at.coords,
                            yaw0,
                            yaw1,
                            place,
                            slip_at: n * 2 / 5,
                        },
                        0,
                        n,
                    ));
                }
                Micro::Fingers { arm, gap } => {
                    let g0 = self.arms[arm].finger_gap;
                    let n = steps((gap - g0).abs() / 80.0);
                    t.active = Some((Active::Fingers { arm, g0, g1: gap }, 0, n));
                }
                Micro::Jaws { clamp, gap } => {
                    let g0 = self.clamps[clamp].gap;
                    let n = steps((gap - g0).abs() / 60.0);
                    t.active = Some((Active::Jaws { clamp, g0, g1: gap }, 0, n));
                }
                Micro::Wait { seconds } => {
                    t.active = Some((Active::Wait, 0, (seconds / dt).ceil() as u64));
                    if seconds <= 0.0 {
                        t.active = None;
                    }
                }
                Micro::Target { arm, tube } => self.arms[arm].target_tube = tube,
                Micro::Attach { arm, tube, place } => self.attach(arm, tube, &place)?,
                Micro::Release { arm } => self.let_go(arm),
                Micro::CheckSeated { tube, place, name } => {
                    self.check_seated(tube, place, &name)?
                }
                Micro::ClampState { clamp, closed } => self.clamps[clamp].closed = closed,
                Micro::Weld { arm, a, b } => self.weld_now(arm, a, b)?,
            }
        }
        Ok(())
    }

    /// Pose the track's active motion for the coming tick.
    fn advance(&mut self, t: &mut Track) -> Result<(), Cause> {
        let Some((active, i, n)) = &mut t.active else {
            return Ok(());
        };
        *i += 1;
        let s = *i as f64 / *n as f64;
        match active {
            Active::Tool {
                arm,
                start,
                end,
                yaw0,
                yaw1,
                place,
                slip_at,
            } => {
                let s = smooth(s);
                let p = *start + (*end - *start) * s;
                let yaw = *yaw0 + (*yaw1 - *yaw0) * s;
                let r = kinematics::tool_down(yaw);
                let q = self.solve(*arm, Point3::from(p), &r, place)?;
                let a = &mut self.arms[*arm];
                a.joints = q;
                a.yaw = yaw;
                if *i == *slip_at {
                    let arm = *arm;
                    self.maybe_slip(arm);
                }
            }
            Active::Fingers { arm, g0, g1 } => {
                self.arms[*arm].finger_gap = *g0 + (*g1 - *g0) * s;
            }
            Active::Jaws { clamp, g0, g1 } => {
                self.clamps[*clamp].gap = *g0 + (*g1 - *g0) * s;
            }
            Active::Wait => {}
        }
        Ok(())
    }

    pub(crate) fn start_record(&mut self, call: &str) -> usize {
        let time = self.time;
        let rec = self.record_mut();
        rec.commands.push(CommandRecord {
            call: call.to_string(),
            start: time,
            end: time,
            result: CommandResult::Running,
        });
        rec.commands.len() - 1
    }

    pub(crate) fn finish_record(&mut self, index: usize, result: CommandResult) {
        let time = self.time;
        if let Some(c) = self.record_mut().commands.get_mut(index) {
            c.end = time;
            c.result = result;
        }
    }

    /// Run the queued tracks of a step; on failure record it against the blamed command.
    pub(crate) fn run_step_tracks(&mut self, mut tracks: Vec<Track>) -> RobotResult {
        match self.run_tracks(&mut tracks) {
            Ok(()) => {
                for t in &mut tracks {
                    if let Some((_, rec)) = t.running.take() {
                        self.finish_record(rec, CommandResult::Ok);
                    }
                }
                Ok(())
            }
            Err((k, cause)) => {
                let mut blamed = String::new();
                for (i, t) in tracks.iter_mut().enumerate() {
                    let result = if i == k {
                        CommandResult::Failed {
                            cause: cause.clone(),
                        }
                    } else {
                        CommandResult::Stopped
                    };
                    if let Some((call, rec)) = t.running.take() {
                        self.finish_record(rec, result);
                        if i == k {
                            blamed = call;
                        }
                    }
                }
                let robot = tracks
                    .get(k)
                    .and_then(|t| t.robot)
                    .map(|h| self.spec.name(h).to_string());
                let failure = Failure::new(self.step, blamed, self.time, cause, robot);
                let msg = failure.to_string();
                self.failure = Some(failure);
                self.event(EventKind::Failure, format!("failure: {msg}"));
                self.snapshot();
                Err(RobotError::new(msg))
            }
        }
    }
}
