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
    assert!(
        err.contains("[E0801]"),
        "the failure is a diagnostic: {err}"
    );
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

// ---- `run --replan`: observe, replan, carry on -------------------------------------------

fn replan_json(args: &[&str]) -> (i32, serde_json::Value, String) {
    let o = asmplan(args);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o))
        .unwrap_or_else(|e| panic!("not JSON ({e}):\n{}\n{}", stdout(&o), stderr(&o)));
    (code(&o), v, stderr(&o))
}

/// The attempts' list of the loop.
fn attempts(v: &serde_json::Value) -> &Vec<serde_json::Value> {
    v["replan"]["attempts"].as_array().expect("attempts")
}

fn strings(v: &serde_json::Value) -> Vec<String> {
    v.as_array()
        .map(|a| {
            a.iter()
                .filter_map(|x| x.as_str().map(str::to_string))
                .collect()
        })
        .unwrap_or_default()
}

/// A grip that gives way on the lift drops the tube back into its tray: the observation sees it
/// there, the planner plans again from that state and the frame is finished and verified.
#[test]
fn replan_after_a_slip_finishes_the_frame() {
    let dir = scratch("replan-slip");
    let trace = dir.join("trace.json");
    let (c, v, e) = replan_json(&[
        "run",
        "examples/frame.asm",
        "--fault",
        "slip:right",
        "--replan",
        "--json",
        "--trace",
        trace.to_str().expect("utf-8"),
    ]);
    assert_eq!(c, 0, "{e}\n{v}");
    // The motion trace covers the whole run: the failure, the recovery, the repaired plan.
    let t: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&trace).expect("trace")).expect("json");
    let events = t["events"].as_array().expect("events");
    let at = |p: &str| {
        events
            .iter()
            .find(|e| e["what"].as_str().is_some_and(|w| w.starts_with(p)))
            .and_then(|e| e["t"].as_f64())
            .unwrap_or_else(|| panic!("an event `{p}…` in the trace"))
    };
    let (fail, rec, again) = (at("failure: step 2"), at("recovery(arm)"), at("replan 1:"));
    assert!(fail <= rec && rec <= again, "{fail} {rec} {again}");
    let frames = t["frames"].as_array().expect("frames");
    assert!(frames.iter().any(|f| f["step"] == 9), "frames of step 9");
    assert_eq!(v["verdict"], "all_verified");
    let a = attempts(&v);
    assert_eq!(a.len(), 2, "one replan: {v}");
    assert_eq!(v["replan"]["replans"], 1);
    assert_eq!(a[0]["failure"]["step"], 2, "right is placed in step 2");
    let r = &a[0]["repair"];
    let facts = strings(&r["facts"]);
    assert!(facts.contains(&"in(right, tray)".to_string()), "{facts:?}");
    assert!(
        facts.contains(&"in(bottom, f_bottom)".to_string()),
        "{facts:?}"
    );
    assert!(
        strings(&r["missing"]).contains(&"in(right, f_right)".to_string()),
        "the plan expected right in f_right: {r}"
    );
    assert!(
        strings(&r["excluded"])
            .iter()
            .any(|x| x.contains("one-shot fault")),
        "{r}"
    );
    assert_eq!(
        a[1]["first_step"], 3,
        "the repaired plan runs on from step 3"
    );
    assert!(a[1]["failure"].is_null());
}

/// Two arms: west's grip gives way on its lift while east, in the same step, is carrying `e2`:
/// east's command is stopped part way, both arms recover (east puts `e2` back on its tray),
/// both frames are replanned from the observed state and finished.
#[test]
fn replan_when_one_arm_fails_while_the_other_is_mid_track() {
    let (c, v, e) = replan_json(&[
        "run",
        "examples/two_arms.asm",
        "--fault",
        "slip:w2",
        "--replan=2",
        "--json",
    ]);
    assert_eq!(c, 0, "{e}\n{v}");
    assert_eq!(v["verdict"], "all_verified");
    let a = attempts(&v);
    assert_eq!(a.len(), 2, "{v}");
    let f = &a[0]["failure"];
    assert_eq!(
        f["robot"], "west",
        "blamed on the arm that lost its tube: {f}"
    );
    let step = f["step"].as_u64().expect("failed step");
    let east_stopped = v["steps"].as_array().expect("steps").iter().any(|s| {
        s["step"].as_u64() == Some(step)
            && s["commands"].as_array().is_some_and(|cs| {
                cs.iter().any(|c| {
                    c["call"].as_str().is_some_and(|x| x.contains("(east,"))
                        && c["outcome"] == "stopped: another track failed"
                })
            })
    });
    assert!(east_stopped, "east was mid-track: {}", v["steps"]);
    let recovery = strings(&a[0]["repair"]["recovery"]);
    assert!(
        recovery.contains(&"`east` puts `e2` back in container `tray_e`".to_string()),
        "{recovery:?}"
    );
    let facts = strings(&a[0]["repair"]["facts"]);
    for f in ["in(w2, tray_w)", "in(e2, tray_e)", "empty(wt)", "empty(et)"] {
        assert!(facts.contains(&f.to_string()), "{f} observed: {facts:?}");
    }
}

/// A tube taken out of the cell cannot be replaced: the replanner proves there is no plan, the
/// run fails (exit 5) naming the goals that need it, and reports the joints made.
#[test]
fn replan_fails_with_the_goals_named_when_a_tube_is_missing() {
    let o = asmplan(&[
        "run",
        "examples/frame.asm",
        "--fault",
        "missing:left",
        "--replan",
    ]);
    let (out, err) = (stdout(&o), stderr(&o));
    assert_eq!(code(&o), 5, "{out}\n{err}");
    assert!(out.contains("observed state (from the physics)"), "{out}");
    assert!(
        out.contains("excluded: tube `left`: it is not in the cell"),
        "{out}"
    );
    assert!(err.contains("no plan from the observed state"), "{err}");
    assert!(
        err.contains("left"),
        "the goals needing `left` are named: {err}"
    );
    assert!(err.contains("joints made: "), "{err}");
}

/// The only fastener for a joint was displaced: after the recovery puts the tube back, the
/// observation marks the fastener unusable and no plan exists; exit 5 with the reason.
#[test]
fn replan_fails_when_the_only_fastener_for_a_joint_moved() {
    let (c, v, e) = replan_json(&[
        "run",
        "examples/corner.asm",
        "--fault",
        "moved:f2",
        "--replan",
        "--json",
    ]);
    assert_eq!(c, 5, "{e}\n{v}");
    let a = attempts(&v);
    let excluded = strings(&a[0]["repair"]["excluded"]);
    assert!(
        excluded
            .iter()
            .any(|x| x.starts_with("fastener `f2`: it stands 30.0 mm")),
        "{excluded:?}"
    );
    let stopped = v["replan"]["stopped"].as_str().expect("stopped");
    assert!(
        stopped.starts_with("no plan from the observed state"),
        "{stopped}"
    );
    assert!(
        stopped.contains("corner90(tube1, tube2)"),
        "the goal is named: {stopped}"
    );
}

/// A cell with a spare fastener (`f3`, the mirror of `f2`): when `f2` is found displaced the
/// repaired plan uses `f3` and the corner is welded there and verified.
const CORNER_SPARE: &str = "use std::welding;
problem corner_spare: welding {
    objects {
        arm: robot { base: [0, -450], reach: 900 };
        tray: container { at: [-400, 250] };
        f1: fastener { at: [0, 0], angle: 0 };
        f2: fastener { at: [162.5, 137.5], angle: 90 };
        f3: fastener { at: [162.5, -137.5], angle: 90 };
        tube1, tube2: tube { length: 300, diameter: 25 };
    }
    init {
        in(tube1, tray), in(tube2, tray);
        empty(f1), empty(f2), empty(f3);
        reach(arm, tray), reach(arm, f1), reach(arm, f2), reach(arm, f3);
        corner90_at(f1, f2), corner90_at(f1, f3);
    }
    goal { corner90(tube1, tube2); }
}
";

#[test]
fn replan_uses_a_spare_fastener_when_one_moved() {
    let plan = crate::support::asmplan_stdin(&["plan", "-"], CORNER_SPARE.as_bytes());
    assert_eq!(code(&plan), 0, "{}", stderr(&plan));
    let used = if stdout(&plan).contains("f2") {
        "f2"
    } else {
        "f3"
    };
    let spare = if used == "f2" { "f3" } else { "f2" };
    let fault = format!("moved:{used}");
    let o = crate::support::asmplan_stdin(
        &["run", "-", "--fault", &fault, "--replan", "--json"],
        CORNER_SPARE.as_bytes(),
    );
    let v: serde_json::Value = serde_json::from_str(&stdout(&o))
        .unwrap_or_else(|e| panic!("not JSON ({e}):\n{}\n{}", stdout(&o), stderr(&o)));
    assert_eq!(code(&o), 0, "{v}");
    assert_eq!(v["verdict"], "all_verified");
    let a = attempts(&v);
    assert_eq!(a.len(), 2, "{v}");
    let excluded = strings(&a[0]["repair"]["excluded"]);
    assert!(
        excluded
            .iter()
            .any(|x| x.starts_with(&format!("fastener `{used}`: it stands 30.0 mm"))),
        "{excluded:?}"
    );
    let repaired = strings(&a[1]["steps"]).join(" ");
    assert!(
        repaired.contains(spare) && !repaired.contains(&format!("{used},")),
        "{repaired}"
    );
}

/// `--replan=0` observes nothing and fails at the first failure, as without it.
#[test]
fn replan_zero_stops_at_the_first_failure() {
    let (c, v, _) = replan_json(&[
        "run",
        "examples/corner.asm",
        "--fault",
        "slip:tube1",
        "--replan=0",
        "--json",
    ]);
    assert_eq!(c, 5);
    assert_eq!(attempts(&v).len(), 1);
    assert!(
        v["replan"]["stopped"]
            .as_str()
            .is_some_and(|s| s.starts_with("gave up after 0"))
    );
}

/// Two arms: a tube missing from east's tray, or east's fastener `et` displaced, leaves goals
/// no plan can reach; the run fails (exit 5) naming them, after the observation excluded the
/// tube or the fastener.
#[test]
fn replan_on_two_arms_fails_with_a_named_reason_when_goals_are_unreachable() {
    for (fault, excluded, goal) in [
        ("missing:e3", "tube `e3`: it is not in the cell", "e3"),
        (
            "moved:eb",
            "fastener `eb`: it stands 30.0 mm",
            "corner90(e4, e1)",
        ),
    ] {
        let (c, v, e) = replan_json(&[
            "run",
            "examples/two_arms.asm",
            "--fault",
            fault,
            "--replan",
            "--json",
        ]);
        assert_eq!(c, 5, "{fault}: {e}\n{v}");
        let a = attempts(&v);
        let ex = strings(&a[0]["repair"]["excluded"]);
        assert!(
            ex.iter().any(|x| x.starts_with(excluded)),
            "{fault}: {ex:?}"
        );
        let stopped = v["replan"]["stopped"].as_str().expect("stopped");
        assert!(
            stopped.starts_with("no plan from the observed state") && stopped.contains(goal),
            "{fault}: {stopped}"
        );
        let ctx = strings(&v["error"]["context"]);
        assert!(
            ctx.iter().any(|x| x.starts_with("joints made: ")),
            "{fault}: {v}"
        );
    }
}
