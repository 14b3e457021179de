//! Helpers: compile `.asm` text with the preludes, plan it, lower it, replay it.

use lang::SourceDb;
use lang::model::Program;
use planner::{Plan, Task};
use stdlib::{Handle, Kind, LowerOptions, RecordingRobot, SceneFact, SceneObject, SceneSpec};

/// The repository root.
pub fn root() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

pub fn bless() -> bool {
    std::env::var_os("UPDATE_EXPECT").is_some_and(|v| !v.is_empty())
}

/// Compile `src` (named `name`) with the preludes; panics with the diagnostics on errors.
pub fn compile_named(name: &str, src: &str) -> (SourceDb, Program) {
    let mut db = SourceDb::new();
    let file = db.add(name, src);
    let c = lang::compile(&mut db, file, stdlib::prelude_sources());
    match c.program {
        Some(p) => (db, p),
        None => panic!(
            "{name} does not compile:\n{}",
            lang::render_text(&db, &c.diagnostics, false)
        ),
    }
}

pub fn compile(src: &str) -> (SourceDb, Program) {
    compile_named("test.asm", src)
}

/// Compile without panicking; for programs whose `do` blocks are wrong.
pub fn compile_any(src: &str) -> (SourceDb, Option<Program>, Vec<lang::Diagnostic>) {
    let mut db = SourceDb::new();
    let file = db.add("test.asm", src);
    let c = lang::compile(&mut db, file, stdlib::prelude_sources());
    (db, c.program, c.diagnostics)
}

pub fn plan(program: &Program) -> (Task, Plan, &'static str) {
    let task = planner::ground(program).expect("grounds");
    match planner::solve(&task, &planner::Options::default()) {
        planner::Outcome::Solved { plan, engine, .. } => (task, plan, engine.name()),
        other @ (planner::Outcome::Unsolvable { .. } | planner::Outcome::LimitReached { .. }) => {
            panic!("no plan: {other:?}")
        }
    }
}

/// Lower `src` with its file name in the header.
pub fn lower_src(name: &str, src: &str) -> (SourceDb, Program, Task, Plan, stdlib::Program) {
    let (db, program) = compile_named(name, src);
    let (task, plan, engine) = plan(&program);
    let opts = LowerOptions {
        source_name: Some(name),
        sources: Some(&db),
        planner: Some(engine),
    };
    let lowered = stdlib::lower_with(&program, &task, &plan, &opts).expect("lowers");
    (db, program, task, plan, lowered)
}

/// Run a script against a fresh recording robot of `scene`.
pub fn replay(
    script: &str,
    scene: &SceneSpec,
) -> (
    RecordingRobot,
    Result<stdlib::RunSummary, stdlib::RuntimeError>,
) {
    let mut robot = RecordingRobot::new(scene);
    let r = stdlib::run(script, &mut robot, scene, &stdlib::Limits::default());
    (robot, r)
}

/// A small cell by hand: arm, tray, fasteners f1 f2, tubes t1 t2 in the tray, all reachable.
pub fn cell() -> SceneSpec {
    let obj = |name: &str, ty: &str, kind: Kind, attrs: Vec<(&str, Vec<f64>)>| SceneObject {
        name: name.into(),
        type_name: ty.into(),
        kind,
        attrs: attrs.into_iter().map(|(k, v)| (k.to_string(), v)).collect(),
    };
    let objects = vec![
        obj(
            "arm",
            "robot",
            Kind::Robot,
            vec![("base", vec![0.0, -450.0]), ("reach", vec![900.0])],
        ),
        obj(
            "tray",
            "container",
            Kind::Container,
            vec![("at", vec![-400.0, 250.0])],
        ),
        obj(
            "f1",
            "fastener",
            Kind::Fastener,
            vec![("at", vec![0.0, 0.0]), ("angle", vec![0.0])],
        ),
        obj(
            "f2",
            "fastener",
            Kind::Fastener,
            vec![("at", vec![150.0, 0.0]), ("angle", vec![90.0])],
        ),
        obj(
            "t1",
            "tube",
            Kind::Tube,
            vec![("length", vec![300.0]), ("diameter", vec![25.0])],
        ),
        obj(
            "t2",
            "tube",
            Kind::Tube,
            vec![("length", vec![300.0]), ("diameter", vec![25.0])],
        ),
    ];
    let f = |pred: &str, args: &[u32]| SceneFact {
        pred: pred.into(),
        args: args.iter().map(|&i| Handle(i)).collect(),
    };
    SceneSpec {
        objects,
        init: vec![
            f("in", &[4, 1]),
            f("in", &[5, 1]),
            f("reach", &[0, 1]),
            f("reach", &[0, 2]),
            f("reach", &[0, 3]),
        ],
        goals: vec![f("corner90", &[4, 5])],
    }
}

/// `let NAME = object("NAME");` for every object of the hand-made cell.
pub const CELL_LETS: &str = "let arm = object(\"arm\"); let tray = object(\"tray\"); \
    let f1 = object(\"f1\"); let f2 = object(\"f2\"); let t1 = object(\"t1\"); let t2 = object(\"t2\");\n";
