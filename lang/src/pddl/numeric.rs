//! Numbers on the way out to PDDL: what `derive` rules and numeric conditions decide is
//! written as plain STRIPS, so another planner gets the same task. The facts the rules derive
//! join `:init` (the same facts the planner adds: `derived_facts` is its enumeration too), and
//! an action's numeric conditions become one static predicate over the parameters they read,
//! `(<action>-numeric-ok ?x …)`, added to its precondition and listed in `:init` for every
//! binding of those parameters where the conditions hold. Attributes never change, so this is
//! exact.

use crate::codes;
use std::borrow::Cow;
use std::collections::HashSet;

use crate::eval::{AttrTable, RuleEval, holds};
use crate::model::{
    Atom, Condition, Expr, GroundAtom, Literal, ObjectId, PredId, Predicate, Program, Term,
};

/// Every fact the `derive` rules make true that `init` does not already hold, for the derived
/// predicates `init` lists no fact of, in rule order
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
    // A predicate the problem lists facts of is the problem's own: its facts are used as
    // written (the checker warns, W0230, about any the geometry contradicts) and none are
    // derived, so a cell that keeps each arm to its own fasteners (two_arms) keeps that choice.
    let listed: HashSet<u32> = program.problem.init.iter().map(|a| a.pred.0).collect();
    let mut added = Vec::new();
    for rule in &program.domain.rules {
        if listed.contains(&rule.pred.0) {
            continue;
        }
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

// ---- Numbers on the way in: functions of one object as attributes ----

use crate::model::{AttrId, BinOp, CmpOp, NumCond, Param, TypeId, Value};
use crate::pddl::reader::{Feature, Reader};
use crate::pddl::sexp::Sexp;
use crate::span::Span;

impl Reader {
    /// `(f ?x - t)` in `(:functions …)`: an attribute `f` of objects of type `t`, set in `:init`
    /// by `(= (f o) 3.5)` and read in preconditions; no action may change it. A function of no
    /// object, or of several, has no attribute form and is refused at its place (ignored with
    /// `:action-costs`, as a cost function).
    pub(super) fn numeric_function(&mut self, f: &Sexp) {
        // `:action-costs` allows static functions for costs; anything else needs the fluents.
        if !self.declared.contains(":action-costs") {
            self.note_use(Feature::NumericFluents, f.span());
        }
        let parts = f.list().unwrap_or_default();
        let Some((name, name_span)) = parts
            .first()
            .and_then(|n| self.plain_name(n, "a function name"))
        else {
            return;
        };
        let params = self.typed_list(parts.get(1..).unwrap_or_default(), true);
        if params.len() != 1 && self.costs {
            return; // A cost function (`:action-costs`): ignored with its increments.
        }
        if params.len() != 1 {
            let d = self.report(
                codes::E0405,
                format!(
                    "the numeric function `{name}` of {} arguments is not supported",
                    params.len()
                ),
                f.span(),
            );
            d.primary.message = "unsupported".to_string();
            d.hint = Some(
                "asmplan reads a numeric function of exactly one object, as that object's attribute (e.g. `(capacity ?t - truck)`)".to_string(),
            );
            return;
        }
        let ty = self.resolve_type(&params[0].ty, false).unwrap_or(TypeId(0));
        if let Some(&(_, _, first)) = self.functions.get(&name) {
            self.duplicate("function", &name, name_span, first);
            return;
        }
        let attr = AttrId(self.domain.attrs.len() as u32);
        self.domain.attrs.push(name.clone());
        self.functions.insert(name, (attr, ty, f.span()));
    }

    /// Whether `head` is a numeric comparison.
    pub(super) fn is_comparison(head: &str) -> bool {
        matches!(head, "<" | "<=" | ">" | ">=")
    }

    /// `(< a b)` and the like (also `(= a b)` over numbers) in an action's precondition: a
    /// numeric condition of the action, `negated` under `not`. In a goal: refused.
    pub(super) fn numeric_comparison(
        &mut self,
        head: &str,
        items: &[Sexp],
        span: Span,
        params: Option<&[Param]>,
        negated: bool,
    ) {
        self.note_use(Feature::NumericFluents, span);
        let Some(params) = params else {
            self.unsupported(
                "a numeric comparison in a goal",
                "an action's precondition",
                span,
            );
            return;
        };
        let op = match head {
            "<" => CmpOp::Lt,
            "<=" => CmpOp::Le,
            ">" => CmpOp::Gt,
            ">=" => CmpOp::Ge,
            _ => CmpOp::Eq,
        };
        let [_, a, b] = items else {
            self.report(codes::E0409, format!("`{head}` takes two arguments"), span);
            return;
        };
        let (Some(a), Some(b)) = (self.numeric_expr(a, params), self.numeric_expr(b, params))
        else {
            return;
        };
        let mut expr = Expr::Compare(op, Box::new(a), Box::new(b), None);
        if negated {
            expr = Expr::Not(Box::new(expr));
        }
        self.num_pre.push(NumCond { expr, span });
    }

    /// A number, `(f ?x)` of a function read as an attribute, or `+ - * /` over them.
    fn numeric_expr(&mut self, s: &Sexp, params: &[Param]) -> Option<Expr> {
        if let Some(w) = s.word() {
            return match w.parse::<f64>() {
                Ok(n) if n.is_finite() => Some(Expr::Number(n)),
                Ok(_) | Err(_) => {
                    self.malformed("a number or a numeric expression such as `(weight ?p)`", s);
                    None
                }
            };
        }
        let items = s.list().unwrap_or_default();
        let Some(head) = s.head() else {
            self.malformed("a numeric expression such as `(weight ?p)`", s);
            return None;
        };
        let args = items.get(1..).unwrap_or_default();
        let op = match head {
            "+" => Some(BinOp::Add),
            "-" => Some(BinOp::Sub),
            "*" => Some(BinOp::Mul),
            "/" => Some(BinOp::Div),
            _ => None,
        };
        if let Some(op) = op {
            let mut vals = Vec::new();
            for a in args {
                vals.push(self.numeric_expr(a, params)?);
            }
            return match (op, vals.len()) {
                (BinOp::Sub, 1) => vals.pop().map(|v| Expr::Neg(Box::new(v))),
                (BinOp::Add | BinOp::Mul, n) if n >= 2 => vals
                    .into_iter()
                    .reduce(|x, y| Expr::Binary(op, Box::new(x), Box::new(y))),
                (BinOp::Sub | BinOp::Div, 2) => {
                    let y = vals.pop()?;
                    let x = vals.pop()?;
                    Some(Expr::Binary(op, Box::new(x), Box::new(y)))
                }
                _ => {
                    self.report(
                        codes::E0409,
                        format!("`{head}` given {} arguments", args.len()),
                        s.span(),
                    );
                    None
                }
            };
        }
        let Some(&(attr, ty, decl)) = self.functions.get(head) else {
            let d = self.report(
                codes::E0404,
                format!("`{head}` is not a numeric function of this domain"),
                s.span(),
            );
            d.hint = Some(
                "declare it in `(:functions …)` with one typed argument; numbers, `+ - * /` and functions make a numeric expression".to_string(),
            );
            return None;
        };
        let [arg] = args else {
            let d = self.report(
                codes::E0409,
                format!("`{head}` takes 1 argument, found {}", args.len()),
                s.span(),
            );
            d.secondary.push(crate::diagnostic::Label {
                span: decl,
                message: "declared here".to_string(),
            });
            return None;
        };
        let term = self.term(arg, Some(params), Some(ty))?;
        Some(Expr::Attr(term, attr))
    }

    /// `(= (f o) 3.5)` in `:init` for a function read as an attribute: `o.f` is 3.5. `false`
    /// when `f` is not such a function (the caller says what it is).
    pub(super) fn init_function(&mut self, items: &[Sexp], span: Span) -> bool {
        let Some(target) = items.get(1) else {
            return false;
        };
        let Some(name) = target.head() else {
            return false;
        };
        let Some(&(_, ty, _)) = self.functions.get(name) else {
            return false;
        };
        let name = name.to_string();
        let (Some([_, obj]), Some(value)) = (target.list(), items.get(2)) else {
            self.malformed(
                "`(= (FUNCTION OBJECT) NUMBER)`",
                &Sexp::List(items.to_vec(), span),
            );
            return true;
        };
        let Some(n) = value
            .word()
            .and_then(|w| w.parse::<f64>().ok())
            .filter(|n| n.is_finite())
        else {
            self.malformed("a number", value);
            return true;
        };
        let Some(Term::Object(o)) = self.term(obj, None, Some(ty)) else {
            return true;
        };
        let Some(object) = self.objects.get_mut(o.idx()) else {
            return true;
        };
        if object.attrs.contains_key(&name) {
            let msg = format!(
                "`{name}` of `{}` is set twice; the last value is kept",
                object.name
            );
            self.report(codes::W0406, msg, span);
        }
        if let Some(object) = self.objects.get_mut(o.idx()) {
            object.attrs.insert(name, (Value::Number(n), span));
        }
        true
    }

    /// A numeric effect on a function read as an attribute: refused, since attributes never
    /// change (an action changing a numeric fluent has no static reading).
    pub(super) fn numeric_effect(&mut self, head: &str, items: &[Sexp], span: Span) -> bool {
        let Some(name) = items.get(1).and_then(Sexp::head) else {
            return false;
        };
        if !self.functions.contains_key(name) {
            return false;
        }
        let d = self.report(
            codes::E0405,
            format!("`{head}` changes the numeric function `{name}`: changing numeric fluents are not supported"),
            span,
        );
        d.primary.message = "changes a numeric function".to_string();
        d.hint = Some(
            "asmplan reads numeric functions that no action changes, as attributes of their object; a quantity that changes must be modelled with predicates".to_string(),
        );
        true
    }
}
