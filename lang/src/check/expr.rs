//! Checking expressions (in an action's `pre` and in `derive` rules) into `model::Expr`: names
//! resolve to parameters, attributes to the shapes the problem's objects (or the module's
//! attribute table) give them, built-in functions to their signatures; numbers, vectors,
//! conditions and objects are kept apart (E0230–E0236). Runs at problem time, when the
//! attributes' shapes are known. Knows nothing of evaluation or planning.

// `Ty` is this file's own small enum; its "anything else" arms are the error reports.
#![allow(clippy::wildcard_enum_match_arm)]

use crate::ast::{self, ExprKind, Ident};
use crate::codes;
use crate::diagnostic::Diagnostic;
use crate::model::{self, AttrId, BinOp, CmpOp, Expr, Func, Term, TypeId};
use crate::prelude::AttrShape;
use crate::span::Span;

use super::Ctx;

/// The type of a checked expression.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Ty {
    Num,
    Vec(u8),
    Bool,
    /// A bare parameter: an object (index into the scope's parameters).
    Obj(u32),
    /// An error was reported inside: say nothing more about it.
    Bad,
}

impl Ty {
    fn describe(self) -> String {
        match self {
            Ty::Num => "a number".to_string(),
            Ty::Vec(n) => format!("a vector of {n}"),
            Ty::Bool => "a condition".to_string(),
            Ty::Obj(_) => "an object".to_string(),
            Ty::Bad => "unknown".to_string(),
        }
    }
}

/// What the checker needs from the problem: the shape of an attribute on objects of a type,
/// and the attributes such objects have (for hints).
pub(crate) trait Shapes {
    fn shape(&self, ty: TypeId, attr: &str) -> Option<AttrShape>;
    fn known(&self, ty: TypeId) -> Vec<String>;
    fn type_name(&self, ty: TypeId) -> String;
    fn is_pred(&self, name: &str) -> bool;
}

/// The parameters an expression may name, and where it stands (for messages).
pub(crate) struct Scope<'a> {
    pub params: &'a [model::Param],
    pub context: String,
}

pub(crate) struct ExprChecker<'a, 'c, 'd> {
    pub ctx: &'a mut Ctx<'d>,
    pub shapes: &'a dyn Shapes,
    pub attrs: &'a mut Vec<String>,
    pub scope: Scope<'c>,
}

fn type_error(message: String, span: Span, label: String, hint: &str) -> Diagnostic {
    Diagnostic::new(codes::E0232, message, span)
        .with_label(label)
        .with_hint(hint)
}

impl ExprChecker<'_, '_, '_> {
    /// A whole condition: must be true or false.
    pub(crate) fn condition(&mut self, e: &ast::Expr) -> Option<Expr> {
        let (expr, ty) = self.check(e);
        match ty {
            Ty::Bool => expr,
            Ty::Bad => None,
            other => {
                self.ctx.error(type_error(
                    format!(
                        "a condition must be true or false, but this is {}",
                        other.describe()
                    ),
                    e.span,
                    format!("{}, not a condition", other.describe()),
                    "compare it: `distance(r.base, p.at) <= r.reach`, `t.length > 200`",
                ));
                None
            }
        }
    }

    fn intern(&mut self, name: &str) -> AttrId {
        match self.attrs.iter().position(|a| a == name) {
            Some(i) => AttrId(i as u32),
            None => {
                self.attrs.push(name.to_string());
                AttrId(self.attrs.len() as u32 - 1)
            }
        }
    }

    fn param(&mut self, name: &Ident) -> Option<u32> {
        let found = self.scope.params.iter().position(|p| p.name == name.name);
        if found.is_none() {
            let names: Vec<&str> = self.scope.params.iter().map(|p| p.name.as_str()).collect();
            let fallback = format!(
                "an expression names parameters and their attributes: {}",
                super::quoted_list(&names)
            );
            let context = format!(" in {}", self.scope.context);
            self.ctx.unknown_in(
                codes::E0209,
                "parameter",
                &context,
                name,
                names.iter().copied(),
                Some(fallback),
            );
        }
        found.map(|i| i as u32)
    }

    fn param_type(&self, i: u32) -> TypeId {
        self.scope
            .params
            .get(i as usize)
            .map_or(TypeId(0), |p| p.ty)
    }

    /// E0236: an object where a number is needed.
    fn object_not_number(&mut self, i: u32, span: Span) {
        let ty = self.param_type(i);
        let name = self
            .scope
            .params
            .get(i as usize)
            .map_or("?", |p| p.name.as_str());
        let known = self.shapes.known(ty);
        let hint = match known.first() {
            Some(a) => format!("write one of its attributes, e.g. `{name}.{a}`"),
            None => format!("write one of its attributes, e.g. `{name}.length`"),
        };
        self.ctx.error(
            Diagnostic::new(
                codes::E0236,
                format!(
                    "`{name}` is an object (a `{}`), not a number",
                    self.shapes.type_name(ty)
                ),
                span,
            )
            .with_label("an object")
            .with_hint(hint),
        );
    }

    /// The value of a sub-expression that must be a number or a vector (not a bare object).
    fn value(&mut self, e: &ast::Expr) -> (Option<Expr>, Ty) {
        let (expr, ty) = self.check(e);
        if let Ty::Obj(i) = ty {
            self.object_not_number(i, e.span);
            return (None, Ty::Bad);
        }
        (expr, ty)
    }

    fn check(&mut self, e: &ast::Expr) -> (Option<Expr>, Ty) {
        match &e.kind {
            ExprKind::Number(n) => (Some(Expr::Number(*n)), Ty::Num),
            ExprKind::Name(name) => match self.param(name) {
                Some(i) => (None, Ty::Obj(i)),
                None => (None, Ty::Bad),
            },
            ExprKind::List(items) => {
                let mut out = Vec::new();
                let mut bad = false;
                for item in items {
                    let (x, ty) = self.value(item);
                    match ty {
                        Ty::Num => out.extend(x),
                        Ty::Bad => bad = true,
                        other => {
                            bad = true;
                            self.ctx.error(type_error(
                                format!(
                                    "a vector's components are numbers, but this is {}",
                                    other.describe()
                                ),
                                item.span,
                                other.describe(),
                                "write `[x, y]` or `[x, y, z]` with numbers",
                            ));
                        }
                    }
                }
                if bad {
                    return (None, Ty::Bad);
                }
                if !(2..=3).contains(&items.len()) {
                    self.ctx.error(type_error(
                        format!("a vector has 2 or 3 components, this one {}", items.len()),
                        e.span,
                        format!("{} components", items.len()),
                        "write `[x, y]` or `[x, y, z]`",
                    ));
                    return (None, Ty::Bad);
                }
                (Some(Expr::List(out)), Ty::Vec(items.len() as u8))
            }
            ExprKind::Field(base, field) => self.field(base, field, e.span),
            ExprKind::Index(base, n, at) => {
                let (b, ty) = self.value(base);
                match ty {
                    Ty::Bad => (None, Ty::Bad),
                    Ty::Vec(k) if n.fract() == 0.0 && *n >= 0.0 && (*n as usize) < k as usize => {
                        (b.map(|b| Expr::Index(Box::new(b), *n as usize)), Ty::Num)
                    }
                    Ty::Vec(k) => {
                        self.ctx.error(type_error(
                            format!(
                                "a vector of {k} has no component [{}]",
                                crate::eval::fmt_num(*n)
                            ),
                            *at,
                            format!("components are 0 to {}", k.saturating_sub(1)),
                            "index from 0: `[0]` is x, `[1]` is y",
                        ));
                        (None, Ty::Bad)
                    }
                    other => {
                        self.ctx.error(type_error(
                            format!(
                                "only a vector has components, but this is {}",
                                other.describe()
                            ),
                            *at,
                            format!("indexes {}", other.describe()),
                            "index a vector attribute: `f.at[0]`",
                        ));
                        (None, Ty::Bad)
                    }
                }
            }
            ExprKind::Neg(inner) => {
                let (x, ty) = self.value(inner);
                match ty {
                    Ty::Num | Ty::Vec(_) => (x.map(|x| Expr::Neg(Box::new(x))), ty),
                    Ty::Bad => (None, Ty::Bad),
                    other => {
                        self.ctx.error(type_error(
                            format!(
                                "`-` needs a number or a vector, but this is {}",
                                other.describe()
                            ),
                            inner.span,
                            other.describe(),
                            "negate numbers only",
                        ));
                        (None, Ty::Bad)
                    }
                }
            }
            ExprKind::Not(inner) => {
                let (x, ty) = self.check(inner);
                match ty {
                    Ty::Bool => (x.map(|x| Expr::Not(Box::new(x))), Ty::Bool),
                    Ty::Bad => (None, Ty::Bad),
                    other => {
                        self.ctx.error(type_error(
                            format!("`not` needs a condition, but this is {}", other.describe()),
                            inner.span,
                            other.describe(),
                            "negate a comparison: `not (t.length > 300)`",
                        ));
                        (None, Ty::Bad)
                    }
                }
            }
            ExprKind::Binary(op, a, b) => self.binary(*op, a, b, e.span),
            ExprKind::Compare(op, a, b, tol) => self.compare(*op, a, b, tol.as_deref(), e.span),
            ExprKind::Call(name, args) => self.call(name, args, e.span),
        }
    }

    fn field(&mut self, base: &ast::Expr, field: &Ident, span: Span) -> (Option<Expr>, Ty) {
        let (b, ty) = self.check(base);
        match ty {
            Ty::Bad => (None, Ty::Bad),
            Ty::Obj(i) => {
                let obj_ty = self.param_type(i);
                match self.shapes.shape(obj_ty, &field.name) {
                    Some(shape) => {
                        let attr = self.intern(&field.name);
                        let ty = match shape {
                            AttrShape::Number => Ty::Num,
                            AttrShape::List(n) if (2..=3).contains(&n) => Ty::Vec(n as u8),
                            AttrShape::List(_) => Ty::Bad,
                        };
                        (Some(Expr::Attr(Term::Param(i), attr)), ty)
                    }
                    None => {
                        let known = self.shapes.known(obj_ty);
                        let ty_name = self.shapes.type_name(obj_ty);
                        let fallback = if known.is_empty() {
                            format!("no `{ty_name}` object of this problem has attributes")
                        } else {
                            let names: Vec<&str> = known.iter().map(String::as_str).collect();
                            format!("a `{ty_name}` has {}", super::quoted_list(&names))
                        };
                        let context = format!(" for a `{ty_name}`");
                        self.ctx.unknown_in(
                            codes::E0230,
                            "attribute",
                            &context,
                            field,
                            known.iter().map(String::as_str),
                            Some(fallback),
                        );
                        (None, Ty::Bad)
                    }
                }
            }
            Ty::Vec(k) => {
                let index = match field.name.as_str() {
                    "x" => Some(0),
                    "y" => Some(1),
                    "z" => Some(2),
                    _ => None,
                };
                match index {
                    Some(i) if i < k as usize => (b.map(|b| Expr::Index(Box::new(b), i)), Ty::Num),
                    _ => {
                        self.ctx.error(type_error(
                            format!("a vector of {k} has no component `.{}`", field.name),
                            field.span,
                            "no such component".to_string(),
                            "a vector's components are `.x`, `.y` (and `.z`), or `[0]`, `[1]`, `[2]`",
                        ));
                        (None, Ty::Bad)
                    }
                }
            }
            other => {
                self.ctx.error(type_error(
                    format!(
                        "`.{}` of {}: only objects have attributes and vectors components",
                        field.name,
                        other.describe()
                    ),
                    span,
                    other.describe(),
                    "write `param.attribute`, e.g. `r.reach`",
                ));
                (None, Ty::Bad)
            }
        }
    }

    fn binary(
        &mut self,
        op: BinOp,
        a: &ast::Expr,
        b: &ast::Expr,
        span: Span,
    ) -> (Option<Expr>, Ty) {
        if matches!(op, BinOp::And | BinOp::Or) {
            let (x, tx) = self.check(a);
            let (y, ty) = self.check(b);
            for (side, t) in [(a, tx), (b, ty)] {
                if !matches!(t, Ty::Bool | Ty::Bad) {
                    self.ctx.error(type_error(
                        format!(
                            "`{}` joins conditions, but this is {}",
                            op.symbol(),
                            t.describe()
                        ),
                        side.span,
                        t.describe(),
                        "compare it first: `t.length > 200`",
                    ));
                    return (None, Ty::Bad);
                }
            }
            if tx == Ty::Bad || ty == Ty::Bad {
                return (None, Ty::Bad);
            }
            let e = x
                .zip(y)
                .map(|(x, y)| Expr::Binary(op, Box::new(x), Box::new(y)));
            return (e, Ty::Bool);
        }
        let (x, tx) = self.value(a);
        let (y, ty) = self.value(b);
        if tx == Ty::Bad || ty == Ty::Bad {
            return (None, Ty::Bad);
        }
        let result = match (op, tx, ty) {
            (_, Ty::Num, Ty::Num) => Some(Ty::Num),
            (BinOp::Add | BinOp::Sub, Ty::Vec(n), Ty::Vec(m)) if n == m => Some(Ty::Vec(n)),
            (BinOp::Mul, Ty::Vec(n), Ty::Num) | (BinOp::Mul, Ty::Num, Ty::Vec(n)) => {
                Some(Ty::Vec(n))
            }
            (BinOp::Div, Ty::Vec(n), Ty::Num) => Some(Ty::Vec(n)),
            _ => None,
        };
        let Some(result) = result else {
            self.ctx.error(type_error(
                format!(
                    "`{}` between {} and {}",
                    op.symbol(),
                    tx.describe(),
                    ty.describe()
                ),
                span,
                "these do not combine".to_string(),
                "vectors add to vectors of the same size and scale by numbers; use `norm(v)` or `v.x` for a number",
            ));
            return (None, Ty::Bad);
        };
        if op == BinOp::Div
            && let Some(y) = &y
            && constant(y) == Some(0.0)
        {
            self.ctx.error(
                Diagnostic::new(codes::E0233, "division by zero", b.span)
                    .with_label("this is always 0")
                    .with_hint("divide by a number that is not zero"),
            );
            return (None, Ty::Bad);
        }
        let e = x
            .zip(y)
            .map(|(x, y)| Expr::Binary(op, Box::new(x), Box::new(y)));
        (e, result)
    }

    fn compare(
        &mut self,
        op: CmpOp,
        a: &ast::Expr,
        b: &ast::Expr,
        tol: Option<&ast::Expr>,
        span: Span,
    ) -> (Option<Expr>, Ty) {
        let (x, tx) = self.check(a);
        let (y, ty) = self.check(b);
        // Objects compare by identity.
        if let (Ty::Obj(i), Ty::Obj(j)) = (tx, ty)
            && matches!(op, CmpOp::Eq | CmpOp::Ne)
            && tol.is_none()
        {
            return (
                Some(Expr::Same(Term::Param(i), Term::Param(j), op == CmpOp::Eq)),
                Ty::Bool,
            );
        }
        for (side, t) in [(a, tx), (b, ty)] {
            if let Ty::Obj(i) = t {
                self.object_not_number(i, side.span);
                return (None, Ty::Bad);
            }
        }
        let t = match tol {
            Some(t) => {
                let (z, tz) = self.value(t);
                match tz {
                    Ty::Num => z.map(Box::new).map(Some),
                    Ty::Bad => return (None, Ty::Bad),
                    other => {
                        self.ctx.error(type_error(
                            format!("a tolerance is a number, but this is {}", other.describe()),
                            t.span,
                            other.describe(),
                            "write `a == b within 0.5`",
                        ));
                        return (None, Ty::Bad);
                    }
                }
            }
            None => Some(None),
        };
        match (tx, ty) {
            (Ty::Num, Ty::Num) => {}
            (Ty::Bad, _) | (_, Ty::Bad) => return (None, Ty::Bad),
            _ => {
                let vector = matches!(tx, Ty::Vec(_)) || matches!(ty, Ty::Vec(_));
                self.ctx.error(type_error(
                    format!(
                        "`{}` compares numbers, but this compares {} with {}",
                        op.symbol(),
                        tx.describe(),
                        ty.describe()
                    ),
                    span,
                    format!("{} against {}", tx.describe(), ty.describe()),
                    if vector {
                        "compare a vector's length with `norm(v)`, a component with `v.x`, or two points with `distance(p, q)`"
                    } else {
                        "both sides must be numbers"
                    },
                ));
                return (None, Ty::Bad);
            }
        }
        let e = match (x, y, t) {
            (Some(x), Some(y), Some(t)) => Some(Expr::Compare(op, Box::new(x), Box::new(y), t)),
            _ => None,
        };
        (e, Ty::Bool)
    }

    fn call(&mut self, name: &Ident, args: &[ast::Expr], span: Span) -> (Option<Expr>, Ty) {
        let Some(func) = Func::named(&name.name) else {
            if self.shapes.is_pred(&name.name) {
                self.ctx.error(
                    Diagnostic::new(
                        codes::E0236,
                        format!("predicate `{}` inside an expression", name.name),
                        span,
                    )
                    .with_label("a predicate, not a number")
                    .with_hint("an atom with plain parameters is a condition of its own: list it beside the others with `,`"),
                );
                return (None, Ty::Bad);
            }
            let names: Vec<&str> = Func::ALL.iter().map(|f| f.name()).collect();
            let fallback = format!("the functions are {}", super::quoted_list(&names));
            self.ctx.unknown(
                codes::E0234,
                "function",
                name,
                names.iter().copied(),
                Some(fallback),
            );
            return (None, Ty::Bad);
        };
        let mut checked = Vec::new();
        let mut types = Vec::new();
        for a in args {
            let (x, t) = self.value(a);
            if t == Ty::Bad {
                return (None, Ty::Bad);
            }
            checked.push(x);
            types.push(t);
        }
        let (arity, signature): (std::ops::RangeInclusive<usize>, &str) = match func {
            Func::Distance => (2..=2, "distance(point, point)"),
            Func::Dot => (2..=2, "dot(vector, vector)"),
            Func::Cross => (2..=2, "cross(vector of 2, vector of 2)"),
            Func::Norm => (1..=1, "norm(vector)"),
            Func::Abs => (1..=1, "abs(number)"),
            Func::Sqrt => (1..=1, "sqrt(number)"),
            Func::Sin => (1..=1, "sin(degrees)"),
            Func::Cos => (1..=1, "cos(degrees)"),
            Func::Dir => (1..=1, "dir(degrees)"),
            Func::AngleDiff => (2..=2, "angle_diff(degrees, degrees)"),
            Func::Min => (2..=usize::MAX, "min(number, number, …)"),
            Func::Max => (2..=usize::MAX, "max(number, number, …)"),
        };
        if !arity.contains(&args.len()) {
            self.ctx.error(
                Diagnostic::new(
                    codes::E0235,
                    format!(
                        "`{}` takes {} but {} {} given",
                        func.name(),
                        match (arity.start(), arity.end()) {
                            (1, 1) => "1 argument".to_string(),
                            (s, e) if s == e => format!("{s} arguments"),
                            (s, _) => format!("{s} or more arguments"),
                        },
                        args.len(),
                        if args.len() == 1 { "was" } else { "were" }
                    ),
                    span,
                )
                .with_label(format!("{} given here", args.len()))
                .with_hint(format!("write `{signature}`")),
            );
            return (None, Ty::Bad);
        }
        let ok = match func {
            Func::Distance | Func::Dot => {
                matches!((types[0], types[1]), (Ty::Vec(n), Ty::Vec(m)) if n == m)
            }
            Func::Cross => types.iter().all(|t| *t == Ty::Vec(2)),
            Func::Norm => matches!(types[0], Ty::Vec(_)),
            _ => types.iter().all(|t| *t == Ty::Num),
        };
        if !ok {
            let got: Vec<String> = types.iter().map(|t| t.describe()).collect();
            self.ctx.error(type_error(
                format!("`{}` is given {}", func.name(), got.join(" and ")),
                span,
                "arguments of the wrong kind".to_string(),
                &format!("write `{signature}`"),
            ));
            return (None, Ty::Bad);
        }
        let result = match func {
            Func::Dir => Ty::Vec(2),
            _ => Ty::Num,
        };
        let all: Option<Vec<Expr>> = checked.into_iter().collect();
        (all.map(|a| Expr::Call(func, a)), result)
    }
}

/// The value of an expression that reads no attribute.
fn constant(e: &Expr) -> Option<f64> {
    fn reads(e: &Expr) -> bool {
        match e {
            Expr::Attr(..) | Expr::Same(..) => true,
            Expr::Number(_) => false,
            Expr::List(items) | Expr::Call(_, items) => items.iter().any(reads),
            Expr::Index(x, _) | Expr::Neg(x) | Expr::Not(x) => reads(x),
            Expr::Binary(_, a, b) => reads(a) || reads(b),
            Expr::Compare(_, a, b, t) => reads(a) || reads(b) || t.as_deref().is_some_and(reads),
        }
    }
    if reads(e) {
        return None;
    }
    let empty = crate::eval::AttrTable::empty();
    match crate::eval::eval(e, &[], &empty) {
        Ok(crate::eval::Val::Num(n)) => Some(n),
        _ => None,
    }
}

/// Names an expression mentions, for "parameter never used".
pub(crate) fn names(e: &ast::Expr, out: &mut Vec<String>) {
    match &e.kind {
        ExprKind::Name(i) => out.push(i.name.clone()),
        ExprKind::Number(_) => {}
        ExprKind::List(items) | ExprKind::Call(_, items) => {
            items.iter().for_each(|x| names(x, out));
        }
        ExprKind::Field(x, _) | ExprKind::Index(x, _, _) | ExprKind::Neg(x) | ExprKind::Not(x) => {
            names(x, out)
        }
        ExprKind::Binary(_, a, b) => {
            names(a, out);
            names(b, out);
        }
        ExprKind::Compare(_, a, b, t) => {
            names(a, out);
            names(b, out);
            if let Some(t) = t {
                names(t, out);
            }
        }
    }
}
