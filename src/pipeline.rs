//! File IO, and only file IO: reading inputs (a path, or `-` for standard input) into the
//! application layer's `Source`s, and writing output files atomically (a temporary file beside
//! the target, renamed into place when complete) or to standard output for `-`. It knows
//! nothing of planning; the commands decide what to read and write.

use crate::app::{Failure, Input, Source};
use crate::cli::ColorChoice;
use std::io::{IsTerminal, Read, Write};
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

/// `-` stands for standard input or output.
pub fn is_dash(path: &Path) -> bool {
    path.as_os_str() == "-"
}

fn is_pddl(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("pddl"))
}

/// Read a file (or standard input for `-`) as text; a missing or unreadable file is one line.
pub fn read(path: &Path) -> Result<Source, Failure> {
    let (name, bytes) = if is_dash(path) {
        let mut bytes = Vec::new();
        std::io::stdin()
            .lock()
            .read_to_end(&mut bytes)
            .map_err(|e| {
                Failure::Io(format!(
                    "cannot read standard input: {}",
                    crate::os::io_reason(&e)
                ))
            })?;
        ("<stdin>".to_string(), bytes)
    } else {
        let bytes = std::fs::read(path).map_err(|e| {
            Failure::Io(format!(
                "cannot read {}: {}",
                path.display(),
                crate::os::io_reason(&e)
            ))
        })?;
        (path.display().to_string(), bytes)
    };
    // Invalid UTF-8 becomes U+FFFD so that the parser reports it at its place.
    Ok(Source::new(
        name,
        String::from_utf8_lossy(&bytes).into_owned(),
    ))
}

/// Group command-line files into inputs (`.pddl` files pair up: domain, problem) and read them.
pub fn inputs(files: &[PathBuf]) -> Result<Vec<Result<Input, Failure>>, Failure> {
    if files.iter().filter(|f| is_dash(f)).count() > 1 {
        return Err(Failure::Usage(
            "standard input (`-`) can be read only once".into(),
        ));
    }
    let mut out = Vec::new();
    let mut pending: Option<&PathBuf> = None;
    for f in files {
        if is_pddl(f) {
            match pending.take() {
                Some(domain) => out.push(read(domain).and_then(|d| {
                    Ok(Input::Pddl {
                        domain: d,
                        problem: read(f)?,
                    })
                })),
                None => pending = Some(f),
            }
        } else {
            out.push(read(f).map(Input::Asm));
        }
    }
    if let Some(d) = pending {
        return Err(Failure::Usage(format!(
            "{}: a PDDL domain needs its problem file after it (DOMAIN.pddl PROBLEM.pddl)",
            d.display()
        )));
    }
    Ok(out)
}

/// Exactly one input: a `.asm` file (or `-`), or a PDDL domain and problem.
pub fn one_input(files: &[PathBuf]) -> Result<Input, Failure> {
    let mut inputs = inputs(files)?;
    if inputs.len() != 1 {
        return Err(Failure::Usage(format!(
            "expected one .asm file or one PDDL domain and problem, got {} inputs",
            inputs.len()
        )));
    }
    inputs.remove(0)
}

/// Where an output goes, checked before any work is done.
#[derive(Debug, Clone)]
pub enum Target {
    Stdout,
    /// The file to create or replace (a symlink's target when writing through one is allowed).
    File(PathBuf),
    /// A device or a pipe, written in place.
    Special(PathBuf),
}

impl Target {
    /// The name to show in "wrote …".
    pub fn shown(&self) -> String {
        match self {
            Target::Stdout => "standard output".into(),
            Target::File(p) | Target::Special(p) => p.display().to_string(),
        }
    }
}

/// Check that `path` may be written: a file that exists, a symlink and a directory each need
/// `--force`, and the message says what would be replaced. `-` is standard output.
pub fn target(path: &Path, force: bool) -> Result<Target, Failure> {
    if is_dash(path) {
        return Ok(Target::Stdout);
    }
    let Ok(meta) = std::fs::symlink_metadata(path) else {
        return Ok(Target::File(path.to_path_buf()));
    };
    let shown = path.display();
    if meta.file_type().is_symlink() {
        let link = std::fs::read_link(path).unwrap_or_default();
        let dest = match path.parent() {
            Some(dir) if link.is_relative() => dir.join(&link),
            Some(_) | None => link.clone(),
        };
        let dangling = std::fs::metadata(path).is_err();
        if !force {
            return Err(Failure::Usage(if dangling {
                format!(
                    "{shown} is a symbolic link to {} (which does not exist); pass --force to create {} through it",
                    link.display(),
                    dest.display()
                )
            } else {
                format!(
                    "{shown} is a symbolic link to {}; pass --force to replace {} through it",
                    link.display(),
                    dest.display()
                )
            }));
        }
        // Through the link, with the checks for what it points at.
        return match std::fs::canonicalize(path) {
            Ok(real) => target(&real, force),
            Err(_) => Ok(Target::File(dest)),
        };
    }
    if meta.is_dir() {
        let empty = std::fs::read_dir(path)
            .map(|mut d| d.next().is_none())
            .unwrap_or(false);
        return if !force {
            Err(Failure::Usage(format!(
                "{shown} is a directory; pass --force to replace it with a file{}",
                if empty {
                    ""
                } else {
                    " (only an empty one can be replaced)"
                }
            )))
        } else if empty {
            Ok(Target::File(path.to_path_buf()))
        } else {
            Err(Failure::Usage(format!(
                "{shown} is a directory that is not empty; asmplan will not delete it"
            )))
        };
    }
    if !meta.is_file() {
        // A device or a pipe (`/dev/null`, a FIFO): written in place, never renamed over.
        return Ok(Target::Special(path.to_path_buf()));
    }
    if !force {
        return Err(Failure::Usage(format!(
            "{shown} exists; pass --force to overwrite it"
        )));
    }
    Ok(Target::File(path.to_path_buf()))
}

/// A file written beside its target, not yet in place.
pub struct Staged {
    tmp: PathBuf,
    dest: PathBuf,
}

impl Staged {
    /// Rename into place; the previous file stays until this moment.
    pub fn commit(self) -> Result<(), Failure> {
        if std::fs::symlink_metadata(&self.dest).is_ok_and(|m| m.is_dir()) {
            // Only an empty directory passes `target`; `rename` onto it needs it gone.
            let _ = std::fs::remove_dir(&self.dest);
        }
        std::fs::rename(&self.tmp, &self.dest).map_err(|e| {
            Failure::Io(format!(
                "cannot write {}: {}",
                self.dest.display(),
                crate::os::io_reason(&e)
            ))
        })
    }

    /// Give up: remove the temporary file.
    pub fn discard(self) {
        drop(self);
    }
}

impl Drop for Staged {
    /// A staged file never committed is removed (after `commit` there is nothing left).
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.tmp);
    }
}

/// Write `bytes` to a new temporary file beside `dest` (synced to disk); nothing is replaced yet.
pub fn stage(dest: &Path, bytes: &[u8]) -> Result<Staged, Failure> {
    let dir = match dest.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        Some(_) | None => PathBuf::from("."),
    };
    let base = dest
        .file_name()
        .map_or("out".into(), |n| n.to_string_lossy().into_owned());
    let fail = |e: std::io::Error| {
        Failure::Io(format!(
            "cannot write {}: {}",
            dest.display(),
            crate::os::io_reason(&e)
        ))
    };
    let mut n = 0u32;
    let (tmp, mut file) = loop {
        let tmp = dir.join(format!(".{base}.{}.{n}.tmp", std::process::id()));
        match std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)
        {
            Ok(f) => break (tmp, f),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && n < 100 => n += 1,
            Err(e) => return Err(fail(e)),
        }
    };
    if let Ok(old) = std::fs::metadata(dest)
        && old.is_file()
    {
        let _ = std::fs::set_permissions(&tmp, old.permissions());
    }
    match file.write_all(bytes).and_then(|()| file.sync_all()) {
        Ok(()) => Ok(Staged {
            tmp,
            dest: dest.to_path_buf(),
        }),
        Err(e) => {
            drop(file);
            let _ = std::fs::remove_file(&tmp);
            Err(fail(e))
        }
    }
}

/// Write `text` to `target`: atomically into a file, or to standard output.
pub fn write(target: &Target, text: &str) -> Result<(), Failure> {
    match target {
        Target::Stdout => {
            crate::out::print(text);
            Ok(())
        }
        Target::File(p) => stage(p, text.as_bytes())?.commit(),
        Target::Special(p) => std::fs::OpenOptions::new()
            .write(true)
            .open(p)
            .and_then(|mut f| f.write_all(text.as_bytes()).and_then(|()| f.flush()))
            .map_err(|e| {
                Failure::Io(format!(
                    "cannot write {}: {}",
                    p.display(),
                    crate::os::io_reason(&e)
                ))
            }),
    }
}

/// "wrote PATH (details)" on standard error: the one wording for every file written.
pub fn wrote(target: &Target, details: &str) {
    if let Target::File(p) | Target::Special(p) = target {
        if details.is_empty() {
            crate::out::eprintln(&format!("wrote {}", p.display()));
        } else {
            crate::out::eprintln(&format!("wrote {} ({details})", p.display()));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("asmplan-pipeline-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).expect("temp dir");
        d
    }

    fn entries(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .expect("ls")
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_staged_file_replaces_the_target_only_on_commit() {
        let dir = scratch("stage");
        let dest = dir.join("out.txt");
        std::fs::write(&dest, "previous").expect("write");
        let staged = stage(&dest, b"new").expect("staged");
        assert_eq!(std::fs::read_to_string(&dest).expect("read"), "previous");
        assert_eq!(
            entries(&dir).len(),
            2,
            "the staged file sits beside the target"
        );
        staged.discard();
        assert_eq!(
            entries(&dir),
            vec!["out.txt".to_string()],
            "discarded: nothing left"
        );
        assert_eq!(std::fs::read_to_string(&dest).expect("read"), "previous");
        stage(&dest, b"new")
            .expect("staged")
            .commit()
            .expect("renamed");
        assert_eq!(std::fs::read_to_string(&dest).expect("read"), "new");
        assert_eq!(entries(&dir), vec!["out.txt".to_string()]);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_failed_stage_leaves_nothing() {
        let dir = scratch("fail");
        let dest = dir.join("no/such/dir/out.txt");
        assert!(matches!(stage(&dest, b"x"), Err(Failure::Io(_))));
        assert!(entries(&dir).is_empty());
        // A device is written in place and a full one is an error, not a rename over it.
        let full = target(Path::new("/dev/full"), false).expect("a device needs no --force");
        assert!(matches!(full, Target::Special(_)));
        let err = write(&full, "x").expect_err("the device is full");
        assert!(err.message().contains("no space left on device"), "{err}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
