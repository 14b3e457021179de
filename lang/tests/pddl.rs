//! The PDDL reader and writer through their public entry points: every corpus file reads
//! with zero errors, bad PDDL gives the expected diagnostics at the expected places, and
//! PDDL → model → PDDL reads back to the same model.

use lang::model::{Condition, Program, Term};
use lang::{SourceDb, has_errors, pddl};
use std::path::{Path, PathBuf};

/// `CODE line:col message` per diagnostic, after reading `domain` and `problem`.
fn check_diagnostics(domain: &str, problem: &str) -> String {
    let mut db = SourceDb::new();
    let d = db.add("domain.pddl", domain);
    let p = db.add("problem.pddl", problem);
    let (program, diags) = pddl::read(&db, d, p);
    assert_eq!(
        program.is_some(),
        !has_errors(&diags),
        "a program exactly when there is no error"
    );
    diags
        .iter()
        .map(|x| {
            let (line, col) = db.line_col(x.primary.span.file, x.primary.span.start);
            let file = if x.primary.span.file == d { "d" } else { "p" };
            format!("{} {file}{line}:{col} {}", x.code, x.message)
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn read_ok(domain: &str, problem: &str) -> Program {
    let mut db = SourceDb::new();
    let d = db.add("domain.pddl", domain);
    let p = db.add("problem.pddl", problem);
    let (program, diags) = pddl::read(&db, d, p);
    assert!(!has_errors(&diags), "{diags:#?}");
    program.expect("no errors, so a program")
}

const TINY_DOMAIN: &str = "(define (domain d) (:requirements :strips) (:predicates (p ?x) (q ?x))
  (:action a :parameters (?x) :precondition (p ?x) :effect (and (q ?x) (not (p ?x)))))";
const TINY_PROBLEM: &str =
    "(define (problem t) (:domain d) (:objects o) (:init (p o)) (:goal (q o)))";

// ---------------------------------------------------------------- the corpus

fn corpus_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/pddl")
}

/// (domain, problem) pairs of the corpus: every `*.pddl` beside a `domain.pddl`.
fn corpus() -> Vec<(PathBuf, PathBuf)> {
    let mut pairs = Vec::new();
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(corpus_dir())
        .expect("tests/pddl exists")
        .map(|e| e.expect("dir entry").path())
        .filter(|p| p.join("domain.pddl").is_file())
        .collect();
    dirs.sort();
    for dir in dirs {
        let mut probs: Vec<PathBuf> = std::fs::read_dir(&dir)
            .expect("corpus dir")
            .map(|e| e.expect("dir entry").path())
            .filter(|p| p.extension().is_some_and(|e| e == "pddl") && !p.ends_with("domain.pddl"))
            .collect();
        probs.sort();
        for p in probs {
            pairs.push((dir.join("domain.pddl"), p));
        }
    }
    pairs
}

#[test]
fn every_corpus_problem_reads_without_diagnostics() {
    let pairs = corpus();
    assert!(pairs.len() >= 40, "the corpus has {} problems", pairs.len());
    for (d, p) in pairs {
        let mut db = SourceDb::new();
        let di = db.add(
            d.display().to_string(),
            std::fs::read_to_string(&d).expect("domain"),
        );
        let pi = db.add(
            p.display().to_string(),
            std::fs::read_to_string(&p).expect("problem"),
        );
        let (program, diags) = pddl::read(&db, di, pi);
        assert!(diags.is_empty(), "{}: {diags:#?}", p.display());
        let program = program.expect("a program");
        assert!(!program.domain.actions.is_empty() && !program.problem.goal.is_empty());
    }
}

#[test]
fn logistics_keeps_the_arity_of_in_with_a_repeated_variable() {
    let dir = corpus_dir().join("logistics");
    let d = std::fs::read_to_string(dir.join("domain.pddl")).expect("domain");
    let p = std::fs::read_to_string(dir.join("problogistics-4-0.pddl")).expect("problem");
    let program = read_ok(&d, &p);
    let pred = program.domain.pred_named("in").expect("in");
    assert_eq!(program.domain.pred(pred).params.len(), 2);
    assert_eq!(program.problem.objects.len(), 15);
}

#[test]
fn either_types_become_a_common_parent() {
    let program = read_ok(
        "(define (domain d) (:requirements :strips :typing)
           (:types car - vehicle vehicle port - thing location)
           (:predicates (docked ?x - (either port location)) (near ?x - (either location port)))
           (:action dock :parameters (?p - port) :effect (docked ?p)))",
        "(define (problem t) (:domain d) (:objects c - car p - port l - location) (:init) (:goal (docked p)))",
    );
    let dom = &program.domain;
    let docked = dom.pred(dom.pred_named("docked").expect("docked"));
    let either = docked.params[0];
    assert_eq!(dom.ty(either).name, "(either port location)");
    let near = dom.pred(dom.pred_named("near").expect("near"));
    assert_eq!(
        near.params[0], either,
        "one synthetic type per set of members"
    );
    for member in ["port", "location"] {
        let m = dom.type_named(member).expect("member");
        assert!(
            dom.is_subtype(m, either),
            "{member} is under the either type"
        );
    }
    let car = dom.type_named("car").expect("car");
    assert!(!dom.is_subtype(car, either));
    let thing = dom.type_named("thing").expect("thing");
    assert!(dom.is_subtype(car, thing));
    let (d, p) = pddl::write(&program);
    assert!(d.contains("(docked ?x - (either port location))"), "{d}");
    for decl in [
        "car - vehicle",
        "vehicle - thing",
        "port - thing",
        "location - object",
        "thing - object",
    ] {
        assert!(
            d.lines().any(|l| l
                .trim()
                .trim_start_matches("(:types ")
                .trim_end_matches(')')
                == decl),
            "{decl}: {d}"
        );
    }
    assert!(
        !d.contains("either port location) -"),
        "the synthetic type is not declared: {d}"
    );
    assert_eq!(dump(&read_ok(&d, &p)), dump(&program));
}

#[test]
fn names_are_case_insensitive_and_lowered() {
    let program = read_ok(
        "(DEFINE (DOMAIN D) (:REQUIREMENTS :STRIPS) (:PREDICATES (P ?X))
          (:ACTION Go :PARAMETERS (?X) :PRECONDITION (P ?x) :EFFECT (NOT (p ?X))))",
        "(define (problem T) (:domain d) (:objects Obj) (:init (P OBJ)) (:goal (not (p obj))))",
    );
    assert_eq!(program.domain.actions[0].name, "go");
    assert_eq!(program.problem.objects[0].name, "obj");
}

#[test]
fn constants_are_objects_and_equality_is_a_condition() {
    let program = read_ok(
        "(define (domain d) (:requirements :strips :typing :equality)
           (:types loc) (:constants home - loc) (:predicates (at ?l - loc))
           (:action go :parameters (?a ?b - loc)
              :precondition (and (at ?a) (not (= ?a ?b)) (not (= ?b home)))
              :effect (and (at ?b) (not (at ?a)))))",
        "(define (problem t) (:domain d) (:objects x y - loc) (:init (at home)) (:goal (at y)))",
    );
    let names: Vec<&str> = program
        .problem
        .objects
        .iter()
        .map(|o| o.name.as_str())
        .collect();
    assert_eq!(names, vec!["home", "x", "y"]);
    let pre = &program.domain.actions[0].pre;
    assert!(matches!(
        pre[1],
        Condition::Eq {
            a: Term::Param(0),
            b: Term::Param(1),
            equal: false,
            ..
        }
    ));
    assert!(matches!(pre[2], Condition::Eq { b: Term::Object(o), .. } if o.0 == 0));
}

#[test]
fn one_file_may_hold_both_definitions() {
    let mut db = SourceDb::new();
    let f = db.add("both.pddl", format!("{TINY_DOMAIN}\n{TINY_PROBLEM}"));
    let (program, diags) = pddl::read(&db, f, f);
    assert!(diags.is_empty(), "{diags:#?}");
    assert_eq!(program.expect("program").problem.name, "t");
}

// ---------------------------------------------------------------- bad PDDL

#[test]
fn adl_says_what_is_unsupported_and_where() {
    let out = check_diagnostics(
        "(define (domain d) (:requirements :adl) (:predicates (p ?x) (q ?x))
  (:action a :parameters (?x)
    :precondition (or (p ?x) (q ?x))
    :effect (forall (?y) (when (p ?y) (q ?y)))))",
        TINY_PROBLEM,
    );
    assert_eq!(
        out,
        "W0401 d1:35 requirement `:adl` is not supported; its constructs (disjunctions, quantifiers and conditional effects) are errors where they appear\n\
         E0405 d3:19 `or` (a disjunction) is not supported\n\
         E0405 d4:13 `forall` in an effect is not supported"
    );
}

#[test]
fn unsupported_sections_and_numeric_fluents() {
    let out = check_diagnostics(
        "(define (domain d) (:requirements :strips :numeric-fluents)
  (:predicates (p)) (:functions (fuel ?x))
  (:derived (p) (p))
  (:durative-action m :parameters () :duration (= ?duration 1) :condition () :effect ())
  (:action a :parameters () :precondition (> (fuel) 1) :effect (increase (fuel) 1)))",
        "(define (problem t) (:domain d) (:init (= (fuel) 3) (at 5 (p))) (:goal (p)))",
    );
    let codes: Vec<&str> = out
        .lines()
        .map(|l| l.split(' ').take(2).collect::<Vec<_>>().join(" ").leak() as &str)
        .collect();
    assert_eq!(
        codes,
        vec![
            // `:numeric-fluents` is read in part: `fuel` is an attribute of one object, so
            // `(fuel)` lacks its argument; the effect that changes it is refused.
            "E0405 d3:3",
            "E0405 d4:3",
            "E0409 d5:46",
            "E0405 d5:64",
            "E0404 p1:40",
            "E0405 p1:53"
        ],
        "{out}"
    );
    assert!(
        out.contains("`increase` changes the numeric function `fuel`"),
        "{out}"
    );
    assert!(out.contains("a durative action is not supported"), "{out}");
    assert!(
        out.contains("a timed initial literal is not supported"),
        "{out}"
    );
}

#[test]
fn action_costs_are_ignored_with_one_warning() {
    let out = check_diagnostics(
        "(define (domain d) (:requirements :strips :action-costs) (:predicates (p ?x) (q ?x))
  (:functions (total-cost) - number (dist ?x) - number)
  (:action a :parameters (?x) :precondition (p ?x) :effect (and (q ?x) (increase (total-cost) (dist ?x)))))",
        "(define (problem t) (:domain d) (:objects o) (:init (p o) (= (total-cost) 0) (= (dist o) 4))
           (:goal (q o)) (:metric minimize (total-cost)))",
    );
    assert_eq!(
        out,
        "W0402 d1:43 `:action-costs` is ignored: plans are found as if every action cost the same"
    );
}

#[test]
fn unknown_names_arity_and_types() {
    let out = check_diagnostics(
        "(define (domain d) (:requirements :strips :typing) (:types a b) (:predicates (p ?x - a) (r ?x - c))
  (:action go :parameters (?x - b ?y) :precondition (and (p ?x) (q ?x) (p ?x ?y) (p ?z) (p k)) :effect (p ?y)))",
        "(define (problem t) (:domain d) (:objects o - b) (:init (p o) (p u)) (:goal (p ?x)))",
    );
    assert_eq!(
        out,
        "E0407 d1:97 unknown type `c`\n\
         E0413 d2:61 `?x` has type `b`, but the predicate expects `a` here\n\
         E0408 d2:66 unknown predicate `q`\n\
         E0409 d2:72 `p` takes 1 argument(s), found 2\n\
         E0410 d2:85 unknown variable `?z`\n\
         E0411 d2:92 unknown constant `k`\n\
         E0413 p1:60 `o` has type `b`, but the predicate expects `a` here\n\
         E0411 p1:66 unknown object `u`\n\
         E0410 p1:80 `?x` is a variable, but a goal or `:init` names objects",
    );
}

#[test]
fn unbalanced_parentheses_recover_at_the_next_section() {
    let out = check_diagnostics(
        "(define (domain d) (:requirements :strips)
  (:predicates (p ?x) (q ?x)
  (:action a :parameters (?x) :precondition (p ?x) :effect (q ?x)))",
        "(define (problem t) (:domain d) (:objects o) (:init (p o)) (:goal (q o))))",
    );
    assert_eq!(
        out,
        "E0402 d2:3 this `(` is never closed\nE0403 p1:74 unexpected `)`"
    );
}

#[test]
fn the_files_in_the_wrong_order() {
    let out = check_diagnostics(TINY_PROBLEM, TINY_DOMAIN);
    assert!(
        out.starts_with("E0414 d1:1 domain.pddl holds no `(define (domain …) …)`"),
        "{out}"
    );
    let mut db = SourceDb::new();
    let d = db.add("domain.pddl", TINY_PROBLEM);
    let p = db.add("problem.pddl", TINY_DOMAIN);
    let (_, diags) = pddl::read(&db, d, p);
    assert_eq!(
        diags[0].hint.as_deref(),
        Some("it holds a problem: give the domain file first, then the problem file")
    );
}

#[test]
fn duplicates_requirements_and_odd_forms() {
    let out = check_diagnostics(
        "(define (domain d) (:requirements :strips :typo)
  (:types t - u u - t) (:predicates (p ?x) (p ?y))
  (:action a :parameters (?x ?x) :effect (p ?x)) (:action a :parameters () :effect ()))",
        "(define (problem t) (:domain other) (:objects o o) (:init (not (p o))) (:goal (and)))",
    );
    assert_eq!(
        out,
        "E0406 d1:43 unknown requirement `:typo`\n\
         E0415 d2:11 type `t` is its own ancestor\n\
         E0412 d2:45 predicate `p` is defined twice\n\
         E0412 d3:30 parameter `?x` is defined twice\n\
         E0412 d3:59 action `a` is defined twice\n\
         W0406 p1:49 `o` is declared twice; the second is ignored\n\
         W0403 p1:30 the problem is for domain `other`, but the domain file defines `d`\n\
         E0404 p1:59 `:init` lists the atoms that are true; a negation has no place there\n\
         W0404 d2:3 this needs `:typing`, which is not declared in `:requirements`"
    );
}

#[test]
fn garbage_never_panics() {
    for text in [
        "",
        ")",
        "(((",
        "(define",
        "(define (domain))",
        "(define (domain d) (:action))",
        "(:action a)",
        "\"é\"",
        "(define (problem p) (:goal))",
    ] {
        let out = check_diagnostics(text, text);
        assert!(out.contains('E'), "{text:?} gives an error: {out}");
    }
}

// ---------------------------------------------------------------- write and read back

/// The model as sorted, name-based text: equal dumps mean the same task.
fn dump(p: &Program) -> String {
    let d = &p.domain;
    let ty = |t: lang::model::TypeId| d.ty(t).name.clone();
    let obj = |o: lang::model::ObjectId| p.problem.object(o).name.clone();
    let mut lines = Vec::new();
    for t in d.types.iter().skip(1) {
        let mut parents: Vec<String> = t.parents.iter().map(|&q| ty(q)).collect();
        parents.sort();
        lines.push(format!("type {} < {}", t.name, parents.join(",")));
    }
    for pr in &d.preds {
        let params: Vec<String> = pr.params.iter().map(|&t| ty(t)).collect();
        lines.push(format!("pred {}({})", pr.name, params.join(",")));
    }
    for a in &d.actions {
        let term = |t: &Term| match t {
            Term::Param(i) => format!("#{i}"),
            Term::Object(o) => obj(*o),
        };
        let params: Vec<String> = a.params.iter().map(|q| ty(q.ty)).collect();
        let mut pre: Vec<String> = a
            .pre
            .iter()
            .map(|c| match c {
                Condition::Lit(l) => {
                    let args: Vec<String> = l.atom.args.iter().map(term).collect();
                    format!(
                        "{}{}({})",
                        if l.positive { "" } else { "!" },
                        d.pred(l.atom.pred).name,
                        args.join(",")
                    )
                }
                Condition::Eq { a, b, equal, .. } => {
                    format!("{}{}{}", term(a), if *equal { "==" } else { "!=" }, term(b))
                }
            })
            .collect();
        pre.sort();
        let mut eff: Vec<String> = a
            .eff
            .iter()
            .map(|l| {
                let args: Vec<String> = l.atom.args.iter().map(term).collect();
                format!(
                    "{}{}({})",
                    if l.positive { "" } else { "!" },
                    d.pred(l.atom.pred).name,
                    args.join(",")
                )
            })
            .collect();
        eff.sort();
        lines.push(format!(
            "action {}({}) uses {:?} pre {} eff {}",
            a.name,
            params.join(","),
            a.uses,
            pre.join(" "),
            eff.join(" ")
        ));
    }
    let mut objs: Vec<String> = p
        .problem
        .objects
        .iter()
        .map(|o| format!("object {} : {}", o.name, ty(o.ty)))
        .collect();
    objs.sort();
    lines.extend(objs);
    let mut init: Vec<String> = p
        .problem
        .init
        .iter()
        .map(|a| format!("init {}", p.fmt_atom(a.pred, &a.args)))
        .collect();
    init.sort();
    lines.extend(init);
    let mut goal: Vec<String> = p
        .problem
        .goal
        .iter()
        .map(|g| {
            format!(
                "goal {}{}",
                if g.positive { "" } else { "!" },
                p.fmt_atom(g.atom.pred, &g.atom.args)
            )
        })
        .collect();
    goal.sort();
    lines.extend(goal);
    lines.join("\n")
}

#[test]
fn every_corpus_problem_writes_and_reads_back_the_same() {
    for (d, p) in corpus() {
        let dt = std::fs::read_to_string(&d).expect("domain");
        let pt = std::fs::read_to_string(&p).expect("problem");
        let first = read_ok(&dt, &pt);
        let (wd, wp) = pddl::write(&first);
        let second = read_ok(&wd, &wp);
        assert_eq!(dump(&first), dump(&second), "{}:\n{wd}\n{wp}", p.display());
        let (wd2, wp2) = pddl::write(&second);
        assert_eq!((wd, wp), (wd2, wp2), "writing is a fixed point");
    }
}

#[test]
fn uses_survive_the_round_trip_as_a_comment() {
    let mut program = read_ok(TINY_DOMAIN, TINY_PROBLEM);
    program.domain.actions[0].uses = vec![0];
    let (d, p) = pddl::write(&program);
    assert!(d.contains("    ; asmplan: uses ?x\n"), "{d}");
    let back = read_ok(&d, &p);
    assert_eq!(back.domain.actions[0].uses, vec![0]);
}

#[test]
fn written_names_are_valid_and_unique() {
    let mut program = read_ok(TINY_DOMAIN, TINY_PROBLEM);
    program.domain.actions[0].name = "PickAndPlace".to_string();
    program.domain.preds[0].name = "Not".to_string();
    program.domain.preds[1].name = "not".to_string();
    program.problem.objects[0].name = "_tray".to_string();
    let (d, p) = pddl::write(&program);
    assert!(d.contains("(:action pickandplace"), "{d}");
    assert!(
        d.contains("(:predicates (not_ ?x)\n               (not__2 ?x))"),
        "{d}"
    );
    assert!(p.contains("(:objects n_tray)"), "{p}");
    let back = read_ok(&d, &p);
    assert_eq!(back.domain.preds.len(), 2);
}

#[test]
fn the_written_text_of_a_small_typed_domain() {
    let program = read_ok(
        "(define (domain d) (:requirements :strips :typing :equality :negative-preconditions)
           (:types loc truck) (:constants home - loc) (:predicates (at ?t - truck ?l - loc) (busy ?t - truck))
           (:action go :parameters (?t - truck ?a ?b - loc)
              :precondition (and (at ?t ?a) (not (busy ?t)) (not (= ?a ?b)))
              :effect (and (at ?t ?b) (not (at ?t ?a)))))",
        "(define (problem t) (:domain d) (:objects x - loc k - truck) (:init (at k home)) (:goal (and (at k x) (not (busy k)))))",
    );
    let (d, p) = pddl::write(&program);
    assert_eq!(
        d,
        "(define (domain d)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types loc - object
          truck - object)
  (:predicates (at ?t - truck ?l - loc)
               (busy ?t - truck))
  (:action go
    :parameters (?t - truck ?a - loc ?b - loc)
    :precondition (and (at ?t ?a) (not (busy ?t)) (not (= ?a ?b)))
    :effect (and (at ?t ?b) (not (at ?t ?a))))
)
"
    );
    assert_eq!(
        p,
        "(define (problem t)
  (:domain d)
  (:objects home x - loc
    k - truck)
  (:init (at k home))
  (:goal (and (at k x)
              (not (busy k)))))
"
    );
}

// ---------------------------------------------------------------- the diagnostics index

/// The PDDL section of the registry (`lang::codes::PDDL`, from which docs/diagnostics.md is
/// generated) names exactly the codes the reader emits.
#[test]
fn every_registered_pddl_code_is_emitted_and_only_those() {
    let mut sources =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/pddl.rs"))
            .expect("src/pddl.rs");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/pddl");
    for e in std::fs::read_dir(&src).expect("src/pddl") {
        sources.push_str(&std::fs::read_to_string(e.expect("entry").path()).expect("source"));
    }
    for code in lang::codes::PDDL.codes {
        assert!(
            sources.contains(&format!("codes::{}", code.code)),
            "{} is never emitted",
            code.code
        );
        assert!(code.code.starts_with("E04") || code.code.starts_with("W04"));
    }
    for (at, _) in sources
        .match_indices("codes::E04")
        .chain(sources.match_indices("codes::W04"))
    {
        let code = &sources[at + 7..at + 12];
        assert!(
            lang::codes::PDDL.codes.iter().any(|c| c.code == code),
            "{code} is emitted but not registered in lang::codes::PDDL"
        );
    }
}

#[test]
fn a_metric_without_costs_is_ignored_with_a_warning() {
    let problem = TINY_PROBLEM.replace(
        "(:goal (q o))",
        "(:goal (q o)) (:metric minimize (total-time))",
    );
    let out = check_diagnostics(TINY_DOMAIN, &problem);
    assert_eq!(
        out,
        "W0405 p1:74 `:metric` is ignored: asmplan looks for plans with few steps"
    );
}

#[test]
fn plan_lines_use_the_written_names() {
    let mut program = read_ok(TINY_DOMAIN, TINY_PROBLEM);
    program.domain.actions[0].name = "PickAndPlace".to_string();
    program.problem.objects[0].name = "Tray".to_string();
    let names = pddl::Names::new(&program);
    let line = names.plan_line(lang::model::ActionId(0), &[lang::model::ObjectId(0)]);
    assert_eq!(line, "(pickandplace tray)");
    let (d, p) = pddl::write(&program);
    assert!(
        d.contains("(:action pickandplace") && p.contains("(:objects tray)"),
        "{d}{p}"
    );
}

#[test]
fn deep_nesting_is_an_error_not_a_stack_overflow() {
    let deep = format!(
        "(define (domain d) (:predicates (p)) (:action a :precondition {}(p){} :effect (p)))",
        "(and ".repeat(100_000),
        ")".repeat(100_000)
    );
    let out = check_diagnostics(&deep, TINY_PROBLEM);
    assert!(
        out.contains("E0404 d1:") && out.contains("parentheses nested deeper than 200"),
        "{}",
        &out[..out.len().min(400)]
    );
}

#[test]
fn an_action_field_given_twice_is_an_error() {
    let domain = TINY_DOMAIN.replace(":effect (and", ":precondition (q ?x) :effect (and");
    let out = check_diagnostics(&domain, TINY_PROBLEM);
    assert!(
        out.starts_with("E0412 d2:52 field `:precondition` is defined twice"),
        "{out}"
    );
}

#[test]
fn mangled_corpus_files_never_panic() {
    let dir = corpus_dir().join("ferry");
    let domain = std::fs::read_to_string(dir.join("domain.pddl")).expect("domain");
    let problem = std::fs::read_to_string(dir.join("prob03.pddl")).expect("problem");
    let pieces = [
        "(", ")", "?", ":", "-", " ", "either", "(not", "(and", "é", ";", "\n", "(:action",
    ];
    let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move |n: usize| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 33) as usize) % n.max(1)
    };
    let mut errors = 0;
    for round in 0..300 {
        let mut d: Vec<char> = domain.chars().collect();
        let mut p: Vec<char> = problem.chars().collect();
        for _ in 0..1 + round % 4 {
            let target = if next(2) == 0 { &mut d } else { &mut p };
            let at = next(target.len());
            match next(3) {
                0 if !target.is_empty() => {
                    target.remove(at);
                }
                1 => {
                    let piece = pieces[next(pieces.len())];
                    for (k, c) in piece.chars().enumerate() {
                        target.insert(at + k, c);
                    }
                }
                _ => target.truncate(at),
            }
        }
        let (d, p): (String, String) = (d.into_iter().collect(), p.into_iter().collect());
        let mut db = SourceDb::new();
        let di = db.add("d.pddl", d);
        let pi = db.add("p.pddl", p);
        let (program, diags) = pddl::read(&db, di, pi);
        assert_eq!(program.is_some(), !has_errors(&diags));
        for x in &diags {
            let text_len = db.text(x.primary.span.file).len() as u32;
            assert!(
                x.primary.span.start <= x.primary.span.end && x.primary.span.end <= text_len,
                "{x:?}"
            );
        }
        errors += usize::from(has_errors(&diags));
    }
    assert!(
        errors > 100,
        "most mangled files are wrong ({errors} of 300)"
    );
}
