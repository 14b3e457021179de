//! `run --replan[=N]`: closing the loop. When a step fails in the cell, the cell recovers (its
//! arms let go, put back what they hold, lift clear), the sandbox observes what is there from
//! the physics, the observed state becomes the problem's initial state (as facts of the
//! domain: static facts kept, the observed predicates replaced, other fluents taken from the
//! plan's expectation and said so), the failed action is excluded unless a one-shot fault
//! caused it, arms still holding a tube are left out, and `planner::solve` plans again to the
//! goals. The repaired plan is validated, lowered and run on the same cell. At most N times.

use crate::app::failure::Failure;
use crate::app::input::Loaded;
use crate::app::lower::{Lowered, lower_solved};
use crate::app::options::PlanOptions;
use crate::app::plan::{Solved, ground, limit_report};
use crate::app::progress::{Phase, Progress};
use lang::model::{GroundAtom, ObjectId, PredId, Program};
use serde_json::{Value, json};
use std::collections::BTreeSet;

/// What was observed after a failure and what the replanner made of it.
#[derive(Debug, Clone)]
pub struct Repair {
    /// The recovery motions, one line per arm.
    pub recovery: Vec<String>,
    pub observed: sim::Observation,
    /// The observed facts (`pred(a, b)`, sorted).
    pub facts: Vec<String>,
    /// Expected by the plan after the failed step, not observed.
    pub missing: Vec<String>,
    /// Observed, not expected.
    pub unexpected: Vec<String>,
    /// Fluents the sandbox does not observe, taken from the plan's expectation.
    pub assumed: Vec<String>,
    /// What the replanner may not use, and why.
    pub excluded: Vec<String>,
}

/// One program run on the cell.
#[derive(Debug, Clone)]
pub struct Attempt {
    pub lowered: Lowered,
    /// The cell's number (0-based) of this program's first step.
    pub step_base: usize,
    pub failure: Option<sim::report::Failure>,
    pub script_line: Option<usize>,
    /// After a failure that was replanned from: the observation.
    pub repair: Option<Repair>,
}

/// Why the loop stopped short of a verified run.
#[derive(Debug, Clone)]
pub enum Stop {
    /// N replans were made and the last program failed too.
    Limit(usize),
    /// The recovery itself failed (a recovery motion's failure, or the engine had panicked).
    Recovery(sim::RecoveryError),
    /// The planner proved there is no plan from the observed state.
    NoPlan {
        reason: String,
        diagnostic: Option<(lang::SourceDb, Box<lang::Diagnostic>)>,
    },
    /// A planner limit stopped the replanning.
    PlannerLimit(String),
}

impl Stop {
    pub fn text(&self) -> String {
        match self {
            Stop::Limit(n) => format!(
                "gave up after {n} replan{}: the last repaired plan failed too",
                if *n == 1 { "" } else { "s" }
            ),
            Stop::Recovery(e) => format!("the recovery failed: {e}"),
            Stop::NoPlan { reason, .. } => {
                format!("no plan from the observed state: {reason}")
            }
            Stop::PlannerLimit(e) => format!("replanning stopped at a limit: {e}"),
        }
    }
}

/// The whole loop: every program run and how it stopped.
#[derive(Debug, Clone)]
pub struct Log {
    pub max: usize,
    pub attempts: Vec<Attempt>,
    pub stop: Option<Stop>,
}

fn pred_name(program: &Program, p: PredId) -> &str {
    &program.domain.pred(p).name
}

fn fact_text(program: &Program, pred: PredId, args: &[ObjectId]) -> String {
    let a: Vec<&str> = args
        .iter()
        .map(|o| program.problem.object(*o).name.as_str())
        .collect();
    format!("{}({})", pred_name(program, pred), a.join(", "))
}

/// The state the plan expected when step `last` (0-based, of its own plan) had ended, as
/// (pred, args) pairs; `None` for `last`: the initial state.
fn expected_after(solved: &Solved, last: Option<usize>) -> Vec<(PredId, Vec<ObjectId>)> {
    let task = &solved.task;
    let mut state: BTreeSet<planner::FactId> = task.init.iter().copied().collect();
    if let Some(last) = last {
        for step in solved.plan.steps.iter().take(last + 1) {
            for &o in step {
                for d in &task.op(o).del {
                    state.remove(d);
                }
            }
            for &o in step {
                state.extend(task.op(o).add.iter().copied());
            }
        }
    }
    state
        .into_iter()
        .map(|f| task.fact(f))
        .filter(|f| !f.negated)
        .map(|f| (f.pred, f.args.clone()))
        .collect()
}

/// The action (schema and arguments) of the op whose call is at `line` of the program.
fn op_at(lowered: &Lowered, line: Option<usize>) -> Option<(lang::model::ActionId, Vec<ObjectId>)> {
    let origin = lowered.program.source_map.origin(line?)?;
    let stdlib::Origin::Op { step, index, .. } = origin else {
        return None;
    };
    let op = lowered
        .solved
        .task
        .op(*lowered.program.steps.get(*step)?.get(*index)?);
    Some((op.action, op.args.clone()))
}

/// Plan again from what the cell shows. `Ok(Err(stop))` when no repaired plan can be made.
pub fn replan(
    cell: &sim::Cell,
    failed: &Attempt,
    recovery: Vec<String>,
    transient: bool,
    opts: &PlanOptions,
    progress: &dyn Progress,
) -> Result<(Repair, Result<Lowered, Stop>), Failure> {
    let solved = &failed.lowered.solved;
    let program = &solved.loaded.program;
    let scene = &failed.lowered.program.scene;
    let obs = cell.observe();
    let observed_pred = |p: PredId| sim::OBSERVED_PREDS.contains(&pred_name(program, p));
    let fluent: BTreeSet<PredId> = program
        .domain
        .actions
        .iter()
        .flat_map(|a| a.eff.iter().map(|l| l.atom.pred))
        .collect();
    let local = failed
        .failure
        .as_ref()
        .and_then(|f| f.step)
        .map(|s| s.saturating_sub(failed.step_base));
    let expected = expected_after(solved, local);
    let expected_text: BTreeSet<String> = expected
        .iter()
        .filter(|(p, _)| observed_pred(*p))
        .map(|(p, a)| fact_text(program, *p, a))
        .collect();
    let facts = obs.fact_texts(scene);
    let seen: BTreeSet<String> = facts.iter().cloned().collect();

    // The new initial state: static facts as given, observed predicates as seen, other
    // fluents as the plan expected them.
    let span = program.problem.span;
    let mut init: Vec<GroundAtom> = program
        .problem
        .init
        .iter()
        .filter(|a| !fluent.contains(&a.pred) && !observed_pred(a.pred))
        .cloned()
        .collect();
    let mut assumed = Vec::new();
    for (p, args) in &expected {
        if fluent.contains(p) && !observed_pred(*p) {
            assumed.push(fact_text(program, *p, args));
            init.push(GroundAtom {
                pred: *p,
                args: args.clone(),
                span,
            });
        }
    }
    for f in &obs.facts {
        let Some(i) = program.domain.preds.iter().position(|p| p.name == f.pred) else {
            continue;
        };
        init.push(GroundAtom {
            pred: PredId(i as u32),
            args: f.args.iter().map(|h| ObjectId(h.0)).collect(),
            span,
        });
    }
    let mut program2 = program.clone();
    program2.problem.init = init;
    let loaded = Loaded {
        db: solved.loaded.db.clone(),
        program: program2,
        warnings: Vec::new(),
    };

    // What may not be used.
    let mut excluded = Vec::new();
    let failed_op = op_at(&failed.lowered, failed.script_line);
    if let Some((a, args)) = &failed_op {
        let shown = program.fmt_action(*a, args);
        if transient {
            excluded.push(format!(
                "nothing of {shown}: a one-shot fault made it fail, it may be tried again"
            ));
        } else {
            excluded.push(format!(
                "{shown}: it failed, and the sandbox is deterministic (it would fail again)"
            ));
        }
    }
    let busy: Vec<ObjectId> = obs
        .arms
        .iter()
        .filter(|a| a.holding.is_some())
        .filter_map(|a| {
            program
                .problem
                .objects
                .iter()
                .position(|o| o.name == a.name)
        })
        .map(|i| ObjectId(i as u32))
        .collect();
    for a in &obs.arms {
        if let Some(t) = &a.holding {
            excluded.push(format!(
                "robot `{}`: it still holds `{t}` (no action of the domain starts from a gripper)",
                a.name
            ));
        }
    }
    for f in &obs.fasteners {
        if !f.usable {
            excluded.push(format!(
                "fastener `{}`: it stands {:.1} mm from where the program believes",
                f.name, f.displaced_mm
            ));
        }
    }
    for t in &obs.tubes {
        match &t.seen {
            sim::Seen::Loose => excluded.push(format!(
                "tube `{}`: it lies loose at ({:.0}, {:.0}), where no action picks from",
                t.name, t.centre[0], t.centre[1]
            )),
            sim::Seen::Missing => {
                excluded.push(format!("tube `{}`: it is not in the cell", t.name))
            }
            sim::Seen::DisplacedFastener(f) => excluded.push(format!(
                "tube `{}`: it lies in displaced fastener `{f}`",
                t.name
            )),
            sim::Seen::Container(_) | sim::Seen::Fastener(_) | sim::Seen::Gripper(_) => {}
        }
    }
    let repair = Repair {
        recovery,
        facts,
        missing: expected_text.difference(&seen).cloned().collect(),
        unexpected: seen.difference(&expected_text).cloned().collect(),
        assumed,
        excluded,
        observed: obs,
    };

    let popts = opts.to_planner()?;
    progress.phase(Phase::Grounding);
    let mut task = match ground(&loaded, &popts, opts) {
        Ok(t) => t,
        Err(Failure::Limit(e)) => return Ok((repair, Err(Stop::PlannerLimit(e)))),
        Err(e) => return Err(e),
    };
    task.ops.retain(|o| {
        let same = failed_op
            .as_ref()
            .is_some_and(|(a, args)| !transient && o.action == *a && &o.args == args);
        !same && !o.args.iter().any(|x| busy.contains(x))
    });
    progress.phase(Phase::Searching);
    let outcome = planner::solve(&task, &popts);
    let stats = outcome.stats().clone();
    let stop = match outcome {
        planner::Outcome::Solved {
            plan,
            engine,
            optimal,
            ..
        } => {
            planner::validate(&task, &plan).map_err(|e| {
                Failure::Internal(format!("the repaired plan does not validate: {e}"))
            })?;
            let solved = Solved {
                loaded,
                task,
                plan,
                source: engine.name().to_string(),
                optimal,
                stats,
            };
            return Ok((repair, Ok(lower_solved(solved, progress)?)));
        }
        planner::Outcome::Unsolvable { why, .. } => Stop::NoPlan {
            reason: planner::render_why(&loaded.program, &task, &why),
            diagnostic: Some((
                loaded.db.clone(),
                Box::new(planner::outcome_diagnostic(&loaded.program, &task, &why)),
            )),
        },
        planner::Outcome::LimitReached { limit, .. } => {
            Stop::PlannerLimit(limit_report(&limit, &stats, opts))
        }
    };
    Ok((repair, Err(stop)))
}

/// A plan's steps as text, 1-based from `base + 1`.
fn steps_text(lowered: &Lowered, base: usize) -> Vec<String> {
    let program = &lowered.solved.loaded.program;
    let task = &lowered.solved.task;
    lowered
        .solved
        .plan
        .steps
        .iter()
        .enumerate()
        .map(|(i, ops)| {
            let acts: Vec<String> = ops
                .iter()
                .map(|&o| {
                    let op = task.op(o);
                    program.fmt_action(op.action, &op.args)
                })
                .collect();
            format!("{}: {}", base + i + 1, acts.join(", "))
        })
        .collect()
}

fn one_based(f: &sim::report::Failure) -> Value {
    let mut v = serde_json::to_value(f).unwrap_or(Value::Null);
    if let Some(s) = f.step {
        v["step"] = json!(s + 1);
    }
    v
}

impl Log {
    /// The loop for `--json`: every plan (steps numbered as the cell ran them), each failure,
    /// each observation diffed against the plan's expectation, and why it stopped.
    pub fn to_json(&self) -> Value {
        let attempts: Vec<Value> = self
            .attempts
            .iter()
            .map(|a| {
                let repair = a.repair.as_ref().map(|r| {
                    json!({
                        "recovery": r.recovery,
                        "observed": r.observed,
                        "facts": r.facts,
                        "missing": r.missing,
                        "unexpected": r.unexpected,
                        "assumed": r.assumed,
                        "excluded": r.excluded,
                    })
                });
                json!({
                    "planner": a.lowered.solved.source,
                    "first_step": a.step_base + 1,
                    "steps": steps_text(&a.lowered, a.step_base),
                    "failure": a.failure.as_ref().map(one_based),
                    "repair": repair,
                })
            })
            .collect();
        json!({
            "max_replans": self.max,
            "replans": self.attempts.len().saturating_sub(1),
            "attempts": attempts,
            "stopped": self.stop.as_ref().map(Stop::text),
        })
    }

    /// The loop for people.
    pub fn text(&self) -> String {
        let mut s = format!(
            "\nreplanning (at most {} replan{}):\n",
            self.max,
            if self.max == 1 { "" } else { "s" }
        );
        for (k, a) in self.attempts.iter().enumerate() {
            let what = if k == 0 {
                "original plan".to_string()
            } else {
                format!("repaired plan {k}")
            };
            s.push_str(&format!(
                "{what} ({}, {} step{}, run as steps {}–{}):\n",
                a.lowered.solved.source,
                a.lowered.solved.plan.steps.len(),
                if a.lowered.solved.plan.steps.len() == 1 {
                    ""
                } else {
                    "s"
                },
                a.step_base + 1,
                a.step_base + a.lowered.solved.plan.steps.len()
            ));
            for l in steps_text(&a.lowered, a.step_base) {
                s.push_str(&format!("  {l}\n"));
            }
            if let Some(f) = &a.failure {
                s.push_str(&format!("  failed: {f}\n"));
            }
            if let Some(r) = &a.repair {
                for l in &r.recovery {
                    s.push_str(&format!("  recovery: {l}\n"));
                }
                s.push_str(
                    "  observed state (from the physics), against the plan's expectation:\n",
                );
                for f in &r.facts {
                    let mark = if r.unexpected.contains(f) { "+" } else { " " };
                    s.push_str(&format!("   {mark} {f}\n"));
                }
                for f in &r.missing {
                    s.push_str(&format!("   - {f}\n"));
                }
                for f in &r.assumed {
                    s.push_str(&format!("   ? {f} (not observed: as the plan expected)\n"));
                }
                for e in &r.excluded {
                    s.push_str(&format!("  excluded: {e}\n"));
                }
            }
        }
        if let Some(stop) = &self.stop {
            s.push_str(&format!("stopped: {}\n", stop.text()));
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_recovery_reads_as_before() {
        let panicked = Stop::Recovery(sim::RecoveryError::EnginePanicked);
        assert_eq!(
            panicked.text(),
            "the recovery failed: the physics engine panicked: nothing more can be simulated"
        );
        let first = sim::report::Failure::new(
            Some(1),
            "pick_and_place(arm, tray, f2, t2)",
            2.5,
            sim::Cause::TubeMissing { tube: "t2".into() },
            Some("arm".into()),
        );
        let failure = sim::report::Failure::new(
            None,
            "recovery(arm): opens its fingers and lifts clear",
            3.0,
            sim::Cause::StepBound { max_steps: 10 },
            Some("arm".into()),
        )
        .recovering(first);
        let words = failure.to_string();
        let stop = Stop::Recovery(sim::RecoveryError::Failed {
            failure: Box::new(failure),
        });
        assert_eq!(stop.text(), format!("the recovery failed: {words}"));
        assert!(
            stop.text().starts_with(
                "the recovery failed: recovery(arm): opens its fingers and lifts clear (t = 3.00 s): \
                 the run exceeded its bound of 10 physics steps (recovering from: step 2"
            ),
            "{}",
            stop.text()
        );
        let Stop::Recovery(e) = &stop else {
            unreachable!()
        };
        assert!(matches!(
            e.failure().map(|f| &f.cause),
            Some(sim::Cause::StepBound { max_steps: 10 })
        ));
    }
}
