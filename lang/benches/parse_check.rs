//! Parse + check of a 10,000-goal problem (2,500 square frames, `genframes.py 2500`).
//! The problem is generated at bench time into Cargo's target tmp dir by
//! `../shared/bench/genframes.py` (a Rust port of it is the fallback when python3 or the
//! script is missing). Run: `cargo bench -p lang --bench parse_check`.

use std::path::{Path, PathBuf};
use std::process::Command;

use criterion::{Criterion, criterion_group, criterion_main};
use lang::{AttrRule, AttrShape, Prelude, SourceDb};

const WELDING_ATTRS: &[AttrRule] = &[
    AttrRule {
        ty: "robot",
        name: "base",
        shape: AttrShape::List(2),
        doc: "",
    },
    AttrRule {
        ty: "robot",
        name: "reach",
        shape: AttrShape::Number,
        doc: "",
    },
    AttrRule {
        ty: "container",
        name: "at",
        shape: AttrShape::List(2),
        doc: "",
    },
    AttrRule {
        ty: "fastener",
        name: "at",
        shape: AttrShape::List(2),
        doc: "",
    },
    AttrRule {
        ty: "fastener",
        name: "angle",
        shape: AttrShape::Number,
        doc: "",
    },
    AttrRule {
        ty: "tube",
        name: "length",
        shape: AttrShape::Number,
        doc: "",
    },
    AttrRule {
        ty: "tube",
        name: "diameter",
        shape: AttrShape::Number,
        doc: "",
    },
];

const WELDING: Prelude = Prelude {
    path: "std::welding",
    text: include_str!("../../stdlib/src/prelude/welding.asm"),
    attrs: WELDING_ATTRS,
};

/// The text of `frames-2500.asm`.
fn frames_source() -> String {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("genframes");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../shared/bench/genframes.py");
    let generated = Command::new("python3")
        .arg(&script)
        .arg("2500")
        .arg(&dir)
        .output()
        .is_ok_and(|o| o.status.success());
    if generated && let Ok(text) = std::fs::read_to_string(dir.join("frames-2500.asm")) {
        return text;
    }
    eprintln!("genframes.py unavailable: using the built-in port");
    frames_port(2500)
}

/// The planner tests' port of `genframes.py` (one copy, included by path: lang cannot depend on
/// the planner's test helpers, and the port needs nothing but `format!`).
#[path = "../../planner/tests/support/genframes.rs"]
mod genframes;

/// The same problem as `genframes.py K` with one robot.
fn frames_port(k: usize) -> String {
    genframes::frames(k)
}

fn parse_check(c: &mut Criterion) {
    let text = frames_source();
    {
        let mut db = SourceDb::new();
        let file = db.add("frames-2500.asm", text.clone());
        let compiled = lang::compile(&mut db, file, &[WELDING]);
        let program = compiled.program.expect("the generated problem checks");
        assert_eq!(program.problem.goal.len(), 10_000);
    }
    let mut group = c.benchmark_group("lang");
    group.sample_size(10);
    group.bench_function("parse_check_frames_2500", |b| {
        b.iter(|| {
            let mut db = SourceDb::new();
            let file = db.add("frames-2500.asm", text.clone());
            let compiled = lang::compile(&mut db, file, &[WELDING]);
            assert!(compiled.program.is_some());
        })
    });
    group.finish();
}

criterion_group!(benches, parse_check);
criterion_main!(benches);
