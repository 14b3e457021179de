//! Running a lowered Rhai program in the cell: compile it in stdlib's sandboxed engine, build the
//! cell from the scene, let stdlib's runtime drive the `Robot` calls, then judge. A script error
//! that is not a robot failure (a bad argument, a limit) becomes the run's failure with its line.
//! It knows programs and the `Robot` calls, not the physics behind them.

use crate::cause::Cause;
use crate::cell::Cell;
use crate::config::SimConfig;
use crate::error::SetupError;
use crate::report::{Failure, Report, Verdict};
use stdlib::{ErrorKind, Limits, SceneSpec};

/// Simulate `script` (a program lowered for `scene`) and report.
pub fn run(script: &str, scene: &SceneSpec, config: SimConfig) -> Result<Report, SetupError> {
    let limits = Limits::default();
    stdlib::compile(script, &limits)
        .map_err(|e| SetupError::one(format!("the robot program does not compile: {e}")))?;
    let mut cell = Cell::new(scene, config)?;
    let stopped = run_on(&mut cell, script, scene);
    let cell_failed = cell.failure.is_some();
    let mut report = cell.finish();
    if let Some(s) = stopped {
        s.apply(&mut report, cell_failed);
    }
    Ok(report)
}

/// Why a program stopped before its end.
#[derive(Clone, Debug)]
pub struct Stopped {
    /// The runtime error that stopped the program.
    pub error: stdlib::RuntimeError,
    /// The script line of the failing plan action's call (map it with the source map).
    pub script_line: Option<usize>,
}

impl Stopped {
    /// A stop that is not the robot's failure (a bad argument, a limit): the program's own.
    pub fn is_script_error(&self) -> bool {
        self.error.kind != ErrorKind::Robot
    }

    /// Put the stop into the report: a script error becomes the failure when the cell had none.
    pub fn apply(&self, report: &mut Report, cell_failed: bool) {
        let e = &self.error;
        if !cell_failed && self.is_script_error() {
            let command = match e.line {
                Some(l) => format!("script line {l}"),
                None => "script".into(),
            };
            let cause = Cause::Script {
                message: e.message.clone(),
            };
            report.failure = Some(Failure::new(
                e.step,
                command,
                report.sim_time_s,
                cause,
                None,
            ));
            report.verdict = Verdict::ExecutionFailed;
        }
        report.script_error = Some(e.to_string());
        report.script_line = self.script_line;
    }
}

/// Run `script` on a cell as it stands (a fresh one, or one a failed program left and
/// `Cell::recover` cleared), without judging: `None` when the program ran to its end.
/// Its steps are numbered from `cell.step_base`.
pub fn run_on(cell: &mut Cell, script: &str, scene: &SceneSpec) -> Option<Stopped> {
    let limits = Limits::default();
    let e = stdlib::run(script, cell, scene, &limits).err()?;
    let mut script_line = e.call_line.or(e.line);
    // Tracks run at `end_step`: the failing call is the op in the failing robot's track.
    let map = stdlib::SourceMap::from_script(script);
    let at_barrier = script_line
        .and_then(|l| map.origin(l))
        .is_none_or(|o| matches!(o, stdlib::Origin::Barrier { .. }));
    if let Some(f) = &cell.failure
        && at_barrier
        && let (Some(step), Some(robot)) = (f.step, &f.robot)
        && let Some(line) = op_line(&map, step.saturating_sub(cell.step_base), robot)
    {
        script_line = Some(line);
    }
    Some(Stopped {
        error: e,
        script_line,
    })
}

/// The script line of the action call in `robot`'s track of plan step `step` (0-based).
fn op_line(map: &stdlib::SourceMap, step: usize, robot: &str) -> Option<usize> {
    let track = map.lines.iter().find_map(|(l, o)| match o {
        stdlib::Origin::Track { step: s, robot: r } if *s == step && r == robot => Some(*l),
        stdlib::Origin::ActionBody { .. }
        | stdlib::Origin::Barrier { .. }
        | stdlib::Origin::Track { .. }
        | stdlib::Origin::Op { .. } => None,
    });
    let ops = map.op_lines(step);
    match track {
        Some(t) => ops.into_iter().find(|&l| l > t),
        None => ops.first().copied(),
    }
}

/// Simulate a lowered script on its own: the scene comes from its declarations.
pub fn run_script(script: &str, config: SimConfig) -> Result<Report, SetupError> {
    let scene = stdlib::scene_from_script(script, &Limits::default())
        .map_err(|e| SetupError::one(format!("the robot program's scene: {e}")))?;
    run(script, &scene, config)
}
