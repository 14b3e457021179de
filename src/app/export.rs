//! Use case `export`: a checked `.asm` problem as PDDL domain and problem texts (via
//! `lang::pddl::write`), and what has no PDDL form. Writing the files is the caller's.

use super::failure::Failure;
use super::input::{Input, load};
use super::json;
use serde_json::{Value, json};

/// The two PDDL texts of a problem.
#[derive(Debug, Clone)]
pub struct Exported {
    pub domain: String,
    pub problem: String,
    /// `do` blocks or object attributes were left out (PDDL has no form for them).
    pub dropped: bool,
}

/// Load `input` and write it as PDDL.
pub fn export(input: &Input) -> Result<Exported, Failure> {
    let loaded = load(input)?;
    let program = &loaded.program;
    let (domain, problem) = lang::pddl::write(program);
    let dropped_do = program.domain.actions.iter().any(|a| a.body.is_some());
    let dropped_attrs = program.problem.objects.iter().any(|o| !o.attrs.is_empty());
    Ok(Exported {
        domain,
        problem,
        dropped: dropped_do || dropped_attrs,
    })
}

/// The note shown when something was left out.
pub const DROPPED_NOTE: &str =
    "note: `do` blocks and object attributes have no PDDL form and are not written";

impl Exported {
    /// `export --json`: the files written.
    pub fn to_json(&self, wrote: &[String]) -> Value {
        json::envelope(
            "export",
            0,
            json!({"wrote": wrote, "dropped_do_blocks_or_attributes": self.dropped}),
        )
    }
}
