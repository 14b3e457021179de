//! Checking one problem against its checked domain: objects (types, duplicates, attribute
//! shapes from the prelude's table), `init` and `goal` atoms, into a `model::Problem`.
//! Knows nothing of other problems or of planning.

use crate::codes;
use std::collections::HashMap;

use indexmap::IndexMap;

use crate::ast::{self, AttrValue};
use crate::diagnostic::Diagnostic;
use crate::model::{self, ObjectId, PredId, TypeId};
use crate::prelude::{AttrRule, AttrShape};
use crate::span::Span;

use super::Ctx;
use super::domain::{CheckedDomain, argument_type_mismatch, plural};

pub(crate) fn check_problem(
    ctx: &mut Ctx<'_>,
    p: &ast::Problem,
    checked: &mut CheckedDomain,
    attrs: &[AttrRule],
) -> model::Problem {
    let mut objects: Vec<model::Object> = Vec::new();
    let mut index: HashMap<&str, ObjectId> = HashMap::new();
    for decl in &p.objects {
        let ty = checked.resolve_type(ctx, &decl.ty);
        let values = check_attrs(ctx, checked, decl, ty, attrs);
        for name in &decl.names {
            if let Some(&first) = index.get(name.name.as_str()) {
                let first_span = objects.get(first.idx()).map_or(name.span, |o| o.span);
                ctx.error(
                    Diagnostic::new(
                        codes::E0208,
                        format!("object `{}` is declared twice", name.name),
                        name.span,
                    )
                    .with_label("declared again here")
                    .with_secondary(first_span, "first declared here")
                    .with_hint("give each object its own name"),
                );
                continue;
            }
            index.insert(name.name.as_str(), ObjectId(objects.len() as u32));
            objects.push(model::Object {
                name: name.name.clone(),
                ty,
                attrs: values.clone(),
                span: name.span,
            });
        }
    }
    warn_untouchable_objects(ctx, checked, &objects);
    super::derive::finish(ctx, checked, &objects, attrs);
    super::derive::warn_missing_attrs(ctx, &checked.model, &objects);

    let scope = Ground {
        objects: &objects,
        index: &index,
    };
    let mut init = Vec::new();
    let mut seen: HashMap<(PredId, Vec<ObjectId>), Span> = HashMap::new();
    for lit in &p.init {
        if !lit.positive {
            ctx.error(
                Diagnostic::new(codes::E0216, format!("negative atom `!{}(…)` in `init`", lit.pred.name), lit.span)
                    .with_label("`init` lists only what is true")
                    .with_hint("everything not listed in `init` is false already (closed world): remove this line"),
            );
            continue;
        }
        if let Some(atom) = scope.atom(ctx, checked, lit) {
            note_duplicate(ctx, &mut seen, &atom, "`init`");
            init.push(atom);
        }
    }
    super::derive::warn_contradicted(ctx, &checked.model, &objects, &init);
    let mut goal = Vec::new();
    let mut seen_goal: HashMap<(bool, PredId, Vec<ObjectId>), Span> = HashMap::new();
    for lit in &p.goal {
        if let Some(atom) = scope.atom(ctx, checked, lit) {
            let key = (lit.positive, atom.pred, atom.args.clone());
            if let Some(&first) = seen_goal.get(&key) {
                ctx.warning(
                    Diagnostic::new(codes::W0205, "this goal is listed twice", atom.span)
                        .with_label("listed again here")
                        .with_secondary(first, "first listed here")
                        .with_hint("remove one of them"),
                );
            } else {
                seen_goal.insert(key, atom.span);
            }
            goal.push(model::GroundLiteral {
                positive: lit.positive,
                atom,
            });
        }
    }
    model::Problem {
        name: p.name.name.clone(),
        span: p.name.span,
        objects,
        init,
        goal,
    }
}

fn note_duplicate(
    ctx: &mut Ctx<'_>,
    seen: &mut HashMap<(PredId, Vec<ObjectId>), Span>,
    atom: &model::GroundAtom,
    section: &str,
) {
    let key = (atom.pred, atom.args.clone());
    match seen.get(&key) {
        Some(&first) => ctx.warning(
            Diagnostic::new(
                codes::W0205,
                format!("this fact is listed twice in {section}"),
                atom.span,
            )
            .with_label("listed again here")
            .with_secondary(first, "first listed here")
            .with_hint("remove one of them"),
        ),
        None => {
            seen.insert(key, atom.span);
        }
    }
}

/// The problem's objects, for resolving ground atoms.
struct Ground<'a> {
    objects: &'a [model::Object],
    index: &'a HashMap<&'a str, ObjectId>,
}

impl Ground<'_> {
    fn atom(
        &self,
        ctx: &mut Ctx<'_>,
        checked: &mut CheckedDomain,
        lit: &ast::Lit,
    ) -> Option<model::GroundAtom> {
        let atom_span = lit.pred.span.to(lit.span);
        // The predicate first, then its arguments: diagnostics come in the order they are written.
        let pred = checked.resolve_pred(ctx, &lit.pred, lit.args.len(), atom_span);
        let args: Vec<Option<ObjectId>> = lit.args.iter().map(|a| self.object(ctx, a)).collect();
        let pred = pred?;
        let mut ids = Vec::new();
        let mut ok = true;
        for ((arg, id), &want) in lit
            .args
            .iter()
            .zip(&args)
            .zip(&checked.model.pred(pred).params)
        {
            let Some(id) = *id else {
                ok = false;
                continue;
            };
            let Some(object) = self.objects.get(id.idx()) else {
                continue;
            };
            if !checked.fits(object.ty, want) {
                ctx.error(argument_type_mismatch(
                    &checked.model,
                    pred,
                    want,
                    (&arg.name, arg.span),
                    object.ty,
                    (object.span, "the object is declared here"),
                ));
                ok = false;
            }
            ids.push(id);
        }
        ok.then_some(model::GroundAtom {
            pred,
            args: ids,
            span: atom_span,
        })
    }

    fn object(&self, ctx: &mut Ctx<'_>, name: &ast::Ident) -> Option<ObjectId> {
        let found = self.index.get(name.name.as_str()).copied();
        if found.is_none() {
            let names = self.objects.iter().map(|o| o.name.as_str());
            let fallback = if self.objects.is_empty() {
                Some("declare it in `objects { … }`".to_string())
            } else {
                Some(format!(
                    "declare it in `objects {{ … }}`, e.g. `{}: TYPE;`",
                    name.name
                ))
            };
            ctx.unknown(codes::E0207, "object", name, names, fallback);
        }
        found
    }
}

/// Checks an object declaration's attributes against the rules that apply to its type
/// (rules for the type or a supertype). Without any rules (a domain of the user's own) any
/// numeric attribute is accepted.
fn check_attrs(
    ctx: &mut Ctx<'_>,
    checked: &CheckedDomain,
    decl: &ast::ObjectDecl,
    ty: TypeId,
    rules: &[AttrRule],
) -> IndexMap<String, (model::Value, Span)> {
    let applicable: Vec<&AttrRule> = rules
        .iter()
        .filter(|r| checked.type_id(r.ty).is_some_and(|rt| checked.fits(ty, rt)))
        .collect();
    let ty_name = checked.model.ty(ty).name.as_str();
    let mut values: IndexMap<String, (model::Value, Span)> = IndexMap::new();
    let mut first_spans: HashMap<&str, Span> = HashMap::new();
    for attr in &decl.attrs {
        let name = attr.name.name.as_str();
        if let Some(&first) = first_spans.get(name) {
            ctx.error(
                Diagnostic::new(
                    codes::E0220,
                    format!("attribute `{name}` is given twice"),
                    attr.name.span,
                )
                .with_label("given again here")
                .with_secondary(first, "first given here")
                .with_hint("keep one value"),
            );
            continue;
        }
        first_spans.insert(name, attr.name.span);
        let value = match &attr.value {
            AttrValue::Number(n) => model::Value::Number(*n),
            AttrValue::List(ns) => model::Value::List(ns.clone()),
        };
        if !rules.is_empty() && ty != TypeId(0) {
            let Some(rule) = applicable.iter().find(|r| r.name == name) else {
                let names: Vec<&str> = applicable.iter().map(|r| r.name).collect();
                let fallback = if names.is_empty() {
                    format!("objects of type `{ty_name}` take no attributes")
                } else {
                    format!("a `{ty_name}` takes {}", super::quoted_list(&names))
                };
                let context = format!(" for a `{ty_name}`");
                ctx.unknown_in(
                    codes::E0219,
                    "attribute",
                    &context,
                    &attr.name,
                    names.iter().copied(),
                    Some(fallback),
                );
                continue;
            };
            if let Some(found) = shape_mismatch(rule.shape, &value) {
                ctx.error(
                    Diagnostic::new(
                        codes::E0218,
                        format!(
                            "attribute `{name}` of a `{}` must be {}, found {found}",
                            rule.ty,
                            shape_text(rule.shape)
                        ),
                        attr.value_span,
                    )
                    .with_label(format!("expected {}", shape_text(rule.shape)))
                    .with_hint(format!("`{name}`: {}", rule.doc)),
                );
                continue;
            }
        }
        values.insert(name.to_string(), (value, attr.value_span));
    }
    values
}

fn shape_text(shape: AttrShape) -> String {
    match shape {
        AttrShape::Number => "a number".to_string(),
        AttrShape::List(n) => format!("a list of {}", plural(n, "number")),
    }
}

/// What was found instead, if the value does not have the shape.
fn shape_mismatch(shape: AttrShape, value: &model::Value) -> Option<String> {
    match (shape, value) {
        (AttrShape::Number, model::Value::Number(_)) => None,
        (AttrShape::List(n), model::Value::List(v)) if v.len() == n => None,
        (AttrShape::Number | AttrShape::List(_), model::Value::List(v)) => {
            Some(format!("a list of {}", plural(v.len(), "number")))
        }
        (AttrShape::List(_), model::Value::Number(_)) => Some("a number".to_string()),
    }
}

/// W0203: objects whose type no action parameter accepts can only sit in facts.
fn warn_untouchable_objects(ctx: &mut Ctx<'_>, checked: &CheckedDomain, objects: &[model::Object]) {
    let mut reported: Vec<TypeId> = Vec::new();
    for object in objects {
        let takes = checked
            .param_types
            .iter()
            .any(|&p| checked.fits(object.ty, p));
        // Objects of an unknown type were given `object`; the error says enough.
        if takes || object.ty == TypeId(0) || reported.contains(&object.ty) {
            continue;
        }
        reported.push(object.ty);
        let ty_name = &checked.model.ty(object.ty).name;
        ctx.warning(
            Diagnostic::new(
                codes::W0203,
                format!("no action takes an object of type `{ty_name}`"),
                object.span,
            )
            .with_label(format!("`{}` is a `{ty_name}`", object.name))
            .with_hint(
                "no action can act on it; check its type, or add an action with such a parameter",
            ),
        );
    }
}
