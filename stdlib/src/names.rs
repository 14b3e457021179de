//! Names in generated Rhai: turning `.asm`/PDDL names into valid, unique Rhai identifiers.
//! Knows nothing of the catalogue's contents ("did you mean" is `lang::suggest`).

/// Words Rhai reserves (keywords and reserved symbols); never usable as identifiers.
const RESERVED: &[&str] = &[
    "true",
    "false",
    "let",
    "const",
    "if",
    "else",
    "switch",
    "do",
    "while",
    "until",
    "loop",
    "for",
    "in",
    "continue",
    "break",
    "return",
    "throw",
    "try",
    "catch",
    "fn",
    "private",
    "import",
    "export",
    "as",
    "global",
    "this",
    "is_def_var",
    "is_def_fn",
    "is_shared",
    "type_of",
    "print",
    "debug",
    "eval",
    "Fn",
    "call",
    "curry",
    "var",
    "static",
    "shared",
    "with",
    "goto",
    "exit",
    "match",
    "case",
    "public",
    "protected",
    "new",
    "use",
    "module",
    "package",
    "super",
    "spawn",
    "thread",
    "go",
    "sync",
    "async",
    "await",
    "yield",
    "default",
    "void",
    "null",
    "nil",
];

/// True when `s` is a Rhai keyword or reserved word.
pub fn is_reserved(s: &str) -> bool {
    RESERVED.contains(&s)
}

/// True when `s` is a plain identifier Rhai accepts as a variable or parameter name.
pub fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    match chars.next() {
        Some(c) if c.is_ascii_alphabetic() || c == '_' => {}
        _ => return false,
    }
    chars.all(|c| c.is_ascii_alphanumeric() || c == '_') && !is_reserved(s) && s != "_"
}

/// A valid Rhai identifier for `name`: other characters become `_`, a leading digit or a
/// reserved word gets a `_` suffix or prefix.
pub fn identifier(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, '_');
    }
    if is_reserved(&s) || s == "_" {
        s.push('_');
    }
    s
}

/// Unique identifiers in order: `taken` holds names already used (e.g. catalogue functions).
pub fn unique_identifiers<'a>(
    names: impl IntoIterator<Item = &'a str>,
    taken: &[&str],
) -> Vec<String> {
    let mut used: Vec<String> = taken.iter().map(|s| s.to_string()).collect();
    let mut out = Vec::new();
    for n in names {
        let base = identifier(n);
        let mut cand = base.clone();
        let mut i = 2;
        while used.contains(&cand) {
            cand = format!("{base}_{i}");
            i += 1;
        }
        used.push(cand.clone());
        out.push(cand);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identifiers_are_valid_and_unique() {
        assert_eq!(identifier("tube-1"), "tube_1");
        assert_eq!(identifier("1st"), "_1st");
        assert_eq!(identifier("in"), "in_");
        assert!(is_identifier("f_bottom"));
        assert!(!is_identifier("loop"));
        let ids = unique_identifiers(["a-b", "a_b", "weld"], &["weld"]);
        assert_eq!(ids, vec!["a_b", "a_b_2", "weld_2"]);
    }
}
