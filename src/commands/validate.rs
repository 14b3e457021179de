//! `asmplan validate FILE.asm PLAN` and `asmplan validate DOMAIN PROBLEM PLAN`: check a plan
//! made elsewhere (IPC format) through `app::validate`; the first failing action, its step and
//! the unmet precondition are named (exit 6), a valid plan is one line (exit 0).

use crate::app::{self, exit};
use crate::cli::ValidateArgs;
use crate::{out, pipeline};

pub fn run(args: &ValidateArgs, color: bool) -> u8 {
    let fail = |f: &app::Failure| super::fail("validate", f, args.json, color, None);
    let Some((plan_path, problem)) = args.files.split_last() else {
        return fail(&app::Failure::Usage(
            "validate needs a problem and a plan".into(),
        ));
    };
    let input = match pipeline::one_input(problem) {
        Ok(i) => i,
        Err(f) => return fail(&f),
    };
    let plan = match pipeline::read(plan_path) {
        Ok(p) => p,
        Err(f) => return fail(&f),
    };
    let valid = match app::validate::validate(&input, &plan) {
        Ok(v) => v,
        Err(f) => return fail(&f),
    };
    super::warnings(&valid.loaded, args.json, color);
    if args.json {
        super::print_json(valid.to_json(), Some(&valid.loaded));
    } else {
        out::println(&valid.summary());
    }
    exit::OK
}
