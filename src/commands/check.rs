//! `asmplan check`: compile every input and report all diagnostics (text or JSON).

use crate::cli::CheckArgs;
use crate::exit;
use crate::pipeline;

pub fn run(args: &CheckArgs, color: bool) -> u8 {
    let inputs = match pipeline::inputs(&args.files) {
        Ok(i) => i,
        Err(e) => {
            eprintln!("error: {e}");
            return exit::USAGE;
        }
    };
    let mut code = exit::OK;
    let mut json = Vec::new();
    for input in &inputs {
        let compiled = match pipeline::compile(input) {
            Ok(c) => c,
            Err(e) => {
                eprintln!("error: {e}");
                code = exit::USAGE;
                continue;
            }
        };
        if lang::has_errors(&compiled.diagnostics) && code == exit::OK {
            code = exit::INPUT;
        }
        if args.json {
            if let serde_json::Value::Array(items) =
                lang::render::render_json(&compiled.db, &compiled.diagnostics)
            {
                json.extend(items);
            }
        } else {
            pipeline::print_diagnostics(&compiled.db, &compiled.diagnostics, color);
            let errors = compiled.diagnostics.iter().filter(|d| d.is_error()).count();
            let warnings = compiled.diagnostics.len() - errors;
            let name = match input {
                pipeline::Input::Asm(p) => p.display().to_string(),
                pipeline::Input::Pddl { problem, .. } => problem.display().to_string(),
            };
            if errors == 0 {
                eprintln!(
                    "{name}: ok ({warnings} warning{})",
                    if warnings == 1 { "" } else { "s" }
                );
            } else {
                eprintln!(
                    "{name}: {errors} error{}, {warnings} warning{}",
                    if errors == 1 { "" } else { "s" },
                    if warnings == 1 { "" } else { "s" }
                );
            }
        }
    }
    if args.json {
        println!("{}", serde_json::Value::Array(json));
    }
    code
}
