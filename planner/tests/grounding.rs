//! Grounding on small `.asm` programs: statics folded, `!=` and `==` resolved, PDDL's rule
//! that two parameters may bind the same object, negative preconditions compiled to
//! complement facts, and relevance pruning.

#![allow(clippy::wildcard_enum_match_arm)]

mod support;

use support::compile;

const DOMAIN: &str = "domain d { type t; pred p(t); pred q(t, t); pred link(t, t); pred done(t);
    action Pair(a: t, b: t) { pre p(a), p(b); eff q(a, b); }
    action Distinct(a: t, b: t) { pre p(a), p(b), a != b; eff q(a, b); }
    action Same(a: t, b: t) { pre p(a), a == b; eff q(a, b); }
    action Linked(a: t, b: t) { pre link(a, b); eff done(a); }
    action Fresh(a: t) { pre !done(a); eff done(a); }
}";

fn ops_of(goal: &str, init: &str) -> Vec<String> {
    let src = format!(
        "{DOMAIN}\nproblem x: d {{ objects {{ m, n: t; }} init {{ {init}; }} goal {{ {goal}; }} }}"
    );
    let program = compile(&src);
    let task = planner::ground(&program).unwrap();
    let mut v: Vec<String> = task
        .ops
        .iter()
        .map(|o| program.fmt_action(o.action, &o.args))
        .collect();
    v.sort();
    v
}

#[test]
fn two_parameters_may_bind_one_object_unless_not_equal() {
    let ops = ops_of("q(m, m), q(m, n)", "p(m), p(n)");
    assert_eq!(
        ops,
        vec!["Distinct(m, n)", "Pair(m, m)", "Pair(m, n)", "Same(m, m)"],
        "Distinct never binds m twice; Same only does"
    );
}

#[test]
fn statics_are_joined_not_enumerated() {
    // `link` is static: only its one tuple instantiates Linked.
    let ops = ops_of("done(m)", "p(m), link(m, n)");
    assert_eq!(ops, vec!["Fresh(m)", "Linked(m, n)"]);
}

#[test]
fn negative_preconditions_become_complement_facts() {
    let src = format!(
        "{DOMAIN}\nproblem x: d {{ objects {{ m: t; }} init {{ p(m); }} goal {{ done(m); }} }}"
    );
    let program = compile(&src);
    let task = planner::ground(&program).unwrap();
    let fresh = task
        .ops
        .iter()
        .find(|o| program.domain.action(o.action).name == "Fresh")
        .unwrap();
    let pre = task.fact(fresh.pre[0]);
    assert!(pre.negated, "Fresh needs !done(m)");
    assert!(
        task.init.contains(&fresh.pre[0]),
        "!done(m) holds initially"
    );
    assert!(
        fresh.del.contains(&fresh.pre[0]),
        "adding done(m) deletes !done(m)"
    );
    let out = planner::solve(&task, &planner::Options::default());
    assert_eq!(out.plan().map(|p| p.n_actions()), Some(1));
}

#[test]
fn irrelevant_actions_are_pruned() {
    // Nothing asks for q: Pair, Distinct and Same are not grounded at all.
    let ops = ops_of("done(n)", "p(m), p(n)");
    assert_eq!(ops, vec!["Fresh(n)"]);
}

#[test]
fn a_static_goal_that_is_false_is_unreachable_and_named() {
    let src = format!(
        "{DOMAIN}\nproblem x: d {{ objects {{ m, n: t; }} init {{ p(m); }} goal {{ link(m, n); }} }}"
    );
    let program = compile(&src);
    let task = planner::ground(&program).unwrap();
    let out = planner::solve(&task, &planner::Options::default());
    match &out {
        planner::Outcome::Unsolvable { why, .. } => {
            assert_eq!(
                planner::render_why(&program, &task, why),
                "no action can ever make this goal true: link(m, n)"
            );
            let d = planner::outcome_diagnostic(&program, &task, why);
            assert_eq!(d.code, "E0601");
            let goal_span = program.problem.goal[0].atom.span;
            assert_eq!(d.primary.span, goal_span, "points at the goal as written");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_welding_frame_grounds_to_few_operators() {
    let program = support::example("frame");
    let task = planner::ground(&program).unwrap();
    // 4 tubes × 4 fasteners placements and 4 goals × 4 corner pairs welds.
    assert_eq!(task.ops.len(), 32);
    assert_eq!(task.goal.len(), 4);
    assert_eq!(task.goal_src, vec![0, 1, 2, 3]);
}

/// Operator ids of `whole` by action and arguments.
fn by_name(whole: &planner::Task) -> std::collections::HashMap<String, planner::OpId> {
    whole
        .ops
        .iter()
        .enumerate()
        .map(|(i, o)| {
            (
                format!("{:?}{:?}", o.action, o.args),
                planner::OpId(i as u32),
            )
        })
        .collect()
}

#[test]
fn many_goal_groups_are_grounded_group_by_group_and_the_plan_holds_in_the_whole_task() {
    // 80 frames, 80 independent goal groups: any tube fits any fastener, so the whole
    // grounding is quadratic (2 × 320² operators), the partial one linear.
    let program = compile(&support::frames(80));
    let part = planner::ground(&program).unwrap();
    let whole = planner::ground_with(
        &program,
        &planner::Options {
            engine: planner::Engine::Graphplan,
            ..planner::Options::default()
        },
    )
    .unwrap();
    assert!(part.partial && !whole.partial);
    assert!(
        part.ops.len() * 20 < whole.ops.len(),
        "{} against {}",
        part.ops.len(),
        whole.ops.len()
    );
    let out = planner::solve(&part, &planner::Options::default());
    let planner::Outcome::Solved {
        plan,
        optimal,
        stats,
        ..
    } = &out
    else {
        panic!("{out:?}");
    };
    assert_eq!(plan.n_actions(), 8 * 80);
    // No bound from a part of the problem: the trivial one only, so nothing is "proven".
    assert!(!optimal && stats.bounds.lower == 1, "{:?}", stats.bounds);
    // The same actions are a plan of the whole task.
    let names = by_name(&whole);
    let steps = plan
        .steps
        .iter()
        .map(|s| {
            s.iter()
                .map(|&o| {
                    let op = part.op(o);
                    names[&format!("{:?}{:?}", op.action, op.args)]
                })
                .collect()
        })
        .collect();
    planner::validate(&whole, &planner::Plan { steps }).unwrap();
}

#[test]
fn goal_groups_whose_objects_are_all_linked_are_grounded_whole() {
    // The same 80 frames with every frame's fasteners linked to the next frame's: one
    // cluster holds them all, so nothing is gained by grounding group by group.
    let mut src = support::frames(80);
    let links: Vec<String> = (0..79)
        .map(|i| format!("butt_at(f{i}l, f{}b)", i + 1))
        .collect();
    src = src.replacen(" init { ", &format!(" init {{ {}, ", links.join(", ")), 1);
    let task = planner::ground(&compile(&src)).unwrap();
    assert!(!task.partial);
}
