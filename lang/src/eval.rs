//! Evaluating checked expressions (`model::Expr`) over the objects' attributes: numbers,
//! 2- and 3-vectors and booleans, in the attributes' own units (millimetres, degrees). An
//! attribute an object lacks makes the value unknown (`Missing`), and an unknown condition does
//! not hold. Also prints an expression back as text and says why a condition is false, with the
//! numbers. Knows nothing of grounding or of any particular domain.

use crate::model::{
    AttrId, BinOp, CmpOp, Domain, Expr, Func, Object, ObjectId, Program, Rule, Term, Value,
};

/// A value of an expression.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Val {
    /// A number.
    Num(f64),
    /// A vector of `len` (2 or 3) components.
    Vec([f64; 3], u8),
    /// A boolean.
    Bool(bool),
}

/// The attribute an object lacks, which made a value unknown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Missing {
    /// The object lacking the attribute.
    pub object: ObjectId,
    /// The attribute it lacks.
    pub attr: AttrId,
}

/// Attribute values by attribute and object, dense: looked up by index in the hot loops of
/// grounding, never by name.
#[derive(Clone, Debug)]
pub struct AttrTable {
    n_objects: usize,
    values: Vec<Option<Val>>,
}

fn to_val(value: &Value) -> Option<Val> {
    match value {
        Value::Number(n) => Some(Val::Num(*n)),
        Value::List(v) if (2..=3).contains(&v.len()) => {
            let mut out = [0.0; 3];
            for (slot, x) in out.iter_mut().zip(v) {
                *slot = *x;
            }
            Some(Val::Vec(out, v.len() as u8))
        }
        Value::List(_) => None,
    }
}

impl AttrTable {
    /// Reads every attribute the program's expressions name from every object.
    pub fn new(program: &Program) -> AttrTable {
        AttrTable::from_objects(&program.domain.attrs, &program.problem.objects)
    }

    /// A table with no objects (for constant expressions).
    pub fn empty() -> AttrTable {
        AttrTable {
            n_objects: 0,
            values: Vec::new(),
        }
    }

    /// Reads the attributes `names` (indexed by `AttrId`) from `objects`.
    pub fn from_objects(names: &[String], objects: &[Object]) -> AttrTable {
        let n_objects = objects.len();
        let mut values = Vec::with_capacity(names.len() * n_objects);
        for name in names {
            values.extend(
                objects
                    .iter()
                    .map(|o| o.attrs.get(name).and_then(|(v, _)| to_val(v))),
            );
        }
        AttrTable { n_objects, values }
    }

    /// The value of attribute `attr` of `object`; `None` when the object lacks it (or its value is neither a number nor a 2- or 3-vector).
    pub fn get(&self, attr: AttrId, object: ObjectId) -> Option<Val> {
        if object.idx() >= self.n_objects {
            return None;
        }
        self.values
            .get(attr.idx() * self.n_objects + object.idx())
            .copied()
            .flatten()
    }
}

fn object(term: Term, args: &[ObjectId]) -> ObjectId {
    match term {
        Term::Object(o) => o,
        Term::Param(i) => args.get(i as usize).copied().unwrap_or(ObjectId(u32::MAX)),
    }
}

fn num(v: Val) -> f64 {
    match v {
        Val::Num(n) => n,
        Val::Vec(..) | Val::Bool(_) => f64::NAN,
    }
}

fn truth(v: Val) -> bool {
    matches!(v, Val::Bool(true))
}

fn vec_of(v: Val) -> ([f64; 3], usize) {
    match v {
        Val::Vec(c, n) => (c, n as usize),
        Val::Num(_) | Val::Bool(_) => ([f64::NAN; 3], 0),
    }
}

fn zip_vec(a: Val, b: Val, f: impl Fn(f64, f64) -> f64) -> Val {
    let ((x, n), (y, m)) = (vec_of(a), vec_of(b));
    let mut out = [0.0; 3];
    for i in 0..3 {
        out[i] = f(x[i], y[i]);
    }
    Val::Vec(out, n.min(m) as u8)
}

fn map_vec(a: Val, f: impl Fn(f64) -> f64) -> Val {
    let (x, n) = vec_of(a);
    Val::Vec([f(x[0]), f(x[1]), f(x[2])], n as u8)
}

fn dot(a: Val, b: Val) -> f64 {
    let ((x, n), (y, m)) = (vec_of(a), vec_of(b));
    (0..n.min(m)).map(|i| x[i] * y[i]).sum()
}

/// The difference of two directions in degrees, modulo 360, in 0..=180.
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    if d > 180.0 { 360.0 - d } else { d }
}

/// The value of `expr` with parameters bound to `args`.
pub fn eval(expr: &Expr, args: &[ObjectId], table: &AttrTable) -> Result<Val, Missing> {
    let ev = |e: &Expr| eval(e, args, table);
    Ok(match expr {
        Expr::Number(n) => Val::Num(*n),
        Expr::List(items) => {
            let mut out = [0.0; 3];
            for (slot, item) in out.iter_mut().zip(items) {
                *slot = num(ev(item)?);
            }
            Val::Vec(out, items.len().min(3) as u8)
        }
        Expr::Attr(term, attr) => {
            let o = object(*term, args);
            table.get(*attr, o).ok_or(Missing {
                object: o,
                attr: *attr,
            })?
        }
        Expr::Index(e, i) => {
            let (c, n) = vec_of(ev(e)?);
            Val::Num(if *i < n { c[*i] } else { f64::NAN })
        }
        Expr::Neg(e) => match ev(e)? {
            Val::Num(n) => Val::Num(-n),
            v @ Val::Vec(..) => map_vec(v, |x| -x),
            Val::Bool(_) => Val::Num(f64::NAN),
        },
        Expr::Not(e) => Val::Bool(!truth(ev(e)?)),
        Expr::Binary(BinOp::And, a, b) => Val::Bool(truth(ev(a)?) && truth(ev(b)?)),
        Expr::Binary(BinOp::Or, a, b) => Val::Bool(truth(ev(a)?) || truth(ev(b)?)),
        Expr::Binary(op, a, b) => {
            let (x, y) = (ev(a)?, ev(b)?);
            let f = |p: f64, q: f64| match op {
                BinOp::Add => p + q,
                BinOp::Sub => p - q,
                BinOp::Mul => p * q,
                BinOp::Div => p / q,
                BinOp::And | BinOp::Or => f64::NAN,
            };
            match (x, y) {
                (Val::Num(p), Val::Num(q)) => Val::Num(f(p, q)),
                (Val::Vec(..), Val::Vec(..)) => zip_vec(x, y, f),
                (Val::Vec(..), Val::Num(q)) => map_vec(x, |p| f(p, q)),
                (Val::Num(p), Val::Vec(..)) => map_vec(y, |q| f(p, q)),
                _ => Val::Num(f64::NAN),
            }
        }
        Expr::Compare(op, a, b, tol) => {
            let (x, y) = (num(ev(a)?), num(ev(b)?));
            let t = match tol {
                Some(t) => num(ev(t)?),
                None => 0.0,
            };
            Val::Bool(match op {
                CmpOp::Eq => (x - y).abs() <= t,
                CmpOp::Ne => (x - y).abs() > t,
                CmpOp::Lt => x < y + t,
                CmpOp::Le => x <= y + t,
                CmpOp::Gt => x > y - t,
                CmpOp::Ge => x >= y - t,
            })
        }
        Expr::Same(a, b, equal) => Val::Bool((object(*a, args) == object(*b, args)) == *equal),
        Expr::Call(func, items) => {
            let mut vals = [Val::Num(0.0); 2];
            let mut extra = Vec::new();
            for (i, item) in items.iter().enumerate() {
                let v = ev(item)?;
                match vals.get_mut(i) {
                    Some(slot) => *slot = v,
                    None => extra.push(v),
                }
            }
            let [a, b] = vals;
            match func {
                Func::Distance => {
                    Val::Num(dot(zip_vec(a, b, |p, q| p - q), zip_vec(a, b, |p, q| p - q)).sqrt())
                }
                Func::Norm => Val::Num(dot(a, a).sqrt()),
                Func::Abs => Val::Num(num(a).abs()),
                Func::Sqrt => Val::Num(num(a).sqrt()),
                Func::Min | Func::Max => {
                    let all = [a, b].into_iter().take(items.len()).chain(extra);
                    let pick = |p: f64, q: f64| {
                        if *func == Func::Min {
                            p.min(q)
                        } else {
                            p.max(q)
                        }
                    };
                    Val::Num(all.map(num).reduce(pick).unwrap_or(f64::NAN))
                }
                Func::AngleDiff => Val::Num(angle_diff(num(a), num(b))),
                Func::Dir => {
                    let r = num(a).to_radians();
                    Val::Vec([r.cos(), r.sin(), 0.0], 2)
                }
                Func::Dot => Val::Num(dot(a, b)),
                Func::Cross => {
                    let ((x, _), (y, _)) = (vec_of(a), vec_of(b));
                    Val::Num(x[0] * y[1] - x[1] * y[0])
                }
                Func::Sin => Val::Num(num(a).to_radians().sin()),
                Func::Cos => Val::Num(num(a).to_radians().cos()),
            }
        }
    })
}

/// Whether the condition holds; an unknown value (a missing attribute) does not.
pub fn holds(expr: &Expr, args: &[ObjectId], table: &AttrTable) -> bool {
    eval(expr, args, table).is_ok_and(truth)
}

/// A number as messages print it: whole numbers plainly, others to two decimals.
pub fn fmt_num(n: f64) -> String {
    if n.fract() == 0.0 && n.abs() < 1e15 {
        format!("{n:.0}")
    } else {
        let s = format!("{n:.2}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

fn fmt_val(v: Val) -> String {
    match v {
        Val::Num(n) => fmt_num(n),
        Val::Vec(c, n) => {
            let parts: Vec<String> = c.iter().take(n as usize).map(|x| fmt_num(*x)).collect();
            format!("[{}]", parts.join(", "))
        }
        Val::Bool(b) => b.to_string(),
    }
}

/// How an expression prints: the names of its terms and attributes.
pub struct Names<'a> {
    /// How a term (a parameter or a constant) prints.
    pub term: &'a dyn Fn(Term) -> String,
    /// Attribute names, indexed by `AttrId`.
    pub attrs: &'a [String],
}

fn precedence(e: &Expr) -> u8 {
    match e {
        Expr::Binary(BinOp::Or, ..) => 1,
        Expr::Binary(BinOp::And, ..) => 2,
        Expr::Not(_) => 3,
        Expr::Compare(..) | Expr::Same(..) => 4,
        Expr::Binary(BinOp::Add | BinOp::Sub, ..) => 5,
        Expr::Binary(BinOp::Mul | BinOp::Div, ..) => 6,
        Expr::Neg(_) => 7,
        Expr::Number(_) | Expr::List(_) | Expr::Attr(..) | Expr::Index(..) | Expr::Call(..) => 8,
    }
}

/// `expr` as source text (`distance(arm.base, f1.at) <= arm.reach`).
pub fn show(expr: &Expr, names: &Names<'_>) -> String {
    let sub = |e: &Expr, min: u8| {
        let text = show(e, names);
        if precedence(e) < min {
            format!("({text})")
        } else {
            text
        }
    };
    let p = precedence(expr);
    match expr {
        Expr::Number(n) => fmt_num(*n),
        Expr::List(items) => {
            let parts: Vec<String> = items.iter().map(|e| show(e, names)).collect();
            format!("[{}]", parts.join(", "))
        }
        Expr::Attr(term, attr) => format!(
            "{}.{}",
            (names.term)(*term),
            names.attrs.get(attr.idx()).map_or("?", String::as_str)
        ),
        Expr::Index(e, i) => format!("{}[{i}]", sub(e, 8)),
        Expr::Neg(e) => format!("-{}", sub(e, 7)),
        Expr::Not(e) => format!("not {}", sub(e, 3)),
        Expr::Binary(op, a, b) => format!("{} {} {}", sub(a, p), op.symbol(), sub(b, p + 1)),
        Expr::Compare(op, a, b, tol) => {
            let base = format!("{} {} {}", sub(a, 5), op.symbol(), sub(b, 5));
            match tol {
                Some(t) => format!("{base} within {}", sub(t, 5)),
                None => base,
            }
        }
        Expr::Same(a, b, equal) => format!(
            "{} {} {}",
            (names.term)(*a),
            if *equal { "==" } else { "!=" },
            (names.term)(*b)
        ),
        Expr::Call(f, items) => {
            let parts: Vec<String> = items.iter().map(|e| show(e, names)).collect();
            format!("{}({})", f.name(), parts.join(", "))
        }
    }
}

/// Why a condition does not hold, with the numbers: "`distance(arm.base, f9.at)` is 1234.5
/// and `arm.reach` is 900", or which object lacks which attribute. `None` if it holds.
#[allow(clippy::wildcard_enum_match_arm)] // any other form: said plainly
pub fn why_false(
    expr: &Expr,
    args: &[ObjectId],
    table: &AttrTable,
    names: &Names<'_>,
    object_name: &dyn Fn(ObjectId) -> String,
) -> Option<String> {
    match eval(expr, args, table) {
        Ok(Val::Bool(true)) => return None,
        Err(m) => {
            return Some(format!(
                "`{}` has no attribute `{}`",
                object_name(m.object),
                names.attrs.get(m.attr.idx()).map_or("?", String::as_str)
            ));
        }
        Ok(_) => {}
    }
    match expr {
        Expr::Binary(BinOp::And, a, b) => why_false(a, args, table, names, object_name)
            .or_else(|| why_false(b, args, table, names, object_name)),
        Expr::Compare(op, a, b, tol) => {
            let mut parts = Vec::new();
            for side in [a, b] {
                if !matches!(**side, Expr::Number(_))
                    && let Ok(v) = eval(side, args, table)
                {
                    parts.push(format!("`{}` is {}", show(side, names), fmt_val(v)));
                }
            }
            // Against a literal the literal is the requirement: say it ("is 0, not 90 within 5").
            let wanted = match (&**a, &**b) {
                (_, Expr::Number(n)) if !matches!(**a, Expr::Number(_)) => Some((*op, *n)),
                (Expr::Number(n), _) if !matches!(**b, Expr::Number(_)) => {
                    Some((op.mirrored(), *n))
                }
                _ => None,
            };
            if let (Some((op, n)), [part]) = (wanted, parts.as_slice()) {
                let within = match tol.as_deref().map(|t| eval(t, args, table)) {
                    Some(Ok(Val::Num(t))) => format!(" within {}", fmt_num(t)),
                    _ => String::new(),
                };
                let req = match op {
                    CmpOp::Eq => fmt_num(n),
                    other => format!("{} {}", other.symbol(), fmt_num(n)),
                };
                return Some(format!("{part}, not {req}{within}"));
            }
            match parts.is_empty() {
                true => Some(format!("`{}` is false", show(expr, names))),
                false => Some(parts.join(" and ")),
            }
        }
        _ => Some(format!("`{}` is false", show(expr, names))),
    }
}

/// The highest parameter index an expression reads (`None`: it reads none).
pub fn last_param(e: &Expr) -> Option<u32> {
    let term = |t: &Term| match t {
        Term::Param(i) => Some(*i),
        Term::Object(_) => None,
    };
    match e {
        Expr::Number(_) => None,
        Expr::Attr(t, _) => term(t),
        Expr::Same(a, b, _) => term(a).max(term(b)),
        Expr::List(items) | Expr::Call(_, items) => items.iter().filter_map(last_param).max(),
        Expr::Index(x, _) | Expr::Neg(x) | Expr::Not(x) => last_param(x),
        Expr::Binary(_, a, b) => last_param(a).max(last_param(b)),
        Expr::Compare(_, a, b, t) => last_param(a)
            .max(last_param(b))
            .max(t.as_deref().and_then(last_param)),
    }
}

/// The attributes an expression reads of parameter `param`, and whether it compares that
/// parameter's object itself (`==`).
fn reads_of(e: &Expr, param: u32, out: &mut Vec<AttrId>) -> bool {
    match e {
        Expr::Number(_) => false,
        Expr::Attr(Term::Param(p), a) => {
            if *p == param && !out.contains(a) {
                out.push(*a);
            }
            false
        }
        Expr::Attr(Term::Object(_), _) => false,
        Expr::Same(a, b, _) => [a, b].iter().any(|t| **t == Term::Param(param)),
        Expr::List(items) | Expr::Call(_, items) => {
            // Every item, not the first that compares: all the attributes are wanted.
            let mut identity = false;
            for x in items {
                identity |= reads_of(x, param, out);
            }
            identity
        }
        Expr::Index(x, _) | Expr::Neg(x) | Expr::Not(x) => reads_of(x, param, out),
        Expr::Binary(_, a, b) => reads_of(a, param, out) | reads_of(b, param, out),
        Expr::Compare(_, a, b, t) => {
            reads_of(a, param, out)
                | reads_of(b, param, out)
                | t.as_deref().is_some_and(|t| reads_of(t, param, out))
        }
    }
}

/// A rule ready to evaluate for given head objects: its conditions ordered by the last
/// parameter they read, and for each `for` parameter the objects it ranges over, one per
/// distinct set of the attribute values the rule reads of it (objects alike in those are
/// interchangeable here, so a cell of a thousand equal tubes tries one).
pub struct RuleEval<'r> {
    /// The rule being evaluated.
    pub rule: &'r Rule,
    /// `(last parameter read, condition)`, by parameter.
    conds: Vec<(Option<u32>, &'r Expr)>,
    extras: Vec<Vec<ObjectId>>,
}

impl<'r> RuleEval<'r> {
    /// Prepare `rule` for evaluation over `objects`, whose attribute values are in `table`.
    pub fn new(rule: &'r Rule, domain: &Domain, objects: &[Object], table: &AttrTable) -> Self {
        let mut conds: Vec<(Option<u32>, &Expr)> = rule
            .conds
            .iter()
            .map(|c| (last_param(&c.expr), &c.expr))
            .collect();
        conds.sort_by_key(|(last, _)| last.map_or(-1, |l| l as i64));
        let mut extras = Vec::new();
        for (i, param) in rule.params.iter().enumerate().skip(rule.head) {
            let mut attrs = Vec::new();
            let mut identity = false;
            for c in &rule.conds {
                identity |= reads_of(&c.expr, i as u32, &mut attrs);
            }
            let mut seen: Vec<Vec<Option<[u64; 4]>>> = Vec::new();
            let mut reps = Vec::new();
            for (oi, o) in objects.iter().enumerate() {
                if !domain.is_subtype(o.ty, param.ty) {
                    continue;
                }
                let id = ObjectId(oi as u32);
                if identity {
                    reps.push(id);
                    continue;
                }
                let key: Vec<Option<[u64; 4]>> = attrs
                    .iter()
                    .map(|&a| {
                        table.get(a, id).map(|v| match v {
                            Val::Num(n) => [n.to_bits(), 0, 0, 9],
                            Val::Vec(c, n) => {
                                [c[0].to_bits(), c[1].to_bits(), c[2].to_bits(), n as u64]
                            }
                            Val::Bool(b) => [b as u64, 0, 0, 8],
                        })
                    })
                    .collect();
                if !seen.contains(&key) {
                    seen.push(key);
                    reps.push(id);
                }
            }
            extras.push(reps);
        }
        RuleEval {
            rule,
            conds,
            extras,
        }
    }

    /// Whether the rule derives its predicate for `head` (the head parameters' objects).
    pub fn holds(&self, head: &[ObjectId], table: &AttrTable) -> bool {
        let mut binding: Vec<ObjectId> = head.to_vec();
        binding.resize(self.rule.params.len(), ObjectId(u32::MAX));
        self.search(self.rule.head, &mut binding, table, 0)
    }

    /// The conditions whose last parameter is below `level` hold (checked from `from`);
    /// then some binding of the remaining `for` parameters makes the rest hold.
    fn search(
        &self,
        level: usize,
        binding: &mut Vec<ObjectId>,
        table: &AttrTable,
        from: usize,
    ) -> bool {
        let mut next = from;
        while let Some((last, cond)) = self.conds.get(next) {
            if last.is_some_and(|l| l as usize >= level) {
                break;
            }
            if !holds(cond, binding, table) {
                return false;
            }
            next += 1;
        }
        if level >= self.rule.params.len() {
            return true;
        }
        let Some(candidates) = self.extras.get(level - self.rule.head) else {
            return false;
        };
        for &o in candidates {
            binding[level] = o;
            if self.search(level + 1, binding, table, next) {
                return true;
            }
        }
        false
    }

    /// Why the rule does not derive its predicate for `head`, with the numbers: for the
    /// binding of the `for` parameters that meets the most conditions, the first it fails.
    /// `None` when it holds, or when an attribute it reads is missing (nothing is known).
    pub fn why_not(
        &self,
        head: &[ObjectId],
        table: &AttrTable,
        names: &Names<'_>,
        object_name: &dyn Fn(ObjectId) -> String,
    ) -> Option<String> {
        if self.holds(head, table) {
            return None;
        }
        let mut binding: Vec<ObjectId> = head.to_vec();
        binding.resize(self.rule.params.len(), ObjectId(u32::MAX));
        let mut best: Option<(usize, Vec<ObjectId>)> = None;
        let mut budget = 10_000usize;
        self.deepest(self.rule.head, &mut binding, table, &mut best, &mut budget);
        let (failed, binding) = best?;
        let (_, cond) = self.conds.get(failed)?;
        if eval(cond, &binding, table).is_err() {
            return None;
        }
        let term_name = |t: Term| match t {
            Term::Param(i) => binding
                .get(i as usize)
                .map_or_else(|| "?".to_string(), |&o| object_name(o)),
            Term::Object(o) => object_name(o),
        };
        let shown = Names {
            term: &term_name,
            attrs: names.attrs,
        };
        why_false(cond, &binding, table, &shown, object_name)
    }

    fn deepest(
        &self,
        level: usize,
        binding: &mut Vec<ObjectId>,
        table: &AttrTable,
        best: &mut Option<(usize, Vec<ObjectId>)>,
        budget: &mut usize,
    ) {
        *budget = budget.saturating_sub(1);
        // The first condition that fails with the parameters bound so far.
        let bound = |last: Option<u32>| last.is_none_or(|l| (l as usize) < level);
        let failed = self
            .conds
            .iter()
            .position(|(last, cond)| bound(*last) && !holds(cond, binding, table));
        if let Some(f) = failed {
            if best.as_ref().is_none_or(|(b, _)| f > *b) {
                *best = Some((f, binding.clone()));
            }
            return;
        }
        if level >= self.rule.params.len() || *budget == 0 {
            return;
        }
        let Some(candidates) = self.extras.get(level - self.rule.head) else {
            return;
        };
        for &o in candidates {
            binding[level] = o;
            self.deepest(level + 1, binding, table, best, budget);
        }
    }
}
