//! The `.asm` preludes shipped inside the binary, with the attribute shapes their types expect.
//! The root hands them to `lang` as more input text; `lang` never depends on this crate.

use lang::{AttrRule, AttrShape, Prelude};

/// The text of `std::welding`.
pub const WELDING: &str = include_str!("prelude/welding.asm");

/// The geometry table of `std::welding` (millimetres and degrees).
pub const WELDING_ATTRS: &[AttrRule] = &[
    AttrRule {
        ty: "robot",
        name: "base",
        shape: AttrShape::List(2),
        doc: "where the arm stands on the floor plan, [x, y] mm",
    },
    AttrRule {
        ty: "robot",
        name: "reach",
        shape: AttrShape::Number,
        doc: "how far the arm reaches from its base, mm",
    },
    AttrRule {
        ty: "container",
        name: "at",
        shape: AttrShape::List(2),
        doc: "centre of the container on the table, [x, y] mm",
    },
    AttrRule {
        ty: "fastener",
        name: "at",
        shape: AttrShape::List(2),
        doc: "centre of the clamp, [x, y] mm",
    },
    AttrRule {
        ty: "fastener",
        name: "angle",
        shape: AttrShape::Number,
        doc: "direction of the tube it holds, degrees from the x axis",
    },
    AttrRule {
        ty: "tube",
        name: "length",
        shape: AttrShape::Number,
        doc: "the tube's length, mm",
    },
    AttrRule {
        ty: "tube",
        name: "diameter",
        shape: AttrShape::Number,
        doc: "the tube's outer diameter, mm",
    },
];

/// Every prelude, by the path a `use` names.
pub fn prelude_sources() -> &'static [Prelude] {
    &[Prelude {
        path: "std::welding",
        text: WELDING,
        attrs: WELDING_ATTRS,
    }]
}
