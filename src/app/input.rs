//! Inputs as texts: a named `.asm` source or a PDDL domain and problem, compiled with the
//! preludes and the `do`-block checks into a program and every diagnostic. No files are read
//! here: the caller hands in the texts (from disk, stdin, a REPL line or an HTTP body).

use super::failure::Failure;
use lang::model::Program;
use lang::{Diagnostic, SourceDb};

/// One source text and the name it is shown under (a path, `<stdin>`, `<repl:3>`).
#[derive(Debug, Clone)]
pub struct Source {
    pub name: String,
    pub text: String,
}

impl Source {
    pub fn new(name: impl Into<String>, text: impl Into<String>) -> Source {
        Source {
            name: name.into(),
            text: text.into(),
        }
    }
}

/// One problem as the user gave it.
#[derive(Debug, Clone)]
pub enum Input {
    Asm(Source),
    Pddl { domain: Source, problem: Source },
}

impl Input {
    /// The name a summary line shows: the `.asm` file, or the PDDL problem.
    pub fn name(&self) -> &str {
        match self {
            Input::Asm(s) => &s.name,
            Input::Pddl { problem, .. } => &problem.name,
        }
    }
}

/// One input compiled: the sources, the program if error-free, every diagnostic.
#[derive(Debug, Clone)]
pub struct Compiled {
    pub db: SourceDb,
    pub program: Option<Program>,
    pub diagnostics: Vec<Diagnostic>,
}

/// Compile one input (never fails: errors are diagnostics).
pub fn compile(input: &Input) -> Compiled {
    let mut db = SourceDb::new();
    let (program, partial, mut diagnostics) = match input {
        Input::Asm(s) => {
            let file = db.add(s.name.clone(), s.text.clone());
            let c = lang::compile(&mut db, file, stdlib::prelude_sources());
            (c.program, c.partial, c.diagnostics)
        }
        Input::Pddl { domain, problem } => {
            let d = db.add(domain.name.clone(), domain.text.clone());
            let p = db.add(problem.name.clone(), problem.text.clone());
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
    Compiled {
        db,
        program,
        diagnostics,
    }
}

/// A problem ready for planning, with the warnings its compilation gave.
#[derive(Debug, Clone)]
pub struct Loaded {
    pub db: SourceDb,
    pub program: Program,
    pub warnings: Vec<Diagnostic>,
}

/// Compile one input; errors are `Failure::Input` with every diagnostic.
pub fn load(input: &Input) -> Result<Loaded, Failure> {
    let c = compile(input);
    match c.program {
        Some(program) if !lang::has_errors(&c.diagnostics) => Ok(Loaded {
            db: c.db,
            program,
            warnings: c.diagnostics,
        }),
        Some(_) | None => Err(Failure::Input {
            db: c.db,
            diagnostics: c.diagnostics,
        }),
    }
}
