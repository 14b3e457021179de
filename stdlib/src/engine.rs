//! The sandboxed Rhai engine: `Engine::new_raw()` with limits, strict variables and `eval`
//! disabled, and the one registration path that puts every catalogue function into it.
//! What a call does is the `Host`'s business (the runtime, or the scene reader); this module
//! only converts arguments as the catalogue types them.

use crate::catalogue::{CATALOGUE, FnSpec, ParamType};
use crate::scene::{Handle, SceneSpec};
use rhai::{Dynamic, Engine, EvalAltResult, NativeCallContext, OptimizationLevel, Position};
use std::any::TypeId;
use std::rc::Rc;

/// Bounds on what a script may use; every run and every check sets all of them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Rhai operations (stops `loop {}`).
    pub max_operations: u64,
    /// Nested function calls.
    pub max_call_levels: usize,
    /// Expression nesting at the top level.
    pub max_expr_depth: usize,
    /// Expression nesting inside functions.
    pub max_function_expr_depth: usize,
    /// Characters in one string.
    pub max_string_size: usize,
    /// Elements in one array.
    pub max_array_size: usize,
    /// Entries in one map.
    pub max_map_size: usize,
    /// Robot commands in one run.
    pub max_robot_calls: usize,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_operations: 1_000_000,
            max_call_levels: 32,
            max_expr_depth: 64,
            max_function_expr_depth: 32,
            max_string_size: 4096,
            max_array_size: 1024,
            max_map_size: 256,
            max_robot_calls: 100_000,
        }
    }
}

/// An object handle as a script holds it (Rhai type name `object`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ObjHandle(pub Handle);

/// A converted argument, as the catalogue types it.
#[derive(Clone, Debug)]
pub enum Arg {
    /// An object handle.
    Object(Handle),
    /// A number.
    Number(f64),
    /// A whole number.
    Int(i64),
    /// A string.
    Text(String),
    /// An object map.
    Map(rhai::Map),
    /// An array of strings.
    Names(Vec<String>),
    /// Any value, unconverted.
    Any(Dynamic),
}

impl Arg {
    /// The handle of an `Object` argument (`Handle(u32::MAX)` for any other).
    pub fn object(&self) -> Handle {
        if let Arg::Object(h) = self {
            *h
        } else {
            Handle(u32::MAX)
        }
    }

    /// The value of a `Number` or `Int` argument (NaN for any other).
    pub fn number(&self) -> f64 {
        if let Arg::Number(x) = self {
            *x
        } else if let Arg::Int(i) = self {
            *i as f64
        } else {
            f64::NAN
        }
    }

    /// The string of a `Text` argument (empty for any other).
    pub fn text(&self) -> &str {
        if let Arg::Text(s) = self { s } else { "" }
    }
}

/// Carries out catalogue calls; the engine only converts arguments.
pub trait Host {
    /// Carry out the call of `spec` with converted `args`; `pos` is the call's place in the script.
    fn call(
        &self,
        spec: &'static FnSpec,
        args: &[Arg],
        pos: Position,
    ) -> Result<Dynamic, Box<EvalAltResult>>;
}

/// A raw engine with the sandbox settings and no functions at all.
pub fn sandboxed(limits: &Limits) -> Engine {
    let mut e = Engine::new_raw();
    e.set_max_operations(limits.max_operations);
    e.set_max_call_levels(limits.max_call_levels);
    e.set_max_expr_depths(limits.max_expr_depth, limits.max_function_expr_depth);
    e.set_max_string_size(limits.max_string_size);
    e.set_max_array_size(limits.max_array_size);
    e.set_max_map_size(limits.max_map_size);
    e.set_max_variables(1024);
    e.set_max_functions(1024);
    e.set_strict_variables(true);
    e.set_fail_on_invalid_map_property(true);
    e.set_optimization_level(OptimizationLevel::None);
    e.disable_symbol("eval");
    e.register_type_with_name::<ObjHandle>("object");
    // Handles compare by the object they name (operators, not catalogue functions).
    e.register_fn("==", |a: ObjHandle, b: ObjHandle| a == b);
    e.register_fn("!=", |a: ObjHandle, b: ObjHandle| a != b);
    // No `on_print`/`on_debug` callbacks: `print` and `debug` are catalogue functions that
    // log themselves (with a callback set, Rhai would demand they return strings).
    e
}

/// The one registration path: every catalogue function, dispatched to `host`.
pub fn register(engine: &mut Engine, host: Rc<dyn Host>) {
    for spec in CATALOGUE {
        let host = Rc::clone(&host);
        let types = vec![TypeId::of::<Dynamic>(); spec.arity()];
        engine.register_raw_fn(
            spec.name,
            types,
            move |ctx: NativeCallContext, args: &mut [&mut Dynamic]| {
                let pos = ctx.call_position();
                let converted = convert(spec, args, pos)?;
                host.call(spec, &converted, pos)
            },
        );
    }
}

fn convert(
    spec: &FnSpec,
    args: &[&mut Dynamic],
    pos: Position,
) -> Result<Vec<Arg>, Box<EvalAltResult>> {
    let mut out = Vec::with_capacity(args.len());
    for (p, d) in spec.params.iter().zip(args.iter()) {
        let d: &Dynamic = d;
        let bad = || -> Box<EvalAltResult> {
            let msg = format!(
                "{}: argument `{}` must be {}, got {}",
                spec.name,
                p.name,
                p.ty.noun(),
                describe(d)
            );
            Box::new(EvalAltResult::ErrorRuntime(msg.into(), pos))
        };
        let arg = match p.ty {
            ParamType::Object => Arg::Object(d.clone().try_cast::<ObjHandle>().ok_or_else(bad)?.0),
            ParamType::Number => match (d.as_float(), d.as_int()) {
                (Ok(x), _) => Arg::Number(x),
                (_, Ok(i)) => Arg::Number(i as f64),
                _ => return Err(bad()),
            },
            ParamType::Int => Arg::Int(d.as_int().map_err(|_| bad())?),
            ParamType::Text => Arg::Text(d.clone().into_string().map_err(|_| bad())?),
            ParamType::Map => Arg::Map(d.clone().try_cast::<rhai::Map>().ok_or_else(bad)?),
            ParamType::Names => {
                let arr = d.clone().into_array().map_err(|_| bad())?;
                let mut names = Vec::with_capacity(arr.len());
                for item in arr {
                    names.push(item.into_string().map_err(|_| bad())?);
                }
                Arg::Names(names)
            }
            ParamType::Any => Arg::Any(d.clone()),
        };
        out.push(arg);
    }
    Ok(out)
}

/// What kind of value `d` is, for messages.
pub fn describe(d: &Dynamic) -> &'static str {
    if d.is::<ObjHandle>() {
        "an object handle"
    } else if d.is_int() {
        "a whole number"
    } else if d.is_float() {
        "a number"
    } else if d.is_string() {
        "a string"
    } else if d.is_bool() {
        "a boolean"
    } else if d.is_unit() {
        "nothing `()`"
    } else if d.is_array() {
        "an array"
    } else if d.is_map() {
        "a map"
    } else {
        "a value of another type"
    }
}

/// A number as Rhai source text that reads back to the same `f64` (always with a `.`).
pub fn float_literal(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains('.') || !x.is_finite() {
        s
    } else if let Some(i) = s.find('e') {
        format!("{}.0{}", &s[..i], &s[i..])
    } else {
        format!("{s}.0")
    }
}

/// A value as text: objects by name, numbers as Rhai writes them, arrays and maps spelled out.
pub fn display(d: &Dynamic, scene: &SceneSpec, debug: bool) -> String {
    if let Some(h) = d.clone().try_cast::<ObjHandle>() {
        return scene.name(h.0).to_string();
    }
    if let Ok(x) = d.as_float() {
        return float_literal(x);
    }
    if let Ok(i) = d.as_int() {
        return i.to_string();
    }
    if let Ok(b) = d.as_bool() {
        return b.to_string();
    }
    if d.is_unit() {
        return "()".to_string();
    }
    if d.is_string() {
        let s = d.clone().into_string().unwrap_or_default();
        return if debug { format!("{s:?}") } else { s };
    }
    if let Ok(arr) = d.clone().into_array() {
        let items: Vec<String> = arr.iter().map(|v| display(v, scene, true)).collect();
        return format!("[{}]", items.join(", "));
    }
    if let Some(map) = d.clone().try_cast::<rhai::Map>() {
        let items: Vec<String> = map
            .iter()
            .map(|(k, v)| format!("{k}: {}", display(v, scene, true)))
            .collect();
        return format!("#{{{}}}", items.join(", "));
    }
    format!("<{}>", describe(d))
}
