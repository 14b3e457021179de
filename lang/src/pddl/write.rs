//! Write a model as a PDDL domain and problem (STRIPS, with `:typing`, `:negative-preconditions`
//! and `:equality` declared only when used). Names are lower-cased and made valid and unique
//! per kind; `uses` resources become `; asmplan: uses ?r` comments, which other planners
//! ignore (sequential plans need no encoding of them) and `pddl::read` turns back into `uses`.
//! `do` blocks and object attributes have no PDDL meaning and are not written; what attributes
//! decide (derived facts, numeric conditions) is written as STRIPS facts (`pddl/numeric.rs`).

use crate::model::{ActionId, Condition, Literal, ObjectId, Program, Term, TypeId};
use std::collections::BTreeSet;
use std::fmt::Write as _;

/// The domain text and the problem text.
pub fn write(program: &Program) -> (String, String) {
    // Derived facts and numeric conditions as plain STRIPS (pddl/numeric.rs).
    let program = &*super::numeric::as_strips(program);
    let names = Names::new(program);
    (domain(program, &names), problem(program, &names))
}

const RESERVED: &[&str] = &[
    "and",
    "or",
    "not",
    "imply",
    "exists",
    "forall",
    "when",
    "either",
    "define",
    "domain",
    "problem",
    "object",
    "number",
    "increase",
    "decrease",
    "assign",
    "preference",
];

/// PDDL names for every model name, unique within each kind: the names `write` uses, so that
/// a plan written with them (`plan_line`) matches the exported domain and problem.
pub struct Names {
    types: Vec<String>,
    preds: Vec<String>,
    actions: Vec<String>,
    objects: Vec<String>,
}

impl Names {
    /// The PDDL name of an action (as `write` writes it).
    pub fn action(&self, id: ActionId) -> &str {
        self.actions.get(id.idx()).map_or("", String::as_str)
    }

    fn pred(&self, id: crate::model::PredId) -> &str {
        self.preds.get(id.idx()).map_or("", String::as_str)
    }

    fn ty(&self, id: TypeId) -> &str {
        self.types.get(id.idx()).map_or("object", String::as_str)
    }

    /// The PDDL name of an object (as `write` writes it).
    pub fn object(&self, id: ObjectId) -> &str {
        self.objects.get(id.idx()).map_or("", String::as_str)
    }

    /// One step of a plan in IPC format: `(action arg …)`, with the names `write` uses.
    pub fn plan_line(&self, action: ActionId, args: &[ObjectId]) -> String {
        let mut line = format!("({}", self.action(action));
        for &a in args {
            line.push(' ');
            line.push_str(self.object(a));
        }
        line.push(')');
        line
    }

    /// The names for `p`: each type, predicate, action and object made a valid PDDL name,
    /// distinct from the others of its kind (`_2`, `_3`, … on a clash).
    pub fn new(p: &Program) -> Names {
        let d = &p.domain;
        let mut types = Vec::new();
        let mut taken = BTreeSet::new();
        for (i, t) in d.types.iter().enumerate() {
            if i == 0 {
                taken.insert("object".to_string());
                types.push("object".to_string());
            } else {
                types.push(unique(&t.name, &mut taken));
            }
        }
        Names {
            types,
            preds: unique_all(d.preds.iter().map(|x| x.name.as_str())),
            actions: unique_all(d.actions.iter().map(|x| x.name.as_str())),
            objects: unique_all(p.problem.objects.iter().map(|x| x.name.as_str())),
        }
    }
}

fn unique_all<'a>(names: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut taken = BTreeSet::new();
    names.map(|n| unique(n, &mut taken)).collect()
}

/// A valid PDDL name for `raw` not yet in `taken`: lower case, letters, digits, `-` and `_`,
/// starting with a letter, not a keyword; `_2`, `_3`, … on a clash.
fn unique(raw: &str, taken: &mut BTreeSet<String>) -> String {
    let mut base: String = raw
        .trim_start_matches('?')
        .chars()
        .map(|c| {
            let c = c.to_ascii_lowercase();
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if !base.starts_with(|c: char| c.is_ascii_alphabetic()) {
        base.insert(0, 'n');
    }
    if RESERVED.contains(&base.as_str()) {
        base.push('_');
    }
    let mut name = base.clone();
    let mut k = 2;
    while !taken.insert(name.clone()) {
        name = format!("{base}_{k}");
        k += 1;
    }
    name
}

fn is_either(p: &Program, t: TypeId) -> bool {
    p.domain.ty(t).name.starts_with("(either ")
}

/// How a type is written where it is used: its name, or `(either a b)` for a synthetic one.
fn type_ref(p: &Program, n: &Names, t: TypeId) -> String {
    if !is_either(p, t) {
        return n
            .types
            .get(t.idx())
            .cloned()
            .unwrap_or_else(|| "object".to_string());
    }
    let members: Vec<String> = (0..p.domain.types.len())
        .filter(|&i| p.domain.ty(TypeId(i as u32)).parents.contains(&t))
        .map(|i| type_ref(p, n, TypeId(i as u32)))
        .collect();
    match members.as_slice() {
        [] => "object".to_string(),
        _ => format!("(either {})", members.join(" ")),
    }
}

fn requirements(p: &Program) -> String {
    let d = &p.domain;
    let mut reqs = vec![":strips"];
    if d.types.len() > 1 {
        reqs.push(":typing");
    }
    let pre_neg = d
        .actions
        .iter()
        .flat_map(|a| &a.pre)
        .any(|c| matches!(c, Condition::Lit(l) if !l.positive));
    let goal_neg = p.problem.goal.iter().any(|g| !g.positive);
    if pre_neg || goal_neg {
        reqs.push(":negative-preconditions");
    }
    if d.actions
        .iter()
        .flat_map(|a| &a.pre)
        .any(|c| matches!(c, Condition::Eq { .. }))
    {
        reqs.push(":equality");
    }
    reqs.join(" ")
}

/// Objects named inside action schemas: written as domain constants.
fn constants(p: &Program) -> BTreeSet<u32> {
    let mut out = BTreeSet::new();
    let mut note = |t: &Term| {
        if let Term::Object(o) = t {
            out.insert(o.0);
        }
    };
    for a in &p.domain.actions {
        for c in &a.pre {
            match c {
                Condition::Lit(l) => l.atom.args.iter().for_each(&mut note),
                Condition::Eq { a, b, .. } => {
                    note(a);
                    note(b);
                }
            }
        }
        for l in &a.eff {
            l.atom.args.iter().for_each(&mut note);
        }
    }
    out
}

/// `a b - t c - u` for objects, grouped by type in first-appearance order.
fn typed_objects(p: &Program, n: &Names, ids: &[u32]) -> String {
    let mut groups: Vec<(TypeId, Vec<&str>)> = Vec::new();
    for &i in ids {
        let Some(o) = p.problem.objects.get(i as usize) else {
            continue;
        };
        let name = n.objects.get(i as usize).map_or("", String::as_str);
        match groups.iter_mut().find(|(t, _)| *t == o.ty) {
            Some((_, names)) => names.push(name),
            None => groups.push((o.ty, vec![name])),
        }
    }
    let typed = p.domain.types.len() > 1;
    let parts: Vec<String> = groups
        .iter()
        .map(|(t, names)| {
            if typed {
                format!("{} - {}", names.join(" "), type_ref(p, n, *t))
            } else {
                names.join(" ")
            }
        })
        .collect();
    parts.join("\n    ")
}

fn domain(p: &Program, n: &Names) -> String {
    let d = &p.domain;
    let mut out = String::new();
    let dname = unique(&d.name, &mut BTreeSet::new());
    let _ = writeln!(out, "(define (domain {dname})");
    let _ = writeln!(out, "  (:requirements {})", requirements(p));
    if d.types.len() > 1 {
        let mut decls = Vec::new();
        for (i, t) in d.types.iter().enumerate().skip(1) {
            if is_either(p, TypeId(i as u32)) {
                continue;
            }
            let real: Vec<TypeId> = t
                .parents
                .iter()
                .copied()
                .filter(|&q| !is_either(p, q))
                .collect();
            let real = if real.is_empty() {
                vec![TypeId(0)]
            } else {
                real
            };
            for parent in real {
                decls.push(format!(
                    "{} - {}",
                    n.ty(TypeId(i as u32)),
                    type_ref(p, n, parent)
                ));
            }
        }
        let _ = writeln!(out, "  (:types {})", decls.join("\n          "));
    }
    let consts: Vec<u32> = constants(p).into_iter().collect();
    if !consts.is_empty() {
        let _ = writeln!(out, "  (:constants {})", typed_objects(p, n, &consts));
    }
    let mut preds = Vec::new();
    for (i, pr) in d.preds.iter().enumerate() {
        let distinct: BTreeSet<&str> = pr.param_names.iter().map(String::as_str).collect();
        let keep = distinct.len() == pr.params.len()
            && pr.param_names.len() == pr.params.len()
            && pr.param_names.iter().all(|v| {
                v.len() > 1
                    && v.starts_with('?')
                    && v[1..]
                        .chars()
                        .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
            });
        let args: Vec<String> = pr
            .params
            .iter()
            .enumerate()
            .map(|(k, &t)| {
                let var = if keep {
                    pr.param_names[k].clone()
                } else {
                    format!("?x{}", k + 1)
                };
                typed_var(p, n, &var, t)
            })
            .collect();
        preds.push(format!(
            "({}{})",
            n.pred(crate::model::PredId(i as u32)),
            prefix_space(&args.join(" "))
        ));
    }
    let _ = writeln!(out, "  (:predicates {})", preds.join("\n               "));
    for (i, a) in d.actions.iter().enumerate() {
        let vars = unique_all(a.params.iter().map(|q| q.name.as_str()));
        let vars: Vec<String> = vars.into_iter().map(|v| format!("?{v}")).collect();
        let _ = writeln!(out, "  (:action {}", n.action(ActionId(i as u32)));
        let params: Vec<String> = a
            .params
            .iter()
            .zip(&vars)
            .map(|(q, v)| typed_var(p, n, v, q.ty))
            .collect();
        let _ = writeln!(out, "    :parameters ({})", params.join(" "));
        if !a.uses.is_empty() {
            let used: Vec<&str> = a
                .uses
                .iter()
                .filter_map(|&u| vars.get(u as usize))
                .map(String::as_str)
                .collect();
            let _ = writeln!(out, "    ; asmplan: uses {}", used.join(" "));
        }
        let pre: Vec<String> = a.pre.iter().map(|c| condition(p, n, &vars, c)).collect();
        if !pre.is_empty() {
            let _ = writeln!(out, "    :precondition {}", conjunction(&pre));
        }
        let eff: Vec<String> = a.eff.iter().map(|l| literal(p, n, &vars, l)).collect();
        let _ = writeln!(out, "    :effect {})", conjunction(&eff));
    }
    out.push_str(")\n");
    out
}

fn typed_var(p: &Program, n: &Names, var: &str, t: TypeId) -> String {
    if p.domain.types.len() > 1 {
        format!("{var} - {}", type_ref(p, n, t))
    } else {
        var.to_string()
    }
}

fn prefix_space(s: &str) -> String {
    if s.is_empty() {
        String::new()
    } else {
        format!(" {s}")
    }
}

fn conjunction(parts: &[String]) -> String {
    match parts {
        [one] => one.clone(),
        _ => format!("(and {})", parts.join(" ")),
    }
}

fn term(n: &Names, vars: &[String], t: &Term) -> String {
    match t {
        Term::Param(i) => vars
            .get(*i as usize)
            .cloned()
            .unwrap_or_else(|| "?unbound".to_string()),
        Term::Object(o) => n.objects.get(o.idx()).cloned().unwrap_or_default(),
    }
}

fn literal(p: &Program, n: &Names, vars: &[String], l: &Literal) -> String {
    let args: Vec<String> = l.atom.args.iter().map(|t| term(n, vars, t)).collect();
    let _ = p;
    let atom = format!("({}{})", n.pred(l.atom.pred), prefix_space(&args.join(" ")));
    if l.positive {
        atom
    } else {
        format!("(not {atom})")
    }
}

fn condition(p: &Program, n: &Names, vars: &[String], c: &Condition) -> String {
    match c {
        Condition::Lit(l) => literal(p, n, vars, l),
        Condition::Eq { a, b, equal, .. } => {
            let eq = format!("(= {} {})", term(n, vars, a), term(n, vars, b));
            if *equal { eq } else { format!("(not {eq})") }
        }
    }
}

fn problem(p: &Program, n: &Names) -> String {
    let pr = &p.problem;
    let mut out = String::new();
    let pname = unique(&pr.name, &mut BTreeSet::new());
    let dname = unique(&p.domain.name, &mut BTreeSet::new());
    let _ = writeln!(out, "(define (problem {pname})");
    let _ = writeln!(out, "  (:domain {dname})");
    let consts = constants(p);
    let objs: Vec<u32> = (0..pr.objects.len() as u32)
        .filter(|i| !consts.contains(i))
        .collect();
    if !objs.is_empty() {
        let _ = writeln!(out, "  (:objects {})", typed_objects(p, n, &objs));
    }
    let init: Vec<String> = pr
        .init
        .iter()
        .map(|a| {
            let args: Vec<&str> = a
                .args
                .iter()
                .filter_map(|o| n.objects.get(o.idx()))
                .map(String::as_str)
                .collect();
            format!("({}{})", n.pred(a.pred), prefix_space(&args.join(" ")))
        })
        .collect();
    let _ = writeln!(out, "  (:init {})", init.join("\n         "));
    let goal: Vec<String> = pr
        .goal
        .iter()
        .map(|g| {
            let args: Vec<&str> = g
                .atom
                .args
                .iter()
                .filter_map(|o| n.objects.get(o.idx()))
                .map(String::as_str)
                .collect();
            let atom = format!("({}{})", n.pred(g.atom.pred), prefix_space(&args.join(" ")));
            if g.positive {
                atom
            } else {
                format!("(not {atom})")
            }
        })
        .collect();
    let _ = writeln!(out, "  (:goal (and {})))", goal.join("\n              "));
    out
}
