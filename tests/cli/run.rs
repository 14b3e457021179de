//! CLI tests: `asmplan run` checks, plans, lowers and simulates, prints the report (or JSON),
//! writes SVG and trace files, injects faults, and exits 0 / 5 / the planner's codes.

use crate::support::{asmplan, code, stderr, stdout};
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("asmplan-run-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

#[test]
fn run_verifies_the_corner_and_writes_svg_and_trace() {
    let dir = scratch("corner");
    let (svg, trace) = (dir.join("corner.svg"), dir.join("corner.json"));
    let o = asmplan(&[
        "run",
        "examples/corner.asm",
        "--svg",
        svg.to_str().expect("utf-8"),
        "--trace",
        trace.to_str().expect("utf-8"),
    ]);
    assert_eq!(code(&o), 0, "{}\n{}", stdout(&o), stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("all joints verified (1 of 1)"), "{out}");
    assert!(
        out.contains("corner90(tube1, tube2)   corner90   yes     yes"),
        "{out}"
    );
    let picture = std::fs::read_to_string(&svg).expect("svg written");
    assert!(
        picture.starts_with("<svg") && picture.contains("#2e8b57"),
        "a green weld"
    );
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&trace).expect("trace")).expect("json");
    assert_eq!(t["format"], "asmplan-trace");
    assert!(
        t["frames"].as_array().is_some_and(|a| a.len() >= 30),
        "frames at 30 Hz"
    );
    // An existing output file is not overwritten without --force.
    let again = asmplan(&[
        "run",
        "examples/corner.asm",
        "--svg",
        svg.to_str().expect("utf-8"),
    ]);
    assert_eq!(code(&again), 2, "{}", stderr(&again));
}

#[test]
fn run_json_reports_the_verdict_and_poses() {
    let o = asmplan(&["run", "examples/butt.asm", "--json"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json report");
    assert_eq!(v["verdict"], "all_verified");
    assert_eq!(v["goals"][0]["found"], "butt");
    assert_eq!(v["final_poses"].as_array().map(|a| a.len()), Some(2));
}

#[test]
fn an_injected_fault_fails_the_run_at_its_step() {
    let o = asmplan(&["run", "examples/corner.asm", "--fault", "missing:tube2"]);
    assert_eq!(code(&o), 5, "{}", stdout(&o));
    let err = stderr(&o);
    assert!(err.contains("execution failed in plan step"), "{err}");
    assert!(err.contains("fingers closed on nothing"), "{err}");
    assert!(err.contains("tube2"), "{err}");
}

#[test]
fn a_bad_fault_option_is_a_usage_error() {
    let o = asmplan(&["run", "examples/corner.asm", "--fault", "bend:tube2"]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("unknown kind `bend`"), "{}", stderr(&o));
    let o = asmplan(&["run", "examples/corner.asm", "--fault", "slip:nobody"]);
    assert_eq!(
        code(&o),
        2,
        "an unknown object is a usage error too: {}",
        stderr(&o)
    );
    assert!(
        stderr(&o).contains("no tube named `nobody`"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_problem_without_a_plan_exits_with_the_planners_code() {
    let o = asmplan(&["run", "examples/no_plan_unreachable.asm"]);
    assert_eq!(code(&o), 3, "no plan: {}", stderr(&o));
}

#[test]
fn missing_geometry_is_named() {
    let dir = scratch("nogeom");
    let src = std::fs::read_to_string(crate::support::root().join("examples/corner.asm"))
        .expect("example");
    let stripped = src.replace(", reach: 900", "").replace(", angle: 90", "");
    let file = dir.join("corner.asm");
    std::fs::write(&file, stripped).expect("write");
    let o = asmplan(&["run", file.to_str().expect("utf-8")]);
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    let err = stderr(&o);
    assert!(err.contains("robot `arm` needs `reach"), "{err}");
    assert!(err.contains("fastener `f2` needs `angle"), "{err}");
}

/// Two runs of the same input give byte-identical `--json` reports and `--trace` files
/// (fixed time step, no wall clock in either).
#[test]
fn two_runs_give_byte_identical_json_and_traces() {
    let dir = scratch("identical");
    let outs: Vec<(Vec<u8>, Vec<u8>)> = (0..2)
        .map(|k| {
            let trace = dir.join(format!("tee{k}.json"));
            let o = asmplan(&[
                "run",
                "examples/tee.asm",
                "--json",
                "--trace",
                trace.to_str().expect("utf-8"),
            ]);
            assert_eq!(code(&o), 0, "{}", stderr(&o));
            (o.stdout, std::fs::read(&trace).expect("trace written"))
        })
        .collect();
    assert!(outs[0].0 == outs[1].0, "the --json reports differ");
    assert!(outs[0].1 == outs[1].1, "the traces differ");
    assert!(outs[0].1.len() > 10_000, "a trace with frames");
}
