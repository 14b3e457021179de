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
}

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
