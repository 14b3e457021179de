//! The `asmplan` binary: the command line over lang, planner, stdlib and sim.
fn main() {}
