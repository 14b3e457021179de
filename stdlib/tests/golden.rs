//! Golden scripts: every example that has a plan lowers to its checked-in script
//! (`stdlib/tests/golden/NAME.rhai`, bless with UPDATE_EXPECT=1), which compiles and, replayed
//! against the recording robot, gives one group of calls per plan step, in plan order.

use crate::support::{bless, lower_src, replay, root};
use stdlib::RobotCall;

fn examples() -> Vec<(String, String)> {
    let mut out = Vec::new();
    let dir = root().join("examples");
    let mut entries: Vec<_> = std::fs::read_dir(&dir)
        .expect("examples/")
        .flatten()
        .map(|e| e.path())
        .collect();
    entries.sort();
    for path in entries {
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("")
            .to_string();
        if path.extension().is_some_and(|e| e == "asm") && !name.starts_with("no_plan") {
            out.push((
                name,
                std::fs::read_to_string(&path).expect("reads the example"),
            ));
        }
    }
    out
}

fn handles(c: &RobotCall) -> Vec<stdlib::Handle> {
    match *c {
        RobotCall::PickAndPlace {
            robot,
            from,
            to,
            object,
        } => vec![robot, from, to, object],
        RobotCall::OffsetX { object, .. } | RobotCall::OffsetY { object, .. } => vec![object],
        RobotCall::Open { robot, fastener } | RobotCall::Close { robot, fastener } => {
            vec![robot, fastener]
        }
        RobotCall::Weld { robot, a, b } => vec![robot, a, b],
        RobotCall::BeginStep(_) | RobotCall::EndStep(_) | RobotCall::BeginTrack { .. } => vec![],
    }
}

#[test]
fn every_example_lowers_to_its_golden_script_and_replays_step_by_step() {
    let examples = examples();
    assert!(examples.len() >= 5, "the examples are there");
    let mut stale = Vec::new();
    for (name, src) in &examples {
        let shown = format!("examples/{name}.asm");
        let (_, _program, task, plan, lowered) = lower_src(&shown, src);
        let golden = root().join(format!("stdlib/tests/golden/{name}.rhai"));
        if bless() {
            std::fs::write(&golden, &lowered.script).expect("writes the golden script");
        } else if std::fs::read_to_string(&golden).unwrap_or_default() != lowered.script {
            stale.push(name.clone());
        }
        stdlib::compile(&lowered.script, &stdlib::Limits::default()).expect("the script compiles");
        let scene = stdlib::scene_from_script(&lowered.script, &stdlib::Limits::default())
            .expect("declares its scene");
        assert_eq!(
            scene, lowered.scene,
            "{name}: the declared scene is the lowered scene"
        );

        let (robot, r) = replay(&lowered.script, &scene);
        let summary = r.unwrap_or_else(|e| panic!("{name}: {e}\n{}", robot.render()));
        assert_eq!(summary.steps, plan.steps.len(), "{name}");
        robot
            .check_goals()
            .unwrap_or_else(|e| panic!("{name}: {e}"));

        let groups = robot.step_groups();
        assert_eq!(
            groups.iter().map(|(s, _)| *s).collect::<Vec<_>>(),
            (0..plan.steps.len()).collect::<Vec<_>>(),
            "{name}: one group per plan step, in order"
        );
        for (s, calls) in &groups {
            // Every call of step s touches only objects of step s's actions.
            let mut objects: Vec<stdlib::Handle> = Vec::new();
            for op in &plan.steps[*s] {
                objects.extend(task.op(*op).args.iter().map(|a| stdlib::Handle(a.0)));
            }
            for c in calls {
                for h in handles(c) {
                    assert!(
                        objects.contains(&h),
                        "{name}: step {} calls {c:?} outside its actions",
                        s + 1
                    );
                }
            }
        }
        assert_eq!(lowered.source_map.n_steps(), plan.steps.len());
        let ops: usize = (0..plan.steps.len())
            .map(|s| lowered.source_map.op_lines(s).len())
            .sum();
        assert_eq!(
            ops,
            plan.n_actions(),
            "{name}: one call line per plan action"
        );
    }
    assert!(
        stale.is_empty(),
        "golden scripts differ for {stale:?}; bless with UPDATE_EXPECT=1"
    );
}
