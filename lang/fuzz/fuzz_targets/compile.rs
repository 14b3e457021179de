//! Fuzz target: any bytes, read as (lossy) UTF-8, must compile without a panic, and a file
//! with no program must carry an error diagnostic. Uses a tiny prelude so `use` is exercised.
#![no_main]

use libfuzzer_sys::fuzz_target;

const CELL: &str = "domain cell { type robot, place; type slot: place; pred free(slot);
    action Take(r: robot, s: slot) { uses r; pre free(s); eff !free(s); do { take(r, s); } } }";

const ATTRS: &[lang::AttrRule] = &[lang::AttrRule {
    ty: "place",
    name: "at",
    shape: lang::AttrShape::List(2),
    doc: "[x, y] mm",
}];

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let mut db = lang::SourceDb::new();
    let file = db.add("fuzz.asm", text.into_owned());
    let preludes = [lang::Prelude { path: "test::cell", text: CELL, attrs: ATTRS }];
    let compiled = lang::compile(&mut db, file, &preludes);
    assert_eq!(compiled.program.is_none(), lang::has_errors(&compiled.diagnostics));
    let _ = lang::render_text(&db, &compiled.diagnostics, false);
    let _ = lang::render_json(&db, &compiled.diagnostics);
});
