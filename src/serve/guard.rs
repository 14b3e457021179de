//! The workbench's request checks: the per-run token (from the printed URL, as Jupyter does),
//! and Host and Origin against the served address, so that another page in the same browser
//! cannot drive the server (CSRF) and a rebinding DNS name cannot reach it. Paths are in
//! `files`; size and time bounds in `http` and `child`.

use std::io::Read;
use std::net::SocketAddr;

/// 128 random bits from the operating system, as hex.
pub fn new_token() -> std::io::Result<String> {
    let mut bytes = [0u8; 16];
    std::fs::File::open("/dev/urandom")?.read_exact(&mut bytes)?;
    Ok(bytes.iter().map(|b| format!("{b:02x}")).collect())
}

/// Compare without an early exit, so the time taken tells nothing of the token.
pub fn token_matches(given: &str, token: &str) -> bool {
    let (a, b) = (given.as_bytes(), token.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    a.iter().zip(b).fold(0u8, |acc, (x, y)| acc | (x ^ y)) == 0
}

/// How the bound address is written in a URL (`[::1]:8765` for IPv6).
pub fn url_host(addr: SocketAddr) -> String {
    match addr {
        SocketAddr::V4(a) => format!("{}:{}", a.ip(), a.port()),
        SocketAddr::V6(a) => format!("[{}]:{}", a.ip(), a.port()),
    }
}

/// The `Host` values this server answers to: its address, and `localhost` when on loopback.
pub struct Hosts {
    allowed: Vec<String>,
}

impl Hosts {
    pub fn new(bound: SocketAddr) -> Hosts {
        let mut allowed = vec![url_host(bound)];
        if bound.ip().is_loopback() {
            allowed.push(format!("localhost:{}", bound.port()));
        }
        Hosts { allowed }
    }

    /// `Err` with the reason when Host is missing or names another server.
    pub fn check_host(&self, host: Option<&str>) -> Result<(), String> {
        match host {
            Some(h) if self.allowed.iter().any(|a| a.eq_ignore_ascii_case(h)) => Ok(()),
            Some(h) => Err(format!(
                "Host {h:?} is not this server ({}); DNS rebinding is refused",
                self.allowed.join(" or ")
            )),
            None => Err("a request without Host is refused".into()),
        }
    }

    /// An `Origin`, when sent, must be this server's own; `Sec-Fetch-Site: cross-site` is
    /// refused too (a browser that sends no Origin still sends that).
    pub fn check_origin(
        &self,
        origin: Option<&str>,
        fetch_site: Option<&str>,
    ) -> Result<(), String> {
        if let Some(o) = origin {
            let ok = o
                .strip_prefix("http://")
                .is_some_and(|h| self.allowed.iter().any(|a| a.eq_ignore_ascii_case(h)));
            if !ok {
                return Err(format!(
                    "Origin {o:?} is another site; only pages of this server may call it"
                ));
            }
        }
        if fetch_site.is_some_and(|s| s.eq_ignore_ascii_case("cross-site")) {
            return Err("a cross-site request is refused".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hosts_and_origins() {
        let h = Hosts::new("127.0.0.1:4000".parse().expect("an address"));
        assert!(h.check_host(Some("127.0.0.1:4000")).is_ok());
        assert!(h.check_host(Some("localhost:4000")).is_ok());
        assert!(h.check_host(Some("evil.example:4000")).is_err());
        assert!(h.check_host(Some("127.0.0.1:4001")).is_err());
        assert!(h.check_host(None).is_err());
        assert!(h.check_origin(None, None).is_ok());
        assert!(h.check_origin(Some("http://localhost:4000"), None).is_ok());
        assert!(h.check_origin(Some("http://evil.example"), None).is_err());
        assert!(h.check_origin(Some("null"), None).is_err());
        assert!(h.check_origin(None, Some("cross-site")).is_err());
        assert!(token_matches("abc", "abc") && !token_matches("abd", "abc"));
        assert!(!token_matches("", "abc"));
    }
}
