//! The physics sandbox: a rapier3d welding cell with an articulated arm that implements
//! `stdlib::Robot`, runs lowered programs and judges the joints physically.
//! It never names `lang` or `planner`: the `stdlib::SceneSpec` is all it sees of a problem.

#![warn(missing_docs)]

pub mod cause;
pub mod cell;
mod commands;
pub mod config;
pub mod demo;
pub mod error;
mod finish;
pub mod judge;
pub mod kinematics;
pub mod layout;
pub mod motion;
mod moves;
pub mod named;
pub mod observe;
mod ops;
pub mod physics;
mod recover;
pub mod report;
mod robot;
mod script;
mod setup;
mod svg;
pub mod trace;
mod tracks;

pub use cause::{Cause, PartName, Place};
pub use cell::Cell;
pub use config::{Fault, SimConfig};
pub use demo::run_calls;
pub use error::SetupError;
pub use observe::{OBSERVED_PREDS, Observation, Seen};
pub use report::{RecoveryError, Report, Verdict};
pub use script::{Stopped, run, run_on, run_script};

/// Build the cell of `spec`, make `calls` in order, judge and report.
pub fn run_calls_in(
    spec: &stdlib::SceneSpec,
    calls: &[stdlib::RobotCall],
    config: SimConfig,
) -> Result<Report, SetupError> {
    let mut cell = Cell::new(spec, config)?;
    let _ = run_calls(&mut cell, calls);
    Ok(cell.finish())
}
