//! The REPL commands that call the heavy stages: `:plan` (planner), `:lower` (stdlib),
//! `:run` (sim) and `:rhai` (the sandboxed runtime against a live robot).

use super::session::{Planned, Reply, Session};
use super::state;

impl Session {
    pub(super) fn plan(&mut self, args: &str) -> Reply {
        let Some(base) = self.program.clone() else {
            return Reply::say("no problem loaded: use :load FILE");
        };
        let mut opts = planner::Options {
            cancel: Some(self.cancel.clone()),
            ..planner::Options::default()
        };
        let mut words = args.split_whitespace();
        while let Some(w) = words.next() {
            match w {
                "--optimal" => opts.optimal = true,
                "--engine" => match words
                    .next()
                    .and_then(|e| planner::ENGINES.iter().find(|x| x.0 == e))
                {
                    Some(e) => opts.engine = e.1,
                    None => return Reply::say("error: --engine takes auto, graphplan, ff or bfs"),
                },
                "--timeout" => match words
                    .next()
                    .and_then(|t| t.parse::<f64>().ok())
                    .filter(|t| *t > 0.0 && *t <= planner::MAX_TIMEOUT_SECS)
                {
                    Some(t) => opts.timeout = Some(std::time::Duration::from_secs_f64(t)),
                    None => {
                        return Reply::say(format!(
                            "error: --timeout takes a number of seconds, above 0 and at most {:e}",
                            planner::MAX_TIMEOUT_SECS
                        ));
                    }
                },
                other => {
                    return Reply::say(format!(
                        "error: unknown :plan option `{other}` (--optimal, --engine E, --timeout S)"
                    ));
                }
            }
        }
        let mut program = state::with_state(&base, &self.state);
        program.problem.goal = self.goal.clone();
        let task = match planner::ground(&program) {
            Ok(t) => t,
            Err(e) => return Reply::say(format!("error: {e}")),
        };
        let outcome = planner::solve(&task, &opts);
        self.planned = None;
        match outcome {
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
                let text = format!("stopped: {}", crate::commands::plan::limit_text(&limit));
                self.set_failure(Some(text.clone()));
                Reply::say(text)
            }
        }
    }

    fn lowered(&self) -> Result<stdlib::lower::Program, Reply> {
        let Some(p) = &self.planned else {
            return Err(Reply::say("no plan yet: use :plan"));
        };
        let opts = stdlib::lower::LowerOptions {
            source_name: None,
            sources: Some(&self.db),
            planner: None,
        };
        stdlib::lower::lower_with(&p.program, &p.task, &p.plan, &opts).map_err(|e| match e {
            stdlib::lower::LowerError::DoBlocks(d) => Reply::say(self.render(&d)),
            other => Reply::say(format!("error: {other}")),
        })
    }

    pub(super) fn lower(&mut self) -> Reply {
        match self.lowered() {
            Ok(program) => Reply::say(program.script.trim_end().to_string()),
            Err(r) => r,
        }
    }

    pub(super) fn run(&mut self) -> Reply {
        let lowered = match self.lowered() {
            Ok(p) => p,
            Err(r) => return r,
        };
        match sim::run(&lowered.script, &lowered.scene, sim::SimConfig::default()) {
            Ok(report) => {
                let verdict = if report.all_verified() {
                    "all joints verified"
                } else {
                    "execution did not verify every joint"
                };
                Reply::say(format!("{}\n{verdict}", report.human().trim_end()))
            }
            Err(e) => Reply::say(format!("error: {e}")),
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
        let names: Vec<&str> = scene.objects.iter().map(|o| o.name.as_str()).collect();
        let idents = stdlib::names::unique_identifiers(names.iter().copied(), &[]);
        let mut script = String::new();
        for (ident, name) in idents.iter().zip(&names) {
            script.push_str(&format!("let {ident} = object({name:?});\n"));
        }
        let prefix_lines = script.lines().count();
        script.push_str(expr);
        script.push('\n');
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
                let r = stdlib::runtime::run(&script, cell.as_mut(), &scene, &limits);
                let n = r.as_ref().map_or(0, |s| s.robot_calls);
                let text = format!("ok: {n} command(s) carried out in the physics sandbox");
                (r, vec![text])
            }
            LiveRobot::Symbolic(robot) => {
                let before = robot.render().lines().count();
                let r = stdlib::runtime::run(&script, robot.as_mut(), &scene, &limits);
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
                e.line = e.line.map(|l| l.saturating_sub(prefix_lines));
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

/// The robot `:rhai` drives: the physics cell, or the symbolic one for a cell without geometry.
pub enum LiveRobot {
    Physics(Box<sim::Cell>),
    Symbolic(Box<stdlib::RecordingRobot>),
}
