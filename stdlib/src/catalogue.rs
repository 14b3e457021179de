//! The robot API catalogue: every function a lowered script or a `do` block may call, with its
//! parameters, types, units and docs. It is the one source of truth: the engine registers exactly
//! these, `check_do_blocks` checks calls against them, and `docs/robot-api.md` is rendered from it.
//! It knows nothing of how a function is carried out.

/// The type a catalogue function expects for one argument.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamType {
    /// An object handle (from `object("name")` or an action parameter).
    Object,
    /// A number (an integer literal is accepted too).
    Number,
    /// A whole number.
    Int,
    /// A string.
    Text,
    /// An object map `#{ key: value }`.
    Map,
    /// An array of strings.
    Names,
    /// Any value.
    Any,
}

impl ParamType {
    /// The type in words, as messages say what was expected ("a number").
    pub fn noun(self) -> &'static str {
        match self {
            ParamType::Object => "an object handle",
            ParamType::Number => "a number",
            ParamType::Int => "a whole number",
            ParamType::Text => "a string",
            ParamType::Map => "a map",
            ParamType::Names => "an array of names",
            ParamType::Any => "a value",
        }
    }
}

/// What a catalogue function returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Returns {
    Nothing,
    Object,
    Number,
    Numbers,
    Text,
    Bool,
}

/// Where a function belongs: what it does and who may call it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// A generic-level robot command: carried out by the `Robot`.
    Command,
    /// A question about the scene: answered from the `SceneSpec`, never moves anything.
    Query,
    /// Messages: go to the robot's log.
    Log,
    /// Structure of a lowered program (step barriers, tracks, scene declarations).
    /// Written by `asmplan lower`; a `do` block may not call these.
    Program,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ParamSpec {
    pub name: &'static str,
    pub ty: ParamType,
    /// The unit of a number, e.g. `mm`.
    pub unit: Option<&'static str>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FnSpec {
    pub name: &'static str,
    pub params: &'static [ParamSpec],
    pub returns: Returns,
    pub group: Group,
    pub doc: &'static str,
}

impl FnSpec {
    pub fn arity(&self) -> usize {
        self.params.len()
    }

    /// `name(a, b)` as a script would call it.
    pub fn signature(&self) -> String {
        let ps: Vec<&str> = self.params.iter().map(|p| p.name).collect();
        format!("{}({})", self.name, ps.join(", "))
    }

    /// True when a `do` block may call it.
    pub fn in_do_blocks(&self) -> bool {
        self.group != Group::Program
    }
}

const fn p(name: &'static str, ty: ParamType) -> ParamSpec {
    ParamSpec {
        name,
        ty,
        unit: None,
    }
}

const fn mm(name: &'static str) -> ParamSpec {
    ParamSpec {
        name,
        ty: ParamType::Number,
        unit: Some("mm"),
    }
}

use ParamType::{Any, Int, Map, Names, Object, Text};

/// The catalogue, in documentation order.
pub const CATALOGUE: &[FnSpec] = &[
    FnSpec {
        name: "pick_and_place",
        params: &[
            p("robot", Object),
            p("from", Object),
            p("to", Object),
            p("object", Object),
        ],
        returns: Returns::Nothing,
        group: Group::Command,
        doc: "Pick `object` out of place `from` and set it into place `to`. \
              `to` must be free; a fastener must be open.",
    },
    FnSpec {
        name: "offset_x",
        params: &[p("object", Object), mm("mm")],
        returns: Returns::Nothing,
        group: Group::Command,
        doc: "Shift a placed object along the table's x axis. \
              The object must not be clamped in a closed fastener.",
    },
    FnSpec {
        name: "offset_y",
        params: &[p("object", Object), mm("mm")],
        returns: Returns::Nothing,
        group: Group::Command,
        doc: "Shift a placed object along the table's y axis. \
              The object must not be clamped in a closed fastener.",
    },
    FnSpec {
        name: "open",
        params: &[p("robot", Object), p("fastener", Object)],
        returns: Returns::Nothing,
        group: Group::Command,
        doc: "Open a fastener's clamp.",
    },
    FnSpec {
        name: "close",
        params: &[p("robot", Object), p("fastener", Object)],
        returns: Returns::Nothing,
        group: Group::Command,
        doc: "Close a fastener's clamp on whatever it holds.",
    },
    FnSpec {
        name: "weld",
        params: &[p("robot", Object), p("a", Object), p("b", Object)],
        returns: Returns::Nothing,
        group: Group::Command,
        doc: "Weld the touching ends of tubes `a` and `b`. Both must be clamped in closed fasteners.",
    },
    FnSpec {
        name: "object",
        params: &[p("name", Text)],
        returns: Returns::Object,
        group: Group::Query,
        doc: "The handle of the scene object called `name`; an error if there is none.",
    },
    FnSpec {
        name: "name",
        params: &[p("object", Object)],
        returns: Returns::Text,
        group: Group::Query,
        doc: "The object's name as declared in the `.asm` file.",
    },
    FnSpec {
        name: "type_name",
        params: &[p("object", Object)],
        returns: Returns::Text,
        group: Group::Query,
        doc: "The object's declared type, e.g. `fastener` or a user subtype of it.",
    },
    FnSpec {
        name: "kind",
        params: &[p("object", Object)],
        returns: Returns::Text,
        group: Group::Query,
        doc: "The object's role in the welding cell: `robot`, `container`, `fastener`, `tube` or `other`.",
    },
    FnSpec {
        name: "has_attr",
        params: &[p("object", Object), p("attribute", Text)],
        returns: Returns::Bool,
        group: Group::Query,
        doc: "True when the object declares the attribute.",
    },
    FnSpec {
        name: "attr",
        params: &[p("object", Object), p("attribute", Text)],
        returns: Returns::Number,
        group: Group::Query,
        doc: "A numeric attribute, e.g. `attr(t, \"length\")` (millimetres and degrees, as declared). \
              An error if it is missing or a list.",
    },
    FnSpec {
        name: "attr_list",
        params: &[p("object", Object), p("attribute", Text)],
        returns: Returns::Numbers,
        group: Group::Query,
        doc: "An attribute as an array of numbers, e.g. `attr_list(f, \"at\")` gives `[x, y]`. \
              A number gives a one-element array.",
    },
    FnSpec {
        name: "log",
        params: &[p("message", Any)],
        returns: Returns::Nothing,
        group: Group::Log,
        doc: "Write a message to the robot's log (shown by `asmplan exec` and in run reports).",
    },
    FnSpec {
        name: "print",
        params: &[p("value", Any)],
        returns: Returns::Nothing,
        group: Group::Log,
        doc: "The same as `log`.",
    },
    FnSpec {
        name: "debug",
        params: &[p("value", Any)],
        returns: Returns::Nothing,
        group: Group::Log,
        doc: "Log a value in debug form (strings quoted).",
    },
    FnSpec {
        name: "to_string",
        params: &[p("value", Any)],
        returns: Returns::Text,
        group: Group::Log,
        doc: "A value as text; objects give their name. String interpolation `${x}` uses it.",
    },
    FnSpec {
        name: "begin_step",
        params: &[p("step", Int)],
        returns: Returns::Nothing,
        group: Group::Program,
        doc: "Plan step `step` (counted from 1) begins. Steps must come in order, each closed before the next.",
    },
    FnSpec {
        name: "end_step",
        params: &[p("step", Int)],
        returns: Returns::Nothing,
        group: Group::Program,
        doc: "Plan step `step` ends: a barrier. Every track of the step has finished here.",
    },
    FnSpec {
        name: "track",
        params: &[p("robot", Object)],
        returns: Returns::Nothing,
        group: Group::Program,
        doc: "The calls that follow, up to the next `track` or `end_step`, are `robot`'s share of the step. \
              Tracks of one step may run concurrently.",
    },
    FnSpec {
        name: "scene_object",
        params: &[
            p("name", Text),
            p("type", Text),
            p("kind", Text),
            p("attrs", Map),
        ],
        returns: Returns::Nothing,
        group: Group::Program,
        doc: "Declares a scene object: its name, declared type, cell role (as `kind` returns) and numeric attributes.",
    },
    FnSpec {
        name: "scene_init",
        params: &[p("predicate", Text), p("args", Names)],
        returns: Returns::Nothing,
        group: Group::Program,
        doc: "Declares an atom true at the start, e.g. `scene_init(\"in\", [\"tube1\", \"tray\"])`.",
    },
    FnSpec {
        name: "scene_goal",
        params: &[p("predicate", Text), p("args", Names)],
        returns: Returns::Nothing,
        group: Group::Program,
        doc: "Declares a positive goal atom of the problem.",
    },
];

/// The catalogue entry called `name`.
pub fn lookup(name: &str) -> Option<&'static FnSpec> {
    CATALOGUE.iter().find(|f| f.name == name)
}

/// The closest catalogue name a `do` block may call, for "did you mean".
pub fn suggest(name: &str) -> Option<&'static str> {
    let names = CATALOGUE
        .iter()
        .filter(|f| f.in_do_blocks())
        .map(|f| f.name);
    lang::suggest::closest(name, names)
}
