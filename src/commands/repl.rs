//! `asmplan repl` (being built; see its issue).

pub fn run(_args: &crate::cli::ReplArgs, _color: bool) -> u8 {
    eprintln!("error: `asmplan repl` is not available in this build yet");
    crate::exit::USAGE
}
