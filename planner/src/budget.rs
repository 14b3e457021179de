//! The limits one solve runs under: a deadline, a cancellation flag, a memory bound.
//! Knows nothing of search; engines call `check` now and then.

use crate::solve::Limit;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// A deadline, a cancel flag and a memory bound, checked cheaply.
#[derive(Clone, Debug)]
pub struct Budget {
    pub start: Instant,
    pub deadline: Option<Instant>,
    pub cancel: Option<Arc<AtomicBool>>,
    /// Bytes the search structures may take.
    pub max_bytes: Option<usize>,
}

impl Budget {
    pub fn new(
        timeout: Option<Duration>,
        cancel: Option<Arc<AtomicBool>>,
        max_memory_mb: Option<usize>,
    ) -> Budget {
        let start = Instant::now();
        Budget {
            start,
            deadline: timeout.map(|t| start + t),
            cancel,
            max_bytes: max_memory_mb.map(|m| m.saturating_mul(1 << 20)),
        }
    }

    /// A budget ending at the earlier of this one's deadline and `now + slice`.
    pub fn slice(&self, slice: Duration) -> Budget {
        let end = Instant::now() + slice;
        Budget {
            start: self.start,
            deadline: Some(self.deadline.map_or(end, |d| d.min(end))),
            cancel: self.cancel.clone(),
            max_bytes: self.max_bytes,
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
        if self.deadline.is_some_and(|d| Instant::now() >= d) {
            return Err(Limit::Time);
        }
        Ok(())
    }

    /// Fails with `Limit::Memory` when `bytes` exceeds the bound.
    pub fn check_memory(&self, bytes: usize) -> Result<(), Limit> {
        match self.max_bytes {
            Some(m) if bytes > m => Err(Limit::Memory { mb: m >> 20 }),
            _ => Ok(()),
        }
    }

    pub fn remaining(&self) -> Option<Duration> {
        self.deadline
            .map(|d| d.saturating_duration_since(Instant::now()))
    }
}
