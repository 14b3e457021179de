//! The symbolic world of a problem: a state as a set of ground atoms, applying an action, and
//! the tests that explain why an action is or is not applicable. Works on the model, not the
//! grounded task, so that it is an independent view of what the planner assumes: the REPL steps
//! through plans with it and `validate` checks plans made elsewhere with it.

use lang::model::{Action, Condition, GroundAtom, ObjectId, PredId, Program, Term};
use std::collections::BTreeSet;

pub type Atom = (PredId, Vec<ObjectId>);
pub type State = BTreeSet<Atom>;

/// The state a problem's `init` describes.
pub fn initial(program: &Program) -> State {
    program
        .problem
        .init
        .iter()
        .map(|a| (a.pred, a.args.clone()))
        .collect()
}

/// A copy of `program` whose init is `state` (spans of unchanged atoms kept).
pub fn with_state(program: &Program, state: &State) -> Program {
    let mut p = program.clone();
    let old = std::mem::take(&mut p.problem.init);
    p.problem.init = state
        .iter()
        .map(|(pred, args)| {
            let span = old
                .iter()
                .find(|a| a.pred == *pred && a.args == *args)
                .map(|a| a.span)
                .unwrap_or(program.problem.span);
            GroundAtom {
                pred: *pred,
                args: args.clone(),
                span,
            }
        })
        .collect();
    p
}

fn bind(term: Term, args: &[ObjectId]) -> Option<ObjectId> {
    match term {
        Term::Param(i) => args.get(i as usize).copied(),
        Term::Object(o) => Some(o),
    }
}

/// Why `action(args)` cannot be applied in `state`: one line per failed condition (empty: applicable).
pub fn blockers(
    program: &Program,
    action: &Action,
    args: &[ObjectId],
    state: &State,
) -> Vec<String> {
    let mut out = Vec::new();
    for (param, &arg) in action.params.iter().zip(args) {
        let oty = program.problem.object(arg).ty;
        if !program.domain.is_subtype(oty, param.ty) {
            out.push(format!(
                "`{}` is a {}, but parameter `{}` takes a {}",
                program.problem.object(arg).name,
                program.domain.ty(oty).name,
                param.name,
                program.domain.ty(param.ty).name
            ));
        }
    }
    for cond in &action.pre {
        match cond {
            Condition::Lit(lit) => {
                let Some(ground): Option<Vec<ObjectId>> =
                    lit.atom.args.iter().map(|&t| bind(t, args)).collect()
                else {
                    continue;
                };
                let holds = state.contains(&(lit.atom.pred, ground.clone()));
                if holds != lit.positive {
                    let atom = program.fmt_atom(lit.atom.pred, &ground);
                    out.push(if lit.positive {
                        format!("needs {atom}, which does not hold")
                    } else {
                        format!("needs !{atom}, but {atom} holds")
                    });
                }
            }
            Condition::Eq { a, b, equal, .. } => {
                let (Some(x), Some(y)) = (bind(*a, args), bind(*b, args)) else {
                    continue;
                };
                if (x == y) != *equal {
                    let (nx, ny) = (
                        &program.problem.object(x).name,
                        &program.problem.object(y).name,
                    );
                    out.push(if *equal {
                        format!("needs {nx} == {ny}")
                    } else {
                        format!("needs {nx} != {ny}, but both are `{nx}`")
                    });
                }
            }
        }
    }
    out
}

/// Apply `action(args)`'s effects (delete then add).
pub fn apply(action: &Action, args: &[ObjectId], state: &mut State) {
    let ground = |lit: &lang::model::Literal| -> Option<Atom> {
        let g: Option<Vec<ObjectId>> = lit.atom.args.iter().map(|&t| bind(t, args)).collect();
        g.map(|g| (lit.atom.pred, g))
    };
    for lit in action.eff.iter().filter(|l| !l.positive) {
        if let Some(a) = ground(lit) {
            state.remove(&a);
        }
    }
    for lit in action.eff.iter().filter(|l| l.positive) {
        if let Some(a) = ground(lit) {
            state.insert(a);
        }
    }
}

/// Does the ground literal hold in `state`?
pub fn holds(lit: &lang::model::GroundLiteral, state: &State) -> bool {
    state.contains(&(lit.atom.pred, lit.atom.args.clone())) == lit.positive
}
