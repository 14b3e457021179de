//! CLI tests: run.
