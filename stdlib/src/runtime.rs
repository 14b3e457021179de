//! Running a robot program: the script runs in the sandboxed engine on its own thread while
//! the caller's thread carries each robot call out on the `Robot` and answers, so a robot error
//! stops the script at the line that caused it. Also reads the scene a lowered script declares.
//! It knows nothing of the planner or of `.asm` spans (the source map joins those).

use crate::call::RobotCall;
use crate::engine::{self, Limits};
use crate::robot::{Robot, RobotError, RobotResult};
pub use crate::run_error::{ErrorKind, RuntimeError, from_parse};
use crate::run_error::{from_eval, internal};
use crate::scene::SceneSpec;
use crate::session::{Link, Mode, Request, Session, SessionHost, State};
use std::cell::RefCell;
use std::panic::AssertUnwindSafe;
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
    std::thread::scope(move |s| {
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
        let mut step = None;
        let mut crashed = None;
        for req in &req_rx {
            match req {
                Request::Call(call) => {
                    if let RobotCall::BeginStep(s) | RobotCall::EndStep(s) = &call {
                        step = Some(*s);
                    }
                    // A panic in the robot (the physics engine) must not leave the script
                    // thread waiting for an answer: it becomes this call's error, and the
                    // robot is not called again (its state may be broken).
                    let r = std::panic::catch_unwind(AssertUnwindSafe(|| call.apply(robot)));
                    let r = match r {
                        Ok(r) => r,
                        Err(payload) => {
                            let msg = internal_message(&*payload, step);
                            crashed = Some(msg.clone());
                            Err(RobotError::new(msg))
                        }
                    };
                    if resp_tx.send(r).is_err() || crashed.is_some() {
                        break;
                    }
                }
                Request::Log(msg) => {
                    log_lines += 1;
                    robot.log(&msg);
                }
            }
        }
        // Dropping both ends first: a script still sending or waiting gets an error, not a hang.
        drop(resp_tx);
        drop(req_rx);
        let joined = script_side.join();
        if let Some(msg) = crashed {
            return Err(RuntimeError {
                kind: ErrorKind::Robot,
                message: msg,
                line: None,
                column: None,
                call_line: None,
                step,
            });
        }
        match joined {
            Ok(r) => r.map(|(_, mut summary)| {
                summary.log_lines = log_lines;
                summary
            }),
            Err(payload) => Err(internal(format!(
                "internal error: the script thread panicked: {}",
                panic_text(&*payload)
            ))),
        }
    })
}

/// The text of a panic's payload.
pub fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "no message".to_string()
    }
}

fn internal_message(payload: &(dyn std::any::Any + Send), step: Option<usize>) -> String {
    let at = step.map_or_else(String::new, |s| format!(" in plan step {}", s + 1));
    format!(
        "internal error: the robot (simulation) crashed{at}: {}; this is a bug in asmplan, not in the program",
        panic_text(payload)
    )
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
