//! `asmplan exec` (being built; see its issue).

pub fn run(_args: &crate::cli::ExecArgs, _color: bool) -> u8 {
    eprintln!("error: `asmplan exec` is not available in this build yet");
    crate::exit::USAGE
}
