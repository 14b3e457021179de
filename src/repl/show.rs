//! Text views of a REPL session: the domain, the objects, the state, the goal, the plan.

use super::planned::Planned;
use crate::app::state::{State, holds};
use lang::model::{Condition, GroundLiteral, Program, Term};

pub fn domain(p: &Program) -> String {
    let d = &p.domain;
    let mut out = vec![format!("domain {}", d.name)];
    let types: Vec<String> = d
        .types
        .iter()
        .skip(1)
        .map(|t| match t.parents.first() {
            Some(&parent) if parent.0 != 0 => format!("{}: {}", t.name, d.ty(parent).name),
            _ => t.name.clone(),
        })
        .collect();
    out.push(format!("  types: {}", types.join(", ")));
    for pred in &d.preds {
        let tys: Vec<&str> = pred.params.iter().map(|&t| d.ty(t).name.as_str()).collect();
        out.push(format!("  pred {}({})", pred.name, tys.join(", ")));
    }
    for a in &d.actions {
        let params: Vec<String> = a
            .params
            .iter()
            .map(|q| format!("{}: {}", q.name, d.ty(q.ty).name))
            .collect();
        out.push(format!("  action {}({})", a.name, params.join(", ")));
        let term = |t: &Term| match t {
            Term::Param(i) => a
                .params
                .get(*i as usize)
                .map_or("?".to_string(), |q| q.name.clone()),
            Term::Object(o) => p.problem.object(*o).name.clone(),
        };
        let lit = |positive: bool, atom: &lang::model::Atom| {
            let args: Vec<String> = atom.args.iter().map(term).collect();
            format!(
                "{}{}({})",
                if positive { "" } else { "!" },
                d.pred(atom.pred).name,
                args.join(", ")
            )
        };
        if !a.uses.is_empty() {
            let uses: Vec<String> = a.uses.iter().map(|&i| term(&Term::Param(i))).collect();
            out.push(format!("    uses {}", uses.join(", ")));
        }
        let pre: Vec<String> = a
            .pre
            .iter()
            .map(|c| match c {
                Condition::Lit(l) => lit(l.positive, &l.atom),
                Condition::Eq {
                    a: x, b: y, equal, ..
                } => format!(
                    "{} {} {}",
                    term(x),
                    if *equal { "==" } else { "!=" },
                    term(y)
                ),
            })
            .collect();
        if !pre.is_empty() {
            out.push(format!("    pre {}", pre.join(", ")));
        }
        let eff: Vec<String> = a.eff.iter().map(|l| lit(l.positive, &l.atom)).collect();
        out.push(format!("    eff {}", eff.join(", ")));
    }
    out.join("\n")
}

pub fn objects(p: &Program) -> String {
    let mut out = Vec::new();
    for o in &p.problem.objects {
        let attrs: Vec<String> = o
            .attrs
            .iter()
            .map(|(k, (v, _))| match v {
                lang::model::Value::Number(n) => format!("{k}: {n}"),
                lang::model::Value::List(l) => {
                    let items: Vec<String> = l.iter().map(|x| x.to_string()).collect();
                    format!("{k}: [{}]", items.join(", "))
                }
            })
            .collect();
        let attrs = if attrs.is_empty() {
            String::new()
        } else {
            format!(" {{ {} }}", attrs.join(", "))
        };
        out.push(format!("  {}: {}{attrs}", o.name, p.domain.ty(o.ty).name));
    }
    format!("{} objects\n{}", p.problem.objects.len(), out.join("\n"))
}

pub fn unmet(_p: &Program, goal: &[GroundLiteral], state: &State) -> usize {
    goal.iter().filter(|l| !holds(l, state)).count()
}

pub fn state(p: &Program, state: &State, goal: &[GroundLiteral]) -> String {
    let mut out = vec![format!("{} facts true", state.len())];
    out.extend(
        state
            .iter()
            .map(|(pred, args)| format!("  {}", p.fmt_atom(*pred, args))),
    );
    out.push(format!(
        "goal: {} of {} literals met",
        goal.len() - unmet(p, goal, state),
        goal.len()
    ));
    out.join("\n")
}

pub fn goal(p: &Program, goal: &[GroundLiteral], state: &State) -> String {
    let mut out = vec![format!("{} goal literals", goal.len())];
    for l in goal {
        let mark = if holds(l, state) { "[x]" } else { "[ ]" };
        out.push(format!(
            "  {mark} {}{}",
            if l.positive { "" } else { "!" },
            p.fmt_atom(l.atom.pred, &l.atom.args)
        ));
    }
    out.join("\n")
}

pub fn plan(planned: &Planned) -> String {
    let mut out = vec![planned.summary.clone()];
    for (i, step) in planned.plan.steps.iter().enumerate() {
        let done = if i < planned.history.len() { "*" } else { " " };
        let names: Vec<String> = step
            .iter()
            .map(|&op| {
                let o = planned.task.op(op);
                planned.program.fmt_action(o.action, &o.args)
            })
            .collect();
        out.push(format!("{done}{:>4}  {}", i + 1, names.join("  |  ")));
    }
    out.join("\n")
}
