//! Plans one `.asm` file with the welding prelude (or a PDDL domain and problem) and prints
//! the outcome and timings:
//! `cargo run -p planner --release --example solve_asm -- (FILE.asm | DOMAIN PROBLEM) [auto|graphplan|ff|bfs|sat] [--optimal]`;
//! WORK_IMPROVE, WORK_SAT and WORK_POSTPROCESS override the work budgets.
//! A developer's tool for profiling the planner without the CLI.

/// The test helpers' prelude (the welding text and its attribute shapes).
#[path = "../tests/support/mod.rs"]
mod support;

use planner::{Engine, Options, Outcome};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(path) = args.first() else {
        eprintln!("usage: solve_asm FILE [auto|graphplan|ff|bfs] [--optimal]");
        std::process::exit(2);
    };
    let pddl = path.ends_with(".pddl");
    let engine = match args.get(if pddl { 2 } else { 1 }).map(String::as_str) {
        Some("graphplan") => Engine::Graphplan,
        Some("ff") => Engine::Ff,
        Some("bfs") => Engine::Bfs,
        Some("sat") => Engine::Sat,
        _ => Engine::Auto,
    };
    let optimal = args.iter().any(|a| a == "--optimal");
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let preludes = support::preludes();
    let t0 = Instant::now();
    let mut db = lang::SourceDb::new();
    let file = db.add(path.clone(), text);
    let (program, diagnostics) = if pddl {
        let Some(prob) = args.get(1) else {
            eprintln!("a PDDL domain needs its problem");
            std::process::exit(2);
        };
        let ptext = std::fs::read_to_string(prob).unwrap_or_else(|e| panic!("{prob}: {e}"));
        let pfile = db.add(prob.clone(), ptext);
        lang::pddl::read(&db, file, pfile)
    } else {
        let c = lang::compile(&mut db, file, &preludes);
        (c.program, c.diagnostics)
    };
    let Some(program) = program else {
        eprint!("{}", lang::render_text(&db, &diagnostics, false));
        std::process::exit(1);
    };
    // Work budgets from the environment, for calibrating them (docs/benchmarks.md).
    let mut work = planner::WorkBudgets::default();
    let env = |name: &str| std::env::var(name).ok().and_then(|v| v.parse::<u64>().ok());
    if let Some(n) = env("WORK_IMPROVE") {
        work.improve = n;
    }
    if let Some(n) = env("WORK_SAT") {
        work.sat_conflicts = n;
    }
    if let Some(n) = env("WORK_POSTPROCESS") {
        work.postprocess = n;
    }
    let t1 = Instant::now();
    let task = planner::ground(&program).unwrap_or_else(|e| panic!("{e}"));
    let t2 = Instant::now();
    let outcome = planner::solve(
        &task,
        &Options {
            engine,
            optimal,
            work,
            ..Options::default()
        },
    );
    let t3 = Instant::now();
    match &outcome {
        Outcome::Solved {
            plan,
            engine,
            optimal,
            ..
        } => println!(
            "solved by {} in {} steps ({} actions), optimal: {optimal}",
            engine.name(),
            plan.steps.len(),
            plan.n_actions()
        ),
        Outcome::Unsolvable { why, .. } => {
            println!("no plan: {}", planner::render_why(&program, &task, why))
        }
        Outcome::LimitReached { limit, .. } => println!("limit: {limit:?}"),
    }
    print!("{}", planner::render_stats(outcome.stats()));
    println!(
        "compile {:.1} ms, ground {:.1} ms, solve {:.1} ms",
        (t1 - t0).as_secs_f64() * 1e3,
        (t2 - t1).as_secs_f64() * 1e3,
        (t3 - t2).as_secs_f64() * 1e3
    );
}
