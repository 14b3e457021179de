//! Transcript tests of the REPL session: no terminal, just `eval_line` in, text out.

use super::Session;

fn session_with_frame() -> Session {
    let mut s = Session::new(false);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/frame.asm");
    let r = s.eval_line(&format!(":load {path}"));
    assert!(
        r.text.contains("loaded") && r.text.contains("problem `frame`"),
        "{}",
        r.text
    );
    s
}

#[test]
fn frame_transcript_plan_step_break_explain_repair_run() {
    let mut s = session_with_frame();
    let r = s.eval_line(":plan");
    assert!(r.text.contains("8 steps"), "{}", r.text);
    let r = s.eval_line(":step 2");
    assert!(
        r.text.contains("step 1/8") && r.text.contains("step 2/8"),
        "{}",
        r.text
    );
    let r = s.eval_line(":back");
    assert!(r.text.contains("back before step 2"), "{}", r.text);
    // Start over from the initial state, then make a corner impossible.
    s.eval_line(":back");
    let r = s.eval_line(":retract corner90_at(f_bottom, f_right)");
    assert!(
        r.text.contains("- corner90_at(f_bottom, f_right)"),
        "{}",
        r.text
    );
    let r = s.eval_line(":plan");
    assert!(r.text.contains("no plan"), "{}", r.text);
    let r = s.eval_line(":explain");
    assert!(
        r.text.contains("corner90(bottom, right)"),
        "names the goal no action can add:\n{}",
        r.text
    );
    let r = s.eval_line(":explain WeldCorner90(arm, bottom, right, f_bottom, f_right)");
    assert!(
        r.text.contains("not applicable") && r.text.contains("corner90_at(f_bottom, f_right)"),
        "{}",
        r.text
    );
    let r = s.eval_line(":assert corner90_at(f_bottom, f_right)");
    assert!(
        r.text.contains("+ corner90_at(f_bottom, f_right)"),
        "{}",
        r.text
    );
    let r = s.eval_line(":plan");
    assert!(r.text.contains("8 steps"), "{}", r.text);
    let r = s.eval_line(":step 8");
    assert!(r.text.contains("goal reached"), "{}", r.text);
    let r = s.eval_line(":lower");
    assert!(
        r.text.contains("pick_and_place") && r.text.contains("weld"),
        "{}",
        r.text
    );
    let r = s.eval_line(":run");
    assert!(r.text.contains("all joints verified"), "{}", r.text);
}

#[test]
fn typos_get_diagnostics_pointing_into_the_line() {
    let mut s = session_with_frame();
    let r = s.eval_line(":assert in(bottom, f_botom)");
    assert!(
        r.text.contains("E0703") && r.text.contains("f_bottom"),
        "{}",
        r.text
    );
    let r = s.eval_line(":assert inn(bottom, tray)");
    assert!(
        r.text.contains("E0702") && r.text.contains("unknown predicate") && r.text.contains("`in`"),
        "{}",
        r.text
    );
    let r = s.eval_line(":assert in(bottom tray)");
    assert!(r.text.contains("E0701"), "{}", r.text);
    let r = s.eval_line(":assert in(arm, tray)");
    assert!(
        r.text.contains("E0705") && r.text.contains("robot"),
        "{}",
        r.text
    );
    let r = s.eval_line(":assert in(bottom)");
    assert!(
        r.text.contains("E0704"),
        "wrong number of arguments: {}",
        r.text
    );
    let r = s.eval_line(":explain WeldCorner(arm, bottom, right, f_bottom, f_right)");
    assert!(
        r.text.contains("E0706") && r.text.contains("WeldCorner90"),
        "an unknown action, with did you mean: {}",
        r.text
    );
    let r = s.eval_line(":plna");
    assert!(r.text.contains("did you mean :plan"), "{}", r.text);
}

#[test]
fn show_and_goal_and_bare_facts() {
    let mut s = session_with_frame();
    assert!(
        s.eval_line(":show objects")
            .text
            .contains("f_bottom: fastener")
    );
    assert!(
        s.eval_line(":show domain")
            .text
            .contains("action PickAndPlace")
    );
    let r = s.eval_line(":goal in(bottom, f_bottom)");
    assert!(r.text.contains("goal set: 1 literal"), "{}", r.text);
    assert!(
        s.eval_line(":show goal")
            .text
            .contains("[ ] in(bottom, f_bottom)")
    );
    let r = s.eval_line(":plan --optimal");
    assert!(
        r.text.contains("1 step") && r.text.contains("optimal"),
        "{}",
        r.text
    );
    // A bare fact is asserted.
    let r = s.eval_line("in(bottom, f_bottom)");
    assert!(r.text.contains("+ in(bottom, f_bottom)"), "{}", r.text);
    assert!(
        s.eval_line(":show goal")
            .text
            .contains("[x] in(bottom, f_bottom)")
    );
    assert!(s.eval_line(":quit").quit);
}

#[test]
fn typed_asm_items_load_a_problem() {
    let mut s = Session::new(false);
    let src = "domain d { type t; pred p(t); action A(x: t) { eff p(x); } }\nproblem q: d { objects { a: t; } goal { p(a); } }";
    let r = s.eval_line(src);
    assert!(r.text.contains("problem `q`"), "{}", r.text);
    let r = s.eval_line(":plan");
    assert!(r.text.contains("1 step"), "{}", r.text);
    let r = s.eval_line("domain broken { pred p(nosuchtype); }");
    assert!(
        r.text.contains("nosuchtype") && r.text.contains("nothing changed"),
        "{}",
        r.text
    );
}

#[test]
fn rhai_calls_reach_the_live_robot() {
    let mut s = session_with_frame();
    let r = s.eval_line(":rhai open(object(\"arm\"), object(\"f_bottom\"))");
    assert!(!r.text.contains("error"), "{}", r.text);
    let r = s.eval_line(":rhai pick_and_place(object(\"arm\"), object(\"tray\"), object(\"f_bottom\"), object(\"bottom\"))");
    assert!(!r.text.contains("error"), "{}", r.text);
    let r = s.eval_line(":rhai weld(bottom, left)");
    assert!(
        r.text.contains("error"),
        "wrong arity is an error: {}",
        r.text
    );
    let r = s.eval_line(":rhai frobnicate(1)");
    assert!(r.text.contains("error"), "{}", r.text);
}

#[test]
fn brace_counting_for_multiline_input() {
    assert_eq!(super::terminal::open_braces("domain d {"), 1);
    assert_eq!(super::terminal::open_braces("domain d { // }\n"), 1);
    assert_eq!(super::terminal::open_braces("domain d { }"), 0);
}

#[test]
fn run_takes_faults_and_replans() {
    let mut s = session_with_frame();
    let r = s.eval_line(":plan");
    assert!(r.text.contains("8 steps"), "{}", r.text);
    let r = s.eval_line(":run --fault slip:right --replan");
    assert!(
        r.text.contains("repaired plan 1") && r.text.contains("all joints verified"),
        "{}",
        r.text
    );
    let r = s.eval_line(":run --fault missing:left --replan=1");
    assert!(
        r.text.contains("no plan from the observed state") && r.text.contains("left"),
        "{}",
        r.text
    );
    let r = s.eval_line(":run --replan=x");
    assert!(r.text.contains("whole number"), "{}", r.text);
    let r = s.eval_line(":run --fast");
    assert!(r.text.contains("usage: :run"), "{}", r.text);
}
