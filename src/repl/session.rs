//! The REPL's logic as a pure value: `Session::eval_line` takes one (possibly multi-line) input
//! and returns the text to show. No terminal here, so transcripts are tested directly.
//! Files are read only by `:load`/`:reload`, through the same pipeline as `asmplan check`.

use super::literal::{self, Call};
pub use super::planned::Planned;
use crate::app::codes;
use crate::app::state::{self, State};
use lang::model::{GroundLiteral, ObjectId, Program};
use lang::{Diagnostic, SourceDb};
use std::path::PathBuf;

/// What one input produced.
#[derive(Debug, Default)]
pub struct Reply {
    pub text: String,
    /// The user asked to leave.
    pub quit: bool,
}

impl Reply {
    pub(super) fn say(text: impl Into<String>) -> Reply {
        Reply {
            text: text.into(),
            quit: false,
        }
    }
}

pub struct Session {
    pub(super) db: SourceDb,
    pub(super) path: Option<PathBuf>,
    pub(super) program: Option<Program>,
    pub(super) state: State,
    pub(super) goal: Vec<GroundLiteral>,
    pub(super) planned: Option<Planned>,
    /// The last "no plan" explanation, for `:explain`.
    last_failure: Option<String>,
    pub(super) color: bool,
    lines: usize,
    pub(super) cancel: std::sync::Arc<std::sync::atomic::AtomicBool>,
    /// The exit code of the last `:load` that failed (the file on the command line must load).
    pub(super) failed_load: Option<u8>,
    /// The robot `:rhai` talks to; it keeps its state between inputs.
    pub(super) live_robot: Option<super::planned::LiveRobot>,
}

pub const COMMANDS: &[(&str, &str)] = &[
    (
        ":load FILE",
        "load a .asm file (its domain, objects, init and goal)",
    ),
    (":reload", "load the same file again"),
    (
        ":show domain|objects|state|goal|plan",
        "print part of the session",
    ),
    (":assert FACT, …", "make facts true in the current state"),
    (":retract FACT, …", "make facts false in the current state"),
    (
        ":goal LIT, …",
        "replace the goal (`!p(..)` for a negative goal)",
    ),
    (
        ":plan [--optimal] [--engine E]",
        "plan from the current state to the goal",
    ),
    (
        ":explain [ACTION(args)]",
        "why there is no plan, or why an action is not applicable",
    ),
    (
        ":step [N]",
        "apply the next N plan steps (default 1) to the state",
    ),
    (":back", "undo the last applied step"),
    (":lower", "print the plan as a Rhai robot program"),
    (
        ":run [--fault F]… [--replan[=N]]",
        "simulate the plan in the physics sandbox and report (faults and replanning as `asmplan run`)",
    ),
    (
        ":rhai EXPR",
        "evaluate Rhai against the live robot, e.g. pick_and_place(arm, tray, f1, tube1)",
    ),
    (":help", "this list"),
    (":quit", "leave (Ctrl-D too)"),
];

impl Session {
    pub fn new(color: bool) -> Session {
        Session {
            db: SourceDb::new(),
            path: None,
            program: None,
            state: State::new(),
            goal: Vec::new(),
            planned: None,
            last_failure: None,
            color,
            lines: 0,
            cancel: Default::default(),
            failed_load: None,
            live_robot: None,
        }
    }

    /// The flag a Ctrl-C handler sets to stop a long `:plan`.
    pub fn cancel_flag(&self) -> std::sync::Arc<std::sync::atomic::AtomicBool> {
        self.cancel.clone()
    }

    pub fn program(&self) -> Option<&Program> {
        self.program.as_ref()
    }

    /// Evaluate one input: a `:command`, facts (`p(a), q(b);` asserts them) or `.asm` items.
    pub fn eval_line(&mut self, input: &str) -> Reply {
        let line = input.trim();
        if line.is_empty() {
            return Reply::default();
        }
        self.lines += 1;
        let (cmd, rest) = match line.strip_prefix(':') {
            Some(c) => {
                let (c, r) = c.split_once(char::is_whitespace).unwrap_or((c, ""));
                (c, r.trim())
            }
            None if starts_item(line) => return self.eval_source(line),
            None => ("assert", line),
        };
        match cmd {
            "help" | "h" | "?" => Reply::say(help()),
            "quit" | "q" | "exit" => Reply {
                text: String::new(),
                quit: true,
            },
            "load" | "l" => self.load(PathBuf::from(rest)),
            "reload" | "r" => match self.path.clone() {
                Some(p) => self.load(p),
                None => Reply::say("nothing loaded yet: use :load FILE"),
            },
            "show" | "s" => self.show(rest),
            "assert" | "a" => self.change_facts(rest, true),
            "retract" => self.change_facts(rest, false),
            "goal" | "g" => self.set_goal(rest),
            "plan" | "p" => self.plan(rest),
            "explain" | "why" => self.explain(rest),
            "step" => self.step(rest),
            "back" | "b" => self.back(),
            "lower" => self.lower(),
            "run" => self.run(rest),
            "rhai" => self.rhai(rest),
            other => {
                let names = COMMANDS.iter().filter_map(|(c, _)| {
                    c.split_whitespace()
                        .next()
                        .map(|c| c.trim_start_matches(':'))
                });
                let hint = lang::suggest::closest(other, names)
                    .map_or(String::new(), |c| format!(" (did you mean :{c}?)"));
                Reply::say(format!(
                    "error: unknown command `:{other}`{hint}; :help lists them"
                ))
            }
        }
    }

    fn new_input(&mut self, text: &str) -> lang::FileId {
        self.db
            .add(format!("<repl:{}>", self.lines), text.to_string())
    }

    pub(super) fn render(&self, diags: &[Diagnostic]) -> String {
        lang::render::render_text(&self.db, diags, self.color)
    }

    fn need_program(&self) -> Result<&Program, Reply> {
        self.program.as_ref().ok_or_else(|| {
            Reply::say("no problem loaded: use :load FILE (or type a domain and problem)")
        })
    }

    /// Load the file named on the command line: `Err` with the exit code when it does not load.
    pub fn load_first(&mut self, path: PathBuf) -> Result<Reply, (Reply, u8)> {
        self.failed_load = None;
        let reply = self.load(path);
        match self.failed_load.take() {
            Some(code) => Err((reply, code)),
            None => Ok(reply),
        }
    }

    fn load(&mut self, path: PathBuf) -> Reply {
        if path.as_os_str().is_empty() {
            return Reply::say("usage: :load FILE");
        }
        let compiled = match crate::pipeline::read(&path) {
            Ok(source) => crate::app::input::compile(&crate::app::Input::Asm(source)),
            Err(e) => {
                self.failed_load = Some(e.exit_code());
                return Reply::say(format!("error: {e}"));
            }
        };
        let mut text = if compiled.diagnostics.is_empty() {
            String::new()
        } else {
            lang::render::render_text(&compiled.db, &compiled.diagnostics, self.color)
        };
        match compiled.program {
            Some(program) => {
                text.push_str(&format!(
                    "loaded {}: domain `{}`, problem `{}` ({} objects, {} facts, {} goals)",
                    path.display(),
                    program.domain.name,
                    program.problem.name,
                    program.problem.objects.len(),
                    program.problem.init.len(),
                    program.problem.goal.len()
                ));
                self.db = compiled.db;
                self.install(program);
                self.path = Some(path);
            }
            None => {
                self.failed_load = Some(crate::app::exit::INPUT);
                text.push_str("not loaded: the file has errors");
            }
        }
        Reply::say(text)
    }

    fn install(&mut self, program: Program) {
        self.state = state::initial(&program);
        self.goal = program.problem.goal.clone();
        self.program = Some(program);
        self.planned = None;
        self.last_failure = None;
        self.live_robot = None;
    }

    /// `.asm` items typed at the prompt: compiled like a file (with the preludes).
    fn eval_source(&mut self, text: &str) -> Reply {
        let file = self.new_input(text);
        let compiled = lang::compile(&mut self.db, file, stdlib::prelude_sources());
        let mut diags = compiled.diagnostics;
        if let Some(p) = &compiled.program {
            diags.extend(stdlib::check_do_blocks(p));
        }
        let mut out = if diags.is_empty() {
            String::new()
        } else {
            self.render(&diags)
        };
        match compiled.program {
            Some(program) if !lang::has_errors(&diags) => {
                out.push_str(&format!(
                    "problem `{}` of domain `{}` is now loaded",
                    program.problem.name, program.domain.name
                ));
                self.install(program);
                self.path = None;
            }
            _ => out.push_str("nothing changed: fix the errors above"),
        }
        Reply::say(out)
    }

    fn parse_literals(&mut self, text: &str) -> Result<Vec<GroundLiteral>, Reply> {
        if text.is_empty() {
            return Err(Reply::say(
                "expected facts, e.g. in(tube1, tray), empty(f1)",
            ));
        }
        let file = self.new_input(text);
        let program = self.need_program()?;
        let calls: Vec<Call> =
            literal::parse_calls(file, text).map_err(|d| Reply::say(self.render(&[*d])))?;
        let mut lits = Vec::new();
        let mut errors = Vec::new();
        for call in &calls {
            match literal::literal(program, call) {
                Ok(l) => lits.push(l),
                Err(d) => errors.push(*d),
            }
        }
        if errors.is_empty() {
            Ok(lits)
        } else {
            Err(Reply::say(self.render(&errors)))
        }
    }

    fn change_facts(&mut self, text: &str, assert: bool) -> Reply {
        let lits = match self.parse_literals(text) {
            Ok(l) => l,
            Err(r) => return r,
        };
        let Some(program) = &self.program else {
            return Reply::default();
        };
        let mut out = Vec::new();
        for lit in lits {
            let atom = (lit.atom.pred, lit.atom.args.clone());
            let name = program.fmt_atom(lit.atom.pred, &lit.atom.args);
            // `:assert !p(..)` retracts, `:retract !p(..)` asserts.
            let make_true = assert == lit.positive;
            let changed = if make_true {
                self.state.insert(atom)
            } else {
                self.state.remove(&atom)
            };
            out.push(match (make_true, changed) {
                (true, true) => format!("+ {name}"),
                (true, false) => format!("  {name} (already true)"),
                (false, true) => format!("- {name}"),
                (false, false) => format!("  {name} (already false)"),
            });
        }
        self.planned = None;
        Reply::say(out.join("\n"))
    }

    fn set_goal(&mut self, text: &str) -> Reply {
        match self.parse_literals(text) {
            Ok(lits) => {
                let n = lits.len();
                self.goal = lits;
                self.planned = None;
                Reply::say(format!(
                    "goal set: {n} literal{}",
                    if n == 1 { "" } else { "s" }
                ))
            }
            Err(r) => r,
        }
    }

    fn show(&self, what: &str) -> Reply {
        let program = match self.need_program() {
            Ok(p) => p,
            Err(r) => return r,
        };
        let text = match what {
            "domain" | "d" => super::show::domain(program),
            "objects" | "o" => super::show::objects(program),
            "state" | "" => super::show::state(program, &self.state, &self.goal),
            "goal" => super::show::goal(program, &self.goal, &self.state),
            "plan" => match &self.planned {
                Some(p) => super::show::plan(p),
                None => "no plan yet: use :plan".to_string(),
            },
            other => {
                format!("error: cannot show `{other}`: choose domain, objects, state, goal or plan")
            }
        };
        Reply::say(text)
    }

    fn step(&mut self, arg: &str) -> Reply {
        let n: usize = if arg.is_empty() {
            1
        } else {
            match arg.parse() {
                Ok(n) => n,
                Err(_) => return Reply::say(format!("error: `{arg}` is not a number of steps")),
            }
        };
        let Some(planned) = &mut self.planned else {
            return Reply::say("no plan yet: use :plan");
        };
        let mut out = Vec::new();
        for _ in 0..n {
            let i = planned.history.len();
            let Some(step) = planned.plan.steps.get(i) else {
                out.push("the plan is complete".to_string());
                break;
            };
            planned.history.push(self.state.clone());
            let mut names = Vec::new();
            for &op in step {
                let o = planned.task.op(op);
                let action = planned.program.domain.action(o.action);
                state::apply(action, &o.args, &mut self.state);
                names.push(planned.program.fmt_action(o.action, &o.args));
            }
            out.push(format!(
                "step {}/{}: {}",
                i + 1,
                planned.plan.steps.len(),
                names.join(", ")
            ));
        }
        if let Some(p) = &self.program {
            let unmet = super::show::unmet(p, &self.goal, &self.state);
            out.push(if unmet == 0 {
                "goal reached".to_string()
            } else {
                format!("{unmet} goal literal(s) still unmet")
            });
        }
        Reply::say(out.join("\n"))
    }

    fn back(&mut self) -> Reply {
        let Some(planned) = &mut self.planned else {
            return Reply::say("no plan yet: use :plan");
        };
        match planned.history.pop() {
            Some(s) => {
                self.state = s;
                Reply::say(format!("back before step {}", planned.history.len() + 1))
            }
            None => Reply::say("at the start of the plan"),
        }
    }

    fn explain(&mut self, arg: &str) -> Reply {
        if arg.is_empty() {
            return Reply::say(match &self.last_failure {
                Some(why) => why.clone(),
                None => "nothing to explain: the last :plan found a plan (or none was made); try :explain ACTION(args)".to_string(),
            });
        }
        let file = self.new_input(arg);
        let program = match self.need_program() {
            Ok(p) => p,
            Err(r) => return r,
        };
        let calls = match literal::parse_calls(file, arg) {
            Ok(c) => c,
            Err(d) => return Reply::say(self.render(&[*d])),
        };
        let mut out = Vec::new();
        for call in calls {
            let Some(aid) = program.domain.action_named(&call.name) else {
                let names = program.domain.actions.iter().map(|a| a.name.as_str());
                let mut d = Diagnostic::new(
                    codes::E0706,
                    format!("unknown action `{}`", call.name),
                    call.name_span,
                )
                .with_label("no such action");
                if let Some(h) =
                    lang::suggest::did_you_mean(lang::suggest::closest(&call.name, names))
                {
                    d = d.with_hint(h);
                }
                out.push(self.render(&[d]));
                continue;
            };
            let action = program.domain.action(aid);
            if action.params.len() != call.args.len() {
                out.push(format!(
                    "{} takes {} arguments, {} given",
                    action.name,
                    action.params.len(),
                    call.args.len()
                ));
                continue;
            }
            let args: Result<Vec<ObjectId>, Box<Diagnostic>> = call
                .args
                .iter()
                .map(|(n, s)| literal::object(program, n, *s))
                .collect();
            let args = match args {
                Ok(a) => a,
                Err(d) => {
                    out.push(self.render(&[*d]));
                    continue;
                }
            };
            let why = state::blockers(program, action, &args, &self.state);
            let name = program.fmt_action(aid, &args);
            if why.is_empty() {
                out.push(format!("{name} is applicable in the current state"));
            } else {
                out.push(format!("{name} is not applicable:"));
                out.extend(why.into_iter().map(|w| format!("  - {w}")));
            }
        }
        Reply::say(out.join("\n"))
    }

    pub(super) fn set_failure(&mut self, why: Option<String>) {
        self.last_failure = why;
    }
}

fn starts_item(line: &str) -> bool {
    ["domain", "problem", "use"].iter().any(|k| {
        line.strip_prefix(k)
            .is_some_and(|r| r.starts_with(char::is_whitespace))
    })
}

fn help() -> String {
    let width = COMMANDS.iter().map(|(c, _)| c.len()).max().unwrap_or(0);
    let mut s = String::from(
        "Type facts to assert them (`in(tube1, f1)`), `.asm` items to load them, or a command:\n",
    );
    for (c, d) in COMMANDS {
        s.push_str(&format!("  {c:width$}  {d}\n"));
    }
    s.push_str("Multi-line input continues while braces are open. Ctrl-C cancels a line or a long :plan; Ctrl-D leaves.");
    s
}
