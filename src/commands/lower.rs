//! `asmplan lower` (being built; see its issue).

pub fn run(_args: &crate::cli::LowerArgs, _color: bool) -> u8 {
    eprintln!("error: `asmplan lower` is not available in this build yet");
    crate::exit::USAGE
}
