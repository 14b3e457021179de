//! The standard library: the `std::welding` prelude as embedded `.asm` text, the robot API
//! catalogue and the `Robot` trait with its Rhai registration, and lowering a plan into a
//! Rhai program with a source map. It knows nothing of rapier or terminals.

pub mod prelude;
pub mod robot;
pub mod scene;

pub use prelude::prelude_sources;
pub use robot::{Robot, RobotError, RobotResult};
pub use scene::{Handle, Kind, SceneFact, SceneObject, SceneSpec};
