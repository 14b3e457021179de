//! The scene handed from lowering to a robot: objects with their welding-cell role and
//! numeric attributes, the initial facts and the goals, all by name and handle.
//! It is the only view of the problem that `sim` gets (sim never sees `lang`).

/// Index into `SceneSpec::objects`; a Rhai script holds these as object handles.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Handle(pub u32);

impl Handle {
    /// The handle as an index into `SceneSpec::objects`.
    pub fn idx(self) -> usize {
        self.0 as usize
    }
}

/// What an object is in the welding cell, from its type's place under `std::welding`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// A robot arm.
    Robot,
    /// A container (a tray in the sandbox).
    Container,
    /// A fastener (a clamp fixture).
    Fastener,
    /// A tube.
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

/// One object of the problem.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneObject {
    /// The object's name in the problem.
    pub name: String,
    /// The declared type's name (e.g. `fastener`, or a user subtype of it).
    pub type_name: String,
    /// Its role in the welding cell.
    pub kind: Kind,
    /// Numeric attributes: a number is a one-element vector.
    pub attrs: Vec<(String, Vec<f64>)>,
}

/// A ground atom by predicate name and object handles.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneFact {
    /// The predicate's name.
    pub pred: String,
    /// The arguments, in order.
    pub args: Vec<Handle>,
}

/// The problem as a robot sees it: objects, initial facts and goals.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneSpec {
    /// Every object; a `Handle` indexes this.
    pub objects: Vec<SceneObject>,
    /// The initial facts.
    pub init: Vec<SceneFact>,
    /// Positive goal atoms (negative goals are not physical joints).
    pub goals: Vec<SceneFact>,
}

impl SceneObject {
    /// The attribute called `name`, if the object has it.
    pub fn attr(&self, name: &str) -> Option<&[f64]> {
        self.attrs
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_slice())
    }
}

impl SceneSpec {
    /// The object with handle `h`.
    pub fn object(&self, h: Handle) -> Option<&SceneObject> {
        self.objects.get(h.idx())
    }

    /// The handle of the object called `name`.
    pub fn handle(&self, name: &str) -> Option<Handle> {
        self.objects
            .iter()
            .position(|o| o.name == name)
            .map(|i| Handle(i as u32))
    }

    /// The name of the object with handle `h` (`<unknown>` for a bad handle).
    pub fn name(&self, h: Handle) -> &str {
        self.object(h).map_or("<unknown>", |o| o.name.as_str())
    }
}
