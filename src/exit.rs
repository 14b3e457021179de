//! Exit codes, one meaning each (documented in docs/cli.md).

/// Success: no errors, plan found, every joint verified.
pub const OK: u8 = 0;
/// The input has errors (diagnostics were printed).
pub const INPUT: u8 = 1;
/// Usage or IO problem: bad flags, missing file, refusing to overwrite.
pub const USAGE: u8 = 2;
/// The planner proved there is no plan.
pub const UNSOLVABLE: u8 = 3;
/// A limit (time, steps, memory) was reached before an answer.
pub const LIMIT: u8 = 4;
/// Execution (recording robot or simulation) failed.
pub const EXEC_FAILED: u8 = 5;
