//! `asmplan plan`: plan a problem through the application layer and print the steps and
//! statistics (or JSON), and optionally write the plan in IPC format (`-o -`: standard output).
//! Moved to `app::plan`: `options` (now `app::options`), `limit_text`, `to_json`, `ipc_text`;
//! the spinner is now `crate::progress`. Also the planner options every command shares that
//! need the process: the memory budget read from the machine, and the Ctrl-C handler.

use crate::app::{self, plan::limit_report};
use crate::cli::PlanArgs;
use crate::{out, pipeline};
use lang::SourceDb;
use lang::model::Program;
use planner::{Outcome, Task};

pub fn run(args: &PlanArgs, color: bool) -> u8 {
    let fail = |f: &app::Failure| super::fail("plan", f, args.json, color, None);
    let target = match args
        .output
        .as_deref()
        .map(|p| pipeline::target(p, args.force))
    {
        Some(Ok(t)) => Some(t),
        Some(Err(f)) => return fail(&f),
        None => None,
    };
    if args.json && matches!(target, Some(pipeline::Target::Stdout)) {
        return fail(&app::Failure::Usage(
            "--json and -o - both want standard output; write the plan to a file".into(),
        ));
    }
    let input = match pipeline::one_input(&args.files) {
        Ok(i) => i,
        Err(f) => return fail(&f),
    };
    let opts = args.opts.to_app_cancellable();
    let report = {
        let progress = crate::progress::Spinner::new();
        app::plan::plan(&input, &opts, &progress)
    };
    let report = match report {
        Ok(r) => r,
        Err(f) => return fail(&f),
    };
    super::warnings(&report.loaded, args.json, color);
    if let (Some(t), Some(text)) = (&target, report.ipc_text()) {
        if let Err(f) = pipeline::write(t, &text) {
            return fail(&f);
        }
        let n = report.outcome.plan().map_or(0, planner::Plan::n_actions);
        pipeline::wrote(
            t,
            &format!("{n} action{}, IPC format", if n == 1 { "" } else { "s" }),
        );
    }
    if args.json {
        super::print_json(report.to_json(), Some(&report.loaded));
        return report.exit_code();
    }
    let text = report_text(
        &report.loaded.db,
        &report.loaded.program,
        &report.task,
        &report.outcome,
        &report.stats,
        &opts,
        color,
    );
    // With `-o -` the plan owns standard output; the report goes to standard error.
    if matches!(target, Some(pipeline::Target::Stdout)) {
        out::eprint(&text);
    } else {
        out::print(&text);
    }
    report.exit_code()
}

/// The human report for stdout; the diagnostic or limit message goes to stderr here.
fn report_text(
    db: &SourceDb,
    program: &Program,
    task: &Task,
    outcome: &Outcome,
    stats: &planner::Stats,
    o: &app::PlanOptions,
    color: bool,
) -> String {
    let mut out = String::new();
    match outcome {
        Outcome::Solved {
            plan,
            engine,
            optimal,
            ..
        } => {
            let proof = if *optimal {
                "the step count is proven optimal"
            } else {
                "the step count is not proven optimal"
            };
            out.push_str(&format!(
                "plan: {} steps, {} actions (engine {}; {proof})\n",
                plan.steps.len(),
                plan.n_actions(),
                engine.name()
            ));
            out.push_str(&bounds_line(&stats.bounds));
            out.push_str(&planner::render_plan(program, task, plan));
        }
        Outcome::Unsolvable { why, .. } => {
            let d = planner::outcome_diagnostic(program, task, why);
            out::eprint(&lang::render_text(db, &[d], color));
            out.push_str(&format!(
                "no plan: {}\n",
                planner::render_why(program, task, why)
            ));
        }
        Outcome::LimitReached { limit, .. } => {
            out::eprintln(&format!("error: {}", limit_report(limit, stats, o)));
        }
    }
    out.push('\n');
    out.push_str(&planner::render_stats(stats));
    out
}

/// `bounds: 8 <= steps <= 8 (lower bound from resource landmarks)`, the line under the plan.
fn bounds_line(b: &planner::Bounds) -> String {
    let upper = b.upper.map_or("?".to_string(), |u| u.to_string());
    format!(
        "bounds: {} <= steps <= {upper} (lower bound from {}{})\n",
        b.lower,
        b.source.name(),
        if b.met() { "; they meet" } else { "" }
    )
}
