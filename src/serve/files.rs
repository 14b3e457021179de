//! The workbench's file IO, confined to DIR: a requested path is relative, made of plain names
//! only (no `..`, `.`, root or drive), names a `.asm` file, and resolves (symlinks followed)
//! inside DIR; saves are atomic (a temporary file beside the target, then a rename) and never
//! go through a symlink. Listing walks DIR without following symlinks.

use std::path::{Component, Path, PathBuf};

/// Files larger than this are neither read nor written.
pub const MAX_FILE: usize = 4 * 1024 * 1024;
const MAX_LISTED: usize = 2000;
const MAX_DEPTH: usize = 8;

/// DIR resolved once: every later check compares against this canonical path.
pub fn root(dir: &Path) -> Result<PathBuf, String> {
    let root = dir.canonicalize().map_err(|e| {
        format!(
            "cannot serve {}: {}",
            dir.display(),
            crate::os::io_reason(&e)
        )
    })?;
    if !root.is_dir() {
        return Err(format!("cannot serve {}: not a folder", dir.display()));
    }
    Ok(root)
}

/// A request's path made safe: plain components, `.asm`, inside `root`. `must_exist` for
/// reads; for writes the parent must exist and the target must not be a symlink.
pub fn confine(root: &Path, rel: &str, must_exist: bool) -> Result<PathBuf, String> {
    let p = plain(rel)?;
    let joined = root.join(p);
    let inside = |q: &Path| -> Result<(), String> {
        if q.starts_with(root) {
            Ok(())
        } else {
            Err(format!(
                "{rel:?} leads outside the served folder (a symlink?)"
            ))
        }
    };
    if must_exist {
        let real = joined
            .canonicalize()
            .map_err(|e| format!("{rel}: {}", crate::os::io_reason(&e)))?;
        inside(&real)?;
        Ok(real)
    } else {
        let parent = joined
            .parent()
            .ok_or_else(|| format!("{rel:?} has no folder"))?;
        let real_parent = parent
            .canonicalize()
            .map_err(|e| format!("{rel}: its folder: {}", crate::os::io_reason(&e)))?;
        inside(&real_parent)?;
        let name = joined
            .file_name()
            .ok_or_else(|| format!("{rel:?} has no file name"))?;
        let target = real_parent.join(name);
        if target
            .symlink_metadata()
            .is_ok_and(|m| m.file_type().is_symlink())
        {
            return Err(format!(
                "{rel:?} is a symlink; the server does not write through one"
            ));
        }
        Ok(target)
    }
}

/// A relative `.asm` path of plain names only (no `..`, `.`, root, drive, backslash, NUL).
pub fn plain(rel: &str) -> Result<&Path, String> {
    if rel.is_empty() || rel.len() > 1024 || rel.contains('\0') || rel.contains('\\') {
        return Err(format!("{rel:?} is not a file path this server accepts"));
    }
    let p = Path::new(rel);
    if !p.components().all(|c| matches!(c, Component::Normal(_))) {
        return Err(format!(
            "{rel:?} must be a path inside the served folder (no `..`, `.` or leading `/`)"
        ));
    }
    if p.extension().is_none_or(|e| e != "asm") {
        return Err(format!("{rel:?} is not a .asm file"));
    }
    Ok(p)
}

/// Read a confined file, bounded in size.
pub fn read(root: &Path, rel: &str) -> Result<String, (u16, String)> {
    let path = confine(root, rel, true).map_err(|e| (403, e))?;
    let meta = path
        .metadata()
        .map_err(|e| (404, format!("{rel}: {}", crate::os::io_reason(&e))))?;
    if !meta.is_file() {
        return Err((404, format!("{rel}: not a file")));
    }
    if meta.len() > MAX_FILE as u64 {
        return Err((
            413,
            format!("{rel}: over the file size limit of {MAX_FILE} bytes"),
        ));
    }
    let bytes =
        std::fs::read(&path).map_err(|e| (404, format!("{rel}: {}", crate::os::io_reason(&e))))?;
    // As the CLI reads: invalid UTF-8 becomes U+FFFD, reported by `check` at its place.
    Ok(String::from_utf8_lossy(&bytes).into_owned())
}

/// Save atomically: write `.NAME.asmplan-save-N` beside the target, sync, rename over it.
pub fn save(root: &Path, rel: &str, text: &str) -> Result<(), (u16, String)> {
    if text.len() > MAX_FILE {
        return Err((
            413,
            format!("{rel}: over the file size limit of {MAX_FILE} bytes"),
        ));
    }
    let target = confine(root, rel, false).map_err(|e| (403, e))?;
    // The CLI's atomic write: a synced temporary file beside the target, renamed into place.
    crate::pipeline::stage(&target, text.as_bytes())
        .and_then(crate::pipeline::Staged::commit)
        .map_err(|f| (500, format!("cannot save {rel}: {f}")))?;
    Ok(())
}

/// The `.asm` files under `root`, relative, `/`-separated, sorted; symlinks, dot folders,
/// `target` and `node_modules` are skipped.
pub fn list(root: &Path) -> Vec<(String, u64)> {
    let mut out = Vec::new();
    let mut stack = vec![(root.to_path_buf(), 0usize)];
    while let Some((dir, depth)) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for e in entries.flatten() {
            let Ok(ft) = e.file_type() else { continue };
            let name = e.file_name().to_string_lossy().into_owned();
            if name.starts_with('.') || ft.is_symlink() {
                continue;
            }
            let path = e.path();
            if ft.is_dir() {
                if depth < MAX_DEPTH && name != "target" && name != "node_modules" {
                    stack.push((path, depth + 1));
                }
            } else if ft.is_file() && name.ends_with(".asm") && out.len() < MAX_LISTED {
                let rel = path
                    .strip_prefix(root)
                    .map(|r| {
                        r.components()
                            .map(|c| c.as_os_str().to_string_lossy().into_owned())
                            .collect::<Vec<_>>()
                            .join("/")
                    })
                    .unwrap_or_default();
                let size = e.metadata().map(|m| m.len()).unwrap_or(0);
                out.push((rel, size));
            }
        }
    }
    out.sort();
    out
}
