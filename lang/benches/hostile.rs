//! The front end under hostile input: time and heap for inputs of each costly kind at 10×,
//! 100× and 1000× a base size: many errors on one line (text and JSON rendering), a long
//! one-line file (JSON positions), a deep subtype chain, a long subtype cycle, and a PDDL
//! problem of nothing but `)`. Each case is compile + render (text and JSON), as `asmplan
//! check` does. Before timing, one run per case prints its peak heap and output sizes (a
//! peak resident set, reset between cases), so a cost that grows faster than the input shows as a ratio.
//! Run: `cargo bench -p lang --bench hostile`.

use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use lang::SourceDb;

/// Resets the process's peak resident set (Linux: `5` into `/proc/self/clear_refs`).
fn reset_peak() -> bool {
    std::fs::write("/proc/self/clear_refs", "5").is_ok()
}

/// The process's peak and current resident set in KiB (`VmHWM`, `VmRSS`).
fn rss_kib() -> Option<(u64, u64)> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let field = |name: &str| {
        status
            .lines()
            .find_map(|l| l.strip_prefix(name))
            .and_then(|v| v.trim().trim_end_matches("kB").trim().parse().ok())
    };
    Some((field("VmHWM:")?, field("VmRSS:")?))
}

/// One kind of hostile input: a name and its text at a scale (1 = the base size).
struct Kind {
    name: &'static str,
    pddl: bool,
    make: fn(usize) -> String,
}

/// 20 errors per unit, all on one line.
fn one_line_errors(scale: usize) -> String {
    let mut s = String::from("domain d { type t; ");
    for _ in 0..20 * scale {
        s.push_str("pred 1; ");
    }
    s.push('}');
    s
}

/// 10 KB per unit on one line: an unknown type every ~110 bytes, comments between.
fn long_line(scale: usize) -> String {
    let mut s = String::from("domain d { type t; ");
    let pad = "x".repeat(90);
    while s.len() < 10_000 * scale {
        let i = s.len();
        s.push_str(&format!("pred p{i}(u); /*{pad}*/ "));
    }
    s.push('}');
    s
}

/// 40 types per unit, each the parent of the next.
fn type_chain(scale: usize) -> String {
    let n = 40 * scale;
    let mut s = String::from("domain d {\n    type t0;\n");
    for i in 1..n {
        s.push_str(&format!("    type t{i}: t{};\n", i - 1));
    }
    s.push_str(&format!(
        "    pred p(t0);\n    action A(x: t{}) {{ pre p(x); eff !p(x); }}\n}}\n",
        n - 1
    ));
    s.push_str(&format!(
        "problem q: d {{ objects {{ a: t{}; }} init {{ p(a); }} goal {{ !p(a); }} }}\n",
        n - 1
    ));
    s
}

/// 4 types per unit in one cycle.
fn type_cycle(scale: usize) -> String {
    let n = 4 * scale;
    let mut s = String::from("domain d {\n");
    for i in 0..n {
        s.push_str(&format!("    type c{i}: c{};\n", (i + 1) % n));
    }
    s.push_str("}\nproblem q: d { }\n");
    s
}

/// 100 `)` per unit as a PDDL problem.
fn pddl_closers(scale: usize) -> String {
    ")".repeat(100 * scale)
}

const KINDS: &[Kind] = &[
    Kind {
        name: "one_line_errors",
        pddl: false,
        make: one_line_errors,
    },
    Kind {
        name: "long_line",
        pddl: false,
        make: long_line,
    },
    Kind {
        name: "type_chain",
        pddl: false,
        make: type_chain,
    },
    Kind {
        name: "type_cycle",
        pddl: false,
        make: type_cycle,
    },
    Kind {
        name: "pddl_closers",
        pddl: true,
        make: pddl_closers,
    },
];

const SCALES: [usize; 3] = [10, 100, 1000];

const GRIPPER: &str = include_str!("../../tests/pddl/gripper/domain.pddl");

/// Compile and render as `asmplan check` and `check --json` do; the output sizes.
fn check(pddl: bool, text: &str) -> (usize, usize, usize) {
    let mut db = SourceDb::new();
    let diags = if pddl {
        let d = db.add("domain.pddl", GRIPPER);
        let p = db.add("problem.pddl", text);
        lang::pddl::read(&db, d, p).1
    } else {
        let file = db.add("hostile.asm", text);
        lang::compile(&mut db, file, &[]).diagnostics
    };
    let rendered = lang::render_text(&db, &diags, false);
    let json = lang::render_json(&db, &diags).to_string();
    (diags.len(), rendered.len(), json.len())
}

fn hostile(c: &mut Criterion) {
    eprintln!(
        "kind            scale  input B  diagnostics   text B     json B  peak RSS (+ over start)  one run"
    );
    for kind in KINDS {
        for scale in SCALES {
            let text = (kind.make)(scale);
            let reset = reset_peak();
            let start = rss_kib().map_or(0, |(_, now)| now);
            let started = Instant::now();
            let (n, text_len, json_len) = check(kind.pddl, &text);
            let took = started.elapsed();
            let peak = match (reset, rss_kib()) {
                (true, Some((peak, _))) => format!(
                    "{:>6.1} MiB (+{:.1})",
                    peak as f64 / 1024.0,
                    peak.saturating_sub(start) as f64 / 1024.0
                ),
                _ => "unknown".to_string(),
            };
            eprintln!(
                "{:<15} {:>5}× {:>8} {:>12} {:>8} {:>10} {:>24} {:>7.3} s",
                kind.name,
                scale,
                text.len(),
                n,
                text_len,
                json_len,
                peak,
                took.as_secs_f64()
            );
        }
    }
    let mut group = c.benchmark_group("hostile");
    group.sample_size(10);
    group.warm_up_time(Duration::from_millis(500));
    group.measurement_time(Duration::from_secs(2));
    for kind in KINDS {
        for scale in SCALES {
            let text = (kind.make)(scale);
            group.bench_with_input(BenchmarkId::new(kind.name, scale), &text, |b, text| {
                b.iter(|| check(kind.pddl, text))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, hostile);
criterion_main!(benches);
