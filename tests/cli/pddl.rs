//! CLI tests: pddl.
