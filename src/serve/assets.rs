//! The front end, embedded: `web/dist/` as committed (built from `web/src` by `web/build.mjs`;
//! CI fails when it is stale), so `cargo build` needs no node. The page gets the run's token
//! written into it; everything the page loads is served from here (the CSP says so).

use super::http::Response;

const PAGE: &str = include_str!("../../web/dist/index.html");
const SCRIPT: &str = include_str!("../../web/dist/app.js");
const STYLE: &str = include_str!("../../web/dist/app.css");
const LICENCES: &str = include_str!("../../web/dist/LICENSES.txt");

/// No inline script, nothing from elsewhere; CodeMirror writes `<style>` elements, so inline
/// styles are allowed.
const CSP: &str = "default-src 'none'; script-src 'self'; style-src 'self' 'unsafe-inline'; \
                   connect-src 'self'; img-src 'self' data: blob:; frame-ancestors 'none'; \
                   base-uri 'none'; form-action 'none'";

fn asset(content_type: &'static str, body: String) -> Response {
    Response {
        status: 200,
        content_type,
        headers: vec![("Content-Security-Policy", CSP.to_string())],
        body: body.into_bytes(),
    }
}

/// The page, with the token where the template says (it goes on every request it makes).
pub fn page(token: &str) -> Response {
    asset(
        "text/html; charset=utf-8",
        PAGE.replace("__ASMPLAN_TOKEN__", token),
    )
}

pub fn script() -> Response {
    asset("text/javascript; charset=utf-8", SCRIPT.to_string())
}

pub fn style() -> Response {
    asset("text/css; charset=utf-8", STYLE.to_string())
}

pub fn licences() -> Response {
    asset("text/plain; charset=utf-8", LICENCES.to_string())
}
