//! The HTTP tests' server and client: the real `asmplan serve` binary on port 0 (its URL read
//! from its first line of stdout, its stderr collected), and a raw HTTP/1.1 client.

use serde_json::Value;
use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

pub struct Server {
    child: Child,
    pub port: u16,
    pub token: String,
    stderr: Arc<Mutex<Vec<String>>>,
}

pub struct Reply {
    pub status: u16,
    pub headers: Vec<(String, String)>,
    pub body: String,
}

impl Reply {
    pub fn header(&self, name: &str) -> Option<String> {
        self.headers
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(name))
            .map(|(_, v)| v.clone())
    }
}

impl Server {
    pub fn start(dir: &Path, extra: &[&str]) -> Server {
        Server::start_at(dir, "127.0.0.1:0", extra)
    }

    pub fn start_at(dir: &Path, addr: &str, extra: &[&str]) -> Server {
        let mut child = Command::new(env!("CARGO_BIN_EXE_asmplan"))
            .arg("serve")
            .arg(dir)
            .args(["--addr", addr])
            .args(extra)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("start asmplan serve");
        let mut out = BufReader::new(child.stdout.take().expect("stdout"));
        let mut url = String::new();
        out.read_line(&mut url).expect("the URL line");
        let url = url.trim();
        let rest = url.strip_prefix("http://").expect("an http URL");
        let (hostport, query) = rest.split_once("/?token=").expect("a token in the URL");
        let port = hostport
            .rsplit_once(':')
            .and_then(|(_, p)| p.parse().ok())
            .expect("a port");
        let stderr = Arc::new(Mutex::new(Vec::new()));
        let sink = stderr.clone();
        let err = child.stderr.take().expect("stderr");
        std::thread::spawn(move || {
            for line in BufReader::new(err).lines().map_while(Result::ok) {
                sink.lock().expect("lock").push(line);
            }
        });
        Server {
            child,
            port,
            token: query.to_string(),
            stderr,
        }
    }

    pub fn host(&self) -> String {
        format!("127.0.0.1:{}", self.port)
    }

    /// Send raw bytes, read the whole reply (the server closes every connection).
    pub fn raw(&self, text: &str) -> Reply {
        request(self.port, text.as_bytes())
    }

    pub fn get(&self, target: &str) -> Reply {
        self.raw(&format!(
            "GET {target} HTTP/1.1\r\nHost: {}\r\n\r\n",
            self.host()
        ))
    }

    pub fn get_json(&self, target: &str) -> Value {
        let r = self.raw(&format!(
            "GET {target} HTTP/1.1\r\nHost: {}\r\nX-Asmplan-Token: {}\r\n\r\n",
            self.host(),
            self.token
        ));
        assert_eq!(r.status, 200, "{target}: {}", r.body);
        serde_json::from_str(&r.body).expect("JSON")
    }

    pub fn put(&self, target: &str, body: &str) -> Reply {
        self.raw(&format!(
            "PUT {target} HTTP/1.1\r\nHost: {}\r\nX-Asmplan-Token: {}\r\nContent-Length: {}\r\n\r\n{body}",
            self.host(),
            self.token,
            body.len()
        ))
    }

    pub fn post_raw(&self, target: &str, body: &str) -> Reply {
        self.raw(&format!(
            "POST {target} HTTP/1.1\r\nHost: {}\r\nOrigin: http://{}\r\nX-Asmplan-Token: {}\r\n\
             Content-Type: application/json\r\nContent-Length: {}\r\n\r\n{body}",
            self.host(),
            self.host(),
            self.token,
            body.len()
        ))
    }

    pub fn post(&self, target: &str, body: &Value) -> Reply {
        self.post_raw(target, &body.to_string())
    }

    /// The first stderr line containing `needle` within `within`.
    pub fn wait_stderr(&self, needle: &str, within: Duration) -> Option<String> {
        let t0 = Instant::now();
        loop {
            if let Some(l) = self
                .stderr
                .lock()
                .expect("lock")
                .iter()
                .find(|l| l.contains(needle))
            {
                return Some(l.clone());
            }
            if t0.elapsed() > within {
                return None;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

pub fn request(port: u16, bytes: &[u8]) -> Reply {
    let mut s = TcpStream::connect(("127.0.0.1", port)).expect("connect");
    s.set_read_timeout(Some(Duration::from_secs(600)))
        .expect("timeout");
    // The server may answer (413) and close before taking all we send.
    let _ = s.write_all(bytes);
    let mut buf = Vec::new();
    let _ = s.read_to_end(&mut buf);
    let text = String::from_utf8_lossy(&buf).into_owned();
    let (head, body) = text.split_once("\r\n\r\n").unwrap_or((&text, ""));
    let mut lines = head.lines();
    let status = lines
        .next()
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|c| c.parse().ok())
        .unwrap_or(0);
    let headers = lines
        .filter_map(|l| l.split_once(':'))
        .map(|(n, v)| (n.trim().to_string(), v.trim().to_string()))
        .collect();
    Reply {
        status,
        headers,
        body: body.to_string(),
    }
}
