//! One run's session: what each catalogue call does while a script runs (robot commands sent
//! over the link, scene queries, log messages, steps and tracks checked, scene declarations
//! collected or verified). The engine converts arguments; the runtime sets the session up.

use crate::call::RobotCall;
use crate::catalogue::{Command, FnSpec, Func, LogFn, ProgramFn, Query};
use crate::engine::{self, Arg, Host, Limits, ObjHandle};
use crate::robot::RobotResult;
use crate::scene::{Handle, Kind, SceneFact, SceneObject, SceneSpec};
use rhai::{Dynamic, EvalAltResult, Position};
use std::cell::RefCell;
use std::rc::Rc;
use std::sync::mpsc;

pub(crate) enum Request {
    Call(RobotCall),
    Log(String),
}

pub(crate) struct Link {
    pub(crate) tx: mpsc::Sender<Request>,
    pub(crate) rx: mpsc::Receiver<RobotResult>,
}

pub(crate) enum Mode {
    /// Collect the scene declarations; stop at the first other call.
    Scene,
    /// Run against a robot on the other end of the link.
    Run(Link),
}

#[derive(Default)]
pub(crate) struct State {
    /// The open step (1-based) and the last ended one.
    pub(crate) open_step: Option<usize>,
    pub(crate) last_step: usize,
    pub(crate) steps: usize,
    pub(crate) robot_calls: usize,
    /// The robot's message when the last error came from the robot.
    pub(crate) robot_failed: bool,
    /// Scene declarations read so far (scene mode).
    pub(crate) declared: SceneSpec,
    /// A scene declaration itself was wrong (scene mode).
    pub(crate) scene_bad: bool,
    /// Bytes of log text sent so far, and whether the budget ran out.
    pub(crate) log_bytes: usize,
    pub(crate) log_truncated: bool,
}

/// The most text one `log`/`print`/`debug` message carries, bytes (the rest is cut).
pub const LOG_MESSAGE_BYTES: usize = 4096;
/// The most log text one run sends to the robot, bytes; then one "log truncated" note.
pub const LOG_BUDGET_BYTES: usize = 256 * 1024;

/// `text` cut to at most `max` bytes (at a character boundary), saying how much was cut.
pub fn clip(text: String, max: usize) -> String {
    if text.len() <= max {
        return text;
    }
    let mut end = max;
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}… ({} bytes cut)", &text[..end], text.len() - end)
}

pub(crate) struct Session {
    /// A copy of the scene: the engine's functions must own what they use.
    pub(crate) scene: SceneSpec,
    pub(crate) mode: Mode,
    pub(crate) limits: Limits,
    pub(crate) state: RefCell<State>,
}

/// The session lives in an `Rc` on the script's own thread; taken back out after the run.
pub(crate) struct SessionHost(pub(crate) Rc<RefCell<Option<Session>>>);

type CallResult = Result<Dynamic, Box<EvalAltResult>>;

fn fail(msg: impl Into<String>, pos: Position) -> Box<EvalAltResult> {
    Box::new(EvalAltResult::ErrorRuntime(Dynamic::from(msg.into()), pos))
}

impl Host for SessionHost {
    fn call(&self, spec: &'static FnSpec, args: &[Arg], pos: Position) -> CallResult {
        let guard = self.0.borrow();
        let Some(session) = guard.as_ref() else {
            return Err(fail("the robot session has ended", pos));
        };
        session.call(spec, args, pos)
    }
}

impl Session {
    fn call(&self, spec: &'static FnSpec, args: &[Arg], pos: Position) -> CallResult {
        if let Mode::Scene = self.mode {
            return self.declare(spec, args, pos);
        }
        match spec.func {
            Func::Command(c) => self.command(c, args, pos),
            Func::Query(q) => self.query(q, args, pos),
            Func::Log(l) => self.log(l, args, pos),
            Func::Program(p) => self.structure(spec, p, args, pos),
        }
    }

    fn handle(&self, h: Handle, pos: Position) -> Result<&SceneObject, Box<EvalAltResult>> {
        self.scene
            .object(h)
            .ok_or_else(|| fail(format!("object handle #{} is not in the scene", h.0), pos))
    }

    fn send(&self, call: RobotCall, pos: Position) -> CallResult {
        let Mode::Run(link) = &self.mode else {
            return Ok(Dynamic::UNIT);
        };
        if link.tx.send(Request::Call(call)).is_err() {
            return Err(fail("the robot is gone", pos));
        }
        match link.rx.recv() {
            Ok(Ok(())) => Ok(Dynamic::UNIT),
            Ok(Err(e)) => {
                self.state.borrow_mut().robot_failed = true;
                Err(fail(e.message, pos))
            }
            Err(_) => Err(fail("the robot is gone", pos)),
        }
    }

    fn command(&self, c: Command, args: &[Arg], pos: Position) -> CallResult {
        for a in args {
            if let Arg::Object(h) = a {
                self.handle(*h, pos)?;
            }
        }
        {
            let mut st = self.state.borrow_mut();
            st.robot_calls += 1;
            if st.robot_calls > self.limits.max_robot_calls {
                return Err(Box::new(EvalAltResult::ErrorDataTooLarge(
                    format!("more than {} robot calls", self.limits.max_robot_calls),
                    pos,
                )));
            }
        }
        let o = |i: usize| args.get(i).map_or(Handle(u32::MAX), Arg::object);
        let x = |i: usize| args.get(i).map_or(f64::NAN, Arg::number);
        let call = match c {
            Command::PickAndPlace => RobotCall::PickAndPlace {
                robot: o(0),
                from: o(1),
                to: o(2),
                object: o(3),
            },
            Command::OffsetX | Command::OffsetY => {
                let mm = x(1);
                if !mm.is_finite() {
                    let name = if c == Command::OffsetX {
                        "offset_x"
                    } else {
                        "offset_y"
                    };
                    return Err(fail(
                        format!("{name}: the offset must be a finite number of mm"),
                        pos,
                    ));
                }
                if c == Command::OffsetX {
                    RobotCall::OffsetX { object: o(0), mm }
                } else {
                    RobotCall::OffsetY { object: o(0), mm }
                }
            }
            Command::Open => RobotCall::Open {
                robot: o(0),
                fastener: o(1),
            },
            Command::Close => RobotCall::Close {
                robot: o(0),
                fastener: o(1),
            },
            Command::Weld => RobotCall::Weld {
                robot: o(0),
                a: o(1),
                b: o(2),
            },
        };
        self.send(call, pos)
    }

    fn query(&self, q: Query, args: &[Arg], pos: Position) -> CallResult {
        if q == Query::Object {
            let name = args.first().map_or("", Arg::text);
            return match self.scene.handle(name) {
                Some(h) => Ok(Dynamic::from(ObjHandle(h))),
                None => {
                    let names = self.scene.objects.iter().map(|o| o.name.as_str());
                    let hint = lang::suggest::closest(name, names)
                        .map(|n| format!("; did you mean `{n}`?"))
                        .unwrap_or_default();
                    Err(fail(format!("no object `{name}` in the scene{hint}"), pos))
                }
            };
        }
        let obj = self.handle(args.first().map_or(Handle(u32::MAX), Arg::object), pos)?;
        let attr_name = args.get(1).map_or("", Arg::text);
        match q {
            Query::Name => Ok(Dynamic::from(obj.name.clone())),
            Query::TypeName => Ok(Dynamic::from(obj.type_name.clone())),
            Query::Kind => Ok(Dynamic::from(obj.kind.as_str().to_string())),
            Query::HasAttr => Ok(Dynamic::from(obj.attr(attr_name).is_some())),
            Query::Attr => match obj.attr(attr_name) {
                Some([x]) => Ok(Dynamic::from(*x)),
                Some(_) => Err(fail(
                    format!(
                        "`{}.{attr_name}` is a list; use attr_list({}, \"{attr_name}\")",
                        obj.name, obj.name
                    ),
                    pos,
                )),
                None => Err(fail(missing_attr(obj, attr_name), pos)),
            },
            Query::AttrList => match obj.attr(attr_name) {
                Some(v) => Ok(Dynamic::from(
                    v.iter().map(|x| Dynamic::from(*x)).collect::<rhai::Array>(),
                )),
                None => Err(fail(missing_attr(obj, attr_name), pos)),
            },
            // Answered above, before an object is looked up.
            Query::Object => Ok(Dynamic::UNIT),
        }
    }

    fn log(&self, l: LogFn, args: &[Arg], pos: Position) -> CallResult {
        let value = match args.first() {
            Some(Arg::Any(d)) => d.clone(),
            _ => Dynamic::UNIT,
        };
        let text = engine::display(&value, &self.scene, l == LogFn::Debug);
        if l == LogFn::ToString {
            return Ok(Dynamic::from(text));
        }
        let Mode::Run(link) = &self.mode else {
            return Ok(Dynamic::UNIT);
        };
        let text = {
            let mut st = self.state.borrow_mut();
            if st.log_truncated {
                return Ok(Dynamic::UNIT);
            }
            let text = clip(text, LOG_MESSAGE_BYTES);
            st.log_bytes += text.len();
            if st.log_bytes > LOG_BUDGET_BYTES {
                st.log_truncated = true;
                format!(
                    "log truncated: the program logged more than {} KiB; later messages are dropped",
                    LOG_BUDGET_BYTES / 1024
                )
            } else {
                text
            }
        };
        if link.tx.send(Request::Log(text)).is_err() {
            return Err(fail("the robot is gone", pos));
        }
        Ok(Dynamic::UNIT)
    }

    fn structure(&self, spec: &FnSpec, p: ProgramFn, args: &[Arg], pos: Position) -> CallResult {
        let n = match args.first() {
            Some(Arg::Int(i)) => *i,
            _ => 0,
        };
        match p {
            ProgramFn::BeginStep => {
                let (open, last) = {
                    let st = self.state.borrow();
                    (st.open_step, st.last_step)
                };
                if let Some(o) = open {
                    return Err(fail(
                        format!("begin_step({n}) inside step {o}: call end_step({o}) first"),
                        pos,
                    ));
                }
                if n != last as i64 + 1 {
                    return Err(fail(
                        format!("begin_step({n}): the next step is {}", last + 1),
                        pos,
                    ));
                }
                let step = last + 1;
                self.state.borrow_mut().open_step = Some(step);
                self.send(RobotCall::BeginStep(step - 1), pos)
            }
            ProgramFn::EndStep => {
                let open = self.state.borrow().open_step;
                if open != Some(n.max(0) as usize) {
                    let msg = match open {
                        Some(o) => format!("end_step({n}) inside step {o}"),
                        None => format!("end_step({n}) without begin_step({n})"),
                    };
                    return Err(fail(msg, pos));
                }
                let step = n as usize;
                let r = self.send(RobotCall::EndStep(step - 1), pos);
                let mut st = self.state.borrow_mut();
                st.open_step = None;
                st.last_step = step;
                st.steps += 1;
                drop(st);
                r
            }
            ProgramFn::Track => {
                let robot = args.first().map_or(Handle(u32::MAX), Arg::object);
                self.handle(robot, pos)?;
                let Some(step) = self.state.borrow().open_step else {
                    return Err(fail("track(..) outside a plan step", pos));
                };
                self.send(
                    RobotCall::BeginTrack {
                        step: step - 1,
                        robot,
                    },
                    pos,
                )
            }
            ProgramFn::SceneObject | ProgramFn::SceneInit | ProgramFn::SceneGoal => {
                self.verify_declaration(spec, args, pos)
            }
        }
    }

    /// In a run, scene declarations must agree with the scene the robot was built from.
    fn verify_declaration(&self, spec: &FnSpec, args: &[Arg], pos: Position) -> CallResult {
        if spec.func != Func::Program(ProgramFn::SceneObject) {
            return Ok(Dynamic::UNIT);
        }
        let name = args.first().map_or("", Arg::text);
        let ty = args.get(1).map_or("", Arg::text);
        match self.scene.handle(name).and_then(|h| self.scene.object(h)) {
            Some(o) if o.type_name == ty => Ok(Dynamic::UNIT),
            Some(o) => Err(fail(
                format!(
                    "the script declares `{name}` as a {ty}, the scene has a {}",
                    o.type_name
                ),
                pos,
            )),
            None => Err(fail(
                format!("the script declares `{name}`, which the scene does not have"),
                pos,
            )),
        }
    }

    /// Scene mode: collect declarations; stop quietly at the first other call.
    fn declare(&self, spec: &FnSpec, args: &[Arg], pos: Position) -> CallResult {
        let r = self.declare_one(spec, args, pos);
        let scene_call = matches!(
            spec.func,
            Func::Program(ProgramFn::SceneObject | ProgramFn::SceneInit | ProgramFn::SceneGoal)
        );
        if r.is_err() && scene_call {
            self.state.borrow_mut().scene_bad = true;
        }
        r
    }

    fn declare_one(&self, spec: &FnSpec, args: &[Arg], pos: Position) -> CallResult {
        let mut st = self.state.borrow_mut();
        match spec.func {
            Func::Program(ProgramFn::SceneObject) => {
                let name = args.first().map_or("", Arg::text).to_string();
                if st.declared.handle(&name).is_some() {
                    return Err(fail(
                        format!("scene object `{name}` is declared twice"),
                        pos,
                    ));
                }
                let type_name = args.get(1).map_or("", Arg::text).to_string();
                let kind_name = args.get(2).map_or("", Arg::text);
                let kind = Kind::from_name(kind_name).ok_or_else(|| {
                    fail(
                        format!(
                            "unknown kind `{kind_name}` (robot, container, fastener, tube or other)"
                        ),
                        pos,
                    )
                })?;
                let mut attrs = Vec::new();
                if let Some(Arg::Map(m)) = args.get(3) {
                    for (k, v) in m {
                        attrs.push((k.to_string(), numbers(v).ok_or_else(|| {
                            fail(format!("attribute `{name}.{k}` must be a number or an array of numbers"), pos)
                        })?));
                    }
                }
                st.declared.objects.push(SceneObject {
                    name,
                    type_name,
                    kind,
                    attrs,
                });
                Ok(Dynamic::UNIT)
            }
            Func::Program(ProgramFn::SceneInit | ProgramFn::SceneGoal) => {
                let pred = args.first().map_or("", Arg::text).to_string();
                let mut handles = Vec::new();
                if let Some(Arg::Names(names)) = args.get(1) {
                    for n in names {
                        let h = st.declared.handle(n).ok_or_else(|| {
                            fail(format!("`{n}` is not a declared scene object"), pos)
                        })?;
                        handles.push(h);
                    }
                }
                let fact = SceneFact {
                    pred,
                    args: handles,
                };
                if spec.func == Func::Program(ProgramFn::SceneInit) {
                    st.declared.init.push(fact);
                } else {
                    st.declared.goals.push(fact);
                }
                Ok(Dynamic::UNIT)
            }
            // The first call that is not a declaration ends the scene's prologue.
            Func::Command(_)
            | Func::Query(_)
            | Func::Log(_)
            | Func::Program(ProgramFn::BeginStep | ProgramFn::EndStep | ProgramFn::Track) => {
                Err(Box::new(EvalAltResult::ErrorTerminated(Dynamic::UNIT, pos)))
            }
        }
    }
}

fn numbers(v: &Dynamic) -> Option<Vec<f64>> {
    let one = |d: &Dynamic| {
        d.as_float()
            .ok()
            .or_else(|| d.as_int().ok().map(|i| i as f64))
    };
    if let Some(x) = one(v) {
        return Some(vec![x]);
    }
    v.clone().into_array().ok()?.iter().map(one).collect()
}

fn missing_attr(obj: &SceneObject, attr: &str) -> String {
    let names: Vec<&str> = obj.attrs.iter().map(|(n, _)| n.as_str()).collect();
    if names.is_empty() {
        format!(
            "`{}` has no attribute `{attr}` (it declares none)",
            obj.name
        )
    } else {
        format!(
            "`{}` has no attribute `{attr}` (it has {})",
            obj.name,
            names.join(", ")
        )
    }
}
