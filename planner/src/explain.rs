//! Turning outcomes into text for people: plan steps with `Program::fmt_action`, the reason
//! for "no plan" naming goal atoms (also as a `Diagnostic` on the goals' spans), statistics.
//! Knows nothing of terminals or JSON; the root prints what this returns.

use crate::codes;
use crate::task::{FactId, Plan, Task};
use crate::vocab::{Limit, Stats, Structure, Why};
use lang::Diagnostic;
use lang::model::{Condition, PredId, Program};

/// `pred(a, b)`, or `!pred(a, b)` for a complement fact.
pub fn describe_fact(program: &Program, task: &Task, f: FactId) -> String {
    match task.facts.get(f.idx()) {
        Some(fact) => {
            let atom = program.fmt_atom(fact.pred, &fact.args);
            if fact.negated {
                format!("!{atom}")
            } else {
                atom
            }
        }
        None => format!("fact #{}", f.0),
    }
}

/// One line per step: `step N  Action(args)`, parallel actions on following lines.
pub fn render_plan(program: &Program, task: &Task, plan: &Plan) -> String {
    let width = plan.steps.len().to_string().len();
    let mut out = String::new();
    for (i, step) in plan.steps.iter().enumerate() {
        for (j, &o) in step.iter().enumerate() {
            let op = task.op(o);
            let label = if j == 0 {
                format!("step {:>width$}", i + 1)
            } else {
                format!("     {:>width$}", "")
            };
            out.push_str(&format!(
                "{label}  {}\n",
                program.fmt_action(op.action, &op.args)
            ));
        }
    }
    out
}

fn names(program: &Program, task: &Task, goals: &[FactId]) -> String {
    goals
        .iter()
        .map(|&g| describe_fact(program, task, g))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The reason there is no plan, in one or two sentences naming the goals.
pub fn render_why(program: &Program, task: &Task, why: &Why) -> String {
    match why {
        Why::Unreachable { goals } => format!(
            "no action can ever make {} true: {}{}",
            if goals.len() == 1 {
                "this goal"
            } else {
                "these goals"
            },
            names(program, task, goals),
            // Facts that never change (the geometry's among them) that stand in the way.
            crate::numeric::explain_unreachable(program, task, goals)
                .iter()
                .map(|r| format!("; {}", r.text))
                .collect::<String>()
        ),
        Why::Mutex { pairs } => {
            let list: Vec<String> = pairs
                .iter()
                .map(|&(a, b)| {
                    format!(
                        "{} and {}",
                        describe_fact(program, task, a),
                        describe_fact(program, task, b)
                    )
                })
                .collect();
            format!(
                "these goals exclude each other in every reachable state: {}",
                list.join("; ")
            )
        }
        Why::Memo { goals, level } => format!(
            "these goals cannot all hold together: {} (the planning graph levelled off at level {level} and the failing goal sets stopped changing)",
            names(program, task, goals)
        ),
        Why::Exhausted { goals, states } => format!(
            "every reachable state was explored ({states} searched) and none satisfies all goals: {}",
            names(program, task, goals)
        ),
    }
}

fn goals_of(why: &Why) -> Vec<FactId> {
    match why {
        Why::Unreachable { goals } | Why::Memo { goals, .. } | Why::Exhausted { goals, .. } => {
            goals.clone()
        }
        Why::Mutex { pairs } => {
            let mut v: Vec<FactId> = pairs.iter().flat_map(|&(a, b)| [a, b]).collect();
            v.sort_unstable();
            v.dedup();
            v
        }
    }
}

/// "No plan" as a diagnostic on the goals' spans (codes E0601–E0604, docs/diagnostics.md).
pub fn outcome_diagnostic(program: &Program, task: &Task, why: &Why) -> Diagnostic {
    let code = match why {
        Why::Unreachable { .. } => codes::E0601,
        Why::Mutex { .. } => codes::E0602,
        Why::Memo { .. } => codes::E0603,
        Why::Exhausted { .. } => codes::E0604,
    };
    let goals = goals_of(why);
    let span_of = |g: FactId| {
        task.goal
            .iter()
            .position(|&x| x == g)
            .and_then(|i| task.goal_source(i))
            .and_then(|gi| program.problem.goal.get(gi))
            .map(|lit| lit.atom.span)
    };
    let primary = goals
        .first()
        .and_then(|&g| span_of(g))
        .unwrap_or(program.problem.span);
    let first_label = match why {
        Why::Unreachable { .. } => "no action adds this",
        Why::Mutex { .. } | Why::Memo { .. } | Why::Exhausted { .. } => "this goal",
    };
    let mut d = Diagnostic::new(
        code,
        format!("no plan: {}", render_why(program, task, why)),
        primary,
    )
    .with_label(first_label);
    for &g in goals.iter().skip(1) {
        if let Some(span) = span_of(g) {
            let label = match why {
                Why::Unreachable { .. } => "no action adds this either",
                Why::Mutex { .. } | Why::Memo { .. } | Why::Exhausted { .. } => {
                    "cannot hold together with the first"
                }
            };
            d = d.with_secondary(span, label);
        }
    }
    if let Why::Unreachable { goals } = why {
        for (span, label) in crate::numeric::explain_unreachable(program, task, goals)
            .into_iter()
            .flat_map(|r| r.at)
        {
            d = d.with_secondary(span, label);
        }
    }
    let hint = match why {
        Why::Unreachable { goals } => unreachable_hint(program, task, goals),
        Why::Mutex { .. } | Why::Memo { .. } => {
            "drop one of these goals, or add the objects or relations that would let them coexist"
                .to_string()
        }
        Why::Exhausted { .. } => "drop a goal or add what the actions need".to_string(),
    };
    d.with_hint(hint)
}

/// How many static predicates the hint for unreachable goals names.
const HINT_PREDS: usize = 3;

/// The hint for unreachable goals: check the initial facts of the static predicates on the
/// way to them (`static_preds`, the first `HINT_PREDS`), and the goal's spelling.
fn unreachable_hint(program: &Program, task: &Task, goals: &[FactId]) -> String {
    let preds = static_preds(program, task, goals);
    let names: Vec<&str> = preds
        .iter()
        .take(HINT_PREDS)
        .filter_map(|p| program.domain.preds.get(p.idx()))
        .map(|p| p.name.as_str())
        .collect();
    if names.is_empty() {
        return "check the init facts the actions need and the goal's spelling".to_string();
    }
    let such_as = if preds.len() > names.len() {
        "such as "
    } else {
        ""
    };
    format!(
        "check the init facts the actions need and no action adds ({such_as}{}) and the goal's spelling",
        names.join(", ")
    )
}

/// The static predicates (no action adds or deletes them: only the initial facts and `derive`
/// rules make them true) between the actions and the unreachable `goals`, in declaration order:
/// the goals' own, and those in a precondition of an action that could lead to a goal (one that
/// changes a goal's predicate, or a precondition's of such an action, and so on back).
fn static_preds(program: &Program, task: &Task, goals: &[FactId]) -> Vec<PredId> {
    let dom = &program.domain;
    let changes = dom.changing_preds();
    let mut needed = vec![false; dom.preds.len()];
    for &g in goals {
        if let Some(f) = task.facts.get(g.idx())
            && let Some(n) = needed.get_mut(f.pred.idx())
        {
            *n = true;
        }
    }
    let mut leads = vec![false; dom.actions.len()];
    loop {
        let mut grew = false;
        for (a, lead) in dom.actions.iter().zip(leads.iter_mut()) {
            let changes_needed = a
                .eff
                .iter()
                .any(|e| needed.get(e.atom.pred.idx()).copied().unwrap_or(false));
            if *lead || !changes_needed {
                continue;
            }
            *lead = true;
            grew = true;
            for c in &a.pre {
                if let Condition::Lit(l) = c
                    && let Some(n) = needed.get_mut(l.atom.pred.idx())
                {
                    *n = true;
                }
            }
        }
        if !grew {
            break;
        }
    }
    needed
        .iter()
        .zip(&changes)
        .enumerate()
        .filter(|&(_, (&n, &c))| n && !c)
        .map(|(p, _)| PredId(p as u32))
        .collect()
}

/// The statistics as `key value` lines.
pub fn render_stats(stats: &Stats) -> String {
    let mut out = String::new();
    out.push_str(&format!(
        "grounded       {} operators, {} facts\n",
        stats.ops, stats.facts
    ));
    if stats.levels > 0 {
        let off = stats
            .level_off
            .map_or("not yet".to_string(), |l| format!("at level {l}"));
        out.push_str(&format!(
            "graph          {} levels (levelled off {off}), {} mutex pairs, {:.1} MiB\n",
            stats.levels,
            stats.mutex_pairs,
            mib(stats.graph_bytes)
        ));
    }
    let b = &stats.bounds;
    out.push_str(&format!(
        "bounds         lower {} ({}), upper {}{}\n",
        b.lower,
        b.source.name(),
        b.upper.map_or("none".to_string(), |u| u.to_string()),
        if b.met() { ": optimal" } else { "" }
    ));
    out.push_str(&format!(
        "search         {} nodes, {} memo hits, {} memo entries\n",
        stats.nodes, stats.memo_hits, stats.memo_size
    ));
    if stats.peak_bytes > 0 {
        out.push_str(&format!(
            "memory         {:.1} MiB at most in the budgeted structures\n",
            mib(stats.peak_bytes)
        ));
    }
    for (engine, note) in &stats.attempts {
        out.push_str(&format!("engine {:<8} {note}\n", engine.name()));
    }
    let phases: Vec<String> = stats
        .phases
        .iter()
        .map(|(n, d)| format!("{n} {:.1} ms", d.as_secs_f64() * 1000.0))
        .collect();
    out.push_str(&format!("time           {}\n", phases.join(", ")));
    out
}

fn mib(bytes: usize) -> f64 {
    bytes as f64 / (1 << 20) as f64
}

/// A size for people: MiB below 10 GiB, GiB above.
pub fn human_bytes(bytes: usize) -> String {
    let mib = bytes as f64 / (1u64 << 20) as f64;
    if mib < 10.0 * 1024.0 {
        format!("{mib:.1} MiB")
    } else {
        format!("{:.1} GiB", mib / 1024.0)
    }
}

/// Which limit stopped the search and how far it got, in one sentence (the root adds how to
/// raise the limit).
pub fn limit_progress(limit: &Limit, stats: &Stats) -> String {
    let what = match limit {
        Limit::Time { timeout } => format!("time limit of {:.3} s reached", timeout.as_secs_f64()),
        Limit::Steps { max } => format!("no plan within {max} steps"),
        Limit::Memory {
            budget,
            needed,
            what,
        } => {
            let (at, of) = if let Structure::PlanningGraph { level } = what {
                (format!(" at level {level}"), " of mutex matrices")
            } else {
                (String::new(), "")
            };
            format!(
                "{}{at} would take {}{of} in all; the memory budget is {}",
                what.name(),
                human_bytes(*needed),
                human_bytes(*budget)
            )
        }
        Limit::Cancelled => "cancelled".to_string(),
        Limit::Work { nodes } => format!("work budget of {nodes} search nodes spent"),
        Limit::EngineFault => {
            "internal error: the engine's plan failed validation and was withheld".to_string()
        }
    };
    let mut got = Vec::new();
    if stats.ops > 0 {
        got.push(format!("{} operators grounded", stats.ops));
    }
    if stats.levels > 0 {
        got.push(format!("{} graph levels", stats.levels));
    }
    if stats.nodes > 0 {
        got.push(format!("{} search nodes", stats.nodes));
    }
    if stats.bounds.lower > 0 {
        got.push(format!(
            "no plan has fewer than {} steps ({})",
            stats.bounds.lower,
            stats.bounds.source.name()
        ));
    }
    if got.is_empty() {
        what
    } else {
        format!("{what}; so far: {}", got.join(", "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn compile(text: &str) -> Program {
        let mut db = lang::SourceDb::new();
        let file = db.add("t.asm", text);
        let compiled = lang::compile(&mut db, file, &[]);
        match compiled.program {
            Some(p) => p,
            None => panic!(
                "does not compile: {}",
                lang::render_text(&db, &compiled.diagnostics, false)
            ),
        }
    }

    /// The hint of the "no plan" diagnostic for `text`, which must have unreachable goals.
    fn unreachable_hint_of(text: &str) -> String {
        let program = compile(text);
        let task = crate::ground(&program).unwrap_or_else(|e| panic!("{e}"));
        match crate::solve(&task, &crate::Options::default()) {
            crate::Outcome::Unsolvable {
                why: why @ Why::Unreachable { .. },
                ..
            } => outcome_diagnostic(&program, &task, &why)
                .hint
                .unwrap_or_default(),
            other @ (crate::Outcome::Solved { .. }
            | crate::Outcome::Unsolvable { .. }
            | crate::Outcome::LimitReached { .. }) => {
                panic!("expected unreachable goals, got {other:?}")
            }
        }
    }

    /// A kitchen, no welding: serving needs a recipe the cook knows and a pan, neither of which
    /// any action gives; `washed` changes, so it is not named.
    const KITCHEN: &str = "domain kitchen {
        type cook, dish;
        pred washed(dish);
        pred knows(cook, dish);
        pred has_pan(cook);
        pred served(dish);
        action Wash(c: cook, d: dish) { pre has_pan(c); eff washed(d); }
        action Serve(c: cook, d: dish) { pre washed(d), knows(c, d), has_pan(c); eff served(d); }
    }
    problem dinner: kitchen {
        objects { ann: cook; soup: dish; }
        init { has_pan(ann); }
        goal { served(soup); }
    }";

    #[test]
    fn the_unreachable_hint_names_the_tasks_own_static_predicates() {
        assert_eq!(
            unreachable_hint_of(KITCHEN),
            "check the init facts the actions need and no action adds (knows, has_pan) and the goal's spelling"
        );
    }

    #[test]
    fn the_unreachable_hint_names_three_static_predicates_at_most() {
        let text = KITCHEN
            .replace(
                "pred served(dish);",
                "pred served(dish);\n pred hungry(cook);\n pred open(cook);",
            )
            .replace(
                "has_pan(c); eff served",
                "has_pan(c), hungry(c), open(c); eff served",
            );
        assert_eq!(
            unreachable_hint_of(&text),
            "check the init facts the actions need and no action adds (such as knows, has_pan, hungry) and the goal's spelling"
        );
    }

    #[test]
    fn the_unreachable_hint_is_generic_without_static_predicates() {
        // Cooking needs a raw dish; nothing makes one, but `raw` changes (cooking uses it up).
        let text = "domain kitchen {
            type dish;
            pred raw(dish);
            pred cooked(dish);
            action Cook(d: dish) { pre raw(d); eff !raw(d), cooked(d); }
        }
        problem dinner: kitchen {
            objects { soup: dish; }
            goal { cooked(soup); }
        }";
        assert_eq!(
            unreachable_hint_of(text),
            "check the init facts the actions need and the goal's spelling"
        );
    }
}
