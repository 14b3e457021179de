//! Checked writes to standard output and standard error. A closed reader (`| head`) ends the
//! process quietly with status 141 (128 + SIGPIPE, as a shell reports it); any other failure
//! (a full disk) is reported once on stderr and makes the exit status non-zero, so that no
//! command exits 0 having lost output. Nothing else in the binary uses `print!`.

use crate::app::exit;
use std::io::{ErrorKind, Write};
use std::sync::atomic::{AtomicBool, Ordering};

/// Some output could not be written.
static LOST: AtomicBool = AtomicBool::new(false);

fn broken_pipe() -> ! {
    std::process::exit(i32::from(exit::BROKEN_PIPE))
}

/// Write `text` to standard output and flush it.
pub fn print(text: &str) {
    if LOST.load(Ordering::Relaxed) {
        return;
    }
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        if e.kind() == ErrorKind::BrokenPipe {
            broken_pipe();
        }
        LOST.store(true, Ordering::Relaxed);
        let _ = writeln!(
            std::io::stderr(),
            "error: cannot write to standard output: {}",
            crate::os::io_reason(&e)
        );
    }
}

/// `print` with a newline.
pub fn println(text: &str) {
    print(&format!("{text}\n"));
}

/// Write `text` to standard error.
pub fn eprint(text: &str) {
    if text.is_empty() {
        return;
    }
    let mut err = std::io::stderr().lock();
    if let Err(e) = err.write_all(text.as_bytes()).and_then(|()| err.flush()) {
        if e.kind() == ErrorKind::BrokenPipe {
            broken_pipe();
        }
        // Nowhere left to say it: the exit status has to.
        LOST.store(true, Ordering::Relaxed);
    }
}

/// `eprint` with a newline.
pub fn eprintln(text: &str) {
    eprint(&format!("{text}\n"));
}

/// The exit status to end with: `code`, or 2 when output was lost and `code` said success.
pub fn finish(code: u8) -> u8 {
    if LOST.load(Ordering::Relaxed) && code == exit::OK {
        exit::USAGE
    } else {
        code
    }
}
