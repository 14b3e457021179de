//! Checking one domain: its types (unknown parents, duplicates, cycles), predicates and action
//! schemas (parameters, `uses`, conditions, effects, `do` blocks), into a `model::Domain`.
//! Knows nothing of problems except which predicates they use (for the unused warning).

use crate::codes;
use std::collections::HashMap;

use crate::ast::{self, Ident};
use crate::diagnostic::Diagnostic;
use crate::model::{self, PredId, Term, TypeId};
use crate::span::Span;

use super::Ctx;

/// A checked domain, with what the problem check and the warnings need besides the model.
pub(crate) struct CheckedDomain {
    pub model: model::Domain,
    type_index: HashMap<String, TypeId>,
    pred_index: HashMap<String, PredId>,
    /// Whether an action or a problem mentions each predicate.
    pub pred_used: Vec<bool>,
    /// The declared type of every action parameter (for "objects no action can take").
    pub param_types: Vec<TypeId>,
    /// Each type's entry and exit times in a depth-first walk of the type tree from
    /// `object` (cycles already cut): `sub` is below `sup` iff its interval nests in `sup`'s.
    /// Linear to build, constant to ask, however deep the hierarchy.
    intervals: Vec<(u32, u32)>,
    /// Numeric conditions of `pre` (action index, expression), checked with the problem.
    pub pending_pre: Vec<(usize, ast::Expr)>,
    /// `derive` rules whose heads checked, their conditions checked with the problem.
    pub pending_rules: Vec<PendingRule>,
}

/// A rule whose head checked; its conditions wait for the problem (`derive` checks both parts).
#[derive(Clone, Debug)]
pub(crate) struct PendingRule {
    pub pred: PredId,
    pub params: Vec<model::Param>,
    pub head: usize,
    pub conds: Vec<ast::Expr>,
    pub span: Span,
}

impl CheckedDomain {
    fn mark_used(&mut self, pred: PredId) {
        if let Some(u) = self.pred_used.get_mut(pred.idx()) {
            *u = true;
        }
    }

    /// `sub` is `sup` or a subtype of it; a table lookup instead of a walk.
    pub(crate) fn fits(&self, sub: TypeId, sup: TypeId) -> bool {
        match (self.intervals.get(sub.idx()), self.intervals.get(sup.idx())) {
            (Some(&(sub_in, sub_out)), Some(&(sup_in, sup_out)))
                if sub_in != u32::MAX && sup_in != u32::MAX =>
            {
                sup_in <= sub_in && sub_out <= sup_out
            }
            _ => self.model.is_subtype(sub, sup),
        }
    }

    fn compute_intervals(&mut self) {
        let types = &self.model.types;
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); types.len()];
        for (i, t) in types.iter().enumerate().skip(1) {
            let parent = t.parents.first().map_or(0, |p| p.idx());
            if let Some(c) = children.get_mut(parent) {
                c.push(i);
            }
        }
        // A type no walk from `object` reaches (impossible once cycles are cut) keeps the
        // empty interval (MAX, 0) and fits nothing but falls back to the model's walk.
        let mut intervals = vec![(u32::MAX, 0u32); types.len()];
        let mut clock = 0u32;
        let mut stack: Vec<(usize, usize)> = vec![(0, 0)];
        if let Some(root) = intervals.get_mut(0) {
            root.0 = 0;
        }
        while let Some((node, next_child)) = stack.pop() {
            match children.get(node).and_then(|c| c.get(next_child)) {
                Some(&child) => {
                    stack.push((node, next_child + 1));
                    clock += 1;
                    if let Some(slot) = intervals.get_mut(child) {
                        slot.0 = clock;
                    }
                    stack.push((child, 0));
                }
                None => {
                    clock += 1;
                    if let Some(slot) = intervals.get_mut(node) {
                        slot.1 = clock;
                    }
                }
            }
        }
        self.intervals = intervals;
    }

    pub(crate) fn type_id(&self, name: &str) -> Option<TypeId> {
        self.type_index.get(name).copied()
    }

    pub(crate) fn pred_id(&self, name: &str) -> Option<PredId> {
        self.pred_index.get(name).copied()
    }

    /// Resolves a type name, reporting E0201; unknown types become `object`.
    pub(crate) fn resolve_type(&self, ctx: &mut Ctx<'_>, name: &Ident) -> TypeId {
        match self.type_id(&name.name) {
            Some(id) => id,
            None => {
                let names = self.model.types.iter().map(|t| t.name.as_str());
                let fallback = Some(format!(
                    "the types of domain `{}` are {}",
                    self.model.name,
                    type_list(&self.model)
                ));
                ctx.unknown(codes::E0201, "type", name, names, fallback);
                TypeId(0)
            }
        }
    }

    /// Resolves a predicate name and checks the number of arguments (E0203, E0211); the
    /// predicate counts as used (so does the one an unknown name is suggested to be: its
    /// "never used" warning would only repeat the typo).
    pub(crate) fn resolve_pred(
        &mut self,
        ctx: &mut Ctx<'_>,
        name: &Ident,
        n_args: usize,
        at: Span,
    ) -> Option<PredId> {
        let Some(id) = self.pred_id(&name.name) else {
            let names = self.model.preds.iter().map(|p| p.name.as_str());
            let suggested = ctx.unknown(codes::E0203, "predicate", name, names, None);
            if let Some(s) = suggested.and_then(|s| self.pred_id(&s)) {
                self.mark_used(s);
            }
            return None;
        };
        self.mark_used(id);
        let pred = self.model.pred(id);
        if pred.params.len() != n_args {
            let types: Vec<&str> = pred
                .params
                .iter()
                .map(|&t| self.model.ty(t).name.as_str())
                .collect();
            ctx.error(
                Diagnostic::new(
                    codes::E0211,
                    format!(
                        "`{}` takes {} but {} {} given",
                        pred.name,
                        plural(pred.params.len(), "argument"),
                        n_args,
                        if n_args == 1 { "was" } else { "were" }
                    ),
                    at,
                )
                .with_label(format!("{n_args} given here"))
                .with_secondary(pred.span, "declared here")
                .with_hint(format!("write `{}({})`", pred.name, types.join(", "))),
            );
            return None;
        }
        Some(id)
    }
}

/// "2 arguments", "1 argument".
pub(crate) fn plural(n: usize, word: &str) -> String {
    if n == 1 {
        format!("1 {word}")
    } else {
        format!("{n} {word}s")
    }
}

/// "`in` takes (tube, place)".
/// E0212: an argument whose type does not fit the predicate's parameter (in a schema or a
/// ground atom); `decl` is where the argument's parameter or object is declared.
/// E0210: a parameter declared twice in `owner` (an action, or `derive` with its head).
pub(crate) fn parameter_twice(p: &ast::ParamDecl, owner: &str, first_span: Span) -> Diagnostic {
    Diagnostic::new(
        codes::E0210,
        format!("parameter `{}` of {owner} is declared twice", p.name.name),
        p.name.span,
    )
    .with_label("declared again here")
    .with_secondary(first_span, "first declared here")
    .with_hint("give each parameter its own name")
}

pub(crate) fn argument_type_mismatch(
    model: &model::Domain,
    pred: PredId,
    want: TypeId,
    (name, span): (&str, Span),
    got: TypeId,
    decl: (Span, &str),
) -> Diagnostic {
    Diagnostic::new(
        codes::E0212,
        format!(
            "`{}` expects a `{}` here, but `{name}` is a `{}`",
            model.pred(pred).name,
            model.ty(want).name,
            model.ty(got).name
        ),
        span,
    )
    .with_label(format!(
        "a `{}`, not a `{}`",
        model.ty(got).name,
        model.ty(want).name
    ))
    .with_secondary(decl.0, decl.1)
    .with_hint(signature(model, pred))
}

pub(crate) fn signature(domain: &model::Domain, pred: PredId) -> String {
    let p = domain.pred(pred);
    let types: Vec<&str> = p
        .params
        .iter()
        .map(|&t| domain.ty(t).name.as_str())
        .collect();
    format!("`{}` takes ({})", p.name, types.join(", "))
}

fn type_list(domain: &model::Domain) -> String {
    let names: Vec<&str> = domain.types.iter().map(|t| t.name.as_str()).collect();
    super::quoted_list(&names)
}

pub(crate) fn check_domain(ctx: &mut Ctx<'_>, d: &ast::Domain, warn: bool) -> CheckedDomain {
    let mut checked = CheckedDomain {
        model: model::Domain {
            name: d.name.name.clone(),
            span: d.name.span,
            types: vec![model::Type {
                name: "object".to_string(),
                parents: Vec::new(),
                span: d.name.span,
            }],
            preds: Vec::new(),
            actions: Vec::new(),
            rules: Vec::new(),
            attrs: Vec::new(),
        },
        type_index: HashMap::from([("object".to_string(), TypeId(0))]),
        pred_index: HashMap::new(),
        pred_used: Vec::new(),
        param_types: Vec::new(),
        intervals: Vec::new(),
        pending_pre: Vec::new(),
        pending_rules: Vec::new(),
    };
    declare_types(ctx, &mut checked, d);
    checked.compute_intervals();
    declare_preds(ctx, &mut checked, d);
    for action in &d.actions {
        if let Some(first) = checked.model.action_named(&action.name.name) {
            let first_span = checked.model.action(first).name_span;
            ctx.error(
                Diagnostic::new(
                    codes::E0206,
                    format!("action `{}` is defined twice", action.name.name),
                    action.name.span,
                )
                .with_label("defined again here")
                .with_secondary(first_span, "first defined here")
                .with_hint("rename one of them"),
            );
            continue;
        }
        let model_action = check_action(ctx, &mut checked, action, warn);
        checked.model.actions.push(model_action);
    }
    checked
}

fn declare_types(ctx: &mut Ctx<'_>, checked: &mut CheckedDomain, d: &ast::Domain) {
    let mut declared: Vec<&ast::TypeDecl> = Vec::new();
    for decl in &d.types {
        if let Some(&first) = checked.type_index.get(&decl.name.name) {
            let mut diag = Diagnostic::new(
                codes::E0202,
                format!("type `{}` is defined twice", decl.name.name),
                decl.name.span,
            )
            .with_label("defined again here");
            if first == TypeId(0) {
                diag = diag.with_hint("`object` is the built-in root type of every domain; types without a parent are its subtypes");
            } else {
                diag = diag
                    .with_secondary(checked.model.ty(first).span, "first defined here")
                    .with_hint("rename one of them, or remove the second");
            }
            ctx.error(diag);
            continue;
        }
        let id = TypeId(checked.model.types.len() as u32);
        checked.type_index.insert(decl.name.name.clone(), id);
        checked.model.types.push(model::Type {
            name: decl.name.name.clone(),
            parents: Vec::new(),
            span: decl.name.span,
        });
        declared.push(decl);
    }
    for (i, decl) in declared.iter().enumerate() {
        let parent = match &decl.parent {
            Some(parent) => checked.resolve_type(ctx, parent),
            None => TypeId(0),
        };
        if let Some(t) = checked.model.types.get_mut(i + 1) {
            t.parents = vec![parent];
        }
    }
    break_cycles(ctx, checked);
}

/// Types named in the label of a cycle; longer cycles are counted.
const CYCLE_NAMES: usize = 8;

/// Finds subtype cycles (each type has one parent), reports each once (E0213) and cuts it.
fn break_cycles(ctx: &mut Ctx<'_>, checked: &mut CheckedDomain) {
    let n = checked.model.types.len();
    // 0 = not visited, 1 = on the current walk, 2 = known to reach `object`.
    let mut state = vec![0u8; n];
    if let Some(s) = state.get_mut(0) {
        *s = 2;
    }
    for start in 1..n {
        let mut walk = Vec::new();
        let mut t = start;
        while state.get(t) == Some(&0) {
            state[t] = 1;
            walk.push(t);
            t = checked.model.types[t]
                .parents
                .first()
                .map_or(0, |p| p.idx());
        }
        if state.get(t) == Some(&1) {
            // `t` is on this walk: the cycle is walk[pos..].
            let pos = walk.iter().position(|&w| w == t).unwrap_or(0);
            let cycle: Vec<usize> = walk.get(pos..).map(<[usize]>::to_vec).unwrap_or_default();
            let Some(&first) = cycle.iter().min() else {
                continue;
            };
            let mut order: Vec<usize> = Vec::new();
            let mut at = first;
            loop {
                order.push(at);
                at = checked.model.types[at]
                    .parents
                    .first()
                    .map_or(0, |p| p.idx());
                if at == first || order.len() > cycle.len() {
                    break;
                }
            }
            // A long cycle is named by its first types; the count says how long it is.
            let mut chain: Vec<&str> = order
                .iter()
                .take(CYCLE_NAMES)
                .map(|&i| checked.model.types[i].name.as_str())
                .collect();
            if order.len() > CYCLE_NAMES {
                chain.push("…");
            }
            chain.push(checked.model.types[first].name.as_str());
            let first_ty = &checked.model.types[first];
            let mut diag = Diagnostic::new(
                codes::E0213,
                format!("cyclic subtypes: `{}` is its own supertype", first_ty.name),
                first_ty.span,
            )
            .with_label(match order.len() > CYCLE_NAMES {
                true => format!("the cycle {} ({} types)", chain.join(" : "), order.len()),
                false => format!("the cycle {}", chain.join(" : ")),
            })
            .with_hint("a type's parents must lead to `object`; remove one parent from the cycle");
            for &other in order.iter().skip(1).take(CYCLE_NAMES) {
                diag = diag.with_secondary(checked.model.types[other].span, "part of the cycle");
            }
            ctx.error(diag);
            checked.model.types[first].parents = vec![TypeId(0)];
        }
        for w in walk {
            state[w] = 2;
        }
    }
}

fn declare_preds(ctx: &mut Ctx<'_>, checked: &mut CheckedDomain, d: &ast::Domain) {
    for decl in &d.preds {
        if let Some(&first) = checked.pred_index.get(&decl.name.name) {
            let first_span = checked.model.pred(first).span;
            ctx.error(
                Diagnostic::new(
                    codes::E0204,
                    format!("predicate `{}` is defined twice", decl.name.name),
                    decl.name.span,
                )
                .with_label("defined again here")
                .with_secondary(first_span, "first defined here")
                .with_hint("rename one of them, or remove the second"),
            );
            continue;
        }
        let params: Vec<TypeId> = decl
            .params
            .iter()
            .map(|t| checked.resolve_type(ctx, t))
            .collect();
        let id = PredId(checked.model.preds.len() as u32);
        checked.pred_index.insert(decl.name.name.clone(), id);
        checked.model.preds.push(model::Predicate {
            name: decl.name.name.clone(),
            param_names: vec![String::new(); params.len()],
            params,
            span: decl.span,
        });
        checked.pred_used.push(false);
    }
}

fn check_action(
    ctx: &mut Ctx<'_>,
    checked: &mut CheckedDomain,
    a: &ast::ActionDecl,
    warn: bool,
) -> model::Action {
    let reported_before = ctx.reported();
    let mut params: Vec<model::Param> = Vec::new();
    for p in &a.params {
        if let Some(first) = params.iter().find(|q| q.name == p.name.name) {
            let first_span = first.span;
            ctx.error(parameter_twice(
                p,
                &format!("`{}`", a.name.name),
                first_span,
            ));
            continue;
        }
        let ty = checked.resolve_type(ctx, &p.ty);
        checked.param_types.push(ty);
        params.push(model::Param {
            name: p.name.name.clone(),
            ty,
            span: p.span,
        });
    }
    let mut used = vec![false; params.len()];
    let mut scope = ActionScope {
        action: &a.name.name,
        params: &params,
        used: &mut used,
    };
    let mut uses = Vec::new();
    for name in &a.uses {
        match scope.position(&name.name) {
            Some(i) => {
                if !uses.contains(&i) {
                    uses.push(i);
                }
            }
            None => scope.unknown_param(
                ctx,
                name,
                codes::E0217,
                "`uses` must name parameters of the action",
            ),
        }
    }
    let mut pre = Vec::new();
    for cond in &a.pre {
        match cond {
            ast::Cond::Lit(lit) => {
                if let Some(l) = schema_literal(ctx, checked, &mut scope, lit) {
                    pre.push(model::Condition::Lit(l));
                }
            }
            ast::Cond::Cmp {
                a: left,
                b: right,
                equal,
                span,
            } => {
                let l = scope.param(ctx, left);
                let r = scope.param(ctx, right);
                if let (Some(l), Some(r)) = (l, r) {
                    compare_types(ctx, checked, &scope, (left, l), (right, r), *equal, *span);
                    pre.push(model::Condition::Eq {
                        a: Term::Param(l),
                        b: Term::Param(r),
                        equal: *equal,
                        span: *span,
                    });
                }
            }
            ast::Cond::Expr(e) => {
                // Checked with the problem, which gives the attributes their shapes.
                let mut names = Vec::new();
                super::expr::names(e, &mut names);
                for name in &names {
                    scope.position(name);
                }
                let index = checked.model.actions.len();
                checked.pending_pre.push((index, e.clone()));
            }
        }
    }
    let mut eff = Vec::new();
    for lit in &a.eff {
        if let Some(l) = schema_literal(ctx, checked, &mut scope, lit) {
            eff.push(l);
        }
    }
    let mut bodies = a.bodies.iter();
    let body = bodies.next().map(|b| model::DoBlock {
        text: b.text.clone(),
        span: b.span,
    });
    if let Some(first) = a.bodies.first() {
        for extra in bodies {
            ctx.error(
                Diagnostic::new(
                    codes::E0224,
                    format!("action `{}` has more than one `do` block", a.name.name),
                    extra.keyword,
                )
                .with_label("second `do` block")
                .with_secondary(first.keyword, "first `do` block")
                .with_hint("merge them into one block"),
            );
        }
    }
    // After an error in the action, "unused" is likely a consequence (a misspelt use).
    if warn && ctx.reported() == reported_before {
        for (i, p) in params.iter().enumerate() {
            let in_body = a.bodies.iter().any(|b| mentions_word(&b.text, &p.name));
            if used.get(i) == Some(&false) && !in_body && !p.name.starts_with('_') {
                ctx.warning(
                    Diagnostic::new(
                        codes::W0202,
                        format!("parameter `{}` of `{}` is never used", p.name, a.name.name),
                        p.span,
                    )
                    .with_label("not used in `uses`, `pre`, `eff` or `do`")
                    .with_hint(format!("remove it, or name it `_{}` to keep it", p.name)),
                );
            }
        }
    }
    model::Action {
        name: a.name.name.clone(),
        name_span: a.name.span,
        span: a.span,
        params,
        uses,
        pre,
        num_pre: Vec::new(),
        eff,
        body,
    }
}

/// E0205: `a == b` or `a != b` between parameters no object can fill both of.
fn compare_types(
    ctx: &mut Ctx<'_>,
    checked: &CheckedDomain,
    scope: &ActionScope<'_>,
    (left, l): (&Ident, u32),
    (right, r): (&Ident, u32),
    equal: bool,
    span: Span,
) {
    let (Some(lp), Some(rp)) = (scope.params.get(l as usize), scope.params.get(r as usize)) else {
        return;
    };
    let model = &checked.model;
    if checked.fits(lp.ty, rp.ty) || checked.fits(rp.ty, lp.ty) {
        return;
    }
    let outcome = if equal { "never holds" } else { "always holds" };
    ctx.error(
        Diagnostic::new(
            codes::E0205,
            format!(
                "`{}` is a `{}` and `{}` is a `{}`: no object is both, so this comparison {outcome}",
                left.name,
                model.ty(lp.ty).name,
                right.name,
                model.ty(rp.ty).name
            ),
            span,
        )
        .with_label(format!("compares unrelated types, {outcome}"))
        .with_secondary(lp.span, "declared here")
        .with_secondary(rp.span, "declared here")
        .with_hint(if equal {
            "the action could never be applied: check the parameter types"
        } else {
            "remove the comparison, or check the parameter types"
        }),
    );
}

/// Whether `word` occurs in `text` as a whole identifier.
fn mentions_word(text: &str, word: &str) -> bool {
    let is_ident = |c: char| c == '_' || c.is_alphanumeric();
    text.match_indices(word).any(|(at, _)| {
        let before = text.get(..at).and_then(|s| s.chars().next_back());
        let after = text.get(at + word.len()..).and_then(|s| s.chars().next());
        !before.is_some_and(is_ident) && !after.is_some_and(is_ident)
    })
}

/// The parameters of the action being checked, and which of them are mentioned.
struct ActionScope<'a> {
    action: &'a str,
    params: &'a [model::Param],
    used: &'a mut Vec<bool>,
}

impl ActionScope<'_> {
    fn position(&mut self, name: &str) -> Option<u32> {
        let i = self.params.iter().position(|p| p.name == name)?;
        if let Some(u) = self.used.get_mut(i) {
            *u = true;
        }
        Some(i as u32)
    }

    fn param(&mut self, ctx: &mut Ctx<'_>, name: &Ident) -> Option<u32> {
        let found = self.position(&name.name);
        if found.is_none() {
            self.unknown_param(
                ctx,
                name,
                codes::E0209,
                "inside an action, atoms name its parameters",
            );
        }
        found
    }

    fn unknown_param(&self, ctx: &mut Ctx<'_>, name: &Ident, code: codes::Code, rule: &str) {
        let names = self.params.iter().map(|p| p.name.as_str());
        let list: Vec<&str> = self.params.iter().map(|p| p.name.as_str()).collect();
        let fallback = if list.is_empty() {
            format!("{rule}; `{}` has none", self.action)
        } else {
            format!("{rule}: {}", super::quoted_list(&list))
        };
        let context = format!(" in action `{}`", self.action);
        ctx.unknown_in(code, "parameter", &context, name, names, Some(fallback));
    }
}

fn schema_literal(
    ctx: &mut Ctx<'_>,
    checked: &mut CheckedDomain,
    scope: &mut ActionScope<'_>,
    lit: &ast::Lit,
) -> Option<model::Literal> {
    let atom_span = lit.pred.span.to(lit.span);
    // The predicate first, then its arguments: diagnostics come in the order they are written.
    let pred = checked.resolve_pred(ctx, &lit.pred, lit.args.len(), atom_span);
    let args: Vec<Option<u32>> = lit.args.iter().map(|arg| scope.param(ctx, arg)).collect();
    let pred = pred?;
    let mut terms = Vec::new();
    let mut ok = true;
    for ((arg, index), &want) in lit
        .args
        .iter()
        .zip(&args)
        .zip(&checked.model.pred(pred).params)
    {
        let Some(index) = *index else {
            ok = false;
            continue;
        };
        let Some(param) = scope.params.get(index as usize) else {
            continue;
        };
        if !checked.fits(param.ty, want) {
            ctx.error(argument_type_mismatch(
                &checked.model,
                pred,
                want,
                (&arg.name, arg.span),
                param.ty,
                (param.span, "the parameter is declared here"),
            ));
            ok = false;
        }
        terms.push(Term::Param(index));
    }
    ok.then_some(model::Literal {
        positive: lit.positive,
        atom: model::Atom {
            pred,
            args: terms,
            span: atom_span,
        },
    })
}

/// W0201 for predicates of a domain of the user's file that nothing mentions.
pub(crate) fn warn_unused_preds(ctx: &mut Ctx<'_>, checked: &CheckedDomain) {
    for (pred, used) in checked.model.preds.iter().zip(&checked.pred_used) {
        if !used {
            ctx.warning(
                Diagnostic::new(
                    codes::W0201,
                    format!("predicate `{}` is never used", pred.name),
                    pred.span,
                )
                .with_label("no action, `init` or `goal` mentions it")
                .with_hint("remove it, or use it in an action"),
            );
        }
    }
}
