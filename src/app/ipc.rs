//! Reading a plan in IPC format (as Fast Downward's `sas_plan` and VAL's input): one
//! `(action arg …)` per line, `;` comments, an optional `time:` prefix and `[duration]` suffix.
//! Names are matched without case against the model's names and the PDDL export's names, so
//! a plan made from `asmplan export` output reads back. Knows nothing of what the plan does.

use crate::app::codes;
use lang::model::{ActionId, ObjectId, Program};
use lang::{Diagnostic, FileId, Span};
use std::collections::HashMap;

/// One action of the plan file, resolved to the model.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlanAction {
    pub action: ActionId,
    pub args: Vec<ObjectId>,
    /// The `(…)` as written in the file.
    pub span: Span,
    /// The text as written, for messages.
    pub text: String,
}

struct Word<'a> {
    text: &'a str,
    span: Span,
}

/// Every action line of `text` (file `file`), resolved; `Err` with one diagnostic per bad line.
pub fn read(
    program: &Program,
    file: FileId,
    text: &str,
) -> Result<Vec<PlanAction>, Vec<Diagnostic>> {
    let names = lang::pddl::Names::new(program);
    let mut actions: HashMap<String, ActionId> = HashMap::new();
    for (i, a) in program.domain.actions.iter().enumerate() {
        let id = ActionId(i as u32);
        actions.entry(a.name.to_lowercase()).or_insert(id);
        actions.entry(names.action(id).to_lowercase()).or_insert(id);
    }
    let mut objects: HashMap<String, ObjectId> = HashMap::new();
    for (i, o) in program.problem.objects.iter().enumerate() {
        let id = ObjectId(i as u32);
        objects.entry(o.name.to_lowercase()).or_insert(id);
        objects.entry(names.object(id).to_lowercase()).or_insert(id);
    }
    let mut out = Vec::new();
    let mut errors = Vec::new();
    let mut offset = 0usize;
    for raw in text.split_inclusive('\n') {
        let line_start = offset;
        offset += raw.len();
        let content = raw.split(';').next().unwrap_or("");
        let trimmed = content.trim();
        if trimmed.is_empty() {
            continue;
        }
        let lead = content.len() - content.trim_start().len();
        let at = |from: usize, to: usize| Span::new(file, line_start + from, line_start + to);
        let Some(open) = content.find('(') else {
            errors.push(
                Diagnostic::new(
                    codes::E0901,
                    "expected `(action arg …)`",
                    at(lead, lead + trimmed.len()),
                )
                .with_label("not a plan step")
                .with_hint("a plan has one `(action arg …)` per line; `;` starts a comment"),
            );
            continue;
        };
        let Some(close) = content[open..].find(')').map(|c| c + open) else {
            errors.push(
                Diagnostic::new(
                    codes::E0901,
                    "unclosed `(` in a plan step",
                    at(open, lead + trimmed.len()),
                )
                .with_label("expected `)`"),
            );
            continue;
        };
        let prefix = content[..open].trim();
        let prefix_ok = prefix.is_empty()
            || prefix.strip_suffix(':').is_some_and(|t| {
                !t.is_empty() && t.chars().all(|c| c.is_ascii_digit() || c == '.')
            });
        if !prefix_ok {
            errors.push(
                Diagnostic::new(
                    codes::E0901,
                    "unexpected text before a plan step",
                    at(lead, open),
                )
                .with_label("only a `time:` prefix may stand here"),
            );
            continue;
        }
        let inner_start = open + 1;
        let mut words = Vec::new();
        let inner = &content[inner_start..close];
        let mut pos = 0;
        for w in inner.split_whitespace() {
            let s = inner[pos..].find(w).map_or(pos, |i| i + pos);
            pos = s + w.len();
            words.push(Word {
                text: w,
                span: at(inner_start + s, inner_start + s + w.len()),
            });
        }
        let span = at(open, close + 1);
        let Some((name, args)) = words.split_first() else {
            errors.push(
                Diagnostic::new(codes::E0901, "an empty plan step `()`", span)
                    .with_label("no action named"),
            );
            continue;
        };
        let Some(&action) = actions.get(&name.text.to_lowercase()) else {
            let all = program.domain.actions.iter().map(|a| a.name.as_str());
            let mut d = Diagnostic::new(
                codes::E0902,
                format!("unknown action `{}`", name.text),
                name.span,
            )
            .with_label("no such action in the domain");
            if let Some(h) = lang::suggest::did_you_mean(lang::suggest::closest(name.text, all)) {
                d = d.with_hint(h);
            }
            errors.push(d);
            continue;
        };
        let mut ids = Vec::new();
        let mut bad = false;
        for a in args {
            match objects.get(&a.text.to_lowercase()) {
                Some(&o) => ids.push(o),
                None => {
                    let all = program.problem.objects.iter().map(|o| o.name.as_str());
                    let mut d = Diagnostic::new(
                        codes::E0902,
                        format!("unknown object `{}`", a.text),
                        a.span,
                    )
                    .with_label("no such object in the problem");
                    if let Some(h) =
                        lang::suggest::did_you_mean(lang::suggest::closest(a.text, all))
                    {
                        d = d.with_hint(h);
                    }
                    errors.push(d);
                    bad = true;
                }
            }
        }
        let want = program.domain.action(action).params.len();
        if !bad && ids.len() != want {
            errors.push(
                Diagnostic::new(
                    codes::E0902,
                    format!(
                        "`{}` takes {want} argument{}, {} given",
                        program.domain.action(action).name,
                        if want == 1 { "" } else { "s" },
                        ids.len()
                    ),
                    span,
                )
                .with_label("wrong number of arguments"),
            );
            continue;
        }
        if !bad {
            out.push(PlanAction {
                action,
                args: ids,
                span,
                text: content[open..=close].to_string(),
            });
        }
    }
    if errors.is_empty() {
        Ok(out)
    } else {
        Err(errors)
    }
}
