//! Every example, end to end through the binary: it checks, plans with the outcome its row
//! declares, lowers, and its program passes the recording robot. (`run.rs` simulates them.)

use crate::support::{asmplan, code, stderr, stdout};

/// (file, expected exit of `plan`, text the plan output must contain)
const EXAMPLES: &[(&str, i32, &str)] = &[
    ("corner", 0, "plan: 3 steps, 3 actions"),
    ("tee", 0, "plan: 3 steps, 3 actions"),
    ("butt", 0, "plan: 3 steps, 3 actions"),
    (
        "frame",
        0,
        "plan: 8 steps, 8 actions (engine ff; the step count is proven optimal)",
    ),
    ("two_arms", 0, "plan: 8 steps, 16 actions"),
    // The same cells with no reach or joint facts written: derived from the geometry.
    ("corner_derived", 0, "plan: 3 steps, 3 actions"),
    ("tee_derived", 0, "plan: 3 steps, 3 actions"),
    ("butt_derived", 0, "plan: 3 steps, 3 actions"),
    (
        "frame_derived",
        0,
        "plan: 8 steps, 8 actions (engine ff; the step count is proven optimal)",
    ),
    ("two_arms_derived", 0, "plan: 8 steps, 16 actions"),
    ("kitting", 0, "plan: 6 steps, 6 actions"),
    ("no_plan_unreachable", 3, "corner90(tube1, tube2)"),
    ("no_plan_conflict", 3, "corner90(tube1, tube3)"),
];

#[test]
fn the_example_table_covers_the_folder() {
    let mut on_disk: Vec<String> = std::fs::read_dir(crate::support::root().join("examples"))
        .expect("examples/")
        .flatten()
        .filter_map(|e| {
            e.file_name()
                .to_str()
                .and_then(|n| n.strip_suffix(".asm"))
                .map(str::to_string)
        })
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = EXAMPLES.iter().map(|e| e.0.to_string()).collect();
    listed.sort();
    assert_eq!(
        on_disk, listed,
        "every example has a row here (and in examples/README.md)"
    );
    let readme =
        std::fs::read_to_string(crate::support::root().join("examples/README.md")).expect("README");
    for name in listed {
        assert!(
            readme.contains(&format!("`{name}.asm`")),
            "examples/README.md lists {name}.asm"
        );
    }
}

#[test]
fn every_example_plans_as_declared() {
    for &(name, exit, expect) in EXAMPLES {
        let file = format!("examples/{name}.asm");
        let out = asmplan(&["plan", &file]);
        let all = format!("{}{}", stdout(&out), stderr(&out));
        assert_eq!(code(&out), exit, "{name}: exit code\n{all}");
        assert!(
            all.contains(expect),
            "{name}: expected `{expect}` in\n{all}"
        );
        if exit == 3 {
            assert!(
                all.contains("no plan"),
                "{name}: says there is no plan\n{all}"
            );
        }
    }
}

#[test]
fn every_solvable_example_lowers_and_passes_the_recording_robot() {
    let dir = std::env::temp_dir().join(format!("asmplan-examples-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    for &(name, exit, _) in EXAMPLES.iter().filter(|e| e.1 == 0) {
        let script = dir.join(format!("{name}.rhai"));
        let out = asmplan(&[
            "lower",
            &format!("examples/{name}.asm"),
            "-o",
            script.to_str().expect("utf-8"),
            "--force",
        ]);
        assert_eq!(code(&out), exit, "{name}: lower\n{}", stderr(&out));
        let text = std::fs::read_to_string(&script).expect("script written");
        assert!(text.contains("begin_step"), "{name}: the script has steps");
        let out = asmplan(&["exec", script.to_str().expect("utf-8"), "--dry-run"]);
        assert_eq!(
            code(&out),
            0,
            "{name}: dry run\n{}{}",
            stdout(&out),
            stderr(&out)
        );
    }
}

/// The `*_derived` examples (no reach or joint facts written) plan to the same step and action
/// counts as their originals and are verified in the sandbox: every joint found and welded.
#[test]
fn derived_examples_match_their_originals_and_are_verified_in_the_sandbox() {
    let summary = |file: &str| -> String {
        let out = asmplan(&["plan", file]);
        assert_eq!(code(&out), 0, "{file}\n{}", stderr(&out));
        stdout(&out)
            .lines()
            .find(|l| l.starts_with("plan: "))
            .map(|l| l.split(" (").next().unwrap_or(l).to_string())
            .unwrap_or_else(|| panic!("{file}: no plan line\n{}", stdout(&out)))
    };
    for &(name, ..) in EXAMPLES.iter().filter(|e| e.0.ends_with("_derived")) {
        let original = name.trim_end_matches("_derived");
        let derived = format!("examples/{name}.asm");
        assert_eq!(
            summary(&derived),
            summary(&format!("examples/{original}.asm")),
            "{name}: the same plan length as {original}"
        );
        let out = asmplan(&["run", &derived, "--json"]);
        assert_eq!(
            code(&out),
            0,
            "{name}: run\n{}{}",
            stdout(&out),
            stderr(&out)
        );
        let v: serde_json::Value = serde_json::from_str(&stdout(&out)).expect("json report");
        assert_eq!(v["verdict"], "all_verified", "{name}: {v}");
    }
}
