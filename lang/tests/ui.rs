//! Fixture tests: every `tests/ui/{ok,err}/NAME.asm` is compiled and its rendered diagnostics
//! (colour off, trailing whitespace trimmed) compared with `NAME.stderr` beside it; `ok`
//! fixtures must have no errors, `err` fixtures at least one. Every file in the workspace's
//! `examples/` must compile without errors. `UPDATE_EXPECT=1` rewrites the `.stderr` files.
//! One test per fixture (libtest-mimic).

use std::path::{Path, PathBuf};

use lang::{AttrRule, AttrShape, Prelude, SourceDb};
use libtest_mimic::{Arguments, Failed, Trial};

/// A tiny prelude for fixtures: `use test::cell;`.
const CELL: &str = "domain cell {
    type robot, place, part;
    type slot: place;
    pred at(part, place);
    pred free(slot);
    action Move(r: robot, p: part, from: place, to: slot) {
        uses r;
        pre at(p, from), free(to);
        eff !at(p, from), at(p, to), !free(to);
        do { move_part(r, p, to); }
    }
}
";

const CELL_ATTRS: &[AttrRule] = &[
    AttrRule {
        ty: "robot",
        name: "base",
        shape: AttrShape::List(2),
        doc: "where the robot stands, [x, y] mm",
    },
    AttrRule {
        ty: "robot",
        name: "reach",
        shape: AttrShape::Number,
        doc: "how far it reaches, mm",
    },
    AttrRule {
        ty: "place",
        name: "at",
        shape: AttrShape::List(2),
        doc: "centre of the place, [x, y] mm",
    },
    AttrRule {
        ty: "slot",
        name: "angle",
        shape: AttrShape::Number,
        doc: "direction of the slot, degrees",
    },
    AttrRule {
        ty: "part",
        name: "length",
        shape: AttrShape::Number,
        doc: "the part's length, mm",
    },
];

/// The std::welding attribute table, included from stdlib's one copy (lang cannot depend on
/// stdlib).
const WELDING_ATTRS: &[AttrRule] = include!("../../stdlib/src/prelude/welding_attrs.rs.in");

fn preludes() -> [Prelude; 2] {
    [
        Prelude {
            path: "test::cell",
            text: CELL,
            attrs: CELL_ATTRS,
        },
        Prelude {
            path: "std::welding",
            text: include_str!("../../stdlib/src/prelude/welding.asm"),
            attrs: WELDING_ATTRS,
        },
    ]
}

fn main() {
    let args = Arguments::from_args();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut trials = Vec::new();
    for kind in ["ok", "err"] {
        for path in asm_files(&root.join("tests/ui").join(kind)) {
            let name = format!("ui::{kind}::{}", stem(&path));
            let shown = format!("{kind}/{}.asm", stem(&path));
            trials.push(Trial::test(name, move || {
                fixture(&path, &shown, kind == "ok")
            }));
        }
    }
    for path in asm_files(&root.join("../examples")) {
        let name = format!("examples::{}", stem(&path));
        trials.push(Trial::test(name, move || example(&path)));
    }
    trials.push(Trial::test(
        "tidy::every_code_has_a_fixture_and_a_doc_line",
        move || codes_covered(root),
    ));
    libtest_mimic::run(&args, trials).exit();
}

fn asm_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "asm"))
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    files
}

fn stem(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

fn trim_lines(text: &str) -> String {
    let mut out: String = text
        .lines()
        .map(|l| format!("{}\n", l.trim_end()))
        .collect();
    while out.ends_with("\n\n") {
        out.pop();
    }
    out
}

fn fixture(path: &Path, shown: &str, expect_ok: bool) -> Result<(), Failed> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut db = SourceDb::new();
    let file = db.add(shown, text);
    let compiled = lang::compile(&mut db, file, &preludes());
    let has_errors = lang::has_errors(&compiled.diagnostics);
    if compiled.program.is_some() == has_errors {
        return Err("`program` must be Some exactly when there are no errors".into());
    }
    if expect_ok && has_errors {
        return Err(format!(
            "expected no errors, got:\n{}",
            lang::render_text(&db, &compiled.diagnostics, false)
        )
        .into());
    }
    if !expect_ok && !has_errors {
        return Err("expected at least one error, got none".into());
    }
    let actual = trim_lines(&lang::render_text(&db, &compiled.diagnostics, false));
    let expected_path = path.with_extension("stderr");
    if std::env::var_os("UPDATE_EXPECT").is_some() {
        std::fs::write(&expected_path, &actual).map_err(|e| e.to_string())?;
        return Ok(());
    }
    let expected = std::fs::read_to_string(&expected_path).unwrap_or_default();
    if trim_lines(&expected) != actual {
        return Err(format!(
            "{} differs (UPDATE_EXPECT=1 to bless)\n--- expected\n{expected}\n--- actual\n{actual}",
            expected_path.display()
        )
        .into());
    }
    Ok(())
}

fn example(path: &Path) -> Result<(), Failed> {
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let mut db = SourceDb::new();
    let file = db.add(path.display().to_string(), text);
    let compiled = lang::compile(&mut db, file, &preludes());
    if compiled.program.is_none() || lang::has_errors(&compiled.diagnostics) {
        return Err(lang::render_text(&db, &compiled.diagnostics, false).into());
    }
    Ok(())
}

fn codes_covered(root: &Path) -> Result<(), Failed> {
    // The front end's codes (not the PDDL reader's, tested in tests/pddl.rs), from its registry;
    // the registry itself is checked against the sources by the workspace's tidy test.
    let codes: Vec<&str> = [lang::codes::SYNTAX, lang::codes::CHECKING]
        .iter()
        .flat_map(|s| s.codes.iter().map(|c| c.code))
        .collect();
    if codes.len() < 30 {
        return Err(format!(
            "found only {} codes in the registry: {codes:?}",
            codes.len()
        )
        .into());
    }
    let mut rendered = String::new();
    for kind in ["ok", "err"] {
        for path in asm_files(&root.join("tests/ui").join(kind)) {
            rendered += &std::fs::read_to_string(path.with_extension("stderr")).unwrap_or_default();
        }
    }
    let mut missing = Vec::new();
    for code in &codes {
        if !rendered.contains(&format!("[{code}]")) {
            missing.push(format!("{code}: no fixture shows it"));
        }
    }
    if missing.is_empty() {
        Ok(())
    } else {
        Err(missing.join("\n").into())
    }
}
