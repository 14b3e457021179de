//! The `.asm` preludes shipped inside the binary, with the attribute shapes their types expect.
//! The root hands them to `lang` as more input text; `lang` never depends on this crate.
//! Also the documented range of every welding attribute, checked where the value is written.

use crate::codes;
use crate::model_scene::kind_of;
use crate::scene::Kind;
use lang::model::{Program, Value};
use lang::{AttrRule, AttrShape, Diagnostic, Prelude};

/// The text of `std::welding`.
pub const WELDING: &str = include_str!("prelude/welding.asm");

/// The geometry table of `std::welding` (millimetres and degrees), from
/// `prelude/welding_attrs.rs.in`, which the tests of lang and planner include too.
pub const WELDING_ATTRS: &[AttrRule] = include!("prelude/welding_attrs.rs.in");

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

/// One welding attribute value outside its documented range.
struct OutOfRange<'p> {
    object: &'p str,
    name: &'p str,
    bad: f64,
    range: (f64, f64, &'static str),
    span: lang::Span,
}

fn out_of_range(program: &Program) -> Vec<OutOfRange<'_>> {
    let mut out = Vec::new();
    for o in &program.problem.objects {
        let kind = kind_of(&program.domain, o.ty);
        for (name, (value, span)) in &o.attrs {
            let Some(range) = attr_range(kind, name) else {
                continue;
            };
            let xs = match value {
                Value::Number(x) => std::slice::from_ref(x),
                Value::List(xs) => xs.as_slice(),
            };
            if let Some(&bad) = xs.iter().find(|x| !(range.0..=range.1).contains(*x)) {
                out.push(OutOfRange {
                    object: &o.name,
                    name,
                    bad,
                    range,
                    span: *span,
                });
            }
        }
    }
    out
}

/// Every welding attribute outside its range, as an error at the value: what a command that
/// simulates (`run`) refuses before planning, since the physics engine cannot take it.
pub fn check_attr_ranges(program: &Program) -> Vec<Diagnostic> {
    out_of_range(program)
        .into_iter()
        .map(|r| {
            let (lo, hi, unit) = r.range;
            Diagnostic::new(
                codes::E0507,
                format!(
                    "`{}.{}` is {}, outside {lo}..{hi} {unit}",
                    r.object, r.name, r.bad
                ),
                r.span,
            )
            .with_label(format!("expected {lo}..{hi} {unit}"))
            .with_hint(format!(
                "the welding cell takes `{}` in {lo}..{hi} {unit} (docs/sim.md)",
                r.name
            ))
        })
        .collect()
}

/// The same values as warnings for `check` and `plan`, one per attribute name at its first
/// offender with a count of the rest: a planning benchmark may use a 100 m reach (the planner
/// never reads the numbers), and a cell of 10,000 such objects should not print 10,000 lines.
pub fn attr_range_warnings(program: &Program) -> Vec<Diagnostic> {
    let all = out_of_range(program);
    let mut out = Vec::new();
    let mut seen: Vec<&str> = Vec::new();
    for r in &all {
        if seen.contains(&r.name) {
            continue;
        }
        seen.push(r.name);
        let (lo, hi, unit) = r.range;
        let more = all.iter().filter(|o| o.name == r.name).count() - 1;
        let rest = match more {
            0 => String::new(),
            1 => format!(" (and 1 more `{}` value)", r.name),
            n => format!(" (and {n} more `{}` values)", r.name),
        };
        out.push(
            Diagnostic::new(
                codes::W0507,
                format!(
                    "`{}.{}` is {}, outside {lo}..{hi} {unit}, the range the physics sandbox takes{rest}",
                    r.object, r.name, r.bad
                ),
                r.span,
            )
            .with_label(format!("`asmplan run` needs {lo}..{hi} {unit}"))
            .with_hint("planning is unaffected; `asmplan run` refuses this cell (docs/sim.md)"),
        );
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
