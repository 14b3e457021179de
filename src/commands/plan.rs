//! `asmplan plan`: load a problem, ground it, solve it, print the steps, the bounds and the
//! statistics (or JSON), and optionally write the plan in IPC format. A spinner shows on a
//! terminal when planning takes over a second. Also the planner options every command shares:
//! the memory budget read from the machine, and the Ctrl-C handler that stops the planner.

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
    let task = match planner::ground_with(&program, &opts) {
        Ok(t) => t,
        Err(e) => return ground_failed(&e, &args.opts),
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
        format!(
            "{}\n",
            to_json(&db, &program, &task, &outcome, &stats, &args.opts)
        )
    } else {
        report_text(&db, &program, &task, &outcome, &stats, &args.opts, color)
    };
    // A closed pipe (`| head`) is not an error worth a panic.
    let _ = std::io::stdout().lock().write_all(text.as_bytes());
    match outcome {
        Outcome::Solved { .. } => exit::OK,
        Outcome::Unsolvable { .. } => exit::UNSOLVABLE,
        Outcome::LimitReached { .. } => exit::LIMIT,
    }
}

/// A grounding failure printed, as an exit code (a limit is 4, a model error 1).
pub(crate) fn ground_failed(e: &planner::GroundError, o: &PlanOpts) -> u8 {
    match e {
        planner::GroundError::TooLarge { .. } => {
            eprintln!("error: {e}");
            exit::LIMIT
        }
        planner::GroundError::Limit { limit, .. } => {
            eprintln!("error: {e}{}", raise_hint(limit, o));
            exit::LIMIT
        }
        planner::GroundError::BadModel(_) => {
            eprintln!("error: {e}");
            exit::INPUT
        }
    }
}

/// The memory budget when `--max-memory` is not given: half the machine's memory
/// (`MemTotal` in /proc/meminfo), else the planner's fallback. Documented in docs/cli.md.
pub fn default_memory_mb() -> usize {
    let total_kb = std::fs::read_to_string("/proc/meminfo").ok().and_then(|m| {
        m.lines()
            .find(|l| l.starts_with("MemTotal:"))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|v| v.parse::<usize>().ok())
    });
    match total_kb {
        Some(kb) if kb >= 2048 => kb / 1024 / 2,
        _ => planner::DEFAULT_MAX_MEMORY_MB,
    }
}

/// The flag raised by Ctrl-C. The handler is installed once, here in the root: the first
/// Ctrl-C asks the planner to stop (it does within 0.2 s and the command prints what it had,
/// exiting 4); if the process is still running a second later (it was past planning, e.g.
/// simulating), it exits 4 itself.
pub fn cancel_flag() -> Arc<AtomicBool> {
    static FLAG: std::sync::OnceLock<Arc<AtomicBool>> = std::sync::OnceLock::new();
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        let raised = flag.clone();
        // Another handler (the REPL's) may own Ctrl-C already; then it does the cancelling.
        let _ = ctrlc::set_handler(move || {
            raised.store(true, Ordering::SeqCst);
            std::thread::sleep(Duration::from_secs(1));
            eprintln!("error: cancelled");
            std::process::exit(i32::from(exit::LIMIT));
        });
        flag
    })
    .clone()
}

/// The planner's options from the command line; `Err` for values clap cannot reject.
pub fn options(o: &PlanOpts) -> Result<Options, String> {
    let timeout = match o.timeout {
        Some(s) if !(s.is_finite() && s > 0.0) => {
            return Err(format!(
                "--timeout must be a positive number of seconds, not {s}"
            ));
        }
        Some(s) if s > planner::MAX_TIMEOUT_SECS => {
            return Err(format!(
                "--timeout {s} is too large: at most {:e} seconds (about 31 years); leave it out for no limit",
                planner::MAX_TIMEOUT_SECS
            ));
        }
        Some(s) => Some(Duration::from_secs_f64(s)),
        None => None,
    };
    if o.max_memory == Some(0) {
        return Err("--max-memory must be at least 1 MiB".into());
    }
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
        max_memory_mb: Some(o.max_memory.unwrap_or_else(default_memory_mb)),
        cancel: Some(cancel_flag()),
        clock: planner::Clock::start(),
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
    o: &PlanOpts,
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
            eprint!("{}", lang::render_text(db, &[d], color));
            out.push_str(&format!(
                "no plan: {}\n",
                planner::render_why(program, task, why)
            ));
        }
        Outcome::LimitReached { limit, .. } => {
            eprintln!("error: {}", limit_report(limit, stats, o));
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

/// A limit in one line, without the statistics (the REPL's short form).
pub(crate) fn limit_text(limit: &planner::Limit) -> String {
    let stats = planner::Stats::default();
    let what = planner::limit_progress(limit, &stats);
    match limit {
        planner::Limit::Time { .. } => format!("{what} before an answer (raise --timeout)"),
        planner::Limit::Steps { .. } => format!("{what} (raise --max-steps)"),
        planner::Limit::Memory { .. } => format!("{what} (raise --max-memory)"),
        planner::Limit::Cancelled | planner::Limit::Work { .. } | planner::Limit::EngineFault => {
            what
        }
    }
}

/// A limit with how far the search got and how to raise it.
pub(crate) fn limit_report(limit: &planner::Limit, stats: &planner::Stats, o: &PlanOpts) -> String {
    format!(
        "{}{}",
        planner::limit_progress(limit, stats),
        raise_hint(limit, o)
    )
}

fn raise_hint(limit: &planner::Limit, o: &PlanOpts) -> &'static str {
    match limit {
        planner::Limit::Time { .. } => " (raise --timeout)",
        planner::Limit::Steps { .. } => " (raise --max-steps)",
        planner::Limit::Memory { .. } if o.max_memory.is_some() => " (raise --max-memory)",
        planner::Limit::Memory { .. } => {
            " (the default budget is half the machine's memory; --max-memory sets another)"
        }
        planner::Limit::Cancelled | planner::Limit::Work { .. } | planner::Limit::EngineFault => "",
    }
}

fn to_json(
    db: &SourceDb,
    program: &Program,
    task: &Task,
    outcome: &Outcome,
    stats: &planner::Stats,
    o: &PlanOpts,
) -> Value {
    let stats_json = json!({
        "facts": stats.facts,
        "operators": stats.ops,
        "levels": stats.levels,
        "level_off": stats.level_off,
        "mutex_pairs": stats.mutex_pairs,
        "lower_bound": stats.bounds.lower,
        "peak_bytes": stats.peak_bytes,
        "nodes": stats.nodes,
        "memo_hits": stats.memo_hits,
        "memo_size": stats.memo_size,
        "graph_bytes": stats.graph_bytes,
        "attempts": stats.attempts.iter().map(|(e, n)| json!({"engine": e.name(), "note": n})).collect::<Vec<_>>(),
        "phases_ms": stats.phases.iter().map(|(n, d)| json!({"phase": n, "ms": d.as_secs_f64() * 1000.0})).collect::<Vec<_>>(),
    });
    let b = &stats.bounds;
    let bounds = json!({"lower": b.lower, "lower_source": b.source.name(), "upper": b.upper, "met": b.met()});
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
            json!({"outcome": "solved", "engine": engine.name(), "optimal": optimal, "bounds": bounds,
                   "n_steps": plan.steps.len(), "n_actions": plan.n_actions(), "steps": steps, "stats": stats_json})
        }
        Outcome::Unsolvable { why, .. } => {
            let d = planner::outcome_diagnostic(program, task, why);
            json!({"outcome": "unsolvable", "reason": planner::render_why(program, task, why),
                   "diagnostics": lang::render_json(db, &[d]), "stats": stats_json})
        }
        Outcome::LimitReached { limit, .. } => {
            json!({"outcome": "limit", "limit": limit_report(limit, stats, o), "limit_kind": limit_kind(limit),
                   "bounds": bounds, "stats": stats_json})
        }
    }
}

fn limit_kind(limit: &planner::Limit) -> &'static str {
    match limit {
        planner::Limit::Time { .. } => "time",
        planner::Limit::Steps { .. } => "steps",
        planner::Limit::Memory { .. } => "memory",
        planner::Limit::Cancelled => "cancelled",
        planner::Limit::Work { .. } => "work",
        planner::Limit::EngineFault => "engine_fault",
    }
}
