//! A repository rule as a test: no import circle among the modules of any crate. At each level
//! of a crate's module tree the sibling modules must form a directed acyclic graph, where `a`
//! depends on `b` when a file under `a` names something under `b` (through `crate::`, `super::`
//! or `self::` paths, braced `use` trees, and `pub use` re-exports followed to where the item
//! lives). Test-only code (`#[cfg(test)]` onwards, `tests` modules) is left out: tests may
//! reach anywhere. Cargo already forbids circles between crates.
//!
//! A hand-written scanner, not `syn`: the rule needs only paths, and a parser crate in the test
//! build costs the 2-core CI more than these 200 lines.

use crate::support::root;
use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

type ModPath = Vec<String>;

/// Every non-test module file of the crate at `src`, by module path.
fn modules(src: &Path) -> BTreeMap<ModPath, PathBuf> {
    fn walk(dir: &Path, prefix: &[String], out: &mut BTreeMap<ModPath, PathBuf>) {
        let Ok(entries) = fs::read_dir(dir) else {
            return;
        };
        for p in entries.flatten().map(|e| e.path()) {
            let Some(name) = p.file_stem().and_then(|n| n.to_str()).map(str::to_string) else {
                continue;
            };
            if name == "tests" || name == "bin" {
                continue;
            }
            if p.is_dir() {
                let mut sub = prefix.to_vec();
                sub.push(name);
                walk(&p, &sub, out);
            } else if p.extension().is_some_and(|e| e == "rs") {
                let mut path = prefix.to_vec();
                if !(name == "mod" || (prefix.is_empty() && (name == "lib" || name == "main"))) {
                    path.push(name);
                }
                out.insert(path, p);
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(src, &[], &mut out);
    out
}

/// The code of a file without its tests and comments (a `//` inside a string cuts the rest of
/// that line, which only loses paths, never invents them).
fn code_of(text: &str) -> String {
    let text = text.split("#[cfg(test)]").next().unwrap_or("");
    text.lines()
        .map(|l| l.split("//").next().unwrap_or(""))
        .collect::<Vec<_>>()
        .join("\n")
}

/// `a::{b, c::{d, e as f}}` into `[a::b, a::c::d, a::c::e]`, each with the name it binds.
fn expand(tree: &str, prefix: &str, out: &mut Vec<(String, String)>) {
    let tree = tree.trim();
    if let Some(open) = tree.find('{') {
        let head = tree[..open].trim_end_matches("::").trim();
        let inner = tree[open + 1..].trim_end().trim_end_matches('}');
        let base = join(prefix, head);
        let mut depth = 0;
        let mut start = 0;
        for (i, ch) in inner.char_indices() {
            match ch {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    expand(&inner[start..i], &base, out);
                    start = i + 1;
                }
                _ => {}
            }
        }
        expand(&inner[start..], &base, out);
    } else if !tree.is_empty() {
        let (path, alias) = match tree.split_once(" as ") {
            Some((p, a)) => (p.trim(), a.trim().to_string()),
            None => (tree, tree.rsplit("::").next().unwrap_or(tree).to_string()),
        };
        let full = join(prefix, path);
        let full = full
            .strip_suffix("::self")
            .map_or(full.clone(), str::to_string);
        out.push((full, alias));
    }
}

fn join(prefix: &str, path: &str) -> String {
    match (prefix.is_empty(), path.is_empty()) {
        (true, _) => path.to_string(),
        (_, true) => prefix.to_string(),
        _ => format!("{prefix}::{path}"),
    }
}

/// The `use` items of some code: (is it `pub`, the expanded paths with their bound names).
fn use_items(code: &str) -> Vec<(bool, Vec<(String, String)>)> {
    let mut items = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find("use ") {
        let before = &rest[..at];
        let word_start = at == 0 || !rest.as_bytes()[at - 1].is_ascii_alphanumeric();
        rest = &rest[at + 4..];
        if !word_start {
            continue;
        }
        let line_start = before.rfind(['\n', ';', '{', '}']).map_or(0, |i| i + 1);
        let lead = before[line_start..].trim();
        if !(lead.is_empty() || lead.starts_with("pub")) {
            continue;
        }
        let Some(end) = rest.find(';') else { break };
        let mut paths = Vec::new();
        expand(&rest[..end].replace(['\n', ' '], " "), "", &mut paths);
        items.push((lead.starts_with("pub"), paths));
        rest = &rest[end..];
    }
    items
}

/// Inline paths starting `crate::`, `super::` or `self::`.
fn inline_paths(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    for start in ["crate::", "super::", "self::"] {
        let mut from = 0;
        while let Some(at) = code[from..].find(start) {
            let at = from + at;
            from = at + start.len();
            if at > 0 && code.as_bytes()[at - 1].is_ascii_alphanumeric() {
                continue;
            }
            let end = code[at..]
                .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
                .map_or(code.len(), |e| at + e);
            out.push(code[at..end].trim_end_matches(':').to_string());
        }
    }
    out
}

struct Crate {
    files: BTreeMap<ModPath, PathBuf>,
    /// Names re-exported by a module (`pub use`), to the module they resolve to.
    reexports: BTreeMap<(ModPath, String), ModPath>,
}

impl Crate {
    /// The module a path written in module `here` ends in (its deepest module segment).
    fn resolve(&self, here: &[String], path: &str) -> Option<ModPath> {
        let mut segs = path.split("::").filter(|s| !s.is_empty()).peekable();
        let mut cur: ModPath = match *segs.peek()? {
            "crate" => {
                segs.next();
                Vec::new()
            }
            "self" => {
                segs.next();
                here.to_vec()
            }
            "super" => here.to_vec(),
            first => {
                // A relative path starts at a child module of `here`; anything else is
                // another crate or a local item.
                let mut child = here.to_vec();
                child.push(first.to_string());
                if !self.files.contains_key(&child) {
                    return None;
                }
                here.to_vec()
            }
        };
        for seg in segs {
            if seg == "super" {
                cur.pop();
                continue;
            }
            let mut next = cur.clone();
            next.push(seg.to_string());
            if self.files.contains_key(&next) {
                cur = next;
            } else if let Some(target) = self.reexports.get(&(cur.clone(), seg.to_string())) {
                cur = target.clone();
            } else {
                break;
            }
        }
        Some(cur)
    }
}

/// Every (module, file line, target module) reference of the crate at `src`.
fn references(src: &Path) -> (Crate, Vec<(ModPath, String, ModPath)>) {
    let files = modules(src);
    let codes: BTreeMap<ModPath, String> = files
        .iter()
        .map(|(m, p)| {
            (
                m.clone(),
                code_of(&fs::read_to_string(p).unwrap_or_default()),
            )
        })
        .collect();
    let mut krate = Crate {
        files,
        reexports: BTreeMap::new(),
    };
    // Re-exports may chain (a `pub use` of a `pub use`): settle them in a few rounds.
    for _ in 0..4 {
        let mut found = BTreeMap::new();
        for (m, code) in &codes {
            for (public, paths) in use_items(code) {
                for (path, name) in paths.iter().filter(|_| public) {
                    if let Some(target) = krate.resolve(m, path) {
                        found.insert((m.clone(), name.clone()), target);
                    }
                }
            }
        }
        krate.reexports = found;
    }
    let mut refs = Vec::new();
    for (m, code) in &codes {
        let paths = use_items(code)
            .into_iter()
            .flat_map(|(_, p)| p.into_iter().map(|(path, _)| path))
            .chain(inline_paths(code));
        for path in paths {
            if let Some(target) = krate.resolve(m, &path) {
                refs.push((m.clone(), path, target));
            }
        }
    }
    (krate, refs)
}

/// The strongly connected components of more than one node (Tarjan), each sorted.
fn circles(nodes: &[String], edges: &BTreeMap<String, BTreeSet<String>>) -> Vec<Vec<String>> {
    fn visit(v: &str, s: &mut State<'_>) {
        s.index.insert(v.to_string(), s.next);
        s.low.insert(v.to_string(), s.next);
        s.next += 1;
        s.stack.push(v.to_string());
        for w in s.edges.get(v).into_iter().flatten() {
            if !s.index.contains_key(w) {
                visit(w, s);
                let lw = s.low[w];
                let lv = s.low.get_mut(v).expect("visited");
                *lv = (*lv).min(lw);
            } else if s.stack.contains(w) {
                let iw = s.index[w];
                let lv = s.low.get_mut(v).expect("visited");
                *lv = (*lv).min(iw);
            }
        }
        if s.low[v] == s.index[v] {
            let mut comp = Vec::new();
            while let Some(w) = s.stack.pop() {
                let done = w == v;
                comp.push(w);
                if done {
                    break;
                }
            }
            if comp.len() > 1 {
                comp.sort();
                s.out.push(comp);
            }
        }
    }
    struct State<'a> {
        edges: &'a BTreeMap<String, BTreeSet<String>>,
        index: BTreeMap<String, usize>,
        low: BTreeMap<String, usize>,
        stack: Vec<String>,
        next: usize,
        out: Vec<Vec<String>>,
    }
    let mut s = State {
        edges,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in nodes {
        if !s.index.contains_key(v) {
            visit(v, &mut s);
        }
    }
    s.out
}

/// The circles among sibling modules of one crate, each with one reference per edge in it.
fn crate_circles(src: &Path) -> Vec<String> {
    let (krate, refs) = references(src);
    let parents: BTreeSet<ModPath> = krate
        .files
        .keys()
        .filter(|m| !m.is_empty())
        .map(|m| m[..m.len() - 1].to_vec())
        .collect();
    let mut found = Vec::new();
    for parent in parents {
        let depth = parent.len();
        let under =
            |m: &ModPath| (m.len() > depth && m[..depth] == parent[..]).then(|| m[depth].clone());
        let mut edges: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
        let mut example: BTreeMap<(String, String), String> = BTreeMap::new();
        for (from, path, to) in &refs {
            if let (Some(a), Some(b)) = (under(from), under(to))
                && a != b
            {
                edges.entry(a.clone()).or_default().insert(b.clone());
                example
                    .entry((a, b))
                    .or_insert_with(|| format!("{} names `{path}`", from.join("::")));
            }
        }
        let nodes: Vec<String> = edges.keys().cloned().collect();
        for circle in circles(&nodes, &edges) {
            let mut why = Vec::new();
            for a in &circle {
                for b in edges[a].iter().filter(|b| circle.contains(b)) {
                    why.push(format!(
                        "    {a} → {b}: {}",
                        example[&(a.clone(), b.clone())]
                    ));
                }
            }
            let at = if parent.is_empty() {
                "the crate root".to_string()
            } else {
                parent.join("::")
            };
            found.push(format!(
                "{} under {at}: {}\n{}",
                src.display(),
                circle.join(", "),
                why.join("\n")
            ));
        }
    }
    found
}

#[test]
fn no_module_imports_another_that_imports_it_back() {
    let mut found = Vec::new();
    for krate in ["lang", "planner", "stdlib", "sim", "."] {
        found.extend(crate_circles(&root().join(krate).join("src")));
    }
    assert!(
        found.is_empty(),
        "import circles among sibling modules (break each by moving what both need into a \
         leaf module, or by letting the caller pass it in):\n{}",
        found.join("\n")
    );
}

#[test]
fn the_circle_finder_finds_a_circle() {
    let dir = std::env::temp_dir().join(format!("asmplan-circles-{}", std::process::id()));
    let src = dir.join("src");
    fs::create_dir_all(src.join("b")).expect("temp dir");
    let write = |p: &str, t: &str| fs::write(src.join(p), t).expect("write");
    write(
        "lib.rs",
        "//! x\nmod a;\nmod b;\nmod c;\npub use b::Thing;\n",
    );
    write("a.rs", "//! a\nuse crate::{c, Thing};\n");
    write("b/mod.rs", "//! b\nmod inner;\npub use inner::Thing;\n");
    write(
        "b/inner.rs",
        "//! b::inner\npub struct Thing(crate::a::X);\n",
    );
    write(
        "c.rs",
        "//! c\n// crate::a is only a comment\n#[cfg(test)]\nuse crate::a;\n",
    );
    let found = crate_circles(&src);
    let _ = fs::remove_dir_all(&dir);
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(found[0].contains(": a, b\n"), "{}", found[0]);
    assert!(
        found[0].contains("a → b: a names `crate::Thing`"),
        "{}",
        found[0]
    );
    assert!(
        found[0].contains("b → a: b::inner names `crate::a::X`"),
        "{}",
        found[0]
    );
    assert!(
        !found[0].contains(" c →") && !found[0].contains("→ c:"),
        "comments and tests are not imports: {}",
        found[0]
    );
}

/// The top-level modules of the crate at `src` with the siblings each imports.
fn top_level_edges(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let (krate, refs) = references(src);
    let mut edges: BTreeMap<String, BTreeSet<String>> = krate
        .files
        .keys()
        .filter_map(|m| m.first().cloned())
        .map(|m| (m, BTreeSet::new()))
        .collect();
    for (from, _, to) in &refs {
        if let (Some(a), Some(b)) = (from.first(), to.first())
            && a != b
        {
            edges.entry(a.clone()).or_default().insert(b.clone());
        }
    }
    edges
}

/// Each module's layer: 0 for one that imports no sibling, else one more than the highest
/// layer it imports (circles, which the other test refuses, are cut where they close).
fn layers(edges: &BTreeMap<String, BTreeSet<String>>) -> BTreeMap<String, usize> {
    fn layer(
        m: &str,
        edges: &BTreeMap<String, BTreeSet<String>>,
        done: &mut BTreeMap<String, usize>,
        path: &mut Vec<String>,
    ) -> usize {
        if let Some(&l) = done.get(m) {
            return l;
        }
        if path.iter().any(|p| p == m) {
            return 0;
        }
        path.push(m.to_string());
        let l = edges
            .get(m)
            .into_iter()
            .flatten()
            .map(|d| layer(d, edges, done, path) + 1)
            .max()
            .unwrap_or(0);
        path.pop();
        done.insert(m.to_string(), l);
        l
    }
    let mut done = BTreeMap::new();
    for m in edges.keys() {
        layer(m, edges, &mut done, &mut Vec::new());
    }
    done
}

/// docs/structure.md: the crates and, in each, its top-level modules drawn in layers, each
/// with what it imports. Generated from the sources; `UPDATE_EXPECT=1` rewrites it.
fn structure_markdown() -> String {
    let mut out = String::from(
        "# Structure of the workspace\n\n\
         Generated from the sources by `tests/cli/circles.rs` (`UPDATE_EXPECT=1 cargo test --test cli \
         circles` rewrites it; the test fails when it is stale). Imports point down only: a \
         module imports from the layers below it, never from its own layer or above, and no \
         circle exists at any level of any crate (the same test checks every level, not only \
         the top one shown here).\n\n\
         ```\ncrates:  lang ◀ planner ◀ stdlib ◀ sim ◀ asmplan (the binary)\n```\n",
    );
    for (name, dir) in [
        ("lang", "lang"),
        ("planner", "planner"),
        ("stdlib", "stdlib"),
        ("sim", "sim"),
        ("asmplan (src/)", "."),
    ] {
        let edges = top_level_edges(&root().join(dir).join("src"));
        let layer = layers(&edges);
        let top = layer.values().copied().max().unwrap_or(0);
        out.push_str(&format!("\n## {name}\n\n```\n"));
        for l in (0..=top).rev() {
            let here: Vec<&String> = layer
                .iter()
                .filter(|&(_, &x)| x == l)
                .map(|(m, _)| m)
                .collect();
            for m in here {
                let deps: Vec<&str> = edges[m].iter().map(String::as_str).collect();
                let line = if deps.is_empty() {
                    format!("L{l:<2} {m}")
                } else {
                    format!("L{l:<2} {m:<12} ─▶ {}", deps.join(", "))
                };
                out.push_str(line.trim_end());
                out.push('\n');
            }
        }
        out.push_str("```\n");
    }
    out
}

#[test]
fn the_structure_drawing_is_generated_from_the_sources() {
    let generated = structure_markdown();
    let path = root().join("docs/structure.md");
    if std::env::var_os("UPDATE_EXPECT").is_some() {
        fs::write(&path, &generated).expect("write docs/structure.md");
    }
    let docs = fs::read_to_string(&path).unwrap_or_default();
    assert!(
        docs == generated,
        "docs/structure.md differs from the sources' imports (UPDATE_EXPECT=1 cargo test --test \
         cli circles rewrites it):\n{generated}"
    );
}
