//! The registry of diagnostic codes: every code a crate can emit, with its severity and its
//! one-line meaning, grouped in the sections of `docs/diagnostics.md`, which is generated from
//! the registries of all crates (`asmplan explain --all`; a tidy test keeps the file equal to it).
//! This module holds `Section`, the front end's own codes (syntax, checking, PDDL) as typed
//! constants that the emitting sites name (`codes::E0101`), and the index renderer; `Code`
//! itself lives with `Diagnostic`, which takes one. It knows nothing of where a code is emitted.

pub use crate::diagnostic::Code;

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
        E0101, E0102, E0103, E0104, E0105, E0106, E0107, E0110, E0111,
    ],
};

/// `E0101`: a character that is not part of the language (outside comments, names, numbers and punctuation).
pub const E0101: Code = Code::error(
    "E0101",
    r#"a character that is not part of the language (outside comments, names, numbers and punctuation)."#,
);
/// `E0102`: a `/* … */` block comment that is never closed.
pub const E0102: Code = Code::error(
    "E0102",
    r#"a `/* … */` block comment that is never closed."#,
);
/// `E0103`: an invalid number literal (`12mm`, `1.2.3`); numbers carry no units.
pub const E0103: Code = Code::error(
    "E0103",
    r#"an invalid number literal (`12mm`, `1.2.3`); numbers carry no units."#,
);
/// `E0104`: brackets nested more than 16 deep (lexing stops there; the grammar needs 4).
pub const E0104: Code = Code::error(
    "E0104",
    r#"brackets nested more than 16 deep (lexing stops there; the grammar needs 4)."#,
);
/// `E0105`: a `(`, `[` or `{` that is never closed (for a `{`, the indentation tells which one and where its `}` belongs; what follows is parsed as if it were there).
pub const E0105: Code = Code::error(
    "E0105",
    r#"a `(`, `[` or `{` that is never closed (for a `{`, the indentation tells which one and where its `}` belongs; what follows is parsed as if it were there)."#,
);
/// `E0106`: a closing bracket that does not match the innermost open one, or closes nothing (an extra closer is skipped, a wrong one read as the right one: one error per stray bracket, one for a run of closers with nothing open; past 200 in a file, one summary counts the rest).
pub const E0106: Code = Code::error(
    "E0106",
    r#"a closing bracket that does not match the innermost open one, or closes nothing (an extra closer is skipped, a wrong one read as the right one: one error per stray bracket, one for a run of closers with nothing open; past 200 in a file, one summary counts the rest)."#,
);
/// `E0107`: a `do { … }` block whose braces never balance (strings and comments inside are respected).
pub const E0107: Code = Code::error(
    "E0107",
    r#"a `do { … }` block whose braces never balance (strings and comments inside are respected)."#,
);
/// `E0110`: an unexpected token: expected …, found … (with a hint for a keyword used as a name or a missing `;`).
pub const E0110: Code = Code::error(
    "E0110",
    r#"an unexpected token: expected …, found … (with a hint for a keyword used as a name or a missing `;`)."#,
);
/// `E0111`: the file ends in the middle of an item.
pub const E0111: Code = Code::error("E0111", r#"the file ends in the middle of an item."#);

/// Checking.
pub const CHECKING: Section = Section {
    title: r#"Checking (E02xx, W02xx)"#,
    intro: r#"Reported by the checker; every unknown name comes with "did you mean" when a known name is close.
Warnings do not stop a program from being built, and are not given while the file has syntax errors."#,
    codes: &[
        E0201, E0202, E0203, E0204, E0205, E0206, E0207, E0208, E0209, E0210, E0211, E0212, E0213,
        E0214, E0215, E0216, E0217, E0218, E0219, E0220, E0221, E0222, E0223, E0224, E0230, E0232,
        E0233, E0234, E0235, E0236, E0237, W0201, W0202, W0203, W0204, W0205, W0230, W0231,
    ],
};

/// `E0201`: an unknown type (in a `type` parent, a `pred`, an action parameter or an object).
pub const E0201: Code = Code::error(
    "E0201",
    r#"an unknown type (in a `type` parent, a `pred`, an action parameter or an object)."#,
);
/// `E0202`: a type defined twice (or a type named `object`, the built-in root type).
pub const E0202: Code = Code::error(
    "E0202",
    r#"a type defined twice (or a type named `object`, the built-in root type)."#,
);
/// `E0203`: an unknown predicate.
pub const E0203: Code = Code::error("E0203", r#"an unknown predicate."#);
/// `E0204`: a predicate defined twice.
pub const E0204: Code = Code::error("E0204", r#"a predicate defined twice."#);
/// `E0205`: `a == b` or `a != b` between parameters whose types no object has both of.
pub const E0205: Code = Code::error(
    "E0205",
    r#"`a == b` or `a != b` between parameters whose types no object has both of."#,
);
/// `E0206`: an action defined twice in a domain.
pub const E0206: Code = Code::error("E0206", r#"an action defined twice in a domain."#);
/// `E0207`: an unknown object in `init` or `goal`.
pub const E0207: Code = Code::error("E0207", r#"an unknown object in `init` or `goal`."#);
/// `E0208`: an object declared twice.
pub const E0208: Code = Code::error("E0208", r#"an object declared twice."#);
/// `E0209`: an unknown parameter in an action's `pre` or `eff`.
pub const E0209: Code = Code::error(
    "E0209",
    r#"an unknown parameter in an action's `pre` or `eff`."#,
);
/// `E0210`: an action parameter declared twice.
pub const E0210: Code = Code::error("E0210", r#"an action parameter declared twice."#);
/// `E0211`: a predicate given the wrong number of arguments.
pub const E0211: Code = Code::error(
    "E0211",
    r#"a predicate given the wrong number of arguments."#,
);
/// `E0212`: an argument whose type is not the predicate's parameter type or a subtype of it.
pub const E0212: Code = Code::error(
    "E0212",
    r#"an argument whose type is not the predicate's parameter type or a subtype of it."#,
);
/// `E0213`: cyclic subtypes (a type that is its own supertype).
pub const E0213: Code = Code::error(
    "E0213",
    r#"cyclic subtypes (a type that is its own supertype)."#,
);
/// `E0214`: a problem naming an unknown domain (with the `use` that would bring it in, if one would).
pub const E0214: Code = Code::error(
    "E0214",
    r#"a problem naming an unknown domain (with the `use` that would bring it in, if one would)."#,
);
/// `E0215`: a `use` (or a problem's domain path) naming an unknown module.
pub const E0215: Code = Code::error(
    "E0215",
    r#"a `use` (or a problem's domain path) naming an unknown module."#,
);
/// `E0216`: a negative atom `!p(…)` in `init` (everything not listed is false already).
pub const E0216: Code = Code::error(
    "E0216",
    r#"a negative atom `!p(…)` in `init` (everything not listed is false already)."#,
);
/// `E0217`: `uses` naming something that is not a parameter of the action.
pub const E0217: Code = Code::error(
    "E0217",
    r#"`uses` naming something that is not a parameter of the action."#,
);
/// `E0218`: an attribute value of the wrong shape for its type (a number where a list of 2 is needed, …).
pub const E0218: Code = Code::error(
    "E0218",
    r#"an attribute value of the wrong shape for its type (a number where a list of 2 is needed, …)."#,
);
/// `E0219`: an attribute the object's type does not take (per the module's attribute table).
pub const E0219: Code = Code::error(
    "E0219",
    r#"an attribute the object's type does not take (per the module's attribute table)."#,
);
/// `E0220`: an attribute given twice on one object.
pub const E0220: Code = Code::error("E0220", r#"an attribute given twice on one object."#);
/// `E0221`: a file with no `problem`.
pub const E0221: Code = Code::error("E0221", r#"a file with no `problem`."#);
/// `E0222`: a second `problem` in one file.
pub const E0222: Code = Code::error("E0222", r#"a second `problem` in one file."#);
/// `E0223`: a domain defined twice (in the file, or also by a module it uses).
pub const E0223: Code = Code::error(
    "E0223",
    r#"a domain defined twice (in the file, or also by a module it uses)."#,
);
/// `E0224`: an action with more than one `do` block.
pub const E0224: Code = Code::error("E0224", r#"an action with more than one `do` block."#);
/// `E0230`: an unknown attribute in an expression (`r.raech`): no object of the parameter's type, nor the module's attribute table, has it.
pub const E0230: Code = Code::error(
    "E0230",
    r#"an unknown attribute in an expression (`r.raech`): no object of the parameter's type, nor the module's attribute table, has it."#,
);
/// `E0232`: an expression of the wrong kind: a vector compared with a number, a number where a condition is needed, a missing vector component, arguments of the wrong kind.
pub const E0232: Code = Code::error(
    "E0232",
    r#"an expression of the wrong kind: a vector compared with a number, a number where a condition is needed, a missing vector component, arguments of the wrong kind."#,
);
/// `E0233`: division by a constant zero.
pub const E0233: Code = Code::error("E0233", r#"division by a constant zero."#);
/// `E0234`: an unknown function (the built-ins are listed in docs/language.md).
pub const E0234: Code = Code::error(
    "E0234",
    r#"an unknown function (the built-ins are listed in docs/language.md)."#,
);
/// `E0235`: a built-in function given the wrong number of arguments.
pub const E0235: Code = Code::error(
    "E0235",
    r#"a built-in function given the wrong number of arguments."#,
);
/// `E0236`: an object where a number is needed (`r < 5`: write `r.reach`), or a predicate inside an expression.
pub const E0236: Code = Code::error(
    "E0236",
    r#"an object where a number is needed (`r < 5`: write `r.reach`), or a predicate inside an expression."#,
);
/// `E0237`: a `derive`d predicate that an action changes (derived predicates are static).
pub const E0237: Code = Code::error(
    "E0237",
    r#"a `derive`d predicate that an action changes (derived predicates are static)."#,
);
/// `W0201`: a predicate that no action, `init` or `goal` mentions (one that an unknown name is suggested to be is not reported: the E0203 already points at it).
pub const W0201: Code = Code::warning(
    "W0201",
    r#"a predicate that no action, `init` or `goal` mentions (one that an unknown name is suggested to be is not reported: the E0203 already points at it)."#,
);
/// `W0202`: an action parameter never used in `uses`, `pre`, `eff` or `do` (name it `_x` to keep it quietly).
pub const W0202: Code = Code::warning(
    "W0202",
    r#"an action parameter never used in `uses`, `pre`, `eff` or `do` (name it `_x` to keep it quietly)."#,
);
/// `W0203`: an object of a type that no action parameter accepts.
pub const W0203: Code = Code::warning(
    "W0203",
    r#"an object of a type that no action parameter accepts."#,
);
/// `W0204`: the same module `use`d twice.
pub const W0204: Code = Code::warning("W0204", r#"the same module `use`d twice."#);
/// `W0205`: a fact listed twice in `init`, or a goal listed twice.
pub const W0205: Code = Code::warning(
    "W0205",
    r#"a fact listed twice in `init`, or a goal listed twice."#,
);
/// `W0230`: a fact written by hand in `init` that the `derive` rules, with every attribute they read known, do not derive; the label gives the measured numbers (e.g. the distance against the reach, or an angle and what it must be: "is 0, not 90 within 5"). The fact is kept.
pub const W0230: Code = Code::warning(
    "W0230",
    r#"a fact written by hand in `init` that the `derive` rules, with every attribute they read known, do not derive; the label gives the measured numbers (e.g. the distance against the reach, or an angle and what it must be: "is 0, not 90 within 5"). The fact is kept."#,
);
/// `W0231`: an object that has attributes but lacks one a `derive` rule or numeric condition reads: nothing is derived about it.
pub const W0231: Code = Code::warning(
    "W0231",
    r#"an object that has attributes but lacks one a `derive` rule or numeric condition reads: nothing is derived about it."#,
);

/// PDDL.
pub const PDDL: Section = Section {
    title: r#"PDDL (E04xx, W04xx)"#,
    intro: r#""#,
    codes: &[
        E0401, E0402, E0403, E0404, E0405, E0406, E0407, E0408, E0409, E0410, E0411, E0412, E0413,
        E0414, E0415, W0401, W0402, W0403, W0404, W0405, W0406,
    ],
};

/// `E0401`: a character that PDDL names cannot contain.
pub const E0401: Code = Code::error("E0401", r#"a character that PDDL names cannot contain."#);
/// `E0402`: a `(` that is never closed (reading resumes at the next section).
pub const E0402: Code = Code::error(
    "E0402",
    r#"a `(` that is never closed (reading resumes at the next section)."#,
);
/// `E0403`: a `)` with nothing to close (a run of them is one error covering the run).
pub const E0403: Code = Code::error(
    "E0403",
    r#"a `)` with nothing to close (a run of them is one error covering the run)."#,
);
/// `E0404`: a form that is not where PDDL expects it (expected …, found …).
pub const E0404: Code = Code::error(
    "E0404",
    r#"a form that is not where PDDL expects it (expected …, found …)."#,
);
/// `E0405`: a construct or requirement asmplan does not read, named at its place.
pub const E0405: Code = Code::error(
    "E0405",
    r#"a construct or requirement asmplan does not read, named at its place."#,
);
/// `E0406`: an unknown requirement.
pub const E0406: Code = Code::error("E0406", r#"an unknown requirement."#);
/// `E0407`: an unknown type.
pub const E0407: Code = Code::error("E0407", r#"an unknown type."#);
/// `E0408`: an unknown predicate.
pub const E0408: Code = Code::error("E0408", r#"an unknown predicate."#);
/// `E0409`: a wrong number of arguments.
pub const E0409: Code = Code::error("E0409", r#"a wrong number of arguments."#);
/// `E0410`: an unknown variable, or a variable where an object is needed.
pub const E0410: Code = Code::error(
    "E0410",
    r#"an unknown variable, or a variable where an object is needed."#,
);
/// `E0411`: an unknown object or constant.
pub const E0411: Code = Code::error("E0411", r#"an unknown object or constant."#);
/// `E0412`: a name defined twice.
pub const E0412: Code = Code::error("E0412", r#"a name defined twice."#);
/// `E0413`: an argument whose type does not fit the predicate.
pub const E0413: Code = Code::error(
    "E0413",
    r#"an argument whose type does not fit the predicate."#,
);
/// `E0414`: a file without the domain or problem it should hold.
pub const E0414: Code = Code::error(
    "E0414",
    r#"a file without the domain or problem it should hold."#,
);
/// `E0415`: a type that is its own ancestor.
pub const E0415: Code = Code::error("E0415", r#"a type that is its own ancestor."#);
/// `W0401`: a requirement that is not supported: each of its constructs is an error where it appears.
pub const W0401: Code = Code::warning(
    "W0401",
    r#"a requirement that is not supported: each of its constructs is an error where it appears."#,
);
/// `W0402`: action costs ignored: plans are found as if every action cost the same.
pub const W0402: Code = Code::warning(
    "W0402",
    r#"action costs ignored: plans are found as if every action cost the same."#,
);
/// `W0403`: the problem names another domain than the one read.
pub const W0403: Code = Code::warning(
    "W0403",
    r#"the problem names another domain than the one read."#,
);
/// `W0404`: a feature used without its requirement declared (types, negative preconditions, equality, numeric functions and comparisons; a function under `:action-costs` needs no more).
pub const W0404: Code = Code::warning(
    "W0404",
    r#"a feature used without its requirement declared (types, negative preconditions, equality, numeric functions and comparisons; a function under `:action-costs` needs no more)."#,
);
/// `W0405`: `:metric` ignored.
pub const W0405: Code = Code::warning("W0405", r#"`:metric` ignored."#);
/// `W0406`: a form that is ignored (a duplicate object, `:length`, an unknown `asmplan:` comment, …).
pub const W0406: Code = Code::warning(
    "W0406",
    r#"a form that is ignored (a duplicate object, `:length`, an unknown `asmplan:` comment, …)."#,
);

/// The sections this crate registers, in the order of `docs/diagnostics.md`.
pub const SECTIONS: &[Section] = &[SYNTAX, CHECKING, PDDL];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostic::Severity;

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
