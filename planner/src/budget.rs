//! The limits one solve runs under: a deadline on the options' clock, a cancellation flag, a
//! memory bound that every growing structure is compared with before it is allocated, and an
//! optional budget of work (search nodes) that makes hand-overs deterministic.
//! Knows nothing of search; engines call `check`, `check_memory` and `spend`.

use crate::vocab::{Clock, Limit, Options, Structure};
use std::cell::Cell;
use std::rc::Rc;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// A deadline, a cancel flag, a memory bound and a work budget, checked cheaply.
#[derive(Clone, Debug)]
pub struct Budget {
    clock: Clock,
    timeout: Option<Duration>,
    cancel: Option<Arc<AtomicBool>>,
    /// Bytes the structures that grow with the task may take in all.
    pub max_bytes: usize,
    /// Bytes already taken by what the engine did not allocate itself (the task).
    pub base_bytes: usize,
    /// Search nodes this budget allows (`None`: unbounded), and the nodes spent.
    max_nodes: Option<u64>,
    nodes: Cell<u64>,
    /// The largest total ever checked against `max_bytes`, shared with derived budgets.
    peak: Rc<Cell<usize>>,
}

impl Budget {
    pub fn new(opts: &Options) -> Budget {
        Budget {
            clock: opts.clock.clone(),
            timeout: opts.timeout,
            cancel: opts.cancel.clone(),
            max_bytes: opts.memory_budget_bytes(),
            base_bytes: 0,
            max_nodes: None,
            nodes: Cell::new(0),
            peak: Rc::new(Cell::new(0)),
        }
    }

    /// The same limits with a budget of `nodes` search nodes (counted from zero).
    pub fn with_work(&self, nodes: u64) -> Budget {
        Budget {
            max_nodes: Some(nodes),
            nodes: Cell::new(0),
            ..self.clone()
        }
    }

    /// Time or cancellation: `Err` with the limit that was hit.
    pub fn check(&self) -> Result<(), Limit> {
        if self
            .cancel
            .as_ref()
            .is_some_and(|c| c.load(Ordering::Relaxed))
        {
            return Err(Limit::Cancelled);
        }
        if let Some(t) = self.timeout
            && self.clock.elapsed() >= t
        {
            return Err(Limit::Time { timeout: t });
        }
        Ok(())
    }

    /// Fails with `Limit::Memory` when `what`, at `bytes`, would take the total past the bound.
    pub fn check_memory(&self, what: Structure, bytes: usize) -> Result<(), Limit> {
        let total = self.base_bytes.saturating_add(bytes);
        if total > self.max_bytes {
            return Err(Limit::Memory {
                budget: self.max_bytes,
                needed: total,
                what,
            });
        }
        // Only sizes that were allowed: the peak is what was built.
        if total > self.peak.get() {
            self.peak.set(total);
        }
        Ok(())
    }

    /// The limit to report when the allocator refused `bytes` for `what` although the budget
    /// allowed them (the machine has less free memory than the budget assumed).
    pub fn refused(&self, what: Structure, bytes: usize) -> Limit {
        Limit::Memory {
            budget: self.max_bytes,
            needed: self
                .base_bytes
                .saturating_add(bytes)
                .max(self.max_bytes.saturating_add(1)),
            what,
        }
    }

    /// Counts `n` search nodes; past the work budget, `Limit::Work`.
    pub fn spend(&self, n: u64) -> Result<(), Limit> {
        let spent = self.nodes.get().saturating_add(n);
        self.nodes.set(spent);
        match self.max_nodes {
            Some(max) if spent > max => Err(Limit::Work { nodes: max }),
            _ => Ok(()),
        }
    }

    /// The largest total size allowed so far.
    pub fn peak_bytes(&self) -> usize {
        self.peak.get()
    }
}
