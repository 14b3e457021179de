//! Criterion benchmarks over the genframes welding cells (`../shared/bench/genframes.py`):
//! K square frames, 4 corner goals each, one robot (so 8K serial steps), K = 1 … 250; and the
//! paper's experiment: one initial state (K = 25), the first N goals. Each iteration grounds
//! and solves with the default engine (Graphplan within a budget, then FF).
//! Run: `cargo bench -p planner --bench genframes`. The peer comparison is `compare.py`.

/// The test helpers' prelude (the welding text and its attribute shapes).
#[path = "../tests/support/mod.rs"]
mod support;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use planner::{Options, Outcome};
use std::time::Duration;

/// The `.asm` text genframes.py writes for K frames and the first `goals` goals.
fn frames(k: usize, goals: Option<usize>) -> String {
    let mut objs = vec![
        "arm0: robot { base: [0, -450], reach: 100000 };".to_string(),
        "tray0: container { at: [-350, 400] };".to_string(),
    ];
    let mut init = vec!["reach(arm0, tray0)".to_string()];
    let mut goal = Vec::new();
    // genframes.py's geometry: the welding prelude's derive rules read it.
    let sides = [
        ("b", -12.5, -150.0, 0),
        ("r", 150.0, -12.5, 90),
        ("t", 12.5, 150.0, 0),
        ("l", -150.0, 12.5, 90),
    ];
    for i in 0..k {
        let cx = i as f64 * 400.0;
        for (s, dx, dy, angle) in sides {
            objs.push(format!(
                "f{i}{s}: fastener {{ at: [{}, {dy}], angle: {angle} }}; t{i}{s}: tube {{ length: 300, diameter: 25 }};",
                cx + dx
            ));
            init.push(format!(
                "in(t{i}{s}, tray0), empty(f{i}{s}), reach(arm0, f{i}{s})"
            ));
        }
        for j in 0..4 {
            let (a, b) = (sides[j].0, sides[(j + 1) % 4].0);
            init.push(format!("corner90_at(f{i}{a}, f{i}{b})"));
            goal.push(format!("corner90(t{i}{a}, t{i}{b})"));
        }
    }
    if let Some(n) = goals {
        goal.truncate(n);
    }
    format!(
        "use std::welding;\nproblem p: welding {{\n objects {{ {} }}\n init {{ {}; }}\n goal {{ {}; }}\n}}\n",
        objs.join(" "),
        init.join(", "),
        goal.join(", ")
    )
}

fn program(src: &str) -> lang::model::Program {
    let preludes = support::preludes();
    let mut db = lang::SourceDb::new();
    let file = db.add("bench.asm", src);
    match lang::compile(&mut db, file, &preludes).program {
        Some(p) => p,
        None => panic!("genframes text does not compile"),
    }
}

fn plan_once(p: &lang::model::Program) -> usize {
    let task = planner::ground(p).expect("grounds");
    match planner::solve(&task, &Options::default()) {
        Outcome::Solved { plan, .. } => plan.n_actions(),
        other @ (Outcome::Unsolvable { .. } | Outcome::LimitReached { .. }) => panic!("{other:?}"),
    }
}

fn by_frames(c: &mut Criterion) {
    let mut g = c.benchmark_group("frames");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    for k in [1usize, 3, 10, 25, 100, 250] {
        let p = program(&frames(k, None));
        g.bench_with_input(BenchmarkId::from_parameter(k), &p, |b, p| {
            b.iter(|| plan_once(p))
        });
    }
    g.finish();
}

fn by_goals(c: &mut Criterion) {
    let mut g = c.benchmark_group("goals-of-frames-25");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    for n in [4usize, 10, 20, 40, 100] {
        let p = program(&frames(25, Some(n)));
        g.bench_with_input(BenchmarkId::from_parameter(n), &p, |b, p| {
            b.iter(|| plan_once(p))
        });
    }
    g.finish();
}

criterion_group!(benches, by_frames, by_goals);
criterion_main!(benches);
