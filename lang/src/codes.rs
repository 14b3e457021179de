//! The registry of diagnostic codes: every code a crate can emit, with its severity and its
//! one-line meaning, grouped in the sections of `docs/diagnostics.md`, which is generated from
//! the registries of all crates (`asmplan explain --all`; a tidy test keeps the file equal to it).
//! This module holds the types, the front end's own codes (syntax, checking, PDDL) and the
//! renderer; it knows nothing of where a code is emitted.

use crate::diagnostic::Severity;

/// One stable diagnostic code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Code {
    /// `E0101`, `W0230`, …: a letter for the severity, two digits for the area, two for the case.
    pub code: &'static str,
    /// Whether the code stops a program from being built.
    pub severity: Severity,
    /// What it means, one sentence, as printed in the index.
    pub summary: &'static str,
}

impl Code {
    /// An error code.
    pub const fn error(code: &'static str, summary: &'static str) -> Code {
        Code {
            code,
            severity: Severity::Error,
            summary,
        }
    }

    /// A warning code.
    pub const fn warning(code: &'static str, summary: &'static str) -> Code {
        Code {
            code,
            severity: Severity::Warning,
            summary,
        }
    }

    /// The code's line in the index: "- `E0101` error: …".
    pub fn markdown(&self) -> String {
        format!(
            "- `{}` {}: {}",
            self.code,
            self.severity.word(),
            self.summary
        )
    }
}

/// A group of codes from one stage, with a heading and an introduction.
#[derive(Clone, Copy, Debug)]
pub struct Section {
    /// The heading, with the code ranges in parentheses.
    pub title: &'static str,
    /// Who reports these codes and when (may be empty).
    pub intro: &'static str,
    /// The codes, in order.
    pub codes: &'static [Code],
}

impl Section {
    /// The section as Markdown: heading, introduction, one line per code.
    pub fn markdown(&self) -> String {
        let mut out = format!("## {}\n\n", self.title);
        if !self.intro.is_empty() {
            out.push_str(self.intro);
            out.push_str("\n\n");
        }
        for code in self.codes {
            out.push_str(&code.markdown());
            out.push('\n');
        }
        out
    }
}

/// The diagnostics index for the given sections, as `docs/diagnostics.md` holds it.
pub fn index_markdown(sections: &[Section]) -> String {
    let mut out = String::from(
        "# Diagnostics index\n\n\
         Every diagnostic asmplan prints has a stable code.\n\
         One line per code: the code, its severity, what it means.\n\
         This file is generated from the registries in the sources (`asmplan explain --all`);\n\
         `asmplan explain CODE` prints one entry.\n",
    );
    for section in sections {
        out.push('\n');
        out.push_str(&section.markdown());
    }
    out
}

/// The code and its section, if `code` is in `sections` (case-insensitive: `e0101` works).
pub fn find<'a>(sections: &'a [Section], code: &str) -> Option<(&'a Section, &'a Code)> {
    sections.iter().find_map(|s| {
        s.codes
            .iter()
            .find(|c| c.code.eq_ignore_ascii_case(code))
            .map(|c| (s, c))
    })
}

/// Syntax.
pub const SYNTAX: Section = Section {
    title: r#"Syntax (E01xx)"#,
    intro: r#"Reported by the lexer and parser of `.asm` files; parsing recovers at the next statement, so one mistake does not hide the next."#,
    codes: &[
        Code::error(
            "E0101",
            r#"a character that is not part of the language (outside comments, names, numbers and punctuation)."#,
        ),
        Code::error(
            "E0102",
            r#"a `/* … */` block comment that is never closed."#,
        ),
        Code::error(
            "E0103",
            r#"an invalid number literal (`12mm`, `1.2.3`); numbers carry no units."#,
        ),
        Code::error(
            "E0104",
            r#"brackets nested more than 16 deep (lexing stops there; the grammar needs 4)."#,
        ),
        Code::error(
            "E0105",
            r#"a `(`, `[` or `{` that is never closed (for a `{`, the indentation tells which one and where its `}` belongs; what follows is parsed as if it were there)."#,
        ),
        Code::error(
            "E0106",
            r#"a closing bracket that does not match the innermost open one, or closes nothing (an extra closer is skipped, a wrong one read as the right one: one error per stray bracket, one for a run of closers with nothing open; past 200 in a file, one summary counts the rest)."#,
        ),
        Code::error(
            "E0107",
            r#"a `do { … }` block whose braces never balance (strings and comments inside are respected)."#,
        ),
        Code::error(
            "E0110",
            r#"an unexpected token: expected …, found … (with a hint for a keyword used as a name or a missing `;`)."#,
        ),
        Code::error("E0111", r#"the file ends in the middle of an item."#),
    ],
};

/// Checking.
pub const CHECKING: Section = Section {
    title: r#"Checking (E02xx, W02xx)"#,
    intro: r#"Reported by the checker; every unknown name comes with "did you mean" when a known name is close.
Warnings do not stop a program from being built, and are not given while the file has syntax errors."#,
    codes: &[
        Code::error(
            "E0201",
            r#"an unknown type (in a `type` parent, a `pred`, an action parameter or an object)."#,
        ),
        Code::error(
            "E0202",
            r#"a type defined twice (or a type named `object`, the built-in root type)."#,
        ),
        Code::error("E0203", r#"an unknown predicate."#),
        Code::error("E0204", r#"a predicate defined twice."#),
        Code::error(
            "E0205",
            r#"`a == b` or `a != b` between parameters whose types no object has both of."#,
        ),
        Code::error("E0206", r#"an action defined twice in a domain."#),
        Code::error("E0207", r#"an unknown object in `init` or `goal`."#),
        Code::error("E0208", r#"an object declared twice."#),
        Code::error(
            "E0209",
            r#"an unknown parameter in an action's `pre` or `eff`."#,
        ),
        Code::error("E0210", r#"an action parameter declared twice."#),
        Code::error(
            "E0211",
            r#"a predicate given the wrong number of arguments."#,
        ),
        Code::error(
            "E0212",
            r#"an argument whose type is not the predicate's parameter type or a subtype of it."#,
        ),
        Code::error(
            "E0213",
            r#"cyclic subtypes (a type that is its own supertype)."#,
        ),
        Code::error(
            "E0214",
            r#"a problem naming an unknown domain (with the `use` that would bring it in, if one would)."#,
        ),
        Code::error(
            "E0215",
            r#"a `use` (or a problem's domain path) naming an unknown module."#,
        ),
        Code::error(
            "E0216",
            r#"a negative atom `!p(…)` in `init` (everything not listed is false already)."#,
        ),
        Code::error(
            "E0217",
            r#"`uses` naming something that is not a parameter of the action."#,
        ),
        Code::error(
            "E0218",
            r#"an attribute value of the wrong shape for its type (a number where a list of 2 is needed, …)."#,
        ),
        Code::error(
            "E0219",
            r#"an attribute the object's type does not take (per the module's attribute table)."#,
        ),
        Code::error("E0220", r#"an attribute given twice on one object."#),
        Code::error("E0221", r#"a file with no `problem`."#),
        Code::error("E0222", r#"a second `problem` in one file."#),
        Code::error(
            "E0223",
            r#"a domain defined twice (in the file, or also by a module it uses)."#,
        ),
        Code::error("E0224", r#"an action with more than one `do` block."#),
        Code::error(
            "E0230",
            r#"an unknown attribute in an expression (`r.raech`): no object of the parameter's type, nor the module's attribute table, has it."#,
        ),
        Code::error(
            "E0232",
            r#"an expression of the wrong kind: a vector compared with a number, a number where a condition is needed, a missing vector component, arguments of the wrong kind."#,
        ),
        Code::error("E0233", r#"division by a constant zero."#),
        Code::error(
            "E0234",
            r#"an unknown function (the built-ins are listed in docs/language.md)."#,
        ),
        Code::error(
            "E0235",
            r#"a built-in function given the wrong number of arguments."#,
        ),
        Code::error(
            "E0236",
            r#"an object where a number is needed (`r < 5`: write `r.reach`), or a predicate inside an expression."#,
        ),
        Code::error(
            "E0237",
            r#"a `derive`d predicate that an action changes (derived predicates are static)."#,
        ),
        Code::warning(
            "W0201",
            r#"a predicate that no action, `init` or `goal` mentions."#,
        ),
        Code::warning(
            "W0202",
            r#"an action parameter never used in `uses`, `pre`, `eff` or `do` (name it `_x` to keep it quietly)."#,
        ),
        Code::warning(
            "W0203",
            r#"an object of a type that no action parameter accepts."#,
        ),
        Code::warning("W0204", r#"the same module `use`d twice."#),
        Code::warning(
            "W0205",
            r#"a fact listed twice in `init`, or a goal listed twice."#,
        ),
        Code::warning(
            "W0230",
            r#"a fact written by hand in `init` that the `derive` rules, with every attribute they read known, do not derive; the label gives the measured numbers (e.g. the distance against the reach). The fact is kept."#,
        ),
        Code::warning(
            "W0231",
            r#"an object that has attributes but lacks one a `derive` rule or numeric condition reads: nothing is derived about it."#,
        ),
    ],
};

/// PDDL.
pub const PDDL: Section = Section {
    title: r#"PDDL (E04xx, W04xx)"#,
    intro: r#""#,
    codes: &[
        Code::error("E0401", r#"a character that PDDL names cannot contain."#),
        Code::error(
            "E0402",
            r#"a `(` that is never closed (reading resumes at the next section)."#,
        ),
        Code::error(
            "E0403",
            r#"a `)` with nothing to close (a run of them is one error covering the run)."#,
        ),
        Code::error(
            "E0404",
            r#"a form that is not where PDDL expects it (expected …, found …)."#,
        ),
        Code::error(
            "E0405",
            r#"a construct or requirement asmplan does not read, named at its place."#,
        ),
        Code::error("E0406", r#"an unknown requirement."#),
        Code::error("E0407", r#"an unknown type."#),
        Code::error("E0408", r#"an unknown predicate."#),
        Code::error("E0409", r#"a wrong number of arguments."#),
        Code::error(
            "E0410",
            r#"an unknown variable, or a variable where an object is needed."#,
        ),
        Code::error("E0411", r#"an unknown object or constant."#),
        Code::error("E0412", r#"a name defined twice."#),
        Code::error(
            "E0413",
            r#"an argument whose type does not fit the predicate."#,
        ),
        Code::error(
            "E0414",
            r#"a file without the domain or problem it should hold."#,
        ),
        Code::error("E0415", r#"a type that is its own ancestor."#),
        Code::warning(
            "W0401",
            r#"a requirement that is not supported: each of its constructs is an error where it appears."#,
        ),
        Code::warning(
            "W0402",
            r#"action costs ignored: plans are found as if every action cost the same."#,
        ),
        Code::warning(
            "W0403",
            r#"the problem names another domain than the one read."#,
        ),
        Code::warning(
            "W0404",
            r#"a feature used without its requirement declared."#,
        ),
        Code::warning("W0405", r#"`:metric` ignored."#),
        Code::warning(
            "W0406",
            r#"a form that is ignored (a duplicate object, `:length`, an unknown `asmplan:` comment, …)."#,
        ),
    ],
};

/// The sections this crate registers, in the order of `docs/diagnostics.md`.
pub const SECTIONS: &[Section] = &[SYNTAX, CHECKING, PDDL];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_unique_ordered_and_shaped() {
        let mut seen: Vec<&str> = Vec::new();
        for section in SECTIONS {
            for code in section.codes {
                let letter = match code.severity {
                    Severity::Error => "E",
                    Severity::Warning => "W",
                };
                assert!(code.code.starts_with(letter), "{}", code.code);
                assert_eq!(code.code.len(), 5, "{}", code.code);
                assert!(!seen.contains(&code.code), "{} twice", code.code);
                seen.push(code.code);
            }
        }
        assert!(find(SECTIONS, "e0212").is_some());
        assert!(find(SECTIONS, "E9999").is_none());
    }
}
