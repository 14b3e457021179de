//! Fuzz target: any bytes as a PDDL domain and problem (split at the first `\x00`, or the
//! bytes as the problem of the gripper domain when there is none) must read without a panic,
//! a program iff no errors, and render as text and JSON.
#![no_main]

use libfuzzer_sys::fuzz_target;

const GRIPPER: &str = include_str!("../../../tests/pddl/gripper/domain.pddl");

fuzz_target!(|data: &[u8]| {
    let (domain, problem) = match data.iter().position(|&b| b == 0) {
        Some(at) => (
            String::from_utf8_lossy(&data[..at]).into_owned(),
            String::from_utf8_lossy(&data[at + 1..]).into_owned(),
        ),
        None => (GRIPPER.to_string(), String::from_utf8_lossy(data).into_owned()),
    };
    let mut db = lang::SourceDb::new();
    let d = db.add("domain.pddl", domain);
    let p = db.add("problem.pddl", problem);
    let (program, diagnostics) = lang::pddl::read(&db, d, p);
    assert_eq!(program.is_none(), lang::has_errors(&diagnostics));
    let _ = lang::render_text(&db, &diagnostics, false);
    let _ = lang::render_json(&db, &diagnostics);
    if let Some(program) = program {
        // What was read writes back out.
        let _ = lang::pddl::write(&program);
    }
});
