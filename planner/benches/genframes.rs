//! Criterion benchmarks over the genframes welding cells (`../shared/bench/genframes.py`):
//! K square frames, 4 corner goals each, one robot (so 8K serial steps), K = 1 … 250; and the
//! paper's experiment: one initial state (K = 25), the first N goals. Each iteration grounds
//! and solves with the default engine (Graphplan within a budget, then FF).
//! Run: `cargo bench -p planner --bench genframes`. The peer comparison is `compare.py`.

/// The test helpers: the prelude (the welding text and its attribute shapes) and the cells.
#[path = "../tests/support/mod.rs"]
mod support;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use planner::{Options, Outcome};
use std::time::Duration;

use support::frames_goals as frames;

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
