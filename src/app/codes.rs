//! The diagnostic codes the application emits (REPL input, execution, plans from elsewhere), and
//! every crate's registry in the order of `docs/diagnostics.md`. Knows nothing of where they are emitted.

use lang::codes::{Code, Section};

/// REPL input.
pub const REPL_INPUT: Section = Section {
    title: r#"REPL input (E07xx)"#,
    intro: r#"Reported by `asmplan repl` for what is typed at its prompt, pointing into the typed line (`<repl:N>`)."#,
    codes: &[E0701, E0702, E0703, E0704, E0705, E0706],
};

/// `E0701`: a typed fact or action call that does not parse (`pred(obj, …)` separated by commas).
pub const E0701: Code = Code::error(
    "E0701",
    r#"a typed fact or action call that does not parse (`pred(obj, …)` separated by commas)."#,
);
/// `E0702`: an unknown predicate, with "did you mean".
pub const E0702: Code = Code::error("E0702", r#"an unknown predicate, with "did you mean"."#);
/// `E0703`: an unknown object, with "did you mean".
pub const E0703: Code = Code::error("E0703", r#"an unknown object, with "did you mean"."#);
/// `E0704`: a predicate given the wrong number of arguments.
pub const E0704: Code = Code::error(
    "E0704",
    r#"a predicate given the wrong number of arguments."#,
);
/// `E0705`: an object whose type does not fit the predicate's argument.
pub const E0705: Code = Code::error(
    "E0705",
    r#"an object whose type does not fit the predicate's argument."#,
);
/// `E0706`: an unknown action in `:explain ACTION(args)`, with "did you mean".
pub const E0706: Code = Code::error(
    "E0706",
    r#"an unknown action in `:explain ACTION(args)`, with "did you mean"."#,
);

/// Execution.
pub const EXECUTION: Section = Section {
    title: r#"Execution (E08xx)"#,
    intro: r#"Reported by `asmplan run` when the simulated robot program fails, at the `.asm` action whose program failed (through the source map)."#,
    codes: &[E0801],
};

/// `E0801`: execution failed in a plan step; the label gives the physical reason (a slip, a collision, an unreachable place, a weld of tubes that do not touch, …).
pub const E0801: Code = Code::error(
    "E0801",
    r#"execution failed in a plan step; the label gives the physical reason (a slip, a collision, an unreachable place, a weld of tubes that do not touch, …)."#,
);

/// Plans from elsewhere.
pub const PLANS_FROM_ELSEWHERE: Section = Section {
    title: r#"Plans from elsewhere (E09xx)"#,
    intro: r#"Reported by `asmplan validate` and by `lower --plan`/`run --plan`, pointing into the plan file."#,
    codes: &[E0901, E0902, E0903, E0904],
};

/// `E0901`: a plan file line that is not `(action arg …)` (an optional `time:` prefix and `;` comments are allowed).
pub const E0901: Code = Code::error(
    "E0901",
    r#"a plan file line that is not `(action arg …)` (an optional `time:` prefix and `;` comments are allowed)."#,
);
/// `E0902`: an unknown action or object in a plan step (with "did you mean"), or the wrong number of arguments.
pub const E0902: Code = Code::error(
    "E0902",
    r#"an unknown action or object in a plan step (with "did you mean"), or the wrong number of arguments."#,
);
/// `E0903`: a plan step whose action is not applicable: the label names the first unmet precondition, the hint the others.
pub const E0903: Code = Code::error(
    "E0903",
    r#"a plan step whose action is not applicable: the label names the first unmet precondition, the hint the others."#,
);
/// `E0904`: the plan ends with goal literals unmet (on the first unmet goal; the hint lists them all).
pub const E0904: Code = Code::error(
    "E0904",
    r#"the plan ends with goal literals unmet (on the first unmet goal; the hint lists them all)."#,
);

/// The sections this crate registers, in the order of `docs/diagnostics.md`.
pub const SECTIONS: &[Section] = &[REPL_INPUT, EXECUTION, PLANS_FROM_ELSEWHERE];

/// Every crate's sections, in the order of `docs/diagnostics.md`.
pub fn all() -> Vec<Section> {
    [
        lang::codes::SECTIONS,
        stdlib::codes::SECTIONS,
        planner::codes::SECTIONS,
        SECTIONS,
    ]
    .concat()
}

/// The whole index, as `docs/diagnostics.md` holds it.
pub fn index_markdown() -> String {
    lang::codes::index_markdown(&all())
}

/// One code's entry, if it exists.
pub fn explain(code: &str) -> Option<(Section, Code)> {
    let all = all();
    lang::codes::find(&all, code).map(|(s, c)| (*s, *c))
}
