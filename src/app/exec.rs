//! Use case `exec`: run a lowered robot program on its own (its scene comes from its
//! declarations) against the recording robot (`dry_run`: a symbolic check, the call trace) or in
//! the physics sandbox (the sim report); a failure names the script line, the plan step and the
//! `.asm` line of the action. Moved here from `commands/exec.rs`: `report` (now
//! `runtime_failure`) and `simulate`.

use super::failure::Failure;
use super::input::Source;
use super::json;
use super::progress::{Phase, Progress};
use super::run::report_json;
use serde_json::{Value, json};
use stdlib::{Limits, RecordingRobot, RuntimeError, SourceMap};

/// What a run of a script produced.
#[derive(Debug, Clone)]
pub enum ExecOutput {
    /// The recording robot's call trace, and the run's figures when it ran to its end.
    DryRun {
        trace: String,
        summary: Option<stdlib::RunSummary>,
        joints: usize,
    },
    /// The physics sandbox's report.
    Physics(Box<sim::Report>),
}

/// A script run, and how it failed if it did.
#[derive(Debug, Clone)]
pub struct Executed {
    pub name: String,
    pub output: ExecOutput,
    pub failure: Option<Failure>,
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

/// Run `script`; `Err` when it cannot start (its scene does not build).
pub fn exec(script: &Source, dry_run: bool, progress: &dyn Progress) -> Result<Executed, Failure> {
    let name = script.name.clone();
    let text = &script.text;
    let limits = Limits::default();
    let map = SourceMap::from_script(text);
    let scene = stdlib::scene_from_script(text, &limits).map_err(|e| {
        let Failure::Exec {
            message, context, ..
        } = runtime_failure(&name, text, &map, &e)
        else {
            return Failure::Internal("runtime_failure returns Exec".into());
        };
        let mut m = message;
        for c in context {
            m.push_str(&format!("\n  = {c}"));
        }
        Failure::Unusable(m)
    })?;
    progress.phase(Phase::Executing);
    if !dry_run {
        return simulate(&name, text, &map);
    }
    let mut robot = RecordingRobot::new(&scene);
    let result = stdlib::run(text, &mut robot, &scene, &limits);
    let trace = robot.render();
    let joints = scene
        .goals
        .iter()
        .filter(|g| stdlib::welding::is_joint(&g.pred))
        .count();
    let (summary, failure) = match result {
        Ok(summary) => match robot.check_goals() {
            Ok(()) => (Some(summary), None),
            Err(e) => (
                Some(summary),
                Some(Failure::Exec {
                    message: format!("{name}: the program ran to its end, but {e}"),
                    context: Vec::new(),
                    diagnostic: None,
                    report: None,
                }),
            ),
        },
        Err(e) => {
            let f = runtime_failure(&name, text, &map, &e);
            // A script that does not parse is bad input (exit 1), its context kept.
            let f = if e.kind == stdlib::ErrorKind::Syntax {
                let mut text = f.message();
                if let Failure::Exec { context, .. } = &f {
                    for c in context {
                        text.push_str(&format!("\n  = {c}"));
                    }
                }
                Failure::Unusable(text)
            } else {
                f
            };
            (None, Some(f))
        }
    };
    Ok(Executed {
        name,
        output: ExecOutput::DryRun {
            trace,
            summary,
            joints,
        },
        failure,
    })
}

/// A runtime error with the script line, the plan step and the `.asm` line (from the source map).
pub fn runtime_failure(name: &str, script: &str, map: &SourceMap, e: &RuntimeError) -> Failure {
    let at = match (e.line, e.column) {
        (Some(l), Some(c)) => format!("{name}:{l}:{c}"),
        (Some(l), None) => format!("{name}:{l}"),
        _ => name.to_string(),
    };
    let what = match e.kind {
        stdlib::ErrorKind::Syntax => "syntax error",
        stdlib::ErrorKind::Sandbox => "sandbox",
        stdlib::ErrorKind::Limit => "limit",
        stdlib::ErrorKind::Robot => "robot",
        stdlib::ErrorKind::Script => "script",
    };
    Failure::Exec {
        message: format!("{at}: {what}: {}", e.message),
        context: map.context(script, e),
        diagnostic: None,
        report: None,
    }
}

/// Without `dry_run`: the physics sandbox runs the script.
fn simulate(name: &str, script: &str, map: &SourceMap) -> Result<Executed, Failure> {
    let report = sim::run_script(script, sim::SimConfig::default())
        .map_err(|e| Failure::Unusable(format!("{name}: cannot simulate: {e}")))?;
    let mut failure = None;
    if let Some(err) = &report.script_error {
        // The runtime's wording already names the script line.
        let mut context = Vec::new();
        if let Some(line) = report.script_line {
            let e = RuntimeError {
                kind: stdlib::ErrorKind::Robot,
                message: err.clone(),
                line: Some(line),
                column: None,
                call_line: None,
                step: None,
            };
            context = map.context(script, &e);
        }
        failure = Some(Failure::Exec {
            message: format!("{name}: {err}"),
            context,
            diagnostic: None,
            report: None,
        });
    } else if !report.all_verified() {
        failure = Some(Failure::Exec {
            message: format!("{name}: the program ran, but not every goal joint was verified"),
            context: Vec::new(),
            diagnostic: None,
            report: None,
        });
    }
    Ok(Executed {
        name: name.to_string(),
        output: ExecOutput::Physics(Box::new(report)),
        failure,
    })
}

impl Executed {
    /// The exit code of this run.
    pub fn exit_code(&self) -> u8 {
        self.failure.as_ref().map_or(0, Failure::exit_code)
    }

    /// The text for standard output: the call trace and the `ok:` line, or the sim report.
    pub fn text(&self) -> String {
        match &self.output {
            ExecOutput::DryRun {
                trace,
                summary,
                joints,
            } => {
                let mut s = trace.clone();
                if let (Some(summary), None) = (summary, &self.failure) {
                    s.push_str(&format!(
                        "ok: {} step{}, {} robot command{}, {joints} joint{} welded (recording robot, no physics)\n",
                        summary.steps,
                        plural(summary.steps),
                        summary.robot_calls,
                        plural(summary.robot_calls),
                        plural(*joints)
                    ));
                }
                s
            }
            ExecOutput::Physics(report) => report.human(),
        }
    }

    /// `exec --json`.
    pub fn to_json(&self) -> Value {
        let body = match &self.output {
            ExecOutput::DryRun {
                trace,
                summary,
                joints,
            } => json!({
                "script": self.name,
                "mode": "dry_run",
                "calls": trace.lines().collect::<Vec<_>>(),
                "steps": summary.as_ref().map(|s| s.steps),
                "robot_calls": summary.as_ref().map(|s| s.robot_calls),
                "joints": joints,
            }),
            ExecOutput::Physics(report) => {
                let mut v = report_json(report);
                v["script"] = json!(self.name);
                v["mode"] = json!("physics");
                v
            }
        };
        let mut v = match &self.failure {
            Some(f) => f.to_json("exec"),
            None => json::envelope("exec", 0, Value::Null),
        };
        if let Value::Object(fields) = body {
            for (k, val) in fields {
                v[&k] = val;
            }
        }
        v
    }
}
