//! CLI tests: plans from elsewhere. `validate` accepts Fast Downward's plans (also accepted by
//! pyval, see tests/cli/fixtures/README.md) and rejects mutated ones naming the step, the action
//! and the unmet precondition; `lower --plan` and `run --plan` take Fast Downward's `sas_plan`.

use crate::support::{asmplan, code, json, stderr, stdout};

const GRIPPER: [&str; 2] = [
    "tests/pddl/gripper/domain.pddl",
    "tests/pddl/gripper/prob01.pddl",
];

#[test]
fn a_fast_downward_plan_of_a_pddl_problem_is_valid() {
    let o = asmplan(&[
        "validate",
        GRIPPER[0],
        GRIPPER[1],
        "tests/cli/fixtures/gripper-prob01.sas_plan",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stdout(&o).contains("valid plan: 11 actions"),
        "{}",
        stdout(&o)
    );
}

#[test]
fn a_mutated_plan_names_the_step_action_and_precondition() {
    let o = asmplan(&[
        "validate",
        GRIPPER[0],
        GRIPPER[1],
        "tests/cli/fixtures/gripper-prob01-bad.plan",
    ]);
    assert_eq!(code(&o), 6, "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("E0903"), "{err}");
    assert!(err.contains("plan step 3"), "{err}");
    assert!(err.contains("(drop ball1 roomb left)"), "{err}");
    assert!(
        err.contains("needs at-robby(roomb)"),
        "the unmet precondition: {err}"
    );
    assert!(
        err.contains("gripper-prob01-bad.plan:3:1"),
        "points into the plan file: {err}"
    );
    let o = asmplan(&[
        "validate",
        "--json",
        GRIPPER[0],
        GRIPPER[1],
        "tests/cli/fixtures/gripper-prob01-bad.plan",
    ]);
    let v = json(&o);
    assert_eq!(v["error"]["step"], 3, "{v}");
    assert_eq!(v["error"]["action"], "(drop ball1 roomb left)", "{v}");
}

#[test]
fn a_plan_that_stops_short_names_the_unmet_goal() {
    let dir = crate::support::temp_dir("short");
    let short = dir.join("short.plan");
    std::fs::write(&short, "(pick ball1 rooma left)\n; cost = 1 (unit cost)\n").expect("write");
    let o = asmplan(&[
        "validate",
        GRIPPER[0],
        GRIPPER[1],
        short.to_str().expect("utf-8"),
    ]);
    assert_eq!(code(&o), 6);
    assert!(
        stderr(&o).contains("E0904") && stderr(&o).contains("at(ball1, roomb)"),
        "{}",
        stderr(&o)
    );
    std::fs::write(&short, "(pick ball9 rooma left)\n(fly rooma)\n").expect("write");
    let o = asmplan(&[
        "validate",
        GRIPPER[0],
        GRIPPER[1],
        short.to_str().expect("utf-8"),
    ]);
    assert_eq!(code(&o), 1, "unknown names are input errors");
    assert!(stderr(&o).contains("[E0902]"), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("unknown object `ball9`")
            && stderr(&o).contains("unknown action `fly`"),
        "{}",
        stderr(&o)
    );
    std::fs::write(&short, "(pick ball1 rooma left)\npick ball1 rooma left\n").expect("write");
    let o = asmplan(&[
        "validate",
        GRIPPER[0],
        GRIPPER[1],
        short.to_str().expect("utf-8"),
    ]);
    assert_eq!(code(&o), 1, "a line that is not a step is an input error");
    assert!(
        stderr(&o).contains("[E0901]") && stderr(&o).contains("short.plan:2:1"),
        "{}",
        stderr(&o)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn an_asm_problem_validates_fast_downwards_plan_of_its_export() {
    let o = asmplan(&[
        "validate",
        "examples/corner.asm",
        "tests/cli/fixtures/corner.sas_plan",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let o = asmplan(&[
        "validate",
        "examples/corner.asm",
        "tests/cli/fixtures/corner_bad.plan",
    ]);
    assert_eq!(code(&o), 6, "{}", stderr(&o));
    assert!(stderr(&o).contains("plan step 1"), "{}", stderr(&o));
}

#[test]
fn lower_and_run_take_fast_downwards_plan() {
    let o = asmplan(&[
        "lower",
        "examples/corner.asm",
        "--plan",
        "tests/cli/fixtures/corner.sas_plan",
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        stdout(&o).contains("plan file tests/cli/fixtures/corner.sas_plan"),
        "{}",
        stdout(&o)
    );
    let o = asmplan(&[
        "run",
        "examples/corner.asm",
        "--plan",
        "tests/cli/fixtures/corner.sas_plan",
    ]);
    assert_eq!(code(&o), 0, "{}\n{}", stdout(&o), stderr(&o));
    assert!(stdout(&o).contains("verified"), "{}", stdout(&o));
    let o = asmplan(&[
        "run",
        "examples/corner.asm",
        "--plan",
        "tests/cli/fixtures/corner_bad.plan",
    ]);
    assert_eq!(code(&o), 6, "a bad plan is not simulated: {}", stderr(&o));
}
