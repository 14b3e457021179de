//! Fuzz target: any bytes as the Rhai text of a `do` block (set straight into the checked
//! model, so even unbalanced braces reach Rhai) must be checked by `stdlib::check_do_blocks`
//! without a panic, and its diagnostics must render; the same bytes inside a `.asm` file
//! must compile and check with the `do` block errors reported together with the others.
#![no_main]

use libfuzzer_sys::fuzz_target;

const TEMPLATE: &str = "use std::welding;
problem p: welding {
    objects { arm: robot; tray: container; f1: fastener; t: tube; }
    init { in(t, tray); empty(f1); reach(arm, tray); reach(arm, f1); }
    goal { clamped(t, f1); }
}
domain extra { type thing; pred on(thing); action Poke(x: thing) { eff on(x); do { BODY } } }
";

fuzz_target!(|data: &[u8]| {
    let body = String::from_utf8_lossy(data).into_owned();
    // 1. Straight into the model.
    let mut db = lang::SourceDb::new();
    let file = db.add("t.asm", TEMPLATE.replace("do { BODY }", "do { }"));
    let compiled = lang::compile(&mut db, file, stdlib::prelude_sources());
    let Some(mut program) = compiled.program.or(compiled.partial) else {
        return;
    };
    for action in &mut program.domain.actions {
        if let Some(block) = &mut action.body {
            block.text = body.clone();
        }
    }
    let diags = stdlib::check_do_blocks(&program);
    let _ = lang::render_text(&db, &diags, false);
    let _ = lang::render_json(&db, &diags);
    // 2. Through the front end, as a user would write it.
    let mut db = lang::SourceDb::new();
    let file = db.add("t.asm", TEMPLATE.replace("BODY", &body));
    let compiled = lang::compile(&mut db, file, stdlib::prelude_sources());
    if let Some(p) = compiled.program.as_ref().or(compiled.partial.as_ref()) {
        let diags = stdlib::check_do_blocks(p);
        let _ = lang::render_text(&db, &diags, false);
    }
});
