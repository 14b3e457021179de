//! The JSON shapes every command, the REPL and the web server share: one envelope with a
//! `schema` version, the command, `ok` and the exit code; steps counted from 1 everywhere.
//! Builds `serde_json::Value`s only; printing is the caller's.

use serde_json::{Map, Value, json};

/// The version of the JSON shapes; bumped on any incompatible change (docs/cli.md).
pub const SCHEMA: u32 = 1;

/// `{"schema": 1, "command": …, "ok": exit == 0, "exit": …}` merged with `body`'s fields.
pub fn envelope(command: &str, exit: u8, body: Value) -> Value {
    let mut out = Map::new();
    out.insert("schema".into(), json!(SCHEMA));
    out.insert("command".into(), json!(command));
    out.insert("ok".into(), json!(exit == 0));
    out.insert("exit".into(), json!(exit));
    if let Value::Object(fields) = body {
        for (k, v) in fields {
            out.insert(k, v);
        }
    }
    Value::Object(out)
}

/// Every `"step": n` in `value` (the sim's 0-based step indices) becomes `n + 1`, recursively;
/// `null` (setup, before any step) stays `null`.
pub fn one_based_steps(value: &mut Value) {
    match value {
        Value::Object(map) => {
            for (k, v) in map.iter_mut() {
                if k == "step" {
                    if let Some(n) = v.as_u64() {
                        *v = json!(n + 1);
                    }
                } else {
                    one_based_steps(v);
                }
            }
        }
        Value::Array(items) => items.iter_mut().for_each(one_based_steps),
        Value::Null | Value::Bool(_) | Value::Number(_) | Value::String(_) => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_become_one_based_and_null_stays() {
        let mut v = json!({"steps": [{"step": 0, "x": {"step": 4}}, {"step": null}], "n": 0});
        one_based_steps(&mut v);
        assert_eq!(
            v,
            json!({"steps": [{"step": 1, "x": {"step": 5}}, {"step": null}], "n": 0})
        );
    }

    #[test]
    fn envelope_carries_schema_and_exit() {
        let v = envelope("plan", 3, json!({"outcome": "unsolvable"}));
        assert_eq!(v["schema"], json!(SCHEMA));
        assert_eq!(v["ok"], json!(false));
        assert_eq!(v["exit"], json!(3));
        assert_eq!(v["outcome"], json!("unsolvable"));
    }
}
