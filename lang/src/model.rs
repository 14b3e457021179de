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
            /// The id as an index into its list.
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
    /// The domain: types, predicates, actions and rules.
    pub domain: Domain,
    /// The problem: objects, initial facts and goals.
    pub problem: Problem,
}

/// A checked domain: types, predicates, action schemas and `derive` rules.
#[derive(Clone, Debug)]
pub struct Domain {
    /// The domain's name.
    pub name: String,
    /// Span of the domain's name.
    pub span: Span,
    /// `TypeId(0)` is always the implicit root type `object`.
    pub types: Vec<Type>,
    /// Every predicate; `PredId` indexes this.
    pub preds: Vec<Predicate>,
    /// Every action schema; `ActionId` indexes this.
    pub actions: Vec<Action>,
    /// `derive` rules: static predicates computed from attributes at grounding.
    pub rules: Vec<Rule>,
    /// The attribute names expressions read (`Expr::Attr` indexes this).
    pub attrs: Vec<String>,
}

/// A type of the domain.
#[derive(Clone, Debug)]
pub struct Type {
    /// The type's name.
    pub name: String,
    /// Direct supertypes. `.asm` types have at most one; PDDL `either` may give several.
    /// Empty only for the root `object`.
    pub parents: Vec<TypeId>,
    /// Span of the type's name where declared (the domain's name for `object`).
    pub span: Span,
}

/// A predicate of the domain.
#[derive(Clone, Debug)]
pub struct Predicate {
    /// The predicate's name.
    pub name: String,
    /// Parameter names as written (PDDL `?x`; `.asm` predicates have none, so empty strings).
    pub param_names: Vec<String>,
    /// The parameters' types, in order.
    pub params: Vec<TypeId>,
    /// Where the predicate is declared.
    pub span: Span,
}

/// A parameter of an action or a `derive` rule.
#[derive(Clone, Debug)]
pub struct Param {
    /// The parameter's name as written.
    pub name: String,
    /// The parameter's type.
    pub ty: TypeId,
    /// Where the parameter is declared (`r: robot`).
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

/// An atom of an action schema: a predicate over terms.
#[derive(Clone, Debug)]
pub struct Atom {
    /// The predicate.
    pub pred: PredId,
    /// The arguments, one per predicate parameter.
    pub args: Vec<Term>,
    /// Where the atom is written.
    pub span: Span,
}

/// An atom of an action schema or its negation.
#[derive(Clone, Debug)]
pub struct Literal {
    /// `false` for a negated atom (`not p(..)`).
    pub positive: bool,
    /// The atom.
    pub atom: Atom,
}

/// A logical precondition of an action.
#[derive(Clone, Debug)]
pub enum Condition {
    /// A literal that must hold.
    Lit(Literal),
    /// `a == b` (`equal`) or `a != b`.
    Eq {
        /// The left term.
        a: Term,
        /// The right term.
        b: Term,
        /// `true` for `==`, `false` for `!=`.
        equal: bool,
        /// Where the comparison is written.
        span: Span,
    },
}

/// A `do { … }` block: the Rhai text between the braces and where it sits in the file.
#[derive(Clone, Debug)]
pub struct DoBlock {
    /// The Rhai source between the braces.
    pub text: String,
    /// Span of `text` itself (inside the braces), so Rhai positions map back into the file.
    pub span: Span,
}

/// An action schema: parameters, preconditions, effects and the robot code that carries it out.
#[derive(Clone, Debug)]
pub struct Action {
    /// The action's name.
    pub name: String,
    /// Span of the action's name.
    pub name_span: Span,
    /// Span of the whole action declaration.
    pub span: Span,
    /// The parameters, in order; `Term::Param` indexes this.
    pub params: Vec<Param>,
    /// Parameters marked `uses`: exclusive resources.
    pub uses: Vec<u32>,
    /// Logical preconditions: literals and term (in)equalities.
    pub pre: Vec<Condition>,
    /// Numeric conditions of `pre` (static: attributes never change), resolved at grounding.
    pub num_pre: Vec<NumCond>,
    /// Effects: atoms added (positive) or deleted (negative).
    pub eff: Vec<Literal>,
    /// The `do` block, if the action has one.
    pub body: Option<DoBlock>,
}

/// A numeric (or boolean) condition over the attributes of parameters and constants.
#[derive(Clone, Debug)]
pub struct NumCond {
    /// The condition; it evaluates to a boolean.
    pub expr: Expr,
    /// Where the condition is written.
    pub span: Span,
}

/// `derive p(x: T, …) for y: U, … when c1, c2, …;`: `p(x, …)` holds when some binding of the
/// `for` parameters meets every condition. `params[..head]` are the head's, in order.
#[derive(Clone, Debug)]
pub struct Rule {
    /// The predicate the rule derives.
    pub pred: PredId,
    /// The head's parameters, then the `for` parameters.
    pub params: Vec<Param>,
    /// How many of `params` are the head's.
    pub head: usize,
    /// The `when` conditions; every one must hold.
    pub conds: Vec<NumCond>,
    /// Where the rule is written.
    pub span: Span,
}

/// A checked expression. Units are the attributes' own: millimetres and degrees.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A number literal.
    Number(f64),
    /// `[a, b]` (two or three numbers).
    List(Vec<Expr>),
    /// An attribute of a parameter's (or a constant's) object.
    Attr(Term, AttrId),
    /// A component of a vector (`.x` is `[0]`).
    Index(Box<Expr>, usize),
    /// `-a`.
    Neg(Box<Expr>),
    /// `not a`.
    Not(Box<Expr>),
    /// `a op b`: arithmetic, `and` or `or`.
    Binary(BinOp, Box<Expr>, Box<Expr>),
    /// `a op b`, with `within tol` when given: `==` holds when |a − b| ≤ tol, `<` when
    /// a < b + tol, and so on.
    Compare(CmpOp, Box<Expr>, Box<Expr>, Option<Box<Expr>>),
    /// A call of a built-in function.
    Call(Func, Vec<Expr>),
    /// `a == b` / `a != b` between objects inside a larger expression (`equal`).
    Same(Term, Term, bool),
}

/// An arithmetic or boolean operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    /// `+`.
    Add,
    /// `-`.
    Sub,
    /// `*`.
    Mul,
    /// `/`.
    Div,
    /// `and`.
    And,
    /// `or`.
    Or,
}

/// A comparison operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CmpOp {
    /// `<`.
    Lt,
    /// `<=`.
    Le,
    /// `>`.
    Gt,
    /// `>=`.
    Ge,
    /// `==`.
    Eq,
    /// `!=`.
    Ne,
}

impl BinOp {
    /// The operator as written in `.asm` (`+`, `and`, …).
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
    /// The operator as written in `.asm` (`<`, `==`, …).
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

    /// The operator with its sides swapped: `a < b` is `b > a`.
    pub fn mirrored(self) -> CmpOp {
        match self {
            CmpOp::Lt => CmpOp::Gt,
            CmpOp::Le => CmpOp::Ge,
            CmpOp::Gt => CmpOp::Lt,
            CmpOp::Ge => CmpOp::Le,
            CmpOp::Eq | CmpOp::Ne => self,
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
    /// `abs(x)`: absolute value.
    Abs,
    /// `min(a, b, …)`: the smallest of two or more numbers.
    Min,
    /// `max(a, b, …)`: the largest of two or more numbers.
    Max,
    /// `sqrt(x)`: square root.
    Sqrt,
    /// `angle_diff(a, b)`: the difference of two directions in degrees, modulo 360, in 0..=180.
    AngleDiff,
    /// `dir(deg)`: the unit vector `[cos, sin]` of a direction in degrees.
    Dir,
    /// `dot(v, w)`.
    Dot,
    /// `cross(v, w)`: of two 2-vectors, the scalar `v.x·w.y − v.y·w.x`.
    Cross,
    /// `sin(deg)`: sine of an angle in degrees.
    Sin,
    /// `cos(deg)`: cosine of an angle in degrees.
    Cos,
}

impl Func {
    /// Every built-in function.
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

    /// The name expressions call it by.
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

    /// The function called `name`, if there is one.
    pub fn named(name: &str) -> Option<Func> {
        Func::ALL.into_iter().find(|f| f.name() == name)
    }
}

/// An attribute value as written in the problem.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A single number, e.g. `reach: 900`.
    Number(f64),
    /// A list of numbers, e.g. `at: [100, 100]`.
    List(Vec<f64>),
}

/// An object of the problem with its attributes.
#[derive(Clone, Debug)]
pub struct Object {
    /// The object's name.
    pub name: String,
    /// Its declared type.
    pub ty: TypeId,
    /// Its attributes by name, in the order written, each with its value's span.
    pub attrs: IndexMap<String, (Value, Span)>,
    /// Span of the object's name where declared.
    pub span: Span,
}

/// An atom over objects: an initial fact or a goal.
#[derive(Clone, Debug)]
pub struct GroundAtom {
    /// The predicate.
    pub pred: PredId,
    /// The arguments, one per predicate parameter.
    pub args: Vec<ObjectId>,
    /// Where the atom is written.
    pub span: Span,
}

/// A goal atom or its negation.
#[derive(Clone, Debug)]
pub struct GroundLiteral {
    /// `false` for a negated goal (`not p(..)`).
    pub positive: bool,
    /// The atom.
    pub atom: GroundAtom,
}

/// A checked problem: objects, initial facts and goals.
#[derive(Clone, Debug)]
pub struct Problem {
    /// The problem's name.
    pub name: String,
    /// Span of the problem's name.
    pub span: Span,
    /// Every object; `ObjectId` indexes this.
    pub objects: Vec<Object>,
    /// The initial facts.
    pub init: Vec<GroundAtom>,
    /// The goal literals; every one must hold.
    pub goal: Vec<GroundLiteral>,
}

impl Domain {
    /// Which predicates some action's effect changes, by `PredId` index; the others are static
    /// (only the initial facts and `derive` rules make them true).
    pub fn changing_preds(&self) -> Vec<bool> {
        let mut changing = vec![false; self.preds.len()];
        for e in self.actions.iter().flat_map(|a| &a.eff) {
            if let Some(c) = changing.get_mut(e.atom.pred.idx()) {
                *c = true;
            }
        }
        changing
    }

    /// The type with id `id`.
    pub fn ty(&self, id: TypeId) -> &Type {
        &self.types[id.idx()]
    }

    /// The predicate with id `id`.
    pub fn pred(&self, id: PredId) -> &Predicate {
        &self.preds[id.idx()]
    }

    /// The action with id `id`.
    pub fn action(&self, id: ActionId) -> &Action {
        &self.actions[id.idx()]
    }

    /// The id of the type called `name`.
    pub fn type_named(&self, name: &str) -> Option<TypeId> {
        self.types
            .iter()
            .position(|t| t.name == name)
            .map(|i| TypeId(i as u32))
    }

    /// The id of the predicate called `name`.
    pub fn pred_named(&self, name: &str) -> Option<PredId> {
        self.preds
            .iter()
            .position(|p| p.name == name)
            .map(|i| PredId(i as u32))
    }

    /// The id of the attribute called `name`, if an expression reads it.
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

    /// The id of the action called `name`.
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
    /// The object with id `id`.
    pub fn object(&self, id: ObjectId) -> &Object {
        &self.objects[id.idx()]
    }

    /// The id of the object called `name`.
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
