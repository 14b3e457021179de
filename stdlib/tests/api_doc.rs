//! `docs/robot-api.md` is generated from the catalogue: the checked-in file must be current.

use crate::support::{bless, root};

#[test]
fn robot_api_doc_is_current() {
    let path = root().join("docs/robot-api.md");
    let want = stdlib::api_doc::render();
    if bless() {
        std::fs::write(&path, &want).expect("writes docs/robot-api.md");
        return;
    }
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "docs/robot-api.md is stale; regenerate with `UPDATE_EXPECT=1 cargo test -p stdlib --test stdlib api_doc`"
    );
}

#[test]
fn every_catalogue_function_is_documented_and_registered() {
    let doc = stdlib::api_doc::render();
    let engine_names = registered_names();
    for f in stdlib::catalogue::CATALOGUE {
        assert!(
            doc.contains(&format!("`{}`", f.signature())),
            "{} is documented",
            f.name
        );
        assert!(
            engine_names.contains(&f.name.to_string()),
            "{} is registered",
            f.name
        );
    }
    for name in [
        "pick_and_place",
        "offset_x",
        "offset_y",
        "open",
        "close",
        "weld",
    ] {
        let f = stdlib::catalogue::lookup(name).expect("the paper's six are in the catalogue");
        assert_eq!(f.group(), stdlib::catalogue::Group::Command);
    }
}

/// The catalogue names the engine knows: each is called with its own arity (with unit
/// arguments), and a missing registration would be "unknown function".
fn registered_names() -> Vec<String> {
    let scene = crate::support::cell();
    let mut out = Vec::new();
    for f in stdlib::catalogue::CATALOGUE {
        let args = vec!["()"; f.arity()].join(", ");
        let script = format!("{}({args});", f.name);
        let mut robot = stdlib::RecordingRobot::new(&scene);
        let r = stdlib::run(&script, &mut robot, &scene, &stdlib::Limits::default());
        let not_found = matches!(&r, Err(e) if e.message.contains("unknown function") || e.message.contains("does not take"));
        if !not_found {
            out.push(f.name.to_string());
        }
    }
    out
}
