//! `asmplan exec SCRIPT.rhai [--dry-run]`: run a lowered robot program on its own (the scene
//! comes from its declarations) against the recording robot (print the call trace) or in the
//! physics sandbox (print the sim report), and report a failure with the script line, the plan
//! step and the `.asm` line of the action.

use crate::cli::ExecArgs;
use crate::exit;
use stdlib::{Limits, RecordingRobot, RuntimeError, SourceMap};

pub fn run(args: &ExecArgs, _color: bool) -> u8 {
    let script = match crate::pipeline::read(&args.script) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            return exit::USAGE;
        }
    };
    let name = args.script.display().to_string();
    let limits = Limits::default();
    let map = SourceMap::from_script(&script);
    let scene = match stdlib::scene_from_script(&script, &limits) {
        Ok(s) => s,
        Err(e) => {
            report(&name, &script, &map, &e);
            return exit::INPUT;
        }
    };
    if !args.dry_run {
        return simulate(&name, &script, &map);
    }
    let mut robot = RecordingRobot::new(&scene);
    let result = stdlib::run(&script, &mut robot, &scene, &limits);
    print!("{}", robot.render());
    match result {
        Ok(summary) => match robot.check_goals() {
            Ok(()) => {
                let joints = scene
                    .goals
                    .iter()
                    .filter(|g| matches!(g.pred.as_str(), "corner90" | "tee" | "butt"))
                    .count();
                println!(
                    "ok: {} step{}, {} robot command{}, {} joint{} welded (recording robot, no physics)",
                    summary.steps,
                    if summary.steps == 1 { "" } else { "s" },
                    summary.robot_calls,
                    if summary.robot_calls == 1 { "" } else { "s" },
                    joints,
                    if joints == 1 { "" } else { "s" }
                );
                exit::OK
            }
            Err(e) => {
                eprintln!("error: {name}: the program ran to its end, but {e}");
                exit::EXEC_FAILED
            }
        },
        Err(e) => {
            report(&name, &script, &map, &e);
            if e.kind == stdlib::ErrorKind::Syntax {
                exit::INPUT
            } else {
                exit::EXEC_FAILED
            }
        }
    }
}

fn report(name: &str, script: &str, map: &SourceMap, e: &RuntimeError) {
    let at = match (e.line, e.column) {
        (Some(l), Some(c)) => format!("{name}:{l}:{c}"),
        (Some(l), None) => format!("{name}:{l}"),
        _ => name.to_string(),
    };
    let what = match e.kind {
        stdlib::ErrorKind::Syntax => "syntax error",
        stdlib::ErrorKind::Sandbox => "sandbox",
        stdlib::ErrorKind::Limit => "limit",
        stdlib::ErrorKind::Robot => "robot",
        stdlib::ErrorKind::Script => "script",
    };
    eprintln!("error: {at}: {what}: {}", e.message);
    for line in map.context(script, e) {
        eprintln!("  = {line}");
    }
}

/// Without `--dry-run`: the physics sandbox runs the script.
fn simulate(name: &str, script: &str, map: &SourceMap) -> u8 {
    let report = match sim::run_script(script, sim::SimConfig::default()) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {name}: cannot simulate: {e}");
            return exit::INPUT;
        }
    };
    print!("{}", report.human());
    if let Some(err) = &report.script_error {
        // The runtime's wording already names the script line.
        eprintln!("error: {name}: {err}");
        if let Some(line) = report.script_line {
            let e = RuntimeError {
                kind: stdlib::ErrorKind::Robot,
                message: err.clone(),
                line: Some(line),
                column: None,
                call_line: None,
                step: None,
            };
            for l in map.context(script, &e) {
                eprintln!("  = {l}");
            }
        }
    }
    if report.all_verified() {
        exit::OK
    } else {
        exit::EXEC_FAILED
    }
}
