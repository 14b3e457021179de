//! The REPL commands that call the heavy stages, all through the application layer:
//! `:plan` (`app::plan`, its flags parsed by the CLI's own clap definitions), `:lower`
//! (`app::lower`), `:run` (`app::run`) and `:rhai` (the sandboxed runtime against a live robot).

use super::planned::{LiveRobot, Planned};
use super::session::{Reply, Session};
use crate::app::{self, Failure, state};
use clap::Parser;

/// `:plan`'s flags: the same definitions as `asmplan plan`'s.
#[derive(Parser, Debug)]
#[command(name = ":plan", no_binary_name = true, disable_version_flag = true)]
struct PlanLine {
    #[command(flatten)]
    opts: crate::cli::PlanOpts,
}

impl Session {
    pub(super) fn plan(&mut self, args: &str) -> Reply {
        let Some(base) = self.program.clone() else {
            return Reply::say("no problem loaded: use :load FILE");
        };
        let line = match PlanLine::try_parse_from(args.split_whitespace()) {
            Ok(l) => l,
            Err(e) => return Reply::say(e.render().to_string().trim_end().to_string()),
        };
        let mut opts = line.opts.to_app();
        opts.cancel = Some(self.cancel.clone());
        let popts = match opts.to_planner() {
            Ok(o) => o,
            Err(f) => return Reply::say(format!("error: {f}")),
        };
        let mut program = state::with_state(&base, &self.state);
        program.problem.goal = self.goal.clone();
        let loaded = app::input::Loaded {
            db: self.db.clone(),
            program,
            warnings: Vec::new(),
        };
        let report = match app::plan::plan_loaded(loaded, &opts, &popts, &app::Quiet) {
            Ok(r) => r,
            Err(f) => return Reply::say(format!("error: {f}")),
        };
        self.planned = None;
        let program = report.loaded.program;
        let task = report.task;
        match report.outcome {
            planner::Outcome::Solved {
                plan,
                engine,
                optimal,
                stats,
            } => {
                let n = plan.steps.len();
                let summary = format!(
                    "plan: {n} step{}, {} action{} ({}{}) in {:.1} ms",
                    if n == 1 { "" } else { "s" },
                    plan.n_actions(),
                    if plan.n_actions() == 1 { "" } else { "s" },
                    engine.name(),
                    if optimal {
                        ", step count proven optimal"
                    } else {
                        ""
                    },
                    stats.total_time().as_secs_f64() * 1e3
                );
                let text = format!(
                    "{summary}\n{}",
                    planner::render_plan(&program, &task, &plan).trim_end()
                );
                self.set_failure(None);
                self.planned = Some(Planned {
                    task,
                    plan,
                    program,
                    history: Vec::new(),
                    summary,
                });
                Reply::say(text)
            }
            planner::Outcome::Unsolvable { why, .. } => {
                let reason = planner::render_why(&program, &task, &why);
                self.set_failure(Some(format!("no plan: {reason}")));
                Reply::say(format!(
                    "no plan: {reason}\n(:explain repeats this; :explain ACTION(args) tests one action)"
                ))
            }
            planner::Outcome::LimitReached { limit, .. } => {
                let text = format!("stopped: {}", app::plan::limit_text(&limit));
                self.set_failure(Some(text.clone()));
                Reply::say(text)
            }
        }
    }

    /// The plan of `:plan` lowered through `app::lower`.
    fn lowered(&self) -> Result<app::lower::Lowered, Reply> {
        let Some(p) = &self.planned else {
            return Err(Reply::say("no plan yet: use :plan"));
        };
        let solved = app::plan::Solved {
            loaded: app::input::Loaded {
                db: self.db.clone(),
                program: p.program.clone(),
                warnings: Vec::new(),
            },
            task: p.task.clone(),
            plan: p.plan.clone(),
            source: "repl".into(),
            optimal: false,
            stats: planner::Stats::default(),
        };
        app::lower::lower_solved(solved, &app::Quiet).map_err(|f| self.failure_reply(&f))
    }

    fn failure_reply(&self, f: &Failure) -> Reply {
        Reply::say(f.render_text(self.color, None).trim_end().to_string())
    }

    pub(super) fn lower(&mut self) -> Reply {
        match self.lowered() {
            Ok(l) => Reply::say(l.program.script.trim_end().to_string()),
            Err(r) => r,
        }
    }

    pub(super) fn run(&mut self, rest: &str) -> Reply {
        let (faults, replan) = match run_flags(rest) {
            Ok(x) => x,
            Err(e) => return Reply::say(e),
        };
        let lowered = match self.lowered() {
            Ok(p) => p,
            Err(r) => return r,
        };
        let name = self
            .path
            .as_ref()
            .map_or("<repl>".to_string(), |p| p.display().to_string());
        let ran = match replan {
            Some(n) => app::run::simulate_replanning(
                lowered,
                &name,
                &faults,
                n,
                &app::PlanOptions::default(),
                &app::Quiet,
            ),
            None => app::run::simulate(lowered, &name, &faults, &app::Quiet),
        };
        match ran {
            Ok(ran) => {
                let verdict = if ran.report.all_verified() {
                    "all joints verified".to_string()
                } else {
                    match ran.failure() {
                        Some(Failure::Exec { message, .. }) if ran.replan.is_some() => message,
                        _ => "execution did not verify every joint".to_string(),
                    }
                };
                let log = ran.replan.as_ref().map_or(String::new(), |l| l.text());
                Reply::say(format!(
                    "{}\n{}{verdict}",
                    ran.report.human().trim_end(),
                    if log.is_empty() {
                        String::new()
                    } else {
                        format!("{}\n", log.trim_end())
                    }
                ))
            }
            Err(f) => self.failure_reply(&f),
        }
    }

    pub(super) fn rhai(&mut self, expr: &str) -> Reply {
        if expr.is_empty() {
            return Reply::say(
                "usage: :rhai EXPR, e.g. :rhai pick_and_place(arm, tray, f1, tube1)",
            );
        }
        let Some(program) = &self.program else {
            return Reply::say("no problem loaded: use :load FILE");
        };
        let scene = stdlib::lower::scene_of(program);
        // Every object is bound to a variable of its (Rhai-safe) name, as in lowered scripts.
        let snippet = stdlib::snippet::snippet(&scene, expr);
        let script = snippet.script.as_str();
        if self.live_robot.is_none() {
            // The physics cell when the problem has geometry, else the symbolic recording robot.
            self.live_robot = Some(match sim::Cell::new(&scene, sim::SimConfig::default()) {
                Ok(cell) => LiveRobot::Physics(Box::new(cell)),
                Err(_) => LiveRobot::Symbolic(Box::new(stdlib::RecordingRobot::new(&scene))),
            });
        }
        let Some(live) = self.live_robot.as_mut() else {
            return Reply::default();
        };
        let limits = stdlib::Limits::default();
        let (result, calls) = match live {
            LiveRobot::Physics(cell) => {
                let r = stdlib::runtime::run(script, cell.as_mut(), &scene, &limits);
                let n = r.as_ref().map_or(0, |s| s.robot_calls);
                let text = format!("ok: {n} command(s) carried out in the physics sandbox");
                (r, vec![text])
            }
            LiveRobot::Symbolic(robot) => {
                let before = robot.render().lines().count();
                let r = stdlib::runtime::run(script, robot.as_mut(), &scene, &limits);
                let calls: Vec<String> = robot
                    .render()
                    .lines()
                    .skip(before)
                    .map(|l| l.strip_prefix("step - ").unwrap_or(l).to_string())
                    .collect();
                (r, calls)
            }
        };
        match result {
            Ok(_) => Reply::say(calls.join("\n")),
            Err(mut e) => {
                e.line = e.line.and_then(|l| snippet.user_line(l));
                // A failed physical cell refuses further commands: start a fresh one.
                let reset = if matches!(self.live_robot, Some(LiveRobot::Physics(_)))
                    && e.kind == stdlib::ErrorKind::Robot
                {
                    self.live_robot = None;
                    "\n(the sandbox cell failed and was reset to the initial state)"
                } else {
                    ""
                };
                Reply::say(format!("error: {e}{reset}"))
            }
        }
    }
}

/// `:run`'s flags: `--fault F` (repeatable) and `--replan[=N]`, as `asmplan run` spells them.
fn run_flags(rest: &str) -> Result<(Vec<sim::Fault>, Option<usize>), String> {
    let mut faults = Vec::new();
    let mut replan = None;
    let mut words = rest.split_whitespace();
    while let Some(w) = words.next() {
        if let Some(f) = w
            .strip_prefix("--fault=")
            .or_else(|| (w == "--fault").then(|| words.next()).flatten())
        {
            faults.push(sim::Fault::parse(f).map_err(|e| e.to_string())?);
        } else if w == "--replan" {
            replan = Some(3);
        } else if let Some(n) = w.strip_prefix("--replan=") {
            replan = Some(n.parse::<usize>().map_err(|_| {
                format!("--replan={n}: the number of replans must be a whole number")
            })?);
        } else {
            return Err(format!(
                "`{w}`: usage: :run [--fault F]… [--replan[=N]], e.g. :run --fault slip:right --replan"
            ));
        }
    }
    Ok((faults, replan))
}
