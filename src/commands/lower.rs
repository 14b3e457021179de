//! `asmplan lower`: load a `.asm` problem, plan it, and write the plan as a generic-level Rhai
//! robot program (standard output, or `-o FILE`, never overwriting without `--force`).

use crate::cli::LowerArgs;
use crate::exit;
use planner::Outcome;

pub fn run(args: &LowerArgs, color: bool) -> u8 {
    if let Some(out) = &args.output
        && out.exists()
        && !args.force
    {
        eprintln!(
            "error: {} exists; pass --force to overwrite it",
            out.display()
        );
        return exit::USAGE;
    }
    let opts = match crate::commands::plan::options(&args.opts) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("error: {e}");
            return exit::USAGE;
        }
    };
    let (db, program) = match crate::pipeline::load(std::slice::from_ref(&args.file), color) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let task = match planner::ground(&program) {
        Ok(t) => t,
        Err(e @ planner::GroundError::TooLarge { .. }) => {
            eprintln!("error: {e}");
            return exit::LIMIT;
        }
        Err(e @ planner::GroundError::BadModel(_)) => {
            eprintln!("error: {e}");
            return exit::INPUT;
        }
    };
    let (plan, engine) = match planner::solve(&task, &opts) {
        Outcome::Solved { plan, engine, .. } => (plan, engine),
        Outcome::Unsolvable { why, .. } => {
            let d = planner::outcome_diagnostic(&program, &task, &why);
            eprint!("{}", lang::render_text(&db, &[d], color));
            eprintln!(
                "error: nothing to lower: {}",
                planner::render_why(&program, &task, &why)
            );
            return exit::UNSOLVABLE;
        }
        Outcome::LimitReached { limit, .. } => {
            eprintln!(
                "error: nothing to lower: the planner stopped at a limit ({limit:?}); see `asmplan plan --help`"
            );
            return exit::LIMIT;
        }
    };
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
            return exit::INPUT;
        }
        Err(e @ stdlib::LowerError::BadPlan(_)) => {
            eprintln!("error: {e}");
            return exit::INPUT;
        }
    };
    match &args.output {
        Some(path) => {
            if let Err(e) = std::fs::write(path, &lowered.script) {
                eprintln!(
                    "error: cannot write {}: {}",
                    path.display(),
                    crate::pipeline::io_reason(&e)
                );
                return exit::USAGE;
            }
            eprintln!(
                "wrote {} ({} lines, {} step{}, {} action{}); try `asmplan exec {} --dry-run`",
                path.display(),
                lowered.script.lines().count(),
                plan.steps.len(),
                if plan.steps.len() == 1 { "" } else { "s" },
                plan.n_actions(),
                if plan.n_actions() == 1 { "" } else { "s" },
                path.display()
            );
        }
        None => print!("{}", lowered.script),
    }
    exit::OK
}
