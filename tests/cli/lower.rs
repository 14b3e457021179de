//! CLI tests: lower.
