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
    /// The type's name.
    pub ty: &'static str,
    /// The attribute's name.
    pub name: &'static str,
    /// The shape its value must have.
    pub shape: AttrShape,
    /// What it means, for hints ("where the arm stands on the floor plan").
    pub doc: &'static str,
}

/// A module a `use` path can name: `use std::welding;` brings in `text`.
#[derive(Clone, Copy, Debug)]
pub struct Prelude {
    /// The `use` path, e.g. `std::welding`.
    pub path: &'static str,
    /// The prelude's `.asm` source.
    pub text: &'static str,
    /// The attributes its types take.
    pub attrs: &'static [AttrRule],
}
