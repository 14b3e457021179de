//! The syntax tree of one `.asm` file, exactly as written: names are strings, every node has
//! its span, nothing is resolved. Items that failed to parse are simply absent (the parser has
//! already reported them). The checker turns this into the `model`.

use crate::span::Span;

/// A name and where it is written.
#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq, Default)]
pub struct File {
    pub items: Vec<Item>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    Use(Path),
    Domain(Domain),
    Problem(Problem),
}

/// `std::welding`.
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    pub segments: Vec<Ident>,
    pub span: Span,
}

impl Path {
    pub fn text(&self) -> String {
        let names: Vec<&str> = self.segments.iter().map(|s| s.name.as_str()).collect();
        names.join("::")
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Domain {
    pub name: Ident,
    pub types: Vec<TypeDecl>,
    pub preds: Vec<PredDecl>,
    pub actions: Vec<ActionDecl>,
    pub derives: Vec<DeriveDecl>,
    pub span: Span,
}

/// `derive reach(r: robot, p: place) when distance(r.base, p.at) <= r.reach;`: the static
/// predicate holds for every binding of the head's parameters for which some binding of the
/// `for` parameters meets every condition.
#[derive(Clone, Debug, PartialEq)]
pub struct DeriveDecl {
    pub pred: Ident,
    pub params: Vec<ParamDecl>,
    /// `for a: tube, b: tube`: existentially bound.
    pub extra: Vec<ParamDecl>,
    pub conds: Vec<Expr>,
    pub span: Span,
}

/// `container: place` inside a `type` line.
#[derive(Clone, Debug, PartialEq)]
pub struct TypeDecl {
    pub name: Ident,
    pub parent: Option<Ident>,
}

/// `pred in(tube, place);`
#[derive(Clone, Debug, PartialEq)]
pub struct PredDecl {
    pub name: Ident,
    pub params: Vec<Ident>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ActionDecl {
    pub name: Ident,
    pub params: Vec<ParamDecl>,
    pub uses: Vec<Ident>,
    pub pre: Vec<Cond>,
    pub eff: Vec<Lit>,
    pub bodies: Vec<DoBody>,
    pub span: Span,
}

/// `r: robot` in an action's parameter list.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamDecl {
    pub name: Ident,
    pub ty: Ident,
    pub span: Span,
}

/// The raw Rhai text of a `do { … }` block.
#[derive(Clone, Debug, PartialEq)]
pub struct DoBody {
    pub text: String,
    /// The text between the braces.
    pub span: Span,
    /// The `do` keyword.
    pub keyword: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Cond {
    Lit(Lit),
    /// `a == b` (`equal`) or `a != b`.
    Cmp {
        a: Ident,
        b: Ident,
        equal: bool,
        span: Span,
    },
    /// Any other condition: a numeric or boolean expression over attributes.
    Expr(Expr),
}

/// An expression as written (in a `pre` or a `derive`).
#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    Number(f64),
    Name(Ident),
    /// `[x, y]`.
    List(Vec<Expr>),
    /// `f(a, b)`: a built-in function, or a predicate written as a condition.
    Call(Ident, Vec<Expr>),
    /// `e.name`: an attribute of an object, or `.x`/`.y`/`.z` of a vector.
    Field(Box<Expr>, Ident),
    /// `e[n]`: a component of a vector.
    Index(Box<Expr>, f64, Span),
    Neg(Box<Expr>),
    /// `not e` or `!e`.
    Not(Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `a OP b`, optionally `within tol`.
    Compare(CmpOp, Box<Expr>, Box<Expr>, Option<Box<Expr>>),
}

pub use crate::model::{BinOp, CmpOp};

/// `p(a, b)` or `!p(a, b)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Lit {
    pub positive: bool,
    pub pred: Ident,
    pub args: Vec<Ident>,
    /// The whole literal, `!` included.
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    pub name: Ident,
    pub domain: Path,
    pub objects: Vec<ObjectDecl>,
    pub init: Vec<Lit>,
    pub goal: Vec<Lit>,
    pub span: Span,
}

/// `a, b: tube { length: 300 };`
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectDecl {
    pub names: Vec<Ident>,
    pub ty: Ident,
    pub attrs: Vec<Attr>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Attr {
    pub name: Ident,
    pub value: AttrValue,
    pub value_span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum AttrValue {
    Number(f64),
    List(Vec<f64>),
}
