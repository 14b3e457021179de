//! The `.asm` preludes shipped inside the binary, as `(use path, source text)` pairs.
//! The root hands them to `lang` as more input text; `lang` never depends on this crate.

/// The text of `std::welding`.
pub const WELDING: &str = include_str!("prelude/welding.asm");

/// Every prelude, by the path a `use` names.
pub fn prelude_sources() -> &'static [(&'static str, &'static str)] {
    &[("std::welding", WELDING)]
}
