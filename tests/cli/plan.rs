//! CLI tests: plan.
