//! CLI tests: standard streams and files. `-` reads stdin and `-o -` writes stdout; output
//! errors are errors (a full disk via /dev/full is one line and a non-zero exit, a closed pipe
//! ends quietly with 141); files are written atomically and a symlink or a directory target
//! needs `--force`, the message saying what it would replace.

use crate::support::{asmplan, asmplan_stdin, code, root, stderr, stdout, temp_dir};
use std::fs;
use std::process::{Command, Stdio};

fn corner() -> Vec<u8> {
    fs::read(root().join("examples/corner.asm")).expect("example")
}

#[test]
fn a_dash_reads_standard_input() {
    for cmd in ["check", "plan", "lower", "run"] {
        let o = asmplan_stdin(&[cmd, "-"], &corner());
        assert_eq!(code(&o), 0, "{cmd}: {}", stderr(&o));
    }
    let o = asmplan_stdin(&["check", "-"], b"domain d { type t; pred p(q); }");
    assert_eq!(code(&o), 1);
    assert!(stderr(&o).contains("<stdin>:1:"), "{}", stderr(&o));
    let o = asmplan(&["check", "-", "-"]);
    assert_eq!(code(&o), 2, "stdin is read once: {}", stderr(&o));
}

#[test]
fn dash_o_dash_writes_standard_output_and_no_file() {
    let dir = temp_dir("dash");
    let o = Command::new(env!("CARGO_BIN_EXE_asmplan"))
        .args(["plan", "-o", "-"])
        .arg(root().join("examples/corner.asm"))
        .current_dir(&dir)
        .env("NO_COLOR", "1")
        .output()
        .expect("runs");
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let out = stdout(&o);
    assert!(
        out.starts_with('(') && out.contains("; cost = 3 (unit cost)"),
        "{out}"
    );
    assert!(
        stderr(&o).contains("plan: 3 steps"),
        "the report moves to stderr"
    );
    assert!(!dir.join("-").exists(), "no file named `-`");
    let o = asmplan(&["lower", "examples/corner.asm", "-o", "-"]);
    assert_eq!(code(&o), 0);
    assert!(stdout(&o).contains("begin_step(1);"));
    let _ = fs::remove_dir_all(&dir);
}

fn to_dev_full(args: &[&str]) -> std::process::Output {
    let full = fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    Command::new(env!("CARGO_BIN_EXE_asmplan"))
        .args(args)
        .current_dir(root())
        .env("NO_COLOR", "1")
        .stdout(Stdio::from(full))
        .stderr(Stdio::piped())
        .output()
        .expect("runs")
}

#[test]
fn a_full_disk_on_stdout_is_one_line_and_a_non_zero_exit() {
    let cases: &[&[&str]] = &[
        &["check", "--json", "examples/corner.asm"],
        &["plan", "examples/corner.asm"],
        &["plan", "--json", "examples/corner.asm"],
        &["lower", "examples/corner.asm"],
        &["run", "examples/corner.asm"],
        &["run", "--json", "examples/corner.asm"],
        &["completions", "bash"],
    ];
    for args in cases {
        let o = to_dev_full(args);
        let err = stderr(&o);
        assert_eq!(code(&o), 2, "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        let lines: Vec<&str> = err.lines().filter(|l| l.starts_with("error:")).collect();
        assert_eq!(
            lines,
            vec!["error: cannot write to standard output: no space left on device"],
            "{args:?}: {err}"
        );
    }
}

#[test]
fn a_full_disk_on_stderr_is_a_non_zero_exit() {
    let full = fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    let o = Command::new(env!("CARGO_BIN_EXE_asmplan"))
        .args(["check", "examples/corner.asm"])
        .current_dir(root())
        .stderr(Stdio::from(full))
        .output()
        .expect("runs");
    assert_eq!(code(&o), 2, "the summary line was lost");
}

#[test]
fn a_closed_pipe_ends_quietly_with_141() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_asmplan"))
        .args(["lower", "examples/frame.asm"])
        .current_dir(root())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    // Close the reading end at once, as `| head -c 0` would.
    drop(child.stdout.take());
    let o = child.wait_with_output().expect("ends");
    assert_eq!(code(&o), 141, "{}", stderr(&o));
    assert!(stderr(&o).is_empty(), "quiet: {}", stderr(&o));
}

#[test]
fn a_failed_write_leaves_the_previous_file() {
    let dir = temp_dir("atomic");
    let out = dir.join("plan.txt");
    fs::write(&out, "previous").expect("write");
    // A directory that cannot be written into: the staged file cannot be created.
    let ro = dir.join("ro");
    fs::create_dir_all(&ro).expect("dir");
    let target = ro.join("plan.txt");
    fs::write(&target, "previous").expect("write");
    let mut perms = fs::metadata(&ro).expect("meta").permissions();
    std::os::unix::fs::PermissionsExt::set_mode(&mut perms, 0o555);
    fs::set_permissions(&ro, perms).expect("chmod");
    let o = asmplan(&[
        "plan",
        "examples/corner.asm",
        "--force",
        "-o",
        target.to_str().expect("utf-8"),
    ]);
    let writable = fs::write(ro.join("probe"), "x").is_ok(); // root ignores the mode
    if !writable {
        assert_eq!(code(&o), 2, "{}", stderr(&o));
        assert!(stderr(&o).contains("cannot write"), "{}", stderr(&o));
        assert_eq!(fs::read_to_string(&target).expect("kept"), "previous");
        assert_eq!(
            fs::read_dir(&ro).expect("ls").count(),
            1,
            "no partial file left"
        );
    }
    let mut perms = fs::metadata(&ro).expect("meta").permissions();
    std::os::unix::fs::PermissionsExt::set_mode(&mut perms, 0o755);
    let _ = fs::set_permissions(&ro, perms);
    // With --force the file is replaced whole, and nothing else is left beside it.
    let o = asmplan(&[
        "plan",
        "examples/corner.asm",
        "--force",
        "-o",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        fs::read_to_string(&out)
            .expect("written")
            .contains("; cost = 3")
    );
    assert!(
        stderr(&o).starts_with(&format!("wrote {}", out.display())),
        "{}",
        stderr(&o)
    );
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn a_symlink_or_directory_target_needs_force_and_is_named() {
    let dir = temp_dir("links");
    let real = dir.join("real.rhai");
    let link = dir.join("link.rhai");
    std::os::unix::fs::symlink("real.rhai", &link).expect("symlink");
    let l = link.to_str().expect("utf-8");
    // A dangling link: refused, and its target is not created.
    let o = asmplan(&["lower", "examples/corner.asm", "-o", l]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("is a symbolic link to real.rhai"),
        "{}",
        stderr(&o)
    );
    assert!(!real.exists(), "the link's target was not created");
    // With --force it writes through the link; the link stays a link.
    let o = asmplan(&["lower", "examples/corner.asm", "-o", l, "--force"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert!(
        fs::read_to_string(&real)
            .expect("through")
            .contains("begin_step(1);")
    );
    assert!(
        fs::symlink_metadata(&link)
            .expect("link")
            .file_type()
            .is_symlink()
    );
    // A directory: refused without --force, named as a directory.
    let sub = dir.join("sub");
    fs::create_dir_all(sub.join("keep")).expect("dirs");
    let o = asmplan(&[
        "plan",
        "examples/corner.asm",
        "-o",
        sub.to_str().expect("utf-8"),
    ]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("is a directory"), "{}", stderr(&o));
    let o = asmplan(&[
        "plan",
        "examples/corner.asm",
        "--force",
        "-o",
        sub.to_str().expect("utf-8"),
    ]);
    assert_eq!(code(&o), 2, "a non-empty directory is never deleted");
    assert!(sub.join("keep").is_dir());
    let _ = fs::remove_dir_all(&dir);
}
