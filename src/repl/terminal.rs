//! The terminal side of the REPL: rustyline editing, history file, tab completion, multi-line
//! input while braces are open, Ctrl-C handling. All meaning lives in `Session`.

use super::session::{COMMANDS, Session};
use rustyline::completion::{Completer, Pair};
use rustyline::error::ReadlineError;
use rustyline::highlight::Highlighter;
use rustyline::hint::Hinter;
use rustyline::validate::{ValidationContext, ValidationResult, Validator};
use rustyline::{Context, Editor, Helper};
use std::sync::atomic::Ordering;

const KEYWORDS: &[&str] = &[
    "use", "domain", "problem", "type", "pred", "action", "uses", "pre", "eff", "do", "objects",
    "init", "goal",
];

/// Completion words: commands, keywords and the loaded names; refreshed after each input.
#[derive(Default)]
struct AsmHelper {
    words: Vec<String>,
}

impl Completer for AsmHelper {
    type Candidate = Pair;

    fn complete(
        &self,
        line: &str,
        pos: usize,
        _ctx: &Context<'_>,
    ) -> rustyline::Result<(usize, Vec<Pair>)> {
        let before = line.get(..pos).unwrap_or("");
        let start = before
            .char_indices()
            .rev()
            .find(|&(_, c)| !(c.is_alphanumeric() || c == '_' || c == ':'))
            .map_or(0, |(i, c)| i + c.len_utf8());
        let word = &before[start..];
        let mut found: Vec<Pair> = self
            .words
            .iter()
            .filter(|w| w.starts_with(word) && !word.is_empty())
            .map(|w| Pair {
                display: w.clone(),
                replacement: w.clone(),
            })
            .collect();
        found.dedup_by(|a, b| a.replacement == b.replacement);
        Ok((start, found))
    }
}

impl Hinter for AsmHelper {
    type Hint = String;
}

impl Highlighter for AsmHelper {}

impl Validator for AsmHelper {
    fn validate(&self, ctx: &mut ValidationContext) -> rustyline::Result<ValidationResult> {
        Ok(if open_braces(ctx.input()) > 0 {
            ValidationResult::Incomplete
        } else {
            ValidationResult::Valid(None)
        })
    }
}

impl Helper for AsmHelper {}

/// How many `{` are still open, ignoring comments.
pub fn open_braces(text: &str) -> i64 {
    let mut depth = 0i64;
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or("");
        for c in code.chars() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                _ => {}
            }
        }
    }
    depth
}

fn words(session: &Session) -> Vec<String> {
    let mut w: Vec<String> = COMMANDS
        .iter()
        .filter_map(|(c, _)| c.split_whitespace().next().map(str::to_string))
        .collect();
    w.extend(KEYWORDS.iter().map(|k| k.to_string()));
    w.extend(["domain", "objects", "state", "goal", "plan"].map(String::from));
    if let Some(p) = session.program() {
        w.extend(p.domain.preds.iter().map(|x| x.name.clone()));
        w.extend(p.domain.actions.iter().map(|x| x.name.clone()));
        w.extend(p.problem.objects.iter().map(|x| x.name.clone()));
    }
    w.sort();
    w.dedup();
    w
}

fn history_path() -> Option<std::path::PathBuf> {
    let base = std::env::var_os("XDG_STATE_HOME")
        .map(std::path::PathBuf::from)
        .or_else(|| {
            std::env::var_os("HOME").map(|h| std::path::PathBuf::from(h).join(".local/state"))
        })?;
    Some(base.join("asmplan").join("history"))
}

/// Run the interactive loop; returns the exit code.
pub fn run(mut session: Session, greeting: Option<String>) -> u8 {
    let mut editor: Editor<AsmHelper, rustyline::history::DefaultHistory> = match Editor::new() {
        Ok(e) => e,
        Err(e) => {
            crate::out::eprintln(&format!("error: cannot start the line editor: {e}"));
            return crate::app::exit::USAGE;
        }
    };
    editor.set_helper(Some(AsmHelper {
        words: words(&session),
    }));
    let history = history_path();
    if let Some(h) = &history {
        let _ = editor.load_history(h);
    }
    let cancel = session.cancel_flag();
    // Ctrl-C while planning sets the flag the planner polls; while editing, rustyline sees it.
    let _ = ctrlc::set_handler(move || cancel.store(true, Ordering::SeqCst));
    crate::out::println("asmplan repl — :help lists the commands, Ctrl-D leaves");
    if let Some(g) = greeting {
        crate::out::println(&g);
    }
    loop {
        match editor.readline("asm> ") {
            Ok(line) => {
                if !line.trim().is_empty() {
                    let _ = editor.add_history_entry(line.as_str());
                }
                session.cancel_flag().store(false, Ordering::SeqCst);
                let reply = session.eval_line(&line);
                if !reply.text.is_empty() {
                    crate::out::println(&reply.text);
                }
                if reply.quit {
                    break;
                }
                editor.set_helper(Some(AsmHelper {
                    words: words(&session),
                }));
            }
            Err(ReadlineError::Interrupted) => {
                crate::out::println("(line cancelled; Ctrl-D leaves)")
            }
            Err(ReadlineError::Eof) => break,
            Err(e) => {
                crate::out::eprintln(&format!("error: {e}"));
                break;
            }
        }
    }
    if let Some(h) = &history {
        if let Some(dir) = h.parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        let _ = editor.save_history(h);
    }
    crate::app::exit::OK
}
