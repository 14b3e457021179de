//! HTTP tests of `asmplan serve`: the real binary on port 0 over a temporary folder, driven
//! by a raw HTTP/1.1 client (raw, so that tests can send what a browser would not: a foreign
//! Host, a traversal path, an oversize body). Every endpoint, every security check.

mod client;

use client::Server;
use serde_json::Value;
use std::path::Path;
use std::time::{Duration, Instant};

const FRAME: &str = include_str!("../../examples/frame.asm");

fn folder() -> tempdir::Dir {
    let d = tempdir::Dir::new("http");
    std::fs::create_dir_all(d.path().join("examples")).expect("mkdir");
    for f in ["frame.asm", "two_arms.asm", "no_plan_conflict.asm"] {
        std::fs::copy(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("examples")
                .join(f),
            d.path().join("examples").join(f),
        )
        .expect("copy an example");
    }
    d
}

mod tempdir {
    /// A folder under the system's temporary folder, removed at the end.
    pub struct Dir(std::path::PathBuf);
    impl Dir {
        pub fn new(tag: &str) -> Dir {
            let p = std::env::temp_dir().join(format!(
                "asmplan-web-{tag}-{}-{:?}",
                std::process::id(),
                std::thread::current().id()
            ));
            let _ = std::fs::remove_dir_all(&p);
            std::fs::create_dir_all(&p).expect("mkdir");
            Dir(p)
        }
        pub fn path(&self) -> &std::path::Path {
            &self.0
        }
    }
    impl Drop for Dir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

fn cli_json(dir: &Path, args: &[&str]) -> Value {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_asmplan"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run the CLI");
    serde_json::from_slice(&out.stdout).expect("the CLI printed JSON")
}

#[test]
fn the_page_and_its_assets_need_the_token_and_carry_a_strict_policy() {
    let dir = folder();
    let s = Server::start(dir.path(), &[]);
    let page = s.get(&format!("/?token={}", s.token));
    assert_eq!(page.status, 200);
    assert!(page.body.contains(&format!("content=\"{}\"", s.token)));
    let csp = page.header("content-security-policy").unwrap_or_default();
    assert!(
        csp.contains("default-src 'none'") && csp.contains("script-src 'self'"),
        "{csp}"
    );
    assert_eq!(
        page.header("referrer-policy").as_deref(),
        Some("no-referrer")
    );
    let js = s.get(&format!("/app.js?token={}", s.token));
    assert_eq!(js.status, 200);
    assert!(js.body.len() > 100_000, "the bundle is embedded");
    let lic = s.get(&format!("/licenses.txt?token={}", s.token));
    assert!(lic.body.contains("three@") && lic.body.contains("@codemirror/view@"));
    // Without the token, or with a wrong one: 401, for the page and for the API.
    assert_eq!(s.get("/").status, 401);
    assert_eq!(s.get("/api/files").status, 401);
    assert_eq!(s.get("/api/files?token=00").status, 401);
    let wrong = s.raw(&format!(
        "GET /api/files HTTP/1.1\r\nHost: {}\r\nX-Asmplan-Token: {}x\r\n\r\n",
        s.host(),
        &s.token[..s.token.len() - 1]
    ));
    assert_eq!(wrong.status, 401);
    assert!(wrong.body.contains("token"));
}

#[test]
fn foreign_hosts_and_origins_are_refused() {
    let dir = folder();
    let s = Server::start(dir.path(), &[]);
    let body = serde_json::json!({"path": "examples/frame.asm", "text": FRAME}).to_string();
    // DNS rebinding: the right token, but another name in Host.
    let r = s.raw(&format!(
        "GET /api/files HTTP/1.1\r\nHost: evil.example:{}\r\nX-Asmplan-Token: {}\r\n\r\n",
        s.port, s.token
    ));
    assert_eq!(r.status, 421, "{}", r.body);
    // CSRF: another site's page posting to the server.
    let r = s.raw(&format!(
        "POST /api/check HTTP/1.1\r\nHost: {}\r\nOrigin: http://evil.example\r\nX-Asmplan-Token: {}\r\n\
         Content-Type: application/json\r\nContent-Length: {}\r\n\r\n{body}",
        s.host(),
        s.token,
        body.len()
    ));
    assert_eq!(r.status, 403, "{}", r.body);
    assert!(r.body.contains("Origin"));
    let r = s.raw(&format!(
        "GET /api/files HTTP/1.1\r\nHost: {}\r\nSec-Fetch-Site: cross-site\r\nX-Asmplan-Token: {}\r\n\r\n",
        s.host(),
        s.token
    ));
    assert_eq!(r.status, 403);
    // The server's own origin is fine, as is localhost for a loopback server.
    let r = s.raw(&format!(
        "GET /api/files HTTP/1.1\r\nHost: localhost:{}\r\nOrigin: http://localhost:{}\r\nX-Asmplan-Token: {}\r\n\r\n",
        s.port, s.port, s.token
    ));
    assert_eq!(r.status, 200, "{}", r.body);
}

#[test]
fn paths_are_confined_to_the_folder() {
    let dir = folder();
    let outside = tempdir::Dir::new("outside");
    std::fs::write(outside.path().join("secret.asm"), "secret").expect("write");
    std::os::unix::fs::symlink(
        outside.path().join("secret.asm"),
        dir.path().join("link.asm"),
    )
    .expect("symlink");
    std::os::unix::fs::symlink(outside.path(), dir.path().join("out")).expect("symlink");
    let s = Server::start(dir.path(), &[]);
    for p in [
        "../secret.asm",
        "%2e%2e/secret.asm",
        "examples/../../secret.asm",
        "/etc/passwd",
        "link.asm",
        "out/secret.asm",
        "examples/frame.txt",
        "./examples/frame.asm",
    ] {
        let r = s.get(&format!("/api/file?path={p}&token={}", s.token));
        assert_eq!(r.status, 403, "{p}: {}", r.body);
        assert!(!r.body.contains("secret\""), "{p}");
    }
    // Writes: not through a symlink, not outside, not over anything but `.asm`.
    for p in ["link.asm", "out/new.asm", "../new.asm", "examples/x.sh"] {
        let r = s.put(&format!("/api/file?path={p}"), "x");
        assert_eq!(r.status, 403, "{p}: {}", r.body);
    }
    assert_eq!(
        std::fs::read_to_string(outside.path().join("secret.asm")).expect("read"),
        "secret"
    );
    assert!(!outside.path().join("new.asm").exists());
    // Listing skips the symlinks.
    let files = s.get_json("/api/files");
    let names: Vec<&str> = files["files"]
        .as_array()
        .expect("files")
        .iter()
        .filter_map(|f| f["path"].as_str())
        .collect();
    assert_eq!(
        names,
        [
            "examples/frame.asm",
            "examples/no_plan_conflict.asm",
            "examples/two_arms.asm"
        ]
    );
    // An answer's file name is confined the same way (it names the temporary copy).
    let body = serde_json::json!({"path": "../x.asm", "text": FRAME});
    assert_eq!(s.post("/api/check", &body).status, 400);
}

#[test]
fn bodies_and_files_are_bounded() {
    let dir = folder();
    std::fs::write(dir.path().join("big.asm"), vec![b'/'; 5 * 1024 * 1024]).expect("write");
    let s = Server::start(dir.path(), &[]);
    // Announced oversize: refused before the body is read.
    let r = s.raw(&format!(
        "PUT /api/file?path=examples/frame.asm HTTP/1.1\r\nHost: {}\r\nX-Asmplan-Token: {}\r\n\
         Content-Length: {}\r\n\r\nxx",
        s.host(),
        s.token,
        64 * 1024 * 1024
    ));
    assert_eq!(r.status, 413, "{}", r.body);
    let r = s.raw(&format!(
        "PUT /api/file?path=examples/frame.asm HTTP/1.1\r\nHost: {}\r\nX-Asmplan-Token: {}\r\n\
         Transfer-Encoding: chunked\r\n\r\n2\r\nxx\r\n0\r\n\r\n",
        s.host(),
        s.token
    ));
    assert_eq!(r.status, 411);
    // A body under the request limit but over the file limit.
    let big = "/".repeat(5 * 1024 * 1024);
    assert_eq!(s.put("/api/file?path=examples/frame.asm", &big).status, 413);
    assert_eq!(
        std::fs::read_to_string(dir.path().join("examples/frame.asm")).expect("read"),
        FRAME,
        "nothing was written"
    );
    assert_eq!(
        s.get(&format!("/api/file?path=big.asm&token={}", s.token))
            .status,
        413
    );
    let head = format!(
        "GET /api/files HTTP/1.1\r\nHost: {}\r\nX-Asmplan-Token: {}\r\nX-Pad: {}\r\n\r\n",
        s.host(),
        s.token,
        "a".repeat(20_000)
    );
    assert_eq!(s.raw(&head).status, 413);
    assert_eq!(s.raw("NONSENSE\r\n\r\n").status, 400);
}

#[test]
fn files_are_read_and_saved_atomically() {
    let dir = folder();
    let s = Server::start(dir.path(), &[]);
    let r = s.get_json("/api/files");
    assert!(r["dir"].as_str().is_some());
    let f = s.get_json("/api/file?path=examples/frame.asm");
    assert_eq!(f["text"].as_str(), Some(FRAME));
    let edited = FRAME.replace("300", "310");
    let r = s.put("/api/file?path=examples/frame.asm", &edited);
    assert_eq!(r.status, 200, "{}", r.body);
    assert_eq!(
        std::fs::read_to_string(dir.path().join("examples/frame.asm")).expect("read"),
        edited
    );
    // A new file in an existing folder; no temporary file is left beside it.
    assert_eq!(
        s.put("/api/file?path=examples/new.asm", "// new\n").status,
        200
    );
    let left: Vec<String> = std::fs::read_dir(dir.path().join("examples"))
        .expect("ls")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(left.is_empty(), "{left:?}");
    assert_eq!(s.put("/api/file?path=nowhere/new.asm", "x").status, 403);
    assert_eq!(
        s.get(&format!(
            "/api/file?path=examples/none.asm&token={}",
            s.token
        ))
        .status,
        403
    );
    assert_eq!(
        s.get(&format!("/api/nothing?token={}", s.token)).status,
        404
    );
    assert_eq!(
        s.raw(&format!(
            "DELETE /api/file?path=examples/frame.asm&token={} HTTP/1.1\r\nHost: {}\r\n\r\n",
            s.token,
            s.host()
        ))
        .status,
        405
    );
    let p = s.get_json("/api/prelude");
    assert!(
        p["preludes"][0]["text"]
            .as_str()
            .is_some_and(|t| t.contains("action"))
    );
}

#[test]
fn check_answers_exactly_as_the_cli() {
    let dir = folder();
    let s = Server::start(dir.path(), &[]);
    let typo = FRAME.replace("corner90(bottom, right)", "corner9(bottom, right)");
    std::fs::write(dir.path().join("examples/typo.asm"), &typo).expect("write");
    let body = serde_json::json!({"path": "examples/typo.asm", "text": typo});
    let r = s.post("/api/check", &body);
    assert_eq!(r.status, 200, "{}", r.body);
    assert_eq!(r.header("x-asmplan-exit").as_deref(), Some("1"));
    let served: Value = serde_json::from_str(&r.body).expect("json");
    let cli = cli_json(dir.path(), &["check", "--json", "examples/typo.asm"]);
    assert_eq!(served, cli, "the same JSON as `asmplan check --json`");
    let text = r.body.to_string();
    assert!(
        text.contains("corner9") && text.contains("\"line\":22") || text.contains("\"line\": 22"),
        "{text}"
    );
    let ok = s.post(
        "/api/check",
        &serde_json::json!({"path": "examples/frame.asm", "text": FRAME}),
    );
    assert_eq!(ok.header("x-asmplan-exit").as_deref(), Some("0"));
    assert_eq!(
        serde_json::from_str::<Value>(&ok.body).expect("json"),
        cli_json(dir.path(), &["check", "--json", "examples/frame.asm"])
    );
    assert_eq!(s.post_raw("/api/check", "{not json").status, 400);
}

/// Plan JSON without the timings, which differ run to run.
fn timeless(mut v: Value) -> Value {
    if let Some(st) = v.get_mut("stats").and_then(Value::as_object_mut) {
        st.remove("phases_ms");
    }
    v
}

#[test]
fn plan_and_lower_answer_as_the_cli() {
    let dir = folder();
    let s = Server::start(dir.path(), &[]);
    let body = serde_json::json!({"path": "examples/frame.asm", "text": FRAME});
    let r = s.post("/api/plan", &body);
    assert_eq!(r.status, 200, "{}", r.body);
    let served: Value = serde_json::from_str(&r.body).expect("json");
    assert_eq!(served["outcome"], "solved");
    assert_eq!(served["n_steps"], 8);
    let cli = cli_json(dir.path(), &["plan", "--json", "examples/frame.asm"]);
    assert_eq!(timeless(served), timeless(cli));
    let l = s.post("/api/lower", &body);
    assert_eq!(l.status, 200, "{}", l.body);
    let lowered: Value = serde_json::from_str(&l.body).expect("json");
    let script = lowered["script"].as_str().expect("script");
    let cli_script = std::process::Command::new(env!("CARGO_BIN_EXE_asmplan"))
        .args(["lower", "examples/frame.asm"])
        .current_dir(dir.path())
        .output()
        .expect("lower");
    assert_eq!(script, String::from_utf8_lossy(&cli_script.stdout));
    let ops: Vec<&Value> = lowered["map"]["lines"]
        .as_array()
        .expect("lines")
        .iter()
        .filter(|l| l["kind"] == "op")
        .collect();
    assert_eq!(ops.len(), 8);
    assert_eq!(ops[0]["step"], 1);
    assert!(
        lowered["map"]["actions"]
            .as_array()
            .is_some_and(|a| a.iter().any(|f| f["name"] == "PickAndPlace"))
    );
    // No plan: the CLI's "unsolvable" JSON, with the goals' diagnostics.
    let np =
        std::fs::read_to_string(dir.path().join("examples/no_plan_conflict.asm")).expect("read");
    let r = s.post(
        "/api/plan",
        &serde_json::json!({"path": "examples/no_plan_conflict.asm", "text": np}),
    );
    let v: Value = serde_json::from_str(&r.body).expect("json");
    assert_eq!(v["outcome"], "unsolvable", "{v}");
    assert!(
        v["error"]["diagnostics"]
            .as_array()
            .is_some_and(|d| !d.is_empty())
    );
    assert_eq!(r.header("x-asmplan-exit").as_deref(), Some("3"));
    let r = s.post(
        "/api/lower",
        &serde_json::json!({"path": "examples/no_plan_conflict.asm", "text": np}),
    );
    assert_eq!(r.status, 422);
    assert!(r.body.contains("nothing to lower"), "{}", r.body);
}

#[test]
fn run_replays_and_reports_faults() {
    let dir = folder();
    let s = Server::start(dir.path(), &[]);
    let r = s.post(
        "/api/run",
        &serde_json::json!({"path": "examples/frame.asm", "text": FRAME}),
    );
    assert_eq!(r.status, 200, "{}", r.body);
    let v: Value = serde_json::from_str(&r.body).expect("json");
    assert_eq!(v["run"]["verdict"], "all_verified", "{}", v["stderr"]);
    assert_eq!(v["run"]["welds"].as_array().map(Vec::len), Some(4));
    assert_eq!(v["trace"]["format"], "asmplan-trace");
    assert!(
        v["trace"]["frames"]
            .as_array()
            .is_some_and(|t| t.len() >= 30)
    );
    assert!(
        v["run"]["sketch"]["tubes"]
            .as_array()
            .is_some_and(|t| t.len() == 4)
    );
    let r = s.post(
        "/api/run",
        &serde_json::json!({"path": "examples/frame.asm", "text": FRAME, "faults": ["slip:bottom"]}),
    );
    let v: Value = serde_json::from_str(&r.body).expect("json");
    assert_eq!(v["run"]["verdict"], "execution_failed");
    assert!(
        v["run"]["failure"]["step"].is_number(),
        "{}",
        v["run"]["failure"]
    );
    assert_eq!(v["exit"], 5);
    let r = s.post(
        "/api/run",
        &serde_json::json!({"path": "examples/frame.asm", "text": FRAME, "faults": ["--force"]}),
    );
    assert_eq!(r.status, 400);
    let r = s.post(
        "/api/run",
        &serde_json::json!({"path": "examples/frame.asm", "text": FRAME, "faults": ["wobble:bottom"]}),
    );
    // The CLI's own refusal: a usage error, as JSON (exit 2).
    let v: Value = serde_json::from_str(&r.body).expect("json");
    assert_eq!(v["exit"], 2, "{}", r.body);
}

#[test]
fn a_closed_connection_cancels_its_run_and_the_time_bound_stops_one() {
    let dir = folder();
    let s = Server::start(dir.path(), &["--job-timeout", "600"]);
    let two = std::fs::read_to_string(dir.path().join("examples/two_arms.asm")).expect("read");
    let body = serde_json::json!({"path": "examples/two_arms.asm", "text": two}).to_string();
    let mut conn = std::net::TcpStream::connect(("127.0.0.1", s.port)).expect("connect");
    use std::io::Write;
    write!(
        conn,
        "POST /api/run HTTP/1.1\r\nHost: {}\r\nX-Asmplan-Token: {}\r\nContent-Length: {}\r\n\r\n{body}",
        s.host(),
        s.token,
        body.len()
    )
    .expect("send");
    std::thread::sleep(Duration::from_millis(400));
    drop(conn);
    let t0 = Instant::now();
    let line = s.wait_stderr(
        "cancelled run of examples/two_arms.asm",
        Duration::from_secs(20),
    );
    assert!(line.is_some(), "the server reported the cancelled run");
    assert!(t0.elapsed() < Duration::from_secs(20));
    // The time bound: a one-second job limit stops a run that takes longer.
    let s = Server::start(dir.path(), &["--job-timeout", "1"]);
    let r = s.post(
        "/api/run",
        &serde_json::from_str::<Value>(&body).expect("json"),
    );
    assert_eq!(r.status, 504, "{}", r.body);
}

#[test]
fn a_non_loopback_address_is_warned_about() {
    let dir = folder();
    let s = Server::start_at(dir.path(), "0.0.0.0:0", &[]);
    assert!(
        s.wait_stderr("warning: listening on 0.0.0.0", Duration::from_secs(5))
            .is_some()
    );
    let s = Server::start(dir.path(), &[]);
    assert!(
        s.wait_stderr("warning", Duration::from_millis(300))
            .is_none()
    );
}
