//! CLI tests: examples.
