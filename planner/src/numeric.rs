//! Numbers at grounding: the facts `derive` rules make true (added to the initial state, so
//! they fold away with the other statics) and the numeric conditions of actions (a grounded
//! operator exists only where they hold). Attributes never change, so the search never sees
//! either. Evaluation itself is `lang::eval`; this file only enumerates and filters.

use std::borrow::Cow;

use lang::eval::{AttrTable, RuleEval, holds};
use lang::model::{Action, GroundAtom, ObjectId, Program};

use crate::fxhash::FxHashSet as HashSet;

/// The program with every derived fact added to `init` (facts already there are not repeated);
/// borrowed unchanged when it has no rules.
pub fn with_derived(program: &Program) -> Cow<'_, Program> {
    if program.domain.rules.is_empty() {
        return Cow::Borrowed(program);
    }
    let table = AttrTable::new(program);
    let objects = &program.problem.objects;
    let mut have: HashSet<(u32, Vec<ObjectId>)> = program
        .problem
        .init
        .iter()
        .map(|a| (a.pred.0, a.args.clone()))
        .collect();
    let mut added: Vec<GroundAtom> = Vec::new();
    for rule in &program.domain.rules {
        let eval = RuleEval::new(rule, &program.domain, objects, &table);
        let domains: Vec<Vec<ObjectId>> = rule.params[..rule.head.min(rule.params.len())]
            .iter()
            .map(|p| program.objects_of(p.ty))
            .collect();
        if domains.iter().any(Vec::is_empty) {
            continue;
        }
        // Every head tuple, odometer order (deterministic).
        let mut at = vec![0usize; domains.len()];
        let mut head: Vec<ObjectId> = domains.iter().map(|d| d[0]).collect();
        'tuples: loop {
            if eval.holds(&head, &table) && have.insert((rule.pred.0, head.clone())) {
                added.push(GroundAtom {
                    pred: rule.pred,
                    args: head.clone(),
                    span: rule.span,
                });
            }
            let mut k = domains.len();
            while k > 0 {
                k -= 1;
                at[k] += 1;
                if at[k] < domains[k].len() {
                    head[k] = domains[k][at[k]];
                    continue 'tuples;
                }
                at[k] = 0;
                head[k] = domains[k][0];
            }
            break;
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    fn compile(text: &str) -> Program {
        let mut db = lang::SourceDb::new();
        let file = db.add("t.asm", text);
        let compiled = lang::compile(&mut db, file, &[]);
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
}
