//! `asmplan plan`: load a problem, ground it, solve it, print the steps and statistics (or
//! JSON), and optionally write the plan in IPC format. A spinner shows on a terminal when
//! planning takes over a second.

use crate::cli::{Engine as CliEngine, PlanArgs, PlanOpts};
use crate::exit;
use lang::SourceDb;
use lang::model::Program;
use planner::{Engine, Options, Outcome, Plan, Task};
use serde_json::{Value, json};
use std::io::{IsTerminal, Write};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

pub fn run(args: &PlanArgs, color: bool) -> u8 {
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
    let opts = match options(&args.opts) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("error: {e}");
            return exit::USAGE;
        }
    };
    let (db, program) = match crate::pipeline::load(&args.files, color) {
        Ok(x) => x,
        Err(code) => return code,
    };
    let t0 = Instant::now();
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
    let ground_time = t0.elapsed();
    let outcome = with_spinner(|| planner::solve(&task, &opts));
    let mut stats = outcome.stats().clone();
    stats.phases.insert(0, ("ground".into(), ground_time));
    if let (Some(path), Some(plan)) = (&args.output, outcome.plan())
        && let Err(e) = write_ipc(path, &program, &task, plan)
    {
        eprintln!(
            "error: cannot write {}: {}",
            path.display(),
            crate::pipeline::io_reason(&e)
        );
        return exit::USAGE;
    }
    let text = if args.json {
        format!("{}\n", to_json(&db, &program, &task, &outcome, &stats))
    } else {
        report_text(&db, &program, &task, &outcome, &stats, color)
    };
    // A closed pipe (`| head`) is not an error worth a panic.
    let _ = std::io::stdout().lock().write_all(text.as_bytes());
    match outcome {
        Outcome::Solved { .. } => exit::OK,
        Outcome::Unsolvable { .. } => exit::UNSOLVABLE,
        Outcome::LimitReached { .. } => exit::LIMIT,
    }
}

/// The planner's options from the command line; `Err` for values clap cannot reject.
pub fn options(o: &PlanOpts) -> Result<Options, String> {
    let timeout = match o.timeout {
        Some(s) if !(s.is_finite() && s > 0.0) => {
            return Err(format!(
                "--timeout must be a positive number of seconds, not {s}"
            ));
        }
        Some(s) => Some(Duration::from_secs_f64(s)),
        None => None,
    };
    let engine = match o.engine {
        CliEngine::Auto => Engine::Auto,
        CliEngine::Graphplan => Engine::Graphplan,
        CliEngine::Ff => Engine::Ff,
        CliEngine::Bfs => Engine::Bfs,
        CliEngine::Sat => Engine::Sat,
    };
    if o.optimal && !matches!(engine, Engine::Auto | Engine::Graphplan | Engine::Sat) {
        return Err(format!(
            "--optimal needs --engine sat, graphplan or auto; {} does not prove step counts",
            engine.name()
        ));
    }
    Ok(Options {
        engine,
        optimal: o.optimal,
        timeout,
        max_steps: o.max_steps,
        max_memory_mb: o.max_memory,
        cancel: None,
    })
}

/// Runs `f`, showing an elapsed-time spinner on stderr (a terminal only) after one second.
fn with_spinner<T>(f: impl FnOnce() -> T) -> T {
    if !std::io::stderr().is_terminal() {
        return f();
    }
    let done = Arc::new(AtomicBool::new(false));
    let flag = done.clone();
    let handle = std::thread::spawn(move || {
        let start = Instant::now();
        let frames = ['|', '/', '-', '\\'];
        let mut shown = false;
        let mut i = 0usize;
        while !flag.load(Ordering::Relaxed) {
            std::thread::sleep(Duration::from_millis(100));
            if start.elapsed() >= Duration::from_secs(1) && !flag.load(Ordering::Relaxed) {
                eprint!(
                    "\r{} planning… {:.1} s",
                    frames[i % frames.len()],
                    start.elapsed().as_secs_f64()
                );
                let _ = std::io::stderr().flush();
                shown = true;
                i += 1;
            }
        }
        if shown {
            eprint!("\r\x1b[2K");
            let _ = std::io::stderr().flush();
        }
    });
    let out = f();
    done.store(true, Ordering::Relaxed);
    let _ = handle.join();
    out
}

/// The plan in IPC format: one `(action arg…)` per line, steps in order, with the names the
/// PDDL export uses, ending in the `; cost = N (unit cost)` line that PDDL tools expect.
pub fn ipc_text(program: &Program, task: &Task, plan: &Plan) -> String {
    let names = lang::pddl::Names::new(program);
    let mut out = String::new();
    for step in &plan.steps {
        for &o in step {
            let op = task.op(o);
            out.push_str(&names.plan_line(op.action, &op.args));
            out.push('\n');
        }
    }
    out.push_str(&format!("; cost = {} (unit cost)\n", plan.n_actions()));
    out
}

fn write_ipc(path: &Path, program: &Program, task: &Task, plan: &Plan) -> std::io::Result<()> {
    std::fs::write(path, ipc_text(program, task, plan))
}

/// The human report for stdout; the diagnostic or limit message goes to stderr here.
fn report_text(
    db: &SourceDb,
    program: &Program,
    task: &Task,
    outcome: &Outcome,
    stats: &planner::Stats,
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
            out.push_str(&planner::render_plan(program, task, plan));
        }
        Outcome::Unsolvable { why, .. } => {
            let d = planner::outcome_diagnostic(program, task, why);
            eprint!("{}", lang::render_text(db, &[d], color));
            out.push_str(&format!(
                "no plan: {}\n",
                planner::render_why(program, task, why)
            ));
        }
        Outcome::LimitReached { limit, .. } => {
            eprintln!("error: {}", limit_text(limit));
        }
    }
    out.push('\n');
    out.push_str(&planner::render_stats(stats));
    out
}

pub(crate) fn limit_text(limit: &planner::Limit) -> String {
    match limit {
        planner::Limit::Time => "time limit reached before an answer (raise --timeout)".into(),
        planner::Limit::Steps { max } => format!("no plan within {max} steps (raise --max-steps)"),
        planner::Limit::Memory { mb } => {
            format!("memory limit of {mb} MiB reached before an answer (raise --max-memory)")
        }
        planner::Limit::Cancelled => "cancelled".into(),
        planner::Limit::Work => {
            "the SAT engine's conflict budget ran out before a proof (try --engine graphplan)"
                .into()
        }
        planner::Limit::EngineFault => {
            "internal error: the engine's plan failed validation and was withheld".into()
        }
    }
}

fn to_json(
    db: &SourceDb,
    program: &Program,
    task: &Task,
    outcome: &Outcome,
    stats: &planner::Stats,
) -> Value {
    let stats_json = json!({
        "facts": stats.facts,
        "operators": stats.ops,
        "levels": stats.levels,
        "level_off": stats.level_off,
        "mutex_pairs": stats.mutex_pairs,
        "lower_bound": stats.lower_bound,
        "nodes": stats.nodes,
        "memo_hits": stats.memo_hits,
        "memo_size": stats.memo_size,
        "graph_bytes": stats.graph_bytes,
        "attempts": stats.attempts.iter().map(|(e, n)| json!({"engine": e.name(), "note": n})).collect::<Vec<_>>(),
        "phases_ms": stats.phases.iter().map(|(n, d)| json!({"phase": n, "ms": d.as_secs_f64() * 1000.0})).collect::<Vec<_>>(),
    });
    match outcome {
        Outcome::Solved {
            plan,
            engine,
            optimal,
            ..
        } => {
            let steps: Vec<Value> = plan
                .steps
                .iter()
                .map(|s| {
                    Value::Array(
                        s.iter()
                            .map(|&o| {
                                let op = task.op(o);
                                json!({
                                    "action": program.domain.action(op.action).name,
                                    "args": op.args.iter().map(|a| program.problem.object(*a).name.clone()).collect::<Vec<_>>(),
                                })
                            })
                            .collect(),
                    )
                })
                .collect();
            json!({"outcome": "solved", "engine": engine.name(), "optimal": optimal,
                   "n_steps": plan.steps.len(), "n_actions": plan.n_actions(), "steps": steps, "stats": stats_json})
        }
        Outcome::Unsolvable { why, .. } => {
            let d = planner::outcome_diagnostic(program, task, why);
            json!({"outcome": "unsolvable", "reason": planner::render_why(program, task, why),
                   "diagnostics": lang::render_json(db, &[d]), "stats": stats_json})
        }
        Outcome::LimitReached { limit, .. } => {
            json!({"outcome": "limit", "limit": limit_text(limit), "stats": stats_json})
        }
    }
}
