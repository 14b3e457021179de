//! The workbench's routes: the embedded page and its assets, the file endpoints (list, read,
//! atomic save, all confined to DIR) and the answers (`check`, `plan`, `lower`, `run`), whose
//! bodies are the CLI's own `--json` output (see `child`). Every request passes the Host,
//! Origin and token checks first. The shapes are documented in docs/serve.md.

use super::child::{self, Ended, Job};
use super::http::{self, ReadError, Request, Response};
use super::{Shared, assets, files, guard};
use serde_json::{Value, json};
use std::net::TcpStream;
use std::sync::atomic::Ordering;
use std::time::Duration;

/// Jobs (CLI children) at once; more get 503 rather than starving the machine.
const MAX_JOBS: usize = 4;
/// Diagnostics must be quick; planning and simulating big cells are bounded by `--job-timeout`.
const CHECK_LIMIT: Duration = Duration::from_secs(30);
/// The file the run's `--trace` goes to, in the job's private folder.
const TRACE_FILE: &str = ".asmplan-trace.json";

pub fn serve_connection(mut stream: TcpStream, shared: &Shared) {
    let resp = match http::read_request(&mut stream) {
        Ok(req) => route(&req, &stream, shared),
        Err(ReadError::Gone) => return,
        Err(ReadError::Bad(why)) => Some(Response::error(400, why)),
        Err(ReadError::TooLarge(why)) => Some(Response::error(413, &why)),
        Err(ReadError::LengthRequired) => Some(Response::error(
            411,
            "send the body with Content-Length (chunked bodies are not accepted)",
        )),
    };
    // `None`: the page went away while its job ran; there is no one to answer.
    if let Some(resp) = resp {
        http::write_response(&mut stream, &resp);
    }
}

fn route(req: &Request, conn: &TcpStream, shared: &Shared) -> Option<Response> {
    if let Err(why) = shared.guard.check_host(req.header("host")) {
        return Some(Response::error(421, &why));
    }
    if let Err(why) = shared
        .guard
        .check_origin(req.header("origin"), req.header("sec-fetch-site"))
    {
        return Some(Response::error(403, &why));
    }
    let given = req
        .header("x-asmplan-token")
        .or_else(|| req.param("token"))
        .unwrap_or("");
    if !guard::token_matches(given, &shared.token) {
        return Some(Response::error(
            401,
            "missing or wrong token: open the URL that `asmplan serve` printed",
        ));
    }
    let m = req.method.as_str();
    let kind = match (m, req.path.as_str()) {
        ("POST", "/api/check") => Some(Kind::Check),
        ("POST", "/api/plan") => Some(Kind::Plan),
        ("POST", "/api/lower") => Some(Kind::Lower),
        ("POST", "/api/run") => Some(Kind::Run),
        _ => None,
    };
    if let Some(kind) = kind {
        return answer(req, conn, shared, kind);
    }
    Some(match (m, req.path.as_str()) {
        ("GET", "/") => assets::page(&shared.token),
        ("GET", "/app.js") => assets::script(),
        ("GET", "/app.css") => assets::style(),
        ("GET", "/licenses.txt") => assets::licences(),
        ("GET", "/api/files") => list(shared),
        ("GET", "/api/file") => read(req, shared),
        ("PUT", "/api/file") => save(req, shared),
        ("GET", "/api/prelude") => prelude(),
        (_, "/" | "/app.js" | "/app.css" | "/licenses.txt" | "/api/files" | "/api/prelude")
        | (_, "/api/file" | "/api/check" | "/api/plan" | "/api/lower" | "/api/run") => {
            Response::error(405, &format!("{m} is not allowed on {}", req.path))
        }
        (_, p) => Response::error(404, &format!("no such endpoint: {p}")),
    })
}

fn list(shared: &Shared) -> Response {
    let files: Vec<Value> = files::list(&shared.root)
        .into_iter()
        .map(|(path, bytes)| json!({"path": path, "bytes": bytes}))
        .collect();
    Response::json(
        200,
        json!({"dir": shared.root.display().to_string(), "files": files}).to_string(),
    )
}

fn read(req: &Request, shared: &Shared) -> Response {
    let Some(rel) = req.param("path") else {
        return Response::error(400, "give the file as ?path=NAME.asm");
    };
    match files::read(&shared.root, rel) {
        Ok(text) => Response::json(200, json!({"path": rel, "text": text}).to_string()),
        Err((status, why)) => Response::error(status, &why),
    }
}

fn save(req: &Request, shared: &Shared) -> Response {
    let Some(rel) = req.param("path") else {
        return Response::error(400, "give the file as ?path=NAME.asm");
    };
    let Ok(text) = std::str::from_utf8(&req.body) else {
        return Response::error(400, "the file's text is not UTF-8");
    };
    match files::save(&shared.root, rel, text) {
        Ok(()) => Response::json(200, json!({"saved": rel, "bytes": text.len()}).to_string()),
        Err((status, why)) => Response::error(status, &why),
    }
}

fn prelude() -> Response {
    let ps: Vec<Value> = stdlib::prelude_sources()
        .iter()
        .map(|p| json!({"path": p.path, "text": p.text}))
        .collect();
    Response::json(200, json!({ "preludes": ps }).to_string())
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Check,
    Plan,
    Lower,
    Run,
}

/// The body of an answer request: `{"path": "x.asm", "text": "…", "optimal"?, "faults"?}`.
struct Ask {
    path: String,
    text: String,
    optimal: bool,
    faults: Vec<String>,
    /// `run` only: replan at most this many times (`asmplan run --replan=N`).
    replan: Option<u64>,
}

/// What `"replan"` may be.
const REPLAN_SHAPE: &str = "\"replan\" is true or a number of replans from 0 to 20";

fn parse_ask(body: &[u8]) -> Result<Ask, String> {
    let v: Value =
        serde_json::from_slice(body).map_err(|e| format!("the body is not JSON: {e}"))?;
    let path = v["path"]
        .as_str()
        .ok_or("the body needs \"path\": the file's name in the served folder")?;
    files::plain(path)?;
    let text = v["text"]
        .as_str()
        .ok_or("the body needs \"text\": the file's text")?;
    if text.len() > files::MAX_FILE {
        return Err(format!(
            "the text is over the file size limit of {} bytes",
            files::MAX_FILE
        ));
    }
    let mut faults = Vec::new();
    if let Some(fs) = v.get("faults").and_then(Value::as_array) {
        for f in fs {
            let f = f
                .as_str()
                .ok_or("\"faults\" is a list of strings such as \"slip:top\"")?;
            // The CLI parses the fault; here only keep it one argument and not an option.
            if f.starts_with('-') || f.len() > 200 {
                return Err(format!(
                    "{f:?} is not a fault (slip:TUBE, missing:TUBE, moved:FASTENER)"
                ));
            }
            faults.push(f.to_string());
        }
    }
    // `"replan": N` (at most 20) or `true` (3), as `run --replan[=N]`.
    let replan = match &v["replan"] {
        Value::Null | Value::Bool(false) => None,
        Value::Bool(true) => Some(3),
        Value::Number(n) => Some(n.as_u64().filter(|n| *n <= 20).ok_or(REPLAN_SHAPE)?),
        Value::String(_) | Value::Array(_) | Value::Object(_) => return Err(REPLAN_SHAPE.into()),
    };
    Ok(Ask {
        path: path.to_string(),
        text: text.to_string(),
        optimal: v["optimal"].as_bool().unwrap_or(false),
        faults,
        replan,
    })
}

/// A slot among the `MAX_JOBS`, given back when dropped.
struct Slot<'a>(&'a Shared);

impl Drop for Slot<'_> {
    fn drop(&mut self) {
        self.0.jobs.fetch_sub(1, Ordering::SeqCst);
    }
}

fn answer(req: &Request, conn: &TcpStream, shared: &Shared, kind: Kind) -> Option<Response> {
    let ask = match parse_ask(&req.body) {
        Ok(a) => a,
        Err(why) => return Some(Response::error(400, &why)),
    };
    if shared.jobs.fetch_add(1, Ordering::SeqCst) >= MAX_JOBS {
        shared.jobs.fetch_sub(1, Ordering::SeqCst);
        return Some(Response::error(
            503,
            "the server is busy with other runs; retry",
        ));
    }
    let _slot = Slot(shared);
    let opt = |v: &mut Vec<String>| {
        if ask.optimal {
            v.push("--optimal".into());
        }
    };
    let limit = shared.job_timeout;
    // The planner stops itself (and says so) a little before the job is killed.
    let secs = format!("{:.1}", (limit.as_secs_f64() * 0.95).max(0.5));
    let (args, limit, output_file) = match kind {
        Kind::Check => (
            vec!["check".into(), "--json".into()],
            CHECK_LIMIT.min(limit),
            None,
        ),
        Kind::Plan => {
            let mut a = vec!["plan".into(), "--json".into(), "--timeout".into(), secs];
            opt(&mut a);
            (a, limit, None)
        }
        Kind::Lower => {
            let mut a = vec!["lower".into(), "--timeout".into(), secs];
            opt(&mut a);
            (a, limit, None)
        }
        Kind::Run => {
            let mut a: Vec<String> = vec![
                "run".into(),
                "--json".into(),
                "--trace".into(),
                TRACE_FILE.into(),
            ];
            for f in &ask.faults {
                a.push(format!("--fault={f}"));
            }
            if let Some(n) = ask.replan {
                a.push(format!("--replan={n}"));
            }
            opt(&mut a);
            a.push("--timeout".into());
            a.push(secs);
            (a, limit, Some(TRACE_FILE))
        }
    };
    let job = Job {
        args,
        tail: Vec::new(),
        rel: &ask.path,
        text: &ask.text,
        limit,
        output_file,
    };
    let done = match child::run(&job, conn) {
        Ended::Finished(f) => f,
        Ended::Cancelled => {
            eprintln!(
                "asmplan serve: cancelled {} of {}: the page closed its connection",
                job.args[0], ask.path
            );
            return None;
        }
        Ended::TimedOut(d) => {
            eprintln!(
                "asmplan serve: stopped {} of {} after {} s",
                job.args[0],
                ask.path,
                d.as_secs()
            );
            return Some(Response::error(
                504,
                &format!("stopped after the time bound of {} s", d.as_secs()),
            ));
        }
        Ended::Failed(why) => return Some(Response::error(500, &why)),
    };
    let code = done.code.to_string();
    let failed = || {
        Response::json(
            422,
            json!({"error": done.stderr.trim_end(), "exit": done.code}).to_string(),
        )
        .with_header("X-Asmplan-Exit", code.clone())
    };
    let parsed: Option<Value> = serde_json::from_str(&done.stdout).ok();
    let resp = match kind {
        Kind::Check | Kind::Plan => match parsed {
            Some(_) => Response::json(200, done.stdout.clone()),
            None => return Some(failed()),
        },
        Kind::Lower => {
            if done.code != 0 {
                return Some(failed());
            }
            let map = source_map_json(&done.stdout);
            Response::json(200, json!({"script": done.stdout, "map": map}).to_string())
        }
        Kind::Run => match parsed {
            Some(report) => {
                let trace = done
                    .output_file
                    .as_deref()
                    .and_then(|t| serde_json::from_str::<Value>(t).ok())
                    .unwrap_or(Value::Null);
                Response::json(
                    200,
                    json!({"run": report, "trace": trace, "exit": done.code, "stderr": done.stderr.trim_end()})
                        .to_string(),
                )
            }
            None => return Some(failed()),
        },
    };
    Some(resp.with_header("X-Asmplan-Exit", code))
}

/// The lowered script's source map (read back from the script, as `asmplan exec` does) as
/// one entry per mapped line: 1-based script line, what it is, 1-based plan step.
pub fn source_map_json(script: &str) -> Value {
    let map = stdlib::SourceMap::from_script(script);
    let fn_name = |a: lang::model::ActionId| {
        map.actions
            .get(a.idx())
            .map(|f| f.name.clone())
            .unwrap_or_default()
    };
    let lines: Vec<Value> = map
        .lines
        .iter()
        .map(|(line, o)| match o {
            stdlib::Origin::ActionBody { action, line: body } => json!({
                "line": line, "kind": "body", "action": fn_name(*action), "body_line": body,
                "origin": map.actions.get(action.idx()).and_then(|f| f.origin.clone()),
            }),
            stdlib::Origin::Barrier { step } => json!({"line": line, "kind": "barrier", "step": step + 1}),
            stdlib::Origin::Track { step, robot } => {
                json!({"line": line, "kind": "track", "step": step + 1, "robot": robot})
            }
            stdlib::Origin::Op { step, index, action } => json!({
                "line": line, "kind": "op", "step": step + 1, "index": index, "action": fn_name(*action),
            }),
        })
        .collect();
    let actions: Vec<Value> = map
        .actions
        .iter()
        .map(|f| json!({"name": f.name, "line": f.line, "origin": f.origin}))
        .collect();
    json!({"lines": lines, "actions": actions})
}

#[cfg(test)]
mod tests {
    use super::parse_ask;

    #[test]
    fn the_run_ask_takes_replan_as_true_or_a_count() {
        let ask = |extra: &str| {
            parse_ask(format!(r#"{{"path": "a.asm", "text": "x"{extra}}}"#).as_bytes())
                .map(|a| a.replan)
        };
        assert_eq!(ask(""), Ok(None));
        assert_eq!(ask(r#", "replan": false"#), Ok(None));
        assert_eq!(ask(r#", "replan": true"#), Ok(Some(3)));
        assert_eq!(ask(r#", "replan": 2"#), Ok(Some(2)));
        for bad in [
            r#", "replan": 21"#,
            r#", "replan": -1"#,
            r#", "replan": "x""#,
        ] {
            assert!(ask(bad).is_err_and(|e| e.contains("replan")), "{bad}");
        }
    }
}
