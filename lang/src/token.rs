//! The tokens of `.asm` text: reserved words and the token kinds the lexer produces and the
//! parser consumes. Names borrow the source text. Knows nothing of positions or grammar.

use std::fmt;

/// Reserved words. They cannot be used as names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Keyword {
    Use,
    Domain,
    Type,
    Pred,
    Action,
    Uses,
    Pre,
    Eff,
    Do,
    Problem,
    Objects,
    Init,
    Goal,
    Derive,
}

impl Keyword {
    pub const ALL: [Keyword; 14] = [
        Keyword::Use,
        Keyword::Domain,
        Keyword::Type,
        Keyword::Pred,
        Keyword::Action,
        Keyword::Uses,
        Keyword::Pre,
        Keyword::Eff,
        Keyword::Do,
        Keyword::Problem,
        Keyword::Objects,
        Keyword::Init,
        Keyword::Goal,
        Keyword::Derive,
    ];

    pub fn as_str(self) -> &'static str {
        match self {
            Keyword::Use => "use",
            Keyword::Domain => "domain",
            Keyword::Type => "type",
            Keyword::Pred => "pred",
            Keyword::Action => "action",
            Keyword::Uses => "uses",
            Keyword::Pre => "pre",
            Keyword::Eff => "eff",
            Keyword::Do => "do",
            Keyword::Problem => "problem",
            Keyword::Objects => "objects",
            Keyword::Init => "init",
            Keyword::Goal => "goal",
            Keyword::Derive => "derive",
        }
    }

    pub(crate) fn from_word(word: &str) -> Option<Keyword> {
        Keyword::ALL.into_iter().find(|k| k.as_str() == word)
    }
}

/// One token. Names borrow the source text.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Token<'src> {
    Ident(&'src str),
    Number(f64),
    Kw(Keyword),
    /// The text between the braces of a `do { … }` block.
    DoBody(&'src str),
    LBrace,
    RBrace,
    LParen,
    RParen,
    LBracket,
    RBracket,
    Semi,
    Comma,
    Colon,
    PathSep,
    Bang,
    NotEq,
    EqEq,
    Plus,
    Minus,
    Star,
    Slash,
    Lt,
    Le,
    Gt,
    Ge,
    Dot,
}

impl fmt::Display for Token<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Token::Ident(name) => write!(f, "`{name}`"),
            Token::Number(n) => write!(f, "number `{n}`"),
            Token::Kw(k) => write!(f, "keyword `{}`", k.as_str()),
            Token::DoBody(_) => write!(f, "a `do` block"),
            Token::LBrace => write!(f, "`{{`"),
            Token::RBrace => write!(f, "`}}`"),
            Token::LParen => write!(f, "`(`"),
            Token::RParen => write!(f, "`)`"),
            Token::LBracket => write!(f, "`[`"),
            Token::RBracket => write!(f, "`]`"),
            Token::Semi => write!(f, "`;`"),
            Token::Comma => write!(f, "`,`"),
            Token::Colon => write!(f, "`:`"),
            Token::PathSep => write!(f, "`::`"),
            Token::Bang => write!(f, "`!`"),
            Token::NotEq => write!(f, "`!=`"),
            Token::EqEq => write!(f, "`==`"),
            Token::Plus => write!(f, "`+`"),
            Token::Minus => write!(f, "`-`"),
            Token::Star => write!(f, "`*`"),
            Token::Slash => write!(f, "`/`"),
            Token::Lt => write!(f, "`<`"),
            Token::Le => write!(f, "`<=`"),
            Token::Gt => write!(f, "`>`"),
            Token::Ge => write!(f, "`>=`"),
            Token::Dot => write!(f, "`.`"),
        }
    }
}
