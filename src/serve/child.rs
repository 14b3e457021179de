//! Answers by the CLI itself: the editor's text is written to a private temporary folder
//! under its DIR-relative name, and this same binary runs `check|plan|lower|run --json` on
//! it, so every endpoint's JSON is the CLI's JSON by construction. Running it as a child
//! process is also what makes a run cancellable: the physics sandbox has no cancel hook, but
//! a child can be killed when the page closes its connection or the time bound passes.

use super::http;
use std::io::Read;
use std::net::TcpStream;
use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A child's output past this is cut and the child stopped.
const MAX_OUTPUT: usize = 64 * 1024 * 1024;

pub struct Job<'a> {
    /// CLI arguments before the file name (`["plan", "--json"]`).
    pub args: Vec<String>,
    /// Arguments after it.
    pub tail: Vec<String>,
    /// The file's DIR-relative name, as diagnostics will show it.
    pub rel: &'a str,
    pub text: &'a str,
    pub limit: Duration,
    /// Name of an output file the child writes in its folder (the run's `--trace`), read back.
    pub output_file: Option<&'a str>,
}

pub struct Finished {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
    pub output_file: Option<String>,
}

pub enum Ended {
    Finished(Finished),
    /// The page closed its connection: the child was killed.
    Cancelled,
    /// The time bound passed: the child was killed.
    TimedOut(Duration),
    Failed(String),
}

/// A private folder: a random name, created (not reused), removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new() -> std::io::Result<TempDir> {
        let name = format!(
            "asmplan-serve-{}-{}",
            std::process::id(),
            super::guard::new_token()?
        );
        let p = std::env::temp_dir().join(name);
        std::fs::create_dir(&p)?;
        Ok(TempDir(p))
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn reader(mut r: impl Read + Send + 'static) -> std::thread::JoinHandle<Vec<u8>> {
    std::thread::spawn(move || {
        let mut out = Vec::new();
        let _ = r.by_ref().take(MAX_OUTPUT as u64).read_to_end(&mut out);
        // Drain the rest so the child never blocks on a full pipe.
        let _ = std::io::copy(&mut r, &mut std::io::sink());
        out
    })
}

/// Run `job` and wait, watching `conn` for a close and the clock for the bound.
pub fn run(job: &Job<'_>, conn: &TcpStream) -> Ended {
    let tmp = match TempDir::new() {
        Ok(t) => t,
        Err(e) => return Ended::Failed(format!("cannot make a temporary folder: {e}")),
    };
    let file = tmp.0.join(job.rel);
    if let Some(parent) = file.parent()
        && let Err(e) = std::fs::create_dir_all(parent)
    {
        return Ended::Failed(format!("cannot make a temporary folder: {e}"));
    }
    if let Err(e) = std::fs::write(&file, job.text) {
        return Ended::Failed(format!("cannot write a temporary copy: {e}"));
    }
    let exe = match std::env::current_exe() {
        Ok(e) => e,
        Err(e) => return Ended::Failed(format!("cannot find this program's file: {e}")),
    };
    let mut cmd = Command::new(exe);
    cmd.arg("--color")
        .arg("never")
        .args(&job.args)
        .arg(job.rel)
        .args(&job.tail)
        .current_dir(&tmp.0)
        .env("NO_COLOR", "1")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let mut child = match cmd.spawn() {
        Ok(c) => c,
        Err(e) => return Ended::Failed(format!("cannot start the CLI: {e}")),
    };
    let out = child.stdout.take().map(reader);
    let err = child.stderr.take().map(reader);
    let start = Instant::now();
    let mut last_peek = Instant::now();
    let status = loop {
        match child.try_wait() {
            Ok(Some(s)) => break s,
            Ok(None) => {}
            Err(e) => {
                let _ = child.kill();
                let _ = child.wait();
                return Ended::Failed(format!("lost the CLI process: {e}"));
            }
        }
        if start.elapsed() > job.limit {
            let _ = child.kill();
            let _ = child.wait();
            return Ended::TimedOut(job.limit);
        }
        if last_peek.elapsed() > Duration::from_millis(100) {
            last_peek = Instant::now();
            if http::peer_closed(conn) {
                let _ = child.kill();
                let _ = child.wait();
                return Ended::Cancelled;
            }
        }
        std::thread::sleep(Duration::from_millis(15));
    };
    let text = |h: Option<std::thread::JoinHandle<Vec<u8>>>| {
        h.and_then(|h| h.join().ok())
            .map(|b| String::from_utf8_lossy(&b).into_owned())
            .unwrap_or_default()
    };
    let stdout = text(out);
    let stderr = text(err);
    let output_file = job
        .output_file
        .and_then(|name| std::fs::read_to_string(tmp.0.join(name)).ok());
    Ended::Finished(Finished {
        // A child killed by a signal has no code; -1 says so.
        code: status.code().unwrap_or(-1),
        stdout,
        stderr,
        output_file,
    })
}
