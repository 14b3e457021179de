//! Check-time for `do` blocks: each block is compiled as the function the lowering will write
//! (its parameters the only variables), then every call in it is checked against the catalogue.
//! Problems become diagnostics at their place in the `.asm` file. Nothing is run.

use crate::catalogue::{self, CATALOGUE, FnSpec, ParamType};
use crate::codes;
use crate::engine::{self, Limits};
use crate::names;
use lang::Diagnostic;
use lang::model::{Action, DoBlock, Program};
use lang::span::Span;
use rhai::{ASTNode, Expr, ParseErrorType, Position};

/// Compile and check every `do` block of the program's domain.
pub fn check_do_blocks(program: &Program) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for action in &program.domain.actions {
        if let Some(body) = &action.body {
            out.extend(check_block(program, action, body));
        }
    }
    out.extend(crate::prelude::attr_range_warnings(program));
    out
}

/// The Rhai text of the function the lowering writes for `action` with `body`, with the body
/// starting on line 2, column 1 (so positions map straight back into the block).
pub fn wrapper(fn_name: &str, action: &Action, body: &str) -> String {
    let params: Vec<String> = action
        .params
        .iter()
        .map(|p| names::identifier(&p.name))
        .collect();
    format!("fn {fn_name}({}) {{\n{body}\n}}\n", params.join(", "))
}

fn check_block(program: &Program, action: &Action, body: &DoBlock) -> Vec<Diagnostic> {
    // Two passes: without strict variables for syntax and calls (so every bad call is found),
    // then with them for the first unknown variable (Rhai stops at it).
    let mut engine = engine::sandboxed(&Limits::default());
    engine.set_strict_variables(false);
    let script = wrapper("do_block", action, &body.text);
    let ast = match engine.compile(&script) {
        Ok(ast) => ast,
        Err(e) => return vec![parse_diagnostic(action, body, &e)],
    };
    let mut out = Vec::new();
    engine.set_strict_variables(true);
    if let Err(e) = engine.compile(&script) {
        out.push(parse_diagnostic(action, body, &e));
    }
    ast.walk(&mut |path: &[ASTNode]| {
        let call = match path.last() {
            Some(ASTNode::Expr(Expr::FnCall(call, pos))) if !call.is_operator_call() => {
                Some((call, *pos, 0))
            }
            Some(ASTNode::Expr(Expr::MethodCall(call, pos))) => Some((call, *pos, 1)),
            _ => None,
        };
        if let Some((call, pos, receiver)) = call {
            let args: Vec<&Expr> = call.args.iter().collect();
            if let Some(d) = check_call(action, body, &call.name, &args, receiver, pos) {
                out.push(d);
            }
        }
        true
    });
    out.extend(check_literal_names(program, body, &ast));
    out
}

fn check_call(
    action: &Action,
    body: &DoBlock,
    name: &str,
    args: &[&Expr],
    receiver: usize,
    pos: Position,
) -> Option<Diagnostic> {
    let span = span_at(body, pos, name.len());
    let Some(spec) = catalogue::lookup(name) else {
        let mut d = Diagnostic::new(
            codes::E0502,
            format!("unknown robot function `{name}`"),
            span,
        )
        .with_label("not in the robot API")
        .with_secondary(
            action.name_span,
            format!("in the `do` block of `{}`", action.name),
        );
        d = match catalogue::suggest(name) {
            Some(s) => d.with_hint(format!("did you mean `{s}`? ({})", signature(s))),
            None => d.with_hint(
                "a `do` block can call only the robot API functions listed in docs/robot-api.md",
            ),
        };
        return Some(d);
    };
    if !spec.in_do_blocks() {
        return Some(
            Diagnostic::new(
                codes::E0505,
                format!("`{name}` belongs to the lowered program; a `do` block may not call it"),
                span,
            )
            .with_label("program structure, not a robot command")
            .with_hint("steps, tracks and the scene are written by `asmplan lower`"),
        );
    }
    let given = args.len() + receiver;
    if given != spec.arity() {
        return Some(
            Diagnostic::new(
                codes::E0503,
                format!(
                    "`{name}` takes {} argument{}, this call gives {given}",
                    spec.arity(),
                    if spec.arity() == 1 { "" } else { "s" }
                ),
                span,
            )
            .with_label(format!("expected {}", spec.signature()))
            .with_hint(spec.doc),
        );
    }
    for (i, arg) in args.iter().enumerate() {
        let param = spec.params[i + receiver];
        if let Some((what, apos)) = literal_kind(arg)
            && !accepts(param.ty, what)
        {
            let aspan = span_at(body, apos, 1);
            return Some(
                Diagnostic::new(
                    codes::E0506,
                    format!(
                        "argument `{}` of `{name}` must be {}, not {what}",
                        param.name,
                        type_word(param.ty)
                    ),
                    aspan,
                )
                .with_label(format!("{what} here"))
                .with_hint(format!("{} — {}", spec.signature(), spec.doc)),
            );
        }
    }
    None
}

fn signature(name: &str) -> String {
    catalogue::lookup(name).map_or_else(|| name.to_string(), FnSpec::signature)
}

/// `object("name")` and `attr(x, "name")` with literal names the problem does not have:
/// warnings (the domain may serve other problems), with "did you mean".
fn check_literal_names(program: &Program, body: &DoBlock, ast: &rhai::AST) -> Vec<Diagnostic> {
    let objects: Vec<&str> = program
        .problem
        .objects
        .iter()
        .map(|o| o.name.as_str())
        .collect();
    let mut attrs: Vec<&str> = program
        .problem
        .objects
        .iter()
        .flat_map(|o| o.attrs.keys().map(String::as_str))
        .collect();
    // The preludes' geometry names count as known: a file without geometry still checks.
    attrs.extend(
        crate::prelude::prelude_sources()
            .iter()
            .flat_map(|p| p.attrs.iter().map(|a| a.name)),
    );
    attrs.sort_unstable();
    attrs.dedup();
    let mut out = Vec::new();
    ast.walk(&mut |path: &[ASTNode]| {
        let (call, receiver) = match path.last() {
            Some(ASTNode::Expr(Expr::FnCall(call, _))) => (call, 0),
            Some(ASTNode::Expr(Expr::MethodCall(call, _))) => (call, 1),
            _ => return true,
        };
        let (index, known, code, what) = match call.name.as_str() {
            "object" => (0usize, &objects, codes::W0501, "object"),
            "attr" | "attr_list" => (1, &attrs, codes::W0502, "attribute"),
            _ => return true,
        };
        let Some(Expr::StringConstant(name, pos)) =
            index.checked_sub(receiver).and_then(|i| call.args.get(i))
        else {
            return true;
        };
        if known.contains(&name.as_str()) {
            return true;
        }
        let span = span_at(body, *pos, name.len() + 2);
        let mut d = Diagnostic::new(
            code,
            format!("the problem has no {what} named `{name}`"),
            span,
        )
        .with_label(format!(
            "no such {what} in problem `{}`",
            program.problem.name
        ));
        if let Some(g) = lang::suggest::closest(name.as_str(), known.iter().copied()) {
            d = d.with_hint(format!("did you mean `{g}`?"));
        }
        out.push(d);
        true
    });
    out
}

/// The kind of a literal argument, for a type check that needs no running.
// Rhai's `Expr` is `#[non_exhaustive]`: a catch-all arm is required.
#[allow(clippy::wildcard_enum_match_arm)]
fn literal_kind(e: &Expr) -> Option<(&'static str, Position)> {
    match e {
        Expr::IntegerConstant(_, p) | Expr::FloatConstant(_, p) => Some(("a number", *p)),
        Expr::StringConstant(_, p) | Expr::InterpolatedString(_, p) => Some(("a string", *p)),
        Expr::BoolConstant(_, p) => Some(("a boolean", *p)),
        Expr::Array(_, p) => Some(("an array", *p)),
        Expr::Map(_, p) => Some(("a map", *p)),
        Expr::Unit(p) => Some(("`()`", *p)),
        _ => None,
    }
}

fn accepts(ty: ParamType, what: &str) -> bool {
    match ty {
        ParamType::Object => false,
        ParamType::Number | ParamType::Int => what == "a number",
        ParamType::Text => what == "a string",
        ParamType::Map => what == "a map",
        ParamType::Names => what == "an array",
        ParamType::Any => true,
    }
}

/// What a `do` block's author should pass: an object is named the two ways one is written.
fn type_word(ty: ParamType) -> &'static str {
    match ty {
        ParamType::Object => "an object (a parameter or `object(\"name\")`)",
        ParamType::Number
        | ParamType::Int
        | ParamType::Text
        | ParamType::Map
        | ParamType::Names
        | ParamType::Any => ty.noun(),
    }
}

// Rhai's `ParseErrorType` is `#[non_exhaustive]`: a catch-all arm is required.
#[allow(clippy::wildcard_enum_match_arm)]
fn parse_diagnostic(action: &Action, body: &DoBlock, e: &rhai::ParseError) -> Diagnostic {
    let span = span_at(body, e.1, 1);
    let params: Vec<&str> = action.params.iter().map(|p| p.name.as_str()).collect();
    match &*e.0 {
        ParseErrorType::VariableUndefined(v) => {
            let mut d = Diagnostic::new(
                codes::E0504,
                format!("unknown variable `{v}` in a `do` block"),
                span_at(body, e.1, v.len()),
            )
            .with_label("not a parameter of the action")
            .with_secondary(
                action.name_span,
                format!("`{}` has parameters {}", action.name, params.join(", ")),
            );
            // One- and two-letter names are all "close" to each other: no guess for those.
            let guess = if v.chars().count() > 2 {
                lang::suggest::closest(v, params.iter().copied())
            } else {
                None
            };
            d = match guess {
                Some(p) => d.with_hint(format!("did you mean `{p}`?")),
                None => d.with_hint("a `do` block sees only its action's parameters; name other objects with object(\"name\")"),
            };
            d
        }
        ParseErrorType::Reserved(w) if w == "import" || w == "export" => Diagnostic::new(
            codes::E0505,
            format!("`{w}` is not available in a `do` block"),
            span_at(body, e.1, w.len()),
        )
        .with_label("the sandbox has no modules or files")
        .with_hint("robot programs can call only the robot API (docs/robot-api.md)"),
        ParseErrorType::BadInput(rhai::LexError::ImproperSymbol(s, _)) if s == "eval" => {
            Diagnostic::new(
                codes::E0505,
                "`eval` is disabled in robot programs",
                span_at(body, e.1, 4),
            )
            .with_label("disabled in the sandbox")
        }
        ParseErrorType::FnMissingBody(_) | ParseErrorType::UnexpectedEOF => {
            // The wrapper's closing brace was taken: the block itself is unbalanced.
            Diagnostic::new(
                codes::E0501,
                format!("Rhai syntax error in a `do` block: {}", e.0),
                end_span(body),
            )
            .with_label("the block ends here")
            .with_secondary(
                action.name_span,
                format!("in the `do` block of `{}`", action.name),
            )
        }
        other => {
            let past_end =
                e.1.line()
                    .is_some_and(|l| l > body.text.lines().count() + 1);
            let span = if past_end { end_span(body) } else { span };
            Diagnostic::new(
                codes::E0501,
                format!("Rhai syntax error in a `do` block: {other}"),
                span,
            )
            .with_label("here")
            .with_secondary(
                action.name_span,
                format!("in the `do` block of `{}`", action.name),
            )
        }
    }
}

fn end_span(body: &DoBlock) -> Span {
    Span {
        file: body.span.file,
        start: body.span.end,
        end: body.span.end,
    }
}

/// The `.asm` span of a position in the wrapper (body on line 2), `len` bytes long (clipped).
pub fn span_at(body: &DoBlock, pos: Position, len: usize) -> Span {
    let (Some(line), col) = (pos.line(), pos.position().unwrap_or(1)) else {
        return body.span;
    };
    let text = &body.text;
    if line < 2 {
        return Span {
            end: body.span.start,
            ..body.span
        };
    }
    let mut offset = 0usize;
    for (i, l) in text.split_inclusive('\n').enumerate() {
        if i + 2 == line {
            let in_line: usize = l
                .chars()
                .take(col.saturating_sub(1))
                .map(char::len_utf8)
                .sum();
            let start = offset + in_line;
            let rest = l.len().saturating_sub(in_line);
            let len = len.min(rest.max(1)).min(text.len().saturating_sub(start));
            return Span::new(
                body.span.file,
                body.span.start as usize + start,
                body.span.start as usize + start + len,
            );
        }
        offset += l.len();
    }
    end_span(body)
}

/// Every catalogue name a `do` block may call (for tests and completion).
pub fn do_block_functions() -> impl Iterator<Item = &'static FnSpec> {
    CATALOGUE.iter().filter(|f| f.in_do_blocks())
}
