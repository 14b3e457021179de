//! The SAT solver behind the engine: CaDiCaL through the `cadical` crate, chosen by
//! measurement against batsat, splr and varisat on the engine's own formulas (figures in
//! docs/benchmarks.md, "SAT engine"). Work is bounded in conflicts; the clock and the cancel
//! flag can stop a call, never change what a finished call answers. Knows nothing of planning.

use super::encode::Sink;
use crate::budget::Budget;

/// What one bounded call found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Answer {
    Sat,
    Unsat,
    /// The conflict limit, the clock or the cancel flag stopped the call.
    Unknown,
}

/// Stops CaDiCaL when the budget's deadline passes or Ctrl-C is pressed.
struct Stop {
    budget: Budget,
}

impl cadical::Callbacks for Stop {
    fn terminate(&mut self) -> bool {
        self.budget.check().is_err()
    }
}

pub(crate) struct Solver {
    inner: cadical::Solver<Stop>,
    vars: i32,
    /// Conflicts granted to calls that ran out of them (a finished call's are not known).
    spent: u64,
}

impl Solver {
    pub(crate) fn new(budget: &Budget) -> Solver {
        let mut inner: cadical::Solver<Stop> = cadical::Solver::default();
        inner.set_callbacks(Some(Stop {
            budget: budget.clone(),
        }));
        Solver {
            inner,
            vars: 0,
            spent: 0,
        }
    }

    /// Solves with at most `conflicts` more conflicts.
    pub(crate) fn solve(&mut self, conflicts: u64) -> Answer {
        let limit = i32::try_from(conflicts).unwrap_or(i32::MAX);
        // The limit names are CaDiCaL's own; "conflicts" always exists.
        if self.inner.set_limit("conflicts", limit).is_err() {
            return Answer::Unknown;
        }
        match self.inner.solve() {
            Some(true) => Answer::Sat,
            Some(false) => Answer::Unsat,
            None => {
                self.spent += conflicts;
                Answer::Unknown
            }
        }
    }

    /// Conflicts used by calls that stopped on their limit.
    pub(crate) fn spent(&self) -> u64 {
        self.spent
    }

    /// The model's value of variable `v` after `Answer::Sat`.
    pub(crate) fn value(&self, v: i32) -> bool {
        self.inner.value(v) == Some(true)
    }
}

impl Sink for Solver {
    fn new_var(&mut self) -> i32 {
        self.vars += 1;
        self.vars
    }

    fn clause(&mut self, lits: &[i32]) {
        self.inner.add_clause(lits.iter().copied());
    }
}
