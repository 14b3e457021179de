//! The recording robot: logs every call and checks it against a symbolic model of the cell
//! (where each tube lies, which fasteners are open, what is welded, who reaches what), so a
//! wrong program fails without physics. It knows the `std::welding` roles (`Kind`) and the
//! `in`/`reach` facts; objects no `in` fact places are untracked until first placed.

use crate::call::RobotCall;
use crate::robot::{Robot, RobotError, RobotResult};
use crate::scene::{Handle, Kind, SceneSpec};
use crate::welding;

/// One entry of the trace: a robot call or a log message, with the step and track it was in.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// 0-based plan step, if one was open.
    pub step: Option<usize>,
    /// The robot whose track it was in, if a track was open.
    pub track: Option<Handle>,
    /// The call or message.
    pub what: Recorded,
}

/// What a trace entry records.
#[derive(Clone, Debug, PartialEq)]
pub enum Recorded {
    /// A robot call.
    Call(RobotCall),
    /// A log message from the script.
    Log(String),
}

/// A symbolic welding cell that records and checks every call.
#[derive(Clone, Debug)]
pub struct RecordingRobot {
    scene: SceneSpec,
    trace: Vec<Entry>,
    step: Option<usize>,
    track: Option<Handle>,
    /// Where each object is (`None`: untracked or nowhere known).
    location: Vec<Option<Handle>>,
    /// Fastener clamps: `true` when open. Fasteners start closed.
    open: Vec<bool>,
    welds: Vec<(Handle, Handle)>,
    /// `reach` facts, if the scene gives any (otherwise reach is not checked).
    reach: Option<Vec<(Handle, Handle)>>,
}

impl RecordingRobot {
    /// A cell in the scene's initial state: tubes where its `in` facts put them, fasteners closed.
    pub fn new(scene: &SceneSpec) -> RecordingRobot {
        let n = scene.objects.len();
        let mut location = vec![None; n];
        let mut reach = Vec::new();
        for f in &scene.init {
            match (f.pred.as_str(), f.args.as_slice()) {
                (welding::IN, [t, p]) if t.idx() < n => location[t.idx()] = Some(*p),
                (welding::REACH, [r, p]) => reach.push((*r, *p)),
                _ => {}
            }
        }
        RecordingRobot {
            scene: scene.clone(),
            trace: Vec::new(),
            step: None,
            track: None,
            location,
            open: vec![false; n],
            welds: Vec::new(),
            reach: if reach.is_empty() { None } else { Some(reach) },
        }
    }

    /// Take the cell as observed (after a failure, before a repaired program runs): where each
    /// listed object lies (`None`: nowhere a command can take it from), which fasteners are
    /// open, and the welds that exist.
    pub fn resync(
        &mut self,
        location: &[(Handle, Option<Handle>)],
        open: &[(Handle, bool)],
        welds: &[(Handle, Handle)],
    ) {
        for &(h, at) in location {
            if let Some(l) = self.location.get_mut(h.idx()) {
                *l = at;
            }
        }
        for &(f, o) in open {
            if let Some(x) = self.open.get_mut(f.idx()) {
                *x = o;
            }
        }
        self.welds = welds.to_vec();
        self.step = None;
        self.track = None;
    }

    /// Every call and log message so far, in order.
    pub fn trace(&self) -> &[Entry] {
        &self.trace
    }

    /// The welds made, in order.
    pub fn welds(&self) -> &[(Handle, Handle)] {
        &self.welds
    }

    /// Where `object` is now, if known.
    pub fn location(&self, object: Handle) -> Option<Handle> {
        self.location.get(object.idx()).copied().flatten()
    }

    /// The generic-level commands of each step, in order: one group per `begin_step`.
    pub fn step_groups(&self) -> Vec<(usize, Vec<&RobotCall>)> {
        let mut groups: Vec<(usize, Vec<&RobotCall>)> = Vec::new();
        for e in &self.trace {
            match &e.what {
                Recorded::Call(RobotCall::BeginStep(s)) => groups.push((*s, Vec::new())),
                Recorded::Call(c) => {
                    if let (true, Some(g), Some(_)) = (c.is_command(), groups.last_mut(), e.step) {
                        g.1.push(c);
                    }
                }
                Recorded::Log(_) => {}
            }
        }
        groups
    }

    /// The trace as text, one line per call: `step 1 [arm] pick_and_place(arm, tray, f1, t1)`.
    pub fn render(&self) -> String {
        let mut out = String::new();
        for e in &self.trace {
            let step = e
                .step
                .map_or_else(|| "-".to_string(), |s| (s + 1).to_string());
            let track = e
                .track
                .map(|t| format!(" [{}]", self.scene.name(t)))
                .unwrap_or_default();
            let what = match &e.what {
                Recorded::Call(c) => c.show(&self.scene),
                Recorded::Log(m) => format!("log: {m}"),
            };
            out.push_str(&format!("step {step}{track} {what}\n"));
        }
        out
    }

    /// After a run: every joint goal (`corner90`, `tee`, `butt`) welded, every `in` goal holds.
    pub fn check_goals(&self) -> RobotResult {
        let mut missing = Vec::new();
        for g in &self.scene.goals {
            let ok = match (g.pred.as_str(), g.args.as_slice()) {
                (pred, [a, b]) if welding::is_joint(pred) => self.welded(*a, *b),
                (welding::IN, [t, p]) => self.location(*t) == Some(*p),
                _ => true,
            };
            if !ok {
                let args: Vec<&str> = g.args.iter().map(|h| self.scene.name(*h)).collect();
                missing.push(format!("{}({})", g.pred, args.join(", ")));
            }
        }
        if missing.is_empty() {
            Ok(())
        } else {
            Err(RobotError::new(format!(
                "goals not reached: {}",
                missing.join(", ")
            )))
        }
    }

    fn welded(&self, a: Handle, b: Handle) -> bool {
        self.welds
            .iter()
            .any(|&(x, y)| (x, y) == (a, b) || (x, y) == (b, a))
    }

    fn name(&self, h: Handle) -> &str {
        self.scene.name(h)
    }

    fn kind(&self, h: Handle) -> Kind {
        self.scene.object(h).map_or(Kind::Other, |o| o.kind)
    }

    fn record(&mut self, call: RobotCall) {
        self.trace.push(Entry {
            step: self.step,
            track: self.track,
            what: Recorded::Call(call),
        });
    }

    fn err(&self, msg: String) -> RobotResult {
        Err(RobotError::new(msg))
    }

    /// `h` must not be of a kind other than `want` (objects of kind `Other` are accepted).
    fn expect_kind(&self, h: Handle, want: &[Kind], role: &str) -> RobotResult {
        let k = self.kind(h);
        if k == Kind::Other || want.contains(&k) {
            Ok(())
        } else {
            self.err(format!(
                "`{}` is a {}, not a {role}",
                self.name(h),
                k.as_str()
            ))
        }
    }

    fn robot_ok(&self, robot: Handle) -> RobotResult {
        self.expect_kind(robot, &[Kind::Robot], "robot")?;
        if let Some(t) = self.track
            && t != robot
        {
            return self.err(format!(
                "`{}` is commanded in `{}`'s track",
                self.name(robot),
                self.name(t)
            ));
        }
        Ok(())
    }

    fn reaches(&self, robot: Handle, place: Handle) -> RobotResult {
        match &self.reach {
            Some(r) if !r.contains(&(robot, place)) => self.err(format!(
                "`{}` cannot reach `{}`",
                self.name(robot),
                self.name(place)
            )),
            _ => Ok(()),
        }
    }

    fn holder(&self, place: Handle) -> Option<Handle> {
        self.location
            .iter()
            .position(|l| *l == Some(place))
            .map(|i| Handle(i as u32))
    }

    fn is_open(&self, f: Handle) -> bool {
        self.open.get(f.idx()).copied().unwrap_or(false)
    }

    fn clamped_closed(&self, object: Handle) -> Option<Handle> {
        self.location(object)
            .filter(|&p| self.kind(p) == Kind::Fastener && !self.is_open(p))
    }

    fn check_pick(&self, robot: Handle, from: Handle, to: Handle, object: Handle) -> RobotResult {
        self.robot_ok(robot)?;
        self.expect_kind(object, &[Kind::Tube], "tube")?;
        self.expect_kind(from, &[Kind::Container, Kind::Fastener], "place")?;
        self.expect_kind(to, &[Kind::Container, Kind::Fastener], "place")?;
        if from == to {
            return self.err(format!(
                "`{}` is picked from and placed into the same place",
                self.name(object)
            ));
        }
        if let Some(at) = self.location(object)
            && at != from
        {
            return self.err(format!(
                "`{}` is not in `{}` (it is in `{}`)",
                self.name(object),
                self.name(from),
                self.name(at)
            ));
        }
        if self.kind(from) == Kind::Fastener
            && !self.is_open(from)
            && self.location(object) == Some(from)
        {
            return self.err(format!(
                "`{}` is clamped shut in `{}`",
                self.name(object),
                self.name(from)
            ));
        }
        if let Some(&(a, b)) = self
            .welds
            .iter()
            .find(|(a, b)| *a == object || *b == object)
        {
            let other = if a == object { b } else { a };
            return self.err(format!(
                "`{}` is welded to `{}` and cannot be moved alone",
                self.name(object),
                self.name(other)
            ));
        }
        if self.kind(to) == Kind::Fastener {
            if let Some(h) = self.holder(to) {
                return self.err(format!(
                    "fastener `{}` already holds `{}`",
                    self.name(to),
                    self.name(h)
                ));
            }
            if !self.is_open(to) {
                return self.err(format!(
                    "fastener `{}` is closed: open it before placing",
                    self.name(to)
                ));
            }
        }
        self.reaches(robot, from)?;
        self.reaches(robot, to)
    }

    fn check_offset(&self, object: Handle) -> RobotResult {
        self.expect_kind(object, &[Kind::Tube], "tube")?;
        if let Some(f) = self.clamped_closed(object) {
            return self.err(format!(
                "`{}` is clamped in closed fastener `{}` and cannot be shifted",
                self.name(object),
                self.name(f)
            ));
        }
        Ok(())
    }

    fn check_clamp(&self, robot: Handle, fastener: Handle) -> RobotResult {
        self.robot_ok(robot)?;
        self.expect_kind(fastener, &[Kind::Fastener], "fastener")?;
        self.reaches(robot, fastener)
    }

    fn check_weld(&self, robot: Handle, a: Handle, b: Handle) -> RobotResult {
        self.robot_ok(robot)?;
        if a == b {
            return self.err(format!("`{}` cannot be welded to itself", self.name(a)));
        }
        for t in [a, b] {
            self.expect_kind(t, &[Kind::Tube], "tube")?;
            match self.location(t) {
                Some(f) if self.kind(f) == Kind::Fastener => {
                    if self.is_open(f) {
                        return self.err(format!(
                            "`{}` is in fastener `{}`, which is open: close it before welding",
                            self.name(t),
                            self.name(f)
                        ));
                    }
                    self.reaches(robot, f)?;
                }
                Some(p) if self.kind(p) == Kind::Container => {
                    return self.err(format!(
                        "`{}` lies loose in `{}`: clamp it in a fastener before welding",
                        self.name(t),
                        self.name(p)
                    ));
                }
                _ if self.kind(t) == Kind::Tube => {
                    return self.err(format!("`{}` is not clamped in a fastener", self.name(t)));
                }
                _ => {}
            }
        }
        Ok(())
    }
}

impl Robot for RecordingRobot {
    fn pick_and_place(
        &mut self,
        robot: Handle,
        from: Handle,
        to: Handle,
        object: Handle,
    ) -> RobotResult {
        self.record(RobotCall::PickAndPlace {
            robot,
            from,
            to,
            object,
        });
        self.check_pick(robot, from, to, object)?;
        if let Some(l) = self.location.get_mut(object.idx()) {
            *l = Some(to);
        }
        Ok(())
    }

    fn offset_x(&mut self, object: Handle, mm: f64) -> RobotResult {
        self.record(RobotCall::OffsetX { object, mm });
        self.check_offset(object)
    }

    fn offset_y(&mut self, object: Handle, mm: f64) -> RobotResult {
        self.record(RobotCall::OffsetY { object, mm });
        self.check_offset(object)
    }

    fn open(&mut self, robot: Handle, fastener: Handle) -> RobotResult {
        self.record(RobotCall::Open { robot, fastener });
        self.check_clamp(robot, fastener)?;
        if let Some(o) = self.open.get_mut(fastener.idx()) {
            *o = true;
        }
        Ok(())
    }

    fn close(&mut self, robot: Handle, fastener: Handle) -> RobotResult {
        self.record(RobotCall::Close { robot, fastener });
        self.check_clamp(robot, fastener)?;
        if let Some(o) = self.open.get_mut(fastener.idx()) {
            *o = false;
        }
        Ok(())
    }

    fn weld(&mut self, robot: Handle, a: Handle, b: Handle) -> RobotResult {
        self.record(RobotCall::Weld { robot, a, b });
        self.check_weld(robot, a, b)?;
        self.welds.push((a, b));
        Ok(())
    }

    fn begin_step(&mut self, step: usize) -> RobotResult {
        self.step = Some(step);
        self.track = None;
        self.record(RobotCall::BeginStep(step));
        Ok(())
    }

    fn end_step(&mut self, step: usize) -> RobotResult {
        self.track = None;
        self.record(RobotCall::EndStep(step));
        self.step = None;
        Ok(())
    }

    fn begin_track(&mut self, step: usize, robot: Handle) -> RobotResult {
        self.track = None;
        self.expect_kind(robot, &[Kind::Robot], "robot")?;
        self.track = Some(robot);
        self.record(RobotCall::BeginTrack { step, robot });
        Ok(())
    }

    fn log(&mut self, message: &str) {
        self.trace.push(Entry {
            step: self.step,
            track: self.track,
            what: Recorded::Log(message.to_string()),
        });
    }
}
