//! `asmplan export FILE.asm --pddl DIR`: the checked problem as `DIR/domain.pddl` and
//! `DIR/problem.pddl`, both staged beside their targets and renamed into place only when both
//! are written; neither is replaced without `--force`.

use crate::app::{self, exit};
use crate::{out, pipeline};

pub fn run(args: &crate::cli::ExportArgs, color: bool) -> u8 {
    let fail = |f: &app::Failure| super::fail("export", f, args.json, color, None);
    let targets = [
        args.pddl.join("domain.pddl"),
        args.pddl.join("problem.pddl"),
    ]
    .map(|p| pipeline::target(&p, args.force));
    let [Ok(domain_t), Ok(problem_t)] = targets else {
        let [a, b] = targets;
        let f = a
            .err()
            .or(b.err())
            .unwrap_or(app::Failure::Internal("export targets".into()));
        return fail(&f);
    };
    let input = match pipeline::read(&args.file) {
        Ok(s) => app::Input::Asm(s),
        Err(f) => return fail(&f),
    };
    let exported = match app::export::export(&input) {
        Ok(e) => e,
        Err(f) => return fail(&f),
    };
    if let Err(e) = std::fs::create_dir_all(&args.pddl) {
        let f = app::Failure::Io(format!(
            "cannot create {}: {}",
            args.pddl.display(),
            crate::os::io_reason(&e)
        ));
        return fail(&f);
    }
    let (pipeline::Target::File(dp), pipeline::Target::File(pp)) = (&domain_t, &problem_t) else {
        return fail(&app::Failure::Usage(
            "export writes files, not standard output".into(),
        ));
    };
    // Both staged first: a failure leaves the previous pair (or none), never a mixed one.
    let staged_d = match pipeline::stage(dp, exported.domain.as_bytes()) {
        Ok(s) => s,
        Err(f) => return fail(&f),
    };
    let staged_p = match pipeline::stage(pp, exported.problem.as_bytes()) {
        Ok(s) => s,
        Err(f) => {
            staged_d.discard();
            return fail(&f);
        }
    };
    if let Err(f) = staged_d.commit().and_then(|()| staged_p.commit()) {
        return fail(&f);
    }
    if exported.dropped && !args.json {
        out::eprintln(app::export::DROPPED_NOTE);
    }
    let wrote = [domain_t.shown(), problem_t.shown()];
    if args.json {
        out::println(&exported.to_json(&wrote).to_string());
    } else {
        out::eprintln(&format!("wrote {} and {}", wrote[0], wrote[1]));
    }
    exit::OK
}
