//! PDDL tokens: parentheses and words (names, `?variables`, `:keywords`, numbers), each with
//! its byte span; `;` comments are skipped except asmplan's own `; asmplan:` pragmas, which
//! are kept aside. Knows nothing of what the words mean.

use crate::codes;
use crate::diagnostic::Diagnostic;
use crate::span::{FileId, Span};

/// One token. Words are lower-cased (PDDL names are case-insensitive).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Tok {
    Open,
    Close,
    Word(String),
}

/// A `; asmplan: …` comment: the text after the colon, trimmed, and where the comment sits.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pragma {
    pub text: String,
    pub span: Span,
}

/// The tokens of one file, its pragmas, and any lexical errors (the lexer never stops early).
pub struct Lexed {
    pub toks: Vec<(Tok, Span)>,
    pub pragmas: Vec<Pragma>,
    pub diags: Vec<Diagnostic>,
}

const PRAGMA: &str = "asmplan:";

/// Split `text` into tokens.
pub fn lex(file: FileId, text: &str) -> Lexed {
    let mut toks = Vec::new();
    let mut pragmas = Vec::new();
    let mut diags = Vec::new();
    let mut chars = text.char_indices().peekable();
    while let Some(&(start, c)) = chars.peek() {
        if c.is_whitespace() {
            chars.next();
        } else if c == '(' {
            chars.next();
            toks.push((Tok::Open, Span::new(file, start, start + 1)));
        } else if c == ')' {
            chars.next();
            toks.push((Tok::Close, Span::new(file, start, start + 1)));
        } else if c == ';' {
            let end = text[start..].find('\n').map_or(text.len(), |i| start + i);
            let body = text[start..end].trim_start_matches(';').trim();
            if let Some(rest) = body.strip_prefix(PRAGMA) {
                pragmas.push(Pragma {
                    text: rest.trim().to_lowercase(),
                    span: Span::new(file, start, end),
                });
            }
            while chars.peek().is_some_and(|&(i, _)| i < end) {
                chars.next();
            }
        } else {
            let mut end = start;
            let mut bad: Option<(usize, char)> = None;
            while let Some(&(i, ch)) = chars.peek() {
                if ch.is_whitespace() || ch == '(' || ch == ')' || ch == ';' {
                    break;
                }
                if bad.is_none() && !is_word_char(ch) {
                    bad = Some((i, ch));
                }
                end = i + ch.len_utf8();
                chars.next();
            }
            let span = Span::new(file, start, end);
            match bad {
                Some((i, ch)) => diags.push(
                    Diagnostic::new(
                        codes::E0401,
                        format!("unexpected character {ch:?} in a PDDL name"),
                        Span::new(file, i, i + ch.len_utf8()),
                    )
                    .with_label("not allowed in a name")
                    .with_hint("PDDL names use letters, digits, `-` and `_`; variables start with `?`, keywords with `:`"),
                ),
                None => toks.push((Tok::Word(text[start..end].to_lowercase()), span)),
            }
        }
    }
    Lexed {
        toks,
        pragmas,
        diags,
    }
}

/// Characters a PDDL word may contain. Generous (some benchmark files use `.`, `/`, `+`),
/// but no quotes, braces, commas or control characters, which only appear by mistake.
fn is_word_char(c: char) -> bool {
    c.is_alphanumeric()
        || matches!(
            c,
            '-' | '_'
                | '?'
                | ':'
                | '='
                | '<'
                | '>'
                | '*'
                | '/'
                | '+'
                | '.'
                | '@'
                | '!'
                | '^'
                | '~'
                | '#'
                | '$'
                | '%'
                | '&'
                | '|'
        )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn words(text: &str) -> Vec<String> {
        lex(FileId(0), text)
            .toks
            .into_iter()
            .map(|(t, s)| match t {
                Tok::Open => "(".to_string(),
                Tok::Close => ")".to_string(),
                Tok::Word(w) => format!("{w}@{}..{}", s.start, s.end),
            })
            .collect()
    }

    #[test]
    fn words_are_lowercased_with_spans() {
        assert_eq!(words("(At ?X)"), vec!["(", "at@1..3", "?x@4..6", ")"]);
    }

    #[test]
    fn comments_are_skipped_and_pragmas_kept() {
        let l = lex(FileId(0), "a ; hello (\n; asmplan: USES ?r\nb");
        assert_eq!(l.toks.len(), 2);
        assert_eq!(l.pragmas.len(), 1);
        assert_eq!(l.pragmas[0].text, "uses ?r");
    }

    #[test]
    fn a_bad_character_is_an_error_at_its_place() {
        let l = lex(FileId(0), "(p \"x\")");
        assert_eq!(l.diags.len(), 1);
        assert_eq!(l.diags[0].code, "E0401");
        assert_eq!(l.diags[0].primary.span.start, 3);
    }
}
