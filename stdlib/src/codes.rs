//! The diagnostic codes this crate emits (see `lang::codes` for the registry and the index it
//! generates). Knows nothing of where they are emitted.

use lang::codes::{Code, Section};

/// Robot programs and `do` blocks.
pub const ROBOT_PROGRAMS: Section = Section {
    title: r#"Robot programs and `do` blocks (E05xx)"#,
    intro: r#"Reported by `asmplan check` (and every command that loads a file) at the exact place inside the `do` block.
Run-time errors of a robot program (`asmplan exec`, `asmplan run`) are not diagnostics: they name the script line, the plan step and the action's `do` block line."#,
    codes: &[
        E0501, E0502, E0503, E0504, E0505, E0506, E0507, W0507, W0501, W0502,
    ],
};

/// `E0501`: a Rhai syntax error in a `do` block.
pub const E0501: Code = Code::error("E0501", r#"a Rhai syntax error in a `do` block."#);
/// `E0502`: a call of a function that is not in the robot API (docs/robot-api.md), with "did you mean".
pub const E0502: Code = Code::error(
    "E0502",
    r#"a call of a function that is not in the robot API (docs/robot-api.md), with "did you mean"."#,
);
/// `E0503`: a robot API function called with the wrong number of arguments.
pub const E0503: Code = Code::error(
    "E0503",
    r#"a robot API function called with the wrong number of arguments."#,
);
/// `E0504`: a variable that is not a parameter of the action (or a `let` before it), with "did you mean".
pub const E0504: Code = Code::error(
    "E0504",
    r#"a variable that is not a parameter of the action (or a `let` before it), with "did you mean"."#,
);
/// `E0505`: something the sandbox forbids: `import`, `eval`, or a program-structure function (`begin_step`, `track`, `scene_object`, …).
pub const E0505: Code = Code::error(
    "E0505",
    r#"something the sandbox forbids: `import`, `eval`, or a program-structure function (`begin_step`, `track`, `scene_object`, …)."#,
);
/// `E0506`: a literal argument of the wrong type (a number or string where an object is expected, …).
pub const E0506: Code = Code::error(
    "E0506",
    r#"a literal argument of the wrong type (a number or string where an object is expected, …)."#,
);
/// `E0507`: a welding attribute outside its documented range (`reach: 1e20`), given by `run` (before planning), which the physics sandbox cannot take; the ranges are listed in docs/sim.md.
pub const E0507: Code = Code::error(
    "E0507",
    r#"a welding attribute outside its documented range (`reach: 1e20`), given by `run` (before planning), which the physics sandbox cannot take; the ranges are listed in docs/sim.md."#,
);
/// `W0507`: the same at `check` and `plan` time, one per attribute name with a count of the other values (planning never reads the numbers; a benchmark cell may have a 100 m reach).
pub const W0507: Code = Code::warning(
    "W0507",
    r#"the same at `check` and `plan` time, one per attribute name with a count of the other values (planning never reads the numbers; a benchmark cell may have a 100 m reach)."#,
);
/// `W0501`: `object("name")` with a name the problem does not declare, with "did you mean".
pub const W0501: Code = Code::warning(
    "W0501",
    r#"`object("name")` with a name the problem does not declare, with "did you mean"."#,
);
/// `W0502`: `attr(x, "name")` or `attr_list(x, "name")` with an attribute no object declares (and no prelude defines).
pub const W0502: Code = Code::warning(
    "W0502",
    r#"`attr(x, "name")` or `attr_list(x, "name")` with an attribute no object declares (and no prelude defines)."#,
);

/// The sections this crate registers, in the order of `docs/diagnostics.md`.
pub const SECTIONS: &[Section] = &[ROBOT_PROGRAMS];
