//! `do` blocks checked at check time: each problem is a diagnostic at its place in the file.

use crate::support::compile_any;
use lang::Diagnostic;

/// A one-action domain whose `do` block is `body`; returns the diagnostics and the source.
fn check_body(body: &str) -> (String, Vec<Diagnostic>) {
    let src = format!(
        "domain d {{\n    type robot, tube;\n    type fastener;\n    pred done(tube);\n    action A(r: robot, f: fastener, t: tube) {{\n        eff done(t);\n        do {{{body}}}\n    }}\n}}\nproblem p: d {{\n    objects {{ arm: robot; f1: fastener; t1: tube; }}\n    goal {{ done(t1); }}\n}}\n"
    );
    let (_, program, diags) = compile_any(&src);
    assert!(
        diags.iter().all(|d| !d.is_error()),
        "the .asm part is fine: {diags:?}"
    );
    let program = program.expect("compiles");
    (src.clone(), stdlib::check_do_blocks(&program))
}

fn spanned(src: &str, d: &Diagnostic) -> String {
    src[d.primary.span.range()].to_string()
}

fn line_of(src: &str, d: &Diagnostic) -> usize {
    src[..d.primary.span.start as usize].matches('\n').count() + 1
}

#[test]
fn good_blocks_and_the_prelude_have_no_diagnostics() {
    let (_, d) = check_body(
        "\n            open(r, f);\n            pick_and_place(r, f, f, t);\n            log(`${name(t)} is ${attr(t, \"length\")} mm`);\n            offset_x(t, attr(t, \"length\") / 2);\n        ",
    );
    assert!(d.is_empty(), "{d:?}");
    let (_, program, diags) =
        compile_any("use std::welding;\nproblem p: welding { objects { arm: robot; } goal { } }\n");
    assert!(!lang::has_errors(&diags), "{diags:?}");
    assert!(stdlib::check_do_blocks(&program.expect("compiles")).is_empty());
}

#[test]
fn an_unknown_function_is_reported_with_did_you_mean() {
    let (src, d) = check_body("\n            open(r, f);\n            wled(r, t, t);\n        ");
    assert_eq!(d.len(), 1, "{d:?}");
    assert_eq!(d[0].code, "E0502");
    assert_eq!(spanned(&src, &d[0]), "wled");
    assert_eq!(line_of(&src, &d[0]), 9);
    assert!(
        d[0].hint
            .as_deref()
            .unwrap_or("")
            .contains("did you mean `weld`"),
        "{:?}",
        d[0].hint
    );
    let (_, d) = check_body(" teleport(r); ");
    assert_eq!(d[0].code, "E0502");
    assert!(
        d[0].hint
            .as_deref()
            .unwrap_or("")
            .contains("docs/robot-api.md")
    );
}

#[test]
fn a_wrong_number_of_arguments_is_reported() {
    let (src, d) = check_body(" weld(r, t); ");
    assert_eq!(d.len(), 1, "{d:?}");
    assert_eq!(d[0].code, "E0503");
    assert_eq!(spanned(&src, &d[0]), "weld");
    assert!(
        d[0].message
            .contains("takes 3 arguments, this call gives 2"),
        "{}",
        d[0].message
    );
    // Method-call style counts the receiver.
    let (_, d) = check_body(" t.offset_x(1.0, 2.0); ");
    assert_eq!(d[0].code, "E0503");
}

#[test]
fn a_syntax_error_is_reported_at_its_line() {
    let (src, d) = check_body("\n            open(r, f);\n            close(r f);\n        ");
    assert_eq!(d.len(), 1, "{d:?}");
    assert_eq!(d[0].code, "E0501");
    assert_eq!(line_of(&src, &d[0]), 9, "{}", d[0].message);
    let (src, d) = check_body(" open(r, f ");
    assert_eq!(d[0].code, "E0501");
    assert_eq!(line_of(&src, &d[0]), 7);
}

#[test]
fn only_parameters_are_variables() {
    let (src, d) = check_body(" weld(r, t, tt); ");
    assert_eq!(d.len(), 1, "{d:?}");
    assert_eq!(d[0].code, "E0504");
    assert_eq!(spanned(&src, &d[0]), "tt");
    let (_, d) = check_body(" weld(r, t, q); ");
    assert_eq!(
        d[0].hint.as_deref(),
        Some(
            "a `do` block sees only its action's parameters; name other objects with object(\"name\")"
        )
    );
    let (_, d) = check_body(" wled(r, t, q); weld(r); ");
    let codes: Vec<&str> = d.iter().map(|d| d.code).collect();
    assert_eq!(
        codes,
        vec!["E0504", "E0502", "E0503"],
        "calls are checked past an unknown variable"
    );
    let (_, d) = check_body(" let x = 2.0; offset_x(t, x); ");
    assert!(d.is_empty(), "locals are fine: {d:?}");
}

#[test]
fn program_functions_imports_and_literals_of_the_wrong_type_are_refused() {
    let (_, d) = check_body(" begin_step(1); ");
    assert_eq!(d[0].code, "E0505");
    let (_, d) = check_body(" import \"x\" as y; ");
    assert_eq!(d[0].code, "E0505");
    let (_, d) = check_body(" eval(\"1\"); ");
    assert_eq!(d[0].code, "E0505");
    let (src, d) = check_body(" weld(r, t, \"t1\"); ");
    assert_eq!(d[0].code, "E0506");
    assert_eq!(spanned(&src, &d[0]), "\"");
    let (_, d) = check_body(" offset_y(t, \"far\"); ");
    assert_eq!(d[0].code, "E0506");
}

#[test]
fn every_problem_in_a_block_is_reported() {
    let (_, d) = check_body(
        "\n            wled(r, t, t);\n            open(r);\n            fly(r);\n        ",
    );
    let codes: Vec<&str> = d.iter().map(|d| d.code).collect();
    assert_eq!(codes, vec!["E0502", "E0503", "E0502"]);
}

#[test]
fn literal_object_and_attribute_names_are_checked_against_the_problem() {
    let (src, d) = check_body(" let x = object(\"t2\"); weld(r, t, object(\"t1\")); ");
    assert_eq!(d.len(), 1, "{d:?}");
    assert_eq!(d[0].code, "W0501");
    assert!(!d[0].is_error());
    assert_eq!(spanned(&src, &d[0]), "\"t2\"");
    assert_eq!(d[0].hint.as_deref(), Some("did you mean `t1`?"));
    let (_, d) = check_body(" log(attr(t, \"lenght\")); ");
    assert_eq!(d.len(), 1, "{d:?}");
    assert_eq!(d[0].code, "W0502");
}

/// A welding cell with `n` robots whose reach is `reach` (mm).
fn cell_with_reach(n: usize, reach: &str) -> lang::model::Program {
    let robots: String = (0..n)
        .map(|i| {
            format!(
                "r{i}: robot {{ base: [{}, 0], reach: {reach} }};\n",
                i * 700
            )
        })
        .collect();
    let src = format!(
        "use std::welding;\nproblem p: welding {{ objects {{ {robots} t: tube {{ length: 300, diameter: 25 }}; }} goal {{ }} }}\n"
    );
    let (_, program, diags) = compile_any(&src);
    assert!(!lang::has_errors(&diags), "{diags:?}");
    program.expect("compiles")
}

#[test]
fn numbers_outside_the_sandbox_range_warn_once_per_attribute_at_check_time() {
    // A planning benchmark's 100 m reach: check and plan warn (once, with a count), the
    // sandbox's gate (`check_attr_ranges`, used by `run`) refuses every value.
    let program = cell_with_reach(3, "100000");
    let d = stdlib::check_do_blocks(&program);
    assert_eq!(d.len(), 1, "{d:?}");
    assert_eq!(d[0].code, "W0507");
    assert!(!d[0].is_error());
    assert!(
        d[0].message.contains("`r0.reach` is 100000") && d[0].message.contains("2 more"),
        "{}",
        d[0].message
    );
    let errors = stdlib::prelude::check_attr_ranges(&program);
    assert_eq!(errors.len(), 3);
    assert!(errors.iter().all(|e| e.code == "E0507" && e.is_error()));
    // In range: nothing from either.
    let program = cell_with_reach(2, "900");
    assert!(stdlib::check_do_blocks(&program).is_empty());
    assert!(stdlib::prelude::check_attr_ranges(&program).is_empty());
}
