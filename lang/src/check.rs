//! The checker: resolves every name in the parsed files to ids, checks types, arities and
//! attribute shapes, and builds the `model::Program` of the main file's problem. It reports
//! every mistake it finds (E02xx) and the suspicious-but-legal (W02xx), and suggests the
//! likely intended name for every unknown one. It knows nothing of planning or Rhai.

mod derive;
mod domain;
mod expr;
mod problem;

use crate::codes;
use std::collections::{BTreeSet, HashMap};

use crate::ast::{self, Ident};
use crate::diagnostic::Diagnostic;
use crate::model;
use crate::prelude::Prelude;
use crate::span::FileId;
use crate::suggest;

use domain::CheckedDomain;

/// One parsed file and what the checker needs to know about how it parsed.
pub(crate) struct Unit {
    pub file: FileId,
    pub ast: ast::File,
    pub prelude: Option<Prelude>,
    /// Names inside stretches the parser skipped: "unknown name" errors for them are noise.
    pub poisoned: BTreeSet<String>,
    pub syntax_errors: bool,
}

/// Check all units together (`units[0]` is the user's file, the rest are preludes it uses).
pub(crate) fn check(units: &[Unit], available: &[Prelude], diags: &mut Vec<Diagnostic>) -> Checked {
    let Some(main) = units.first() else {
        return Checked::Nothing;
    };
    let mut ctx = Ctx {
        diags,
        poisoned: units
            .iter()
            .flat_map(|u| u.poisoned.iter().cloned())
            .collect(),
        warn: !units.iter().any(|u| u.syntax_errors),
        main: main.file,
        suggestions: HashMap::new(),
        suggest_budget: 500_000,
    };
    ctx.duplicate_uses(main);

    // Every domain of every unit, in order; the first of a name wins.
    let mut domains: Vec<(CheckedDomain, &Unit)> = Vec::new();
    // Preludes first: a `use` brings its domains in before the file's own.
    for unit in units.iter().skip(1).chain(std::iter::once(main)) {
        for item in &unit.ast.items {
            let ast::Item::Domain(d) = item else { continue };
            if let Some((first, _)) = domains.iter().find(|(c, _)| c.model.name == d.name.name) {
                let first_span = first.model.span;
                ctx.error(
                    Diagnostic::new(
                        codes::E0223,
                        format!("domain `{}` is defined twice", d.name.name),
                        d.name.span,
                    )
                    .with_label("defined again here")
                    .with_secondary(first_span, "first defined here")
                    .with_hint("rename one of them"),
                );
                continue;
            }
            let warn_here = ctx.warn && unit.file == ctx.main;
            let mut checked = domain::check_domain(&mut ctx, d, warn_here);
            // Rules after the domain's types, predicates and actions, which they refer to.
            for rule in &d.derives {
                derive::check_derive(&mut ctx, &mut checked, rule);
            }
            derive::check_static(&mut ctx, &checked);
            domains.push((checked, unit));
        }
    }

    let problems: Vec<&ast::Problem> = main
        .ast
        .items
        .iter()
        .filter_map(|item| match item {
            ast::Item::Problem(p) => Some(p),
            ast::Item::Use(_) | ast::Item::Domain(_) => None,
        })
        .collect();
    let mut program = None;
    for (i, p) in problems.iter().enumerate() {
        if i > 0
            && let Some(first) = problems.first()
        {
            ctx.error(
                Diagnostic::new(
                    codes::E0222,
                    "a file can hold only one problem",
                    p.name.span,
                )
                .with_label(format!("second problem `{}`", p.name.name))
                .with_secondary(first.name.span, "the first problem is here")
                .with_hint("put each problem in a file of its own"),
            );
        }
        let Some(index) = ctx.resolve_domain(p, &domains, units, available) else {
            continue;
        };
        let Some((checked, unit)) = domains.get_mut(index) else {
            continue;
        };
        let attrs = unit.prelude.map_or(&[][..], |pr| pr.attrs);
        let checked_problem = problem::check_problem(&mut ctx, p, checked, attrs);
        if i == 0 {
            program = Some(model::Program {
                domain: checked.model.clone(),
                problem: checked_problem,
            });
        }
    }
    if problems.is_empty() && !main.syntax_errors {
        let span = crate::span::Span::new(main.file, 0, 0);
        ctx.error(
            Diagnostic::new(codes::E0221, "this file defines no problem", span)
                .with_label("no `problem` item in this file")
                .with_hint("add `problem NAME: DOMAIN { objects { … } init { … } goal { … } }`"),
        );
    }
    for (checked, unit) in &domains {
        if ctx.warn && unit.file == ctx.main {
            domain::warn_unused_preds(&mut ctx, checked);
        }
    }
    // No problem to check (an error already says why): the file's first domain with an empty
    // problem still lets the caller check its `do` blocks.
    let fallback = || {
        let (checked, _) = domains.iter().find(|(_, u)| u.file == main.file)?;
        let span = checked.model.span;
        Some(model::Program {
            domain: checked.model.clone(),
            problem: model::Problem {
                name: String::new(),
                span,
                objects: Vec::new(),
                init: Vec::new(),
                goal: Vec::new(),
            },
        })
    };
    match program {
        Some(p) => Checked::Program(p),
        None => fallback().map_or(Checked::Nothing, Checked::DomainOnly),
    }
}

/// What the checker built: the main problem's program, only the file's first domain (when no
/// problem resolved: never a program to plan), or nothing.
pub(crate) enum Checked {
    Program(model::Program),
    DomainOnly(model::Program),
    Nothing,
}

/// Shared state of one check.
pub(crate) struct Ctx<'d> {
    diags: &'d mut Vec<Diagnostic>,
    poisoned: BTreeSet<String>,
    /// Warnings are given only for clean parses: a skipped statement makes "unused" guesses wrong.
    warn: bool,
    main: FileId,
    /// Suggestions already looked up, by code, context and unknown name.
    suggestions: HashMap<(&'static str, String, String), Option<String>>,
    /// How many more candidate names suggestions may compare against.
    suggest_budget: usize,
}

impl Ctx<'_> {
    pub(crate) fn error(&mut self, diag: Diagnostic) {
        self.diags.push(diag);
    }

    /// How many diagnostics have been reported so far.
    pub(crate) fn reported(&self) -> usize {
        self.diags.len()
    }

    pub(crate) fn warning(&mut self, diag: Diagnostic) {
        if self.warn {
            self.diags.push(diag);
        }
    }

    /// Reports `name` as unknown (unless recovery skipped a statement that mentioned it),
    /// with the closest candidate as a hint, or `fallback` when none is close.
    pub(crate) fn unknown<'c>(
        &mut self,
        code: codes::Code,
        what: &str,
        name: &Ident,
        candidates: impl IntoIterator<Item = &'c str>,
        fallback: Option<String>,
    ) -> Option<String> {
        self.unknown_in(code, what, "", name, candidates, fallback)
    }

    /// Like `unknown`, with `context` after the name (" in action `A`").
    pub(crate) fn unknown_in<'c>(
        &mut self,
        code: codes::Code,
        what: &str,
        context: &str,
        name: &Ident,
        candidates: impl IntoIterator<Item = &'c str>,
        fallback: Option<String>,
    ) -> Option<String> {
        if self.poisoned.contains(&name.name) {
            return None;
        }
        let message = format!("unknown {what} `{}`{context}", name.name);
        let mut diag =
            Diagnostic::new(code, message, name.span).with_label(format!("no {what} of this name"));
        // The same misspelling is often repeated many times: look for its match once.
        let key = (code.code, context.to_string(), name.name.clone());
        let suggestion = match self.suggestions.get(&key) {
            Some(found) => found.clone(),
            None if self.suggest_budget > 0 => {
                let candidates: Vec<&str> = candidates.into_iter().collect();
                self.suggest_budget = self.suggest_budget.saturating_sub(candidates.len().max(1));
                let found = suggest::closest(&name.name, candidates).map(str::to_string);
                self.suggestions.insert(key, found.clone());
                found
            }
            // A file full of distinct unknown names must not take long to check.
            None => None,
        };
        if let Some(hint) = suggest::did_you_mean(suggestion.as_deref()).or(fallback) {
            diag = diag.with_hint(hint);
        }
        self.error(diag);
        suggestion
    }

    fn duplicate_uses(&mut self, main: &Unit) {
        let mut seen: Vec<&ast::Path> = Vec::new();
        for item in &main.ast.items {
            let ast::Item::Use(path) = item else { continue };
            match seen.iter().find(|p| p.text() == path.text()) {
                Some(first) => {
                    let first_span = first.span;
                    self.warning(
                        Diagnostic::new(
                            codes::W0204,
                            format!("`{}` is used twice", path.text()),
                            path.span,
                        )
                        .with_label("used again here")
                        .with_secondary(first_span, "first used here")
                        .with_hint("remove this `use`"),
                    );
                }
                None => seen.push(path),
            }
        }
    }

    /// The index in `domains` of the domain a problem names, reporting E0214 when unknown.
    fn resolve_domain(
        &mut self,
        p: &ast::Problem,
        domains: &[(CheckedDomain, &Unit)],
        units: &[Unit],
        available: &[Prelude],
    ) -> Option<usize> {
        let last = p.domain.segments.last()?;
        if p.domain.segments.len() > 1 {
            // `problem p: std::welding` names the domain `welding` of module `std::welding`.
            let module = p.domain.text();
            let unit = units
                .iter()
                .find(|u| u.prelude.is_some_and(|pr| pr.path == module))?;
            let found = domains
                .iter()
                .position(|(c, u)| u.file == unit.file && c.model.name == last.name);
            if found.is_none() {
                let names: Vec<&str> = domains
                    .iter()
                    .filter(|(_, u)| u.file == unit.file)
                    .map(|(c, _)| c.model.name.as_str())
                    .collect();
                self.unknown(
                    codes::E0214,
                    "domain",
                    last,
                    names,
                    Some(format!("module `{module}` defines no such domain")),
                );
            }
            return found;
        }
        let found = domains.iter().position(|(c, _)| c.model.name == last.name);
        if found.is_none() {
            let unused_module = available
                .iter()
                .find(|pr| pr.path.rsplit("::").next() == Some(last.name.as_str()))
                .map(|pr| {
                    format!(
                        "the domain `{}` is in module `{}`: add `use {};`",
                        last.name, pr.path, pr.path
                    )
                });
            let mut names: Vec<&str> = domains.iter().map(|(c, _)| c.model.name.as_str()).collect();
            let candidates = if unused_module.is_some() {
                Vec::new()
            } else {
                names.clone()
            };
            names.truncate(8);
            let fallback = unused_module.or_else(|| {
                Some(match names.is_empty() {
                    true => {
                        "define it with `domain NAME { … }` or bring one in with `use`".to_string()
                    }
                    false => format!("the domains here are {}", quoted_list(&names)),
                })
            });
            self.unknown(codes::E0214, "domain", last, candidates, fallback);
        }
        found
    }
}

/// Names a hint lists before counting the rest: a hint repeated for every one of many errors
/// must not grow with the size of the file.
const LISTED: usize = 12;

/// `a`, `b` and `c` as "`a`, `b`, `c`"; past `LISTED` names, "… and N more".
pub(crate) fn quoted_list(names: &[&str]) -> String {
    let quoted: Vec<String> = names
        .iter()
        .take(LISTED)
        .map(|n| format!("`{n}`"))
        .collect();
    match names.len().checked_sub(LISTED) {
        Some(rest) if rest > 0 => format!("{} and {rest} more", quoted.join(", ")),
        _ => quoted.join(", "),
    }
}
