//! The `.asm` preludes shipped inside the binary, with the attribute shapes their types expect.
//! The root hands them to `lang` as more input text; `lang` never depends on this crate.
//! Also the documented range of every welding attribute, checked where the value is written.

use crate::model_scene::kind_of;
use crate::scene::Kind;
use lang::model::{Program, Value};
use lang::{AttrRule, AttrShape, Diagnostic, Prelude};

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
    AttrRule {
        ty: "robot",
        name: "payload",
        shape: AttrShape::Number,
        doc: "the heaviest load the arm may carry, kg (default 6, a KUKA KR 6 R900's rated payload)",
    },
    AttrRule {
        ty: "tube",
        name: "wall",
        shape: AttrShape::Number,
        doc: "the tube's wall thickness, mm (default 2)",
    },
    AttrRule {
        ty: "tube",
        name: "density",
        shape: AttrShape::Number,
        doc: "the tube material's density, kg/m³ (default 7850, steel)",
    },
];

/// E0507: a welding attribute outside its documented range (docs/diagnostics.md).
pub const E_RANGE: &str = "E0507";

/// The range every number of a welding attribute must lie in: (kind, attribute, min, max, unit).
/// Wide enough for any real cell, narrow enough that no value can upset the physics engine.
pub const WELDING_RANGES: &[(Kind, &str, f64, f64, &str)] = &[
    (Kind::Robot, "base", -20_000.0, 20_000.0, "mm"),
    (Kind::Robot, "reach", 100.0, 5_000.0, "mm"),
    (Kind::Robot, "payload", 0.01, 2_000.0, "kg"),
    (Kind::Container, "at", -20_000.0, 20_000.0, "mm"),
    (Kind::Fastener, "at", -20_000.0, 20_000.0, "mm"),
    (Kind::Fastener, "angle", -360.0, 360.0, "degrees"),
    (Kind::Tube, "length", 1.0, 10_000.0, "mm"),
    (Kind::Tube, "diameter", 1.0, 1_000.0, "mm"),
    (Kind::Tube, "wall", 0.1, 500.0, "mm"),
    (Kind::Tube, "density", 100.0, 25_000.0, "kg/m³"),
];

/// The documented range of attribute `name` on an object of kind `kind`, if it has one.
pub fn attr_range(kind: Kind, name: &str) -> Option<(f64, f64, &'static str)> {
    WELDING_RANGES
        .iter()
        .find(|(k, n, ..)| *k == kind && *n == name)
        .map(|&(_, _, lo, hi, unit)| (lo, hi, unit))
}

/// Every welding attribute outside its range, as a diagnostic at the value.
pub fn check_attr_ranges(program: &Program) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for o in &program.problem.objects {
        let kind = kind_of(&program.domain, o.ty);
        for (name, (value, span)) in &o.attrs {
            let Some((lo, hi, unit)) = attr_range(kind, name) else {
                continue;
            };
            let xs = match value {
                Value::Number(x) => std::slice::from_ref(x),
                Value::List(xs) => xs.as_slice(),
            };
            if let Some(bad) = xs.iter().find(|x| !(lo..=hi).contains(*x)) {
                out.push(
                    Diagnostic::error(
                        E_RANGE,
                        format!("`{}.{name}` is {bad}, outside {lo}..{hi} {unit}", o.name),
                        *span,
                    )
                    .with_label(format!("expected {lo}..{hi} {unit}"))
                    .with_hint(format!(
                        "the welding cell takes `{name}` in {lo}..{hi} {unit} (docs/sim.md)"
                    )),
                );
            }
        }
    }
    out
}

/// Every prelude, by the path a `use` names.
pub fn prelude_sources() -> &'static [Prelude] {
    &[Prelude {
        path: "std::welding",
        text: WELDING,
        attrs: WELDING_ATTRS,
    }]
}
