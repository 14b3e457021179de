//! The terminal side of `app::Progress`: an indicatif spinner on standard error naming the
//! phase (grounding, searching, lowering, simulating) with the elapsed time, drawn only when
//! standard error is a terminal and cleared when the work ends (the value is dropped).

use crate::app::{Phase, Progress};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::time::Duration;

/// A spinner for the life of one command.
pub struct Spinner {
    bar: Option<ProgressBar>,
}

impl Spinner {
    /// Hidden unless standard error is a terminal.
    pub fn new() -> Spinner {
        if !std::io::stderr().is_terminal() {
            return Spinner { bar: None };
        }
        let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template("{spinner} {msg}… {elapsed}") {
            bar.set_style(style);
        }
        bar.set_message("loading");
        bar.enable_steady_tick(Duration::from_millis(100));
        Spinner { bar: Some(bar) }
    }
}

impl Progress for Spinner {
    fn phase(&self, phase: Phase) {
        if let Some(b) = &self.bar {
            b.set_message(phase.label());
        }
    }
}

impl Drop for Spinner {
    fn drop(&mut self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}
