//! The runtime and its sandbox: good runs, every way out of the sandbox, limits, error lines.

use crate::support::{CELL_LETS, cell, replay};
use stdlib::{ErrorKind, Limits, RobotCall, RuntimeError};

fn run_err(script: &str) -> RuntimeError {
    let (_, r) = replay(script, &cell());
    r.expect_err("the script must fail")
}

const GOOD: &str = "fn place(r, c, f, t) {
    open(r, f);
    pick_and_place(r, c, f, t);
    close(r, f);
}
begin_step(1);
place(arm, tray, f1, t1);
end_step(1);
begin_step(2);
place(arm, tray, f2, t2);
end_step(2);
begin_step(3);
weld(arm, t1, t2);
end_step(3);
";

#[test]
fn a_good_program_runs_and_is_recorded() {
    let script = format!("{CELL_LETS}{GOOD}");
    let (robot, r) = replay(&script, &cell());
    let summary = r.expect("runs");
    assert_eq!(summary.steps, 3);
    assert_eq!(summary.robot_calls, 7);
    assert_eq!(robot.welds().len(), 1);
    robot.check_goals().expect("the corner is welded");
    let groups = robot.step_groups();
    assert_eq!(
        groups
            .iter()
            .map(|(s, g)| (*s, g.len()))
            .collect::<Vec<_>>(),
        vec![(0, 3), (1, 3), (2, 1)]
    );
    assert!(matches!(groups[2].1[0], RobotCall::Weld { .. }));
}

#[test]
fn import_is_a_sandbox_error() {
    let e = run_err("import \"std\" as s;\nlog(1);");
    assert_eq!(e.kind, ErrorKind::Sandbox);
    assert_eq!(e.line, Some(1));
    assert!(
        e.message.contains("cannot load modules or files"),
        "{}",
        e.message
    );
}

#[test]
fn reading_a_file_is_a_sandbox_error() {
    let e = run_err("let s = 1;\nlet text = read_file(\"/etc/passwd\");");
    assert_eq!(e.kind, ErrorKind::Sandbox);
    assert_eq!(e.line, Some(2));
    assert!(
        e.message.contains("unknown function `read_file`"),
        "{}",
        e.message
    );
    assert!(
        e.message.contains("no file, module or eval access"),
        "{}",
        e.message
    );
    let e = run_err("open_file(\"x\")");
    assert_eq!(e.kind, ErrorKind::Sandbox);
}

#[test]
fn eval_is_disabled() {
    let e = run_err("let x = eval(\"40 + 2\");");
    assert_eq!(e.kind, ErrorKind::Sandbox);
    assert!(e.message.contains("`eval` is disabled"), "{}", e.message);
}

#[test]
fn an_endless_loop_is_stopped_by_the_operation_limit() {
    let t0 = std::time::Instant::now();
    let e = run_err("begin_step(1);\nloop {\n  let x = 1;\n}\n");
    assert_eq!(e.kind, ErrorKind::Limit);
    assert!(e.message.contains("operation limit"), "{}", e.message);
    assert_eq!(e.step, Some(0), "reported with its step");
    assert!(t0.elapsed().as_secs() < 20);
}

#[test]
fn deep_recursion_and_huge_strings_hit_limits() {
    let e = run_err("fn f(n) { f(n + 1) }\nf(0);");
    assert_eq!(e.kind, ErrorKind::Limit, "{e}");
    let e = run_err("let s = \"xxxxxxxxxxxxxxxx\";\nloop { s += s; }");
    assert_eq!(e.kind, ErrorKind::Limit, "{e}");
    let e = run_err("let a = [];\nloop { a.push(1); }");
    assert!(
        matches!(e.kind, ErrorKind::Limit | ErrorKind::Sandbox),
        "{e}"
    );
}

#[test]
fn robot_calls_are_bounded() {
    let limits = Limits {
        max_robot_calls: 10,
        ..Limits::default()
    };
    let scene = cell();
    let mut robot = stdlib::RecordingRobot::new(&scene);
    let script = format!("{CELL_LETS}loop {{ offset_x(t1, 1.0); }}");
    let e = stdlib::run(&script, &mut robot, &scene, &limits).expect_err("bounded");
    assert_eq!(e.kind, ErrorKind::Limit);
    assert_eq!(robot.trace().len(), 10);
}

#[test]
fn undeclared_variables_do_not_compile() {
    let e = run_err("let a = 1;\nweld(arm, a, b);");
    assert_eq!(e.kind, ErrorKind::Syntax);
    assert_eq!(e.line, Some(2));
}

#[test]
fn a_robot_error_names_the_line_inside_the_function_and_the_call() {
    // Weld before anything is clamped: the recording robot refuses.
    let script = format!(
        "{CELL_LETS}fn join(r, a, b) {{\n    weld(r, a, b);\n}}\nbegin_step(1);\njoin(arm, t1, t2);\nend_step(1);\n"
    );
    let e = run_err(&script);
    assert_eq!(e.kind, ErrorKind::Robot);
    assert_eq!(e.line, Some(3), "{e:?}");
    assert_eq!(e.call_line, Some(6), "{e:?}");
    assert_eq!(e.step, Some(0));
    assert!(e.message.contains("lies loose in `tray`"), "{}", e.message);
}

#[test]
fn print_debug_and_log_go_to_the_robot_log() {
    let script = format!(
        "{CELL_LETS}print(\"hello\");\ndebug(\"x\");\nlog(`tube ${{t1}} is ${{attr(t1, \"length\")}} mm`);\nlog([1, 2.5]);"
    );
    let (robot, r) = replay(&script, &cell());
    assert_eq!(r.expect("runs").log_lines, 4);
    let logs: Vec<String> = robot
        .trace()
        .iter()
        .filter_map(|e| match &e.what {
            stdlib::recording::Recorded::Log(m) => Some(m.clone()),
            stdlib::recording::Recorded::Call(_) => None,
        })
        .collect();
    assert_eq!(
        logs,
        vec!["hello", "\"x\"", "tube t1 is 300.0 mm", "[1, 2.5]"]
    );
}

#[test]
fn queries_answer_from_the_scene() {
    let script = format!(
        "{CELL_LETS}if name(t1) != \"t1\" || kind(f1) != \"fastener\" || type_name(arm) != \"robot\" {{ throw \"names\"; }}\n\
         let at = attr_list(f2, \"at\");\nif at[0] != 150.0 || !has_attr(t1, \"diameter\") || has_attr(t1, \"colour\") {{ throw \"attrs\"; }}\n\
         let x = object(\"t1\");\nlog(name(x));"
    );
    let (_, r) = replay(&script, &cell());
    r.expect("the queries agree with the scene");
    let e = run_err(&format!("{CELL_LETS}let t = object(\"t3\");"));
    assert!(
        e.message.contains("no object `t3`") && e.message.contains("did you mean `t1`"),
        "{}",
        e.message
    );
    let e = run_err(&format!("{CELL_LETS}attr(f1, \"at\");"));
    assert!(e.message.contains("is a list"), "{}", e.message);
    let e = run_err(&format!("{CELL_LETS}attr(t1, \"colour\");"));
    assert!(
        e.message.contains("has no attribute `colour`"),
        "{}",
        e.message
    );
}

#[test]
fn operators_on_the_wrong_types_say_so() {
    let e = run_err("let s = \"a\" + 1;");
    assert_eq!(e.kind, ErrorKind::Script);
    assert!(
        e.message
            .starts_with("`+` does not apply to (string, integer)"),
        "{}",
        e.message
    );
}

#[test]
fn handles_compare_by_object() {
    let script = format!(
        "{CELL_LETS}if t1 == t2 || t1 != object(\"t1\") {{ throw \"equality\"; }}\nlog(t1 == t1);"
    );
    let (_, r) = replay(&script, &cell());
    r.expect("handles compare");
    // A handle never equals a value of another type.
    let (_, r) = replay(
        &format!("{CELL_LETS}if t1 == 1 {{ throw \"equal\"; }}"),
        &cell(),
    );
    r.expect("an object is not a number");
}

#[test]
fn wrong_argument_types_are_named() {
    let e = run_err(&format!("{CELL_LETS}weld(arm, t1, 3);"));
    assert_eq!(e.kind, ErrorKind::Script);
    assert!(
        e.message
            .contains("argument `b` must be an object handle, got a whole number"),
        "{}",
        e.message
    );
    let e = run_err(&format!("{CELL_LETS}weld(arm, t1);"));
    assert!(
        e.message
            .contains("`weld` was called with arguments it does not take"),
        "{}",
        e.message
    );
}

#[test]
fn steps_must_come_in_order_and_close() {
    let e = run_err("begin_step(2);");
    assert!(e.message.contains("the next step is 1"), "{}", e.message);
    let e = run_err("begin_step(1);\nbegin_step(2);");
    assert!(e.message.contains("inside step 1"), "{}", e.message);
    let e = run_err("begin_step(1);\nend_step(2);");
    assert!(
        e.message.contains("end_step(2) inside step 1"),
        "{}",
        e.message
    );
    let e = run_err("begin_step(1);\n");
    assert!(
        e.message.contains("`end_step(1)` is missing"),
        "{}",
        e.message
    );
    assert_eq!(e.step, Some(0));
}

#[test]
fn the_scene_is_read_back_from_declarations() {
    let script = "scene_object(\"arm\", \"robot\", \"robot\", #{base: [0.0, -450.0], reach: 900.0});\n\
        scene_object(\"t1\", \"tube\", \"tube\", #{length: 300.0});\n\
        scene_object(\"tray\", \"container\", \"container\", #{});\n\
        scene_init(\"in\", [\"t1\", \"tray\"]);\nscene_goal(\"in\", [\"t1\", \"tray\"]);\n\
        fn f(x) { log(x); }\nlet arm = object(\"arm\");\nweld(arm, arm, arm);\n";
    let scene = stdlib::scene_from_script(script, &Limits::default()).expect("reads");
    assert_eq!(scene.objects.len(), 3);
    assert_eq!(scene.objects[0].attr("base"), Some(&[0.0, -450.0][..]));
    assert_eq!(scene.objects[1].kind, stdlib::Kind::Tube);
    assert_eq!(
        scene.init[0].args,
        vec![stdlib::Handle(1), stdlib::Handle(2)]
    );
    assert_eq!(scene.goals.len(), 1);
    let bad = "scene_object(\"a\", \"robot\", \"android\", #{});";
    let e = stdlib::scene_from_script(bad, &Limits::default()).expect_err("bad kind");
    assert!(
        e.message.contains("unknown kind `android`"),
        "{}",
        e.message
    );
    let bad =
        "scene_object(\"a\", \"robot\", \"robot\", #{});\nscene_init(\"in\", [\"a\", \"b\"]);";
    let e = stdlib::scene_from_script(bad, &Limits::default()).expect_err("undeclared");
    assert_eq!(e.line, Some(2));
}

#[test]
fn declarations_must_match_the_scene_a_script_runs_in() {
    let e = run_err("scene_object(\"t1\", \"robot\", \"robot\", #{});");
    assert!(
        e.message.contains("declares `t1` as a robot"),
        "{}",
        e.message
    );
    let e = run_err("scene_object(\"ghost\", \"tube\", \"tube\", #{});");
    assert!(
        e.message.contains("the scene does not have"),
        "{}",
        e.message
    );
}

/// A robot that panics on its first command, as the physics engine did on `reach: 1e20`.
struct Crashing;

impl stdlib::Robot for Crashing {
    fn pick_and_place(
        &mut self,
        _: stdlib::Handle,
        _: stdlib::Handle,
        _: stdlib::Handle,
        _: stdlib::Handle,
    ) -> stdlib::RobotResult {
        Ok(())
    }
    fn offset_x(&mut self, _: stdlib::Handle, _: f64) -> stdlib::RobotResult {
        Ok(())
    }
    fn offset_y(&mut self, _: stdlib::Handle, _: f64) -> stdlib::RobotResult {
        Ok(())
    }
    fn open(&mut self, _: stdlib::Handle, _: stdlib::Handle) -> stdlib::RobotResult {
        panic!("index out of bounds (injected, as in parry3d's epa3)")
    }
    fn close(&mut self, _: stdlib::Handle, _: stdlib::Handle) -> stdlib::RobotResult {
        Ok(())
    }
    fn weld(
        &mut self,
        _: stdlib::Handle,
        _: stdlib::Handle,
        _: stdlib::Handle,
    ) -> stdlib::RobotResult {
        Ok(())
    }
}

#[test]
fn a_panic_in_the_robot_ends_the_run_with_an_internal_error_naming_the_step() {
    let script = format!("{CELL_LETS}{GOOD}");
    let scene = cell();
    // The run happens on a helper thread so a hang fails the test instead of stalling it.
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let r = stdlib::run(&script, &mut Crashing, &scene, &Limits::default());
        let _ = tx.send(r);
    });
    let r = rx
        .recv_timeout(std::time::Duration::from_secs(120))
        .expect("the run ended instead of waiting forever");
    let e = r.expect_err("a crash is an error");
    assert!(e.message.starts_with("internal error"), "{e}");
    assert!(e.message.contains("plan step 1"), "{e}");
    assert!(e.message.contains("epa3"), "{e}");
    assert_eq!(e.step, Some(0));
}

#[test]
fn the_log_has_a_byte_budget() {
    let scene = cell();
    let mut robot = stdlib::RecordingRobot::new(&scene);
    let script = "let s = \"x\"; let j = 0; while j < 12 { s += s; j += 1; }\n\
                  let i = 0; while i < 200 { log(s); i += 1; }";
    stdlib::run(script, &mut robot, &scene, &Limits::default()).expect("runs");
    let logs: Vec<String> = robot
        .trace()
        .iter()
        .filter_map(|e| match &e.what {
            stdlib::recording::Recorded::Log(m) => Some(m.clone()),
            stdlib::recording::Recorded::Call(_) => None,
        })
        .collect();
    let bytes: usize = logs.iter().map(String::len).sum();
    assert!(bytes <= 300 * 1024, "{bytes} bytes logged");
    assert!(
        logs.last().is_some_and(|m| m.starts_with("log truncated")),
        "{:?}",
        logs.last()
    );
    assert!(logs.len() < 200);
}
