//! `:requirements`: which are read, which are ignored with a warning, which are refused, and
//! what each implies; at the end, a warning for each feature used without its requirement.

use crate::codes;
use crate::pddl::reader::{Feature, Reader};
use crate::pddl::sexp::Sexp;

/// Read as specified.
/// `:numeric-fluents` in part: functions of one object that no action changes, read as
/// attributes, and comparisons over them in preconditions (`pddl/numeric.rs`); a numeric effect
/// is an error where it appears.
const SUPPORTED: &[&str] = &[
    ":strips",
    ":typing",
    ":negative-preconditions",
    ":equality",
    ":numeric-fluents",
];

/// Requirements whose every construct is syntactic: declaring one is a warning, and each use
/// of one of its constructs is an error where it appears.
const CONSTRUCTS: &[(&str, &str)] = &[
    (":adl", "disjunctions, quantifiers and conditional effects"),
    (
        ":disjunctive-preconditions",
        "`or` and `imply` in preconditions",
    ),
    (":existential-preconditions", "`exists` in preconditions"),
    (":universal-preconditions", "`forall` in preconditions"),
    (
        ":quantified-preconditions",
        "`exists` and `forall` in preconditions",
    ),
    (":conditional-effects", "`when` and `forall` in effects"),
    (":derived-predicates", "`(:derived …)` axioms"),
    (":domain-axioms", "axioms"),
    (":safety-constraints", "safety constraints"),
    (":fluents", "functions"),
    (":object-fluents", "object-valued functions"),
    (":durative-actions", "`(:durative-action …)`"),
    (":duration-inequalities", "duration constraints"),
    (":continuous-effects", "continuous effects"),
    (":timed-initial-literals", "`(at T …)` in `:init`"),
    (":preferences", "`preference`"),
    (":constraints", "`(:constraints …)`"),
    (":time", "processes and events"),
    (":ucpop", "ADL, axioms and safety constraints"),
    (":expression-evaluation", "numeric expressions"),
];

/// Requirements that change the meaning of plain STRIPS text: refused outright.
const SEMANTIC: &[(&str, &str)] = &[
    (":open-world", "an open-world initial state"),
    (":true-negation", "true negation (an open world)"),
];

/// What a supported-or-known requirement brings along.
fn implied(req: &str) -> &'static [&'static str] {
    match req {
        ":adl" => &[
            ":strips",
            ":typing",
            ":negative-preconditions",
            ":disjunctive-preconditions",
            ":equality",
            ":quantified-preconditions",
            ":conditional-effects",
        ],
        ":quantified-preconditions" => &[":existential-preconditions", ":universal-preconditions"],
        ":fluents" => &[":numeric-fluents", ":object-fluents"],
        ":ucpop" => &[":adl", ":domain-axioms", ":safety-constraints"],
        _ => &[],
    }
}

impl Reader {
    /// `(:requirements :strips …)` of a domain or problem.
    pub fn requirements(&mut self, items: &[Sexp]) {
        for item in items.iter().skip(1) {
            let Some(req) = item
                .word()
                .filter(|w| w.starts_with(':'))
                .map(str::to_string)
            else {
                self.malformed("a requirement such as `:strips`", item);
                continue;
            };
            let span = item.span();
            if SUPPORTED.contains(&req.as_str()) {
                // Read as is.
            } else if req == ":action-costs" {
                self.costs = true;
                self.report(codes::W0402, "`:action-costs` is ignored: plans are found as if every action cost the same", span)
                    .hint = Some(
                    "`(increase (total-cost) …)` effects, cost functions and `:metric` are dropped; the plans stay valid".to_string(),
                );
            } else if let Some((_, what)) = CONSTRUCTS.iter().find(|(r, _)| *r == req) {
                let msg = format!(
                    "requirement `{req}` is not supported; its constructs ({what}) are errors where they appear"
                );
                self.report(codes::W0401, msg, span).hint = Some(
                    "asmplan reads STRIPS with :typing, :negative-preconditions and :equality"
                        .to_string(),
                );
            } else if let Some((_, what)) = SEMANTIC.iter().find(|(r, _)| *r == req) {
                self.unsupported(
                    &format!("`{req}` ({what})"),
                    "a planner with open-world semantics",
                    span,
                );
            } else {
                self.report(codes::E0406, format!("unknown requirement `{req}`"), span)
                    .hint = Some(format!(
                    "supported: {}; `:action-costs` is read and ignored",
                    SUPPORTED.join(" ")
                ));
            }
            self.declare(&req);
        }
    }

    fn declare(&mut self, req: &str) {
        if self.declared.insert(req.to_string()) {
            for r in implied(req) {
                self.declare(r);
            }
        }
    }

    /// One warning per feature used without its requirement (other planners may refuse the file).
    pub fn check_requirements(&mut self) {
        let used: Vec<(Feature, crate::span::Span)> =
            self.used.iter().map(|(f, s)| (*f, *s)).collect();
        for (feature, span) in used {
            let req = feature.requirement();
            if !self.declared.contains(req) {
                self.report(
                    codes::W0404,
                    format!("this needs `{req}`, which is not declared in `:requirements`"),
                    span,
                )
                .hint = Some(format!(
                    "add `{req}` to `(:requirements …)`: stricter readers refuse the file without it"
                ));
            }
        }
    }
}
