//! Bracket balance for the lexer: closers checked against the open brackets (an extra one
//! dropped, a wrong one read as the right one, one error each, with a bounded lookahead to
//! choose), and the repair of a `{` left open where the indentation shows its block ended.
//! Knows tokens and bytes, nothing of the grammar.

use chumsky::span::SimpleSpan;

use super::Lexer;
use crate::codes;
use crate::diagnostic::Diagnostic;
use crate::token::Token;

/// How far `mismatches_ahead` looks: a constant, so hostile input stays linear.
const LOOKAHEAD: usize = 512;

/// How many wrong-closer errors one file reports one by one; the rest become one summary.
pub(super) const MAX_BRACKET_ERRORS: usize = 200;

/// How many bytes the lookahead may scan in one file, in all: a run of thousands of wrong
/// closers would otherwise cost 1.5 KB of scanning each (28 KB of `)` took 17 s).
pub(super) const LOOKAHEAD_BUDGET: usize = 1 << 20;

/// Whether every bracket token is closed by its own kind, in order.
fn balanced(tokens: &[(Token<'_>, SimpleSpan)]) -> bool {
    let mut stack = Vec::new();
    for (token, _) in tokens {
        match bracket(*token) {
            Some((kind, true)) => stack.push(kind),
            Some((kind, false)) if stack.pop() != Some(kind) => return false,
            Some((_, false)) => {}
            None => {}
        }
    }
    stack.is_empty()
}

/// A bracket token as (its opening byte, whether it opens).
fn bracket(token: Token<'_>) -> Option<(u8, bool)> {
    match token {
        Token::LBrace => Some((b'{', true)),
        Token::RBrace => Some((b'{', false)),
        Token::LParen => Some((b'(', true)),
        Token::RParen => Some((b'(', false)),
        Token::LBracket => Some((b'[', true)),
        Token::RBracket => Some((b'[', false)),
        Token::Ident(_)
        | Token::Number(_)
        | Token::Kw(_)
        | Token::DoBody(_)
        | Token::Semi
        | Token::Comma
        | Token::Colon
        | Token::PathSep
        | Token::Bang
        | Token::NotEq
        | Token::EqEq
        | Token::Plus
        | Token::Minus
        | Token::Star
        | Token::Slash
        | Token::Lt
        | Token::Le
        | Token::Gt
        | Token::Ge
        | Token::Dot => None,
    }
}

fn opener_of(close: u8) -> u8 {
    match close {
        b')' => b'(',
        b']' => b'[',
        _ => b'{',
    }
}

pub(super) fn closer_of(open: u8) -> u8 {
    match open {
        b'(' => b')',
        b'[' => b']',
        _ => b'}',
    }
}

impl Lexer<'_> {
    /// One `{` left open at the end, and an inner `{ … }` pair whose `}` is indented unlike its
    /// `{`: the inner block is the one missing its `}` (every later `}` was taken one level
    /// too far out). Puts a `}` where the inner block's indentation ends, if that balances
    /// the whole file, and reports the unclosed `{` where it really is; so the valid lines
    /// after it parse as written.
    pub(super) fn repair_unclosed_brace(&mut self) -> bool {
        let [(b'{', outer)] = self.open.as_slice() else {
            return false;
        };
        let Some((inner, closer)) = self.misindented else {
            return false;
        };
        if inner <= *outer {
            return false;
        }
        let indent = self.line_indent(inner);
        let first = self.tokens.partition_point(|(_, s)| s.start <= inner);
        // The first line after the inner `{` that starts no deeper than it (and is not its
        // `}`) is where the block ends; at the latest, just before the misplaced `}`.
        let at = self
            .tokens
            .iter()
            .skip(first)
            .take_while(|(_, s)| s.start < closer)
            .find(|(t, s)| {
                *t != Token::RBrace
                    && self
                        .indent_of(s.start)
                        .is_some_and(|line_indent| line_indent <= indent)
            })
            .map_or(closer, |(_, s)| s.start);
        let index = self.tokens.partition_point(|(_, s)| s.start < at);
        self.tokens
            .insert(index, (Token::RBrace, SimpleSpan::from(at..at)));
        if !balanced(&self.tokens) {
            self.tokens.remove(index);
            return false;
        }
        let line = self.line_starts.partition_point(|&start| start <= at);
        self.diagnostics.push(
            Diagnostic::new(codes::E0105, "unclosed `{`", self.span(inner, inner + 1))
                .with_label("opened here and never closed")
                .with_secondary(
                    self.span(closer, closer + 1),
                    "this `}`, indented for the block around it, closes that block",
                )
                .with_hint(format!(
                    "add the missing `}}` before line {line}, where this block's indentation ends"
                )),
        );
        self.open.clear();
        true
    }

    /// A closing bracket at `at`. The token stream is kept balanced, so the parser meets
    /// well-formed nesting and reports only real mistakes: a closer that matches an outer
    /// bracket closes the inner ones too (a closer is put in for each), an extra closer
    /// (the innermost bracket's own closer follows) is dropped, and any other wrong closer is
    /// read as the innermost bracket's closer. Each is one error, at the closer.
    pub(super) fn close(&mut self, byte: u8, at: usize) {
        self.pos += 1;
        let token = |b: u8| match b {
            b'}' => Token::RBrace,
            b')' => Token::RParen,
            _ => Token::RBracket,
        };
        match self.open.last().copied() {
            Some((open, open_at)) if closer_of(open) == byte => {
                self.open.pop();
                if open == b'{'
                    && self.misindented.is_none()
                    && self
                        .indent_of(at)
                        .is_some_and(|indent| indent != self.line_indent(open_at))
                {
                    self.misindented = Some((open_at, at));
                }
                self.push(token(byte), at);
            }
            Some((open, open_at)) => {
                let opener = opener_of(byte) as char;
                let matching = self.open.iter().rposition(|&(o, _)| closer_of(o) == byte);
                // Three readings of the wrong closer; the one under which the next few KB
                // nest best wins (ties in this order).
                let (drop_score, typo_score, close_score) = if self.lookahead_left >= 3 * LOOKAHEAD
                {
                    self.lookahead_left -= 3 * LOOKAHEAD;
                    let kinds: Vec<u8> = self.open.iter().map(|&(o, _)| o).collect();
                    let typo = kinds.get(..kinds.len() - 1).unwrap_or_default();
                    (
                        self.mismatches_ahead(&kinds),
                        self.mismatches_ahead(typo),
                        matching.map(|depth| {
                            self.mismatches_ahead(kinds.get(..depth).unwrap_or_default())
                        }),
                    )
                } else {
                    // Past the budget (thousands of wrong closers): the plain reading,
                    // close up to a matching opener if there is one, else drop the closer.
                    // (A tie between closing and dropping goes to closing.)
                    (0, 1, matching.map(|_| 0))
                };
                let best = drop_score
                    .min(typo_score)
                    .min(close_score.unwrap_or(usize::MAX));
                if close_score != Some(best) && drop_score == best {
                    self.bracket_error(
                        Diagnostic::new(
                            codes::E0106,
                            format!(
                                "unexpected closing `{}`: no `{opener}` is open",
                                byte as char
                            ),
                            self.span(at, at + 1),
                        )
                        .with_label("no matching opening bracket")
                        .with_secondary(
                            self.span(open_at, open_at + 1),
                            format!(
                                "the innermost open bracket, closed by a later `{}`",
                                closer_of(open) as char
                            ),
                        )
                        .with_hint("remove it, or add the opening bracket it belongs to"),
                    );
                    return;
                }
                self.bracket_error(
                    Diagnostic::new(
                        codes::E0106,
                        format!(
                            "mismatched closing `{}`: the innermost open bracket is `{}`",
                            byte as char, open as char
                        ),
                        self.span(at, at + 1),
                    )
                    .with_label(format!("expected `{}` here", closer_of(open) as char))
                    .with_secondary(
                        self.span(open_at, open_at + 1),
                        "this bracket is still open",
                    ),
                );
                match matching {
                    Some(depth) if close_score == Some(best) => {
                        // The brackets inside the one this closes were left open.
                        let inner: Vec<u8> = self
                            .open
                            .get(depth + 1..)
                            .unwrap_or_default()
                            .iter()
                            .rev()
                            .map(|&(o, _)| closer_of(o))
                            .collect();
                        for closer in inner {
                            self.tokens.push((token(closer), SimpleSpan::from(at..at)));
                        }
                        self.open.truncate(depth);
                        self.push(token(byte), at);
                    }
                    Some(_) | None => {
                        self.open.pop();
                        self.push(token(closer_of(open)), at);
                    }
                }
            }
            None => {
                // Closers with nothing open and no token between are one mistake, one error.
                let here = self.span(at, at + 1);
                if let Some((i, n, tokens)) = self.stray
                    && tokens == self.tokens.len()
                    && i + 1 == self.diagnostics.len()
                    && let Some(d) = self.diagnostics.get_mut(i)
                {
                    d.primary.span = d.primary.span.to(here);
                    d.message = format!("{} unexpected closing brackets: nothing is open", n + 1);
                    self.stray = Some((i, n + 1, tokens));
                    return;
                }
                self.bracket_error(
                    Diagnostic::new(
                        codes::E0106,
                        format!("unexpected closing `{}`: nothing is open", byte as char),
                        self.span(at, at + 1),
                    )
                    .with_label("no matching opening bracket")
                    .with_hint("remove it, or add the opening bracket it belongs to"),
                );
                self.stray = (self.bracket_errors <= MAX_BRACKET_ERRORS)
                    .then(|| (self.diagnostics.len() - 1, 1, self.tokens.len()));
            }
        }
    }

    /// Keeps a wrong-closer error, unless `MAX_BRACKET_ERRORS` are kept already.
    fn bracket_error(&mut self, d: Diagnostic) {
        self.bracket_errors += 1;
        self.last_bracket_error = Some(d.primary.span);
        if self.bracket_errors <= MAX_BRACKET_ERRORS {
            self.diagnostics.push(d);
        }
    }

    /// How many brackets would mismatch in the next `LOOKAHEAD` bytes (and, if the file ends
    /// there, stay open) with `open` as the open brackets at `pos`. A rough scan: quotes and
    /// comments are not skipped, which only blurs the score.
    fn mismatches_ahead(&self, open: &[u8]) -> usize {
        let mut stack = open.to_vec();
        let mut bad = 0;
        let ahead = self.bytes.get(self.pos..).unwrap_or_default();
        for &b in ahead.iter().take(LOOKAHEAD) {
            match b {
                b'{' | b'(' | b'[' => stack.push(b),
                b'}' | b')' | b']' => {
                    if stack.last().is_some_and(|&o| closer_of(o) == b) {
                        stack.pop();
                    } else {
                        bad += 1;
                        if let Some(depth) = stack.iter().rposition(|&o| closer_of(o) == b) {
                            stack.truncate(depth);
                        }
                    }
                }
                _ => {}
            }
        }
        if ahead.len() <= LOOKAHEAD {
            bad += stack.len();
        }
        bad
    }
}
