//! The REPL: a pure `Session` (tested by transcript) and a thin rustyline terminal layer.

mod literal;
mod session;
mod show;
mod state;
mod terminal;
mod work;

#[cfg(test)]
mod tests;

pub use session::Session;

/// `asmplan repl [FILE]`.
pub fn run(args: &crate::cli::ReplArgs, color: bool) -> u8 {
    let mut session = Session::new(color);
    let greeting = args
        .file
        .as_ref()
        .map(|f| session.eval_line(&format!(":load {}", f.display())).text);
    terminal::run(session, greeting)
}
