//! `asmplan export` (being built; see its issue).

pub fn run(_args: &crate::cli::ExportArgs, _color: bool) -> u8 {
    eprintln!("error: `asmplan export` is not available in this build yet");
    crate::exit::USAGE
}
