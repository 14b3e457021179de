//! CLI tests: check.
