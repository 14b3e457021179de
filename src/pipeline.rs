//! Loading inputs: read `.asm` or PDDL files, compile them with the preludes, check the `do`
//! blocks, and print every diagnostic once. The commands share this; only here are sources read.

use crate::cli::ColorChoice;
use crate::exit;
use lang::model::Program;
use lang::{Diagnostic, SourceDb};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

/// Colour on for `always`; for `auto` when stderr is a terminal and NO_COLOR is unset.
pub fn use_color(choice: ColorChoice) -> bool {
    match choice {
        ColorChoice::Always => true,
        ColorChoice::Never => false,
        ColorChoice::Auto => {
            std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
                && std::io::stderr().is_terminal()
        }
    }
}

/// One input as the user named it: a `.asm` file, or a PDDL domain and problem.
#[derive(Debug, Clone)]
pub enum Input {
    Asm(PathBuf),
    Pddl { domain: PathBuf, problem: PathBuf },
}

fn is_pddl(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("pddl"))
}

/// Group command-line files into inputs: `.pddl` files pair up in order (domain, problem).
pub fn inputs(files: &[PathBuf]) -> Result<Vec<Input>, String> {
    let mut out = Vec::new();
    let mut pending: Option<PathBuf> = None;
    for f in files {
        if is_pddl(f) {
            match pending.take() {
                Some(domain) => out.push(Input::Pddl {
                    domain,
                    problem: f.clone(),
                }),
                None => pending = Some(f.clone()),
            }
        } else {
            out.push(Input::Asm(f.clone()));
        }
    }
    if let Some(d) = pending {
        return Err(format!(
            "{}: a PDDL domain needs its problem file after it (asmplan check DOMAIN.pddl PROBLEM.pddl)",
            d.display()
        ));
    }
    Ok(out)
}

/// Read a file as text; a missing or unreadable file is a one-line error.
pub fn read(path: &Path) -> Result<String, String> {
    let bytes = std::fs::read(path)
        .map_err(|e| format!("cannot read {}: {}", path.display(), io_reason(&e)))?;
    // Invalid UTF-8 becomes U+FFFD so that the parser reports it at its place.
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

pub fn io_reason(e: &std::io::Error) -> String {
    use std::io::ErrorKind;
    let kind = e.kind();
    if kind == ErrorKind::NotFound {
        "no such file".to_string()
    } else if kind == ErrorKind::PermissionDenied {
        "permission denied".to_string()
    } else if kind == ErrorKind::IsADirectory {
        "is a directory".to_string()
    } else {
        e.to_string()
    }
}

/// The result of compiling one input: the sources, the program if error-free, every diagnostic.
pub struct Compiled {
    pub db: SourceDb,
    pub program: Option<Program>,
    pub diagnostics: Vec<Diagnostic>,
}

/// Compile one input. `Err` is an IO problem (already a readable message).
pub fn compile(input: &Input) -> Result<Compiled, String> {
    let mut db = SourceDb::new();
    let (program, partial, mut diagnostics) = match input {
        Input::Asm(path) => {
            let text = read(path)?;
            let file = db.add(path.display().to_string(), text);
            let c = lang::compile(&mut db, file, stdlib::prelude_sources());
            (c.program, c.partial, c.diagnostics)
        }
        Input::Pddl { domain, problem } => {
            let d = db.add(domain.display().to_string(), read(domain)?);
            let p = db.add(problem.display().to_string(), read(problem)?);
            let (program, diagnostics) = lang::pddl::read(&db, d, p);
            (program, None, diagnostics)
        }
    };
    let mut program = program;
    if let Some(p) = &program {
        let more = stdlib::check_do_blocks(p);
        if lang::has_errors(&more) {
            program = None;
        }
        diagnostics.extend(more);
    } else if let Some(p) = &partial {
        // The file has errors already: its `do` blocks' errors belong in the same report
        // (warnings about a half-checked problem would only mislead).
        let more = stdlib::check_do_blocks(p);
        diagnostics.extend(more.into_iter().filter(lang::Diagnostic::is_error));
    }
    Ok(Compiled {
        db,
        program,
        diagnostics,
    })
}

/// Print diagnostics to stderr, rendered.
pub fn print_diagnostics(db: &SourceDb, diags: &[Diagnostic], color: bool) {
    if !diags.is_empty() {
        eprint!("{}", lang::render::render_text(db, diags, color));
    }
}

/// Load exactly one input for planning: print its diagnostics; `Err` carries the exit code.
pub fn load(files: &[PathBuf], color: bool) -> Result<(SourceDb, Program), u8> {
    let inputs = inputs(files).map_err(|e| {
        eprintln!("error: {e}");
        exit::USAGE
    })?;
    let [input] = inputs.as_slice() else {
        eprintln!(
            "error: expected one .asm file or one PDDL domain and problem, got {} inputs",
            inputs.len()
        );
        return Err(exit::USAGE);
    };
    let compiled = compile(input).map_err(|e| {
        eprintln!("error: {e}");
        exit::USAGE
    })?;
    print_diagnostics(&compiled.db, &compiled.diagnostics, color);
    match compiled.program {
        Some(p) => Ok((compiled.db, p)),
        None => Err(exit::INPUT),
    }
}

/// Refuse to overwrite an existing output file unless `--force` was given.
pub fn refuse_overwrite(path: Option<&Path>, force: bool) -> Result<(), u8> {
    match path {
        Some(p) if p.exists() && !force => {
            eprintln!(
                "error: {} exists; pass --force to overwrite it",
                p.display()
            );
            Err(exit::USAGE)
        }
        Some(_) | None => Ok(()),
    }
}

/// Write an output file; an IO failure is a one-line error.
pub fn write_file(path: &Path, text: &str) -> Result<(), u8> {
    std::fs::write(path, text).map_err(|e| {
        eprintln!("error: cannot write {}: {}", path.display(), io_reason(&e));
        exit::USAGE
    })
}

/// A problem planned, validated and lowered to a robot program.
pub struct Lowered {
    pub db: SourceDb,
    pub program: Program,
    pub task: planner::Task,
    pub plan: planner::Plan,
    pub engine: planner::Engine,
    pub lowered: stdlib::Program,
}

/// Load one `.asm` file, plan it, validate the plan and lower it; `what` names the goal in
/// messages ("nothing to run: …"). `Err` carries the exit code, the reason already printed.
pub fn plan_and_lower(
    file: &Path,
    opts: &crate::cli::PlanOpts,
    color: bool,
    what: &str,
) -> Result<Lowered, u8> {
    let opts = crate::commands::plan::options(opts).map_err(|e| {
        eprintln!("error: {e}");
        exit::USAGE
    })?;
    let (db, program) = load(&[file.to_path_buf()], color)?;
    let task = match planner::ground(&program) {
        Ok(t) => t,
        Err(e @ planner::GroundError::TooLarge { .. }) => {
            eprintln!("error: {e}");
            return Err(exit::LIMIT);
        }
        Err(e @ planner::GroundError::BadModel(_)) => {
            eprintln!("error: {e}");
            return Err(exit::INPUT);
        }
    };
    let (plan, engine) = match planner::solve(&task, &opts) {
        planner::Outcome::Solved { plan, engine, .. } => (plan, engine),
        planner::Outcome::Unsolvable { why, .. } => {
            let d = planner::outcome_diagnostic(&program, &task, &why);
            eprint!("{}", lang::render_text(&db, &[d], color));
            eprintln!(
                "error: nothing to {what}: {}",
                planner::render_why(&program, &task, &why)
            );
            return Err(exit::UNSOLVABLE);
        }
        planner::Outcome::LimitReached { limit, .. } => {
            eprintln!(
                "error: nothing to {what}: {}",
                crate::commands::plan::limit_text(&limit)
            );
            return Err(exit::LIMIT);
        }
    };
    // `solve` validates already; this is the independent gate before anything runs.
    if let Err(fault) = planner::validate(&task, &plan) {
        eprintln!("error: internal: the plan does not validate: {fault}");
        return Err(exit::LIMIT);
    }
    let name = file.display().to_string();
    let lower_opts = stdlib::LowerOptions {
        source_name: Some(&name),
        sources: Some(&db),
        planner: Some(engine.name()),
    };
    let lowered = match stdlib::lower_with(&program, &task, &plan, &lower_opts) {
        Ok(p) => p,
        Err(stdlib::LowerError::DoBlocks(d)) => {
            eprint!("{}", lang::render_text(&db, &d, color));
            return Err(exit::INPUT);
        }
        Err(e @ stdlib::LowerError::BadPlan(_)) => {
            eprintln!("error: {e}");
            return Err(exit::INPUT);
        }
    };
    Ok(Lowered {
        db,
        program,
        task,
        plan,
        engine,
        lowered,
    })
}
