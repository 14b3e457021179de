//! The sections of `(define (problem …) …)`: the domain it names, requirements, objects,
//! the initial state (true atoms only; cost assignments dropped) and the goal.

use crate::codes;
use crate::model::{Atom, Condition, GroundAtom, GroundLiteral, Term};
use crate::pddl::reader::Reader;
use crate::pddl::sexp::Sexp;
use crate::span::Span;

/// What the problem reader hands back besides what it put into the `Reader`.
pub struct ProblemParts {
    pub init: Vec<GroundAtom>,
    pub goal: Vec<GroundLiteral>,
}

impl Reader {
    /// Read a problem definition: `items` are the elements of `(define (problem NAME) …)`.
    pub fn problem(&mut self, items: &[Sexp], whole: Span) -> ProblemParts {
        let sections: Vec<&Sexp> = items.iter().skip(2).collect();
        let mut parts = ProblemParts {
            init: Vec::new(),
            goal: Vec::new(),
        };
        for s in sections
            .iter()
            .filter(|s| s.head() == Some(":requirements"))
        {
            self.requirements(s.list().unwrap_or_default());
        }
        for s in sections.iter().filter(|s| s.head() == Some(":objects")) {
            self.objects_section(s.list().unwrap_or_default());
        }
        let mut goal_seen = false;
        for s in &sections {
            let list = s.list().unwrap_or_default();
            match s.head() {
                Some(":requirements" | ":objects") => {}
                Some(":domain") => self.domain_ref(list, s),
                Some(":init") => {
                    for fact in list.iter().skip(1) {
                        self.init_fact(fact, &mut parts.init);
                    }
                }
                Some(":goal") => {
                    goal_seen = true;
                    match list {
                        [_, g] => self.goal(g, &mut parts.goal),
                        _ => self.malformed("`(:goal CONDITION)` with one condition", s),
                    }
                }
                Some(":metric") => {
                    if !self.costs {
                        self.report(
                            codes::W0405,
                            "`:metric` is ignored: asmplan looks for plans with few steps",
                            s.span(),
                        );
                    }
                }
                Some(":constraints") => {
                    self.unsupported("`(:constraints …)`", ":constraints", s.span())
                }
                Some(":length") => {
                    self.report(codes::W0406, "`:length` is ignored", s.span());
                }
                _ => self.malformed(
                    "a problem section such as `(:objects …)`, `(:init …)` or `(:goal …)`",
                    s,
                ),
            }
        }
        if !goal_seen {
            self.report(codes::E0404, "the problem has no `(:goal …)`", whole)
                .primary
                .message = "this problem".to_string();
        }
        // The same fact listed twice is one fact.
        let mut seen = std::collections::BTreeSet::new();
        parts.init.retain(|a| seen.insert((a.pred, a.args.clone())));
        parts
    }

    fn domain_ref(&mut self, list: &[Sexp], s: &Sexp) {
        let Some(name) = list.get(1).and_then(Sexp::word) else {
            self.malformed("`(:domain NAME)`", s);
            return;
        };
        if name != self.domain.name {
            let msg = format!(
                "the problem is for domain `{name}`, but the domain file defines `{}`",
                self.domain.name
            );
            let domain_span = self.domain.span;
            self.report(codes::W0403, msg, list.get(1).map_or(s.span(), Sexp::span))
                .secondary
                .push(crate::diagnostic::Label {
                    span: domain_span,
                    message: "the domain read".to_string(),
                });
        }
    }

    fn init_fact(&mut self, fact: &Sexp, out: &mut Vec<GroundAtom>) {
        let Some(items) = fact.list() else {
            self.malformed("an atom such as `(at a b)`", fact);
            return;
        };
        match fact.head() {
            Some("=") if self.init_function(items, fact.span()) => {}
            Some("=") => {
                let fluent = items.get(1).and_then(Sexp::head);
                if self.costs || fluent == Some("total-cost") {
                    if !self.costs {
                        self.costs = true;
                        self.report(codes::W0402, "`total-cost` is ignored: plans are found as if every action cost the same", fact.span());
                    }
                } else {
                    self.unsupported(
                        "a numeric fluent in `:init`",
                        ":numeric-fluents",
                        fact.span(),
                    );
                }
            }
            Some("not") => {
                let d = self.report(
                    codes::E0404,
                    "`:init` lists the atoms that are true; a negation has no place there",
                    fact.span(),
                );
                d.hint =
                    Some("every atom not listed is false (closed world): remove it".to_string());
            }
            Some("at")
                if items
                    .get(1)
                    .and_then(Sexp::word)
                    .is_some_and(|w| w.parse::<f64>().is_ok()) =>
            {
                self.unsupported(
                    "a timed initial literal",
                    ":timed-initial-literals",
                    fact.span(),
                );
            }
            Some(_) => {
                if let Some(atom) = self.atom(items, fact.span(), None) {
                    out.push(grounded(&atom));
                }
            }
            None => self.malformed("an atom such as `(at a b)`", fact),
        }
    }

    fn goal(&mut self, g: &Sexp, out: &mut Vec<GroundLiteral>) {
        let mut conds = Vec::new();
        self.precondition(g, None, &mut conds);
        for c in conds {
            match c {
                Condition::Lit(lit) => out.push(GroundLiteral {
                    positive: lit.positive,
                    atom: grounded(&lit.atom),
                }),
                Condition::Eq { span, .. } => {
                    self.unsupported(
                        "an equality in a goal",
                        "a condition on objects that are known in advance",
                        span,
                    );
                }
            }
        }
    }
}

/// An atom read without parameters (in `:init` or `:goal`) as a ground atom.
fn grounded(atom: &Atom) -> GroundAtom {
    let args = atom
        .args
        .iter()
        .filter_map(|t| match t {
            Term::Object(o) => Some(*o),
            Term::Param(_) => None,
        })
        .collect();
    GroundAtom {
        pred: atom.pred,
        args,
        span: atom.span,
    }
}
