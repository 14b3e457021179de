//! Running a robot program: the script runs in the sandboxed engine on its own thread while
//! the caller's thread carries each robot call out on the `Robot` and answers, so a robot error
//! stops the script at the line that caused it. Also reads the scene a lowered script declares.
//! It knows nothing of the planner or of `.asm` spans (the source map joins those).

use crate::call::RobotCall;
use crate::catalogue::{FnSpec, Group};
use crate::engine::{self, Arg, Host, Limits, ObjHandle};
use crate::robot::{Robot, RobotResult};
use crate::scene::{Handle, Kind, SceneFact, SceneObject, SceneSpec};
use rhai::{Dynamic, EvalAltResult, ParseError, ParseErrorType, Position};
use std::cell::RefCell;
use std::rc::Rc;
use std::sync::mpsc;

/// What a completed run did.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct RunSummary {
    /// Plan steps begun and ended (`end_step` calls).
    pub steps: usize,
    /// Generic-level robot commands carried out.
    pub robot_calls: usize,
    /// Messages sent to `Robot::log`.
    pub log_lines: usize,
}

/// Why a run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// The script does not compile.
    Syntax,
    /// The script reached for something the sandbox does not offer (files, modules, `eval`,
    /// functions outside the robot API).
    Sandbox,
    /// A limit (operations, call depth, sizes, robot calls) was reached.
    Limit,
    /// The robot refused or failed a command.
    Robot,
    /// Any other script error (wrong argument, unknown object, steps out of order, …).
    Script,
}

/// A run error with where it happened in the script. Lines are 1-based script lines.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RuntimeError {
    pub kind: ErrorKind,
    pub message: String,
    /// The line where the error arose (inside an action function, if it arose there).
    pub line: Option<usize>,
    pub column: Option<usize>,
    /// The line of the outermost call on the way there: in a lowered script, the plan step's
    /// action call. `None` when the error arose at the top level.
    pub call_line: Option<usize>,
    /// The plan step (0-based, as in `Plan::steps`) that was open, if any.
    pub step: Option<usize>,
}

impl std::fmt::Display for RuntimeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if let Some(l) = self.line {
            write!(f, "line {l}: ")?;
        }
        f.write_str(&self.message)?;
        if let Some(s) = self.step {
            write!(f, " (in plan step {})", s + 1)?;
        }
        Ok(())
    }
}

impl std::error::Error for RuntimeError {}

/// Run `script` against `robot` in the cell `scene`.
///
/// ```
/// use stdlib::{Limits, RecordingRobot, SceneSpec};
/// let scene = SceneSpec::default();
/// let mut robot = RecordingRobot::new(&scene);
/// let script = "begin_step(1);\nlog(`two is ${1 + 1}`);\nend_step(1);";
/// let summary = stdlib::run(script, &mut robot, &scene, &Limits::default()).unwrap();
/// assert_eq!((summary.steps, summary.log_lines), (1, 1));
/// let err = stdlib::run("loop {}", &mut robot, &scene, &Limits::default()).unwrap_err();
/// assert_eq!(err.kind, stdlib::ErrorKind::Limit);
/// ```
pub fn run(
    script: &str,
    robot: &mut dyn Robot,
    scene: &SceneSpec,
    limits: &Limits,
) -> Result<RunSummary, RuntimeError> {
    let (req_tx, req_rx) = mpsc::channel::<Request>();
    let (resp_tx, resp_rx) = mpsc::channel::<RobotResult>();
    std::thread::scope(|s| {
        let script_side = std::thread::Builder::new()
            .name("rhai".into())
            .stack_size(16 << 20)
            .spawn_scoped(s, move || {
                let link = Link {
                    tx: req_tx,
                    rx: resp_rx,
                };
                run_script(script, scene, limits, Mode::Run(link))
            });
        let script_side = match script_side {
            Ok(h) => h,
            Err(e) => return Err(internal(format!("cannot start the script thread: {e}"))),
        };
        let mut log_lines = 0;
        for req in req_rx {
            match req {
                Request::Call(call) => {
                    let r = call.apply(robot);
                    if resp_tx.send(r).is_err() {
                        break;
                    }
                }
                Request::Log(msg) => {
                    log_lines += 1;
                    robot.log(&msg);
                }
            }
        }
        match script_side.join() {
            Ok(r) => r.map(|(_, mut summary)| {
                summary.log_lines = log_lines;
                summary
            }),
            Err(_) => Err(internal("the script thread panicked".into())),
        }
    })
}

/// The scene a lowered script declares with `scene_object`, `scene_init` and `scene_goal`
/// before its first other call.
pub fn scene_from_script(script: &str, limits: &Limits) -> Result<SceneSpec, RuntimeError> {
    run_script(script, &SceneSpec::default(), limits, Mode::Scene).map(|(scene, _)| scene)
}

/// Compile `script` in the sandboxed engine (syntax, strict variables, sandbox).
pub fn compile(script: &str, limits: &Limits) -> Result<(), RuntimeError> {
    engine::sandboxed(limits)
        .compile(script)
        .map(|_| ())
        .map_err(|e| from_parse(&e))
}

enum Request {
    Call(RobotCall),
    Log(String),
}

struct Link {
    tx: mpsc::Sender<Request>,
    rx: mpsc::Receiver<RobotResult>,
}

enum Mode {
    /// Collect the scene declarations; stop at the first other call.
    Scene,
    /// Run against a robot on the other end of the link.
    Run(Link),
}

#[derive(Default)]
struct State {
    /// The open step (1-based) and the last ended one.
    open_step: Option<usize>,
    last_step: usize,
    steps: usize,
    robot_calls: usize,
    /// The robot's message when the last error came from the robot.
    robot_failed: bool,
    /// Scene declarations read so far (scene mode).
    declared: SceneSpec,
    /// A scene declaration itself was wrong (scene mode).
    scene_bad: bool,
}

struct Session {
    /// A copy of the scene: the engine's functions must own what they use.
    scene: SceneSpec,
    mode: Mode,
    limits: Limits,
    state: RefCell<State>,
}

/// The session lives in an `Rc` on the script's own thread; taken back out after the run.
struct SessionHost(Rc<RefCell<Option<Session>>>);

fn run_script(
    script: &str,
    scene: &SceneSpec,
    limits: &Limits,
    mode: Mode,
) -> Result<(SceneSpec, RunSummary), RuntimeError> {
    let is_scene = matches!(mode, Mode::Scene);
    let session = Session {
        scene: scene.clone(),
        mode,
        limits: *limits,
        state: RefCell::new(State::default()),
    };
    let cell = Rc::new(RefCell::new(Some(session)));
    let mut engine = engine::sandboxed(limits);
    engine::register(&mut engine, Rc::new(SessionHost(Rc::clone(&cell))));
    let ast = engine.compile(script).map_err(|e| from_parse(&e))?;
    let outcome = engine.run_ast(&ast);
    drop(engine);
    let session = cell
        .borrow_mut()
        .take()
        .ok_or_else(|| internal("the session was lost".into()))?;
    let state = session.state.into_inner();
    // In scene mode only a wrong declaration fails; any other error ends the scene, and the
    // run reports it where it happens.
    if let Err(e) = outcome
        && (!is_scene || state.scene_bad)
    {
        return Err(from_eval(
            &e,
            state.robot_failed,
            state.open_step.map(|s| s - 1),
        ));
    }
    if let Some(open) = state.open_step.filter(|_| !is_scene) {
        return Err(RuntimeError {
            kind: ErrorKind::Script,
            message: format!(
                "the script ended inside plan step {open}: `end_step({open})` is missing"
            ),
            line: None,
            column: None,
            call_line: None,
            step: Some(open - 1),
        });
    }
    let summary = RunSummary {
        steps: state.steps,
        robot_calls: state.robot_calls,
        log_lines: 0,
    };
    Ok((state.declared, summary))
}

fn internal(message: String) -> RuntimeError {
    RuntimeError {
        kind: ErrorKind::Script,
        message,
        line: None,
        column: None,
        call_line: None,
        step: None,
    }
}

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
        match spec.group {
            Group::Command => self.command(spec, args, pos),
            Group::Query => self.query(spec, args, pos),
            Group::Log => self.log(spec, args, pos),
            Group::Program => self.structure(spec, args, pos),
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

    fn command(&self, spec: &FnSpec, args: &[Arg], pos: Position) -> CallResult {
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
        let call = match spec.name {
            "pick_and_place" => RobotCall::PickAndPlace {
                robot: o(0),
                from: o(1),
                to: o(2),
                object: o(3),
            },
            "offset_x" | "offset_y" => {
                let mm = x(1);
                if !mm.is_finite() {
                    return Err(fail(
                        format!("{}: the offset must be a finite number of mm", spec.name),
                        pos,
                    ));
                }
                if spec.name == "offset_x" {
                    RobotCall::OffsetX { object: o(0), mm }
                } else {
                    RobotCall::OffsetY { object: o(0), mm }
                }
            }
            "open" => RobotCall::Open {
                robot: o(0),
                fastener: o(1),
            },
            "close" => RobotCall::Close {
                robot: o(0),
                fastener: o(1),
            },
            "weld" => RobotCall::Weld {
                robot: o(0),
                a: o(1),
                b: o(2),
            },
            other => return Err(fail(format!("`{other}` is not a robot command"), pos)),
        };
        self.send(call, pos)
    }

    fn query(&self, spec: &FnSpec, args: &[Arg], pos: Position) -> CallResult {
        if spec.name == "object" {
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
        match spec.name {
            "name" => Ok(Dynamic::from(obj.name.clone())),
            "type_name" => Ok(Dynamic::from(obj.type_name.clone())),
            "kind" => Ok(Dynamic::from(obj.kind.as_str().to_string())),
            "has_attr" => Ok(Dynamic::from(obj.attr(attr_name).is_some())),
            "attr" => match obj.attr(attr_name) {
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
            "attr_list" => match obj.attr(attr_name) {
                Some(v) => Ok(Dynamic::from(
                    v.iter().map(|x| Dynamic::from(*x)).collect::<rhai::Array>(),
                )),
                None => Err(fail(missing_attr(obj, attr_name), pos)),
            },
            other => Err(fail(format!("`{other}` is not a scene query"), pos)),
        }
    }

    fn log(&self, spec: &FnSpec, args: &[Arg], pos: Position) -> CallResult {
        let value = match args.first() {
            Some(Arg::Any(d)) => d.clone(),
            _ => Dynamic::UNIT,
        };
        let text = engine::display(&value, &self.scene, spec.name == "debug");
        if spec.name == "to_string" {
            return Ok(Dynamic::from(text));
        }
        if let Mode::Run(link) = &self.mode
            && link.tx.send(Request::Log(text)).is_err()
        {
            return Err(fail("the robot is gone", pos));
        }
        Ok(Dynamic::UNIT)
    }

    fn structure(&self, spec: &FnSpec, args: &[Arg], pos: Position) -> CallResult {
        let n = match args.first() {
            Some(Arg::Int(i)) => *i,
            _ => 0,
        };
        match spec.name {
            "begin_step" => {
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
            "end_step" => {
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
            "track" => {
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
            "scene_object" | "scene_init" | "scene_goal" => {
                self.verify_declaration(spec, args, pos)
            }
            other => Err(fail(format!("`{other}` is not a program function"), pos)),
        }
    }

    /// In a run, scene declarations must agree with the scene the robot was built from.
    fn verify_declaration(&self, spec: &FnSpec, args: &[Arg], pos: Position) -> CallResult {
        if spec.name != "scene_object" {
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
        if r.is_err() && spec.name.starts_with("scene_") {
            self.state.borrow_mut().scene_bad = true;
        }
        r
    }

    fn declare_one(&self, spec: &FnSpec, args: &[Arg], pos: Position) -> CallResult {
        let mut st = self.state.borrow_mut();
        match spec.name {
            "scene_object" => {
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
            "scene_init" | "scene_goal" => {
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
                if spec.name == "scene_init" {
                    st.declared.init.push(fact);
                } else {
                    st.declared.goals.push(fact);
                }
                Ok(Dynamic::UNIT)
            }
            _ => Err(Box::new(EvalAltResult::ErrorTerminated(Dynamic::UNIT, pos))),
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

/// Rhai's type names in a signature, as a script writer knows them.
fn friendly_types(sig: &str) -> String {
    sig.replace("&str | ImmutableString | String", "string")
        .replace("i64", "integer")
        .replace("f64", "number")
        .replace("stdlib::engine::ObjHandle", "object")
}

/// A compile error as a runtime error; `import` and `eval` are sandbox errors.
// Rhai's error enums are `#[non_exhaustive]`: a catch-all arm is required.
#[allow(clippy::wildcard_enum_match_arm)]
pub fn from_parse(e: &ParseError) -> RuntimeError {
    let (kind, message) = match &*e.0 {
        ParseErrorType::Reserved(w) if w == "import" || w == "export" => (
            ErrorKind::Sandbox,
            format!("`{w}` is not available: robot programs cannot load modules or files"),
        ),
        ParseErrorType::BadInput(rhai::LexError::ImproperSymbol(s, _)) if s == "eval" => (
            ErrorKind::Sandbox,
            "`eval` is disabled: robot programs cannot run generated code".to_string(),
        ),
        other => (ErrorKind::Syntax, other.to_string()),
    };
    RuntimeError {
        kind,
        message,
        line: e.1.line(),
        column: e.1.position(),
        call_line: None,
        step: None,
    }
}

/// A script error with its positions (the innermost, and the outermost call site).
// Rhai's error enums are `#[non_exhaustive]`: catch-all arms are required.
#[allow(clippy::wildcard_enum_match_arm)]
fn from_eval(e: &EvalAltResult, robot_failed: bool, step: Option<usize>) -> RuntimeError {
    let call_line = match e {
        EvalAltResult::ErrorInFunctionCall(_, _, _, pos) => pos.line(),
        _ => None,
    };
    let inner = e.unwrap_inner();
    let pos = inner.position();
    let (kind, message) = match inner {
        EvalAltResult::ErrorTooManyOperations(_) => (
            ErrorKind::Limit,
            "the script ran past its operation limit (an endless loop?)".to_string(),
        ),
        EvalAltResult::ErrorStackOverflow(_) => (
            ErrorKind::Limit,
            "the script nested calls past the call-depth limit".to_string(),
        ),
        EvalAltResult::ErrorDataTooLarge(what, _) => {
            (ErrorKind::Limit, format!("limit reached: {what}"))
        }
        EvalAltResult::ErrorFunctionNotFound(sig, _)
            if !sig.starts_with(|c: char| c.is_alphabetic() || c == '_') =>
        {
            let (op, types) = sig.split_once(' ').unwrap_or((sig, ""));
            let types = friendly_types(types);
            (
                ErrorKind::Script,
                format!(
                    "`{op}` does not apply to {types}; build text with backquotes: `a ${{x}} b`"
                ),
            )
        }
        EvalAltResult::ErrorFunctionNotFound(sig, _) => {
            let name = sig.split(" (").next().unwrap_or(sig).to_string();
            let hint = crate::catalogue::suggest(&name)
                .map(|n| format!("did you mean `{n}`? "))
                .unwrap_or_default();
            let kind = if crate::catalogue::lookup(&name).is_some() {
                ErrorKind::Script
            } else {
                ErrorKind::Sandbox
            };
            let what = if kind == ErrorKind::Script {
                format!(
                    "`{name}` was called with arguments it does not take {}",
                    friendly_types(sig.trim_start_matches(name.as_str()).trim())
                )
            } else {
                format!(
                    "unknown function `{name}`: {hint}robot programs can call only the robot API \
                     (docs/robot-api.md); there is no file, module or eval access"
                )
            };
            (kind, what)
        }
        EvalAltResult::ErrorRuntime(d, _) => {
            let kind = if robot_failed {
                ErrorKind::Robot
            } else {
                ErrorKind::Script
            };
            (kind, d.to_string())
        }
        other => {
            let s = other.to_string();
            let s = match s.rfind(" (line ") {
                Some(i) => s[..i].to_string(),
                None => s,
            };
            (ErrorKind::Script, s)
        }
    };
    RuntimeError {
        kind,
        message,
        line: pos.line(),
        column: pos.position(),
        call_line: call_line.filter(|&l| Some(l) != pos.line()),
        step,
    }
}
