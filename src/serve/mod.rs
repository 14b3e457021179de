//! `asmplan serve [DIR]`: the workbench, a single-page app over the `.asm` files of DIR served
//! on loopback. This module binds, prints the URL with its per-run token and accepts
//! connections; `http` reads and writes HTTP/1.1, `guard` holds the security checks, `api`
//! the endpoints, `child` runs the CLI itself for the answers, `files` the confined file IO,
//! `assets` the embedded front end (built from `web/`, so cargo needs no node).
//!
//! Why no axum/tokio: CI has 2 cores and 90 minutes for everything, and axum + tokio + hyper
//! add some 60 crates and minutes of compilation for a server that has one local user. A
//! small synchronous server is enough; but tiny_http hides the socket, and the security
//! brief needs it (a closed connection must cancel its run, which takes peeking at the
//! socket while the work runs). So the server is std::net with one thread per connection
//! (bounded), `Connection: close` on every response, and the one crate `httparse` (no
//! dependencies, the parser under hyper) for the request head.

mod assets;
mod child;
mod files;
mod guard;
mod http;

pub(crate) mod api;

use crate::app::failure::exit;
use std::net::TcpListener;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

/// At most this many connections are served at once; more get 503.
const MAX_CONNECTIONS: usize = 32;

/// What every connection thread shares.
pub(crate) struct Shared {
    pub root: PathBuf,
    pub token: String,
    pub guard: guard::Hosts,
    pub jobs: AtomicUsize,
    pub job_timeout: std::time::Duration,
}

pub fn run(args: &crate::cli::ServeArgs) -> u8 {
    let dir = args.dir.clone().unwrap_or_else(|| PathBuf::from("."));
    let root = match files::root(&dir) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return exit::USAGE;
        }
    };
    let token = match guard::new_token() {
        Ok(t) => t,
        Err(e) => {
            eprintln!("error: cannot make a token: {e}");
            return exit::USAGE;
        }
    };
    let listener = match TcpListener::bind(args.addr) {
        Ok(l) => l,
        Err(e) => {
            eprintln!(
                "error: cannot listen on {}: {}",
                args.addr,
                crate::os::io_reason(&e)
            );
            return exit::USAGE;
        }
    };
    let bound = match listener.local_addr() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("error: cannot read the bound address: {e}");
            return exit::USAGE;
        }
    };
    if !bound.ip().is_loopback() {
        eprintln!(
            "warning: listening on {bound}, which is not loopback: anyone who can reach this \
             address and learns the token can read and write the .asm files of {}",
            root.display()
        );
    }
    let url = format!("http://{}/?token={token}", guard::url_host(bound));
    // The first line of stdout is the URL (tests and scripts read it); nothing else goes there.
    println!("{url}");
    eprintln!(
        "asmplan serve: the workbench for {} (Ctrl-C stops it)",
        root.display()
    );
    if args.open {
        open_browser(&url);
    }
    let shared = Arc::new(Shared {
        root,
        token,
        guard: guard::Hosts::new(bound),
        jobs: AtomicUsize::new(0),
        job_timeout: std::time::Duration::from_secs(args.job_timeout.max(1)),
    });
    let open = Arc::new(AtomicUsize::new(0));
    for stream in listener.incoming() {
        let Ok(stream) = stream else { continue };
        if open.fetch_add(1, Ordering::SeqCst) >= MAX_CONNECTIONS {
            open.fetch_sub(1, Ordering::SeqCst);
            http::refuse_busy(stream);
            continue;
        }
        let (shared, open) = (shared.clone(), open.clone());
        std::thread::spawn(move || {
            api::serve_connection(stream, &shared);
            open.fetch_sub(1, Ordering::SeqCst);
        });
    }
    exit::OK
}

/// `--open`: hand the URL to the desktop's opener; failing to is a warning, not an error.
fn open_browser(url: &str) {
    let opener = if cfg!(target_os = "macos") {
        "open"
    } else {
        "xdg-open"
    };
    if let Err(e) = std::process::Command::new(opener)
        .arg(url)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
    {
        eprintln!("warning: cannot start {opener} to open the browser: {e}; open the URL above");
    }
}
