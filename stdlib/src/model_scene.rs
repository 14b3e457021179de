//! The scene of a checked program: each object with its type, welding-cell role (`Kind`) and
//! numeric attributes, the initial atoms and the positive goals, by name and handle.
//! The one place where `lang`'s model becomes the `SceneSpec` that robots see.

use crate::scene::{Handle, Kind, SceneFact, SceneObject, SceneSpec};
use lang::model::{self, Value};

/// The scene of a checked program: objects (handle = object index), init atoms, positive goals.
pub fn scene_of(program: &model::Program) -> SceneSpec {
    let d = &program.domain;
    let objects = program
        .problem
        .objects
        .iter()
        .map(|o| SceneObject {
            name: o.name.clone(),
            type_name: d
                .types
                .get(o.ty.idx())
                .map_or_else(String::new, |t| t.name.clone()),
            kind: kind_of(d, o.ty),
            attrs: attrs_of(o),
        })
        .collect();
    let fact = |pred: model::PredId, args: &[model::ObjectId]| SceneFact {
        pred: d
            .preds
            .get(pred.idx())
            .map_or_else(String::new, |p| p.name.clone()),
        args: args.iter().map(|a| Handle(a.0)).collect(),
    };
    SceneSpec {
        objects,
        init: program
            .problem
            .init
            .iter()
            .map(|a| fact(a.pred, &a.args))
            .collect(),
        goals: program
            .problem
            .goal
            .iter()
            .filter(|l| l.positive)
            .map(|l| fact(l.atom.pred, &l.atom.args))
            .collect(),
    }
}

/// An object's attributes, sorted by name (scripts declare them in a Rhai map, which sorts).
fn attrs_of(o: &model::Object) -> Vec<(String, Vec<f64>)> {
    let mut attrs: Vec<(String, Vec<f64>)> = o
        .attrs
        .iter()
        .map(|(k, (v, _))| {
            let v = match v {
                Value::Number(x) => vec![*x],
                Value::List(xs) => xs.clone(),
            };
            (k.clone(), v)
        })
        .collect();
    attrs.sort_by(|a, b| a.0.cmp(&b.0));
    attrs
}

/// The welding-cell role of a type: the nearest of itself and its ancestors named
/// `robot`, `container`, `fastener` or `tube`.
pub fn kind_of(d: &model::Domain, ty: model::TypeId) -> Kind {
    let mut frontier = vec![ty];
    let mut seen = vec![false; d.types.len()];
    while !frontier.is_empty() {
        let mut next = Vec::new();
        for t in frontier {
            let Some(typ) = d.types.get(t.idx()) else {
                continue;
            };
            if std::mem::replace(&mut seen[t.idx()], true) {
                continue;
            }
            let k = match typ.name.as_str() {
                "robot" => Some(Kind::Robot),
                "container" => Some(Kind::Container),
                "fastener" => Some(Kind::Fastener),
                "tube" => Some(Kind::Tube),
                _ => None,
            };
            if let Some(k) = k {
                return k;
            }
            next.extend(typ.parents.iter().copied());
        }
        frontier = next;
    }
    Kind::Other
}
