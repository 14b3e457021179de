//! The checked model: one domain and one problem, typed, every name resolved to an id,
//! every item keeping its span. The planner and the lowering read only this, never the AST.
//! Both the `.asm` checker and the PDDL reader produce it.

use crate::span::Span;
use indexmap::IndexMap;

macro_rules! id {
    ($(#[$m:meta])* $name:ident) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub struct $name(pub u32);
        impl $name {
            pub fn idx(self) -> usize {
                self.0 as usize
            }
        }
    };
}

id!(
    /// Index into `Domain::types`.
    TypeId
);
id!(
    /// Index into `Domain::preds`.
    PredId
);
id!(
    /// Index into `Domain::actions`.
    ActionId
);
id!(
    /// Index into `Problem::objects` (PDDL domain constants are objects too).
    ObjectId
);
id!(
    /// Index into `Domain::attrs`: an attribute name that an expression reads.
    AttrId
);

/// A checked domain and problem, ready for grounding.
#[derive(Clone, Debug)]
pub struct Program {
    pub domain: Domain,
    pub problem: Problem,
}

#[derive(Clone, Debug)]
pub struct Domain {
    pub name: String,
    pub span: Span,
    /// `TypeId(0)` is always the implicit root type `object`.
    pub types: Vec<Type>,
    pub preds: Vec<Predicate>,
    pub actions: Vec<Action>,
    /// `derive` rules: static predicates computed from attributes at grounding.
    pub rules: Vec<Rule>,
    /// The attribute names expressions read (`Expr::Attr` indexes this).
    pub attrs: Vec<String>,
}

#[derive(Clone, Debug)]
pub struct Type {
    pub name: String,
    /// Direct supertypes. `.asm` types have at most one; PDDL `either` may give several.
    /// Empty only for the root `object`.
    pub parents: Vec<TypeId>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct Predicate {
    pub name: String,
    /// Parameter names as written (PDDL `?x`; `.asm` predicates have none, so empty strings).
    pub param_names: Vec<String>,
    pub params: Vec<TypeId>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct Param {
    pub name: String,
    pub ty: TypeId,
    pub span: Span,
}

/// An argument of an atom inside an action schema.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Term {
    /// Index into the action's `params`.
    Param(u32),
    /// A constant (PDDL domain constants).
    Object(ObjectId),
}

#[derive(Clone, Debug)]
pub struct Atom {
    pub pred: PredId,
    pub args: Vec<Term>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct Literal {
    pub positive: bool,
    pub atom: Atom,
}

#[derive(Clone, Debug)]
pub enum Condition {
    Lit(Literal),
    /// `a == b` (`equal`) or `a != b`.
    Eq {
        a: Term,
        b: Term,
        equal: bool,
        span: Span,
    },
}

/// A `do { … }` block: the Rhai text between the braces and where it sits in the file.
#[derive(Clone, Debug)]
pub struct DoBlock {
    pub text: String,
    /// Span of `text` itself (inside the braces), so Rhai positions map back into the file.
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct Action {
    pub name: String,
    pub name_span: Span,
    pub span: Span,
    pub params: Vec<Param>,
    /// Parameters marked `uses`: exclusive resources.
    pub uses: Vec<u32>,
    pub pre: Vec<Condition>,
    /// Numeric conditions of `pre` (static: attributes never change), resolved at grounding.
    pub num_pre: Vec<NumCond>,
    pub eff: Vec<Literal>,
    pub body: Option<DoBlock>,
}

/// A numeric (or boolean) condition over the attributes of parameters and constants.
#[derive(Clone, Debug)]
pub struct NumCond {
    pub expr: Expr,
    pub span: Span,
}

/// `derive p(x: T, …) for y: U, … when c1, c2, …;`: `p(x, …)` holds when some binding of the
/// `for` parameters meets every condition. `params[..head]` are the head's, in order.
#[derive(Clone, Debug)]
pub struct Rule {
    pub pred: PredId,
    pub params: Vec<Param>,
    pub head: usize,
    pub conds: Vec<NumCond>,
    pub span: Span,
}

/// A checked expression. Units are the attributes' own: millimetres and degrees.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    Number(f64),
    /// `[a, b]` (two or three numbers).
    List(Vec<Expr>),
    /// An attribute of a parameter's (or a constant's) object.
    Attr(Term, AttrId),
    /// A component of a vector (`.x` is `[0]`).
    Index(Box<Expr>, usize),
    Neg(Box<Expr>),
    Not(Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `a op b`, with `within tol` when given: `==` holds when |a − b| ≤ tol, `<` when
    /// a < b + tol, and so on.
    Compare(CmpOp, Box<Expr>, Box<Expr>, Option<Box<Expr>>),
    Call(Func, Vec<Expr>),
    /// `a == b` / `a != b` between objects inside a larger expression (`equal`).
    Same(Term, Term, bool),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    And,
    Or,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CmpOp {
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
}

impl BinOp {
    pub fn symbol(self) -> &'static str {
        match self {
            BinOp::Add => "+",
            BinOp::Sub => "-",
            BinOp::Mul => "*",
            BinOp::Div => "/",
            BinOp::And => "and",
            BinOp::Or => "or",
        }
    }
}

impl CmpOp {
    pub fn symbol(self) -> &'static str {
        match self {
            CmpOp::Lt => "<",
            CmpOp::Le => "<=",
            CmpOp::Gt => ">",
            CmpOp::Ge => ">=",
            CmpOp::Eq => "==",
            CmpOp::Ne => "!=",
        }
    }
}

/// The built-in functions of expressions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    /// `distance(p, q)`: Euclidean distance of two points, mm.
    Distance,
    /// `norm(v)`: length of a vector.
    Norm,
    Abs,
    /// `min(a, b, …)`, `max(a, b, …)`: two or more numbers.
    Min,
    Max,
    Sqrt,
    /// `angle_diff(a, b)`: the difference of two directions in degrees, modulo 360, in 0..=180.
    AngleDiff,
    /// `dir(deg)`: the unit vector `[cos, sin]` of a direction in degrees.
    Dir,
    /// `dot(v, w)`.
    Dot,
    /// `cross(v, w)`: of two 2-vectors, the scalar `v.x·w.y − v.y·w.x`.
    Cross,
    /// `sin(deg)`, `cos(deg)`: of an angle in degrees.
    Sin,
    Cos,
}

impl Func {
    pub const ALL: [Func; 12] = [
        Func::Distance,
        Func::Norm,
        Func::Abs,
        Func::Min,
        Func::Max,
        Func::Sqrt,
        Func::AngleDiff,
        Func::Dir,
        Func::Dot,
        Func::Cross,
        Func::Sin,
        Func::Cos,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Func::Distance => "distance",
            Func::Norm => "norm",
            Func::Abs => "abs",
            Func::Min => "min",
            Func::Max => "max",
            Func::Sqrt => "sqrt",
            Func::AngleDiff => "angle_diff",
            Func::Dir => "dir",
            Func::Dot => "dot",
            Func::Cross => "cross",
            Func::Sin => "sin",
            Func::Cos => "cos",
        }
    }

    pub fn named(name: &str) -> Option<Func> {
        Func::ALL.into_iter().find(|f| f.name() == name)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Number(f64),
    List(Vec<f64>),
}

#[derive(Clone, Debug)]
pub struct Object {
    pub name: String,
    pub ty: TypeId,
    pub attrs: IndexMap<String, (Value, Span)>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct GroundAtom {
    pub pred: PredId,
    pub args: Vec<ObjectId>,
    pub span: Span,
}

#[derive(Clone, Debug)]
pub struct GroundLiteral {
    pub positive: bool,
    pub atom: GroundAtom,
}

#[derive(Clone, Debug)]
pub struct Problem {
    pub name: String,
    pub span: Span,
    pub objects: Vec<Object>,
    pub init: Vec<GroundAtom>,
    pub goal: Vec<GroundLiteral>,
}

impl Domain {
    pub fn ty(&self, id: TypeId) -> &Type {
        &self.types[id.idx()]
    }

    pub fn pred(&self, id: PredId) -> &Predicate {
        &self.preds[id.idx()]
    }

    pub fn action(&self, id: ActionId) -> &Action {
        &self.actions[id.idx()]
    }

    pub fn type_named(&self, name: &str) -> Option<TypeId> {
        self.types
            .iter()
            .position(|t| t.name == name)
            .map(|i| TypeId(i as u32))
    }

    pub fn pred_named(&self, name: &str) -> Option<PredId> {
        self.preds
            .iter()
            .position(|p| p.name == name)
            .map(|i| PredId(i as u32))
    }

    pub fn attr_named(&self, name: &str) -> Option<AttrId> {
        self.attrs
            .iter()
            .position(|a| a == name)
            .map(|i| AttrId(i as u32))
    }

    /// Predicates some `derive` rule computes.
    pub fn derived(&self, pred: PredId) -> bool {
        self.rules.iter().any(|r| r.pred == pred)
    }

    pub fn action_named(&self, name: &str) -> Option<ActionId> {
        self.actions
            .iter()
            .position(|a| a.name == name)
            .map(|i| ActionId(i as u32))
    }

    /// `sub` is `sup` or a (transitive) subtype of it. Safe on cyclic input. Single-parent
    /// chains (every `.asm` hierarchy) are walked without allocating; `either` types (PDDL)
    /// take a marked search.
    pub fn is_subtype(&self, sub: TypeId, sup: TypeId) -> bool {
        let mut at = sub;
        for _ in 0..=self.types.len() {
            if at == sup {
                return true;
            }
            match self.types.get(at.idx()).map(|t| t.parents.as_slice()) {
                Some([]) | None => return false,
                Some([parent]) => at = *parent,
                Some(_) => break,
            }
        }
        let mut stack = vec![at];
        let mut seen = vec![false; self.types.len()];
        while let Some(t) = stack.pop() {
            if t == sup {
                return true;
            }
            match seen.get_mut(t.idx()) {
                Some(s) if !*s => *s = true,
                _ => continue,
            }
            stack.extend(self.types[t.idx()].parents.iter().copied());
        }
        false
    }
}

impl Problem {
    pub fn object(&self, id: ObjectId) -> &Object {
        &self.objects[id.idx()]
    }

    pub fn object_named(&self, name: &str) -> Option<ObjectId> {
        self.objects
            .iter()
            .position(|o| o.name == name)
            .map(|i| ObjectId(i as u32))
    }
}

impl Program {
    /// Objects whose type is `ty` or a subtype of it, in declaration order.
    pub fn objects_of(&self, ty: TypeId) -> Vec<ObjectId> {
        (0..self.problem.objects.len())
            .map(|i| ObjectId(i as u32))
            .filter(|&o| self.domain.is_subtype(self.problem.object(o).ty, ty))
            .collect()
    }

    /// `pred(a, b)` with object names, for messages and plan output.
    pub fn fmt_atom(&self, pred: PredId, args: &[ObjectId]) -> String {
        let names: Vec<&str> = args
            .iter()
            .map(|&o| self.problem.object(o).name.as_str())
            .collect();
        format!("{}({})", self.domain.pred(pred).name, names.join(", "))
    }

    /// `Action(a, b)` with object names.
    pub fn fmt_action(&self, action: ActionId, args: &[ObjectId]) -> String {
        let names: Vec<&str> = args
            .iter()
            .map(|&o| self.problem.object(o).name.as_str())
            .collect();
        format!("{}({})", self.domain.action(action).name, names.join(", "))
    }
}
