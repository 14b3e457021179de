//! The diagnostic codes this crate emits (see `lang::codes` for the registry and the index it
//! generates). Knows nothing of where they are emitted.

use lang::codes::{Code, Section};

/// Planning.
pub const PLANNING: Section = Section {
    title: r#"Planning (E06xx)"#,
    intro: r#"Reported by `asmplan plan` (exit 3) when the planner proves there is no plan, on the goals as written."#,
    codes: &[
        Code::error(
            "E0601",
            r#"a goal no action can ever make true, even ignoring deletes (relaxed reachability); each such goal is named."#,
        ),
        Code::error(
            "E0602",
            r#"goals that stay mutually exclusive in the planning graph after it levels off; the pairs are named."#,
        ),
        Code::error(
            "E0603",
            r#"goals that cannot hold together: the graph levelled off and the memo of failing goal sets stopped growing (Blum & Furst); a minimal failing subset is named when it is cheap to find."#,
        ),
        Code::error(
            "E0604",
            r#"every reachable state was explored (FF's complete search or BFS) and none satisfies the goals."#,
        ),
    ],
};

/// The sections this crate registers, in the order of `docs/diagnostics.md`.
pub const SECTIONS: &[Section] = &[PLANNING];
