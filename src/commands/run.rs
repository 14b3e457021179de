//! `asmplan run FILE`: check → plan (or `--plan PLAN`) → validate → lower → simulate in the
//! physics sandbox, through `app::run`; print the report (a table, or `--json`), write the
//! `--svg` and `--trace` files, inject `--fault`s, close the loop with `--replan[=N]`. Exit 0 when every goal joint is verified
//! physically, 5 when execution failed, the planner's codes before that.
//! Moved to `app::run`: the failing step's wording and `failure_diagnostic`.

use crate::app::{self, Failure};
use crate::cli::RunArgs;
use crate::{out, pipeline};

pub fn run(args: &RunArgs, color: bool) -> u8 {
    match run_inner(args, color) {
        Ok(code) => code,
        Err(f) => super::fail("run", &f, args.json, color, Some("run")),
    }
}

fn run_inner(args: &RunArgs, color: bool) -> Result<u8, Failure> {
    let svg = args
        .svg
        .as_deref()
        .map(|p| pipeline::target(p, args.force))
        .transpose()?;
    let trace = args
        .trace
        .as_deref()
        .map(|p| pipeline::target(p, args.force))
        .transpose()?;
    let mut faults = Vec::new();
    for f in &args.fault {
        match sim::Fault::parse(f) {
            Ok(f) => faults.push(f),
            Err(e) => return Err(Failure::Usage(e.to_string())),
        }
    }
    let input = app::Input::Asm(pipeline::read(&args.file)?);
    let plan = args.plan.as_deref().map(pipeline::read).transpose()?;
    let ran = {
        let progress = crate::progress::Spinner::new();
        let opts = args.opts.to_app_cancellable();
        match args.replan {
            Some(n) => {
                app::run::run_replanning(&input, &opts, plan.as_ref(), &faults, n, &progress)?
            }
            None => app::run::run(&input, &opts, plan.as_ref(), &faults, &progress)?,
        }
    };
    super::warnings(&ran.lowered.solved.loaded, args.json, color);
    if let Some(t) = &svg {
        pipeline::write(t, &ran.report.svg())?;
        pipeline::wrote(t, "SVG");
    }
    if let Some(t) = &trace {
        pipeline::write(t, &ran.trace_json())?;
        pipeline::wrote(t, "trace");
    }
    let failure = ran.failure();
    if args.json {
        super::print_json(ran.to_json(), Some(&ran.lowered.solved.loaded));
        return Ok(ran.exit_code());
    }
    let plan = &ran.lowered.solved.plan;
    out::println(&format!(
        "{}: plan of {} step{} ({}), simulated in the physics sandbox",
        ran.name,
        plan.steps.len(),
        if plan.steps.len() == 1 { "" } else { "s" },
        ran.lowered.solved.source
    ));
    out::print(&ran.report.human());
    if let Some(log) = &ran.replan {
        out::print(&log.text());
    }
    if let Some(f) = failure {
        out::eprint(&f.render_text(color, None));
        return Ok(f.exit_code());
    }
    Ok(app::exit::OK)
}
