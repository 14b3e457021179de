//! The diagnostic codes this crate emits (see `lang::codes` for the registry and the index it
//! generates). Knows nothing of where they are emitted.

use lang::codes::{Code, Section};

/// Planning.
pub const PLANNING: Section = Section {
    title: r#"Planning (E06xx)"#,
    intro: r#"Reported by `asmplan plan` (exit 3) when the planner proves there is no plan, on the goals as written."#,
    codes: &[E0601, E0602, E0603, E0604],
};

/// `E0601`: a goal no action can ever make true, even ignoring deletes (relaxed reachability); each such goal is named. When facts that never change stand in the way (the cell's geometry among them), the first three goals also get a reason: the nearest binding of an action that would add the goal (followed back through up to three unreachable preconditions, e.g. the pick that would clamp a tube), its false static facts, and for a derived fact the rule's numbers ("`reach(arm, f2)` is false: `distance(arm.base, f2.at)` is 902.25 and `arm.reach` is 900"), each labelled at the declaration of the object it is about (`planner::numeric::explain_unreachable`).
pub const E0601: Code = Code::error(
    "E0601",
    r#"a goal no action can ever make true, even ignoring deletes (relaxed reachability); each such goal is named. When facts that never change stand in the way (the cell's geometry among them), the first three goals also get a reason: the nearest binding of an action that would add the goal (followed back through up to three unreachable preconditions, e.g. the pick that would clamp a tube), its false static facts, and for a derived fact the rule's numbers ("`reach(arm, f2)` is false: `distance(arm.base, f2.at)` is 902.25 and `arm.reach` is 900"), each labelled at the declaration of the object it is about (`planner::numeric::explain_unreachable`)."#,
);
/// `E0602`: goals that stay mutually exclusive in the planning graph after it levels off; the pairs are named.
pub const E0602: Code = Code::error(
    "E0602",
    r#"goals that stay mutually exclusive in the planning graph after it levels off; the pairs are named."#,
);
/// `E0603`: goals that cannot hold together: the graph levelled off and the memo of failing goal sets stopped growing (Blum & Furst); a minimal failing subset is named when it is cheap to find.
pub const E0603: Code = Code::error(
    "E0603",
    r#"goals that cannot hold together: the graph levelled off and the memo of failing goal sets stopped growing (Blum & Furst); a minimal failing subset is named when it is cheap to find."#,
);
/// `E0604`: every reachable state was explored (FF's complete search or BFS) and none satisfies the goals.
pub const E0604: Code = Code::error(
    "E0604",
    r#"every reachable state was explored (FF's complete search or BFS) and none satisfies the goals."#,
);

/// The sections this crate registers, in the order of `docs/diagnostics.md`.
pub const SECTIONS: &[Section] = &[PLANNING];
