//! The REPL under a real pseudo-terminal: the line editor, a short session, Ctrl-D to leave.

use crate::support::root;
use std::process::Command;

#[test]
fn a_short_session_in_a_pseudo_terminal() {
    let history = std::env::temp_dir().join(format!("asmplan-repl-pty-{}", std::process::id()));
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_asmplan"));
    cmd.args(["repl", "examples/corner.asm"])
        .current_dir(root())
        .env("NO_COLOR", "1")
        .env("XDG_STATE_HOME", &history)
        .env("TERM", "dumb");
    let mut p =
        rexpect::session::spawn_command(cmd, Some(20_000)).expect("spawn the repl in a pty");
    p.exp_string("loaded").expect("the file loads");
    p.exp_string("asm> ").expect("a prompt");
    p.send_line(":plan").expect("type");
    p.exp_string("3 steps").expect("a plan for the corner");
    p.exp_string("asm> ").expect("a prompt again");
    p.send_line(":show state").expect("type");
    p.exp_string("facts true").expect("the state");
    p.exp_string("asm> ").expect("a prompt again");
    // A multi-line input: the editor keeps reading while a brace is open.
    p.send_line("domain d { type t; pred p(t);").expect("type");
    p.send_line("action A(x: t) { eff p(x); } } problem q: d { objects { a: t; } goal { p(a); } }")
        .expect("type");
    p.exp_string("problem `q` of domain `d` is now loaded")
        .expect("two lines read as one input");
    p.exp_string("asm> ").expect("a prompt again");
    p.send_control('d').expect("Ctrl-D");
    p.exp_eof().expect("the repl leaves on Ctrl-D");
    let saved = std::fs::read_to_string(history.join("asmplan/history")).expect("history is saved");
    assert!(saved.contains(":plan"), "{saved}");
}
