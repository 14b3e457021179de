//! Progress hooks: a use case names the phase it enters (grounding, search, lowering,
//! simulation); the caller decides what to show. The CLI draws a spinner on a terminal, the
//! REPL and the server may ignore it. Nothing here draws anything.

/// A phase of the work, in the order a `run` goes through them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Grounding,
    Searching,
    Validating,
    Lowering,
    Simulating,
    Executing,
}

impl Phase {
    /// The word a progress line shows.
    pub fn label(self) -> &'static str {
        match self {
            Phase::Grounding => "grounding",
            Phase::Searching => "searching",
            Phase::Validating => "validating",
            Phase::Lowering => "lowering",
            Phase::Simulating => "simulating",
            Phase::Executing => "executing",
        }
    }
}

/// Told when a phase begins; `Sync` so that a server can share one across threads.
pub trait Progress: Sync {
    fn phase(&self, phase: Phase);
}

/// Shows nothing.
pub struct Quiet;

impl Progress for Quiet {
    fn phase(&self, _phase: Phase) {}
}
