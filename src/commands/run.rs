//! `asmplan run` (being built; see its issue).

pub fn run(_args: &crate::cli::RunArgs, _color: bool) -> u8 {
    eprintln!("error: `asmplan run` is not available in this build yet");
    crate::exit::USAGE
}
