//! `asmplan plan` (being built; see its issue).

pub fn run(_args: &crate::cli::PlanArgs, _color: bool) -> u8 {
    eprintln!("error: `asmplan plan` is not available in this build yet");
    crate::exit::USAGE
}
