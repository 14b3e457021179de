//! PDDL in and out: read a STRIPS domain and problem into the checked `model`, and write a
//! model back as PDDL. Shares `Diagnostic` and `Span` with the `.asm` front end.
//!
//! Read: `:strips`, `:typing` (hierarchies, `either`), `:negative-preconditions`, `:equality`,
//! constants and objects; `:action-costs` is ignored with a warning. Everything else is a
//! diagnostic at its place (codes E04xx/W04xx, listed in `docs/diagnostics.md`). Names are
//! case-insensitive and come out lower-cased. No IO: the caller puts the texts in a `SourceDb`.

mod cond;
mod domain;
mod lexer;
mod numeric;
mod problem;
mod reader;
mod requirements;
mod sexp;
mod write;

pub use numeric::{as_strips, derived_facts};
pub use write::{Names, write};

use crate::codes;
use crate::diagnostic::{Diagnostic, has_errors};
use crate::model::{Problem, Program};
use crate::source::SourceDb;
use crate::span::{FileId, Span};
use reader::Reader;
use sexp::Sexp;

/// Read a PDDL domain and problem (they may be one file) into a checked program.
/// The program is `None` when any diagnostic is an error.
pub fn read(db: &SourceDb, domain: FileId, problem: FileId) -> (Option<Program>, Vec<Diagnostic>) {
    let mut diags = Vec::new();
    let mut pragmas = Vec::new();
    let domain_forms = forms(db, domain, &mut diags, &mut pragmas);
    let problem_forms = if problem == domain {
        domain_forms.clone()
    } else {
        forms(db, problem, &mut diags, &mut pragmas)
    };
    let d = find_define(db, domain, &domain_forms, "domain", true, &mut diags);
    let p = find_define(
        db,
        problem,
        &problem_forms,
        "problem",
        problem != domain,
        &mut diags,
    );
    let (Some((d_items, d_name, d_span)), Some((p_items, p_name, p_span))) = (d, p) else {
        return (None, diags);
    };
    let mut r = Reader::new(d_span);
    r.pragmas = pragmas;
    r.domain.name = d_name;
    r.domain(d_items);
    let parts = r.problem(p_items, p_span);
    r.check_requirements();
    diags.append(&mut r.diags);
    if has_errors(&diags) {
        return (None, diags);
    }
    let program = Program {
        domain: r.domain,
        problem: Problem {
            name: p_name,
            span: p_span,
            objects: r.objects,
            init: parts.init,
            goal: parts.goal,
        },
    };
    (Some(program), diags)
}

fn forms(
    db: &SourceDb,
    file: FileId,
    diags: &mut Vec<Diagnostic>,
    pragmas: &mut Vec<lexer::Pragma>,
) -> Vec<Sexp> {
    let text = db.text(file);
    let mut lexed = lexer::lex(file, text);
    diags.append(&mut lexed.diags);
    pragmas.append(&mut lexed.pragmas);
    let eof = Span::new(file, text.len(), text.len());
    sexp::parse(&lexed.toks, eof, diags)
}

/// The `(define (KIND NAME) …)` of `file`: its items, name and span.
fn find_define<'a>(
    db: &SourceDb,
    file: FileId,
    forms: &'a [Sexp],
    kind: &str,
    report_stray: bool,
    diags: &mut Vec<Diagnostic>,
) -> Option<(&'a [Sexp], String, Span)> {
    let mut found = None;
    let mut other_kind = None;
    for f in forms {
        let items = match f {
            Sexp::List(items, _) if f.head() == Some("define") => items,
            Sexp::List(..) | Sexp::Word(..) => {
                // Stray forms are reported once, also when one file holds both definitions.
                if report_stray {
                    diags.push(
                        Diagnostic::new(
                            codes::E0404,
                            format!("expected `(define …)`, found {}", f.describe()),
                            f.span(),
                        )
                        .with_label("outside any definition"),
                    );
                }
                continue;
            }
        };
        let header = items.get(1);
        let (Some(head_kind), Some(name)) = (
            header.and_then(Sexp::head),
            header
                .and_then(Sexp::list)
                .and_then(|l| l.get(1))
                .and_then(Sexp::word),
        ) else {
            let span = header.map_or(f.span(), Sexp::span);
            diags.push(
                Diagnostic::new(
                    codes::E0404,
                    "expected `(domain NAME)` or `(problem NAME)` after `define`",
                    span,
                )
                .with_label("malformed header"),
            );
            continue;
        };
        if head_kind == kind {
            if found.is_some() {
                diags.push(
                    Diagnostic::new(
                        codes::W0406,
                        format!("a second {kind} in this file is ignored"),
                        f.span(),
                    )
                    .with_label("ignored"),
                );
            } else {
                found = Some((items.as_slice(), name.to_string(), f.span()));
            }
        } else if head_kind == "domain" || head_kind == "problem" {
            other_kind = Some(head_kind.to_string());
        } else {
            diags.push(
                Diagnostic::new(
                    codes::E0404,
                    format!("expected `domain` or `problem`, found `{head_kind}`"),
                    f.span(),
                )
                .with_label("malformed header"),
            );
        }
    }
    if found.is_none() {
        let name = db.name(file);
        let mut d = Diagnostic::new(
            codes::E0414,
            format!("{name} holds no `(define ({kind} …) …)`"),
            Span::new(file, 0, 0),
        )
        .with_label(format!("a {kind} was expected in this file"));
        if let Some(other) = other_kind {
            d = d.with_hint(format!(
                "it holds a {other}: give the domain file first, then the problem file"
            ));
        }
        diags.push(d);
    }
    found
}
