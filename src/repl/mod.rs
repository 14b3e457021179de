//! The REPL: a pure `Session` (tested by transcript) and a thin rustyline terminal layer.

mod literal;
mod planned;
mod session;
mod show;
mod terminal;
mod work;

#[cfg(test)]
mod tests;

pub use session::Session;

/// `asmplan repl [FILE]`.
pub fn run(args: &crate::cli::ReplArgs, color: bool) -> u8 {
    let mut session = Session::new(color);
    let greeting = match &args.file {
        Some(f) => match session.load_first(f.clone()) {
            Ok(reply) => Some(reply.text),
            // A file that does not load ends the command, with its code, before any prompt.
            Err((reply, code)) => {
                crate::out::eprintln(&reply.text);
                return code;
            }
        },
        None => None,
    };
    terminal::run(session, greeting)
}
