//! CLI tests: PDDL in and out — `export` (files, refusal to overwrite, `--force`), `check` on
//! PDDL files (an `:adl` file says what is unsupported and where), and the round trip
//! `.asm` → PDDL → model giving the same grounded task as the `.asm` directly.

use crate::support::{asmplan, code, root, stderr};
use lang::SourceDb;
use lang::model::Program;
use std::fs;
use std::path::{Path, PathBuf};

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("asmplan-cli-pddl-{}-{name}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    dir
}

fn examples() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = fs::read_dir(root().join("examples"))
        .expect("examples/")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "asm"))
        .collect();
    files.sort();
    files
}

fn compile_asm(path: &Path) -> Program {
    let mut db = SourceDb::new();
    let file = db.add(
        path.display().to_string(),
        fs::read_to_string(path).expect("example"),
    );
    let compiled = lang::compile(&mut db, file, stdlib::prelude_sources());
    compiled
        .program
        .unwrap_or_else(|| panic!("{} compiles: {:?}", path.display(), compiled.diagnostics))
}

fn read_pddl(domain: &str, problem: &str) -> Program {
    let mut db = SourceDb::new();
    let d = db.add("domain.pddl", domain);
    let p = db.add("problem.pddl", problem);
    let (program, diags) = lang::pddl::read(&db, d, p);
    assert!(
        diags.is_empty(),
        "the export reads back without diagnostics: {diags:#?}\n{domain}\n{problem}"
    );
    program.expect("a program")
}

/// The grounded task as sorted strings, names lower-cased (PDDL is case-insensitive).
fn task_strings(program: &Program) -> Vec<String> {
    let task = planner::ground(program).expect("grounds");
    let fact = |f: planner::FactId| {
        let fact = task.fact(f);
        let s = program.fmt_atom(fact.pred, &fact.args).to_lowercase();
        if fact.negated { format!("not-{s}") } else { s }
    };
    let sorted = |ids: &[planner::FactId]| {
        let mut v: Vec<String> = ids.iter().map(|&f| fact(f)).collect();
        v.sort();
        v.join(" ")
    };
    let mut out: Vec<String> = task
        .ops
        .iter()
        .map(|op| {
            let res: Vec<String> = op
                .resources
                .iter()
                .map(|&o| program.problem.object(o).name.to_lowercase())
                .collect();
            format!(
                "op {} pre [{}] add [{}] del [{}] uses [{}]",
                program.fmt_action(op.action, &op.args).to_lowercase(),
                sorted(&op.pre),
                sorted(&op.add),
                sorted(&op.del),
                res.join(" ")
            )
        })
        .collect();
    out.extend(
        task.facts
            .iter()
            .enumerate()
            .map(|(i, _)| format!("fact {}", fact(planner::FactId(i as u32)))),
    );
    out.push(format!("init [{}]", sorted(&task.init)));
    out.push(format!("goal [{}]", sorted(&task.goal)));
    out.sort();
    out
}

#[test]
fn every_example_exported_grounds_to_the_same_task() {
    let files = examples();
    assert!(files.len() >= 8);
    let mut n_ops = 0;
    for path in files {
        let direct = compile_asm(&path);
        let (domain, problem) = lang::pddl::write(&direct);
        let back = read_pddl(&domain, &problem);
        let (a, b) = (task_strings(&direct), task_strings(&back));
        n_ops += a.iter().filter(|s| s.starts_with("op ")).count();
        assert_eq!(
            a,
            b,
            "{}: .asm and exported PDDL ground differently",
            path.display()
        );
        // PDDL → model → PDDL is a fixed point.
        assert_eq!(
            lang::pddl::write(&back),
            (domain, problem),
            "{}",
            path.display()
        );
    }
    assert!(n_ops > 20, "the examples ground to {n_ops} operators");
}

/// Numbers on the way out: derived facts join `:init` and an action's numeric conditions become
/// a static `-numeric-ok` predicate over the parameters they read, so the PDDL task grounds to
/// the `.asm` task.
#[test]
fn numeric_conditions_and_derived_facts_export_as_strips() {
    let src = "domain d {
        type robot, spot;
        pred near(robot, spot);
        pred done(spot);
        derive near(r: robot, s: spot) when distance(r.base, s.at) <= r.reach;
        action Visit(r: robot, s: spot) { pre near(r, s), s.at.x >= 0; eff done(s); }
    }
    problem p: d {
        objects {
            arm: robot { base: [0, 0], reach: 100 };
            a: spot { at: [60, 80] };
            b: spot { at: [-10, 0] };
            c: spot { at: [101, 0] };
        }
        goal { done(a); }
    }";
    let dir = temp_dir("numeric");
    fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("numeric.asm");
    fs::write(&path, src).expect("write");
    let direct = compile_asm(&path);
    let (domain, problem) = lang::pddl::write(&direct);
    assert!(domain.contains("(visit-numeric-ok ?x1 - spot)"), "{domain}");
    assert!(
        domain.contains("(and (near ?r ?s) (visit-numeric-ok ?s))"),
        "{domain}"
    );
    // a and b are within reach; a and c lie at x >= 0.
    for fact in [
        "(near arm a)",
        "(near arm b)",
        "(visit-numeric-ok a)",
        "(visit-numeric-ok c)",
    ] {
        assert!(problem.contains(fact), "{fact} in\n{problem}");
    }
    for fact in ["(near arm c)", "(visit-numeric-ok b)"] {
        assert!(!problem.contains(fact), "{fact} not in\n{problem}");
    }
    let back = read_pddl(&domain, &problem);
    assert_eq!(task_strings(&direct), task_strings(&back));
}

#[test]
fn export_writes_both_files_and_refuses_to_overwrite() {
    let dir = temp_dir("export");
    let dir_s = dir.to_str().expect("utf-8 temp path");
    let out = asmplan(&["export", "examples/butt.asm", "--pddl", dir_s]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    assert!(
        stderr(&out).lines().any(|l| l.starts_with("wrote ")),
        "{}",
        stderr(&out)
    );
    assert!(stderr(&out).contains("domain.pddl"), "{}", stderr(&out));
    let domain = fs::read_to_string(dir.join("domain.pddl")).expect("domain written");
    let problem = fs::read_to_string(dir.join("problem.pddl")).expect("problem written");
    assert!(domain.contains("(:action pickandplace"), "{domain}");
    assert!(domain.contains("; asmplan: uses ?r"), "{domain}");
    assert!(
        problem.contains("(:goal (and (butt left right)))"),
        "{problem}"
    );

    fs::write(dir.join("problem.pddl"), "keep me").expect("overwrite for the test");
    let again = asmplan(&["export", "examples/butt.asm", "--pddl", dir_s]);
    assert_eq!(code(&again), 2, "refuses: {}", stderr(&again));
    assert!(
        stderr(&again).contains("exists; pass --force to overwrite it"),
        "{}",
        stderr(&again)
    );
    assert_eq!(
        fs::read_to_string(dir.join("problem.pddl")).expect("kept"),
        "keep me"
    );
    assert_eq!(
        fs::read_to_string(dir.join("domain.pddl")).expect("kept"),
        domain,
        "nothing written on refusal"
    );

    let forced = asmplan(&["export", "examples/butt.asm", "--pddl", dir_s, "--force"]);
    assert_eq!(code(&forced), 0, "{}", stderr(&forced));
    assert_eq!(
        fs::read_to_string(dir.join("problem.pddl")).expect("rewritten"),
        problem
    );
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn exported_files_check_clean() {
    let dir = temp_dir("check");
    let dir_s = dir.to_str().expect("utf-8 temp path");
    let out = asmplan(&["export", "examples/frame.asm", "--pddl", dir_s]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let d = dir.join("domain.pddl");
    let p = dir.join("problem.pddl");
    let check = asmplan(&[
        "check",
        d.to_str().expect("utf-8"),
        p.to_str().expect("utf-8"),
    ]);
    assert_eq!(code(&check), 0, "{}", stderr(&check));
    let err = stderr(&check);
    assert!(
        !err.contains("[E") && !err.contains("[W"),
        "no diagnostics: {err}"
    );
    assert!(err.contains("0 warnings"), "{err}");
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn an_adl_file_says_what_is_unsupported_and_where() {
    let dir = temp_dir("adl");
    fs::create_dir_all(&dir).expect("temp dir");
    let d = dir.join("domain.pddl");
    let p = dir.join("problem.pddl");
    fs::write(
        &d,
        "(define (domain d)\n  (:requirements :adl)\n  (:predicates (p ?x) (q ?x))\n  (:action a :parameters (?x)\n    :precondition (forall (?y) (p ?y))\n    :effect (q ?x)))\n",
    )
    .expect("write");
    fs::write(
        &p,
        "(define (problem t) (:domain d) (:objects o) (:init (p o)) (:goal (q o)))\n",
    )
    .expect("write");
    let out = asmplan(&[
        "check",
        d.to_str().expect("utf-8"),
        p.to_str().expect("utf-8"),
    ]);
    let err = stderr(&out);
    assert_eq!(code(&out), 1, "{err}");
    assert!(
        err.contains("W0401") && err.contains("`:adl` is not supported"),
        "{err}"
    );
    assert!(
        err.contains("E0405") && err.contains("`forall` (a universal quantifier) is not supported"),
        "{err}"
    );
    assert!(err.contains("domain.pddl:5:"), "points at line 5: {err}");
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn corpus_problems_check_clean_through_the_cli() {
    let corpus = root().join("tests/pddl");
    for (d, p) in [
        ("gripper/domain.pddl", "gripper/prob01.pddl"),
        ("logistics/domain.pddl", "logistics/problogistics-4-0.pddl"),
    ] {
        let d = corpus.join(d);
        let p = corpus.join(p);
        let out = asmplan(&[
            "check",
            d.to_str().expect("utf-8"),
            p.to_str().expect("utf-8"),
        ]);
        assert_eq!(code(&out), 0, "{}", stderr(&out));
    }
}

/// The plan file of `asmplan plan … -o PLAN` as the PDDL tools read it.
/// Fast Downward's only plan reader (its driver's plan manager) accepts a file only when the last
/// line is `; cost = N (unit cost)`; pddl-pyvalidator matches action names case-sensitively, so a
/// plan for a `.asm` problem must use the exported PDDL names (`lang::pddl::Names::plan_line`).
/// If this fails, the fix belongs in `ipc_text` in src/commands/plan.rs.
#[test]
fn ipc_plans_are_read_by_fast_downward_and_match_the_exported_names() {
    let dir = temp_dir("ipc");
    fs::create_dir_all(&dir).expect("temp dir");
    let plan = dir.join("butt.plan");
    let out = asmplan(&[
        "plan",
        "examples/butt.asm",
        "-o",
        plan.to_str().expect("utf-8"),
    ]);
    assert_eq!(code(&out), 0, "{}", stderr(&out));
    let text = fs::read_to_string(&plan).expect("plan written");
    let actions: Vec<&str> = text.lines().filter(|l| l.starts_with('(')).collect();
    let last = text.lines().last().unwrap_or_default();
    assert_eq!(
        last,
        format!("; cost = {} (unit cost)", actions.len()),
        "Fast Downward's plan reader needs this last line (src/commands/plan.rs ipc_text):\n{text}"
    );
    assert!(
        text.ends_with('\n'),
        "the cost line ends with a newline: {text:?}"
    );
    let program = compile_asm(&root().join("examples/butt.asm"));
    let (domain, _) = lang::pddl::write(&program);
    for line in &actions {
        let name = line
            .trim_start_matches('(')
            .split([' ', ')'])
            .next()
            .unwrap_or_default();
        assert!(
            domain.contains(&format!("(:action {name}\n")),
            "`{name}` is not an action of the exported domain; name plan steps with lang::pddl::Names::plan_line (src/commands/plan.rs ipc_text):\n{text}"
        );
    }
    let _ = fs::remove_dir_all(&dir);
}

#[test]
fn corpus_problems_written_and_read_back_ground_to_the_same_task() {
    let corpus = root().join("tests/pddl");
    let cases = [
        ("gripper", "prob02.pddl"),
        ("logistics", "problogistics-5-0.pddl"),
        ("blocksworld", "prob06.pddl"),
        ("miconic", "prob04.pddl"),
        ("ferry", "prob04.pddl"),
    ];
    for (dir, prob) in cases {
        let domain = fs::read_to_string(corpus.join(dir).join("domain.pddl")).expect("domain");
        let problem = fs::read_to_string(corpus.join(dir).join(prob)).expect("problem");
        let first = read_pddl(&domain, &problem);
        let (d, p) = lang::pddl::write(&first);
        let second = read_pddl(&d, &p);
        let (a, b) = (task_strings(&first), task_strings(&second));
        assert!(
            a.iter().filter(|s| s.starts_with("op ")).count() > 3,
            "{dir}/{prob} grounds to operators"
        );
        assert_eq!(
            a, b,
            "{dir}/{prob}: PDDL and its rewrite ground differently"
        );
    }
}

const LOAD_DOMAIN: &str = "(define (domain load)
  (:requirements :strips :typing :numeric-fluents)
  (:types truck package)
  (:functions (capacity ?t - truck) - number (weight ?p - package) - number)
  (:predicates (loaded ?p - package ?t - truck) (free ?p - package))
  (:action load
    :parameters (?p - package ?t - truck)
    :precondition (and (free ?p) (<= (weight ?p) (capacity ?t))
                       (not (> (* 2 (weight ?p)) (+ (capacity ?t) 1))))
    :effect (and (loaded ?p ?t) (not (free ?p)))))
";

const LOAD_PROBLEM: &str = "(define (problem two) (:domain load)
  (:objects small big - truck light heavy - package)
  (:init (free light) (free heavy)
         (= (capacity small) 10) (= (capacity big) 90)
         (= (weight light) 5) (= (weight heavy) 50))
  (:goal (loaded light small)))
";

/// PDDL numeric functions of one object that no action changes are read as attributes, and
/// comparisons over them in preconditions filter the groundings as `.asm` conditions do.
#[test]
fn static_numeric_functions_are_read_as_attributes() {
    let program = read_pddl(LOAD_DOMAIN, LOAD_PROBLEM);
    assert_eq!(program.domain.attrs, ["capacity", "weight"]);
    let check = planner::numeric::NumCheck::new(&program);
    let action = &program.domain.actions[0];
    let obj = |n: &str| program.problem.object_named(n).expect("object");
    let mut allowed = Vec::new();
    for p in ["light", "heavy"] {
        for t in ["small", "big"] {
            if check.holds(action, &[obj(p), obj(t)]) {
                allowed.push(format!("{p} in {t}"));
            }
        }
    }
    // heavy in small: 50 > 10. heavy in big: 2·50 > 90 + 1, refused by the negated test.
    assert_eq!(allowed, ["light in small", "light in big"]);
    let task = planner::ground(&program).expect("grounds");
    let ops: Vec<String> = task
        .ops
        .iter()
        .map(|o| program.fmt_action(o.action, &o.args))
        .collect();
    assert_eq!(
        ops,
        ["load(light, small)"],
        "the goal's only relevant operator"
    );
    // Exported again, the conditions become static facts: the same task.
    let (domain, problem) = lang::pddl::write(&program);
    assert!(
        problem.contains("(load-numeric-ok light small)"),
        "{problem}"
    );
    assert!(
        !problem.contains("(load-numeric-ok heavy big)"),
        "{problem}"
    );
    assert_eq!(
        task_strings(&program),
        task_strings(&read_pddl(&domain, &problem))
    );
}

/// A numeric fluent an action changes, or a function of two objects, is refused where it is.
#[test]
fn changing_numeric_fluents_are_refused_at_their_place() {
    let domain = LOAD_DOMAIN
        .replace(
            "(weight ?p - package) - number)",
            "(weight ?p - package) - number (dist ?a ?b - truck))",
        )
        .replace(
            ":effect (and (loaded ?p ?t)",
            ":effect (and (increase (capacity ?t) 1) (loaded ?p ?t)",
        );
    let mut db = SourceDb::new();
    let d = db.add("domain.pddl", domain.as_str());
    let p = db.add("problem.pddl", LOAD_PROBLEM);
    let (program, diags) = lang::pddl::read(&db, d, p);
    assert!(program.is_none());
    let text = lang::render_text(&db, &diags, false);
    assert!(
        text.contains("`increase` changes the numeric function `capacity`"),
        "{text}"
    );
    assert!(
        text.contains("domain.pddl:10:"),
        "located at the effect: {text}"
    );
    assert!(
        text.contains("the numeric function `dist` of 2 arguments is not supported"),
        "{text}"
    );
    assert!(text.contains("E0405"), "{text}");
}
