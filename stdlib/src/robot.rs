//! The `Robot` trait: the generic-level robot functions a lowered script calls.
//! Implemented by `sim` (physics) and by the recording robot (symbolic check).
//! Knows nothing of Rhai's engine setup, rapier, or the planner.

use crate::scene::Handle;

/// Why a robot command failed; shown with the script line and the plan step.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotError {
    /// What went wrong, in words.
    pub message: String,
}

impl RobotError {
    /// An error saying `message`.
    pub fn new(message: impl Into<String>) -> RobotError {
        RobotError {
            message: message.into(),
        }
    }
}

impl std::fmt::Display for RobotError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

/// What every `Robot` command returns.
pub type RobotResult = Result<(), RobotError>;

/// The six generic-level functions of the paper, plus step barriers and logging.
/// Lengths are millimetres. Handles index the `SceneSpec` the robot was built from.
pub trait Robot {
    /// Pick `object` out of place `from` and set it into place `to`.
    fn pick_and_place(
        &mut self,
        robot: Handle,
        from: Handle,
        to: Handle,
        object: Handle,
    ) -> RobotResult;
    /// Shift a placed object along the table's x axis.
    fn offset_x(&mut self, object: Handle, mm: f64) -> RobotResult;
    /// Shift a placed object along the table's y axis.
    fn offset_y(&mut self, object: Handle, mm: f64) -> RobotResult;
    /// Open a fastener's clamp.
    fn open(&mut self, robot: Handle, fastener: Handle) -> RobotResult;
    /// Close a fastener's clamp.
    fn close(&mut self, robot: Handle, fastener: Handle) -> RobotResult;
    /// Weld the touching ends of tubes `a` and `b`.
    fn weld(&mut self, robot: Handle, a: Handle, b: Handle) -> RobotResult;
    /// A plan step begins (0-based). Commands until `end_step` belong to it.
    fn begin_step(&mut self, _step: usize) -> RobotResult {
        Ok(())
    }
    /// A plan step ends: a barrier; the robot may check the cell here.
    fn end_step(&mut self, _step: usize) -> RobotResult {
        Ok(())
    }
    /// Within step `step`, the commands that follow (until the next `begin_track` or
    /// `end_step`) are `robot`'s track; tracks of one step may run concurrently.
    fn begin_track(&mut self, _step: usize, _robot: Handle) -> RobotResult {
        Ok(())
    }
    /// A message from the script (`log(..)`, `print(..)`).
    fn log(&mut self, _message: &str) {}
}
