//! Tests through the public API: the model `compile` builds, the JSON renderer, recovery
//! counts, and property tests that no input (random bytes, mutated examples, deep nesting,
//! non-UTF-8) makes `compile` panic, hang, or fail without an error diagnostic.

use lang::model::{Condition, Term, TypeId, Value};
use lang::{AttrRule, AttrShape, Prelude, Severity, SourceDb};
use proptest::prelude::*;

const CELL: &str = "domain cell {
    type robot, place, part;
    type slot: place;
    pred at(part, place);
    pred free(slot);
    action Move(r: robot, p: part, from: place, to: slot) {
        uses r;
        pre at(p, from), free(to), from != to;
        eff !at(p, from), at(p, to), !free(to);
        do { move_part(r, p, to); }
    }
}
";

const CELL_ATTRS: &[AttrRule] = &[
    AttrRule {
        ty: "robot",
        name: "reach",
        shape: AttrShape::Number,
        doc: "mm",
    },
    AttrRule {
        ty: "place",
        name: "at",
        shape: AttrShape::List(2),
        doc: "[x, y] mm",
    },
];

fn preludes() -> [Prelude; 1] {
    [Prelude {
        path: "test::cell",
        text: CELL,
        attrs: CELL_ATTRS,
    }]
}

fn compile(text: &str) -> (SourceDb, lang::Compiled) {
    let mut db = SourceDb::new();
    let file = db.add("t.asm", text);
    let compiled = lang::compile(&mut db, file, &preludes());
    (db, compiled)
}

const PROBLEM: &str = "use test::cell;
problem p: cell {
    objects {
        arm: robot { reach: 900 };
        bin: place { at: [1, -2.5] };
        s1, s2: slot;
        x: part;
    }
    init { at(x, bin); free(s1); free(s2); }
    goal { at(x, s1); !at(x, bin); }
}
";

#[test]
fn model_is_typed_and_resolved() {
    let (db, compiled) = compile(PROBLEM);
    assert!(
        compiled.diagnostics.is_empty(),
        "{:?}",
        compiled.diagnostics
    );
    let program = compiled.program.expect("no errors, so a program");
    let domain = &program.domain;
    assert_eq!(domain.name, "cell");
    assert_eq!(domain.types[0].name, "object");
    assert!(domain.types[0].parents.is_empty());
    let robot = domain.type_named("robot").expect("robot");
    let slot = domain.type_named("slot").expect("slot");
    let place = domain.type_named("place").expect("place");
    assert_eq!(domain.ty(robot).parents, vec![TypeId(0)]);
    assert_eq!(domain.ty(slot).parents, vec![place]);
    assert!(domain.is_subtype(slot, place));

    let action = &domain.actions[0];
    assert_eq!(action.name, "Move");
    assert_eq!(action.uses, vec![0]);
    assert_eq!(action.params[3].ty, slot);
    assert_eq!(action.pre.len(), 3);
    match &action.pre[2] {
        Condition::Eq { a, b, equal, .. } => {
            assert_eq!((*a, *b, *equal), (Term::Param(2), Term::Param(3), false));
        }
        Condition::Lit(_) => panic!("the third precondition is `from != to`"),
    }
    assert_eq!(action.eff.len(), 3);
    assert!(!action.eff[0].positive);
    assert_eq!(
        action.eff[0].atom.args,
        vec![Term::Param(1), Term::Param(2)]
    );
    let body = action.body.as_ref().expect("a do block");
    assert_eq!(body.text, " move_part(r, p, to); ");
    assert_eq!(&db.text(body.span.file)[body.span.range()], body.text);

    let problem = &program.problem;
    assert_eq!(problem.objects.len(), 5);
    let s2 = problem.object_named("s2").expect("s2");
    assert_eq!(problem.object(s2).ty, slot);
    let bin = problem.object(problem.object_named("bin").expect("bin"));
    assert_eq!(
        bin.attrs.get("at").map(|(v, _)| v),
        Some(&Value::List(vec![1.0, -2.5]))
    );
    assert_eq!(problem.init.len(), 3);
    assert_eq!(
        program.fmt_atom(problem.init[0].pred, &problem.init[0].args),
        "at(x, bin)"
    );
    assert_eq!(problem.goal.len(), 2);
    assert!(!problem.goal[1].positive);
    assert_eq!(program.objects_of(place).len(), 3);
}

#[test]
fn json_has_lines_columns_and_codes() {
    let (db, compiled) =
        compile("use test::cell;\n// äöü\nproblem p: cell { objects { ä: robt; } }\n");
    assert!(compiled.program.is_none());
    let json = lang::render_json(&db, &compiled.diagnostics);
    let first = &json[0];
    assert_eq!(first["code"], "E0201");
    assert_eq!(first["severity"], "error");
    assert_eq!(first["file"], "t.asm");
    assert_eq!(first["line"], 3);
    // Columns count characters: `ä` is one column though two bytes.
    assert_eq!(first["column"], 32);
    assert_eq!(first["end_column"], 36);
    assert_eq!(first["hint"], "did you mean `robot`?");
}

#[test]
fn colour_can_be_switched_on() {
    let (db, compiled) = compile("problem p: nowhere { }");
    let plain = lang::render_text(&db, &compiled.diagnostics, false);
    let coloured = lang::render_text(&db, &compiled.diagnostics, true);
    assert!(!plain.contains('\u{1b}'));
    assert!(coloured.contains('\u{1b}'));
    assert!(plain.contains("E0214"));
}

#[test]
fn five_mistakes_five_diagnostics() {
    let text = "domain d {
    type t
    pred p(t);
    pred q(t u);
    action A(x: t) { pre p(x) p(x); eff q(x); }
}
problem x: d { objects { a: t; b t; } init { p(a) } goal { p(a); } }
";
    let (_, compiled) = compile(text);
    let errors = compiled
        .diagnostics
        .iter()
        .filter(|d| d.severity == Severity::Error)
        .count();
    assert_eq!(errors, 5, "{:#?}", compiled.diagnostics);
}

#[test]
fn preludes_are_added_once_per_db() {
    let mut db = SourceDb::new();
    let file = db.add("t.asm", PROBLEM);
    let first = lang::compile(&mut db, file, &preludes());
    let second = lang::compile(&mut db, file, &preludes());
    assert!(first.program.is_some() && second.program.is_some());
    assert_eq!(db.files().count(), 2);
    assert_eq!(db.name(lang::FileId(1)), "<test::cell>");
}

#[test]
fn very_deep_nesting_is_an_error_not_a_crash() {
    for open in ["(", "[", "{"] {
        let text = format!("domain d {}", open.repeat(200_000));
        let (_, compiled) = compile(&text);
        assert!(compiled.diagnostics.iter().any(|d| d.code == "E0104"));
    }
    let balanced = format!(
        "problem p: cell {{ objects {{ a: robot {{ at: {}{} }}; }} }}",
        "[".repeat(5_000),
        "]".repeat(5_000)
    );
    let (_, compiled) = compile(&balanced);
    assert!(compiled.program.is_none());
}

/// Thousands of wrong closers inside open braces (a hostile-suite mutant: 446 KB of `)` took
/// over 20 s and 330 MB): 200 reported one by one, the rest counted in one summary.
#[test]
fn a_flood_of_wrong_closers_is_summarised() {
    let text = format!(
        "problem p: cell {{ init {{ at(a, b){} ; }} }}",
        ")".repeat(5_000)
    );
    let (_, compiled) = compile(&text);
    let brackets: Vec<_> = compiled
        .diagnostics
        .iter()
        .filter(|d| d.code == "E0106")
        .collect();
    assert_eq!(brackets.len(), 201, "200 and a summary");
    let last = brackets.last().map(|d| d.message.as_str()).unwrap_or("");
    assert!(
        last.starts_with("4800 more unexpected or mismatched closing brackets"),
        "{last}"
    );
}

/// What every compile must satisfy, whatever the input.
fn assert_sound(text: &str) {
    let (db, compiled) = compile(text);
    let has_errors = lang::has_errors(&compiled.diagnostics);
    assert_eq!(
        compiled.program.is_none(),
        has_errors,
        "program iff no errors"
    );
    for diag in &compiled.diagnostics {
        let len = db.text(diag.primary.span.file).len() as u32;
        assert!(diag.primary.span.start <= diag.primary.span.end && diag.primary.span.end <= len);
        assert!(diag.code.len() == 5 && !diag.message.is_empty());
    }
    let rendered = lang::render_text(&db, &compiled.diagnostics, false);
    assert_eq!(rendered.is_empty(), compiled.diagnostics.is_empty());
    let _ = lang::render_json(&db, &compiled.diagnostics);
}

const EXAMPLES: &[&str] = &[
    include_str!("../../examples/kitting.asm"),
    include_str!("../../examples/frame.asm"),
    PROBLEM,
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        assert_sound(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn random_tokens(words in proptest::collection::vec(prop_oneof![
        Just("domain"), Just("problem"), Just("use"), Just("type"), Just("pred"), Just("action"),
        Just("uses"), Just("pre"), Just("eff"), Just("do"), Just("objects"), Just("init"), Just("goal"),
        Just("{"), Just("}"), Just("("), Just(")"), Just("["), Just("]"), Just(";"), Just(","),
        Just(":"), Just("::"), Just("!"), Just("!="), Just("=="), Just("x"), Just("cell"), Just("1.5"),
        Just("/*"), Just("*/"), Just("//"), Just("\n"), Just("\""),
    ], 0..120)) {
        assert_sound(&words.join(" "));
    }

    #[test]
    fn truncated_examples(which in 0..EXAMPLES.len(), cut in 0.0..1.0f64) {
        let text = EXAMPLES[which];
        let mut at = (text.len() as f64 * cut) as usize;
        while !text.is_char_boundary(at) { at -= 1; }
        assert_sound(&text[..at]);
    }

    #[test]
    fn examples_with_inserted_brackets(which in 0..EXAMPLES.len(), inserts in proptest::collection::vec((0.0..1.0f64, prop_oneof![
        Just("{"), Just("}"), Just("("), Just(")"), Just("["), Just("]"), Just(";"), Just("!"), Just("do {"),
    ]), 1..6)) {
        let mut text = EXAMPLES[which].to_string();
        for (pos, ins) in inserts {
            let mut at = (text.len() as f64 * pos) as usize;
            while !text.is_char_boundary(at) { at -= 1; }
            text.insert_str(at, ins);
        }
        assert_sound(&text);
    }

    #[test]
    fn examples_with_bytes_replaced(which in 0..EXAMPLES.len(), edits in proptest::collection::vec((0.0..1.0f64, any::<u8>()), 1..8)) {
        let mut bytes = EXAMPLES[which].as_bytes().to_vec();
        for (pos, byte) in edits {
            let at = ((bytes.len() as f64 * pos) as usize).min(bytes.len().saturating_sub(1));
            if let Some(b) = bytes.get_mut(at) { *b = byte; }
        }
        assert_sound(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn deep_nesting(depth in 1usize..3000, open in prop_oneof![Just('('), Just('['), Just('{')], close in any::<bool>()) {
        let closer = match open { '(' => ')', '[' => ']', _ => '}' };
        let mut text = format!("domain d {{ pred p{}", open.to_string().repeat(depth));
        if close { text.push_str(&closer.to_string().repeat(depth)); }
        assert_sound(&text);
    }
}

#[test]
fn many_distinct_unknown_names_check_quickly() {
    let objects: Vec<String> = (0..800).map(|i| format!("x{i}: part;")).collect();
    let goals: Vec<String> = (0..800).map(|i| format!("at(y{i}, bin);")).collect();
    let text = format!(
        "use test::cell;\nproblem p: cell {{ objects {{ bin: place; {} }} goal {{ {} }} }}",
        objects.join(" "),
        goals.join(" ")
    );
    let started = std::time::Instant::now();
    let (_, compiled) = compile(&text);
    let unknown = compiled
        .diagnostics
        .iter()
        .filter(|d| d.code == "E0207")
        .count();
    assert_eq!(unknown, 800);
    // Generous: the suggestion budget keeps this well under a second even unoptimised.
    assert!(
        started.elapsed().as_secs() < 20,
        "took {:?}",
        started.elapsed()
    );
}

#[test]
fn json_positions_match_source_db() {
    let text = "use test::cell;\n\n// ßü\nproblem p: cell {\n  objects { ä: robt; b: prt; }\n  goal { at(ä, nowhere); }\n}\n";
    let (db, compiled) = compile(text);
    let json = lang::render_json(&db, &compiled.diagnostics);
    assert_eq!(
        json.as_array().map(Vec::len),
        Some(compiled.diagnostics.len())
    );
    for (d, j) in compiled
        .diagnostics
        .iter()
        .zip(json.as_array().into_iter().flatten())
    {
        let (line, column) = db.line_col(d.primary.span.file, d.primary.span.start);
        let (end_line, end_column) = db.line_col(d.primary.span.file, d.primary.span.end);
        assert_eq!(
            (j["line"].as_u64(), j["column"].as_u64()),
            (Some(line as u64), Some(column as u64))
        );
        assert_eq!(
            (j["end_line"].as_u64(), j["end_column"].as_u64()),
            (Some(end_line as u64), Some(end_column as u64))
        );
    }
}
