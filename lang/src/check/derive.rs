//! `derive` rules and numeric conditions: the rule heads are checked with the domain (their
//! predicate, parameter types, that no action changes a derived predicate: E0237); every
//! expression is checked once the problem's objects give the attributes their shapes; then the
//! warnings that need the objects: one lacking an attribute a rule reads (W0231), and a
//! hand-written fact that the rules contradict, with the numbers (W0230).

use crate::codes;
use std::collections::HashMap;

use crate::ast;
use crate::diagnostic::Diagnostic;
use crate::eval::{AttrTable, Names, RuleEval};
use crate::model::{self, AttrId, Expr, ObjectId, PredId, Term, TypeId};
use crate::prelude::{AttrRule, AttrShape};

use super::Ctx;
use super::domain::{CheckedDomain, PendingRule, argument_type_mismatch, parameter_twice};
use super::expr::{ExprChecker, Scope, Shapes};

pub(crate) fn check_derive(ctx: &mut Ctx<'_>, checked: &mut CheckedDomain, d: &ast::DeriveDecl) {
    let mut params: Vec<model::Param> = Vec::new();
    for p in d.params.iter().chain(&d.extra) {
        if let Some(first) = params.iter().find(|q| q.name == p.name.name) {
            let first_span = first.span;
            let owner = format!("`derive {}`", d.pred.name);
            ctx.error(parameter_twice(p, &owner, first_span));
            return;
        }
        let ty = checked.resolve_type(ctx, &p.ty);
        params.push(model::Param {
            name: p.name.name.clone(),
            ty,
            span: p.span,
        });
    }
    let head_span = d
        .pred
        .span
        .to(d.params.last().map_or(d.pred.span, |p| p.span));
    let Some(pred) = checked.resolve_pred(ctx, &d.pred, d.params.len(), head_span) else {
        return;
    };
    let want: Vec<TypeId> = checked.model.pred(pred).params.clone();
    for ((p, decl), want) in params.iter().zip(&d.params).zip(want) {
        if !checked.fits(p.ty, want) {
            ctx.error(argument_type_mismatch(
                &checked.model,
                pred,
                want,
                (&decl.name.name, decl.ty.span),
                p.ty,
                (p.span, "the parameter is declared here"),
            ));
            return;
        }
    }
    checked.pending_rules.push(PendingRule {
        pred,
        params,
        head: d.params.len(),
        conds: d.conds.clone(),
        span: d.span,
    });
}

/// E0237: a derived predicate must be static.
pub(crate) fn check_static(ctx: &mut Ctx<'_>, checked: &CheckedDomain) {
    let mut reported: Vec<PredId> = Vec::new();
    for rule in &checked.pending_rules {
        if reported.contains(&rule.pred) {
            continue;
        }
        let changed = checked.model.actions.iter().find_map(|a| {
            a.eff
                .iter()
                .find(|e| e.atom.pred == rule.pred)
                .map(|e| (a, e.atom.span))
        });
        if let Some((action, at)) = changed {
            reported.push(rule.pred);
            let name = &checked.model.pred(rule.pred).name;
            ctx.error(
                Diagnostic::new(
                    codes::E0237,
                    format!(
                        "`{name}` is derived, but action `{}` changes it",
                        action.name
                    ),
                    rule.span,
                )
                .with_label("derived here")
                .with_secondary(at, "changed here")
                .with_hint(
                    "a derived predicate is static: derive another predicate, or drop the effect",
                ),
            );
        }
    }
}

/// The shapes of attributes in one problem: the module's table, else the objects' values.
struct ProblemShapes<'a> {
    checked: &'a CheckedDomain,
    objects: &'a [model::Object],
    rules: &'a [AttrRule],
}

impl ProblemShapes<'_> {
    fn related(&self, a: TypeId, b: TypeId) -> bool {
        self.checked.fits(a, b) || self.checked.fits(b, a)
    }

    fn table_rules(&self, ty: TypeId) -> impl Iterator<Item = &AttrRule> {
        self.rules.iter().filter(move |r| {
            self.checked
                .type_id(r.ty)
                .is_some_and(|rt| self.related(ty, rt))
        })
    }
}

impl Shapes for ProblemShapes<'_> {
    fn shape(&self, ty: TypeId, attr: &str) -> Option<AttrShape> {
        if let Some(rule) = self.table_rules(ty).find(|r| r.name == attr) {
            return Some(rule.shape);
        }
        self.objects
            .iter()
            .filter(|o| self.related(o.ty, ty))
            .find_map(|o| o.attrs.get(attr))
            .map(|(v, _)| match v {
                model::Value::Number(_) => AttrShape::Number,
                model::Value::List(l) => AttrShape::List(l.len()),
            })
    }

    fn known(&self, ty: TypeId) -> Vec<String> {
        let mut out: Vec<String> = self.table_rules(ty).map(|r| r.name.to_string()).collect();
        for o in self.objects.iter().filter(|o| self.related(o.ty, ty)) {
            for name in o.attrs.keys() {
                if !out.contains(name) {
                    out.push(name.clone());
                }
            }
        }
        out
    }

    fn type_name(&self, ty: TypeId) -> String {
        self.checked.model.ty(ty).name.clone()
    }

    fn is_pred(&self, name: &str) -> bool {
        self.checked.pred_id(name).is_some()
    }
}

/// Checks every pending expression against the problem's objects, into the domain model.
pub(crate) fn finish(
    ctx: &mut Ctx<'_>,
    checked: &mut CheckedDomain,
    objects: &[model::Object],
    rules: &[AttrRule],
) {
    let pending_pre = std::mem::take(&mut checked.pending_pre);
    let pending_rules = std::mem::take(&mut checked.pending_rules);
    let mut attrs = std::mem::take(&mut checked.model.attrs);
    let mut num_pre: Vec<(usize, model::NumCond)> = Vec::new();
    let mut new_rules = Vec::new();
    {
        let shapes = ProblemShapes {
            checked,
            objects,
            rules,
        };
        for (ai, e) in &pending_pre {
            let Some(action) = checked.model.actions.get(*ai) else {
                continue;
            };
            let mut checker = ExprChecker {
                ctx,
                shapes: &shapes,
                attrs: &mut attrs,
                scope: Scope {
                    params: &action.params,
                    context: format!("action `{}`", action.name),
                },
            };
            if let Some(expr) = checker.condition(e) {
                num_pre.push((*ai, model::NumCond { expr, span: e.span }));
            }
        }
        for rule in &pending_rules {
            let mut checker = ExprChecker {
                ctx,
                shapes: &shapes,
                attrs: &mut attrs,
                scope: Scope {
                    params: &rule.params,
                    context: format!("`derive {}`", checked.model.pred(rule.pred).name),
                },
            };
            let conds: Vec<Option<model::NumCond>> = rule
                .conds
                .iter()
                .map(|e| {
                    checker
                        .condition(e)
                        .map(|expr| model::NumCond { expr, span: e.span })
                })
                .collect();
            if let Some(conds) = conds.into_iter().collect::<Option<Vec<_>>>() {
                new_rules.push(model::Rule {
                    pred: rule.pred,
                    params: rule.params.clone(),
                    head: rule.head,
                    conds,
                    span: rule.span,
                });
            }
        }
    }
    checked.model.attrs = attrs;
    for (ai, cond) in num_pre {
        if let Some(action) = checked.model.actions.get_mut(ai) {
            action.num_pre.push(cond);
        }
    }
    checked.model.rules.extend(new_rules);
}

/// Attributes an expression reads of each parameter.
fn attr_reads(e: &Expr, out: &mut Vec<(u32, AttrId)>) {
    match e {
        Expr::Attr(Term::Param(p), a) => {
            if !out.contains(&(*p, *a)) {
                out.push((*p, *a));
            }
        }
        Expr::Attr(Term::Object(_), _) | Expr::Number(_) | Expr::Same(..) => {}
        Expr::List(items) | Expr::Call(_, items) => items.iter().for_each(|x| attr_reads(x, out)),
        Expr::Index(x, _) | Expr::Neg(x) | Expr::Not(x) => attr_reads(x, out),
        Expr::Binary(_, a, b) => {
            attr_reads(a, out);
            attr_reads(b, out);
        }
        Expr::Compare(_, a, b, t) => {
            attr_reads(a, out);
            attr_reads(b, out);
            if let Some(t) = t {
                attr_reads(t, out);
            }
        }
    }
}

/// What reads attributes: its name for messages, its parameters, and (parameter, attribute).
type Reader<'a> = (String, &'a [model::Param], Vec<(u32, AttrId)>);

/// W0231: an object with geometry that lacks an attribute a rule or a numeric condition
/// reads of it (an object with no attributes at all relies on hand-written facts: quiet).
pub(crate) fn warn_missing_attrs(
    ctx: &mut Ctx<'_>,
    domain: &model::Domain,
    objects: &[model::Object],
) {
    let mut users: Vec<Reader<'_>> = Vec::new();
    for rule in &domain.rules {
        let mut reads = Vec::new();
        rule.conds
            .iter()
            .for_each(|c| attr_reads(&c.expr, &mut reads));
        users.push((
            format!("`derive {}`", domain.pred(rule.pred).name),
            &rule.params,
            reads,
        ));
    }
    for action in &domain.actions {
        let mut reads = Vec::new();
        action
            .num_pre
            .iter()
            .for_each(|c| attr_reads(&c.expr, &mut reads));
        if !reads.is_empty() {
            users.push((format!("action `{}`", action.name), &action.params, reads));
        }
    }
    let mut reported: Vec<(usize, AttrId)> = Vec::new();
    for (what, params, reads) in &users {
        for &(p, attr) in reads {
            let Some(param) = params.get(p as usize) else {
                continue;
            };
            let Some(name) = domain.attrs.get(attr.idx()) else {
                continue;
            };
            for (oi, o) in objects.iter().enumerate() {
                if o.attrs.is_empty()
                    || o.attrs.contains_key(name)
                    || !domain.is_subtype(o.ty, param.ty)
                    || reported.contains(&(oi, attr))
                {
                    continue;
                }
                reported.push((oi, attr));
                ctx.warning(
                    Diagnostic::new(
                        codes::W0231,
                        format!("`{}` has no attribute `{name}`, which {what} reads", o.name),
                        o.span,
                    )
                    .with_label(format!("no `{name}` here"))
                    .with_hint(format!(
                        "give `{}` a `{name}`, or write the facts about it by hand: nothing is derived for it",
                        o.name
                    )),
                );
            }
        }
    }
}

/// W0230: a hand-written fact of a derived predicate that the rules, with every attribute they
/// read known, do not derive: the numbers say why.
pub(crate) fn warn_contradicted(
    ctx: &mut Ctx<'_>,
    domain: &model::Domain,
    objects: &[model::Object],
    init: &[model::GroundAtom],
) {
    if domain.rules.is_empty() {
        return;
    }
    let table = AttrTable::from_objects(&domain.attrs, objects);
    let mut evals: HashMap<PredId, Vec<RuleEval<'_>>> = HashMap::new();
    for rule in &domain.rules {
        evals
            .entry(rule.pred)
            .or_default()
            .push(RuleEval::new(rule, domain, objects, &table));
    }
    let object_name = |o: ObjectId| {
        objects
            .get(o.idx())
            .map_or_else(|| "?".to_string(), |x| x.name.clone())
    };
    let term_name = |_: Term| String::new();
    let names = Names {
        term: &term_name,
        attrs: &domain.attrs,
    };
    for atom in init {
        let Some(rules) = evals.get(&atom.pred) else {
            continue;
        };
        if rules.iter().any(|r| r.holds(&atom.args, &table)) {
            continue;
        }
        // Every rule must have an answer (no missing attribute) for a contradiction.
        let reasons: Option<Vec<String>> = rules
            .iter()
            .map(|r| r.why_not(&atom.args, &table, &names, &object_name))
            .collect();
        let Some(reasons) = reasons else { continue };
        let fact = {
            let args: Vec<String> = atom.args.iter().map(|&o| object_name(o)).collect();
            format!("{}({})", domain.pred(atom.pred).name, args.join(", "))
        };
        let diag = Diagnostic::new(
            codes::W0230,
            format!("`{fact}` is written by hand, but the geometry says otherwise"),
            atom.span,
        )
        .with_label(reasons.join("; "));

        ctx.warning(diag.with_hint(format!(
            "`derive {}` decides otherwise; the fact is kept as written: fix the numbers, or remove the fact",
            domain.pred(atom.pred).name
        )));
    }
}
