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
    /// Returns `()`.
    Nothing,
    /// Returns an object handle.
    Object,
    /// Returns a number.
    Number,
    /// Returns an array of numbers.
    Numbers,
    /// Returns a string.
    Text,
    /// Returns a boolean.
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

/// Every catalogue function, by group: the type the runtime dispatches on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Func {
    /// A generic-level robot command (the `Robot` carries it out).
    Command(Command),
    /// A question about the scene.
    Query(Query),
    /// A message for the robot's log.
    Log(LogFn),
    /// The structure of a lowered program.
    Program(ProgramFn),
}

impl Func {
    /// The documentation group of the function.
    pub fn group(self) -> Group {
        match self {
            Func::Command(_) => Group::Command,
            Func::Query(_) => Group::Query,
            Func::Log(_) => Group::Log,
            Func::Program(_) => Group::Program,
        }
    }
}

/// A generic-level robot command (the `Robot` carries it out).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Command {
    /// `pick_and_place`
    PickAndPlace,
    /// `offset_x`
    OffsetX,
    /// `offset_y`
    OffsetY,
    /// `open`
    Open,
    /// `close`
    Close,
    /// `weld`
    Weld,
}

/// A question about the scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Query {
    /// `object`
    Object,
    /// `name`
    Name,
    /// `type_name`
    TypeName,
    /// `kind`
    Kind,
    /// `has_attr`
    HasAttr,
    /// `attr`
    Attr,
    /// `attr_list`
    AttrList,
}

/// A message for the robot's log.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LogFn {
    /// `log`
    Log,
    /// `print`
    Print,
    /// `debug`
    Debug,
    /// `to_string`
    ToString,
}

/// The structure of a lowered program.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ProgramFn {
    /// `begin_step`
    BeginStep,
    /// `end_step`
    EndStep,
    /// `track`
    Track,
    /// `scene_object`
    SceneObject,
    /// `scene_init`
    SceneInit,
    /// `scene_goal`
    SceneGoal,
}

/// One parameter of a catalogue function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ParamSpec {
    /// The parameter's name, as the docs show it.
    pub name: &'static str,
    /// The type the argument must have.
    pub ty: ParamType,
    /// The unit of a number, e.g. `mm`.
    pub unit: Option<&'static str>,
}

/// One function of the robot API.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FnSpec {
    /// The name scripts call it by.
    pub name: &'static str,
    /// Which function it is: callers dispatch on this, never on `name`.
    pub func: Func,
    /// Its parameters, in call order.
    pub params: &'static [ParamSpec],
    /// What it returns.
    pub returns: Returns,
    /// What it does, in Markdown, for `docs/robot-api.md` and messages.
    pub doc: &'static str,
}

impl FnSpec {
    /// The function's group (from its `func`).
    pub fn group(&self) -> Group {
        self.func.group()
    }

    /// The number of parameters.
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
        self.group() != Group::Program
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
        func: Func::Command(Command::PickAndPlace),
        params: &[
            p("robot", Object),
            p("from", Object),
            p("to", Object),
            p("object", Object),
        ],
        returns: Returns::Nothing,
        doc: "Pick `object` out of place `from` and set it into place `to`. \
              `to` must be free; a fastener must be open.",
    },
    FnSpec {
        name: "offset_x",
        func: Func::Command(Command::OffsetX),
        params: &[p("object", Object), mm("mm")],
        returns: Returns::Nothing,
        doc: "Shift a placed object along the table's x axis. \
              The object must not be clamped in a closed fastener.",
    },
    FnSpec {
        name: "offset_y",
        func: Func::Command(Command::OffsetY),
        params: &[p("object", Object), mm("mm")],
        returns: Returns::Nothing,
        doc: "Shift a placed object along the table's y axis. \
              The object must not be clamped in a closed fastener.",
    },
    FnSpec {
        name: "open",
        func: Func::Command(Command::Open),
        params: &[p("robot", Object), p("fastener", Object)],
        returns: Returns::Nothing,
        doc: "Open a fastener's clamp.",
    },
    FnSpec {
        name: "close",
        func: Func::Command(Command::Close),
        params: &[p("robot", Object), p("fastener", Object)],
        returns: Returns::Nothing,
        doc: "Close a fastener's clamp on whatever it holds.",
    },
    FnSpec {
        name: "weld",
        func: Func::Command(Command::Weld),
        params: &[p("robot", Object), p("a", Object), p("b", Object)],
        returns: Returns::Nothing,
        doc: "Weld the touching ends of tubes `a` and `b`. Both must be clamped in closed fasteners.",
    },
    FnSpec {
        name: "object",
        func: Func::Query(Query::Object),
        params: &[p("name", Text)],
        returns: Returns::Object,
        doc: "The handle of the scene object called `name`; an error if there is none.",
    },
    FnSpec {
        name: "name",
        func: Func::Query(Query::Name),
        params: &[p("object", Object)],
        returns: Returns::Text,
        doc: "The object's name as declared in the `.asm` file.",
    },
    FnSpec {
        name: "type_name",
        func: Func::Query(Query::TypeName),
        params: &[p("object", Object)],
        returns: Returns::Text,
        doc: "The object's declared type, e.g. `fastener` or a user subtype of it.",
    },
    FnSpec {
        name: "kind",
        func: Func::Query(Query::Kind),
        params: &[p("object", Object)],
        returns: Returns::Text,
        doc: "The object's role in the welding cell: `robot`, `container`, `fastener`, `tube` or `other`.",
    },
    FnSpec {
        name: "has_attr",
        func: Func::Query(Query::HasAttr),
        params: &[p("object", Object), p("attribute", Text)],
        returns: Returns::Bool,
        doc: "True when the object declares the attribute.",
    },
    FnSpec {
        name: "attr",
        func: Func::Query(Query::Attr),
        params: &[p("object", Object), p("attribute", Text)],
        returns: Returns::Number,
        doc: "A numeric attribute, e.g. `attr(t, \"length\")` (millimetres and degrees, as declared). \
              An error if it is missing or a list.",
    },
    FnSpec {
        name: "attr_list",
        func: Func::Query(Query::AttrList),
        params: &[p("object", Object), p("attribute", Text)],
        returns: Returns::Numbers,
        doc: "An attribute as an array of numbers, e.g. `attr_list(f, \"at\")` gives `[x, y]`. \
              A number gives a one-element array.",
    },
    FnSpec {
        name: "log",
        func: Func::Log(LogFn::Log),
        params: &[p("message", Any)],
        returns: Returns::Nothing,
        doc: "Write a message to the robot's log (shown by `asmplan exec` and in run reports).",
    },
    FnSpec {
        name: "print",
        func: Func::Log(LogFn::Print),
        params: &[p("value", Any)],
        returns: Returns::Nothing,
        doc: "The same as `log`.",
    },
    FnSpec {
        name: "debug",
        func: Func::Log(LogFn::Debug),
        params: &[p("value", Any)],
        returns: Returns::Nothing,
        doc: "Log a value in debug form (strings quoted).",
    },
    FnSpec {
        name: "to_string",
        func: Func::Log(LogFn::ToString),
        params: &[p("value", Any)],
        returns: Returns::Text,
        doc: "A value as text; objects give their name. String interpolation `${x}` uses it.",
    },
    FnSpec {
        name: "begin_step",
        func: Func::Program(ProgramFn::BeginStep),
        params: &[p("step", Int)],
        returns: Returns::Nothing,
        doc: "Plan step `step` (counted from 1) begins. Steps must come in order, each closed before the next.",
    },
    FnSpec {
        name: "end_step",
        func: Func::Program(ProgramFn::EndStep),
        params: &[p("step", Int)],
        returns: Returns::Nothing,
        doc: "Plan step `step` ends: a barrier. Every track of the step has finished here.",
    },
    FnSpec {
        name: "track",
        func: Func::Program(ProgramFn::Track),
        params: &[p("robot", Object)],
        returns: Returns::Nothing,
        doc: "The calls that follow, up to the next `track` or `end_step`, are `robot`'s share of the step. \
              Tracks of one step may run concurrently.",
    },
    FnSpec {
        name: "scene_object",
        func: Func::Program(ProgramFn::SceneObject),
        params: &[
            p("name", Text),
            p("type", Text),
            p("kind", Text),
            p("attrs", Map),
        ],
        returns: Returns::Nothing,
        doc: "Declares a scene object: its name, declared type, cell role (as `kind` returns) and numeric attributes.",
    },
    FnSpec {
        name: "scene_init",
        func: Func::Program(ProgramFn::SceneInit),
        params: &[p("predicate", Text), p("args", Names)],
        returns: Returns::Nothing,
        doc: "Declares an atom true at the start, e.g. `scene_init(\"in\", [\"tube1\", \"tray\"])`.",
    },
    FnSpec {
        name: "scene_goal",
        func: Func::Program(ProgramFn::SceneGoal),
        params: &[p("predicate", Text), p("args", Names)],
        returns: Returns::Nothing,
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_has_its_own_func_and_its_group_follows_from_it() {
        for (i, f) in CATALOGUE.iter().enumerate() {
            for g in &CATALOGUE[i + 1..] {
                assert_ne!(f.func, g.func, "`{}` and `{}` share a Func", f.name, g.name);
                assert_ne!(f.name, g.name);
            }
        }
        assert_eq!(
            lookup("weld").map(|f| f.func),
            Some(Func::Command(Command::Weld))
        );
        assert_eq!(
            lookup("scene_goal").map(FnSpec::group),
            Some(Group::Program)
        );
        // Every variant is in the catalogue: 6 commands, 7 queries, 4 log functions, 6
        // program functions.
        assert_eq!(CATALOGUE.len(), 6 + 7 + 4 + 6);
    }
}
