//! S-expressions from PDDL tokens: lists and words with spans. Recovers from unbalanced
//! parentheses: a section keyword such as `(:action` met inside an unclosed section closes
//! that section (one error), a stray `)` is reported and skipped, and lists still open at the
//! end of the file are closed there (one error). Knows nothing of PDDL's vocabulary beyond
//! the names of its sections.

use crate::codes;
use crate::diagnostic::Diagnostic;
use crate::pddl::lexer::Tok;
use crate::span::Span;

/// A word or a parenthesised list.
#[derive(Clone, Debug)]
pub enum Sexp {
    Word(String, Span),
    List(Vec<Sexp>, Span),
}

impl Sexp {
    pub fn span(&self) -> Span {
        match self {
            Sexp::Word(_, s) | Sexp::List(_, s) => *s,
        }
    }

    pub fn word(&self) -> Option<&str> {
        match self {
            Sexp::Word(w, _) => Some(w),
            Sexp::List(..) => None,
        }
    }

    pub fn list(&self) -> Option<&[Sexp]> {
        match self {
            Sexp::List(items, _) => Some(items),
            Sexp::Word(..) => None,
        }
    }

    /// The first word of a list (`and` in `(and …)`), if it has one.
    pub fn head(&self) -> Option<&str> {
        self.list().and_then(|l| l.first()).and_then(Sexp::word)
    }

    /// How the item reads in a message: the word itself, or `(head …)` for a list.
    pub fn describe(&self) -> String {
        match self {
            Sexp::Word(w, _) => format!("`{w}`"),
            Sexp::List(items, _) => match items.first() {
                Some(Sexp::Word(w, _)) => format!("`({w} …)`"),
                Some(Sexp::List(..)) => "a list of lists".to_string(),
                None => "`()`".to_string(),
            },
        }
    }
}

/// Keywords that open a section of a `define`; seeing one nested deeper means a `)` is missing.
pub const SECTIONS: &[&str] = &[
    ":requirements",
    ":types",
    ":constants",
    ":predicates",
    ":functions",
    ":action",
    ":durative-action",
    ":process",
    ":event",
    ":derived",
    ":constraints",
    ":domain",
    ":objects",
    ":init",
    ":goal",
    ":metric",
    ":length",
    ":extends",
    ":timeless",
    ":situation",
];

/// Deeper nesting is refused (the readers recurse over lists).
const MAX_DEPTH: usize = 200;

struct Frame {
    open: Span,
    items: Vec<Sexp>,
}

/// Build the top-level forms of one file.
pub fn parse(toks: &[(Tok, Span)], eof: Span, diags: &mut Vec<Diagnostic>) -> Vec<Sexp> {
    let mut top = Vec::new();
    let mut stack: Vec<Frame> = Vec::new();
    // The diagnostic of the stray `)` just before this token, and how many it covers.
    let mut stray_run: Option<(usize, usize)> = None;
    for (i, (tok, span)) in toks.iter().enumerate() {
        let run = stray_run.take();
        match tok {
            Tok::Open => {
                let next = match toks.get(i + 1) {
                    Some((Tok::Word(w), _)) => Some(w.as_str()),
                    _ => None,
                };
                let closes_to = match next {
                    Some("define") => Some(0),
                    Some(w) if SECTIONS.contains(&w) => Some(1),
                    _ => None,
                };
                if let Some(depth) = closes_to
                    && stack.len() > depth
                {
                    let unclosed = stack.get(depth).map_or(*span, |f| f.open);
                    diags.push(
                        Diagnostic::new(codes::E0402, "this `(` is never closed", unclosed)
                            .with_label("opened here")
                            .with_secondary(*span, "a new section starts here")
                            .with_hint("add the missing `)` before the next section"),
                    );
                    while stack.len() > depth {
                        close(&mut stack, &mut top, *span);
                    }
                }
                if stack.len() >= MAX_DEPTH {
                    diags.push(
                        Diagnostic::new(
                            codes::E0404,
                            format!("parentheses nested deeper than {MAX_DEPTH}"),
                            *span,
                        )
                        .with_label("too deep")
                        .with_hint(
                            "PDDL files nest a few levels; the rest of the file is not read",
                        ),
                    );
                    while !stack.is_empty() {
                        close(&mut stack, &mut top, *span);
                    }
                    return top;
                }
                stack.push(Frame {
                    open: *span,
                    items: Vec::new(),
                });
            }
            Tok::Close => {
                // A run of stray `)` is one mistake: one error covering the run.
                if stack.is_empty()
                    && let Some((i, n)) = run
                    && let Some(d) = diags.get_mut(i)
                {
                    d.primary.span = d.primary.span.to(*span);
                    d.message = format!("{} unexpected `)`", n + 1);
                    stray_run = Some((i, n + 1));
                } else if stack.is_empty() {
                    diags.push(
                        Diagnostic::new(codes::E0403, "unexpected `)`", *span)
                            .with_label("nothing to close here")
                            .with_hint("remove it, or look for a `)` too many just before"),
                    );
                    stray_run = Some((diags.len() - 1, 1));
                } else {
                    close(&mut stack, &mut top, *span);
                }
            }
            Tok::Word(w) => {
                let item = Sexp::Word(w.clone(), *span);
                match stack.last_mut() {
                    Some(f) => f.items.push(item),
                    None => top.push(item),
                }
            }
        }
    }
    if let Some(first) = stack.first() {
        let innermost = stack.last().map_or(first.open, |f| f.open);
        diags.push(
            Diagnostic::new(codes::E0402, "this `(` is never closed", innermost)
                .with_label("opened here")
                .with_secondary(eof, "the file ends here")
                .with_hint("add the missing `)`"),
        );
        while !stack.is_empty() {
            close(&mut stack, &mut top, eof);
        }
    }
    top
}

/// Pop the innermost frame into a list ending at `end` and attach it to its parent.
fn close(stack: &mut Vec<Frame>, top: &mut Vec<Sexp>, end: Span) {
    if let Some(f) = stack.pop() {
        let list = Sexp::List(f.items, f.open.to(end));
        match stack.last_mut() {
            Some(parent) => parent.items.push(list),
            None => top.push(list),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pddl::lexer::lex;
    use crate::span::FileId;

    fn read(text: &str) -> (Vec<Sexp>, Vec<Diagnostic>) {
        let lexed = lex(FileId(0), text);
        let mut diags = lexed.diags;
        let eof = Span::new(FileId(0), text.len(), text.len());
        let forms = parse(&lexed.toks, eof, &mut diags);
        (forms, diags)
    }

    #[test]
    fn nested_lists() {
        let (forms, diags) = read("(a (b c) ())");
        assert!(diags.is_empty());
        assert_eq!(forms.len(), 1);
        assert_eq!(forms[0].list().map(<[Sexp]>::len), Some(3));
        assert_eq!(forms[0].span().end, 12);
    }

    #[test]
    fn a_missing_paren_is_recovered_at_the_next_section() {
        let (forms, diags) = read("(define (domain d) (:predicates (p) (:action a))");
        assert_eq!(diags.len(), 1, "{diags:?}");
        assert_eq!(diags[0].code, "E0402");
        assert_eq!(diags[0].primary.span.start, 19);
        let define = forms[0].list().unwrap_or_default();
        assert_eq!(
            define.len(),
            4,
            "the action is a section of define: {define:?}"
        );
        assert_eq!(define[3].head(), Some(":action"));
    }

    #[test]
    fn a_stray_close_and_an_unclosed_end() {
        let (_, diags) = read(") (a (b");
        let codes: Vec<_> = diags.iter().map(|d| d.code).collect();
        assert_eq!(codes, vec!["E0403", "E0402"]);
        assert_eq!(diags[1].primary.span.start, 5);
    }

    #[test]
    fn a_run_of_stray_closes_is_one_error() {
        let (_, diags) = read(") ) ))(a) )");
        let codes: Vec<_> = diags.iter().map(|d| d.code).collect();
        assert_eq!(codes, vec!["E0403", "E0403"]);
        assert_eq!(diags[0].primary.span.range(), 0..6);
        assert!(diags[0].message.starts_with("4 "), "{}", diags[0].message);
    }
}
