//! `asmplan exec SCRIPT.rhai [--dry-run]`: run a lowered robot program on its own through
//! `app::exec` against the recording robot (print the call trace) or in the physics sandbox
//! (print the sim report); a failure names the script line, the plan step and the `.asm` line
//! of the action. Moved to `app::exec`: `report` (now `runtime_failure`) and `simulate`.

use crate::app;
use crate::cli::ExecArgs;
use crate::{out, pipeline};

pub fn run(args: &ExecArgs, color: bool) -> u8 {
    let fail = |f: &app::Failure| super::fail("exec", f, args.json, color, None);
    let script = match pipeline::read(&args.script) {
        Ok(s) => s,
        Err(f) => return fail(&f),
    };
    let done = {
        let progress = crate::progress::Spinner::new();
        app::exec::exec(&script, args.dry_run, &progress)
    };
    let done = match done {
        Ok(d) => d,
        Err(f) => return fail(&f),
    };
    if args.json {
        out::println(&done.to_json().to_string());
        return done.exit_code();
    }
    out::print(&done.text());
    if let Some(f) = &done.failure {
        out::eprint(&f.render_text(color, None));
    }
    done.exit_code()
}
