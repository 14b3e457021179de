//! `asmplan explain CODE` and `asmplan explain --all`: a diagnostic code's entry from the
//! registries (the same text as docs/diagnostics.md, which `--all` prints whole), as `rustc
//! --explain` does. An unknown code is a usage error with the closest known code as a hint.

use crate::app::{Failure, codes, exit, json};
use crate::cli::ExplainArgs;
use crate::out;
use lang::codes::{Code, Section};
use serde_json::{Value, json};

fn entry_json(section: &Section, code: &Code) -> Value {
    json!({
        "code": code.code,
        "severity": code.severity,
        "summary": code.summary,
        "section": section.title,
    })
}

pub fn run(args: &ExplainArgs) -> u8 {
    if args.all {
        if args.json {
            let all: Vec<Value> = codes::all()
                .iter()
                .flat_map(|s| s.codes.iter().map(move |c| entry_json(s, c)))
                .collect();
            out::println(&json::envelope("explain", exit::OK, json!({ "codes": all })).to_string());
        } else {
            out::print(&codes::index_markdown());
        }
        return exit::OK;
    }
    let wanted = args.code.as_deref().unwrap_or_default().trim();
    match codes::explain(wanted) {
        Some((section, code)) => {
            if args.json {
                let doc = json::envelope("explain", exit::OK, entry_json(&section, &code));
                out::println(&doc.to_string());
            } else {
                let title = section.title.split(" (").next().unwrap_or(section.title);
                let severity = code.severity.word();
                out::println(&format!("{} ({severity}; {title})", code.code));
                out::println(code.summary);
                if !section.intro.is_empty() {
                    out::println(&format!("\n{}", section.intro));
                }
            }
            exit::OK
        }
        None => {
            let all = codes::all();
            let known: Vec<&str> = all
                .iter()
                .flat_map(|s| s.codes.iter().map(|c| c.code))
                .collect();
            let upper = wanted.to_ascii_uppercase();
            let hint = lang::suggest::closest(&upper, known.iter().copied())
                .map(|c| format!(" (did you mean `{c}`?)"))
                .unwrap_or_default();
            let message =
                format!("no diagnostic code `{wanted}`{hint}; `asmplan explain --all` lists them");
            super::fail("explain", &Failure::Usage(message), args.json, false, None)
        }
    }
}
