//! Reading ground literals and action calls typed at the REPL (`in(tube1, tray)`,
//! `!empty(f1)`, `PickAndPlace(arm, tray, f1, tube1)`), resolved against the loaded model.
//! Errors are ordinary `lang::Diagnostic`s pointing into the typed line.

use crate::app::codes;
use lang::model::{GroundAtom, GroundLiteral, ObjectId, PredId, Program};
use lang::{Diagnostic, FileId, Span};

/// A name applied to arguments, as typed, before resolution.
#[derive(Debug, Clone)]
pub struct Call {
    pub positive: bool,
    pub name: String,
    pub name_span: Span,
    pub args: Vec<(String, Span)>,
    pub span: Span,
}

/// Parse `!? name(arg, …)` items separated by commas, with an optional final `;`.
pub fn parse_calls(file: FileId, text: &str) -> Result<Vec<Call>, Box<Diagnostic>> {
    let mut p = Cursor { file, text, pos: 0 };
    let mut out = Vec::new();
    loop {
        p.skip_ws();
        if p.at_end() || p.eat(';') {
            break;
        }
        let start = p.pos;
        let positive = !p.eat('!');
        p.skip_ws();
        let (name, name_span) = p.ident("a predicate or action name")?;
        p.skip_ws();
        if !p.eat('(') {
            return Err(p.expected("`(`"));
        }
        let mut args = Vec::new();
        p.skip_ws();
        if !p.eat(')') {
            loop {
                p.skip_ws();
                args.push(p.ident("an object name")?);
                p.skip_ws();
                if p.eat(')') {
                    break;
                }
                if !p.eat(',') {
                    return Err(p.expected("`,` or `)`"));
                }
            }
        }
        out.push(Call {
            positive,
            name,
            name_span,
            args,
            span: Span::new(file, start, p.pos),
        });
        p.skip_ws();
        if p.at_end() || p.eat(';') {
            break;
        }
        if !p.eat(',') {
            return Err(p.expected("`,` between items"));
        }
    }
    p.skip_ws();
    if !p.at_end() {
        return Err(p.expected("the end of the line"));
    }
    Ok(out)
}

struct Cursor<'a> {
    file: FileId,
    text: &'a str,
    pos: usize,
}

impl Cursor<'_> {
    fn rest(&self) -> &str {
        self.text.get(self.pos..).unwrap_or("")
    }

    fn at_end(&self) -> bool {
        self.rest().is_empty()
    }

    fn skip_ws(&mut self) {
        let rest = self.rest();
        self.pos += rest.len() - rest.trim_start().len();
    }

    fn eat(&mut self, c: char) -> bool {
        if self.rest().starts_with(c) {
            self.pos += c.len_utf8();
            true
        } else {
            false
        }
    }

    fn ident(&mut self, what: &str) -> Result<(String, Span), Box<Diagnostic>> {
        let rest = self.rest();
        let len: usize = rest
            .char_indices()
            .take_while(|&(i, c)| {
                c == '_' || c.is_ascii_alphabetic() || (i > 0 && c.is_ascii_digit())
            })
            .map(|(_, c)| c.len_utf8())
            .sum();
        if len == 0 {
            return Err(self.expected(what));
        }
        let word = rest[..len].to_string();
        let start = self.pos;
        self.pos += len;
        Ok((word, Span::new(self.file, start, self.pos)))
    }

    fn expected(&self, what: &str) -> Box<Diagnostic> {
        let found = self.rest().chars().next();
        let end = self.pos + found.map_or(0, char::len_utf8);
        let found = found.map_or("the end of the line".to_string(), |c| format!("`{c}`"));
        let d = Diagnostic::new(
            codes::E0701,
            format!("expected {what}, found {found}"),
            Span::new(self.file, self.pos, end),
        );
        Box::new(
            d.with_label(format!("expected {what}")).with_hint(
                "write facts as `pred(obj, …)`, separated by commas; `!pred(…)` negates",
            ),
        )
    }
}

/// Resolve an object name, with "did you mean".
pub fn object(program: &Program, name: &str, span: Span) -> Result<ObjectId, Box<Diagnostic>> {
    program.problem.object_named(name).ok_or_else(|| {
        let names = program.problem.objects.iter().map(|o| o.name.as_str());
        let mut d = Diagnostic::new(codes::E0703, format!("unknown object `{name}`"), span)
            .with_label("not an object of this problem");
        if let Some(h) = lang::suggest::did_you_mean(lang::suggest::closest(name, names)) {
            d = d.with_hint(h);
        }
        Box::new(d)
    })
}

/// Resolve `pred(args)` to a ground literal, checking arity and argument types.
pub fn literal(program: &Program, call: &Call) -> Result<GroundLiteral, Box<Diagnostic>> {
    let domain = &program.domain;
    let pred: PredId = domain.pred_named(&call.name).ok_or_else(|| {
        let names = domain.preds.iter().map(|p| p.name.as_str());
        let mut d = Diagnostic::new(
            codes::E0702,
            format!("unknown predicate `{}`", call.name),
            call.name_span,
        )
        .with_label("no such predicate in the domain");
        if let Some(h) = lang::suggest::did_you_mean(lang::suggest::closest(&call.name, names)) {
            d = d.with_hint(h);
        }
        Box::new(d)
    })?;
    let decl = domain.pred(pred);
    if decl.params.len() != call.args.len() {
        return Err(Box::new(
            Diagnostic::new(
                codes::E0704,
                format!(
                    "`{}` takes {} argument{}, {} given",
                    decl.name,
                    decl.params.len(),
                    if decl.params.len() == 1 { "" } else { "s" },
                    call.args.len()
                ),
                call.span,
            )
            .with_label("wrong number of arguments")
            .with_hint(signature(program, pred)),
        ));
    }
    let mut args = Vec::new();
    for ((name, span), &ty) in call.args.iter().zip(&decl.params) {
        let o = object(program, name, *span)?;
        let oty = program.problem.object(o).ty;
        if !domain.is_subtype(oty, ty) {
            return Err(Box::new(
                Diagnostic::new(
                    codes::E0705,
                    format!(
                        "`{name}` is a {}, but `{}` expects a {} here",
                        domain.ty(oty).name,
                        decl.name,
                        domain.ty(ty).name
                    ),
                    *span,
                )
                .with_label(format!("expected a {}", domain.ty(ty).name))
                .with_hint(signature(program, pred)),
            ));
        }
        args.push(o);
    }
    Ok(GroundLiteral {
        positive: call.positive,
        atom: GroundAtom {
            pred,
            args,
            span: call.span,
        },
    })
}

fn signature(program: &Program, pred: PredId) -> String {
    let decl = program.domain.pred(pred);
    let tys: Vec<&str> = decl
        .params
        .iter()
        .map(|&t| program.domain.ty(t).name.as_str())
        .collect();
    format!("the predicate is `{}({})`", decl.name, tys.join(", "))
}
