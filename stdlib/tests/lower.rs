//! Lowering: the script's shape, the default for actions without `do` blocks, tracks for
//! several robots, the source map, and errors for plans that do not fit.

use crate::support::{compile, lower_src, plan, replay};
use lang::model::ActionId;
use stdlib::{ErrorKind, LowerError, Origin};

const CORNER: &str = "use std::welding;
problem corner: welding {
    objects {
        arm: robot;
        tray: container;
        fa, fb: fastener;
        t1, t2: tube { length: 300, diameter: 25 };
    }
    init {
        in(t1, tray), in(t2, tray), empty(fa), empty(fb);
        reach(arm, tray), reach(arm, fa), reach(arm, fb);
        corner90_at(fa, fb);
    }
    goal { corner90(t1, t2); }
}
";

#[test]
fn a_lowered_script_reads_in_plan_order() {
    let (_, _, _, plan, p) = lower_src("corner.asm", CORNER);
    let s = &p.script;
    assert!(
        s.starts_with("// Robot program for problem `corner` (domain `welding`)"),
        "{s}"
    );
    assert!(s.contains("from corner.asm"));
    assert!(s.contains(&format!("// Plan: {} steps", plan.steps.len())));
    assert!(s.contains("fn PickAndPlace(r, c, f, t) {\n    open(r, f);\n    pick_and_place(r, c, f, t);\n    close(r, f);\n}"), "{s}");
    assert!(s.contains("— its do block at <std::welding>:"), "{s}");
    assert!(s.contains("let t1 = object(\"t1\");"));
    assert!(
        s.contains("scene_object(\"t1\", \"tube\", \"tube\", #{diameter: 25.0, length: 300.0});"),
        "{s}"
    );
    assert!(s.contains("scene_init(\"in\", [\"t1\", \"tray\"]);"));
    assert!(s.contains("scene_goal(\"corner90\", [\"t1\", \"t2\"]);"));
    let weld = s
        .find("WeldCorner90(arm, t1, t2, fa, fb);")
        .expect("the weld call");
    let first_pick = s.find("PickAndPlace(arm, tray, f").expect("a pick");
    assert!(first_pick < weld);
    assert!(
        s.contains(&format!(
            "// step {n} of {n}: WeldCorner90(arm, t1, t2, fa, fb)",
            n = plan.steps.len()
        )),
        "{s}"
    );
    assert!(!s.contains("track("), "one robot, no tracks");
}

#[test]
fn the_source_map_joins_lines_steps_ops_and_actions() {
    let (db, program, _, plan, p) = lower_src("corner.asm", CORNER);
    let map = &p.source_map;
    assert_eq!(map.actions.len(), program.domain.actions.len());
    assert_eq!(map.actions[0].name, "PickAndPlace");
    assert_eq!(map, &stdlib::SourceMap::from_script(&p.script));
    let last = plan.steps.len() - 1;
    let lines = map.op_lines(last);
    assert_eq!(lines.len(), 1);
    let weld = program
        .domain
        .action_named("WeldCorner90")
        .expect("in the prelude");
    assert_eq!(
        map.origin(lines[0]),
        Some(&Origin::Op {
            step: last,
            index: 0,
            action: weld
        })
    );
    let line_text = p.script.lines().nth(lines[0] - 1).expect("the line");
    assert!(line_text.starts_with("WeldCorner90("), "{line_text}");
    // A body line maps back to its `.asm` text.
    let fn_line = map.actions[0].line;
    assert_eq!(
        map.origin(fn_line + 2),
        Some(&Origin::ActionBody {
            action: ActionId(0),
            line: 1
        })
    );
    let body = program.domain.actions[0].body.as_ref().expect("a do block");
    let span = stdlib::source_map::body_span(body, 1);
    assert_eq!(
        &db.text(span.file)[span.range()],
        "pick_and_place(r, c, f, t);"
    );
    let origin = map.actions[0].origin.as_deref().expect("named");
    let (line, _) = db.line_col(span.file, span.start);
    assert_eq!(origin, format!("<std::welding>:{}", line - 1));
}

#[test]
fn a_robot_error_is_placed_in_its_step_and_action() {
    // Take the closing of the clamp away: the weld must fail in the last step.
    let (_, program, _, plan, p) = lower_src("corner.asm", CORNER);
    let broken = p.script.replace("    close(r, f);\n", "");
    let (_, r) = replay(&broken, &p.scene);
    let e = r.expect_err("welding in open fasteners fails");
    assert_eq!(e.kind, ErrorKind::Robot);
    let map = stdlib::SourceMap::from_script(&broken);
    let at = map.locate(&e);
    assert_eq!(at.step, Some(plan.steps.len() - 1));
    let weld = program
        .domain
        .action_named("WeldCorner90")
        .expect("in the prelude");
    assert_eq!(at.op, Some((0, weld)));
    assert_eq!(at.body, Some((weld, 0)));
}

#[test]
fn an_action_without_a_do_block_logs_itself() {
    let src = "domain d {
    type robot, part;
    pred done(part);
    action Finish(r: robot, x: part) { uses r; eff done(x); }
}
problem p: d {
    objects { arm: robot; a, b: part; }
    goal { done(a), done(b); }
}
";
    let (_, _, _, plan, p) = lower_src("d.asm", src);
    assert!(
        p.script
            .contains("// Finish(r: robot, x: part) — no do block: the default logs the action"),
        "{}",
        p.script
    );
    assert!(p.script.contains("    log(`Finish(${r}, ${x})`);"));
    let (robot, r) = replay(&p.script, &p.scene);
    assert_eq!(r.expect("runs").steps, plan.steps.len());
    let trace = robot.render();
    assert!(
        trace.contains("log: Finish(arm, a)") && trace.contains("log: Finish(arm, b)"),
        "{trace}"
    );
}

const TWO: &str = "use std::welding;
problem two: welding {
    objects {
        west, east: robot;
        tw, te: container;
        w1, w2, e1, e2: fastener;
        a, b, c, d: tube;
    }
    init {
        in(a, tw), in(b, tw), in(c, te), in(d, te);
        empty(w1), empty(w2), empty(e1), empty(e2);
        reach(west, tw), reach(west, w1), reach(west, w2);
        reach(east, te), reach(east, e1), reach(east, e2);
        corner90_at(w1, w2), corner90_at(e1, e2);
    }
    goal { corner90(a, b), corner90(c, d); }
}
";

#[test]
fn several_robots_get_tracks_per_step() {
    let (_, _, _, plan, p) = lower_src("two.asm", TWO);
    assert_eq!(plan.steps.len(), 3, "both frames in parallel");
    assert!(
        p.script.contains("(2 tracks, may run concurrently)"),
        "{}",
        p.script
    );
    let west = p.script.find("track(west);").expect("west's track");
    let east = p.script.find("track(east);").expect("east's track");
    assert!(west < east, "tracks in scene order");
    let (robot, r) = replay(&p.script, &p.scene);
    r.expect("runs");
    robot.check_goals().expect("both corners");
    // A track that commands the other robot is refused.
    let wrong = p.script.replacen("track(west);", "track(east);", 1);
    let (_, r) = replay(&wrong, &p.scene);
    let e = r.expect_err("east's track commanding west");
    assert!(
        e.message.contains("is commanded in `east`'s track"),
        "{}",
        e.message
    );
}

#[test]
fn a_plan_that_does_not_fit_is_an_error() {
    let (_, program) = compile(CORNER);
    let (task, mut bad, _) = plan(&program);
    bad.steps[0].push(planner::OpId(task.ops.len() as u32 + 7));
    match stdlib::lower(&program, &task, &bad) {
        Err(LowerError::BadPlan(m)) => assert!(m.contains("step 1 names op"), "{m}"),
        other => panic!("expected BadPlan, got {other:?}"),
    }
}

#[test]
fn a_bad_do_block_refuses_to_lower() {
    let src = "domain d {
    type robot;
    pred done(robot);
    action A(r: robot) { eff done(r); do { fly(r); } }
}
problem p: d { objects { arm: robot; } goal { done(arm); } }
";
    let (_, program) = compile(src);
    let (task, plan, _) = plan(&program);
    match stdlib::lower(&program, &task, &plan) {
        Err(LowerError::DoBlocks(d)) => assert_eq!(d[0].code, "E0502"),
        other => panic!("expected DoBlocks, got {other:?}"),
    }
}

#[test]
fn names_that_are_not_rhai_identifiers_are_renamed() {
    let src = "domain d {
    type thing;
    pred done(thing);
    action weld(x: thing) { eff done(x); }
}
problem p: d { objects { loop, object: thing; } goal { done(loop), done(object); } }
";
    let (_, program, diags) = crate::support::compile_any(src);
    let Some(program) = program else {
        // The front end may reserve these words itself; then there is nothing to rename.
        assert!(lang::has_errors(&diags));
        return;
    };
    let (task, plan, _) = plan(&program);
    let p = stdlib::lower(&program, &task, &plan).expect("lowers");
    assert!(
        p.script.contains("let loop_ = object(\"loop\");"),
        "{}",
        p.script
    );
    assert!(p.script.contains("fn weld_2(x) {"), "{}", p.script);
    let (_, r) = replay(&p.script, &p.scene);
    r.expect("runs");
}

#[test]
fn a_plan_of_no_steps_lowers_to_a_program_that_does_nothing() {
    let src = "domain d {
    type thing;
    pred done(thing);
    action Do(x: thing) { eff done(x); }
}
problem p: d { objects { a: thing; } init { done(a); } goal { done(a); } }
";
    let (_, _, _, plan, p) = lower_src("d.asm", src);
    assert!(plan.steps.is_empty());
    assert!(
        p.script.contains("// ---- plan: 0 steps ----"),
        "{}",
        p.script
    );
    let (robot, r) = replay(&p.script, &p.scene);
    assert_eq!(r.expect("runs").steps, 0);
    assert!(robot.trace().is_empty());
}
