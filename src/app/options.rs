//! The planner's options as the CLI, the REPL and the server state them, checked once and
//! turned into `planner::Options`. Engine names come from `planner::ENGINES` only.

use super::failure::Failure;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

/// What a user may ask of the planner.
#[derive(Debug, Clone, Default)]
pub struct PlanOptions {
    /// Fewest parallel steps, proven.
    pub optimal: bool,
    /// An engine name from `planner::ENGINES` (`None`: the default).
    pub engine: Option<String>,
    /// Seconds.
    pub timeout: Option<f64>,
    pub max_steps: Option<usize>,
    /// MiB, as the user gave it.
    pub max_memory: Option<usize>,
    /// MiB when `max_memory` is not given (the CLI reads half the machine's memory).
    pub default_memory: Option<usize>,
    /// Set from another thread (Ctrl-C, a closed connection) to stop the search.
    pub cancel: Option<Arc<AtomicBool>>,
}

/// The engine names, in the planner's order (for `--engine` and completion).
pub fn engine_names() -> Vec<&'static str> {
    planner::ENGINES.iter().map(|e| e.0).collect()
}

/// The engine called `name`.
pub fn engine_named(name: &str) -> Result<planner::Engine, Failure> {
    planner::ENGINES
        .iter()
        .find(|e| e.0 == name)
        .map(|e| e.1)
        .ok_or_else(|| {
            Failure::Usage(format!(
                "unknown engine `{name}`: choose {}",
                engine_names().join(", ")
            ))
        })
}

impl PlanOptions {
    /// The planner's options; `Failure::Usage` for values a parser cannot reject.
    pub fn to_planner(&self) -> Result<planner::Options, Failure> {
        let timeout = match self.timeout {
            Some(s) if !(s.is_finite() && s > 0.0) => {
                return Err(Failure::Usage(format!(
                    "--timeout must be a positive number of seconds, not {s}"
                )));
            }
            Some(s) if s > planner::MAX_TIMEOUT_SECS => {
                return Err(Failure::Usage(format!(
                    "--timeout {s} is too large: at most {:e} seconds (about 31 years); leave it out for no limit",
                    planner::MAX_TIMEOUT_SECS
                )));
            }
            Some(s) => Some(Duration::from_secs_f64(s)),
            None => None,
        };
        if self.max_memory == Some(0) {
            return Err(Failure::Usage("--max-memory must be at least 1 MiB".into()));
        }
        let engine = match &self.engine {
            Some(name) => engine_named(name)?,
            None => planner::Engine::default(),
        };
        if self.optimal
            && !matches!(
                engine,
                planner::Engine::Auto | planner::Engine::Graphplan | planner::Engine::Sat
            )
        {
            return Err(Failure::Usage(format!(
                "--optimal needs --engine sat, graphplan or auto; {} does not prove step counts",
                engine.name()
            )));
        }
        Ok(planner::Options {
            engine,
            optimal: self.optimal,
            timeout,
            max_steps: self.max_steps,
            max_memory_mb: self.max_memory.or(self.default_memory),
            cancel: self.cancel.clone(),
            clock: planner::Clock::start(),
            work: planner::WorkBudgets::default(),
        })
    }
}
