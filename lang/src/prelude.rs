//! What a prelude brings besides its text: the attribute shapes its types expect.
//! `lang` knows no prelude by name; the root hands them in (from `stdlib`).

/// The shape an attribute value must have.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AttrShape {
    /// A single number, e.g. `reach: 900`.
    Number,
    /// A list of exactly this many numbers, e.g. `at: [100, 100]` is `List(2)`.
    List(usize),
}

/// Objects of type `ty` (or a subtype) may carry attribute `name` of this shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AttrRule {
    pub ty: &'static str,
    pub name: &'static str,
    pub shape: AttrShape,
    /// What it means, for hints ("where the arm stands on the floor plan").
    pub doc: &'static str,
}

/// A module a `use` path can name: `use std::welding;` brings in `text`.
#[derive(Clone, Copy, Debug)]
pub struct Prelude {
    pub path: &'static str,
    pub text: &'static str,
    pub attrs: &'static [AttrRule],
}
