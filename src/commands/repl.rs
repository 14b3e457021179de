//! `asmplan repl`: hands over to the REPL module.

pub fn run(args: &crate::cli::ReplArgs, color: bool) -> u8 {
    crate::repl::run(args, color)
}
