//! Numbers on the way out to PDDL: what `derive` rules and numeric conditions decide is
//! written as plain STRIPS, so another planner gets the same task. The facts the rules derive
//! join `:init` (the same facts the planner adds: `derived_facts` is its enumeration too), and
//! an action's numeric conditions become one static predicate over the parameters they read,
//! `(<action>-numeric-ok ?x …)`, added to its precondition and listed in `:init` for every
//! binding of those parameters where the conditions hold. Attributes never change, so this is
//! exact.

use std::borrow::Cow;
use std::collections::HashSet;

use crate::eval::{AttrTable, RuleEval, holds};
use crate::model::{
    Atom, Condition, Expr, GroundAtom, Literal, ObjectId, PredId, Predicate, Program, Term,
};

/// Every fact the `derive` rules make true that `init` does not already hold, in rule order
/// and, within a rule, in the order of its head's objects.
pub fn derived_facts(program: &Program) -> Vec<GroundAtom> {
    if program.domain.rules.is_empty() {
        return Vec::new();
    }
    let table = AttrTable::new(program);
    let objects = &program.problem.objects;
    let mut have: HashSet<(u32, Vec<ObjectId>)> = program
        .problem
        .init
        .iter()
        .map(|a| (a.pred.0, a.args.clone()))
        .collect();
    let mut added = Vec::new();
    for rule in &program.domain.rules {
        let eval = RuleEval::new(rule, &program.domain, objects, &table);
        let domains: Vec<Vec<ObjectId>> = rule.params[..rule.head.min(rule.params.len())]
            .iter()
            .map(|p| program.objects_of(p.ty))
            .collect();
        for head in tuples(&domains) {
            if eval.holds(&head, &table) && have.insert((rule.pred.0, head.clone())) {
                added.push(GroundAtom {
                    pred: rule.pred,
                    args: head,
                    span: rule.span,
                });
            }
        }
    }
    added
}

/// Every tuple of one object from each domain, odometer order; none if a domain is empty.
fn tuples(domains: &[Vec<ObjectId>]) -> impl Iterator<Item = Vec<ObjectId>> + '_ {
    let mut at = vec![0usize; domains.len()];
    let mut done = domains.iter().any(Vec::is_empty);
    std::iter::from_fn(move || {
        if done {
            return None;
        }
        let tuple: Vec<ObjectId> = at.iter().zip(domains).map(|(&i, d)| d[i]).collect();
        done = true;
        for k in (0..domains.len()).rev() {
            at[k] += 1;
            if at[k] < domains[k].len() {
                done = false;
                break;
            }
            at[k] = 0;
        }
        Some(tuple)
    })
}

/// The parameters a numeric condition reads, in order.
fn params_read(e: &Expr, out: &mut Vec<u32>) {
    let mut term = |t: &Term| {
        if let Term::Param(i) = *t
            && !out.contains(&i)
        {
            out.push(i);
        }
    };
    match e {
        Expr::Number(_) => {}
        Expr::Attr(t, _) => term(t),
        Expr::Same(a, b, _) => {
            term(a);
            term(b);
        }
        Expr::List(items) | Expr::Call(_, items) => {
            for x in items {
                params_read(x, out);
            }
        }
        Expr::Index(x, _) | Expr::Neg(x) | Expr::Not(x) => params_read(x, out),
        Expr::Binary(_, a, b) => {
            params_read(a, out);
            params_read(b, out);
        }
        Expr::Compare(_, a, b, t) => {
            params_read(a, out);
            params_read(b, out);
            if let Some(t) = t {
                params_read(t, out);
            }
        }
    }
}

/// The program as plain STRIPS: derived facts in `init`, rules gone, each action's numeric
/// conditions replaced by its `-numeric-ok` predicate and that predicate's true facts.
/// Borrowed unchanged when there is nothing numeric.
pub fn as_strips(program: &Program) -> Cow<'_, Program> {
    let numeric = program.domain.actions.iter().any(|a| !a.num_pre.is_empty());
    if program.domain.rules.is_empty() && !numeric {
        return Cow::Borrowed(program);
    }
    let mut out = program.clone();
    out.problem.init.extend(derived_facts(program));
    out.domain.rules.clear();
    let table = AttrTable::new(program);
    for ai in 0..out.domain.actions.len() {
        let action = &program.domain.actions[ai];
        if action.num_pre.is_empty() {
            continue;
        }
        let mut read = Vec::new();
        for c in &action.num_pre {
            params_read(&c.expr, &mut read);
        }
        read.sort_unstable();
        let pred = PredId(out.domain.preds.len() as u32);
        out.domain.preds.push(Predicate {
            name: format!("{}-numeric-ok", action.name),
            param_names: Vec::new(),
            params: read.iter().map(|&i| action.params[i as usize].ty).collect(),
            span: action.span,
        });
        let domains: Vec<Vec<ObjectId>> = read
            .iter()
            .map(|&i| program.objects_of(action.params[i as usize].ty))
            .collect();
        let mut binding = vec![ObjectId(u32::MAX); action.params.len()];
        for tuple in tuples(&domains) {
            for (&i, &o) in read.iter().zip(&tuple) {
                binding[i as usize] = o;
            }
            if action
                .num_pre
                .iter()
                .all(|c| holds(&c.expr, &binding, &table))
            {
                out.problem.init.push(GroundAtom {
                    pred,
                    args: tuple,
                    span: action.span,
                });
            }
        }
        let a = &mut out.domain.actions[ai];
        a.pre.push(Condition::Lit(Literal {
            positive: true,
            atom: Atom {
                pred,
                args: read.iter().map(|&i| Term::Param(i)).collect(),
                span: a.span,
            },
        }));
        a.num_pre.clear();
    }
    Cow::Owned(out)
}
