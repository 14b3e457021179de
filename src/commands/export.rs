//! `asmplan export FILE.asm --pddl DIR`: write the checked problem as `DIR/domain.pddl` and
//! `DIR/problem.pddl` (via `lang::pddl::write`), refusing to overwrite either unless `--force`.

use crate::exit;
use crate::pipeline;
use std::path::{Path, PathBuf};

pub fn run(args: &crate::cli::ExportArgs, color: bool) -> u8 {
    let (_db, program) = match pipeline::load(std::slice::from_ref(&args.file), color) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let domain_path = args.pddl.join("domain.pddl");
    let problem_path = args.pddl.join("problem.pddl");
    if !args.force {
        for path in [&domain_path, &problem_path] {
            if path.exists() {
                eprintln!(
                    "error: {} exists; refusing to overwrite it (use --force)",
                    path.display()
                );
                return exit::USAGE;
            }
        }
    }
    if let Err(e) = std::fs::create_dir_all(&args.pddl) {
        eprintln!(
            "error: cannot create {}: {}",
            args.pddl.display(),
            pipeline::io_reason(&e)
        );
        return exit::USAGE;
    }
    let (domain, problem) = lang::pddl::write(&program);
    for (path, text) in [(&domain_path, domain), (&problem_path, problem)] {
        if let Err(code) = write_file(path, &text) {
            return code;
        }
    }
    let dropped_do = program.domain.actions.iter().any(|a| a.body.is_some());
    let dropped_attrs = program.problem.objects.iter().any(|o| !o.attrs.is_empty());
    if dropped_do || dropped_attrs {
        eprintln!("note: `do` blocks and object attributes have no PDDL form and are not written");
    }
    println!("wrote {} and {}", shown(&domain_path), shown(&problem_path));
    exit::OK
}

fn write_file(path: &PathBuf, text: &str) -> Result<(), u8> {
    std::fs::write(path, text).map_err(|e| {
        eprintln!(
            "error: cannot write {}: {}",
            path.display(),
            pipeline::io_reason(&e)
        );
        exit::USAGE
    })
}

fn shown(path: &Path) -> String {
    path.display().to_string()
}
