//! Writes the SAT engine's formula for horizon K of a PDDL problem as DIMACS, so SAT solvers
//! can be measured on the planner's own formulas outside it (docs/benchmarks.md, "SAT engine").
//! Usage: `cargo run -p planner --example sat_cnf -- DOMAIN PROBLEM K [--no-mutex] > out.cnf`

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [domain, problem, k, rest @ ..] = args.as_slice() else {
        eprintln!("usage: sat_cnf DOMAIN PROBLEM K [--no-mutex]");
        return ExitCode::from(2);
    };
    let Ok(k) = k.parse::<usize>() else {
        eprintln!("K must be a number, not {k}");
        return ExitCode::from(2);
    };
    let mut db = lang::SourceDb::new();
    let mut add = |path: &str| match std::fs::read_to_string(path) {
        Ok(text) => Some(db.add(path.to_string(), text)),
        Err(e) => {
            eprintln!("{path}: {e}");
            None
        }
    };
    let (Some(d), Some(p)) = (add(domain), add(problem)) else {
        return ExitCode::from(2);
    };
    let Some(program) = lang::pddl::read(&db, d, p).0 else {
        eprintln!("the PDDL does not read cleanly (asmplan check says why)");
        return ExitCode::from(1);
    };
    let Ok(task) = planner::ground(&program) else {
        eprintln!("grounding failed");
        return ExitCode::from(1);
    };
    let with_mutexes = !rest.iter().any(|a| a == "--no-mutex");
    match planner::sat::dimacs(&task, k, with_mutexes) {
        Some((text, size)) => {
            eprintln!(
                "facts {} ops {} horizon {k}: {} vars, {} clauses, {} literals",
                task.facts.len(),
                task.ops.len(),
                size.vars,
                size.clauses,
                size.lits
            );
            print!("{text}");
            ExitCode::SUCCESS
        }
        None => {
            eprintln!("the planning graph does not reach horizon {k}");
            ExitCode::from(1)
        }
    }
}
