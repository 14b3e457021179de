//! CLI tests: `asmplan plan` — readable steps, proofs of optimality and of "no plan", JSON,
//! the IPC plan file and its overwrite guard, limits and exit codes.

use crate::support::{asmplan, code, stderr, stdout};

#[test]
fn frame_prints_eight_proven_optimal_steps() {
    let o = asmplan(&["plan", "examples/frame.asm"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.starts_with("plan: 8 steps, 8 actions (engine ff; the step count is proven optimal)\n"),
        "{out}"
    );
    assert_eq!(
        out.lines().filter(|l| l.starts_with("step ")).count(),
        8,
        "{out}"
    );
    assert!(out.contains("WeldCorner90(arm, "), "{out}");
    assert!(out.contains("\ngrounded       32 operators"), "{out}");
    assert!(out.contains("\nsearch         "), "{out}");
}

#[test]
fn two_arms_run_in_parallel() {
    let o = asmplan(&["plan", "examples/two_arms.asm"]);
    assert_eq!(code(&o), 0);
    assert!(
        stdout(&o).starts_with("plan: 8 steps, 16 actions"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn unreachable_goal_is_exit_3_with_a_diagnostic_on_the_goal() {
    let o = asmplan(&["plan", "examples/no_plan_unreachable.asm"]);
    assert_eq!(code(&o), 3);
    let err = stderr(&o);
    assert!(
        err.contains("E0601") && err.contains("corner90(tube1, tube2)"),
        "{err}"
    );
    assert!(err.contains("no_plan_unreachable.asm:19:9"), "{err}");
    assert!(
        stdout(&o)
            .starts_with("no plan: no action can ever make this goal true: corner90(tube1, tube2)")
    );
}

#[test]
fn conflicting_goals_are_exit_3_naming_both() {
    let o = asmplan(&["plan", "examples/no_plan_conflict.asm"]);
    assert_eq!(code(&o), 3);
    let out = stdout(&o);
    assert!(
        out.contains("corner90(tube1, tube2), corner90(tube1, tube3)"),
        "{out}"
    );
    assert!(stderr(&o).contains("E0603"));
}

#[test]
fn goals_that_exclude_each_other_are_e0602_naming_the_pair() {
    let o = asmplan(&["plan", "tests/cli/fixtures/no_plan_mutex.asm"]);
    assert_eq!(code(&o), 3);
    let err = stderr(&o);
    assert!(err.contains("[E0602]"), "{err}");
    assert!(
        stdout(&o).contains(
            "exclude each other in every reachable state: in(tube1, f1) and in(tube1, f2)"
        ),
        "{}",
        stdout(&o)
    );
}

#[test]
fn ff_alone_proves_no_plan_by_exhausting_the_states_e0604() {
    let o = asmplan(&["plan", "--engine", "ff", "examples/no_plan_conflict.asm"]);
    assert_eq!(code(&o), 3);
    let err = stderr(&o);
    assert!(err.contains("[E0604]"), "{err}");
    assert!(
        err.contains("every reachable state was explored (15 searched)"),
        "{err}"
    );
    assert!(
        err.contains("no_plan_conflict.asm:21:9"),
        "on the goals: {err}"
    );
}

#[test]
fn json_has_the_steps_and_the_engine() {
    let o = asmplan(&["plan", "examples/kitting.asm", "--json"]);
    assert_eq!(code(&o), 0);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON");
    assert_eq!(v["outcome"], "solved");
    assert_eq!(
        v["engine"], "ff",
        "auto answers with FF when the bounds meet"
    );
    assert_eq!(v["optimal"], true);
    assert_eq!(v["bounds"]["met"], true);
    assert_eq!(v["bounds"]["lower"], 6);
    assert_eq!(v["bounds"]["upper"], 6);
    assert_eq!(v["n_steps"], 6);
    assert_eq!(v["schema"], 1);
    assert_eq!(v["steps"][0]["step"], 1, "steps count from 1");
    assert_eq!(v["steps"][0]["actions"][0]["action"], "Mount");
    assert!(v["stats"]["operators"].as_u64().is_some());
}

#[test]
fn json_for_no_plan_carries_the_diagnostic() {
    let o = asmplan(&["plan", "examples/no_plan_unreachable.asm", "--json"]);
    assert_eq!(code(&o), 3);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON");
    assert_eq!(v["outcome"], "unsolvable");
    assert!(
        v["reason"]
            .as_str()
            .unwrap()
            .contains("corner90(tube1, tube2)")
    );
}

#[test]
fn output_writes_ipc_and_refuses_to_overwrite() {
    let dir = std::env::temp_dir().join(format!("asmplan-plan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("frame.plan");
    let _ = std::fs::remove_file(&file);
    let path = file.to_str().unwrap();
    let o = asmplan(&["plan", "examples/frame.asm", "-o", path]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let text = std::fs::read_to_string(&file).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 9, "{text}");
    assert!(
        lines[0]
            .to_lowercase()
            .starts_with("(pickandplace arm tray "),
        "{text}"
    );
    assert_eq!(lines[8], "; cost = 8 (unit cost)");
    let again = asmplan(&["plan", "examples/frame.asm", "-o", path]);
    assert_eq!(code(&again), 2);
    assert!(stderr(&again).contains("--force"));
    let forced = asmplan(&["plan", "examples/frame.asm", "-o", path, "--force"]);
    assert_eq!(code(&forced), 0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn max_steps_below_the_optimum_is_a_limit() {
    let o = asmplan(&[
        "plan",
        "examples/frame.asm",
        "--engine",
        "graphplan",
        "--max-steps",
        "5",
    ]);
    assert_eq!(code(&o), 4, "{}", stdout(&o));
    assert!(
        stderr(&o).contains("no plan within 5 steps"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn the_ff_engine_says_it_is_not_optimal() {
    let o = asmplan(&["plan", "examples/frame.asm", "--engine", "ff"]);
    assert_eq!(code(&o), 0);
    assert!(
        stdout(&o).contains("(engine ff; the step count is not proven optimal)"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn bad_flag_values_are_usage_errors() {
    let o = asmplan(&["plan", "examples/frame.asm", "--timeout", "-1"]);
    assert_eq!(code(&o), 2);
    let o = asmplan(&["plan", "examples/frame.asm", "--engine", "ff", "--optimal"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("--optimal"));
    let o = asmplan(&["plan", "examples/missing.asm"]);
    assert_eq!(code(&o), 2);
}

#[test]
fn pddl_input_plans_too() {
    let o = asmplan(&[
        "plan",
        "tests/pddl/ferry/domain.pddl",
        "tests/pddl/ferry/prob01.pddl",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(stdout(&o).starts_with("plan: "), "{}", stdout(&o));
}

#[test]
fn any_timeout_is_accepted_or_refused_clearly() {
    let o = asmplan(&["plan", "examples/frame.asm", "--timeout", "1e19"]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains("is too large"), "{}", stderr(&o));
    let o = asmplan(&["plan", "examples/frame.asm", "--timeout", "1e9"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stdout(&o).contains(
            "\nbounds: 8 <= steps <= 8 (lower bound from resource landmarks; they meet)\n"
        ),
        "{}",
        stdout(&o)
    );
}

/// A fastener moved out of the arm's reach: `plan` and `run` say so before any simulation,
/// naming the fastener, the fact and the numbers, with the fastener's declaration labelled.
#[test]
fn a_fastener_out_of_reach_is_a_located_no_plan_reason_with_the_numbers() {
    let src = std::fs::read_to_string(crate::support::root().join("examples/corner_derived.asm"))
        .expect("example");
    // The whole corner 300 mm further from the arm: f2 ends up 902.25 mm from its base.
    let moved = src
        .replace("at: [0, 0], angle: 0", "at: [0, 300], angle: 0")
        .replace("at: [162.5, 137.5]", "at: [162.5, 437.5]");
    assert_ne!(moved, src, "the example has the fasteners this test moves");
    let dir = std::env::temp_dir().join(format!("asmplan-cli-reach-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("far.asm");
    std::fs::write(&file, moved).expect("write");
    let path = file.to_str().expect("utf-8");
    for cmd in ["plan", "run"] {
        let o = asmplan(&[cmd, path, "--color", "never"]);
        assert_eq!(code(&o), 3, "{cmd}: {}{}", stdout(&o), stderr(&o));
        let err = stderr(&o);
        assert!(err.contains("E0601"), "{cmd}: {err}");
        assert!(err.contains("`reach(arm, f2)` is false"), "{cmd}: {err}");
        assert!(
            err.contains("`distance(arm.base, f2.at)` is 902.25 and `arm.reach` is 900"),
            "{cmd}: {err}"
        );
        assert!(
            err.contains("f2: fastener { at: [162.5, 437.5], angle: 90 };"),
            "{cmd}: f2's declaration is labelled: {err}"
        );
        assert!(
            !stdout(&o).contains("simulated"),
            "{cmd}: nothing simulated"
        );
    }
}
