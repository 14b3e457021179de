//! The standard library: the `std::welding` prelude as embedded `.asm` text, the robot API
//! catalogue and the `Robot` trait with its sandboxed Rhai engine and runtime, checking `do`
//! blocks, lowering a plan into a Rhai program with a source map, and a recording robot that
//! checks a program symbolically. It knows nothing of rapier or terminals.

#![warn(missing_docs)]

pub mod api_doc;
pub mod call;
pub mod catalogue;
pub mod check;
pub mod codes;
pub mod engine;
pub mod geometry;
pub mod lower;
pub mod model_scene;
pub mod names;
pub mod prelude;
pub mod recording;
pub mod robot;
pub mod run_error;
pub mod runtime;
pub mod scene;
mod session;
pub mod snippet;
pub mod source_map;
pub mod welding;

pub use call::RobotCall;
pub use check::check_do_blocks;
pub use engine::Limits;
pub use lower::{LowerError, LowerOptions, Program, lower, lower_with};
pub use prelude::prelude_sources;
pub use recording::RecordingRobot;
pub use robot::{Robot, RobotError, RobotResult};
pub use runtime::{ErrorKind, RunSummary, RuntimeError, compile, run, scene_from_script};
pub use scene::{Handle, Kind, SceneFact, SceneObject, SceneSpec};
pub use source_map::{Origin, SourceMap};
