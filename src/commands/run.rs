//! `asmplan run FILE`: check → plan → validate → lower → simulate in the physics sandbox →
//! report (a table, or `--json`), with `--svg` and `--trace` files and `--fault` injection.
//! Exit 0 when every goal joint is verified physically, 5 when execution failed, the planner's
//! codes before that.

use crate::cli::RunArgs;
use crate::exit;
use crate::pipeline;

pub fn run(args: &RunArgs, color: bool) -> u8 {
    match run_inner(args, color) {
        Ok(code) | Err(code) => code,
    }
}

fn run_inner(args: &RunArgs, color: bool) -> Result<u8, u8> {
    pipeline::refuse_overwrite(args.svg.as_deref(), args.force)?;
    pipeline::refuse_overwrite(args.trace.as_deref(), args.force)?;
    let mut faults = Vec::new();
    for f in &args.fault {
        match sim::Fault::parse(f) {
            Ok(f) => faults.push(f),
            Err(e) => {
                eprintln!("error: {e}");
                return Err(exit::USAGE);
            }
        }
    }
    let pipeline::Lowered {
        db,
        program,
        task,
        plan,
        engine,
        lowered,
    } = pipeline::plan_and_lower(&args.file, &args.opts, color, "run")?;
    let name = args.file.display().to_string();
    let config = sim::SimConfig::default().with_faults(faults);
    let report = match sim::run(&lowered.script, &lowered.scene, config) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {name}: cannot simulate: {e}");
            return Err(exit::INPUT);
        }
    };
    if let Some(p) = &args.svg {
        pipeline::write_file(p, &report.svg())?;
    }
    if let Some(p) = &args.trace {
        pipeline::write_file(p, &report.trace_json())?;
    }
    if args.json {
        println!("{}", report.to_json());
    } else {
        println!(
            "{name}: plan of {} step{} ({}), simulated in the physics sandbox",
            plan.steps.len(),
            if plan.steps.len() == 1 { "" } else { "s" },
            engine.name()
        );
        print!("{}", report.human());
    }
    if let Some(f) = &report.failure {
        let action = f.step.and_then(|s| plan.steps.get(s)).map(|ops| {
            ops.iter()
                .map(|&o| {
                    let op = task.op(o);
                    let mut t = format!("({}", program.domain.action(op.action).name);
                    for a in &op.args {
                        t.push(' ');
                        t.push_str(&program.problem.object(*a).name);
                    }
                    t.push(')');
                    t
                })
                .collect::<Vec<_>>()
                .join(" ")
        });
        match action {
            Some(a) => eprintln!(
                "error: {name}: execution failed in plan step {} {a}: {}",
                f.step.map_or(0, |s| s + 1),
                f.reason
            ),
            None => eprintln!(
                "error: {name}: execution failed at {}: {}",
                f.command, f.reason
            ),
        }
        if let Some(d) = failure_diagnostic(&program, &task, &lowered, report.script_line, f) {
            eprint!("{}", lang::render_text(&db, &[d], color));
        }
        return Ok(exit::EXEC_FAILED);
    }
    Ok(if report.all_verified() {
        exit::OK
    } else {
        exit::EXEC_FAILED
    })
}

/// The failing plan action mapped back through the source map to its `.asm` action (E0801).
fn failure_diagnostic(
    program: &lang::model::Program,
    task: &planner::Task,
    lowered: &stdlib::Program,
    script_line: Option<usize>,
    failure: &sim::report::Failure,
) -> Option<lang::Diagnostic> {
    let (step, index) = match script_line.and_then(|l| lowered.source_map.origin(l)) {
        Some(stdlib::Origin::Op { step, index, .. }) => (*step, *index),
        _ => (failure.step?, 0),
    };
    let op = task.op(*lowered.steps.get(step)?.get(index)?);
    let action = program.domain.action(op.action);
    let call = program.fmt_action(op.action, &op.args);
    Some(
        lang::Diagnostic::error(
            "E0801",
            format!("execution failed in plan step {}: {call}", step + 1),
            action.name_span,
        )
        .with_label(format!(
            "this action's robot program failed: {}",
            failure.reason
        ))
        .with_hint(
            "run `asmplan lower` to read the program, or `asmplan run --json` for the whole report",
        ),
    )
}
