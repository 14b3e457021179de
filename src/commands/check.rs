//! `asmplan check`: compile every input and report all diagnostics (text or JSON).

use crate::app::{self, exit};
use crate::cli::CheckArgs;
use crate::{out, pipeline};

pub fn run(args: &CheckArgs, color: bool) -> u8 {
    let read = match pipeline::inputs(&args.files) {
        Ok(i) => i,
        Err(f) => return super::fail("check", &f, args.json, color, None),
    };
    let mut inputs = Vec::new();
    let mut unreadable = Vec::new();
    for r in read {
        match r {
            Ok(i) => inputs.push(i),
            Err(f) => {
                // A missing file is one line; the other files are still checked.
                if !args.json {
                    out::eprint(&f.render_text(color, None));
                }
                unreadable.push(f);
            }
        }
    }
    let files = app::check::check(&inputs);
    let mut code = app::check::exit_code(&files);
    if !unreadable.is_empty() && code == exit::OK {
        code = exit::USAGE;
    }
    if args.json {
        let mut doc = app::check::to_json(&files, code);
        if let Some(f) = unreadable.first() {
            doc["error"] = f.to_json("check")["error"].clone();
        }
        out::println(&doc.to_string());
        return code;
    }
    for f in &files {
        if !f.compiled.diagnostics.is_empty() {
            out::eprint(&lang::render_text(
                &f.compiled.db,
                &f.compiled.diagnostics,
                color,
            ));
        }
        out::eprintln(&f.summary());
    }
    code
}
