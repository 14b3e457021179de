//! What the binary asks of the operating system beyond reading and writing files: the
//! machine's memory (the default planner budget), the Ctrl-C flag, and OS errors in words.
//! A leaf: it knows the exit codes of `app` and nothing else of the binary.

use crate::app::exit;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// An IO error in the words the diagnostics use ("no such file", "permission denied"…).
pub fn io_reason(e: &std::io::Error) -> String {
    use std::io::ErrorKind;
    let kind = e.kind();
    if kind == ErrorKind::NotFound {
        "no such file".to_string()
    } else if kind == ErrorKind::PermissionDenied {
        "permission denied".to_string()
    } else if kind == ErrorKind::IsADirectory {
        "is a directory".to_string()
    } else if kind == ErrorKind::StorageFull {
        "no space left on device".to_string()
    } else {
        e.to_string()
    }
}

/// The memory budget when `--max-memory` is not given: half the machine's memory
/// (`MemTotal` in /proc/meminfo), else the planner's fallback. Documented in docs/cli.md.
pub fn default_memory_mb() -> usize {
    let total_kb = std::fs::read_to_string("/proc/meminfo").ok().and_then(|m| {
        m.lines()
            .find(|l| l.starts_with("MemTotal:"))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|v| v.parse::<usize>().ok())
    });
    match total_kb {
        Some(kb) if kb >= 2048 => kb / 1024 / 2,
        _ => planner::DEFAULT_MAX_MEMORY_MB,
    }
}

/// The flag raised by Ctrl-C. The handler is installed once, here in the root: the first
/// Ctrl-C asks the planner to stop (it does within 0.2 s and the command prints what it had,
/// exiting 4); if the process is still running a second later (it was past planning, e.g.
/// simulating), it exits 4 itself.
pub fn cancel_flag() -> Arc<AtomicBool> {
    static FLAG: std::sync::OnceLock<Arc<AtomicBool>> = std::sync::OnceLock::new();
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        let raised = flag.clone();
        // Another handler (the REPL's) may own Ctrl-C already; then it does the cancelling.
        let _ = ctrlc::set_handler(move || {
            raised.store(true, Ordering::SeqCst);
            std::thread::sleep(Duration::from_secs(1));
            eprintln!("error: cancelled");
            std::process::exit(i32::from(exit::LIMIT));
        });
        flag
    })
    .clone()
}
