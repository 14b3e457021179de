//! Renders `docs/robot-api.md` from the catalogue and the engine's limits. The file in the
//! repository must equal this text (a test compares); nothing else writes it.

use crate::catalogue::{CATALOGUE, FnSpec, Group, ParamType, Returns};
use crate::engine::Limits;

/// The whole of `docs/robot-api.md`.
pub fn render() -> String {
    let mut s = String::new();
    s.push_str(INTRO);
    for (group, title, blurb) in GROUPS {
        s.push_str(&format!("\n## {title}\n\n{blurb}\n\n"));
        s.push_str("| function | arguments | returns | meaning |\n|---|---|---|---|\n");
        for f in CATALOGUE.iter().filter(|f| f.group() == *group) {
            s.push_str(&row(f));
        }
    }
    s.push_str(&limits_section());
    s.push_str(OUTRO);
    s
}

fn row(f: &FnSpec) -> String {
    let args: Vec<String> = f
        .params
        .iter()
        .map(|p| match p.unit {
            Some(u) => format!("`{}`: {} ({u})", p.name, ty(p.ty)),
            None => format!("`{}`: {}", p.name, ty(p.ty)),
        })
        .collect();
    let args = if args.is_empty() {
        "—".to_string()
    } else {
        args.join(", ")
    };
    format!(
        "| `{}` | {args} | {} | {} |\n",
        f.signature(),
        returns(f.returns),
        f.doc
    )
}

fn ty(t: ParamType) -> &'static str {
    match t {
        ParamType::Object => "object",
        ParamType::Number => "number",
        ParamType::Int => "integer",
        ParamType::Text => "string",
        ParamType::Map => "map",
        ParamType::Names => "array of strings",
        ParamType::Any => "any",
    }
}

fn returns(r: Returns) -> &'static str {
    match r {
        Returns::Nothing => "—",
        Returns::Object => "object",
        Returns::Number => "number",
        Returns::Numbers => "array of numbers",
        Returns::Text => "string",
        Returns::Bool => "bool",
    }
}

fn limits_section() -> String {
    let l = Limits::default();
    format!(
        "\n## The sandbox\n\n\
         Scripts run in a Rhai engine built from `Engine::new_raw()`: the functions above are all there is.\n\
         There is no file, network, module (`import` is a syntax error) or `eval` access; calling anything else is an error naming the function, with a \"did you mean\".\n\
         Variables must be declared (`let`) before use; a `do` block sees only its action's parameters.\n\
         Object handles compare with `==` and `!=` (equal when they name the same object); numbers, strings and booleans have Rhai's usual operators.\n\
         `print` and `debug` go to the robot's log, like `log`.\n\n\
         | limit | default |\n|---|---|\n\
         | operations per run (stops `loop {{}}`) | {} |\n\
         | nested function calls | {} |\n\
         | expression depth (top level / in functions) | {} / {} |\n\
         | string length | {} |\n\
         | array length / map size | {} / {} |\n\
         | robot commands per run | {} |\n",
        l.max_operations,
        l.max_call_levels,
        l.max_expr_depth,
        l.max_function_expr_depth,
        l.max_string_size,
        l.max_array_size,
        l.max_map_size,
        l.max_robot_calls
    )
}

const GROUPS: &[(Group, &str, &str)] = &[
    (
        Group::Command,
        "Robot commands",
        "The generic level of the paper (PickAndPlace, OffsetX, OffsetY, Open, Close, Welding).\n\
         Objects are handles; lengths are millimetres.\n\
         Each is carried out by the robot the program runs on: the physics sandbox, or the recording robot of `asmplan exec --dry-run`.",
    ),
    (
        Group::Query,
        "Scene queries",
        "Questions about the cell, answered from the scene the program was lowered for; they never move anything.\n\
         Attributes are the numbers declared in the `.asm` file (millimetres and degrees).",
    ),
    (
        Group::Log,
        "Messages",
        "Text for the robot's log; `asmplan exec` prints it with the trace.",
    ),
    (
        Group::Program,
        "Program structure",
        "Written by `asmplan lower`; a `do` block may not call these (error E0505).",
    ),
];

const INTRO: &str = "# The robot API

<!-- Generated from stdlib/src/catalogue.rs by `stdlib::api_doc::render()`; do not edit by hand.
     Regenerate with `UPDATE_EXPECT=1 cargo test -p stdlib --test stdlib api_doc`. -->

A `do` block of an action and a lowered robot program are Rhai code that calls these functions.
This page is generated from the catalogue in `stdlib/src/catalogue.rs`, the one list the engine registers and `asmplan check` checks calls against.
";

const OUTRO: &str = "
## Lowered programs

`asmplan lower FILE.asm` writes a script in this order:

1. A header: the problem and domain, the file, the plan's size, the planner engine, the robots.
2. The scene: `scene_object`, `scene_init` and `scene_goal` declarations of every object (with its type, role and attributes), the initial atoms and the positive goals.
   `asmplan exec` builds the cell from them, so a `.rhai` file runs on its own.
   They must come before any other call; when run against a given scene they must agree with it.
3. One function per action schema, named after the action, with the action's parameters.
   Its body is the action's `do` block.
   An action without a `do` block gets the default body `` log(`Action(${a}, ${b})`); ``: it logs the action with its arguments and commands no robot.
4. `let NAME = object(\"NAME\");` for every object (names that are not Rhai identifiers get `_` for other characters).
5. The plan: for each step, a comment naming the step and its actions, `begin_step(N);`, one call of the action's function per plan action, and `end_step(N);`.
   With several robots each step's calls are grouped into tracks, one `track(robot);` line before each robot's share; a step's tracks may run concurrently and `end_step` is the barrier.

Steps are counted from 1 in scripts (`begin_step(1)`); the `Robot` trait and the source map count from 0.

Errors while running name the script line, the plan step and, through the source map, the action and its `.asm` line.

## The recording robot

`asmplan exec SCRIPT.rhai --dry-run` runs a script against a symbolic cell instead of physics.
It logs every call (the trace it prints) and refuses, with the objects named:

- picking an object from a place it is not in (`in` facts say where tubes start; an object no `in` fact places is untracked until first placed), or a tube clamped shut, or a tube already welded to another;
- placing into a fastener that holds a tube or is closed (fasteners start closed: open, place, close);
- shifting (`offset_x`, `offset_y`) a tube clamped in a closed fastener;
- welding a tube to itself, a tube lying in a container, or a tube whose fastener is open;
- a robot commanding a place it cannot reach, when the scene has `reach` facts;
- an object of the wrong role (a container as the robot, a tube as a fastener, …; objects outside `std::welding`'s roles pass);
- in a step with tracks, a command for another robot than the track's.

After the last step every joint goal (`corner90`, `tee`, `butt`) must be welded and every `in` goal must hold.
";
