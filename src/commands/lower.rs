//! `asmplan lower`: load a `.asm` problem, plan it, and write the plan as a generic-level Rhai
//! robot program (standard output, or `-o FILE`, never overwriting without `--force`).

use crate::cli::LowerArgs;
use crate::exit;
use crate::pipeline;

pub fn run(args: &LowerArgs, color: bool) -> u8 {
    if let Err(code) = pipeline::refuse_overwrite(args.output.as_deref(), args.force) {
        return code;
    }
    let done = match pipeline::plan_and_lower(&args.file, &args.opts, color, "lower") {
        Ok(l) => l,
        Err(code) => return code,
    };
    let (plan, lowered) = (&done.plan, &done.lowered);
    match &args.output {
        Some(path) => {
            if let Err(code) = pipeline::write_file(path, &lowered.script) {
                return code;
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
