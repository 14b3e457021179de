//! Atoms, preconditions, goals and effects: conjunctions of literals and (in)equalities.
//! Numeric comparisons over functions read as attributes go to the action's `num_pre`
//! (`pddl/numeric.rs`). Disjunction, implication, quantifiers, conditional effects, preferences
//! and numeric effects are refused by name at their place; cost increments are dropped.

use crate::codes;
use crate::model::{Atom, Condition, Literal, ObjectId, Param, Term, TypeId};
use crate::pddl::reader::{Feature, Reader};
use crate::pddl::sexp::Sexp;
use crate::span::Span;

impl Reader {
    /// A conjunction of conditions. `params` is the action's parameters, or `None` for a goal
    /// (where every argument must be an object).
    pub fn precondition(&mut self, s: &Sexp, params: Option<&[Param]>, out: &mut Vec<Condition>) {
        let Some(items) = s.list() else {
            self.malformed("a condition such as `(and (p ?x) (not (q ?x)))`", s);
            return;
        };
        match s.head() {
            None if items.is_empty() => {}
            Some("and") => {
                for c in items.iter().skip(1) {
                    self.precondition(c, params, out);
                }
            }
            Some("not") => match items {
                [_, inner] => self.negation(inner, params, out),
                _ => self.malformed("`(not CONDITION)` with one condition", s),
            },
            Some("=") => {
                if let Some(c) = self.equality(items, s.span(), params, true) {
                    out.push(c);
                }
            }
            Some(head) if Reader::is_comparison(head) => {
                self.numeric_comparison(head, items, s.span(), params, false);
            }
            Some(head) => {
                if !self.refuse_condition(head, items, s.span())
                    && let Some(atom) = self.atom(items, s.span(), params)
                {
                    out.push(Condition::Lit(Literal {
                        positive: true,
                        atom,
                    }));
                }
            }
            None => self.malformed("a condition", s),
        }
    }

    fn negation(&mut self, inner: &Sexp, params: Option<&[Param]>, out: &mut Vec<Condition>) {
        let Some(items) = inner.list() else {
            self.malformed("an atom such as `(p ?x)` after `not`", inner);
            return;
        };
        match inner.head() {
            Some("=") => {
                if let Some(c) = self.equality(items, inner.span(), params, false) {
                    out.push(c);
                }
            }
            Some("and" | "or" | "not" | "imply") => {
                self.unsupported(
                    "negation of a compound condition",
                    ":disjunctive-preconditions",
                    inner.span(),
                );
            }
            Some(head) if Reader::is_comparison(head) => {
                self.numeric_comparison(head, items, inner.span(), params, true);
            }
            Some(head) => {
                if !self.refuse_condition(head, items, inner.span()) {
                    self.note_use(Feature::NegativePreconditions, inner.span());
                    if let Some(atom) = self.atom(items, inner.span(), params) {
                        out.push(Condition::Lit(Literal {
                            positive: false,
                            atom,
                        }));
                    }
                }
            }
            None => self.malformed("an atom such as `(p ?x)` after `not`", inner),
        }
    }

    /// Refuse the heads of conditions outside STRIPS; true when refused.
    fn refuse_condition(&mut self, head: &str, items: &[Sexp], span: Span) -> bool {
        let timed = matches!(
            items.get(1).and_then(Sexp::word),
            Some("start" | "end" | "all")
        );
        let (what, req) = match head {
            "or" => ("`or` (a disjunction)", ":disjunctive-preconditions"),
            "imply" => ("`imply` (an implication)", ":disjunctive-preconditions"),
            "exists" => (
                "`exists` (an existential quantifier)",
                ":existential-preconditions",
            ),
            "forall" => (
                "`forall` (a universal quantifier)",
                ":universal-preconditions",
            ),
            "preference" => ("`preference`", ":preferences"),
            "when" => (
                "`when` (a conditional effect) in a condition",
                ":conditional-effects",
            ),
            "at" | "over" if timed => ("a timed condition", ":durative-actions"),
            "<" | ">" | "<=" | ">=" => ("a numeric comparison", ":numeric-fluents"),
            _ => return false,
        };
        self.unsupported(what, req, span);
        true
    }

    fn equality(
        &mut self,
        items: &[Sexp],
        span: Span,
        params: Option<&[Param]>,
        equal: bool,
    ) -> Option<Condition> {
        self.note_use(Feature::Equality, span);
        let [_, a, b] = items else {
            self.report(codes::E0409, "`=` takes two arguments", span);
            return None;
        };
        if a.list().is_some() || b.list().is_some() || a.word().is_some_and(is_number) {
            self.numeric_comparison("=", items, span, params, !equal);
            return None;
        }
        let a = self.term(a, params, None);
        let b = self.term(b, params, None);
        Some(Condition::Eq {
            a: a?,
            b: b?,
            equal,
            span,
        })
    }

    /// `(pred arg …)` with its arity and argument types checked.
    pub fn atom(&mut self, items: &[Sexp], span: Span, params: Option<&[Param]>) -> Option<Atom> {
        let head = items.first()?;
        let (name, name_span) = self.plain_name(head, "a predicate name")?;
        let Some(&pred) = self.pred_ids.get(&name) else {
            let d = self.report(
                codes::E0408,
                format!("unknown predicate `{name}`"),
                name_span,
            );
            d.hint = Some("declare it in `(:predicates …)`".to_string());
            return None;
        };
        let declared = self.domain.pred(pred).params.clone();
        let args = items.get(1..).unwrap_or_default();
        if args.len() != declared.len() {
            let msg = format!(
                "`{name}` takes {} argument(s), found {}",
                declared.len(),
                args.len()
            );
            let decl = self.domain.pred(pred).span;
            self.report(codes::E0409, msg, span)
                .secondary
                .push(crate::diagnostic::Label {
                    span: decl,
                    message: "declared here".to_string(),
                });
            return None;
        }
        let mut terms = Vec::new();
        let mut ok = true;
        for (arg, &ty) in args.iter().zip(&declared) {
            match self.term(arg, params, Some(ty)) {
                Some(t) => terms.push(t),
                None => ok = false,
            }
        }
        ok.then_some(Atom {
            pred,
            args: terms,
            span,
        })
    }

    /// A variable (in an action) or an object name; `want` is the expected type, checked.
    pub(super) fn term(
        &mut self,
        s: &Sexp,
        params: Option<&[Param]>,
        want: Option<TypeId>,
    ) -> Option<Term> {
        let Some(w) = s.word() else {
            self.malformed("a variable or an object name", s);
            return None;
        };
        let span = s.span();
        if w.starts_with('?') {
            let Some(params) = params else {
                self.report(
                    codes::E0410,
                    format!("`{w}` is a variable, but a goal or `:init` names objects"),
                    span,
                );
                return None;
            };
            let Some(i) = params.iter().position(|p| p.name == w) else {
                let names: Vec<&str> = params.iter().map(|p| p.name.as_str()).collect();
                let hint = if names.is_empty() {
                    "the action has no parameters".to_string()
                } else {
                    format!("parameters: {}", names.join(" "))
                };
                self.report(codes::E0410, format!("unknown variable `{w}`"), span)
                    .hint = Some(hint);
                return None;
            };
            let ty = params.get(i).map_or(TypeId(0), |p| p.ty);
            if let Some(want) = want
                && !self.domain.is_subtype(ty, want)
                && !self.domain.is_subtype(want, ty)
            {
                self.type_mismatch(w, ty, want, span);
                return None;
            }
            return Some(Term::Param(i as u32));
        }
        let o = self.object_term(w, span, params.is_some())?;
        let ty = self.objects.get(o.idx()).map_or(TypeId(0), |x| x.ty);
        if let Some(want) = want
            && !self.domain.is_subtype(ty, want)
        {
            self.type_mismatch(w, ty, want, span);
            return None;
        }
        Some(Term::Object(o))
    }

    pub fn object_term(&mut self, name: &str, span: Span, in_domain: bool) -> Option<ObjectId> {
        if let Some(&o) = self.object_ids.get(name) {
            return Some(o);
        }
        let (msg, hint) = if in_domain {
            (
                format!("unknown constant `{name}`"),
                "an action may name only `(:constants …)` of its domain; variables start with `?`",
            )
        } else {
            (
                format!("unknown object `{name}`"),
                "declare it in `(:objects …)`",
            )
        };
        self.report(codes::E0411, msg, span).hint = Some(hint.to_string());
        None
    }

    fn type_mismatch(&mut self, what: &str, ty: TypeId, want: TypeId, span: Span) {
        let msg = format!(
            "`{what}` has type `{}`, but the predicate expects `{}` here",
            self.domain.ty(ty).name,
            self.domain.ty(want).name
        );
        self.report(codes::E0413, msg, span);
    }

    /// A conjunction of effects: literals; cost increments are dropped.
    pub fn effect(&mut self, s: &Sexp, params: &[Param], out: &mut Vec<Literal>) {
        let Some(items) = s.list() else {
            self.malformed("an effect such as `(and (p ?x) (not (q ?x)))`", s);
            return;
        };
        let (positive, atom_sexp) = match s.head() {
            None if items.is_empty() => return,
            Some("and") => {
                for e in items.iter().skip(1) {
                    self.effect(e, params, out);
                }
                return;
            }
            Some("not") => match items {
                [_, inner] => (false, inner),
                _ => {
                    self.malformed("`(not ATOM)` with one atom", s);
                    return;
                }
            },
            Some("increase") if self.is_cost_increase(items) => return,
            Some(head @ ("increase" | "decrease" | "assign" | "scale-up" | "scale-down"))
                if self.numeric_effect(head, items, s.span()) =>
            {
                return;
            }
            Some(head) => {
                let refused = match head {
                    "when" => Some(("`when` (a conditional effect)", ":conditional-effects")),
                    "forall" => Some(("`forall` in an effect", ":conditional-effects")),
                    "increase" | "decrease" | "assign" | "scale-up" | "scale-down" => {
                        Some(("a numeric effect", ":numeric-fluents"))
                    }
                    "at" if matches!(items.get(1).and_then(Sexp::word), Some("start" | "end")) => {
                        Some(("a timed effect", ":durative-actions"))
                    }
                    "or" | "exists" | "imply" | "=" => {
                        Some(("this construct in an effect", "a condition, not an effect"))
                    }
                    _ => None,
                };
                if let Some((what, req)) = refused {
                    self.unsupported(what, req, s.span());
                    return;
                }
                (true, s)
            }
            None => {
                self.malformed("an effect", s);
                return;
            }
        };
        let Some(items) = atom_sexp
            .list()
            .filter(|l| l.first().and_then(Sexp::word).is_some())
        else {
            self.malformed("an atom such as `(p ?x)`", atom_sexp);
            return;
        };
        if let Some(atom) = self.atom(items, atom_sexp.span(), Some(params)) {
            out.push(Literal { positive, atom });
        }
    }

    /// `(increase (total-cost) …)`: dropped (with the warning given for `:action-costs`).
    fn is_cost_increase(&mut self, items: &[Sexp]) -> bool {
        let is_total = items.get(1).and_then(Sexp::head) == Some("total-cost");
        if is_total && !self.costs {
            self.costs = true;
            let span = items.get(1).map_or_else(Span::default, Sexp::span);
            self.report(
                codes::W0402,
                "`total-cost` is ignored: plans are found as if every action cost the same",
                span,
            );
        }
        is_total
    }
}

fn is_number(w: &str) -> bool {
    w.parse::<f64>().is_ok()
}
