//! `asmplan run FILE`: check → plan → validate → lower → simulate in the physics sandbox →
//! report (a table, or `--json`), with `--svg` and `--trace` files and `--fault` injection.
//! Exit 0 when every goal joint is verified physically, 5 when execution failed, the planner's
//! codes before that.

use crate::cli::RunArgs;
use crate::exit;
use planner::Outcome;
use std::path::Path;

fn refuse_overwrite(path: &Option<std::path::PathBuf>, force: bool) -> Result<(), u8> {
    if let Some(p) = path
        && p.exists()
        && !force
    {
        eprintln!(
            "error: {} exists; pass --force to overwrite it",
            p.display()
        );
        return Err(exit::USAGE);
    }
    Ok(())
}

fn write(path: &Path, text: &str) -> Result<(), u8> {
    std::fs::write(path, text).map_err(|e| {
        eprintln!(
            "error: cannot write {}: {}",
            path.display(),
            crate::pipeline::io_reason(&e)
        );
        exit::USAGE
    })
}

pub fn run(args: &RunArgs, color: bool) -> u8 {
    match run_inner(args, color) {
        Ok(code) | Err(code) => code,
    }
}

fn run_inner(args: &RunArgs, color: bool) -> Result<u8, u8> {
    refuse_overwrite(&args.svg, args.force)?;
    refuse_overwrite(&args.trace, args.force)?;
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
    let opts = crate::commands::plan::options(&args.opts).map_err(|e| {
        eprintln!("error: {e}");
        exit::USAGE
    })?;
    let (db, program) = crate::pipeline::load(std::slice::from_ref(&args.file), color)?;
    let task = match planner::ground(&program) {
        Ok(t) => t,
        Err(e @ planner::GroundError::TooLarge { .. }) => {
            eprintln!("error: {e}");
            return Err(exit::LIMIT);
        }
        Err(e @ planner::GroundError::BadModel(_)) => {
            eprintln!("error: {e}");
            return Err(exit::INPUT);
        }
    };
    let (plan, engine) = match planner::solve(&task, &opts) {
        Outcome::Solved { plan, engine, .. } => (plan, engine),
        Outcome::Unsolvable { why, .. } => {
            let d = planner::outcome_diagnostic(&program, &task, &why);
            eprint!("{}", lang::render_text(&db, &[d], color));
            eprintln!(
                "error: nothing to run: {}",
                planner::render_why(&program, &task, &why)
            );
            return Err(exit::UNSOLVABLE);
        }
        Outcome::LimitReached { limit, .. } => {
            eprintln!("error: nothing to run: the planner stopped at a limit ({limit:?})");
            return Err(exit::LIMIT);
        }
    };
    if let Err(fault) = planner::validate(&task, &plan) {
        eprintln!("error: internal: the plan does not validate: {fault:?}");
        return Err(exit::EXEC_FAILED);
    }
    let name = args.file.display().to_string();
    let lower_opts = stdlib::LowerOptions {
        source_name: Some(&name),
        sources: Some(&db),
        planner: Some(engine.name()),
    };
    let lowered = match stdlib::lower_with(&program, &task, &plan, &lower_opts) {
        Ok(p) => p,
        Err(stdlib::LowerError::DoBlocks(d)) => {
            eprint!("{}", lang::render_text(&db, &d, color));
            return Err(exit::INPUT);
        }
        Err(e @ stdlib::LowerError::BadPlan(_)) => {
            eprintln!("error: {e}");
            return Err(exit::INPUT);
        }
    };
    let config = sim::SimConfig::default().with_faults(faults);
    let report = match sim::run(&lowered.script, &lowered.scene, config) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {name}: cannot simulate: {e}");
            return Err(exit::INPUT);
        }
    };
    if let Some(p) = &args.svg {
        write(p, &report.svg())?;
    }
    if let Some(p) = &args.trace {
        write(p, &report.trace_json())?;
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
        return Ok(exit::EXEC_FAILED);
    }
    Ok(if report.all_verified() {
        exit::OK
    } else {
        exit::EXEC_FAILED
    })
}
