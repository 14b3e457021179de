//! A one-off Rhai snippet for a live robot (the REPL's `:rhai`): the expression as typed,
//! preceded by a binding of every object of the scene to its Rhai-safe name, as lowered scripts
//! bind them. Only stdlib writes Rhai text; this knows nothing of terminals or of physics.

use crate::names::unique_identifiers;
use crate::scene::SceneSpec;

/// A snippet ready for [`crate::runtime::run`], and how to map its lines back.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Snippet {
    /// The whole script: the bindings, then the user's text.
    pub script: String,
    /// Lines of bindings before the user's first line (subtract from an error's line).
    pub prefix_lines: usize,
}

impl Snippet {
    /// An error's line in the script as a line of what the user typed (1-based), if it is one.
    pub fn user_line(&self, line: usize) -> Option<usize> {
        line.checked_sub(self.prefix_lines).filter(|&l| l > 0)
    }
}

/// Bind every object of `scene` (`let tube1 = object("tube1");`), then run `text`.
pub fn snippet(scene: &SceneSpec, text: &str) -> Snippet {
    let names: Vec<&str> = scene.objects.iter().map(|o| o.name.as_str()).collect();
    let idents = unique_identifiers(names.iter().copied(), &[]);
    let mut script = String::new();
    for (ident, name) in idents.iter().zip(&names) {
        script.push_str(&format!("let {ident} = object({name:?});\n"));
    }
    let prefix_lines = idents.len();
    script.push_str(text);
    script.push('\n');
    Snippet {
        script,
        prefix_lines,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Kind, SceneObject};

    fn scene(names: &[&str]) -> SceneSpec {
        SceneSpec {
            objects: names
                .iter()
                .map(|n| SceneObject {
                    name: n.to_string(),
                    type_name: "tube".into(),
                    kind: Kind::Tube,
                    attrs: Vec::new(),
                })
                .collect(),
            ..Default::default()
        }
    }

    #[test]
    fn every_object_is_bound_before_the_text_and_lines_map_back() {
        let s = snippet(&scene(&["tube1", "f-2"]), "weld(arm, tube1, f_2)");
        let lines: Vec<&str> = s.script.lines().collect();
        assert_eq!(lines.len(), 3);
        assert_eq!(lines[0], "let tube1 = object(\"tube1\");");
        assert!(lines[1].contains("object(\"f-2\")"), "{}", lines[1]);
        assert_eq!(lines[2], "weld(arm, tube1, f_2)");
        assert_eq!(s.user_line(3), Some(1));
        assert_eq!(s.user_line(2), None);
    }
}
