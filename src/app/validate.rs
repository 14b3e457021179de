//! Use case `validate`: check a plan made elsewhere (IPC format) against a problem, as VAL
//! does: apply its actions in order on the model's state and name the first that fails, its
//! step and the unmet precondition; then the goal. The same check gates `lower --plan` and
//! `run --plan`, which then map the plan onto the grounded task.

use super::failure::Failure;
use super::input::{Input, Loaded, Source, load};
use super::ipc::{self, PlanAction};
use super::json;
use super::plan::{Solved, ground};
use super::progress::{Phase, Progress};
use super::state;
use crate::app::codes;
use lang::Diagnostic;
use serde_json::{Value, json};

/// A plan that solves its problem.
#[derive(Debug, Clone)]
pub struct Valid {
    pub loaded: Loaded,
    pub actions: Vec<PlanAction>,
    /// The plan file's name as shown.
    pub plan_name: String,
}

impl Valid {
    /// `validate --json`.
    pub fn to_json(&self) -> Value {
        json::envelope(
            "validate",
            0,
            json!({
                "valid": true,
                "plan": self.plan_name,
                "n_actions": self.actions.len(),
                "n_goals": self.loaded.program.problem.goal.len(),
            }),
        )
    }

    /// The one-line verdict.
    pub fn summary(&self) -> String {
        let n = self.actions.len();
        format!(
            "{}: valid plan: {n} action{} reach all {} goal literal{}",
            self.plan_name,
            if n == 1 { "" } else { "s" },
            self.loaded.program.problem.goal.len(),
            if self.loaded.program.problem.goal.len() == 1 {
                ""
            } else {
                "s"
            }
        )
    }
}

/// Load `input` and validate `plan` against it.
pub fn validate(input: &Input, plan: &Source) -> Result<Valid, Failure> {
    check_plan(load(input)?, plan)
}

/// Validate `plan` against a loaded problem (the plan text is added to its sources).
pub fn check_plan(mut loaded: Loaded, plan: &Source) -> Result<Valid, Failure> {
    let file = loaded.db.add(plan.name.clone(), plan.text.clone());
    let program = &loaded.program;
    let actions = match ipc::read(program, file, &plan.text) {
        Ok(a) => a,
        Err(diagnostics) => {
            return Err(Failure::Input {
                db: loaded.db,
                diagnostics,
            });
        }
    };
    let mut world = state::initial(program);
    for (i, a) in actions.iter().enumerate() {
        let action = program.domain.action(a.action);
        let why = state::blockers(program, action, &a.args, &world);
        if let Some(first) = why.first() {
            let call = program.fmt_action(a.action, &a.args);
            let mut d = Diagnostic::new(
                codes::E0903,
                format!("plan step {}: {call} is not applicable", i + 1),
                a.span,
            )
            .with_label(first.clone());
            if why.len() > 1 {
                d = d.with_hint(format!("also: {}", why[1..].join("; ")));
            }
            return Err(Failure::PlanInvalid {
                db: loaded.db,
                diagnostic: Box::new(d),
                step: Some(i + 1),
                action: Some(a.text.clone()),
                reason: format!("{}: plan step {} {}: {first}", plan.name, i + 1, a.text),
            });
        }
        state::apply(action, &a.args, &mut world);
    }
    let unmet: Vec<String> = program
        .problem
        .goal
        .iter()
        .filter(|g| !state::holds(g, &world))
        .map(|g| {
            format!(
                "{}{}",
                if g.positive { "" } else { "!" },
                program.fmt_atom(g.atom.pred, &g.atom.args)
            )
        })
        .collect();
    if let Some(first) = program
        .problem
        .goal
        .iter()
        .find(|g| !state::holds(g, &world))
    {
        let d = Diagnostic::new(
            codes::E0904,
            format!("the plan ends with {} goal literal(s) unmet", unmet.len()),
            first.atom.span,
        )
        .with_label(format!("{} does not hold after the last step", unmet[0]))
        .with_hint(format!("unmet: {}", unmet.join(", ")));
        return Err(Failure::PlanInvalid {
            db: loaded.db,
            diagnostic: Box::new(d),
            step: None,
            action: None,
            reason: format!(
                "{}: the goal is not reached: {} unmet",
                plan.name,
                unmet.join(", ")
            ),
        });
    }
    Ok(Valid {
        loaded,
        actions,
        plan_name: plan.name.clone(),
    })
}

/// A validated plan mapped onto the grounded task, one action per step, for lowering.
pub fn solved_from_plan(
    loaded: Loaded,
    plan: &Source,
    progress: &dyn Progress,
) -> Result<Solved, Failure> {
    progress.phase(Phase::Validating);
    let valid = check_plan(loaded, plan)?;
    progress.phase(Phase::Grounding);
    let opts = super::options::PlanOptions::default();
    let task = ground(&valid.loaded, &opts.to_planner()?, &opts)?;
    let index: std::collections::HashMap<
        (lang::model::ActionId, &[lang::model::ObjectId]),
        planner::OpId,
    > = task
        .ops
        .iter()
        .enumerate()
        .map(|(i, op)| ((op.action, op.args.as_slice()), planner::OpId(i as u32)))
        .collect();
    let mut steps = Vec::new();
    for (i, a) in valid.actions.iter().enumerate() {
        match index.get(&(a.action, a.args.as_slice())) {
            Some(&op) => steps.push(vec![op]),
            None => {
                return Err(Failure::Unusable(format!(
                    "{}: plan step {} {}: grounding dropped this action as irrelevant to the goal, so it has no robot program; remove it from the plan",
                    plan.name,
                    i + 1,
                    a.text
                )));
            }
        }
    }
    let plan_ = planner::Plan { steps };
    planner::validate(&task, &plan_).map_err(|e| {
        Failure::Internal(format!(
            "the plan is valid on the model but not on the grounded task: {e}"
        ))
    })?;
    let stats = planner::Stats {
        facts: task.facts.len(),
        ops: task.ops.len(),
        ..planner::Stats::default()
    };
    Ok(Solved {
        loaded: valid.loaded,
        task,
        plan: plan_,
        source: format!("plan file {}", plan.name),
        optimal: false,
        stats,
    })
}
