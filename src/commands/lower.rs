//! `asmplan lower`: plan a `.asm` problem (or take `--plan PLAN` made elsewhere) through the
//! application layer and write the Rhai robot program to standard output or `-o FILE`
//! (atomically, never replacing a file without `--force`).

use crate::app::{self, exit};
use crate::cli::LowerArgs;
use crate::pipeline;

pub fn run(args: &LowerArgs, color: bool) -> u8 {
    let fail = |f: &app::Failure| super::fail("lower", f, args.json, color, Some("lower"));
    let target = match args
        .output
        .as_deref()
        .map(|p| pipeline::target(p, args.force))
    {
        Some(Ok(t)) => t,
        Some(Err(f)) => return fail(&f),
        None => pipeline::Target::Stdout,
    };
    let input = match pipeline::read(&args.file) {
        Ok(s) => app::Input::Asm(s),
        Err(f) => return fail(&f),
    };
    let plan = match args.plan.as_deref().map(pipeline::read).transpose() {
        Ok(p) => p,
        Err(f) => return fail(&f),
    };
    let done = {
        let progress = crate::progress::Spinner::new();
        app::lower::lower(
            &input,
            &args.opts.to_app_cancellable(),
            plan.as_ref(),
            &progress,
        )
    };
    let done = match done {
        Ok(l) => l,
        Err(f) => return fail(&f),
    };
    super::warnings(&done.solved.loaded, args.json, color);
    let to_file = matches!(target, pipeline::Target::File(_));
    if (to_file || !args.json)
        && let Err(f) = pipeline::write(&target, &done.program.script)
    {
        return fail(&f);
    }
    if args.json {
        let wrote = to_file.then(|| target.shown());
        super::print_json(done.to_json(wrote.as_deref()), Some(&done.solved.loaded));
    } else if to_file {
        pipeline::wrote(
            &target,
            &format!(
                "{}; try `asmplan exec {} --dry-run`",
                done.figures(),
                target.shown()
            ),
        );
    }
    exit::OK
}
