//! The scene handed from lowering to a robot: objects with their welding-cell role and
//! numeric attributes, the initial facts and the goals, all by name and handle.
//! It is the only view of the problem that `sim` gets (sim never sees `lang`).

/// Index into `SceneSpec::objects`; a Rhai script holds these as object handles.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Handle(pub u32);

impl Handle {
    pub fn idx(self) -> usize {
        self.0 as usize
    }
}

/// What an object is in the welding cell, from its type's place under `std::welding`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    Robot,
    Container,
    Fastener,
    Tube,
    /// A place that is neither container nor fastener, or a type outside `std::welding`.
    Other,
}

impl Kind {
    /// The name scripts use for the kind (`kind(obj)` returns it).
    pub fn as_str(self) -> &'static str {
        match self {
            Kind::Robot => "robot",
            Kind::Container => "container",
            Kind::Fastener => "fastener",
            Kind::Tube => "tube",
            Kind::Other => "other",
        }
    }

    /// The kind called `name` (the inverse of `as_str`).
    pub fn from_name(name: &str) -> Option<Kind> {
        [
            Kind::Robot,
            Kind::Container,
            Kind::Fastener,
            Kind::Tube,
            Kind::Other,
        ]
        .into_iter()
        .find(|k| k.as_str() == name)
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct SceneObject {
    pub name: String,
    /// The declared type's name (e.g. `fastener`, or a user subtype of it).
    pub type_name: String,
    pub kind: Kind,
    /// Numeric attributes: a number is a one-element vector.
    pub attrs: Vec<(String, Vec<f64>)>,
}

/// A ground atom by predicate name and object handles.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneFact {
    pub pred: String,
    pub args: Vec<Handle>,
}

#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneSpec {
    pub objects: Vec<SceneObject>,
    pub init: Vec<SceneFact>,
    /// Positive goal atoms (negative goals are not physical joints).
    pub goals: Vec<SceneFact>,
}

impl SceneObject {
    pub fn attr(&self, name: &str) -> Option<&[f64]> {
        self.attrs
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_slice())
    }
}

impl SceneSpec {
    pub fn object(&self, h: Handle) -> Option<&SceneObject> {
        self.objects.get(h.idx())
    }

    pub fn handle(&self, name: &str) -> Option<Handle> {
        self.objects
            .iter()
            .position(|o| o.name == name)
            .map(|i| Handle(i as u32))
    }

    pub fn name(&self, h: Handle) -> &str {
        self.object(h).map_or("<unknown>", |o| o.name.as_str())
    }
}
