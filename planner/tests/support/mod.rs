//! Shared test helpers: compiling `.asm` text with the welding prelude, hand-built tasks,
//! and `check_plan`, the one function that turns a planning run into comparable text.
#![allow(dead_code)]

pub mod genframes;
pub mod random;

#[allow(unused_imports)] // not every test crate builds frames
pub use genframes::{frames, frames_goals};

use lang::model::{ActionId, ObjectId, PredId, Program};
use planner::{Fact, FactId, Operator, Options, Outcome, Task};

pub const WELDING: &str = include_str!("../../../stdlib/src/prelude/welding.asm");

/// The std::welding attribute table, included from stdlib's one copy (the planner cannot
/// depend on stdlib); its derive rules read these attributes.
pub const WELDING_ATTRS: &[lang::AttrRule] = {
    use lang::{AttrRule, AttrShape};
    include!("../../../stdlib/src/prelude/welding_attrs.rs.in")
};

pub fn preludes() -> [lang::Prelude; 1] {
    [lang::Prelude {
        path: "std::welding",
        text: WELDING,
        attrs: WELDING_ATTRS,
    }]
}

/// Compiles `.asm` text (with `use std::welding;` available); panics with the diagnostics.
pub fn compile(src: &str) -> Program {
    let mut db = lang::SourceDb::new();
    let file = db.add("test.asm", src);
    let c = lang::compile(&mut db, file, &preludes());
    match c.program {
        Some(p) => p,
        None => panic!("{}", lang::render_text(&db, &c.diagnostics, false)),
    }
}

pub fn example(name: &str) -> Program {
    let path = format!("{}/../examples/{name}.asm", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap();
    compile(&text)
}

/// Grounds and solves; a one-paragraph summary of the outcome.
pub fn check_plan_program(program: &Program, opts: &Options) -> String {
    let task = planner::ground(program).unwrap();
    let outcome = planner::solve(&task, opts);
    summary(program, &task, &outcome)
}

pub fn check_plan(src: &str) -> String {
    check_plan_program(&compile(src), &Options::default())
}

pub fn summary(program: &Program, task: &Task, outcome: &Outcome) -> String {
    match outcome {
        Outcome::Solved {
            plan,
            engine,
            optimal,
            ..
        } => {
            planner::validate(task, plan).unwrap();
            format!(
                "solved by {} in {} steps, {} actions{}\n{}",
                engine.name(),
                plan.steps.len(),
                plan.n_actions(),
                if *optimal { ", optimal" } else { "" },
                planner::render_plan(program, task, plan)
            )
        }
        Outcome::Unsolvable { why, .. } => {
            format!("no plan: {}", planner::render_why(program, task, why))
        }
        Outcome::LimitReached { limit, .. } => format!("limit: {limit:?}"),
    }
}

/// A task over propositional facts `0..n_facts`, built by hand.
pub struct TaskBuilder {
    pub task: Task,
}

impl TaskBuilder {
    pub fn new(n_facts: usize) -> TaskBuilder {
        TaskBuilder {
            task: Task {
                facts: (0..n_facts)
                    .map(|i| Fact {
                        pred: PredId(i as u32),
                        args: Vec::new(),
                        negated: false,
                    })
                    .collect(),
                ops: Vec::new(),
                init: Vec::new(),
                goal: Vec::new(),
                goal_src: Vec::new(),
                partial: false,
            },
        }
    }

    pub fn init(mut self, facts: &[u32]) -> Self {
        self.task.init = facts.iter().map(|&f| FactId(f)).collect();
        self
    }

    pub fn goal(mut self, facts: &[u32]) -> Self {
        self.task.goal = facts.iter().map(|&f| FactId(f)).collect();
        self
    }

    /// An operator; `res` are resource object ids it `uses`.
    pub fn op(mut self, pre: &[u32], add: &[u32], del: &[u32], res: &[u32]) -> Self {
        let ids = |v: &[u32]| {
            let mut v: Vec<FactId> = v.iter().map(|&f| FactId(f)).collect();
            v.sort();
            v.dedup();
            v
        };
        let add_v = ids(add);
        let del_v: Vec<FactId> = ids(del)
            .into_iter()
            .filter(|d| !add_v.contains(d))
            .collect();
        self.task.ops.push(Operator {
            action: ActionId(self.task.ops.len() as u32),
            args: Vec::new(),
            pre: ids(pre),
            add: add_v,
            del: del_v,
            resources: res.iter().map(|&r| ObjectId(r)).collect(),
        });
        self
    }

    pub fn build(self) -> Task {
        self.task
    }
}
