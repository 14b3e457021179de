//! The `.asm` lexer: turns source text into tokens with byte spans, skipping whitespace and
//! comments, and keeps a `do { … }` block as one raw token (its braces balanced, Rhai strings
//! and comments respected). It also checks bracket balance and nesting depth, so the parser
//! never meets an input nested deeper than `MAX_DEPTH`. It knows nothing of the grammar.

mod brackets;

use chumsky::span::SimpleSpan;

use crate::codes;
use crate::diagnostic::Diagnostic;
use crate::span::{FileId, Span};
use crate::token::{Keyword, Token};
use brackets::{LOOKAHEAD_BUDGET, MAX_BRACKET_ERRORS, closer_of};

/// Deepest bracket nesting accepted. The grammar needs four levels (`do` bodies are one token); the limit keeps the
/// parser's recursive recovery far from the stack's end on hostile input.
pub const MAX_DEPTH: usize = 16;

/// What the lexer produced: tokens with byte ranges, and its diagnostics.
pub struct Lexed<'src> {
    pub tokens: Vec<(Token<'src>, SimpleSpan)>,
    pub diagnostics: Vec<Diagnostic>,
    /// Byte offset of the first delimiter problem (unclosed, mismatched or too deep), if any.
    /// Parser errors from there on are consequences and are dropped.
    pub delimiter_trouble: Option<usize>,
}

/// Lex `text` (the contents of `file`).
pub fn lex(file: FileId, text: &str) -> Lexed<'_> {
    let mut lexer = Lexer {
        file,
        text,
        bytes: text.as_bytes(),
        pos: 0,
        tokens: Vec::new(),
        diagnostics: Vec::new(),
        open: Vec::new(),
        delimiter_trouble: None,
        misindented: None,
        stray: None,
        lookahead_left: LOOKAHEAD_BUDGET,
        bracket_errors: 0,
        last_bracket_error: None,
        line_starts: std::iter::once(0)
            .chain(
                text.bytes()
                    .enumerate()
                    .filter(|&(_, b)| b == b'\n')
                    .map(|(i, _)| i + 1),
            )
            .collect(),
    };
    lexer.run();
    if lexer.bracket_errors > MAX_BRACKET_ERRORS
        && let Some(last) = lexer.last_bracket_error
    {
        let more = lexer.bracket_errors - MAX_BRACKET_ERRORS;
        lexer.diagnostics.push(
            Diagnostic::new(
                codes::E0106,
                format!("{more} more unexpected or mismatched closing brackets"),
                last,
            )
            .with_label("the last of them")
            .with_hint(format!(
                "only the first {MAX_BRACKET_ERRORS} are reported one by one; fix those first"
            )),
        );
    }
    Lexed {
        tokens: lexer.tokens,
        diagnostics: lexer.diagnostics,
        delimiter_trouble: lexer.delimiter_trouble,
    }
}

struct Lexer<'src> {
    file: FileId,
    text: &'src str,
    bytes: &'src [u8],
    pos: usize,
    tokens: Vec<(Token<'src>, SimpleSpan)>,
    diagnostics: Vec<Diagnostic>,
    /// Open brackets: the opening byte and its offset.
    open: Vec<(u8, usize)>,
    delimiter_trouble: Option<usize>,
    /// Where each line starts (offset 0 and every byte after a `\n`).
    line_starts: Vec<usize>,
    /// The first `{ … }` pair whose `}` starts a line indented unlike the `{`'s line.
    misindented: Option<(usize, usize)>,
    /// The last closer-with-nothing-open error: its index, how many closers it covers, and
    /// the token count then (a token since ends the run).
    stray: Option<(usize, usize, usize)>,
    /// What is left of `LOOKAHEAD_BUDGET`.
    lookahead_left: usize,
    /// Wrong closers seen (E0106), and where the last one was: past `MAX_BRACKET_ERRORS` they
    /// are counted, not kept, so 400 KB of `)` cannot make 400,000 diagnostics.
    bracket_errors: usize,
    last_bracket_error: Option<Span>,
}

fn is_ident_start(c: char) -> bool {
    c == '_' || c.is_alphabetic()
}

fn is_ident_continue(c: char) -> bool {
    c == '_' || c.is_alphanumeric()
}

impl<'src> Lexer<'src> {
    fn span(&self, start: usize, end: usize) -> Span {
        Span::new(self.file, start, end)
    }

    fn peek(&self) -> Option<u8> {
        self.bytes.get(self.pos).copied()
    }

    fn peek_at(&self, ahead: usize) -> Option<u8> {
        self.bytes.get(self.pos + ahead).copied()
    }

    fn current_char(&self) -> Option<char> {
        self.text
            .get(self.pos..)
            .and_then(|rest| rest.chars().next())
    }

    /// The offset where the line holding offset `at` starts.
    fn line_start(&self, at: usize) -> usize {
        let line = self.line_starts.partition_point(|&start| start <= at);
        line.checked_sub(1)
            .and_then(|i| self.line_starts.get(i))
            .copied()
            .unwrap_or(0)
    }

    /// The indentation (in bytes) of the line holding offset `at`.
    fn line_indent(&self, at: usize) -> usize {
        let start = self.line_start(at);
        self.bytes.get(start..).map_or(0, |rest| {
            rest.iter()
                .take_while(|&&c| c == b' ' || c == b'\t')
                .count()
        })
    }

    /// The indentation of `at`'s line if `at` is the first thing on it.
    fn indent_of(&self, at: usize) -> Option<usize> {
        let indent = self.line_indent(at);
        (self.line_start(at) + indent == at).then_some(indent)
    }

    fn trouble(&mut self, at: usize) {
        if self.delimiter_trouble.is_none() {
            self.delimiter_trouble = Some(at);
        }
    }

    fn push(&mut self, token: Token<'src>, start: usize) {
        self.tokens.push((token, SimpleSpan::from(start..self.pos)));
    }

    fn run(&mut self) {
        while self.skip_trivia() {
            let start = self.pos;
            let Some(byte) = self.peek() else { break };
            match byte {
                b'{' | b'(' | b'[' => {
                    if self.open.len() >= MAX_DEPTH {
                        self.diagnostics.push(
                            Diagnostic::new(
                                codes::E0104,
                                format!("brackets nested more than {MAX_DEPTH} deep"),
                                self.span(start, start + 1),
                            )
                            .with_label("too deep")
                            .with_hint(
                                "no `.asm` construct nests this deep; look for runaway brackets",
                            ),
                        );
                        // Everything inside the outermost open bracket is suspect.
                        let outermost = self.open.first().map_or(start, |&(_, at)| at);
                        self.trouble(outermost);
                        // Stop here: what follows cannot be parsed sensibly, and unclosed
                        // brackets below this point are the same mistake.
                        self.open.clear();
                        return;
                    }
                    self.open.push((byte, start));
                    self.pos += 1;
                    let token = match byte {
                        b'{' => Token::LBrace,
                        b'(' => Token::LParen,
                        _ => Token::LBracket,
                    };
                    self.push(token, start);
                }
                b'}' | b')' | b']' => self.close(byte, start),
                b';' => self.single(Token::Semi),
                b',' => self.single(Token::Comma),
                b':' if self.peek_at(1) == Some(b':') => {
                    self.pos += 2;
                    self.push(Token::PathSep, start);
                }
                b':' => self.single(Token::Colon),
                b'!' if self.peek_at(1) == Some(b'=') => {
                    self.pos += 2;
                    self.push(Token::NotEq, start);
                }
                b'!' => self.single(Token::Bang),
                b'=' if self.peek_at(1) == Some(b'=') => {
                    self.pos += 2;
                    self.push(Token::EqEq, start);
                }
                b'0'..=b'9' | b'.' | b'-' | b'+' if self.number_ahead() => self.number(),
                b'+' => self.single(Token::Plus),
                b'-' => self.single(Token::Minus),
                b'*' => self.single(Token::Star),
                b'/' => self.single(Token::Slash),
                b'.' => self.single(Token::Dot),
                b'<' | b'>' => {
                    let eq = self.peek_at(1) == Some(b'=');
                    let token = match (byte, eq) {
                        (b'<', false) => Token::Lt,
                        (b'<', true) => Token::Le,
                        (_, false) => Token::Gt,
                        (_, true) => Token::Ge,
                    };
                    self.pos += if eq { 2 } else { 1 };
                    self.push(token, start);
                }
                _ => self.word_or_unknown(start),
            }
        }
        if self.repair_unclosed_brace() {
            return;
        }
        for &(byte, at) in self.open.clone().iter().rev() {
            let mut diag = Diagnostic::new(
                codes::E0105,
                format!("unclosed `{}`", byte as char),
                self.span(at, at + 1),
            )
            .with_label("opened here and never closed")
            .with_hint(format!("add the missing `{}`", closer_of(byte) as char));
            // The brace that is really missing is often an inner one, whose `}` was taken by
            // an outer block: the indentation tells.
            if byte == b'{'
                && let Some((inner, closer)) = self.misindented
                && inner > at
            {
                diag = diag
                    .with_secondary(
                        self.span(inner, inner + 1),
                        "this `{` may be the one left open…",
                    )
                    .with_secondary(
                        self.span(closer, closer + 1),
                        "…as this `}` matches it but is indented differently",
                    );
            }
            self.diagnostics.push(diag);
            // Only complaints about the end of the file are consequences of this one.
            self.trouble(self.bytes.len());
        }
    }

    fn single(&mut self, token: Token<'src>) {
        let start = self.pos;
        self.pos += 1;
        self.push(token, start);
    }

    /// Skips whitespace and comments. Returns false at the end of input.
    fn skip_trivia(&mut self) -> bool {
        loop {
            match self.peek() {
                None => return false,
                Some(b' ' | b'\t' | b'\n' | b'\r') => self.pos += 1,
                Some(b'/') if self.peek_at(1) == Some(b'/') => {
                    while let Some(b) = self.peek() {
                        if b == b'\n' {
                            break;
                        }
                        self.pos += 1;
                    }
                }
                Some(b'/') if self.peek_at(1) == Some(b'*') => {
                    let start = self.pos;
                    if !self.skip_block_comment() {
                        self.diagnostics.push(
                            Diagnostic::new(
                                codes::E0102,
                                "unterminated block comment",
                                self.span(start, start + 2),
                            )
                            .with_label("this comment is never closed")
                            .with_hint("close it with `*/`"),
                        );
                        return false;
                    }
                }
                Some(_) => {
                    // Other Unicode whitespace (e.g. a no-break space) is whitespace too.
                    match self.current_char() {
                        Some(c) if c.is_whitespace() => self.pos += c.len_utf8(),
                        _ => return true,
                    }
                }
            }
        }
    }

    /// Skips a `/* … */` comment (nesting allowed) at `pos`. False if it never ends.
    fn skip_block_comment(&mut self) -> bool {
        let mut depth = 0usize;
        while let Some(b) = self.peek() {
            if b == b'/' && self.peek_at(1) == Some(b'*') {
                depth += 1;
                self.pos += 2;
            } else if b == b'*' && self.peek_at(1) == Some(b'/') {
                depth -= 1;
                self.pos += 2;
                if depth == 0 {
                    return true;
                }
            } else {
                self.pos += 1;
            }
        }
        false
    }

    fn number_ahead(&self) -> bool {
        let mut i = self.pos;
        if matches!(self.bytes.get(i), Some(b'-' | b'+')) {
            // After an operand, `-1` is a subtraction (`x-1`), not a negative number.
            if self.after_operand() {
                return false;
            }
            i += 1;
        }
        if self.bytes.get(i) == Some(&b'.') {
            i += 1;
        }
        matches!(self.bytes.get(i), Some(b'0'..=b'9'))
    }

    /// Whether the last token ends an operand (a name, a number, `)` or `]`).
    fn after_operand(&self) -> bool {
        matches!(
            self.tokens.last().map(|(t, _)| t),
            Some(Token::Ident(_) | Token::Number(_) | Token::RParen | Token::RBracket)
        )
    }

    fn number(&mut self) {
        let start = self.pos;
        if matches!(self.peek(), Some(b'-' | b'+')) {
            self.pos += 1;
        }
        while matches!(self.peek(), Some(b'0'..=b'9' | b'.' | b'_')) {
            self.pos += 1;
        }
        if matches!(self.peek(), Some(b'e' | b'E'))
            && (matches!(self.peek_at(1), Some(b'0'..=b'9'))
                || (matches!(self.peek_at(1), Some(b'-' | b'+'))
                    && matches!(self.peek_at(2), Some(b'0'..=b'9'))))
        {
            self.pos += 2;
            while matches!(self.peek(), Some(b'0'..=b'9')) {
                self.pos += 1;
            }
        }
        // A letter glued to a number (`12mm`) is part of the bad literal.
        while self.current_char().is_some_and(is_ident_continue) {
            self.pos += self.current_char().map_or(1, char::len_utf8);
        }
        let literal = self.text.get(start..self.pos).unwrap_or("");
        let cleaned: String = literal.chars().filter(|&c| c != '_').collect();
        match cleaned.parse::<f64>() {
            Ok(value) if value.is_finite() => self.push(Token::Number(value), start),
            _ => {
                self.diagnostics.push(
                    Diagnostic::new(
                        codes::E0103,
                        format!("invalid number `{literal}`"),
                        self.span(start, self.pos),
                    )
                    .with_label("not a number")
                    .with_hint("numbers look like `12`, `-12.5` or `1e3` (millimetres and degrees, no units)"),
                );
                self.push(Token::Number(0.0), start);
            }
        }
    }

    fn word_or_unknown(&mut self, start: usize) {
        let Some(c) = self.current_char() else {
            self.pos += 1;
            return;
        };
        if !is_ident_start(c) {
            self.pos += c.len_utf8();
            // A run of stray characters is one mistake, reported once.
            let mut count = 1;
            while let Some(next) = self.current_char() {
                if next.is_whitespace()
                    || is_ident_start(next)
                    || "{}()[];,:!=/.-+*<>0123456789".contains(next)
                {
                    break;
                }
                self.pos += next.len_utf8();
                count += 1;
            }
            let message = match count {
                1 => format!("unexpected character `{}`", c.escape_debug()),
                _ => format!(
                    "unexpected characters `{}`",
                    self.text.get(start..self.pos).unwrap_or("").escape_debug()
                ),
            };
            self.diagnostics.push(
                Diagnostic::new(codes::E0101, message, self.span(start, self.pos))
                    .with_label("not part of the language")
                    .with_hint(match c {
                        '=' => {
                            "attributes are written `name: value`; comparisons are `==` and `!=`"
                        }
                        '"' | '\'' => {
                            "`.asm` has no strings: quoted text belongs inside a `do` block"
                        }
                        '#' => "comments are `//` or `/* */`",
                        _ => "names start with a letter or `_`; comments are `//` or `/* */`",
                    }),
            );
            return;
        }
        while let Some(c) = self.current_char() {
            if !is_ident_continue(c) {
                break;
            }
            self.pos += c.len_utf8();
        }
        let word = self.text.get(start..self.pos).unwrap_or("");
        match Keyword::from_word(word) {
            Some(Keyword::Do) => {
                self.push(Token::Kw(Keyword::Do), start);
                self.do_body();
            }
            Some(keyword) => self.push(Token::Kw(keyword), start),
            None => self.push(Token::Ident(word), start),
        }
    }

    /// After `do`: if a `{` follows, take the whole balanced block as one token.
    fn do_body(&mut self) {
        if !self.skip_trivia() || self.peek() != Some(b'{') {
            return;
        }
        let open = self.pos;
        self.pos += 1;
        let mut depth = 1usize;
        while let Some(b) = self.peek() {
            match b {
                b'{' => {
                    depth += 1;
                    self.pos += 1;
                }
                b'}' => {
                    depth -= 1;
                    self.pos += 1;
                    if depth == 0 {
                        let body = self.text.get(open + 1..self.pos - 1).unwrap_or("");
                        self.push(Token::DoBody(body), open);
                        return;
                    }
                }
                b'"' | b'`' | b'\'' => self.skip_rhai_string(b),
                b'/' if self.peek_at(1) == Some(b'/') => {
                    while self.peek().is_some_and(|b| b != b'\n') {
                        self.pos += 1;
                    }
                }
                b'/' if self.peek_at(1) == Some(b'*') => {
                    if !self.skip_block_comment() {
                        break;
                    }
                }
                _ => self.pos += 1,
            }
        }
        self.diagnostics.push(
            Diagnostic::new(
                codes::E0107,
                "unterminated `do` block",
                self.span(open, open + 1),
            )
            .with_label("this `{` is never closed")
            .with_hint(
                "a `do` block runs to its matching `}`; check the braces and strings inside it",
            ),
        );
        self.trouble(open);
        self.pos = self.bytes.len();
    }

    /// Skips a Rhai string or character literal starting with `quote` at `pos`.
    fn skip_rhai_string(&mut self, quote: u8) {
        self.pos += 1;
        while let Some(b) = self.peek() {
            self.pos += 1;
            if b == b'\\' {
                self.pos += 1;
            } else if b == quote || (b == b'\n' && quote != b'`') {
                return;
            }
        }
    }
}
