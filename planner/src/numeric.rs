//! Numbers at grounding: the facts `derive` rules make true (added to the initial state, so
//! they fold away with the other statics) and the numeric conditions of actions (a grounded
//! operator exists only where they hold). Attributes never change, so the search never sees
//! either. Evaluation itself is `lang::eval`; this file only enumerates and filters.

use std::borrow::Cow;

use lang::eval::{AttrTable, RuleEval, holds};
use lang::model::{Action, ObjectId, Program};

use crate::fxhash::FxHashSet as HashSet;

/// The program with the derived facts added to `init`, for every derived predicate of which
/// `init` lists no fact; borrowed unchanged when it has no rules.
pub fn with_derived(program: &Program) -> Cow<'_, Program> {
    if program.domain.rules.is_empty() {
        return Cow::Borrowed(program);
    }
    // One enumeration for the planner and for PDDL export, so both see the same task.
    let added = lang::pddl::derived_facts(program);
    if added.is_empty() {
        return Cow::Borrowed(program);
    }
    let mut out = program.clone();
    out.problem.init.extend(added);
    Cow::Owned(out)
}

/// The numeric conditions of actions, ready to test a binding.
pub struct NumCheck {
    table: AttrTable,
}

impl NumCheck {
    /// The checker for `program`'s actions, over its objects' attributes.
    pub fn new(program: &Program) -> NumCheck {
        NumCheck {
            table: AttrTable::new(program),
        }
    }

    /// Whether every numeric condition of `action` holds with its parameters bound to `args`.
    pub fn holds(&self, action: &Action, args: &[ObjectId]) -> bool {
        action
            .num_pre
            .iter()
            .all(|c| holds(&c.expr, args, &self.table))
    }
}

/// One located reason a goal is out of reach because of the cell's geometry (or another fact
/// that never changes): the sentence, and the objects it is about with a label each.
#[derive(Clone, Debug, PartialEq)]
pub struct StaticReason {
    /// The reason in one sentence (`render_why` appends it to the "no plan" line).
    pub text: String,
    /// Spans of the objects' declarations it is about, each with its label.
    pub at: Vec<(lang::Span, String)>,
}

/// How many bindings of an action's parameters one explanation may try.
const EXPLAIN_BUDGET: usize = 200_000;

/// Why each of `goals` (facts no action can ever reach) is out of reach, when it is a fact that
/// never changes: for the action that could add it with the fewest such facts false (following
/// at most three unreachable preconditions back), which facts are false, with the numbers when
/// a `derive` rule decides them ("`distance(arm.base, f2.at)` is 950 and `arm.reach` is 900").
/// Goals whose obstacle is not static get no reason; only the first three goals are explained.
pub fn explain_unreachable(
    program: &Program,
    task: &crate::task::Task,
    goals: &[crate::task::FactId],
) -> Vec<StaticReason> {
    let ex = Explainer::new(program, task);
    let mut out = Vec::new();
    // The first few goals: a reason each is what a person reads, and the search is bounded.
    for &g in goals.iter().take(3) {
        let Some(fact) = task.facts.get(g.idx()) else {
            continue;
        };
        if fact.negated {
            continue;
        }
        let mut chain = Vec::new();
        if let Some(r) = ex.explain(fact.pred, &fact.args, 0, &mut chain) {
            out.push(r);
        }
    }
    out
}

struct Explainer<'p> {
    program: &'p Program,
    /// Facts true in the initial state, derived ones included.
    init: HashSet<(u32, Vec<ObjectId>)>,
    /// Predicates some action adds or deletes.
    changing: Vec<bool>,
    facts: crate::fxhash::FxHashMap<(u32, Vec<ObjectId>), crate::task::FactId>,
    reach: crate::bits::BitSet,
    table: AttrTable,
}

/// A binding of an action's parameters and what it lacks.
struct Candidate {
    action: usize,
    args: Vec<ObjectId>,
    /// Static preconditions false: (atom text, its objects, why in numbers).
    failed: Vec<(String, Vec<ObjectId>, Option<String>)>,
    /// Changing preconditions no action can reach.
    unreachable: Vec<(lang::model::PredId, Vec<ObjectId>)>,
    repeats: usize,
}

impl<'p> Explainer<'p> {
    fn new(program: &'p Program, task: &crate::task::Task) -> Explainer<'p> {
        let derived = with_derived(program);
        let init = derived
            .problem
            .init
            .iter()
            .map(|a| (a.pred.0, a.args.clone()))
            .collect();
        let changing = program.domain.changing_preds();
        let facts = task
            .facts
            .iter()
            .enumerate()
            .filter(|(_, f)| !f.negated)
            .map(|(i, f)| ((f.pred.0, f.args.clone()), crate::task::FactId(i as u32)))
            .collect();
        Explainer {
            program,
            init,
            changing,
            facts,
            reach: crate::graph::relaxed_reachable(task),
            table: AttrTable::new(program),
        }
    }

    fn reachable(&self, pred: u32, args: &[ObjectId]) -> bool {
        let key = (pred, args.to_vec());
        self.init.contains(&key)
            || self
                .facts
                .get(&key)
                .is_some_and(|f| self.reach.contains(f.idx()))
    }

    fn name(&self, o: ObjectId) -> String {
        self.program
            .problem
            .objects
            .get(o.idx())
            .map_or_else(|| "?".to_string(), |x| x.name.clone())
    }

    /// Why the rules do not derive `pred(args)`, with the numbers.
    fn why_not_derived(&self, pred: lang::model::PredId, args: &[ObjectId]) -> Option<String> {
        let objects = &self.program.problem.objects;
        let object_name = |o: ObjectId| self.name(o);
        let term_name = |_: lang::model::Term| String::new();
        let names = lang::eval::Names {
            term: &term_name,
            attrs: &self.program.domain.attrs,
        };
        let reasons: Vec<String> = self
            .program
            .domain
            .rules
            .iter()
            .filter(|r| r.pred == pred)
            .filter_map(|r| {
                RuleEval::new(r, &self.program.domain, objects, &self.table).why_not(
                    args,
                    &self.table,
                    &names,
                    &object_name,
                )
            })
            .collect();
        (!reasons.is_empty()).then(|| reasons.join("; "))
    }

    /// The reason for `pred(args)`, following unreachable preconditions back (`chain` holds the
    /// atoms on the way, so a cycle stops).
    fn explain(
        &self,
        pred: lang::model::PredId,
        args: &[ObjectId],
        depth: usize,
        chain: &mut Vec<(u32, Vec<ObjectId>)>,
    ) -> Option<StaticReason> {
        if depth > 3 || chain.contains(&(pred.0, args.to_vec())) {
            return None;
        }
        chain.push((pred.0, args.to_vec()));
        let atom = self.program.fmt_atom(pred, args);
        let mut best: Option<Candidate> = None;
        for (ai, action) in self.program.domain.actions.iter().enumerate() {
            for eff in action
                .eff
                .iter()
                .filter(|l| l.positive && l.atom.pred == pred)
            {
                self.candidates(ai, eff, args, &mut best);
            }
        }
        let best = best?;
        let action = self
            .program
            .fmt_action(lang::model::ActionId(best.action as u32), &best.args);
        if best.failed.is_empty() {
            // Every static fact holds: the obstacle is a precondition nothing reaches.
            for (p, a) in &best.unreachable {
                if let Some(mut r) = self.explain(*p, a, depth + 1, chain) {
                    r.text = format!("{atom} needs {action}, which needs {}", r.text);
                    return Some(r);
                }
            }
            return None;
        }
        let mut parts = Vec::new();
        let mut at = Vec::new();
        for (fact, objs, why) in &best.failed {
            let part = match why {
                Some(why) => format!("`{fact}` is false: {why}"),
                None => format!("`{fact}` is not in init and no action adds it"),
            };
            // Labelled at the declaration of the fact's last object (the fastener, the place).
            if let Some(&o) = objs.last() {
                let span = self.program.problem.object(o).span;
                if !at.iter().any(|(s, _)| *s == span) {
                    at.push((span, part.clone()));
                }
            }
            parts.push(part);
        }
        Some(StaticReason {
            text: format!(
                "{atom} needs {action} at best, and there {}",
                parts.join(", and ")
            ),
            at,
        })
    }

    /// Every binding of `action` whose effect `eff` is `pred(args)`, ranked into `best`: fewest
    /// objects used twice (such bindings are rarely meant), then fewest static facts false, then
    /// fewest unreachable preconditions.
    fn candidates(
        &self,
        ai: usize,
        eff: &lang::model::Literal,
        args: &[ObjectId],
        best: &mut Option<Candidate>,
    ) {
        let action = &self.program.domain.actions[ai];
        let n = action.params.len();
        let mut fixed: Vec<Option<ObjectId>> = vec![None; n];
        for (t, &o) in eff.atom.args.iter().zip(args) {
            match *t {
                lang::model::Term::Param(p) => {
                    let slot = &mut fixed[p as usize];
                    if slot.is_some_and(|x| x != o) {
                        return;
                    }
                    *slot = Some(o);
                }
                lang::model::Term::Object(c) if c != o => return,
                lang::model::Term::Object(_) => {}
            }
        }
        let domains: Vec<Vec<ObjectId>> = (0..n)
            .map(|i| match fixed[i] {
                Some(o)
                    if self
                        .program
                        .domain
                        .is_subtype(self.program.problem.object(o).ty, action.params[i].ty) =>
                {
                    vec![o]
                }
                Some(_) => Vec::new(),
                None => self.program.objects_of(action.params[i].ty),
            })
            .collect();
        if domains.iter().any(Vec::is_empty) {
            return;
        }
        let mut at = vec![0usize; n];
        let mut budget = EXPLAIN_BUDGET;
        loop {
            let binding: Vec<ObjectId> = (0..n).map(|i| domains[i][at[i]]).collect();
            if let Some(c) = self.judge(ai, binding) {
                let key = |c: &Candidate| (c.repeats, c.failed.len(), c.unreachable.len());
                if best.as_ref().is_none_or(|b| key(&c) < key(b)) {
                    *best = Some(c);
                }
            }
            budget -= 1;
            if budget == 0 {
                return;
            }
            let mut k = n;
            loop {
                if k == 0 {
                    return;
                }
                k -= 1;
                at[k] += 1;
                if at[k] < domains[k].len() {
                    break;
                }
                at[k] = 0;
            }
        }
    }

    fn judge(&self, ai: usize, args: Vec<ObjectId>) -> Option<Candidate> {
        use lang::model::{Condition, Term};
        let action = &self.program.domain.actions[ai];
        let bind = |t: &Term| match *t {
            Term::Param(p) => args[p as usize],
            Term::Object(o) => o,
        };
        let mut failed = Vec::new();
        let mut unreachable = Vec::new();
        for c in &action.pre {
            match c {
                Condition::Eq { a, b, equal, .. } => {
                    if (bind(a) == bind(b)) != *equal {
                        return None;
                    }
                }
                Condition::Lit(l) => {
                    let objs: Vec<ObjectId> = l.atom.args.iter().map(bind).collect();
                    let p = l.atom.pred;
                    if self.changing.get(p.idx()).copied().unwrap_or(false) {
                        if l.positive && !self.reachable(p.0, &objs) {
                            unreachable.push((p, objs));
                        }
                        continue;
                    }
                    let truth = self.init.contains(&(p.0, objs.clone()));
                    if truth != l.positive {
                        let text = self.program.fmt_atom(p, &objs);
                        let why = (l.positive && self.program.domain.derived(p))
                            .then(|| self.why_not_derived(p, &objs))
                            .flatten();
                        let text = if l.positive { text } else { format!("!{text}") };
                        failed.push((text, objs, why));
                    }
                }
            }
        }
        for c in &action.num_pre {
            if let Some((shown, why)) = self.why_num(&c.expr, &args) {
                failed.push((shown, args.clone(), Some(why)));
            }
        }
        let mut seen = args.clone();
        seen.sort_unstable();
        seen.dedup();
        Some(Candidate {
            action: ai,
            repeats: args.len() - seen.len(),
            args,
            failed,
            unreachable,
        })
    }

    /// A numeric condition as written (objects for parameters) and why it is false.
    fn why_num(&self, expr: &lang::model::Expr, args: &[ObjectId]) -> Option<(String, String)> {
        let object_name = |o: ObjectId| self.name(o);
        let term_name = |t: lang::model::Term| match t {
            lang::model::Term::Param(i) => args
                .get(i as usize)
                .map_or_else(|| "?".to_string(), |&o| self.name(o)),
            lang::model::Term::Object(o) => self.name(o),
        };
        let names = lang::eval::Names {
            term: &term_name,
            attrs: &self.program.domain.attrs,
        };
        let why = lang::eval::why_false(expr, args, &self.table, &names, &object_name)?;
        Some((lang::eval::show(expr, &names), why))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn compile(text: &str) -> Program {
        let mut db = lang::SourceDb::new();
        let file = db.add("t.asm", text);
        let preludes = [lang::Prelude {
            path: "std::welding",
            text: include_str!("../../stdlib/src/prelude/welding.asm"),
            attrs: &[],
        }];
        let compiled = lang::compile(&mut db, file, &preludes);
        assert!(
            compiled.program.is_some(),
            "{}",
            lang::render_text(&db, &compiled.diagnostics, false)
        );
        compiled.program.unwrap_or_else(|| unreachable!())
    }

    const CELL: &str = "domain d {
        type robot, spot;
        pred near(robot, spot);
        pred done(spot);
        derive near(r: robot, s: spot) when distance(r.base, s.at) <= r.reach;
        action Visit(r: robot, s: spot) { pre near(r, s), s.at.x >= 0; eff done(s); }
    }
    problem p: d {
        objects {
            arm: robot { base: [0, 0], reach: 100 };
            a: spot { at: [60, 80] };
            b: spot { at: [-10, 0] };
            c: spot { at: [101, 0] };
        }
        goal { done(a); }
    }";

    #[test]
    fn derived_facts_are_exactly_the_ones_within_reach() {
        let program = compile(CELL);
        let derived = with_derived(&program);
        let facts: Vec<String> = derived
            .problem
            .init
            .iter()
            .map(|a| program.fmt_atom(a.pred, &a.args))
            .collect();
        assert_eq!(facts, ["near(arm, a)", "near(arm, b)"]);
    }

    #[test]
    fn a_predicate_listed_in_init_is_not_derived() {
        let text = CELL.replace(
            "goal { done(a); }",
            "init { near(arm, c); } goal { done(a); }",
        );
        let program = compile(&text);
        let derived = with_derived(&program);
        let facts: Vec<String> = derived
            .problem
            .init
            .iter()
            .map(|a| program.fmt_atom(a.pred, &a.args))
            .collect();
        assert_eq!(
            facts,
            ["near(arm, c)"],
            "the listed fact, as written, and nothing derived"
        );
    }

    #[test]
    fn numeric_conditions_filter_groundings() {
        let program = compile(CELL);
        let task = crate::ground(&program).unwrap_or_else(|e| panic!("{e}"));
        let ops: Vec<String> = task
            .ops
            .iter()
            .map(|o| program.fmt_action(o.action, &o.args))
            .collect();
        // b is near but at x < 0; c is out of reach.
        assert_eq!(ops, ["Visit(arm, a)"]);
    }

    /// The corner example without its facts; `f2` and `tube2` as given.
    fn corner(f2: &str, tube2: &str) -> String {
        format!(
            "use std::welding;
            problem corner: welding {{
                objects {{
                    arm: robot {{ base: [0, -450], reach: 900 }};
                    tray: container {{ at: [-400, 250] }};
                    f1: fastener {{ at: [0, 0], angle: 0 }};
                    f2: fastener {{ {f2} }};
                    tube1: tube {{ length: 300, diameter: 25 }};
                    tube2: tube {{ {tube2} }};
                }}
                init {{ in(tube1, tray), in(tube2, tray); empty(f1), empty(f2); }}
                goal {{ corner90(tube1, tube2); }}
            }}"
        )
    }

    fn no_plan_reason(text: &str) -> (String, lang::Diagnostic) {
        let program = compile(text);
        let task = crate::ground(&program).unwrap_or_else(|e| panic!("{e}"));
        match crate::solve(&task, &crate::Options::default()) {
            crate::Outcome::Unsolvable { why, .. } => (
                crate::render_why(&program, &task, &why),
                crate::outcome_diagnostic(&program, &task, &why),
            ),
            other @ (crate::Outcome::Solved { .. } | crate::Outcome::LimitReached { .. }) => {
                panic!("expected no plan, got {other:?}")
            }
        }
    }

    #[test]
    fn a_fastener_out_of_reach_is_named_with_its_distance() {
        let ok = corner("at: [162.5, 137.5], angle: 90", "length: 300, diameter: 25");
        assert!(matches!(
            crate::solve(
                &crate::ground(&compile(&ok)).unwrap_or_else(|e| panic!("{e}")),
                &crate::Options::default()
            ),
            crate::Outcome::Solved { .. }
        ));
        // Moved 1000 mm up: 1537.5 mm from the base, reach 900 — and no corner with f1 either.
        let far = corner(
            "at: [162.5, 1137.5], angle: 90",
            "length: 300, diameter: 25",
        );
        let (why, _) = no_plan_reason(&far);
        assert!(why.contains("corner90(tube1, tube2)"), "{why}");
        // The nearest binding: f1 and f2 in the goal's order; f2's reach and its corner fail.
        assert!(
            why.contains("WeldCorner90(arm, tube1, tube2, f1, f2)"),
            "{why}"
        );
        assert!(why.contains("`reach(arm, f2)` is false"), "{why}");
        assert!(why.contains("is 1595.8"), "the distance in mm: {why}");
        assert!(why.contains("`arm.reach` is 900"), "{why}");
    }

    #[test]
    fn reach_alone_is_reported_when_the_joint_would_form() {
        // The corner moved as a whole 300 mm up: the joint is there, f2 is just out of reach.
        let text = corner("at: [162.5, 437.5], angle: 90", "length: 300, diameter: 25").replace(
            "f1: fastener { at: [0, 0], angle: 0 }",
            "f1: fastener { at: [0, 300], angle: 0 }",
        );
        let (why, diag) = no_plan_reason(&text);
        assert!(why.contains("`reach(arm, f2)` is false"), "{why}");
        assert!(
            !why.contains("corner90_at(f1, f2)"),
            "the joint itself holds: {why}"
        );
        assert!(
            why.contains("`distance(arm.base, f2.at)` is 902.25"),
            "{why}"
        );
        assert!(
            diag.secondary
                .iter()
                .any(|l| l.message.contains("`reach(arm, f2)` is false")),
            "the fastener's declaration is labelled: {diag:?}"
        );
    }

    #[test]
    fn fixtures_that_cannot_form_the_joint_give_the_numbers() {
        // Both tubes 400 long: no tube of the cell fits the fixtures' corner.
        let text = corner("at: [162.5, 137.5], angle: 90", "length: 400, diameter: 25")
            .replace("tube1: tube { length: 300", "tube1: tube { length: 400");
        let (why, _) = no_plan_reason(&text);
        assert!(why.contains("`corner90_at(f1, f2)` is false"), "{why}");
        assert!(
            why.contains("is -37.5 and `tube1.diameter / 2` is 12.5"),
            "the numbers: {why}"
        );
        assert!(!why.contains("reach(arm"), "reach is fine: {why}");
    }

    #[test]
    fn an_unreachable_tray_is_followed_back_through_the_pick() {
        let text = corner("at: [162.5, 137.5], angle: 90", "length: 300, diameter: 25").replace(
            "tray: container { at: [-400, 250] }",
            "tray: container { at: [-1400, 250] }",
        );
        let (why, _) = no_plan_reason(&text);
        assert!(
            why.contains("needs PickAndPlace(arm, tray, f1, tube1)"),
            "{why}"
        );
        assert!(why.contains("`reach(arm, tray)` is false"), "{why}");
    }
}
