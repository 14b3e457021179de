//! Lowering a plan to a robot program: a readable Rhai script (header, scene declarations, one
//! function per action schema from its `do` block, object handles, the plan's steps with
//! barriers and per-robot tracks), its source map, and the scene. The only writer of Rhai text.
//! It reads the checked model and the grounded task; it never plans and never runs anything.

use crate::check::check_do_blocks;
use crate::engine::float_literal;
pub use crate::model_scene::{kind_of, scene_of};
use crate::names;
use crate::scene::{Handle, Kind, SceneSpec};
use crate::source_map::{SourceMap, body_lines};
use lang::model;
use lang::{Diagnostic, SourceDb};
use planner::{OpId, Plan, Task};

/// A lowered robot program.
#[derive(Clone, Debug)]
pub struct Program {
    /// The Rhai script; it declares its scene, so it runs on its own.
    pub script: String,
    /// Script line → plan step → op → action, for reporting runtime errors.
    pub source_map: SourceMap,
    /// The scene the script declares.
    pub scene: SceneSpec,
    /// The ops of each plan step in script order (grouped by track, plan order within one).
    pub steps: Vec<Vec<OpId>>,
}

/// What the header can say when the caller knows it.
#[derive(Clone, Copy, Debug, Default)]
pub struct LowerOptions<'a> {
    /// The `.asm` file the problem came from, as shown to the user.
    pub source_name: Option<&'a str>,
    /// The sources, to name `do` block lines (`std::welding:21`) in comments.
    pub sources: Option<&'a SourceDb>,
    /// The planner engine that found the plan (e.g. `graphplan`).
    pub planner: Option<&'a str>,
}

/// Why a plan could not be lowered.
#[derive(Clone, Debug, PartialEq)]
pub enum LowerError {
    /// A `do` block does not check (the diagnostics say where).
    DoBlocks(Vec<Diagnostic>),
    /// The plan does not fit the task or the program (an op or object out of range).
    BadPlan(String),
}

impl std::fmt::Display for LowerError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LowerError::DoBlocks(d) => {
                write!(f, "{} `do` block error(s); run `asmplan check`", d.len())
            }
            LowerError::BadPlan(m) => write!(f, "the plan does not fit the problem: {m}"),
        }
    }
}

impl std::error::Error for LowerError {}

/// Lower `plan` (of `task`, grounded from `program`) to a robot program.
///
/// ```
/// let mut db = lang::SourceDb::new();
/// let file = db.add("t.asm", "domain d { type robot; pred done(robot);
///     action Go(r: robot) { eff done(r); do { log(name(r)); } } }
///     problem p: d { objects { arm: robot; } goal { done(arm); } }");
/// let program = lang::compile(&mut db, file, &[]).program.unwrap();
/// let task = planner::ground(&program).unwrap();
/// let outcome = planner::solve(&task, &planner::Options::default());
/// let lowered = stdlib::lower(&program, &task, outcome.plan().unwrap()).unwrap();
/// assert!(lowered.script.contains("fn Go(r) {\n    log(name(r));\n}"));
/// assert!(lowered.script.contains("begin_step(1);\nGo(arm);\nend_step(1);"));
/// ```
pub fn lower(program: &model::Program, task: &Task, plan: &Plan) -> Result<Program, LowerError> {
    lower_with(program, task, plan, &LowerOptions::default())
}

/// `lower` with what the header and comments can name.
pub fn lower_with(
    program: &model::Program,
    task: &Task,
    plan: &Plan,
    opts: &LowerOptions,
) -> Result<Program, LowerError> {
    let errors: Vec<Diagnostic> = check_do_blocks(program)
        .into_iter()
        .filter(Diagnostic::is_error)
        .collect();
    if !errors.is_empty() {
        return Err(LowerError::DoBlocks(errors));
    }
    validate(program, task, plan)?;
    let scene = scene_of(program);
    let mut w = Writer::new(program, task, &scene, opts);
    let steps = w.write(plan);
    let script = w.out;
    let source_map = SourceMap::from_script(&script);
    Ok(Program {
        script,
        source_map,
        scene,
        steps,
    })
}

fn validate(program: &model::Program, task: &Task, plan: &Plan) -> Result<(), LowerError> {
    for (s, step) in plan.steps.iter().enumerate() {
        for &op in step {
            let o = task.ops.get(op.idx()).ok_or_else(|| {
                LowerError::BadPlan(format!(
                    "step {} names op #{} of {}",
                    s + 1,
                    op.0,
                    task.ops.len()
                ))
            })?;
            let action = program.domain.actions.get(o.action.idx()).ok_or_else(|| {
                LowerError::BadPlan(format!("op #{} names action #{}", op.0, o.action.0))
            })?;
            if o.args.len() != action.params.len() {
                return Err(LowerError::BadPlan(format!(
                    "op #{} gives {} arguments to `{}`, which has {}",
                    op.0,
                    o.args.len(),
                    action.name,
                    action.params.len()
                )));
            }
            if let Some(a) = o
                .args
                .iter()
                .find(|a| a.idx() >= program.problem.objects.len())
            {
                return Err(LowerError::BadPlan(format!(
                    "op #{} names object #{}",
                    op.0, a.0
                )));
            }
        }
    }
    Ok(())
}

fn str_lit(s: &str) -> String {
    format!("{s:?}")
}

struct Writer<'a> {
    program: &'a model::Program,
    task: &'a Task,
    scene: &'a SceneSpec,
    opts: &'a LowerOptions<'a>,
    out: String,
    fn_names: Vec<String>,
    vars: Vec<String>,
}

impl<'a> Writer<'a> {
    fn new(
        program: &'a model::Program,
        task: &'a Task,
        scene: &'a SceneSpec,
        opts: &'a LowerOptions<'a>,
    ) -> Writer<'a> {
        let reserved: Vec<&str> = crate::catalogue::CATALOGUE.iter().map(|f| f.name).collect();
        let fn_names = names::unique_identifiers(
            program.domain.actions.iter().map(|a| a.name.as_str()),
            &reserved,
        );
        let vars = names::unique_identifiers(
            program.problem.objects.iter().map(|o| o.name.as_str()),
            &reserved,
        );
        Writer {
            program,
            task,
            scene,
            opts,
            out: String::new(),
            fn_names,
            vars,
        }
    }

    fn line(&mut self, s: &str) {
        self.out.push_str(s);
        self.out.push('\n');
    }

    fn robots(&self) -> Vec<Handle> {
        (0..self.scene.objects.len())
            .map(|i| Handle(i as u32))
            .filter(|&h| self.scene.object(h).is_some_and(|o| o.kind == Kind::Robot))
            .collect()
    }

    fn write(&mut self, plan: &Plan) -> Vec<Vec<OpId>> {
        self.header(plan);
        self.scene_block();
        self.actions();
        self.objects();
        self.plan(plan)
    }

    fn header(&mut self, plan: &Plan) {
        let p = self.program;
        let from = self
            .opts
            .source_name
            .map(|s| format!(" from {s}"))
            .unwrap_or_default();
        self.line(&format!(
            "// Robot program for problem `{}` (domain `{}`), lowered by asmplan {}{from}.",
            p.problem.name,
            p.domain.name,
            env!("CARGO_PKG_VERSION")
        ));
        let by = self
            .opts
            .planner
            .map(|e| format!(", found by the {e} planner"))
            .unwrap_or_default();
        let robots: Vec<&str> = self.robots().iter().map(|&h| self.scene.name(h)).collect();
        let who = match robots.len() {
            0 => String::new(),
            1 => format!(" Robot: {}.", robots[0]),
            _ => format!(" Robots: {} (one track each per step).", robots.join(", ")),
        };
        self.line(&format!(
            "// Plan: {} step{}, {} action{}{by}.{who}",
            plan.steps.len(),
            if plan.steps.len() == 1 { "" } else { "s" },
            plan.n_actions(),
            if plan.n_actions() == 1 { "" } else { "s" }
        ));
        self.line("// Engine: asmplan's sandboxed Rhai (no files, modules or eval); the robot API is docs/robot-api.md.");
        self.line("// Run it with `asmplan exec FILE.rhai --dry-run`. Change the .asm file and lower again rather than edit this.");
        self.line("");
    }

    fn scene_block(&mut self) {
        self.line(
            "// ---- scene: the cell this program was lowered for (read by `asmplan exec`) ----",
        );
        for o in &self.scene.objects {
            let attrs: Vec<String> = o
                .attrs
                .iter()
                .map(|(k, v)| {
                    let key = if names::is_identifier(k) {
                        k.clone()
                    } else {
                        str_lit(k)
                    };
                    let val = match v.as_slice() {
                        [x] => float_literal(*x),
                        xs => format!(
                            "[{}]",
                            xs.iter()
                                .map(|x| float_literal(*x))
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    };
                    format!("{key}: {val}")
                })
                .collect();
            let line = format!(
                "scene_object({}, {}, {}, #{{{}}});",
                str_lit(&o.name),
                str_lit(&o.type_name),
                str_lit(o.kind.as_str()),
                attrs.join(", ")
            );
            self.line(&line);
        }
        for (f, list) in [
            ("scene_init", &self.scene.init),
            ("scene_goal", &self.scene.goals),
        ] {
            for fact in list.iter() {
                let args: Vec<String> = fact
                    .args
                    .iter()
                    .map(|&h| str_lit(self.scene.name(h)))
                    .collect();
                let line = format!("{f}({}, [{}]);", str_lit(&fact.pred), args.join(", "));
                self.out.push_str(&line);
                self.out.push('\n');
            }
        }
        self.line("");
    }

    fn actions(&mut self) {
        self.line("// ---- actions: one function per action schema, from its `do` block ----");
        for (i, action) in self.program.domain.actions.iter().enumerate() {
            self.line("");
            let sig: Vec<String> = action
                .params
                .iter()
                .map(|p| {
                    let ty = self
                        .program
                        .domain
                        .types
                        .get(p.ty.idx())
                        .map_or("?", |t| t.name.as_str());
                    format!("{}: {ty}", p.name)
                })
                .collect();
            let params: Vec<String> = action
                .params
                .iter()
                .map(|p| names::identifier(&p.name))
                .collect();
            let head = format!("// {}({})", action.name, sig.join(", "));
            match &action.body {
                Some(body) => {
                    let (first, lines) = body_lines(body);
                    let at = self
                        .opts
                        .sources
                        .map(|db| {
                            let (line, _) = db.line_col(body.span.file, body.span.start);
                            let skipped = body.text.lines().take(first).count();
                            format!(" at {}:{}", db.name(body.span.file), line + skipped)
                        })
                        .unwrap_or_default();
                    self.line(&format!("{head} — its do block{at}"));
                    self.line(&format!(
                        "fn {}({}) {{",
                        self.fn_names[i],
                        params.join(", ")
                    ));
                    for l in lines {
                        if l.is_empty() {
                            self.line("");
                        } else {
                            self.line(&format!("    {l}"));
                        }
                    }
                    self.line("}");
                }
                None => {
                    self.line(&format!(
                        "{head} — no do block: the default logs the action"
                    ));
                    self.line(&format!(
                        "fn {}({}) {{",
                        self.fn_names[i],
                        params.join(", ")
                    ));
                    let shown: Vec<String> = params.iter().map(|p| format!("${{{p}}}")).collect();
                    self.line(&format!(
                        "    log(`{}({})`);",
                        action.name,
                        shown.join(", ")
                    ));
                    self.line("}");
                }
            }
        }
        self.line("");
    }

    fn objects(&mut self) {
        self.line("// ---- objects ----");
        for (i, o) in self.program.problem.objects.iter().enumerate() {
            let line = format!("let {} = object({});", self.vars[i], str_lit(&o.name));
            self.line(&line);
        }
        self.line("");
    }

    /// The robot whose track an op belongs to: its first `uses` robot, else its first robot.
    fn track_of(&self, op: OpId) -> Option<Handle> {
        let o = self.task.ops.get(op.idx())?;
        let action = self.program.domain.actions.get(o.action.idx())?;
        let is_robot = |a: &model::ObjectId| {
            self.scene
                .object(Handle(a.0))
                .is_some_and(|x| x.kind == Kind::Robot)
        };
        let uses = action
            .uses
            .iter()
            .filter_map(|&u| o.args.get(u as usize))
            .find(|a| is_robot(a));
        uses.or_else(|| o.args.iter().find(|a| is_robot(a)))
            .map(|a| Handle(a.0))
    }

    fn call(&self, op: OpId) -> String {
        let Some(o) = self.task.ops.get(op.idx()) else {
            return String::new();
        };
        let args: Vec<&str> = o.args.iter().map(|a| self.vars[a.idx()].as_str()).collect();
        format!("{}({});", self.fn_names[o.action.idx()], args.join(", "))
    }

    fn plan(&mut self, plan: &Plan) -> Vec<Vec<OpId>> {
        let n = plan.steps.len();
        self.line(&format!(
            "// ---- plan: {n} step{} ----",
            if n == 1 { "" } else { "s" }
        ));
        let multi = self.robots().len() > 1;
        let mut all = Vec::new();
        for (s, step) in plan.steps.iter().enumerate() {
            let mut ops: Vec<(Option<Handle>, OpId)> =
                step.iter().map(|&op| (self.track_of(op), op)).collect();
            if multi {
                // Ops without a robot first, then each robot's track in scene order.
                ops.sort_by_key(|(t, _)| t.map_or(0, |h| h.0 as u64 + 1));
            }
            self.line("");
            let shown: Vec<String> = ops
                .iter()
                .filter_map(|(_, op)| self.task.ops.get(op.idx()))
                .map(|o| self.program.fmt_action(o.action, &o.args))
                .collect();
            let tracks = {
                let mut t: Vec<Handle> = ops.iter().filter_map(|(t, _)| *t).collect();
                t.dedup();
                t
            };
            let conc = if multi && tracks.len() > 1 {
                format!(" ({} tracks, may run concurrently)", tracks.len())
            } else {
                String::new()
            };
            self.line(&format!(
                "// step {} of {n}{conc}: {}",
                s + 1,
                shown.join(", ")
            ));
            self.line(&format!("begin_step({});", s + 1));
            let mut current: Option<Handle> = None;
            for &(t, op) in &ops {
                if multi && t.is_some() && t != current {
                    current = t;
                    let v = t.map_or("", |h| self.vars[h.idx()].as_str()).to_string();
                    self.line(&format!("track({v});"));
                }
                let c = self.call(op);
                self.line(&c);
            }
            self.line(&format!("end_step({});", s + 1));
            all.push(ops.into_iter().map(|(_, op)| op).collect());
        }
        all
    }
}
