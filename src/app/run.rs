//! Use case `run`: plan (or take a plan file), validate, lower and simulate in the physics
//! sandbox; the report with its steps counted from 1, and a failed execution mapped back to
//! the `.asm` action whose program failed (E0801, moved here from `commands/run.rs`).
//! With `--replan[=N]` (`run_replanning`), a failed step is observed, replanned from and run
//! on (`replan`).

pub mod replan;

use super::failure::Failure;
use super::input::{Input, Source};
use super::json;
use super::lower::{Lowered, lower_solved, solve_for_sim};
use super::options::PlanOptions;
use super::progress::{Phase, Progress};
use crate::app::codes;
use serde_json::{Value, json};

/// A simulated plan.
#[derive(Debug, Clone)]
pub struct Ran {
    pub lowered: Lowered,
    pub report: sim::Report,
    /// The input's name as shown.
    pub name: String,
    /// The cell's number of the first step of `lowered`'s plan (non-zero after a replan).
    pub step_base: usize,
    /// With `--replan`: every program run on the cell and how the loop ended.
    pub replan: Option<replan::Log>,
}

/// `run`: everything up to the physics report.
pub fn run(
    input: &Input,
    opts: &PlanOptions,
    plan_file: Option<&Source>,
    faults: &[sim::Fault],
    progress: &dyn Progress,
) -> Result<Ran, Failure> {
    let lowered = lower_solved(solve_for_sim(input, opts, plan_file, progress)?, progress)?;
    simulate(lowered, input.name(), faults, progress)
}

/// Simulate a lowered program (`name` is the input's name for messages).
pub fn simulate(
    lowered: Lowered,
    name: &str,
    faults: &[sim::Fault],
    progress: &dyn Progress,
) -> Result<Ran, Failure> {
    check_faults(&lowered.program.scene, faults)?;
    progress.phase(Phase::Simulating);
    let name = name.to_string();
    let config = sim::SimConfig::default().with_faults(faults.to_vec());
    let report = sim::run(&lowered.program.script, &lowered.program.scene, config)
        .map_err(|e| Failure::Unusable(format!("{name}: cannot simulate: {e}")))?;
    Ok(Ran {
        lowered,
        report,
        name,
        step_base: 0,
        replan: None,
    })
}

/// `run --replan[=N]`: plan, lower and simulate; on a failed step, recover, observe, plan
/// again from the observed state and run the repaired plan on the same cell, at most
/// `max_replans` times (`replan`). The report judges the whole run.
pub fn run_replanning(
    input: &Input,
    opts: &PlanOptions,
    plan_file: Option<&Source>,
    faults: &[sim::Fault],
    max_replans: usize,
    progress: &dyn Progress,
) -> Result<Ran, Failure> {
    let lowered = lower_solved(solve_for_sim(input, opts, plan_file, progress)?, progress)?;
    simulate_replanning(lowered, input.name(), faults, max_replans, opts, progress)
}

/// `simulate` with the loop of `run_replanning` (the REPL's `:run --replan`); `opts` are the
/// planner's options for each replan.
pub fn simulate_replanning(
    mut lowered: Lowered,
    name: &str,
    faults: &[sim::Fault],
    max_replans: usize,
    opts: &PlanOptions,
    progress: &dyn Progress,
) -> Result<Ran, Failure> {
    check_faults(&lowered.program.scene, faults)?;
    progress.phase(Phase::Simulating);
    let name = name.to_string();
    let config = sim::SimConfig::default().with_faults(faults.to_vec());
    let scene = lowered.program.scene.clone();
    let unusable = |e: String| Failure::Unusable(format!("{name}: cannot simulate: {e}"));
    stdlib::compile(&lowered.program.script, &stdlib::Limits::default())
        .map_err(|e| unusable(format!("the robot program does not compile: {e}")))?;
    let mut cell = sim::Cell::new(&scene, config).map_err(|e| unusable(e.to_string()))?;
    let mut attempts: Vec<replan::Attempt> = Vec::new();
    let mut base = 0;
    let (stop, stopped) = loop {
        cell.step_base = base;
        progress.phase(Phase::Simulating);
        let stopped = sim::run_on(&mut cell, &lowered.program.script, &lowered.program.scene);
        let failure = cell.failure.clone();
        let mut attempt = replan::Attempt {
            lowered: lowered.clone(),
            step_base: base,
            failure: failure.clone(),
            script_line: stopped.as_ref().and_then(|s| s.script_line),
            repair: None,
        };
        let Some(f) = failure else {
            attempts.push(attempt);
            break (None, stopped);
        };
        if attempts.len() >= max_replans {
            attempts.push(attempt);
            break (Some(replan::Stop::Limit(max_replans)), stopped);
        }
        let transient = f.step.is_some_and(|s| cell.transient_fault_in(s));
        let recovery = match cell.recover() {
            Ok(r) => r,
            Err(e) => {
                attempts.push(attempt);
                break (Some(replan::Stop::Recovery(e)), None);
            }
        };
        let (repair, next) = replan::replan(&cell, &attempt, recovery, transient, opts, progress)?;
        attempt.repair = Some(repair);
        attempts.push(attempt);
        match next {
            Ok(l) => {
                base = f
                    .step
                    .map_or(base + lowered.solved.plan.steps.len(), |s| s + 1);
                lowered = l;
                cell.note(&format!(
                    "replan {}: a repaired plan of {} step(s) runs from step {}",
                    attempts.len(),
                    lowered.solved.plan.steps.len(),
                    base + 1
                ));
            }
            Err(stop) => {
                // The run ends failed, at the failure that could not be repaired.
                cell.failure = Some(f);
                break (Some(stop), stopped);
            }
        }
    };
    let cell_failed = cell.failure.is_some();
    let mut report = cell.finish();
    let step_base = attempts.last().map_or(0, |a| a.step_base);
    if let Some(s) = stopped {
        s.apply(&mut report, cell_failed);
        // A script error counts the program's own steps; the report counts the cell's.
        if !cell_failed
            && s.is_script_error()
            && let Some(f) = &mut report.failure
        {
            f.step = f.step.map(|x| x + step_base);
        }
    }
    Ok(Ran {
        lowered: attempts
            .last()
            .map_or(lowered.clone(), |a| a.lowered.clone()),
        report,
        name,
        step_base,
        replan: Some(replan::Log {
            max: max_replans,
            attempts,
            stop,
        }),
    })
}

/// A fault must name an object of the problem of the right kind: a typo is a usage error
/// (exit 2), like a fault of an unknown kind.
pub fn check_faults(scene: &stdlib::SceneSpec, faults: &[sim::Fault]) -> Result<(), Failure> {
    for f in faults {
        let want = match f {
            sim::Fault::Slip(_) | sim::Fault::Missing(_) => stdlib::Kind::Tube,
            sim::Fault::Moved { .. } => stdlib::Kind::Fastener,
        };
        let of_kind = scene.objects.iter().filter(|o| o.kind == want);
        if !scene
            .objects
            .iter()
            .any(|o| o.kind == want && o.name == f.target())
        {
            let names: Vec<&str> = of_kind.map(|o| o.name.as_str()).collect();
            let hint = lang::suggest::did_you_mean(lang::suggest::closest(
                f.target(),
                names.iter().copied(),
            ))
            .map_or(String::new(), |h| format!("; {h}"));
            return Err(Failure::Usage(format!(
                "fault `{f}`: the problem has no {} named `{}` (it has {}){hint}",
                want.as_str(),
                f.target(),
                if names.is_empty() {
                    "none".to_string()
                } else {
                    names.join(", ")
                }
            )));
        }
    }
    Ok(())
}

impl Ran {
    /// `None` when every goal joint was verified.
    pub fn failure(&self) -> Option<Failure> {
        let plan = &self.lowered.solved.plan;
        let task = &self.lowered.solved.task;
        let program = &self.lowered.solved.loaded.program;
        let name = &self.name;
        let Some(f) = &self.report.failure else {
            if self.report.all_verified() {
                return None;
            }
            return Some(Failure::Exec {
                message: format!("{name}: the program ran, but not every goal joint was verified"),
                context: Vec::new(),
                diagnostic: None,
                report: Some(self.report_json()),
            });
        };
        let local = f.step.and_then(|s| s.checked_sub(self.step_base));
        let action = local.and_then(|s| plan.steps.get(s)).map(|ops| {
            ops.iter()
                .map(|&o| {
                    let op = task.op(o);
                    let mut t = format!("({}", program.domain.action(op.action).name);
                    for a in &op.args {
                        t.push(' ');
                        t.push_str(&program.problem.object(*a).name);
                    }
                    t.push(')');
                    t
                })
                .collect::<Vec<_>>()
                .join(" ")
        });
        let mut message = match action {
            Some(a) => format!(
                "{name}: execution failed in plan step {} {a}: {}",
                f.step.map_or(0, |s| s + 1),
                f.reason
            ),
            None => format!("{name}: execution failed at {}: {}", f.command, f.reason),
        };
        let mut context = Vec::new();
        if let Some(log) = &self.replan {
            if let Some(stop) = log
                .stop
                .as_ref()
                .filter(|s| !matches!(s, replan::Stop::Recovery(_)))
            {
                message = format!("{message}; {}", stop.text());
                if let replan::Stop::NoPlan {
                    diagnostic: Some(d),
                    ..
                } = stop
                {
                    return Some(Failure::Exec {
                        message,
                        context: self.joints_made(),
                        diagnostic: Some(d.clone()),
                        report: Some(self.report_json()),
                    });
                }
            }
            context = self.joints_made();
        }
        let mut f = f.clone();
        f.step = local;
        let f = &f;
        let diagnostic = failure_diagnostic(
            program,
            task,
            &self.lowered.program,
            self.report.script_line,
            f,
        )
        .map(|d| (self.lowered.solved.loaded.db.clone(), Box::new(d)));
        Some(Failure::Exec {
            message,
            context,
            diagnostic,
            report: Some(self.report_json()),
        })
    }

    /// The joints the run made (welded and of their goal's type), as context lines.
    pub fn joints_made(&self) -> Vec<String> {
        let made: Vec<&str> = self
            .report
            .goals
            .iter()
            .filter(|g| g.verified)
            .map(|g| g.goal.as_str())
            .collect();
        vec![format!(
            "joints made: {} of {}{}",
            made.len(),
            self.report.goals.len(),
            if made.is_empty() {
                String::new()
            } else {
                format!(" ({})", made.join(", "))
            }
        )]
    }

    /// The exit code of this run.
    pub fn exit_code(&self) -> u8 {
        self.failure().map_or(0, |f| f.exit_code())
    }

    /// The sim report as JSON, steps counted from 1.
    pub fn report_json(&self) -> Value {
        report_json(&self.report)
    }

    /// `run --json`: the report's fields in the envelope, and `error` when it failed.
    pub fn to_json(&self) -> Value {
        let mut body = self.report_json();
        body["planner"] = json!(self.lowered.solved.source);
        body["n_steps"] = json!(self.lowered.solved.plan.steps.len());
        body["n_actions"] = json!(self.lowered.solved.plan.n_actions());
        if let Some(log) = &self.replan {
            body["replan"] = log.to_json();
        }
        match self.failure() {
            Some(f) => {
                let mut v = f.to_json("run");
                if let Value::Object(fields) = body {
                    for (k, val) in fields {
                        v[&k] = val;
                    }
                }
                if let Some(e) = v.get_mut("error").and_then(Value::as_object_mut) {
                    e.remove("report");
                }
                v
            }
            None => json::envelope("run", 0, body),
        }
    }

    /// Tube poses per step for replay (`--trace`), steps counted from 1.
    pub fn trace_json(&self) -> String {
        // The sim's own trace text (its budget and format), renumbered.
        let text = self.report.trace_json();
        match serde_json::from_str::<Value>(&text) {
            Ok(mut v) => {
                json::one_based_steps(&mut v);
                v.to_string()
            }
            Err(_) => text,
        }
    }
}

/// A sim report as JSON with 1-based steps.
pub fn report_json(report: &sim::Report) -> Value {
    let mut v = serde_json::to_value(report).unwrap_or(Value::Null);
    json::one_based_steps(&mut v);
    v
}

/// The failing plan action mapped back through the source map to its `.asm` action (E0801).
pub fn failure_diagnostic(
    program: &lang::model::Program,
    task: &planner::Task,
    lowered: &stdlib::Program,
    script_line: Option<usize>,
    failure: &sim::report::Failure,
) -> Option<lang::Diagnostic> {
    let (step, index) = match script_line.and_then(|l| lowered.source_map.origin(l)) {
        Some(stdlib::Origin::Op { step, index, .. }) => (*step, *index),
        _ => (failure.step?, 0),
    };
    let op = task.op(*lowered.steps.get(step)?.get(index)?);
    let action = program.domain.action(op.action);
    let call = program.fmt_action(op.action, &op.args);
    Some(
        lang::Diagnostic::new(
            codes::E0801,
            format!("execution failed in plan step {}: {call}", step + 1),
            action.name_span,
        )
        .with_label(format!(
            "this action's robot program failed: {}",
            failure.reason
        ))
        .with_hint(
            "run `asmplan lower` to read the program, or `asmplan run --json` for the whole report",
        ),
    )
}
