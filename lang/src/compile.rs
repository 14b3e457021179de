//! The front door: lex and parse a file and every prelude its `use` items name, then check
//! them together into a `model::Program`. Preludes come from the caller; nothing is read here.

use crate::codes;
use std::collections::BTreeSet;

use crate::ast;
use crate::check;
use crate::diagnostic::{Diagnostic, has_errors};
use crate::lexer;
use crate::model;
use crate::parser;
use crate::prelude::Prelude;
use crate::source::SourceDb;
use crate::span::{FileId, Span};
use crate::suggest;
use crate::token::Token;

/// What `compile` found: the program (when there are no errors) and every diagnostic.
#[derive(Clone, Debug)]
pub struct Compiled {
    /// The checked program; `Some` iff there are no errors.
    pub program: Option<model::Program>,
    /// Every error and warning found.
    pub diagnostics: Vec<Diagnostic>,
    /// When there are errors: the program as far as it checked (items with errors left out,
    /// the problem empty when it is missing or names no known domain), so that later checks
    /// (the `do` blocks) can still report their own errors together with these. Never plan it.
    pub partial: Option<model::Program>,
}

/// Parse and check `file` (already in `db`); `use` paths resolve against `preludes` (their texts
/// are added to `db` as files named like `<std::welding>` when used). `program` is `Some` iff
/// there are no errors (warnings allowed).
///
/// ```
/// let mut db = lang::SourceDb::new();
/// let file = db.add("t.asm", "domain d { type t; pred p(t); action A(x: t) { eff p(x); } }
///     problem q: d { objects { a: t; } goal { p(a); } }");
/// let compiled = lang::compile(&mut db, file, &[]);
/// assert!(compiled.diagnostics.is_empty());
/// assert_eq!(compiled.program.unwrap().problem.objects.len(), 1);
/// ```
pub fn compile(db: &mut SourceDb, file: FileId, preludes: &[Prelude]) -> Compiled {
    let mut diagnostics = Vec::new();
    let mut units = vec![parse_unit(db, file, None, &mut diagnostics)];
    let mut loaded: Vec<(&'static str, usize)> = Vec::new();
    let mut next = 0;
    while next < units.len() {
        for (path, span) in wanted_paths(&units[next].ast) {
            if loaded.iter().any(|(p, _)| *p == path) {
                continue;
            }
            match preludes.iter().find(|p| p.path == path) {
                Some(prelude) => {
                    let id = prelude_file(db, prelude);
                    loaded.push((prelude.path, units.len()));
                    let unit = parse_unit(db, id, Some(*prelude), &mut diagnostics);
                    units.push(unit);
                }
                None => {
                    let known = preludes.iter().map(|p| p.path);
                    let mut diag =
                        Diagnostic::new(codes::E0215, format!("unknown module `{path}`"), span)
                            .with_label("no such module");
                    let hint = match suggest::did_you_mean(suggest::closest(&path, known)) {
                        Some(hint) => hint,
                        None if preludes.is_empty() => "no modules are available here".to_string(),
                        None => {
                            let all: Vec<String> =
                                preludes.iter().map(|p| format!("`{}`", p.path)).collect();
                            format!("the modules are {}", all.join(", "))
                        }
                    };
                    diag = diag.with_hint(hint);
                    diagnostics.push(diag);
                }
            }
        }
        next += 1;
    }
    let checked = check::check(&units, preludes, &mut diagnostics);
    let (program, partial) = match checked {
        check::Checked::Program(p) if !has_errors(&diagnostics) => (Some(p), None),
        check::Checked::Program(p) | check::Checked::DomainOnly(p) => (None, Some(p)),
        check::Checked::Nothing => (None, None),
    };
    Compiled {
        program,
        diagnostics,
        partial,
    }
}

/// The file of a prelude: reused when an identical one is in `db` already (a REPL compiles
/// many times against one db), added otherwise.
fn prelude_file(db: &mut SourceDb, prelude: &Prelude) -> FileId {
    let name = format!("<{}>", prelude.path);
    let existing = db
        .files()
        .find(|(_, f)| f.name == name && f.text == prelude.text)
        .map(|(id, _)| id);
    existing.unwrap_or_else(|| db.add(name, prelude.text))
}

/// Module paths a file needs: its `use` items and multi-segment problem domains.
fn wanted_paths(file: &ast::File) -> Vec<(String, Span)> {
    let mut out = Vec::new();
    for item in &file.items {
        match item {
            ast::Item::Use(path) => out.push((path.text(), path.span)),
            ast::Item::Problem(problem) if problem.domain.segments.len() > 1 => {
                let module = &problem.domain.segments;
                let names: Vec<&str> = module.iter().map(|s| s.name.as_str()).collect();
                out.push((names.join("::"), problem.domain.span));
            }
            ast::Item::Problem(_) | ast::Item::Domain(_) => {}
        }
    }
    out
}

fn parse_unit(
    db: &SourceDb,
    file: FileId,
    prelude: Option<Prelude>,
    diagnostics: &mut Vec<Diagnostic>,
) -> check::Unit {
    let text = db.text(file);
    let lexed = lexer::lex(file, text);
    let mut syntax_errors = has_errors(&lexed.diagnostics);
    let mut syntax = lexed.diagnostics;
    let parsed = parser::parse(file, &lexed.tokens, text.len());
    let cutoff = lexed.delimiter_trouble.unwrap_or(usize::MAX);
    let mut seen = BTreeSet::new();
    let mut line_starts: Option<Vec<usize>> = None;
    for error in &parsed.errors {
        syntax_errors = true;
        let span = *error.span();
        if span.start >= cutoff || !seen.insert((span.start, span.end)) {
            continue;
        }
        let mut diag = syntax_diagnostic(file, text, error);
        // A `;` expected where the next line begins: say which line lacks it.
        let before = lexed.tokens.partition_point(|(_, s)| s.end <= span.start);
        if let Some((_, prev)) = before.checked_sub(1).and_then(|i| lexed.tokens.get(i))
            && diag.hint.is_none()
            && diag.message.contains("`;`")
            && text
                .get(prev.end..span.start)
                .is_some_and(|gap| gap.contains('\n'))
        {
            let line_starts =
                line_starts.get_or_insert_with(|| crate::source::line_starts_of(text));
            let line = line_starts.partition_point(|&start| start <= prev.end);
            diag = diag.with_hint(format!("is a `;` missing at the end of line {line}?"));
        }
        syntax.push(diag);
    }
    syntax.sort_by_key(|d| d.primary.span.start);
    diagnostics.extend(syntax);
    let mut poisoned = BTreeSet::new();
    for skipped in &parsed.skipped {
        let first = lexed
            .tokens
            .partition_point(|(_, s)| s.start < skipped.start);
        let inside = lexed
            .tokens
            .iter()
            .skip(first)
            .take_while(|(_, s)| s.end <= skipped.end);
        for (token, _) in inside {
            if let Token::Ident(name) = token {
                poisoned.insert((*name).to_string());
            }
        }
    }
    check::Unit {
        file,
        ast: parsed.file,
        prelude,
        poisoned,
        syntax_errors,
    }
}

/// A chumsky error as E0110 (unexpected token) or E0111 (unexpected end of file).
fn syntax_diagnostic(file: FileId, text: &str, error: &parser::ParseError<'_, '_>) -> Diagnostic {
    let span = *error.span();
    let mut expected: Vec<String> = error.expected().map(|p| pattern_text(p)).collect();
    expected.sort();
    expected.dedup();
    // After an operand every operator could follow: one word says so.
    const OPERATORS: [&str; 15] = [
        "`!=`", "`*`", "`+`", "`-`", "`.`", "`/`", "`<=`", "`<`", "`==`", "`>=`", "`>`", "`[`",
        "`and`", "`or`", "`within`",
    ];
    if expected
        .iter()
        .filter(|e| OPERATORS.contains(&e.as_str()))
        .count()
        > 3
    {
        expected.retain(|e| !OPERATORS.contains(&e.as_str()));
        expected.push("an operator".to_string());
    }
    let wanted = match expected.len() {
        0 => "something else".to_string(),
        1 => expected.join(""),
        _ => {
            let (last, rest) = expected
                .split_last()
                .map_or((String::new(), &[][..]), |(l, r)| (l.clone(), r));
            format!("{} or {}", rest.join(", "), last)
        }
    };
    match error.found() {
        Some(found) => {
            let mut diag = Diagnostic::new(
                codes::E0110,
                format!("expected {wanted}, found {found}"),
                Span::new(file, span.start, span.end),
            )
            .with_label(format!("expected {wanted}"));
            if let Token::Kw(keyword) = found
                && expected.iter().any(|e| e == "a name")
            {
                diag = diag.with_hint(format!(
                    "`{}` is a keyword and cannot be used as a name",
                    keyword.as_str()
                ));
            }
            diag
        }
        None => {
            let end = text.len();
            Diagnostic::new(
                codes::E0111,
                format!("unexpected end of file: expected {wanted}"),
                Span::new(file, end, end),
            )
            .with_label("the file ends here")
            .with_hint("the file looks cut short")
        }
    }
}

fn pattern_text(pattern: &chumsky::error::RichPattern<'_, Token<'_>>) -> String {
    use chumsky::error::RichPattern;
    match pattern {
        RichPattern::Token(token) => format!("{}", &**token),
        RichPattern::Label(label) => label.to_string(),
        RichPattern::Identifier(name) => format!("`{name}`"),
        RichPattern::Any => "anything".to_string(),
        RichPattern::SomethingElse => "something else".to_string(),
        RichPattern::EndOfInput => "end of file".to_string(),
        // `RichPattern` is non-exhaustive; a future kind of pattern still reads sensibly.
        #[allow(clippy::wildcard_enum_match_arm)]
        _ => "something else".to_string(),
    }
}
