//! The source map of a lowered script: script line → plan step → op in the step → action.
//! It is read back from the script's own structure (the `fn` per action in domain order,
//! `begin_step`/`end_step`, `track`, one action call per op), so a `.rhai` file carries its map
//! with it and `asmplan exec` can report plan steps without the `.asm` file.
//! Steps here are 0-based (as in `Plan::steps` and the `Robot` trait); scripts show them 1-based.

use crate::runtime::RuntimeError;
use lang::model::{ActionId, DoBlock};
use lang::span::Span;

/// What one script line is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Origin {
    /// A line of an action's function body: `line` counts from 0 at the first body line.
    ActionBody {
        /// The action whose function it is.
        action: ActionId,
        /// The line within the body, from 0.
        line: usize,
    },
    /// `begin_step(..)` or `end_step(..)` of plan step `step`.
    Barrier {
        /// The plan step.
        step: usize,
    },
    /// `track(robot)` in plan step `step`.
    Track {
        /// The plan step.
        step: usize,
        /// The script variable holding the robot, as written in the call.
        robot: String,
    },
    /// The `index`-th action call of plan step `step` (in script order: grouped by track,
    /// plan order within a track; `Program::steps` lists the ops in this order).
    Op {
        /// The plan step.
        step: usize,
        /// The call's position in the step, from 0.
        index: usize,
        /// The action called.
        action: ActionId,
    },
}

/// One action function of the script.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ActionFn {
    /// The Rhai function name.
    pub name: String,
    /// The script line of `fn …`.
    pub line: usize,
    /// Where its `do` block is in the `.asm` sources, as written in the comment above the
    /// function (`… — do block at FILE:LINE`), when the lowering knew the file.
    pub origin: Option<String>,
}

/// Script lines (1-based) and what they are, sorted by line.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct SourceMap {
    /// Each mapped script line and what it is.
    pub lines: Vec<(usize, Origin)>,
    /// Action functions, indexed by `ActionId`.
    pub actions: Vec<ActionFn>,
}

/// Where a runtime error sits in the plan.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Located {
    /// The plan step (0-based) that was open.
    pub step: Option<usize>,
    /// The op (index in the step, its action) whose call led to the error.
    pub op: Option<(usize, ActionId)>,
    /// The action body line where the error arose, if inside one.
    pub body: Option<(ActionId, usize)>,
}

impl SourceMap {
    /// Read the map from a lowered script.
    pub fn from_script(script: &str) -> SourceMap {
        let mut map = SourceMap::default();
        let mut in_fn: Option<(ActionId, usize)> = None;
        let mut step: Option<usize> = None;
        let mut index = 0;
        let mut prev_comment: Option<&str> = None;
        for (i, raw) in script.lines().enumerate() {
            let line = i + 1;
            if let Some((action, start)) = in_fn {
                if raw == "}" {
                    in_fn = None;
                } else {
                    map.lines.push((
                        line,
                        Origin::ActionBody {
                            action,
                            line: line - start - 1,
                        },
                    ));
                }
                continue;
            }
            if let Some(rest) = raw.strip_prefix("fn ") {
                let name = rest.split('(').next().unwrap_or("").trim().to_string();
                let action = ActionId(map.actions.len() as u32);
                let origin = prev_comment
                    .and_then(|c| c.rsplit_once("do block at "))
                    .map(|(_, at)| at.trim().to_string());
                map.actions.push(ActionFn { name, line, origin });
                in_fn = Some((action, line));
                if raw.trim_end().ends_with('}') {
                    in_fn = None;
                }
                continue;
            }
            prev_comment = raw.strip_prefix("//");
            let code = raw.trim();
            if let Some(n) = call_arg(code, "begin_step") {
                step = n.checked_sub(1);
                index = 0;
                if let Some(s) = step {
                    map.lines.push((line, Origin::Barrier { step: s }));
                }
            } else if let Some(n) = call_arg(code, "end_step") {
                if let Some(s) = n.checked_sub(1) {
                    map.lines.push((line, Origin::Barrier { step: s }));
                }
                step = None;
            } else if let (Some(s), Some(robot)) = (step, code.strip_prefix("track(")) {
                let robot = robot.split(')').next().unwrap_or("").trim().to_string();
                map.lines.push((line, Origin::Track { step: s, robot }));
            } else if let Some(s) = step {
                let name = code.split('(').next().unwrap_or("").trim();
                if let Some(k) = map.actions.iter().position(|a| a.name == name) {
                    map.lines.push((
                        line,
                        Origin::Op {
                            step: s,
                            index,
                            action: ActionId(k as u32),
                        },
                    ));
                    index += 1;
                }
            }
        }
        map
    }

    /// What script line `line` is.
    pub fn origin(&self, line: usize) -> Option<&Origin> {
        self.lines
            .binary_search_by_key(&line, |(l, _)| *l)
            .ok()
            .map(|i| &self.lines[i].1)
    }

    /// The script lines of plan step `step`'s action calls, in order.
    pub fn op_lines(&self, step: usize) -> Vec<usize> {
        self.lines
            .iter()
            .filter(|(_, o)| matches!(o, Origin::Op { step: s, .. } if *s == step))
            .map(|(l, _)| *l)
            .collect()
    }

    /// The number of plan steps the script has.
    pub fn n_steps(&self) -> usize {
        self.lines
            .iter()
            .filter_map(|(_, o)| {
                if let Origin::Barrier { step } = o {
                    Some(step + 1)
                } else {
                    None
                }
            })
            .max()
            .unwrap_or(0)
    }

    /// Place a runtime error in the plan: its step, the op whose call led there, the body line.
    pub fn locate(&self, err: &RuntimeError) -> Located {
        let mut at = Located {
            step: err.step,
            ..Located::default()
        };
        for line in [err.call_line, err.line].into_iter().flatten() {
            match self.origin(line) {
                Some(Origin::Op {
                    step,
                    index,
                    action,
                }) => {
                    at.step = Some(*step);
                    at.op = Some((*index, *action));
                }
                Some(Origin::ActionBody { action, line }) => at.body = Some((*action, *line)),
                Some(Origin::Barrier { step } | Origin::Track { step, .. }) => {
                    at.step = Some(*step)
                }
                None => {}
            }
        }
        at
    }
}

impl SourceMap {
    /// Lines that place a runtime error of `script` in the plan and the `.asm` sources:
    /// the plan step and its action call, the action function and its `do` block line.
    pub fn context(&self, script: &str, err: &RuntimeError) -> Vec<String> {
        let at = self.locate(err);
        let text = |line: usize| {
            script
                .lines()
                .nth(line.wrapping_sub(1))
                .unwrap_or("")
                .trim()
                .to_string()
        };
        let mut out = Vec::new();
        if let Some(step) = at.step {
            let of = match self.n_steps() {
                0 => String::new(),
                n => format!(" of {n}"),
            };
            let call = [err.call_line, err.line]
                .into_iter()
                .flatten()
                .find(|&l| matches!(self.origin(l), Some(Origin::Op { .. })));
            match call {
                Some(l) => out.push(format!(
                    "plan step {}{of}: the call `{}` on line {l}",
                    step + 1,
                    text(l)
                )),
                None => out.push(format!("plan step {}{of}", step + 1)),
            }
        }
        if let Some((action, line)) = at.body
            && let Some(f) = self.actions.get(action.idx())
        {
            let origin = f
                .origin
                .as_deref()
                .and_then(|o| o.rsplit_once(':'))
                .and_then(|(file, l)| {
                    l.parse::<usize>()
                        .ok()
                        .map(|l| format!(", at {file}:{}", l + line))
                })
                .unwrap_or_default();
            out.push(format!(
                "in `{}`, line {} of its do block{origin}",
                f.name,
                line + 1
            ));
        }
        out
    }
}

/// `name(N);` → N.
fn call_arg(code: &str, name: &str) -> Option<usize> {
    let rest = code.strip_prefix(name)?.strip_prefix('(')?;
    rest.split(')').next()?.trim().parse().ok()
}

/// The lines of a `do` block as the lowering writes them: without leading and trailing blank
/// lines, the common indentation and trailing spaces removed. Returns the index of the first kept line too.
pub fn body_lines(body: &DoBlock) -> (usize, Vec<&str>) {
    let all: Vec<&str> = body.text.lines().collect();
    let first = all
        .iter()
        .position(|l| !l.trim().is_empty())
        .unwrap_or(all.len());
    let last = all
        .iter()
        .rposition(|l| !l.trim().is_empty())
        .map_or(first, |i| i + 1);
    let kept = &all[first..last.max(first)];
    let indent = kept
        .iter()
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.len() - l.trim_start().len())
        .min()
        .unwrap_or(0);
    let lines = kept
        .iter()
        .map(|l| {
            let l = if l.len() >= indent && l.is_char_boundary(indent) {
                &l[indent..]
            } else {
                l.trim_start()
            };
            l.trim_end()
        })
        .collect();
    (first, lines)
}

/// The `.asm` span of line `line` (0-based, as in `Origin::ActionBody`) of a lowered body.
pub fn body_span(body: &DoBlock, line: usize) -> Span {
    let (first, _) = body_lines(body);
    let target = first + line;
    let mut offset = 0usize;
    for (i, l) in body.text.split_inclusive('\n').enumerate() {
        if i == target {
            let lead = l.len() - l.trim_start().len();
            let text = l.trim();
            let start = body.span.start as usize + offset + lead;
            return Span::new(body.span.file, start, start + text.len());
        }
        offset += l.len();
    }
    body.span
}
