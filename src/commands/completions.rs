//! `asmplan completions SHELL` and `asmplan man`: the clap command turned into a completion
//! script (clap_complete) or a roff manual page (clap_mangen), printed on standard output.

use crate::app::exit;
use crate::cli::{Cli, CompletionsArgs};
use crate::out;
use clap::CommandFactory;

pub fn completions(args: &CompletionsArgs) -> u8 {
    let mut cmd = Cli::command();
    let mut buf = Vec::new();
    clap_complete::generate(args.shell, &mut cmd, "asmplan", &mut buf);
    out::print(&String::from_utf8_lossy(&buf));
    exit::OK
}

pub fn man() -> u8 {
    let cmd = Cli::command();
    let mut buf = Vec::new();
    if let Err(e) = clap_mangen::Man::new(cmd).render(&mut buf) {
        out::eprintln(&format!("error: cannot render the manual page: {e}"));
        return exit::INTERNAL;
    }
    // The subcommands' pages follow, so that one page documents every flag.
    for sub in Cli::command().get_subcommands() {
        let name = format!("asmplan-{}", sub.get_name());
        // A few bytes per subcommand, once per process: clap wants a static name.
        let sub = sub.clone().name(&*name.leak());
        let _ = clap_mangen::Man::new(sub).render(&mut buf);
    }
    out::print(&String::from_utf8_lossy(&buf));
    exit::OK
}
